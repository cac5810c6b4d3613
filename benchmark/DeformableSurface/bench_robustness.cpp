// Robustness of surface reconstruction to defects of the data: the package's tangential flow,
// intelligent balloon and level set from points against CGAL's advancing front and Poisson
// reconstructions, on points sampled on a closed mesh and then spoiled in one way at a time
// (noise, outliers, non-uniform density, missing patches). The question of each row: does the
// method find the right topology (one closed component of the true genus), and how far is its
// surface from the true one.
//
//   bench_robustness [--mesh FILE] [--points N] [--samples N] [--cases a,b,...] [--methods a,b,...]
//                    [--time-limit S] [--skip case:method,...] [--level-set-cells N] [--csv FILE]
//                    [--write-meshes DIR]
//
// The true surface: CGAL's meshes/bunny00.off, 37706 vertices, closed, one component, genus 0 (the
// holes of the scanned Stanford bunny are filled in this file). It is the closed genus-0 mesh of
// the CGAL data whose sample bench_reconstruction uses too, so the clean case here is its "bunny"
// cloud. (meshes/elephant.off is closed but of genus 3; bunny00.off is checked at the start: the
// expected genus is the true mesh's, any closed mesh given with --mesh works.)
//
// Cases (fixed seeds, std::mt19937); all distances in % of the bounding-box diagonal D of the
// true mesh:
//   clean        N points (default 35947, the scan's size) uniform by area on the mesh
//   noise_0.25   the clean points plus Gaussian noise of standard deviation 0.25% of D on each
//   noise_0.5    coordinate independently (the displacement's RMS length is sqrt(3) times that)
//   noise_1
//   outliers_1   the clean points plus 1% (5%) more points uniform in the bounding box of the mesh
//   outliers_5   enlarged by 10% (5% of each side beyond each face)
//   nonuniform   the clean points, with those of x above the median x decimated 10 times (every
//                tenth kept): half of the object is sampled 10 times more sparsely
//   holes        the clean points minus three geodesic discs of radius 5% of D (centres: random
//                vertices at least 4 radii apart; the geodesic distance is the edge-path distance
//                of the mesh (Dijkstra), extended into each face by the straight distance from its
//                nearest vertex): holes in the data, not in the object
// Noise 0 and outliers 0 are the clean case.
//
// Methods (the seconds and the memory from the points to the method's output; the shared runs of
// bench_reconstruction_methods.h, as bench_reconstruction runs them):
//   ds_tangential_flow      DS::Tangential_flow_reconstruction_3 (Parallel_tag), default parameters
//   ds_intelligent_balloon  DS::Intelligent_balloon_3 (Parallel_tag) as inflate_balloon runs it on points
//   ds_level_set            DS::Level_set_3 driven by the distance d to the points, as Zhao, Osher
//                           and Fedkiw reconstruct points ("Fast surface reconstruction using the
//                           level set method", 2001): the weighted minimal surface speed
//                           F = d (v + H) - grad d . n with d = DS::Point_set_distance_field_3 and
//                           v = 0, on a grid of spacing h = D_p / --level-set-cells (D_p the points'
//                           diagonal), from their tagging initialization (the samples farther than
//                           3 h from the data that the grid's border reaches through such samples
//                           are outside, the others inside); convergence tolerance 0.01 cells per
//                           step; marching cubes extract the surface. level_set.h has no
//                           initialization for points; the package's other path from points,
//                           test_level_set.cpp's (the same speed from a ball around the points), is
//                           not usable here: the curvature weight d, large far from the data, limits
//                           the time step to about h^2 / (6 d), and on the bunny that run was stopped
//                           at 300 s with the front still about where it started
//   cgal_advancing_front    CGAL::advancing_front_surface_reconstruction, default parameters
//   cgal_poisson            CGAL::poisson_surface_reconstruction_delaunay with jet normals oriented by
//                           mst_orient_normals (24 neighbours each), the manual's defaults
// The package's runs stop at --time-limit (their visitors; the notes say so); CGAL's cannot be
// stopped.
//
// Figures per case and method: seconds; peak resident growth (MiB); faces; components; genus (of
// a closed manifold result only); boundary loops; non-manifold edges; topology_ok (yes when the
// result is one closed manifold component of the true genus); mean and max distance from points
// sampled on the result to the true mesh and from points sampled on the true mesh to the result
// (--samples each, % of D; the second shows what a result misses); the share of triangles whose
// smallest angle is below 20 degrees.
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_reconstruction_methods.h"
#include "bench_support.h"

