// The intelligent flow: convergence to known surfaces, merging, splitting, genus, mesh validity and
// no self-intersection after every step, and bad input.
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/speed_functions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Image = DS::Image_field_3<K>;

namespace {

// the speed of the image examples: F = g H - grad g . n + v r(I), r the ramp of the region I >= iso
auto image_speed(const Image& image) { return DS::make_image_surface_speed(image, 0.5, 1, 1, 0.25, 0.05); }

// checks, after every step, that the mesh is valid, closed and free of self-intersections
struct Checking_visitor
{
  explicit Checking_visitor(const Mesh* m) : mesh(m) {}
  const Mesh* mesh;
  std::size_t steps = 0, bad = 0;
  std::string first_bad;
  bool operator()(const DS::Step_report&)
  {
    ++steps;
    const char* what = !CGAL::is_valid_polygon_mesh(*mesh) ? "invalid"
                       : !CGAL::is_closed(*mesh)          ? "not closed"
                       : PMP::does_self_intersect(*mesh)  ? "self-intersecting"
                                                          : nullptr;
    if(what != nullptr && bad++ == 0)
      first_bad = std::string(what) + " after step " + std::to_string(steps);
    return true;
  }
  std::string changes;
  void on_topology_change(const DS::Step_report& r) { changes += " " + std::to_string(r.iteration); }
  // the final mesh, after the recovery of the sharp edges
  void on_finish(const DS::Step_report& r) { (*this)(r); }
};

// what a run of the image speed from the seeds in `m` gave
struct Flow_result
{
  DS::Intelligent_flow_status status;
  std::size_t bad_steps = 0;
  std::string first_bad;
  DS::Mesh_topology topology;
  double mean_distance = 0, max_distance = 0; // of the vertices to the true surface
};

Flow_result flow_on_image(Mesh& m, const Image& image, const ds_test::Sdf& sdf, double sharpness_angle = 40,
                          bool semi_implicit = false, unsigned refinement_levels = 0)
{
  Checking_visitor check(&m);
  const auto distance = [&](const P3& p) { return image.iso_surface_distance(p, 0.5); };
  DS::Intelligent_flow_3<Mesh, decltype(image_speed(image))> flow(
    m, image_speed(image),
    DSP::target_edge_length(1.0, DSP::domain(image.bbox(), DSP::semi_implicit(semi_implicit,
    DSP::fitting_distance(distance, DSP::number_of_refinement_levels(refinement_levels))))).sharpness_angle(sharpness_angle));
  Flow_result r;
  r.status = flow.run(check);
  r.bad_steps = check.bad;
  r.first_bad = check.first_bad + " (topology changes after steps" + check.changes + ")";
  r.topology = DS::mesh_topology(m);
  for(auto v : m.vertices()) {
    const P3& p = m.point(v);
    const double d = std::abs(sdf(p.x(), p.y(), p.z()));
    r.mean_distance += d;
    r.max_distance = (std::max)(r.max_distance, d);
  }
  r.mean_distance /= double(m.number_of_vertices());
  return r;
}

// what every image run must give: stationary, sound after every step, the expected topology, on
// the true surface
void check_surface(const Flow_result& f, std::size_t components, int genus)
{
  CHECK(f.status.converged);
  INFO(f.first_bad);
  CHECK(f.bad_steps == 0);
  CHECK(f.topology.components == components);
  CHECK(f.topology.genus == genus);
  CHECK(f.mean_distance < 0.15);
}

} // namespace

TEST_CASE("a seed in a ball image converges to the ball's radius, with the explicit and the semi-implicit step", "[intelligent_flow]")
{
  const double r = 9, c = 15.3;
  const auto sdf = ds_test::ball_sdf(c, c, c, r);
  for(const bool semi_implicit : {false, true}) {
    INFO("semi-implicit: " << semi_implicit);
    Mesh m;
    DS::add_seed_sphere(m, P3(c, c, c), 3, 1);
    const Flow_result f = flow_on_image(m, ds_test::shape_image<K>(sdf, 32), sdf, 40, semi_implicit);
    check_surface(f, 1, 0);
    CHECK(f.max_distance < 0.5);
  }
}

