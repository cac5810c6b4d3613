// Tangent-plane estimation on a large point set: Point_set_field_3 against
// CGAL::pca_estimate_normals on the same points and the same neighbourhoods, sequential and parallel.
//
//   bench_point_set_field [--mesh FILE] [--points N] [--neighbors K] [--csv FILE]
//
// The points are sampled uniformly on a CGAL mesh (default bunny00.off, 1M points, fixed seed).
// Both methods fit a plane to the same K points: CGAL's `k` counts the neighbours of a data point
// besides itself, so CGAL runs with k = K - 1. Times include building the kd-tree.
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/point_set_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/pca_estimate_normals.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

struct Run
{
  std::vector<Vector> normals;
  double seconds = 0;
  double mib = 0;
};

// Times `estimate` (which returns what it keeps alive) and the resident memory it adds.
template <class Estimate>
Run measure(const Estimate& estimate)
{
  Run r;
  const double m0 = ds_bench::resident_mib();
  const double t0 = ds_bench::now_seconds();
  r.normals = estimate();
  r.seconds = ds_bench::now_seconds() - t0;
  r.mib = ds_bench::resident_mib() - m0;
  return r;
}

template <class Tag>
Run run_ours(const std::vector<Point>& points, std::size_t k)
{
  return measure([&] {
    DS::Point_set_field_3<K, Tag> field(points, DS::parameters::number_of_neighbors(k));
    const auto planes = field.tangent_planes();
    std::vector<Vector> normals;
    normals.reserve(planes.size());
    for(const auto& p : planes)
      normals.push_back(p.normal);
    return normals;
  });
}

template <class Tag>
Run run_cgal(const std::vector<Point>& points, std::size_t k)
{
  using PN = std::pair<Point, Vector>;
  std::vector<PN> pn;
  pn.reserve(points.size());
  for(const Point& p : points)
    pn.emplace_back(p, CGAL::NULL_VECTOR);
  return measure([&] {
    CGAL::pca_estimate_normals<Tag>(pn, static_cast<unsigned int>(k - 1),
                                    CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
                                      .normal_map(CGAL::Second_of_pair_property_map<PN>()));
    std::vector<Vector> normals;
    normals.reserve(pn.size());
    for(const auto& p : pn)
      normals.push_back(p.second);
    return normals;
  });
}

double mean_abs_cos(const std::vector<Vector>& a, const std::vector<Vector>& b)
{
  double s = 0;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const double l = std::sqrt(a[i].squared_length() * b[i].squared_length());
    s += l > 0 ? std::abs(a[i] * b[i]) / l : 0;
  }
  return s / double(a.size());
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl("bench_point_set_field", "[options]",
                              {{"mesh", "FILE", "mesh to sample", ds_example::default_data("meshes/bunny00.off")},
                               {"points", "N", "number of sampled points", "1000000"},
                               {"neighbors", "K", "points per tangent plane", "5"},
                               {"csv", "FILE", "write the table as CSV", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::size_t n = cl.get_as<std::size_t>("points");
    const std::size_t k = cl.get_as<std::size_t>("neighbors");
    if(k < 3)
      throw std::invalid_argument("--neighbors must be at least 3");
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(cl.get("mesh"), mesh) || mesh.is_empty())
      throw std::runtime_error("cannot read the mesh '" + cl.get("mesh") + "'");
    std::vector<Point> points;
    PMP::sample_triangle_mesh(mesh, std::back_inserter(points),
                              CGAL::parameters::number_of_points_on_faces(n)
                                .do_sample_vertices(false)
                                .do_sample_edges(false)
                                .random_seed(42));
    std::cerr << "sampled " << points.size() << " points on " << cl.get("mesh") << "\n";

    const Run ours_seq = run_ours<CGAL::Sequential_tag>(points, k);
    const Run cgal_seq = run_cgal<CGAL::Sequential_tag>(points, k);
    const Run ours_par = run_ours<CGAL::Parallel_tag>(points, k);
    const Run cgal_par = run_cgal<CGAL::Parallel_tag>(points, k);

    ds_bench::Table table({"method", "mode", "seconds", "time_ratio_to_cgal", "memory_mib", "mean_abs_cos_vs_cgal"});
    table.add("Point_set_field_3::tangent_planes", "sequential", ours_seq.seconds, ours_seq.seconds / cgal_seq.seconds,
              ours_seq.mib, ds_bench::fixed(mean_abs_cos(ours_seq.normals, cgal_seq.normals), 6));
    table.add("CGAL::pca_estimate_normals", "sequential", cgal_seq.seconds, 1.0, cgal_seq.mib, 1.0);
    table.add("Point_set_field_3::tangent_planes", "parallel", ours_par.seconds, ours_par.seconds / cgal_par.seconds,
              ours_par.mib, ds_bench::fixed(mean_abs_cos(ours_par.normals, cgal_par.normals), 6));
    table.add("CGAL::pca_estimate_normals", "parallel", cgal_par.seconds, 1.0, cgal_par.mib, 1.0);
    std::ostringstream title;
    title << "tangent planes of " << points.size() << " points, " << k << " points per plane (CGAL k = " << k - 1
          << "), memory = resident growth while the result is held";
    table.print(std::cout, title.str());
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_point_set_field: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
