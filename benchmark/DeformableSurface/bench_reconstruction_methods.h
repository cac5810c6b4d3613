// The point clouds, the reconstruction methods and the figures of a reconstruction that
// bench_reconstruction, bench_robustness and bench_scale share: a cloud with its true surface, each
// method run on it (the package's tangential flow and intelligent balloon, CGAL's advancing front,
// scale-space and Poisson reconstructions) with its time and peak memory, a soup output turned
// into a mesh, and the topology, distances and angles of the result.
#ifndef DS_BENCH_RECONSTRUCTION_METHODS_H
#define DS_BENCH_RECONSTRUCTION_METHODS_H

#include "bench_support.h"

#include <DeformableSurface/intelligent_balloon.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Random.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/bounding_box.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ds_bench {
namespace reconstruction {

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// --- clouds -----------------------------------------------------------------------------------

struct Cloud
{
  std::string name;
  std::string truth;                                   // what the true surface is
  std::vector<Point> points;
  double diagonal = 0;                                 // of the points' bounding box
  std::function<double(const Point&)> true_distance;   // empty: no true surface known
  std::vector<Point> true_samples;                     // uniform on the true surface
};

inline double bbox_diagonal(const std::vector<Point>& points)
{
  const K::Iso_cuboid_3 box = CGAL::bounding_box(points.begin(), points.end());
  return std::sqrt(CGAL::squared_distance(box.min(), box.max()));
}

// points uniform by area on CGAL's mesh at `path` (the true surface)
inline Cloud make_sampled_mesh(const std::string& path, const std::string& name, std::size_t points, std::size_t samples)
{
  auto truth = std::make_shared<Mesh>();
  if(!CGAL::IO::read_polygon_mesh(path, *truth) || truth->is_empty())
    throw std::runtime_error("cannot read the mesh '" + path + "'");
  Cloud cloud;
  cloud.name = name;
  cloud.truth = fs::path(path).filename().string();
  cloud.points = ds_bench::sample_uniformly(*truth, points, 1);
  cloud.diagonal = bbox_diagonal(cloud.points);
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > >;
  auto tree = std::make_shared<Tree>(faces(*truth).first, faces(*truth).second, *truth);
  tree->accelerate_distance_queries();
  cloud.true_distance = [truth, tree](const Point& p) { return std::sqrt(tree->squared_distance(p)); };
  cloud.true_samples = ds_bench::sample_uniformly(*truth, samples, 5);
  return cloud;
}

// --- polygon soups ----------------------------------------------------------------------------

// What turning a soup into a mesh had to do.
struct Soup_repair
{
  std::size_t removed_polygons = 0;      // degenerate or duplicated (repair_polygon_soup)
  std::size_t nonmanifold_edges = 0;     // edges of more than two polygons, cut by orient_polygon_soup
  std::size_t duplicated_vertices = 0;   // vertices split by orient_polygon_soup (non-manifold)
  double seconds = 0;                    // of the whole conversion
};

// Counts the distinct non-manifold edges and the duplicated vertices of orient_polygon_soup.
struct Counting_orientation_visitor : PMP::Default_orientation_visitor
{
  std::set<std::pair<std::size_t, std::size_t> >* edges = nullptr;
  std::size_t* duplicated = nullptr;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t)
  {
    if(edges)
      edges->insert(std::minmax(a, b));
  }
  void duplicated_vertex(std::size_t, std::size_t)
  {
    if(duplicated)
      ++*duplicated;
  }
};

inline Soup_repair soup_to_mesh(std::vector<Point> points, std::vector<Polygon> polygons, Mesh& mesh)
{
  Soup_repair r;
  const double t0 = ds_bench::now_seconds();
  const std::size_t n = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  r.removed_polygons = n - polygons.size();
  std::set<std::pair<std::size_t, std::size_t> > edges;
  Counting_orientation_visitor visitor;
  visitor.edges = &edges;
  visitor.duplicated = &r.duplicated_vertices;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  r.nonmanifold_edges = edges.size();
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw std::runtime_error("the repaired soup is still not a polygon mesh");
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  r.seconds = ds_bench::now_seconds() - t0;
  return r;
}