TEST_CASE("the semi-implicit step: mean-curvature flow of a sphere at 20 times the explicit time step", "[intelligent_flow]")
{
  // F = H shrinks a sphere as r^2 = r0^2 - 2t; the explicit bound is c l^2 / b, about 0.1 here
  const double r0 = 10, dt = 2;
  auto params = [&](bool semi) {
    return DSP::semi_implicit(semi, DSP::time_step(dt, DSP::topology_changes(false, CGAL::parameters::number_of_iterations(10u))));
  };
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), r0, 1);
  DS::Intelligent_flow_3<Mesh, DS::Curvature_speed> flow(m, DS::Curvature_speed(1), params(true));
  const DS::Intelligent_flow_status s = flow.run();
  CHECK(s.steps == 10);
  CHECK(s.time == Approx(20));
  const double expected = std::sqrt(r0 * r0 - 2 * s.time);
  double low = 1e9, high = 0;
  for(auto v : m.vertices()) {
    const double r = std::sqrt(CGAL::to_double((m.point(v) - CGAL::ORIGIN).squared_length()));
    low = (std::min)(low, r);
    high = (std::max)(high, r);
  }
  CHECK(low == Approx(expected).epsilon(0.02)); // backward Euler: first order in dt
  CHECK(high - low < 0.01);                     // and stays round

  // the explicit step at that time step blows up (the noise grows tenfold per step): the run stops
  // with an error before a vertex jumps, and the mesh is valid
  Mesh e;
  DS::add_seed_sphere(e, P3(0, 0, 0), r0, 1);
  DS::Intelligent_flow_3<Mesh, DS::Curvature_speed> explicit_flow(e, DS::Curvature_speed(1), params(false));
  CHECK_THROWS_WITH(explicit_flow.run(), Catch::Contains("time step is too large"));
  CHECK(CGAL::is_valid_polygon_mesh(e));
  for(auto v : e.vertices())
    CHECK(std::sqrt(CGAL::to_double((e.point(v) - CGAL::ORIGIN).squared_length())) < 2 * r0);

  // a negative curvature weight (backward diffusion) has no semi-implicit step
  Mesh n;
  DS::add_seed_sphere(n, P3(0, 0, 0), r0, 1);
  DS::Intelligent_flow_3<Mesh, DS::Curvature_speed> backward(n, DS::Curvature_speed(-1), params(true));
  CHECK_THROWS_WITH(backward.step(), Catch::Contains("not negative"));
}

TEST_CASE("two seeds in a dumbbell image merge into one genus-0 surface", "[intelligent_flow]")
{
  // two balls of radius 7 joined by a neck of radius 3
  const auto sdf = ds_test::union_sdf(ds_test::union_sdf(ds_test::ball_sdf(12.2, 16.1, 16.3, 7), ds_test::ball_sdf(35.2, 16.1, 16.3, 7)),
                                      ds_test::rod_sdf(12.2, 35.2, 16.1, 16.3, 3));
  Mesh m;
  DS::add_seed_sphere(m, P3(12.2, 16.1, 16.3), 3, 1);
  DS::add_seed_sphere(m, P3(35.2, 16.1, 16.3), 3, 1);
  CHECK(DS::mesh_topology(m).components == 2);
  const Flow_result f = flow_on_image(m, ds_test::shape_image<K>(sdf, 48), sdf);
  check_surface(f, 1, 0);
  CHECK(f.status.merges >= 1);
}

TEST_CASE("a box shrinking onto two separate balls splits into two surfaces", "[intelligent_flow]")
{
  const auto sdf = ds_test::union_sdf(ds_test::ball_sdf(11.7, 16.2, 16.1, 7), ds_test::ball_sdf(29.7, 16.2, 16.1, 7));
  Mesh m;
  DS::add_seed_box(m, CGAL::Bbox_3(2, 2, 2, 39, 30, 30), 1);
  CHECK(CGAL::is_closed(m));
  const Flow_result f = flow_on_image(m, ds_test::shape_image<K>(sdf, 42), sdf);
  check_surface(f, 2, 0);
  CHECK(f.status.splits >= 1);
}