#include <DeformableSurface/level_set.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace ds_bench::reconstruction;

namespace {

// --- cases ------------------------------------------------------------------------------------

const char* const all_cases = "clean,noise_0.25,noise_0.5,noise_1,outliers_1,outliers_5,nonuniform,holes";
const char* const all_methods = "ds_tangential_flow,ds_intelligent_balloon,ds_level_set,cgal_advancing_front,cgal_poisson";

// The true mesh, its AABB tree and its figures, shared by every case (not copied: the tree points
// into the mesh).
struct Truth
{
  Truth() = default;
  Truth(const Truth&) = delete;
  Truth& operator=(const Truth&) = delete;

  Mesh mesh;
  std::size_t components = 0;
  long genus = 0;
  double diagonal = 0;
  CGAL::Bbox_3 box;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > >;
  std::shared_ptr<Tree> tree;
  std::vector<Point> samples; // uniform on the mesh
};

void read_truth(const std::string& path, std::size_t samples, Truth& t)
{
  if(!CGAL::IO::read_polygon_mesh(path, t.mesh) || t.mesh.is_empty() || !CGAL::is_triangle_mesh(t.mesh))
    throw std::runtime_error("cannot read a triangle mesh from '" + path + "'");
  const DS::Mesh_topology topology = DS::mesh_topology(t.mesh);
  if(!topology.is_closed())
    throw std::runtime_error("'" + path + "' is not closed: the benchmark needs a closed true surface");
  t.components = topology.components;
  t.genus = topology.genus;
  for(auto v : vertices(t.mesh))
    t.box += t.mesh.point(v).bbox();
  t.diagonal = std::sqrt(CGAL::square(t.box.xmax() - t.box.xmin()) + CGAL::square(t.box.ymax() - t.box.ymin()) +
                         CGAL::square(t.box.zmax() - t.box.zmin()));
  t.tree = std::make_shared<Truth::Tree>(faces(t.mesh).first, faces(t.mesh).second, t.mesh);
  t.tree->accelerate_distance_queries();
  t.samples = ds_bench::sample_uniformly(t.mesh, samples, 5);
}

// The edge-path (Dijkstra) distance on `tm` from the nearest of `sources` to every vertex.
std::vector<double> edge_path_distances(const Mesh& tm, const std::vector<Mesh::Vertex_index>& sources)
{
  std::vector<double> d(tm.number_of_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, Mesh::Vertex_index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  for(auto s : sources) {
    d[std::size_t(s)] = 0;
    queue.emplace(0.0, s);
  }
  while(!queue.empty()) {
    const auto [dv, v] = queue.top();
    queue.pop();
    if(dv > d[std::size_t(v)])
      continue;
    for(auto h : halfedges_around_target(tm.halfedge(v), tm)) {
      const auto w = tm.source(h);
      const double dw = dv + std::sqrt(CGAL::squared_distance(tm.point(v), tm.point(w)));
      if(dw < d[std::size_t(w)]) {
        d[std::size_t(w)] = dw;
        queue.emplace(dw, w);
      }
    }
  }
  return d;
}

// The clean points minus three geodesic discs of radius `radius` (see the header comment).
std::vector<Point> remove_discs(const Truth& truth, const std::vector<Point>& points, double radius, std::string& notes)
{
  const Mesh& tm = truth.mesh;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, tm.number_of_vertices() - 1);
  std::vector<Mesh::Vertex_index> centres;
  for(int attempt = 0; centres.size() < 3 && attempt < 1000; ++attempt) {
    const Mesh::Vertex_index v(static_cast<Mesh::size_type>(pick(rng)));
    const std::vector<double> d = centres.empty() ? std::vector<double>() : edge_path_distances(tm, centres);
    if(centres.empty() || d[std::size_t(v)] >= 4 * radius)
      centres.push_back(v);
  }
  const std::vector<double> d = edge_path_distances(tm, centres);
  std::vector<Point> kept;
  for(const Point& p : points) {
    const auto face = truth.tree->closest_point_and_primitive(p).second;
    double g = std::numeric_limits<double>::infinity();
    for(auto v : vertices_around_face(tm.halfedge(face), tm))
      g = (std::min)(g, d[std::size_t(v)] + std::sqrt(CGAL::squared_distance(p, tm.point(v))));
    if(g > radius)
      kept.push_back(p);
  }
  std::ostringstream os;
  os << "discs_at_vertices";
  for(auto c : centres)
    os << " " << std::size_t(c);
  notes = os.str();
  return kept;
}

// The cloud of case `name`; `description` says what was done.
Cloud make_case(const std::string& name, const Truth& truth, std::size_t n, std::string& description)
{
  Cloud cloud;
  cloud.name = name;
  cloud.truth = "the true mesh";
  cloud.points = ds_bench::sample_uniformly(truth.mesh, n, 1);
  cloud.diagonal = truth.diagonal; // every percentage is of the true mesh's diagonal
  const auto tree = truth.tree;
  cloud.true_distance = [tree](const Point& p) { return std::sqrt(tree->squared_distance(p)); };
  cloud.true_samples = truth.samples;
  const double D = truth.diagonal;
  description = "uniform by area";
  if(name.rfind("noise_", 0) == 0) {
    const double percent = std::stod(name.substr(6));
    std::mt19937 rng(2);
    std::normal_distribution<double> gauss(0, percent / 100 * D);
    for(Point& p : cloud.points)
      p = Point(p.x() + gauss(rng), p.y() + gauss(rng), p.z() + gauss(rng));
    description = "gaussian sigma " + ds_bench::fixed(percent, 2) + "% of D per coordinate";
  } else if(name.rfind("outliers_", 0) == 0) {
    const double percent = std::stod(name.substr(9));
    const CGAL::Bbox_3& b = truth.box;
    const double mx = 0.05 * (b.xmax() - b.xmin()), my = 0.05 * (b.ymax() - b.ymin()), mz = 0.05 * (b.zmax() - b.zmin());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(b.xmin() - mx, b.xmax() + mx), y(b.ymin() - my, b.ymax() + my),
      z(b.zmin() - mz, b.zmax() + mz);
    const std::size_t count = std::size_t(std::llround(percent / 100 * double(n)));
    for(std::size_t i = 0; i < count; ++i) {
      const double px = x(rng), py = y(rng), pz = z(rng);
      cloud.points.emplace_back(px, py, pz);
    }
    description = std::to_string(count) + " outliers added in the box enlarged by 10%";
  } else if(name == "nonuniform") {
    std::vector<double> xs;
    for(const Point& p : cloud.points)
      xs.push_back(p.x());
    std::nth_element(xs.begin(), xs.begin() + std::ptrdiff_t(xs.size() / 2), xs.end());
    const double median = xs[xs.size() / 2];
    std::vector<Point> kept;
    std::size_t above = 0;
    for(const Point& p : cloud.points)
      if(p.x() <= median || above++ % 10 == 0)
        kept.push_back(p);
    cloud.points = std::move(kept);
    description = "x above the median (" + ds_bench::fixed(median, 4) + ") decimated 10x";
  } else if(name == "holes") {
    std::string where;
    cloud.points = remove_discs(truth, cloud.points, 0.05 * D, where);
    description = "3 geodesic discs of radius 5% of D removed (" + where + ")";
  }
  return cloud;
}

// --- the level set from points ----------------------------------------------------------------

// Zhao, Osher and Fedkiw's reconstruction: the distance d to the points at every sample of a grid of
// spacing h = (points' diagonal) / cells around the points; their tagging initialization (the
// samples with d > 3 h connected to the grid's border through such samples are outside, every
// other sample inside: the region within 3 h of the data, with what it encloses); then the level
// set moved by F = d H - grad d . n (the weighted minimal surface speed with g = d and v = 0) until
// it is stationary, stopped by its visitor after `time_limit` seconds.
std::string run_level_set(const std::vector<Point>& points, Reconstruction& r, double time_limit, std::size_t cells)
{
  using Distance = DS::Point_set_distance_field_3<K, CGAL::Parallel_tag>;
  using Speed = DS::Weighted_minimal_surface_speed<Distance>;
  using Visitor = std::function<bool(const DS::Step_report&)>;
  const double t0 = ds_bench::now_seconds();
  const Visitor in_time = [t0, time_limit](const DS::Step_report&) { return ds_bench::now_seconds() - t0 < time_limit; };
  const DS::Point_set_field_3<K, CGAL::Parallel_tag> field(points);
  CGAL::Bbox_3 box;
  for(const Point& p : points)
    box += p.bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double h = diagonal / double(cells), band = 3 * h, margin = band + 3 * h;
  const std::array<double, 3> lo = {box.xmin() - margin, box.ymin() - margin, box.zmin() - margin};
  const std::array<std::size_t, 3> dims = {std::size_t(std::ceil((box.xmax() - box.xmin() + 2 * margin) / h)) + 1,
                                           std::size_t(std::ceil((box.ymax() - box.ymin() + 2 * margin) / h)) + 1,
                                           std::size_t(std::ceil((box.zmax() - box.zmin() + 2 * margin) / h)) + 1};
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2], total = nx * ny * nz;
  // the tagging: a flood fill from the border through the samples farther than `band` from the data
  std::vector<char> outside(total, 0);
  std::vector<std::size_t> stack;
  const auto far_from_data = [&](std::size_t i, std::size_t j, std::size_t k) {
    const Point q(lo[0] + double(i) * h, lo[1] + double(j) * h, lo[2] + double(k) * h);
    return CGAL::squared_distance(q, field.point(field.nearest_point(q))) > band * band;
  };
  const auto visit = [&](std::size_t i, std::size_t j, std::size_t k) {
    const std::size_t l = i + nx * (j + ny * k);
    if(!outside[l] && far_from_data(i, j, k)) {
      outside[l] = 1;
      stack.push_back(l);
    }
  };
  for(std::size_t k = 0; k < nz; ++k)
    for(std::size_t j = 0; j < ny; ++j)
      for(std::size_t i = 0; i < nx; ++i)
        if(i == 0 || j == 0 || k == 0 || i + 1 == nx || j + 1 == ny || k + 1 == nz)
          visit(i, j, k);
  while(!stack.empty()) {
    const std::size_t l = stack.back();
    stack.pop_back();
    const std::size_t i = l % nx, j = (l / nx) % ny, k = l / (nx * ny);
    if(i > 0) visit(i - 1, j, k);
    if(i + 1 < nx) visit(i + 1, j, k);
    if(j > 0) visit(i, j - 1, k);
    if(j + 1 < ny) visit(i, j + 1, k);
    if(k > 0) visit(i, j, k - 1);
    if(k + 1 < nz) visit(i, j, k + 1);
  }
  std::vector<bool> inside(total);
  for(std::size_t l = 0; l < total; ++l)
    inside[l] = !outside[l];
  const double tagging_seconds = ds_bench::now_seconds() - t0;
  DS::Level_set_3<K, Speed, Visitor, CGAL::Parallel_tag> ls(dims, {h, h, h}, Point(lo[0], lo[1], lo[2]),
                                                            Speed(0, Distance(field)),
                                                            DS::parameters::convergence_tolerance(0.01).visitor(in_time));
  ls.initialize_from_mask(inside);
  const DS::Level_set_status s = ls.run();
  ls.extract_surface(r.mesh);
  std::ostringstream os;
  os << "grid=" << nx << "x" << ny << "x" << nz << " h=" << ds_bench::fixed(h, 5)
     << " tagging_s=" << ds_bench::fixed(tagging_seconds, 2) << " iterations=" << s.iterations
     << " converged=" << (s.converged ? "yes" : "no");
  if(s.vanished)
    os << " vanished";
  if(s.cancelled)
    os << " cancelled_at_time_limit";
  return os.str();
}

