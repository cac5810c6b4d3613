// Uniform subdivision: the package's piecewise-smooth Loop without tags against CGAL's
// Loop_subdivision, and crease Catmull-Clark without tags against CGAL's CatmullClark_subdivision,
// on the same mesh and the same number of levels: time, output size, and the largest difference of
// the vertex positions (the connectivity is compared too).
//
//   bench_subdivision [--mesh FILE] [--levels N] [--repeat R] [--csv FILE]
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/subdivision.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

// One method: how it refines, its best time, its last result.
struct Method
{
  explicit Method(std::function<void(Mesh&)> f) : refine(std::move(f)) {}
  std::function<void(Mesh&)> refine;
  double best = std::numeric_limits<double>::infinity();
  Mesh out;
};

// `repeat` rounds; each round runs every method once on a copy of `input`, in turn, so that the
// allocator's and the caches' state is shared fairly; the best time of each is kept.
void run_rounds(const Mesh& input, int repeat, std::vector<Method*> methods)
{
  for(int r = 0; r < repeat; ++r)
    for(Method* method : methods) {
      Mesh m = input;
      const double t0 = ds_bench::now_seconds();
      method->refine(m);
      method->best = std::min(method->best, ds_bench::now_seconds() - t0);
      method->out = std::move(m);
    }
}

double max_difference(const Mesh& a, const Mesh& b)
{
  if(a.number_of_vertices() != b.number_of_vertices())
    return std::numeric_limits<double>::infinity();
  double d = 0;
  for(auto v : a.vertices())
    d = std::max(d, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  return d;
}

bool same_connectivity(const Mesh& a, const Mesh& b)
{
  if(a.number_of_faces() != b.number_of_faces())
    return false;
  auto fb = b.faces().begin();
  for(auto f : a.faces()) {
    auto ha = a.halfedge(f), hb = b.halfedge(*fb++);
    for(int i = 0; i < 4; ++i, ha = a.next(ha), hb = b.next(hb))
      if(std::size_t(a.target(ha)) != std::size_t(b.target(hb)))
        return false;
  }
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl("bench_subdivision", "[options]",
                              {{"mesh", "FILE", "closed triangle mesh", ds_example::default_data("meshes/refined_elephant.off")},
                               {"levels", "N", "subdivision levels", "2"},
                               {"repeat", "R", "rounds (each runs every method once; the best is kept)", "5"},
                               {"csv", "FILE", "write the table as CSV", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const unsigned levels = cl.get_as<unsigned>("levels");
    const int repeat = cl.get_as<int>("repeat");
    Mesh input;
    if(!CGAL::IO::read_polygon_mesh(cl.get("mesh"), input) || input.is_empty())
      throw std::runtime_error("cannot read the mesh '" + cl.get("mesh") + "'");
    std::cerr << "mesh " << cl.get("mesh") << ": " << input.number_of_faces() << " faces\n";
    const auto np = CGAL::parameters::number_of_iterations(levels);

    Method a{[&](Mesh& m) { DS::piecewise_smooth_loop_subdivision(m, np); }};
    Method b{[&](Mesh& m) { CGAL::Subdivision_method_3::Loop_subdivision(m, np); }};
    Method c{[&](Mesh& m) { DS::crease_catmull_clark_subdivision(m, np); }};
    Method d{[&](Mesh& m) { CGAL::Subdivision_method_3::CatmullClark_subdivision(m, np); }};
    run_rounds(input, repeat, {&a, &b, &c, &d});
    const Mesh &ds_loop = a.out, &cgal_loop = b.out, &ds_cc = c.out, &cgal_cc = d.out;
    const double t_ds_loop = a.best, t_cgal_loop = b.best, t_ds_cc = c.best, t_cgal_cc = d.best;

    ds_bench::Table table({"method", "levels", "seconds", "time_ratio_to_cgal", "faces", "max_vertex_difference", "same_connectivity"});
    table.add("DS::piecewise_smooth_loop_subdivision", levels, t_ds_loop, t_ds_loop / t_cgal_loop, ds_loop.number_of_faces(),
              max_difference(ds_loop, cgal_loop), same_connectivity(ds_loop, cgal_loop) ? "yes" : "no");
    table.add("CGAL::Loop_subdivision", levels, t_cgal_loop, 1.0, cgal_loop.number_of_faces(), 0.0, "-");
    table.add("DS::crease_catmull_clark_subdivision", levels, t_ds_cc, t_ds_cc / t_cgal_cc, ds_cc.number_of_faces(),
              max_difference(ds_cc, cgal_cc), same_connectivity(ds_cc, cgal_cc) ? "yes" : "no");
    table.add("CGAL::CatmullClark_subdivision", levels, t_cgal_cc, 1.0, cgal_cc.number_of_faces(), 0.0, "-");
    table.print(std::cout, "uniform subdivision of " + std::to_string(input.number_of_faces()) +
                             " faces, no sharp edges (best of " + std::to_string(repeat) + " interleaved runs)");
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_subdivision: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