TEST_CASE("a seed in a solid-torus image ends as one genus-1 surface", "[intelligent_flow]")
{
  const double c = 23.7;
  const auto sdf = ds_test::torus_sdf(c, c, c, 12, 5);
  Mesh m;
  DS::add_seed_sphere(m, P3(c + 12, c, c), 2.5, 1);
  const Flow_result f = flow_on_image(m, ds_test::shape_image<K>(sdf, 48), sdf);
  check_surface(f, 1, 1);
  CHECK(f.status.merges >= 1);
}

TEST_CASE("keep_connectivity: a sphere moving onto a shifted ball keeps its vertices and faces", "[intelligent_flow]")
{
  const auto sdf = ds_test::ball_sdf(17, 16, 16, 8);
  const Image image = ds_test::shape_image<K>(sdf, 32);
  for(const bool keep : {true, false}) {
    INFO("keep_connectivity: " << keep);
    Mesh m;
    DS::add_seed_sphere(m, P3(16, 16, 16), 7, 1.2);
    const std::vector<Mesh::Vertex_index> vs(m.vertices().begin(), m.vertices().end());
    const std::vector<Mesh::Face_index> fs(m.faces().begin(), m.faces().end());
    std::vector<std::array<Mesh::Vertex_index, 3> > corners;
    for(auto f : m.faces()) {
      auto h = m.halfedge(f);
      corners.push_back({m.target(h), m.target(m.next(h)), m.source(h)});
    }
    const DS::Intelligent_flow_status s =
      DS::evolve_surface(m, image_speed(image), DSP::keep_connectivity(keep, DSP::domain(image.bbox())));
    CHECK(s.converged);
    double worst = 0;
    for(auto v : m.vertices())
      worst = (std::max)(worst, std::abs(sdf(m.point(v).x(), m.point(v).y(), m.point(v).z())));
    CHECK(worst < 0.5);
    const std::vector<Mesh::Vertex_index> after(m.vertices().begin(), m.vertices().end());
    const std::vector<Mesh::Face_index> faces_after(m.faces().begin(), m.faces().end());
    if(keep) {
      CHECK(after == vs);
      CHECK(faces_after == fs);
      std::size_t i = 0;
      bool same = true;
      for(auto f : m.faces()) {
        auto h = m.halfedge(f);
        same = same && corners[i++] == std::array<Mesh::Vertex_index, 3>{m.target(h), m.target(m.next(h)), m.source(h)};
      }
      CHECK(same);
      CHECK(s.sharp_edges == 0);
    } else {
      // the relaxation remeshes the part that grew
      CHECK(after != vs);
    }
  }
}

TEST_CASE("a seed in a cube image ends as a cube with sharp edges", "[intelligent_flow]")
{
  const double c = 19.7, a = 12.3; // faces off the voxel planes
  const auto sdf = ds_test::box_sdf(c, c, c, a);
  const Image image = ds_test::shape_image<K>(sdf, 40);
  // 40 degrees, then with the refinement that fits the image (which leaves the sharp edges alone), then 0 degrees
  for(const auto& [angle, levels] : {std::make_pair(40.0, 0u), std::make_pair(40.0, 2u), std::make_pair(0.0, 0u)}) {
    INFO("sharpness angle " << angle << ", refinement levels " << levels);
    Mesh m;
    for(const auto& b : DS::automatic_seed_spheres(image, 0.5, std::numeric_limits<double>::infinity()))
      DS::add_seed_sphere(m, b.center(), std::sqrt(b.squared_radius()), 1);
    const Flow_result f = flow_on_image(m, image, sdf, angle, false, levels);
    check_surface(f, 1, 0);
    const double coverage = ds_test::cube_sharp_edge_coverage(m, c, a);
    if(angle > 0) {
      // along the middle 80% of its 12 edges, mesh edges of dihedral angle 90 +- 10 degrees
      CHECK(f.status.sharp_edges > 0);
      CHECK(coverage >= 0.95);
    } else {
      // the curvature term rounds them off
      CHECK(f.status.sharp_edges == 0);
      CHECK(coverage < 0.1);
    }
  }
}

namespace {

// the distances of the face centroids to the true surface, where `where(centroid)` holds
std::vector<double> centroid_distances(const Mesh& m, const ds_test::Sdf& sdf, const std::function<bool(const P3&)>& where)
{
  std::vector<double> out;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const P3 c = CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
    if(where(c))
      out.push_back(std::abs(sdf(c.x(), c.y(), c.z())));
  }
  return out;
}

