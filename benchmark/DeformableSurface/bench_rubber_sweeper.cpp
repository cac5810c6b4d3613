// Rubber sweepers on CGAL meshes from a few thousand to about a million vertices (a mesh and its
// Loop subdivisions): the time of the distances and parameters of a handle (the package's
// topological distance by Boost Graph's Dijkstra), against CGAL's Heat_method_3 geodesic distance
// from the same vertex (its time, and how far the edge-path distance is from the geodesic one), and
// the time of one deformation pass per trajectory, sequential and parallel. Goal: a pass over 1M
// vertices in under 50 ms. Where the heat method's solve fails (it returns the largest double for
// every vertex, as CGAL 5.5's does here from about 700k vertices on), its quality columns say so.
//
//   bench_rubber_sweeper [--mesh FILE] [--levels N] [--large FILE] [--large-levels N]
//                        [--heat-limit V] [--repeat R] [--csv FILE]
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/rubber_sweeper.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

struct Case
{
  std::string name;
  Mesh mesh;
};

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty() || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read a triangle mesh from '" + path + "'");
  return m;
}

std::string base_name(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// the best time of `repeat` calls of f
template <class F>
double best_of(int repeat, const F& f)
{
  double best = std::numeric_limits<double>::infinity();
  for(int r = 0; r < repeat; ++r) {
    const double t0 = ds_bench::now_seconds();
    f();
    best = std::min(best, ds_bench::now_seconds() - t0);
  }
  return best;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "bench_rubber_sweeper", "[options]",
    {{"mesh", "FILE", "a closed triangle mesh", ds_example::default_data("meshes/elephant.off")},
     {"levels", "N", "Loop subdivisions of --mesh, one row per level", "4"},
     {"large", "FILE", "a second mesh for the largest row", ds_example::default_data("meshes/homer.off")},
     {"large-levels", "N", "Loop subdivisions of --large (0: no such row)", "4"},
     {"heat-limit", "V", "the heat method only on meshes up to V vertices", "1500000"},
     {"repeat", "R", "deformation passes timed (the best is kept)", "7"},
     {"csv", "FILE", "write the table as CSV", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const unsigned levels = cl.get_as<unsigned>("levels"), large_levels = cl.get_as<unsigned>("large-levels");
    const std::size_t heat_limit = cl.get_as<std::size_t>("heat-limit");
    const int repeat = cl.get_as<int>("repeat");

    std::vector<Case> cases;
    {
      Mesh m = read_mesh(cl.get("mesh"));
      for(unsigned l = 0; l <= levels; ++l) {
        if(l > 0)
          CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
        cases.push_back({base_name(cl.get("mesh")) + " L" + std::to_string(l), m});
      }
      if(large_levels > 0) {
        Mesh big = read_mesh(cl.get("large"));
        CGAL::Subdivision_method_3::Loop_subdivision(big, CGAL::parameters::number_of_iterations(large_levels));
        cases.push_back({base_name(cl.get("large")) + " L" + std::to_string(large_levels), std::move(big)});
      }
    }

    ds_bench::Table table({"mesh", "vertices", "distances_s", "heat_method_s", "heat_over_distances",
                           "topological_over_geodesic_median", "topological_over_geodesic_p95", "deform_seq_ms",
                           "deform_par_ms", "speedup", "retrajectory_par_ms", "peak_mib"});
    for(Case& c : cases) {
      Mesh& m = c.mesh;
      ds_bench::release_free_memory();
      ds_bench::reset_peak_resident();
      std::cerr << c.name << ": " << num_vertices(m) << " vertices\n";
      // the handle: the vertex farthest along x; a bent trajectory about a fifth of the mesh long
      const ds_bench::Sweeper_handle<Mesh> handle = ds_bench::sweeper_handle(m);
      const VD h = handle.vertex;
      const DS::Cubic_spline_trajectory_3<K> path(handle.trajectory(1));
      const DS::Cubic_spline_trajectory_3<K> path2(handle.trajectory(-1));

      DS::Rubber_sweeper_deformation_3<Mesh, Mesh::Property_map<VD, Point>, CGAL::Sequential_tag> sequential(m);
      sequential.add_handle(h, path, DS::parameters::index_factor(3.0));
      const double t_distance = best_of(1, [&] { sequential.preprocess(); });
      const double t_seq = best_of(repeat, [&] { sequential.deform(1); });
      sequential.reset();

      DS::Rubber_sweeper_deformation_3<Mesh, Mesh::Property_map<VD, Point>, CGAL::Parallel_tag> parallel(m);
      parallel.add_handle(h, path, DS::parameters::index_factor(3.0));
      parallel.preprocess();
      const double t_par = best_of(repeat, [&] { parallel.deform(1); });
      // a new trajectory (interactive use): the distances stay, one pass
      bool flip = false;
      const double t_retraj = best_of(repeat, [&] {
        parallel.set_trajectory(0, (flip = !flip) ? path2 : path);
        parallel.deform(1);
      });
      parallel.reset();

      // the heat method from the same vertex, against the edge-path distance
      std::string heat_s = "-", ratio = "-", median = "-", p95 = "-";
      if(num_vertices(m) <= heat_limit) {
        auto geodesic = m.add_property_map<VD, double>("v:geodesic", 0).first;
        const double t_heat = best_of(1, [&] {
          CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh> heat(m);
          heat.add_source(h);
          heat.estimate_geodesic_distances(geodesic);
        });
        // the heat method's solve can fail on large meshes: it then returns the largest double
        std::vector<double> r;
        bool heat_failed = false;
        for(VD v : vertices(m)) {
          const double g = get(geodesic, v), d = sequential.distance_to_handle(0, v);
          heat_failed = heat_failed || !(g < 1e300);
          if(g > 0.05 * handle.size && g < 1e300 && std::isfinite(d))
            r.push_back(d / g);
        }
        std::sort(r.begin(), r.end());
        heat_s = ds_bench::fixed(t_heat, 3);
        ratio = ds_bench::fixed(t_heat / t_distance, 1);
        if(heat_failed)
          median = p95 = "failed";
        else if(!r.empty()) {
          median = ds_bench::fixed(r[r.size() / 2], 3);
          p95 = ds_bench::fixed(r[std::min(r.size() - 1, r.size() * 95 / 100)], 3);
        }
        m.remove_property_map(geodesic);
      }
      table.add(c.name, num_vertices(m), ds_bench::fixed(t_distance, 4), heat_s, ratio, median, p95,
                ds_bench::fixed(1e3 * t_seq, 2), ds_bench::fixed(1e3 * t_par, 2), ds_bench::fixed(t_seq / t_par, 2),
                ds_bench::fixed(1e3 * t_retraj, 2), ds_bench::fixed(ds_bench::peak_resident_mib(), 0));
    }
    table.print(std::cout, "rubber sweeper: the handle's distances (Dijkstra) against CGAL's Heat_method_3, and one "
                           "deformation pass (best of " + std::to_string(repeat) + ")");
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_rubber_sweeper: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