// --- methods ----------------------------------------------------------------------------------

struct Reconstruction
{
  std::string method;
  Mesh mesh;
  std::vector<DS::Junction_curve<Mesh::Vertex_index> > junctions; // the package's sheets meet there
  std::vector<Point> soup_points;    // a soup output, turned into `mesh` after the timing
  std::vector<Polygon> soup_polygons;
  double seconds = nan;
  double mib = nan;                  // peak resident growth
  std::optional<Soup_repair> repair; // for soups
  std::string notes;                 // no commas (CSV)
  bool failed = false;
};

// Marks `r` failed with the message of `e` (commas become semicolons and line breaks spaces: the
// notes go to a table row and a CSV line).
inline void fail(Reconstruction& r, const std::exception& e)
{
  r.failed = true;
  r.mesh.clear(); // what was left is no result
  r.notes = std::string("failed: ") + e.what();
  for(char& c : r.notes)
    c = c == ',' ? ';' : c == '\n' ? ' ' : c; // (one table row, one CSV line)
}

// Runs `run(r)` and fills in the time and the peak memory it added, then turns a soup output into
// `r.mesh`; an exception becomes a note.
template <class Run>
Reconstruction measure_once(const std::string& method, const Run& run)
{
  Reconstruction r;
  r.method = method;
  // CGAL's default random (spatial sorts, ...) as at start, so that a result does not depend on
  // the methods run before it
  CGAL::get_default_random() = CGAL::Random(0);
  ds_bench::release_free_memory();
  const bool peak_ok = ds_bench::reset_peak_resident();
  const double m0 = ds_bench::resident_mib();
  const double t0 = ds_bench::now_seconds();
  try {
    run(r);
  } catch(const std::exception& e) {
    fail(r, e);
  }
  r.seconds = ds_bench::now_seconds() - t0;
  if(peak_ok)
    r.mib = ds_bench::peak_resident_mib() - m0;
  if(!r.failed && !r.soup_polygons.empty()) {
    try {
      r.repair = soup_to_mesh(std::move(r.soup_points), std::move(r.soup_polygons), r.mesh);
      r.notes += std::string(r.notes.empty() ? "" : " ") + "soup_to_mesh_seconds=" + ds_bench::fixed(r.repair->seconds, 3);
    } catch(const std::exception& e) {
      fail(r, e);
    }
  }
  return r;
}

// The fastest of `repeats` runs (the others are the same results: the methods are deterministic);
// the time of one run varies by tens of percent on a shared machine.
template <class Run>
Reconstruction measure(const std::string& method, const Run& run, unsigned repeats)
{
  Reconstruction best = measure_once(method, run);
  for(unsigned i = 1; i < repeats && !best.failed; ++i) {
    Reconstruction r = measure_once(method, run);
    if(r.seconds < best.seconds)
      best = std::move(r);
  }
  return best;
}

// The package, default parameters, stopped by its visitor after `time_limit` seconds; returns its
// status as a note.
// `target_edge_length` 0 is the package's default.
inline std::string run_tangential_flow(const std::vector<Point>& points, Reconstruction& r, bool parallel, double time_limit,
                                double target_edge_length)
{
  const double t0 = ds_bench::now_seconds();
  const auto in_time = [t0, time_limit](const DS::Step_report&) { return ds_bench::now_seconds() - t0 < time_limit; };
  auto run = [&](auto tag, const auto& np) {
    DS::Tangential_flow_reconstruction_3<Mesh, decltype(tag)> flow(points, r.mesh, np);
    const DS::Tangential_flow_status status = flow.run(in_time);
    r.junctions = flow.junctions();
    return status;
  };
  auto run_with = [&](const auto& np) { return parallel ? run(CGAL::Parallel_tag(), np) : run(CGAL::Sequential_tag(), np); };
  const DS::Tangential_flow_status s = target_edge_length > 0
                                         ? run_with(DS::parameters::target_edge_length(target_edge_length))
                                         : run_with(DS::parameters::default_values());
  std::ostringstream os;
  os << "iterations=" << s.iterations << " seeds=" << s.seeds << " unvisited=" << s.unvisited_points
     << " converged=" << (s.converged ? "yes" : "no");
  if(s.cancelled)
    os << " cancelled_at_time_limit";
  return os.str();
}