double maximum(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

// the points of `m` where `where(p)` holds, sorted
std::vector<P3> points_where(const Mesh& m, const std::function<bool(const P3&)>& where)
{
  std::vector<P3> out;
  for(auto v : m.vertices())
    if(where(m.point(v)))
      out.push_back(m.point(v));
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace

TEST_CASE("with a fitting distance, the faces that miss the image's surface are refined onto it and the rest is kept", "[intelligent_flow]")
{
  // a dumbbell on a coarse mesh (edges of 2 voxels): most faces are within 0.1 voxel of the image's
  // surface, some are farther than the tolerance of 0.2 (where the neck meets the balls)
  const double c = 31.7;
  const auto sdf = ds_test::union_sdf(ds_test::union_sdf(ds_test::ball_sdf(c - 16, c, c, 11), ds_test::ball_sdf(c + 16, c, c, 11)),
                                      ds_test::rod_sdf(c - 16, c + 16, c, c, 4));
  const Image image = ds_test::shape_image<K>(sdf, 64);
  const auto distance = [&](const P3& p) { return image.iso_surface_distance(p, 0.5); };
  const double tolerance = 0.2;
  auto run = [&](unsigned levels, Mesh& m) {
    for(const auto& b : DS::automatic_seed_spheres(image, 0.5, std::numeric_limits<double>::infinity()))
      DS::add_seed_sphere(m, b.center(), std::sqrt(b.squared_radius()), 2);
    Checking_visitor check(&m);
    DS::Intelligent_flow_3<Mesh, decltype(image_speed(image))> flow(
      m, image_speed(image),
      DSP::target_edge_length(2.0, DSP::domain(image.bbox(), DSP::fitting_distance(distance,
      DSP::fitting_tolerance(tolerance, DSP::number_of_refinement_levels(levels))))));
    const DS::Intelligent_flow_status s = flow.run(check);
    INFO(check.first_bad);
    CHECK(check.bad == 0);
    CHECK(s.converged);
    const DS::Mesh_topology t = DS::mesh_topology(m);
    CHECK(t.components == 1);
    CHECK(t.genus == 0);
    return s;
  };
  Mesh coarse, refined;
  const auto s0 = run(0, coarse);
  const auto s2 = run(2, refined);
  CHECK(s0.refinement_levels == 0);
  CHECK(s0.refined_faces == 0);
  CHECK(s2.refinement_levels >= 1);
  CHECK(s2.refined_faces > 0);
  CHECK(refined.number_of_faces() > coarse.number_of_faces());
  // the faces above the tolerance (the fitting error of refine(): the RMS distance at the centroids of a quadrisection)
  const auto above = [&](const Mesh& m) {
    std::size_t n = 0;
    for(auto f : m.faces()) {
      const DS::Fitting_error e = DS::fitting_error(f, m, distance);
      n += std::sqrt(e.variance + e.mean * e.mean) > tolerance ? 1 : 0;
    }
    return n;
  };
  INFO(above(coarse) << " faces above the tolerance before, " << above(refined) << " after");
  CHECK(above(coarse) > 20);
  CHECK(above(refined) < above(coarse) / 4);
  const auto everywhere = [](const P3&) { return true; };
  CHECK(maximum(centroid_distances(refined, sdf, everywhere)) < maximum(centroid_distances(coarse, sdf, everywhere)));
  // the vertices more than four rings away from the faces above the tolerance are kept
  auto near = coarse.add_property_map<Mesh::Vertex_index, bool>("v:near", false).first;
  for(auto f : coarse.faces()) {
    const DS::Fitting_error e = DS::fitting_error(f, coarse, distance);
    if(std::sqrt(e.variance + e.mean * e.mean) > tolerance)
      for(auto v : coarse.vertices_around_face(coarse.halfedge(f)))
        near[v] = true;
  }
  for(int ring = 0; ring < 4; ++ring) {
    std::vector<Mesh::Vertex_index> next;
    for(auto v : coarse.vertices())
      if(near[v])
        for(auto u : coarse.vertices_around_target(coarse.halfedge(v)))
          next.push_back(u);
    for(auto u : next)
      near[u] = true;
  }
  std::vector<P3> far, refined_points(refined.points().begin(), refined.points().end());
  for(auto v : coarse.vertices())
    if(!near[v])
      far.push_back(coarse.point(v));
  std::sort(refined_points.begin(), refined_points.end());
  INFO(far.size() << " of " << coarse.number_of_vertices() << " vertices far from the faces above the tolerance");
  CHECK(far.size() > coarse.number_of_vertices() / 10);
  CHECK(std::all_of(far.begin(), far.end(), [&](const P3& p) { return std::binary_search(refined_points.begin(), refined_points.end(), p); }));
}

TEST_CASE("without a fitting distance, refine() refines where the curvature is high: along the edges of a box, not on its sides", "[intelligent_flow]")
{
  Mesh m;
  DS::add_seed_box(m, CGAL::Bbox_3(0, 0, 0, 10, 10, 10), 1.0);
  // the middle of the sides, more than 4 edges from the box's edges
  const auto middle = [](const P3& p) {
    int inside = 0;
    for(int i = 0; i < 3; ++i)
      inside += (p[i] > 4 && p[i] < 6) ? 1 : 0;
    return inside == 2;
  };
  const std::vector<P3> kept = points_where(m, middle);
  const std::size_t faces = m.number_of_faces();
  DS::Intelligent_flow_3<Mesh, DS::Constant_speed> flow(m, DS::Constant_speed(0), DSP::target_edge_length(1.0));
  const DS::Flow_refinement_report r = flow.refine(2);
  CHECK(r.levels >= 1);
  REQUIRE(!r.faces_above.empty());
  CHECK(r.faces_above.front() > 0);
  CHECK(!r.undone);
  CHECK(m.number_of_faces() > faces);
  CHECK(!kept.empty());
  CHECK(points_where(m, middle) == kept);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  CHECK(!PMP::does_self_intersect(m));
  CHECK(flow.status().refinement_levels == r.levels);
  CHECK_THROWS_WITH(flow.refine(7), Catch::Contains("at most 6"));
}

TEST_CASE("the intelligent flow gives clear errors on bad input and leaves the mesh as it was", "[intelligent_flow]")
{
  const Image image = ds_test::shape_image<K>(ds_test::ball_sdf(8, 8, 8, 5), 16);
  using Speed = decltype(image_speed(image));
  const auto box = DSP::domain(image.bbox());
  Mesh empty;
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(empty, image_speed(image), box)), Catch::Contains("empty"));

  Mesh outside;
  DS::add_seed_sphere(outside, P3(40, 8, 8), 2, 1);
  const std::size_t n = outside.number_of_vertices();
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(outside, image_speed(image), box)), Catch::Contains("inside the domain"));
  CHECK(outside.number_of_vertices() == n);

  Mesh open = ds_test::hemisphere<K>(4, 12, 3);
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(open, image_speed(image))), Catch::Contains("closed"));

  Mesh inward;
  DS::add_seed_sphere(inward, P3(8, 8, 8), 2, 1);
  PMP::reverse_face_orientations(inward);
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(inward, image_speed(image))), Catch::Contains("outward"));

  Mesh seed;
  DS::add_seed_sphere(seed, P3(8, 8, 8), 2, 1);
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(seed, image_speed(image), DSP::target_edge_length(-1.0))),
                    Catch::Contains("target_edge_length"));
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(seed, image_speed(image), CGAL::parameters::sharpness_angle(5))),
                    Catch::Contains("sharpness_angle"));
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(seed, image_speed(image), DSP::fitting_tolerance(-0.1))),
                    Catch::Contains("fitting_tolerance"));
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(seed, image_speed(image), DSP::number_of_refinement_levels(7u))),
                    Catch::Contains("number_of_refinement_levels"));
  {
    auto no_terms = [](const DS::Front_point<K>& q) { return q.curvature; };
    CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, decltype(no_terms)>(seed, no_terms, DSP::semi_implicit(true))),
                      Catch::Contains("semi_implicit"));
  }
  CHECK_THROWS_WITH((DS::Intelligent_flow_3<Mesh, Speed>(seed, image_speed(image), DSP::cfl_number(2.0))),
                    Catch::Contains("cfl_number"));
  CHECK_THROWS_WITH(DS::add_seed_sphere(seed, P3(8, 8, 8), 0, 1), Catch::Contains("'r'"));
  CHECK_THROWS_WITH(DS::add_seed_box(seed, CGAL::Bbox_3(0, 0, 0, 0, 1, 1), 1), Catch::Contains("box"));

  CHECK_THROWS_WITH(DS::make_image_surface_speed(image, 0.5, 1, 0), Catch::Contains("sigma"));
  CHECK_THROWS_WITH(DS::make_image_surface_speed(image, 0.5, 1, 1, -1), Catch::Contains("width"));
  const Image flat({4, 4, 4}, {1, 1, 1}, P3(0, 0, 0), std::vector<double>(64, 2.0));
  CHECK_THROWS_WITH(DS::make_image_surface_speed(flat, 0.5, 1, 1), Catch::Contains("constant"));
  // the defaults: an eighth of the intensity range (here 1) for the ramp, a tenth per voxel for lambda
  DS::Front_point<K> q;
  q.position = P3(8, 8, 13.05); // just outside the ball, on the ramp
  q.normal = K::Vector_3(0, 0, 1);
  q.curvature = -0.2;
  CHECK(DS::make_image_surface_speed(image, 0.5, 1, 1)(q) == Approx(DS::make_image_surface_speed(image, 0.5, 1, 1, 0.125, 0.1)(q)));

  // a speed that turns NaN: a clear error, and the mesh of the last good step stays valid
  auto nan_speed = [](const DS::Front_point<K>& q) {
    return q.time > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  };
  DS::Intelligent_flow_3<Mesh, decltype(nan_speed)> flow(seed, nan_speed);
  CHECK_THROWS_WITH(flow.run(), Catch::Contains("not finite"));
  CHECK(CGAL::is_valid_polygon_mesh(seed));
  CHECK(CGAL::is_closed(seed));
  CHECK(flow.time() > 0);
}