std::vector<std::string> checked_list(const std::string& option, const std::string& value, const std::string& known)
{
  const std::vector<std::string> names = ds_bench::split(value, ','), all = ds_bench::split(known, ',');
  if(names.empty())
    throw std::invalid_argument("--" + option + " is empty (known: " + known + ")");
  for(const std::string& name : names)
    if(std::find(all.begin(), all.end(), name) == all.end())
      throw std::invalid_argument("unknown " + option + " entry '" + name + "' (known: " + known + ")");
  return names;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "bench_robustness", "[options]",
    {{"mesh", "FILE", "the closed true surface to sample", ds_example::default_data("meshes/bunny00.off")},
     {"points", "N", "points sampled on the mesh before a case spoils them", "35947"},
     {"samples", "N", "points sampled on each result and on the true mesh for the distances", "50000"},
     {"cases", "LIST", std::string("comma-separated cases among ") + all_cases, all_cases},
     {"methods", "LIST", std::string("comma-separated methods among ") + all_methods, all_methods},
     {"time-limit", "S", "seconds after which the package's visitors stop a run", "300"},
     {"skip", "LIST", "comma-separated case:method runs not to run, reported as crashing (the default: CGAL 5.5's Poisson "
                      "dies by SIGSEGV in Poisson_reconstruction_function::solve_poisson on the cloud with 5% outliers; "
                      "'none' runs everything)",
      "outliers_5:cgal_poisson"},
     {"level-set-cells", "N", "grid cells of the level set across the points' bounding-box diagonal", "128"},
     {"csv", "FILE", "write the table as CSV", ""},
     {"write-meshes", "DIR", "write each result as DIR/<case>_<method>.off", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    if(cl.number_of_positionals() > 0)
      throw std::invalid_argument("unexpected argument '" + cl.positional(0, "") + "' (see --help)");
    const std::size_t n = cl.get_as<std::size_t>("points"), samples = cl.get_as<std::size_t>("samples");
    const std::size_t cells = cl.get_as<std::size_t>("level-set-cells");
    const double time_limit = cl.get_as<double>("time-limit");
    if(n < 100)
      throw std::invalid_argument("--points must be at least 100");
    if(samples == 0)
      throw std::invalid_argument("--samples must be positive");
    if(cells < 8)
      throw std::invalid_argument("--level-set-cells must be at least 8");
    if(!(time_limit > 0))
      throw std::invalid_argument("--time-limit must be positive");
    const std::vector<std::string> cases = checked_list("cases", cl.get("cases"), all_cases);
    const std::vector<std::string> methods = checked_list("methods", cl.get("methods"), all_methods);
    const std::string mesh_dir = cl.get("write-meshes");
    if(!mesh_dir.empty())
      fs::create_directories(mesh_dir);

    std::vector<std::string> skipped;
    {
      std::stringstream list(cl.get("skip"));
      for(std::string item; std::getline(list, item, ',');)
        if(item != "none" && !item.empty())
          skipped.push_back(item);
    }
    Truth truth;
    read_truth(cl.get("mesh"), samples, truth);
    std::cerr << "true mesh " << cl.get("mesh") << ": " << truth.mesh.number_of_vertices() << " vertices, "
              << truth.components << " component(s), genus " << truth.genus << ", diagonal " << truth.diagonal << "\n";

    ds_bench::Table table({"case", "method", "points", "seconds", "peak_mib", "faces", "components", "genus",
                           "boundary_loops", "nonmanifold_edges", "topology_ok", "mesh_to_true_mean_pct",
                           "mesh_to_true_max_pct", "true_to_mesh_mean_pct", "true_to_mesh_max_pct",
                           "min_angle_below_20_pct", "notes"});
    std::map<std::string, std::vector<std::string> > correct; // method -> cases with the right topology
    std::vector<std::string> descriptions;
    for(const std::string& name : cases) {
      std::string description;
      const Cloud cloud = make_case(name, truth, n, description);
      descriptions.push_back(name + ": " + std::to_string(cloud.points.size()) + " points, " + description);
      std::cerr << "case " << descriptions.back() << "\n";
      const DS::Point_set_field_3<K> field(cloud.points);
      const std::vector<Point>& pts = cloud.points;
      for(const std::string& method : methods) {
        if(std::find(skipped.begin(), skipped.end(), name + ":" + method) != skipped.end()) {
          table.add(name, method, pts.size(), "crash", "-", "-", "-", "-", "-", "-", "no", "-", "-", "-", "-", "-",
                    "not run (--skip): crashes");
          std::cerr << "  " << name << " " << method << ": not run (--skip), crashes\n";
          continue;
        }
        Reconstruction r;
        if(method == "ds_tangential_flow")
          r = measure(method, [&](Reconstruction& x) { x.notes = run_tangential_flow(pts, x, true, time_limit, 0.0); }, 1);
        else if(method == "ds_intelligent_balloon")
          r = measure(method, [&](Reconstruction& x) { x.notes = run_balloon(pts, x, true, time_limit); }, 1);
        else if(method == "ds_level_set")
          r = measure(method, [&](Reconstruction& x) { x.notes = run_level_set(pts, x, time_limit, cells); }, 1);
        else if(method == "cgal_advancing_front")
          r = measure(method, [&](Reconstruction& x) { run_advancing_front(pts, x); }, 1);
        else
          r = measure(method, [&](Reconstruction& x) { run_poisson(pts, x); }, 1);
        const Row_figures f = row_figures(cloud, field, r, samples);
        const DS::Soup_topology& t = f.topology;
        const bool ok = f.closed_manifold && t.components == truth.components && f.genus == truth.genus;
        if(ok)
          correct[method].push_back(name);
        const double to_pct = 100.0 / cloud.diagonal;
        table.add(name, method, pts.size(), cell(r.seconds, 3), cell(r.mib, 1), t.faces, t.components,
                  f.closed_manifold ? std::to_string(f.genus) : std::string("-"), t.boundary_loops, t.nonmanifold_edges,
                  ok ? "yes" : "no", cell(f.mesh_to_true.mean * to_pct, 4), cell(f.mesh_to_true.max * to_pct, 4),
                  cell(f.true_to_mesh.mean * to_pct, 4), cell(f.true_to_mesh.max * to_pct, 4),
                  cell(100 * f.small_angles, 2), r.notes.empty() ? "-" : r.notes);
        std::cerr << "  " << name << " " << method << ": " << cell(r.seconds, 3) << " s, " << t.faces << " faces, "
                  << t.components << " components, topology " << (ok ? "ok" : "wrong")
                  << (r.failed ? " (" + r.notes + ")" : "") << "\n";
        if(!mesh_dir.empty() && !r.failed)
          DS::write_nonmanifold_soup(mesh_dir + "/" + name + "_" + method + ".off", r.mesh, r.junctions);
      }
    }
    std::ostringstream title;
    title << "reconstruction under defects of the data: " << truth.mesh.number_of_vertices()
          << "-vertex true mesh (" << truth.components << " component, genus " << truth.genus
          << "), distances in % of its bounding-box diagonal (" << samples
          << " samples per surface), seconds and peak_mib (peak resident growth) from the points to the "
             "result, genus of closed manifold results only; topology_ok = one closed manifold component "
             "of the true genus";
    std::cout << "cases:\n";
    for(const std::string& d : descriptions)
      std::cout << "  " << d << "\n";
    table.print(std::cout, title.str());
    std::cout << "\nright topology (of " << cases.size() << " cases):\n";
    for(const std::string& method : methods) {
      std::cout << "  " << method << ": " << correct[method].size();
      for(const std::string& c : correct[method])
        std::cout << " " << c;
      std::cout << "\n";
    }
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_robustness: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