// The intelligent balloon as inflate_balloon runs it on points: automatic seeds, target edge 2% of
// the bounding-box diagonal, one level of global subdivision, in the box of the points grown by 5%
// of the diagonal; stopped by its visitor after `time_limit` seconds.
inline std::string run_balloon(const std::vector<Point>& points, Reconstruction& r, bool parallel, double time_limit)
{
  const double t0 = ds_bench::now_seconds();
  const auto in_time = [t0, time_limit](const DS::Step_report&) { return ds_bench::now_seconds() - t0 < time_limit; };
  const DS::Point_set_field_3<K> field(points, DS::parameters::number_of_neighbors(8));
  CGAL::Bbox_3 box;
  for(const Point& p : points)
    box += p.bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double h = 0.02 * diagonal, m = 0.05 * diagonal;
  const auto seeds = DS::automatic_seed_spheres(field);
  for(const auto& b : seeds)
    DS::add_seed_sphere(r.mesh, b.center(), std::sqrt(b.squared_radius()), h);
  if(seeds.empty())
    return "no_seed";
  const auto cost = DS::make_point_set_balloon_cost(field);
  const auto np = DS::parameters::target_edge_length(h, DS::parameters::number_of_subdivision_levels(1u,
                    DS::parameters::domain(CGAL::Bbox_3(box.xmin() - m, box.ymin() - m, box.zmin() - m, box.xmax() + m,
                                                        box.ymax() + m, box.zmax() + m))));
  auto run = [&](auto tag) {
    DS::Intelligent_balloon_3<Mesh, std::decay_t<decltype(cost)>, decltype(tag)> balloon(r.mesh, cost, np);
    return balloon.run(in_time);
  };
  const DS::Intelligent_balloon_status s = parallel ? run(CGAL::Parallel_tag()) : run(CGAL::Sequential_tag());
  r.mesh.collect_garbage();
  std::ostringstream os;
  os << "steps=" << s.steps << " seeds=" << seeds.size() << " merges=" << s.merges << " converged=" << (s.converged ? "yes" : "no");
  if(s.cancelled)
    os << " cancelled_at_time_limit";
  return os.str();
}

inline void run_advancing_front(const std::vector<Point>& points, Reconstruction& r)
{
  std::vector<std::array<std::size_t, 3> > facets;
  CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(), std::back_inserter(facets));
  r.soup_points = points;
  for(const auto& f : facets)
    r.soup_polygons.push_back({f[0], f[1], f[2]});
}

inline void run_scale_space(const std::vector<Point>& points, Reconstruction& r)
{
  using Reconstruction_3 = CGAL::Scale_space_surface_reconstruction_3<K>;
  Reconstruction_3 ss(points.begin(), points.end());
  // as the manual's scale_space_manifold.cpp: the scale from 10 neighbours on average (estimated on
  // 200 samples), 4 smoothing iterations, a manifold alpha-shape surface at that scale
  Reconstruction_3::Weighted_PCA_smoother smoother(10, 200);
  ss.increase_scale(4, smoother);
  ss.reconstruct_surface(Reconstruction_3::Alpha_shape_mesher(smoother.squared_radius(), false, true));
  r.soup_points.assign(ss.points_begin(), ss.points_end());
  for(auto it = ss.facets_begin(); it != ss.facets_end(); ++it)
    r.soup_polygons.push_back({(*it)[0], (*it)[1], (*it)[2]});
  r.notes = "scale_radius=" + ds_bench::fixed(std::sqrt(smoother.squared_radius()), 5);
}