TEST_CASE("evolve_surface grows a sphere at the constant speed, and the result does not depend on the concurrency tag", "[intelligent_flow]")
{
  auto run = [](auto tag) {
    Mesh m;
    DS::add_seed_sphere(m, P3(0, 0, 0), 2, 0.5);
    DS::Intelligent_flow_3<Mesh, DS::Constant_speed, decltype(tag)> flow(m, DS::Constant_speed(1), DSP::target_edge_length(0.5, CGAL::parameters::number_of_iterations(40u)));
    const auto s = flow.run();
    std::vector<P3> points(m.points().begin(), m.points().end());
    return std::make_pair(s.time, points);
  };
  const auto a = run(CGAL::Sequential_tag());
  const auto b = run(CGAL::Parallel_tag());
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), 2, 0.5);
  const auto s = DS::evolve_surface(m, DS::Constant_speed(1), DSP::target_edge_length(0.5, CGAL::parameters::number_of_iterations(40u)));
  CHECK(s.steps == 40);
  for(auto v : m.vertices())
    CHECK(std::sqrt(CGAL::to_double((m.point(v) - CGAL::ORIGIN).squared_length())) == Approx(2 + s.time).margin(0.05));
}

TEST_CASE("a surface whose short edge shortens the time step is not taken for stationary", "[intelligent_flow]")
{
  // a growing sphere with one edge of a hundredth of the target length: until the relaxation
  // collapses it, the steps are a hundred times shorter and the vertices move a hundred times
  // less, but the surface grows at the same speed
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), 2, 0.5);
  const auto h = m.halfedge(*m.edges().begin());
  const P3 a = m.point(m.target(h));
  m.point(m.source(h)) = a + 0.01 * (m.point(m.source(h)) - a);
  DS::Intelligent_flow_3<Mesh, DS::Constant_speed> flow(m, DS::Constant_speed(1),
                                                        DSP::target_edge_length(0.5, DSP::convergence_tolerance(0.01, CGAL::parameters::number_of_iterations(30u))));
  const auto s = flow.run();
  CHECK(!s.converged);
  CHECK(s.steps == 30);
  CHECK(s.last_time_step < 0.02 * 0.25 * 0.5); // the short edge is still there
  CHECK(s.front_change > 0.1); // the nominal step's move (a quarter of 0.6 edge), not 0.0025
  for(int i = 0; i < 100; ++i)  // the vertices moved a fifth of an edge: the relaxation collapses it
    flow.step();
  CHECK(flow.status().last_time_step > 0.1 * 0.25 * 0.5);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(!CGAL::Polygon_mesh_processing::does_self_intersect(m));
}

TEST_CASE("a merge re-extracts the surface in a box around the collision and keeps the rest of the mesh", "[intelligent_flow]")
{
  // two spheres whose facing caps grow towards each other (F = 1 in the slab |x| < 2.5, 0 outside):
  // the collision is between them, and their far sides do not move
  Mesh m;
  DS::add_seed_sphere(m, P3(-4.2, 0.1, 0.2), 3, 0.5);
  DS::add_seed_sphere(m, P3(4.2, 0.1, 0.2), 3, 0.5);
  auto slab = [](const DS::Front_point<K>& q) { return std::abs(q.position.x()) < 2.5 ? 1.0 : 0.0; };
  DS::Intelligent_flow_3<Mesh, decltype(slab)> flow(m, slab, DSP::target_edge_length(0.5));
  std::vector<P3> far_before;
  for(int i = 0; i < 200 && flow.status().re_extractions == 0; ++i) {
    far_before.clear();
    for(auto v : m.vertices())
      if(std::abs(m.point(v).x()) > 5)
        far_before.push_back(m.point(v));
    flow.step();
  }
  const DS::Intelligent_flow_status s = flow.status();
  REQUIRE(s.re_extractions == 1);
  CHECK(s.merges == 1);
  CHECK(s.local_re_extractions == 1);
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.genus == 0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  CHECK(!PMP::does_self_intersect(m));
  // the far sides are the same vertices at the same places
  std::vector<P3> far_after;
  for(auto v : m.vertices())
    if(std::abs(m.point(v).x()) > 5)
      far_after.push_back(m.point(v));
  std::sort(far_before.begin(), far_before.end());
  std::sort(far_after.begin(), far_after.end());
  CHECK(far_before.size() > 100);
  CHECK(far_after == far_before);
  // the neck is a surface near the distance of the two caps
  double neck = std::numeric_limits<double>::infinity();
  for(auto v : m.vertices())
    if(std::abs(m.point(v).x()) < 0.5)
      neck = (std::min)(neck, std::hypot(CGAL::to_double(m.point(v).y()) - 0.1, CGAL::to_double(m.point(v).z()) - 0.2));
  CHECK(neck > 0.5);
}