inline void run_poisson(const std::vector<Point>& points, Reconstruction& r)
{
  using Point_with_normal = std::pair<Point, Vector>;
  using Point_map = CGAL::First_of_pair_property_map<Point_with_normal>;
  using Normal_map = CGAL::Second_of_pair_property_map<Point_with_normal>;
  std::vector<Point_with_normal> pn;
  pn.reserve(points.size());
  for(const Point& p : points)
    pn.emplace_back(p, CGAL::NULL_VECTOR);
  const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map());
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(pn, 24, np);
  const auto first_unoriented = CGAL::mst_orient_normals(pn, 24, np);
  const std::size_t unoriented = std::size_t(pn.end() - first_unoriented);
  pn.erase(first_unoriented, pn.end());
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pn, 6, CGAL::parameters::point_map(Point_map()));
  if(!CGAL::poisson_surface_reconstruction_delaunay(pn.begin(), pn.end(), Point_map(), Normal_map(), r.mesh, spacing))
    throw std::runtime_error("poisson_surface_reconstruction_delaunay returned false");
  r.notes = "unoriented_points_dropped=" + std::to_string(unoriented);
}


// --- figures ----------------------------------------------------------------------------------

// A number for the table, "-" when it is not finite; `digits` after the point (-1: 4 significant).
std::string cell(double v, int digits = -1)
{
  if(!std::isfinite(v))
    return "-";
  if(digits < 0) {
    std::ostringstream os;
    os << std::setprecision(4) << v;
    return os.str();
  }
  return ds_bench::fixed(v, digits);
}

// The figures of one reconstruction of `cloud` (a row of the tables).
struct Row_figures
{
  DS::Soup_topology topology;            // of the surface as written: sheets welded along their junctions
  bool closed_manifold = false;          // faces, no boundary loop, no non-manifold edge
  long genus = 0;                        // meaningful when closed_manifold
  ds_bench::Distance_stats points_to_mesh, mesh_to_points, mesh_to_true, true_to_mesh; // in the cloud's units
  double small_angles = nan;             // the fraction of triangles with an angle below 20 degrees
};

// The figures of `r` against `cloud` (whose points are in `field`): topology; distances from the
// points to the mesh, from `samples` points sampled on the mesh to the points and to the true
// surface, from the true samples to the mesh (the points stand for the true surface when none is
// known); the share of triangles below 20 degrees.
template <class Field>
Row_figures row_figures(const Cloud& cloud, const Field& field, const Reconstruction& r, std::size_t samples)
{
  Row_figures f;
  f.topology = DS::welded_topology(r.mesh, r.junctions);
  const DS::Soup_topology& t = f.topology;
  f.closed_manifold = t.faces > 0 && t.boundary_loops == 0 && t.nonmanifold_edges == 0;
  f.genus = (2 * long(t.components) - t.euler_characteristic) / 2;
  if(r.mesh.number_of_faces() > 0) {
    const std::vector<Point> on_mesh = ds_bench::sample_uniformly(r.mesh, samples, 4);
    f.points_to_mesh = ds_bench::distances_to_mesh(cloud.points, r.mesh);
    f.mesh_to_points = ds_bench::distances_to_points(on_mesh, field);
    f.mesh_to_true = cloud.true_distance ? ds_bench::distance_stats(on_mesh, cloud.true_distance) : f.mesh_to_points;
    f.true_to_mesh = cloud.true_samples.empty() ? f.points_to_mesh : ds_bench::distances_to_mesh(cloud.true_samples, r.mesh);
    f.small_angles = ds_bench::fraction_of_small_angles(r.mesh, 20.0);
  }
  return f;
}

} // namespace reconstruction
} // namespace ds_bench

#endif