TEST_CASE("a component smaller than the resolution is removed and does not bound the time step", "[intelligent_flow]")
{
  // a growing sphere, and a tetrahedron of edge 0.025 (a twentieth of the target edge) that the
  // relaxation cannot collapse
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), 2, 0.5);
  const double e = 0.025;
  std::vector<Mesh::Vertex_index> t;
  for(const P3& p : {P3(5, 5, 5), P3(5 + e, 5, 5), P3(5, 5 + e, 5), P3(5, 5, 5 + e)})
    t.push_back(m.add_vertex(p));
  m.add_face(t[0], t[2], t[1]);
  m.add_face(t[0], t[1], t[3]);
  m.add_face(t[0], t[3], t[2]);
  m.add_face(t[1], t[2], t[3]);
  REQUIRE(DS::mesh_topology(m).components == 2);
  DS::Intelligent_flow_3<Mesh, DS::Constant_speed> flow(m, DS::Constant_speed(1), DSP::target_edge_length(0.5));
  flow.step();
  CHECK(flow.status().removed_specks == 1);
  CHECK(DS::mesh_topology(m).components == 1);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  flow.step();
  CHECK(flow.status().last_time_step > 0.1 * 0.25 * 0.5); // the step of the sphere's edges
  // a sphere shrinking to nothing vanishes
  Mesh s;
  DS::add_seed_sphere(s, P3(0, 0, 0), 1, 0.5);
  const auto shrunk = DS::evolve_surface(s, DS::Constant_speed(-1), DSP::target_edge_length(0.5, CGAL::parameters::number_of_iterations(1000u)));
  CHECK(shrunk.vanished);
  CHECK(shrunk.steps < 1000);
  CHECK(faces(s).empty());
}
