// Scalar-field free-form deformation: the fields (blobs against finite differences, painted values
// at the vertices), the height of a bump and the depth of a dent against a t, a handle grown by a
// tube of blobs (genus 1), the mesh quality after repeated edits, the time steps (the edges, the
// gradient, the given bounds), the session's parameters and undo, and bad input (mesh unchanged).
#include <DeformableSurface/scalar_field_deformation.h>
#include <DeformableSurface/implicit_field_3.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "test_helpers.h"
#include "../../examples/DeformableSurface/example_rays.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;

namespace {

// the unit sphere of the tests: 2562 vertices, edges from 0.053 to 0.079 (mean 0.075), all within
// the relaxation's bounds for that mean
Mesh unit_sphere()
{
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), 1, 0.08);
  return m;
}

// the intersections of the ray from `o` along the unit vector `d` with the faces of `m`, as
// distances from `o`, in increasing order
std::vector<double> ray_crossings(const Mesh& m, const P3& o, const V3& d)
{
  std::vector<double> out;
  for(double l : ds_example::line_crossings(m, o, d))
    if(l > 0)
      out.push_back(l);
  return out;
}

// the farthest of them; -1 if none
double ray_extent(const Mesh& m, const P3& o, const V3& d)
{
  const std::vector<double> c = ray_crossings(m, o, d);
  return c.empty() ? -1 : c.back();
}

// the points of the vertices of `m`, sorted (a restored copy may list them in another order)
std::vector<P3> sorted_positions(const Mesh& m)
{
  std::vector<P3> p = ds_test::positions(m);
  std::sort(p.begin(), p.end());
  return p;
}

double radius(const P3& p) { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())); }

// the mean edge length of m (the default target edge length)
double ds_test_mean_edge(const Mesh& m)
{
  double sum = 0;
  for(auto e : m.edges())
    sum += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return sum / double(m.number_of_edges());
}

// the shortest edge at each vertex of m, at most `longest`
std::vector<double> shortest_edges(const Mesh& m, double longest)
{
  std::vector<double> l;
  for(auto v : m.vertices()) {
    double e = longest;
    for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
      e = (std::min)(e, std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(v))));
    l.push_back(e);
  }
  return l;
}

// what every deformed mesh must be
void check_sound(const Mesh& m)
{
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  CHECK(CGAL::is_triangle_mesh(m));
  CHECK(!PMP::does_self_intersect(m));
}

// the height z(t) of the surface point on the axis of a blob centred on the axis at z = zc, from
// z(0) = z0: dz/dt = a exp(-(z - zc)^2 / (2 s^2)) (the normal is the axis), by RK4
double axis_height(double z0, double zc, double a, double s, double t)
{
  auto f = [&](double z) { return a * std::exp(-(z - zc) * (z - zc) / (2 * s * s)); };
  const int n = 10000;
  const double h = t / n;
  double z = z0;
  for(int i = 0; i < n; ++i) {
    const double k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return z;
}

// a visitor that counts, records the times and the planned steps, and stops after `stop` steps
struct Counting_visitor
{
  std::size_t steps = 0, stop = 0, topology_changes = 0, finished = 0;
  double last_time = 0;
  std::vector<double> times;            // the time after each step
  std::vector<std::size_t> planned;     // the steps planned after each step
  bool operator()(const DS::Step_report& r)
  {
    ++steps;
    last_time = r.time;
    times.push_back(r.time);
    planned.push_back(r.maximum_iterations);
    return stop == 0 || steps < stop;
  }
  // the time steps, from the times
  std::vector<double> time_steps() const
  {
    std::vector<double> dt;
    for(std::size_t i = 0; i < times.size(); ++i)
      dt.push_back(times[i] - (i == 0 ? 0.0 : times[i - 1]));
    return dt;
  }
  double sum_of_time_steps() const
  {
    double sum = 0;
    for(double d : time_steps())
      sum += d;
    return sum;
  }
  void on_topology_change(const DS::Step_report&) { ++topology_changes; }
  void on_finish(const DS::Step_report&) { ++finished; }
};

} // namespace

TEST_CASE("Gaussian_blobs_3: the value is the sum of the blobs, the gradient matches finite differences", "[scalar_field_deformation]")
{
  DS::Gaussian_blobs_3<K> blobs;
  CHECK(blobs.value(P3(1, 2, 3)) == 0);
  blobs.add_blob(P3(0.1, 0.2, 0.3), 1.5, 0.4);
  blobs.add_blob(P3(-0.5, 0.4, 0.0), -0.7, 0.25);
  blobs.add_blob(P3(0.3, -0.6, 0.5), 0.2, 1.1);
  REQUIRE(blobs.number_of_blobs() == 3);
  CHECK(blobs.upper_bound() == Approx(2.4));
  // at a centre: its amplitude plus the tails of the others
  const P3 c(0.1, 0.2, 0.3);
  const double tails = -0.7 * std::exp(-CGAL::squared_distance(c, P3(-0.5, 0.4, 0.0)) / (2 * 0.0625)) +
                       0.2 * std::exp(-CGAL::squared_distance(c, P3(0.3, -0.6, 0.5)) / (2 * 1.21));
  CHECK(blobs.value(c) == Approx(1.5 + tails).epsilon(1e-14));
  const double e = 1e-6;
  for(const P3& p : {P3(0, 0, 0), P3(0.3, 0.1, -0.2), P3(-0.4, 0.5, 0.1), P3(1.0, -0.3, 0.7), P3(0.11, 0.19, 0.33)}) {
    const V3 g = blobs.gradient(p);
    for(int k = 0; k < 3; ++k) {
      const V3 d(k == 0 ? e : 0, k == 1 ? e : 0, k == 2 ? e : 0);
      const double fd = (blobs.value(p + d) - blobs.value(p - d)) / (2 * e);
      CHECK(g[k] == Approx(fd).margin(1e-8));
    }
  }
}

TEST_CASE("Gaussian_blobs_3: a tube is the amplitude along a straight polyline, half at its ends, a Gaussian across", "[scalar_field_deformation]")
{
  DS::Gaussian_blobs_3<K> tube;
  const std::vector<P3> line = {P3(0, 0, 0), P3(0.7, 0, 0), P3(2, 0, 0)}; // two collinear segments
  const std::size_t n = tube.add_tube(line, 0.8, 0.1);
  CHECK(n == 41); // steps of 0.05 along a length of 2
  CHECK(tube.number_of_blobs() == 41);
  // farther than 7 widths from the ends (the tail beyond an end is erfc(7 / sqrt(2)) / 2 = 1e-12)
  for(double x : {0.7, 1.0, 1.234, 1.3})
    CHECK(tube.value(P3(x, 0, 0)) == Approx(0.8).epsilon(1e-11));
  // 5 widths from an end: the Gaussian's tail beyond it is missing (within the trapezoidal rule's end correction)
  CHECK(tube.value(P3(0.5, 0, 0)) == Approx(0.8 * (1 - std::erfc(5 / std::sqrt(2.0)) / 2)).epsilon(1e-6));
  CHECK(tube.value(P3(0, 0, 0)) == Approx(0.4).epsilon(1e-9));
  CHECK(tube.value(P3(2, 0, 0)) == Approx(0.4).epsilon(1e-9));
  CHECK(tube.value(P3(1, 0.1, 0)) == Approx(0.8 * std::exp(-0.5)).epsilon(1e-9));
  CHECK(tube.value(P3(1, 0.12, 0.16)) == Approx(0.8 * std::exp(-2.0)).epsilon(1e-9));
  CHECK(tube.gradient(P3(1, 0, 0.1)).z() == Approx(-0.8 * std::exp(-0.5) / 0.1).epsilon(1e-9));
  // bad blobs and tubes add nothing
  CHECK_THROWS_WITH(tube.add_blob(P3(0, 0, 0), 1, 0), Catch::Contains("width"));
  CHECK_THROWS_WITH(tube.add_blob(P3(0, 0, 0), std::numeric_limits<double>::quiet_NaN(), 1), Catch::Contains("amplitude"));
  CHECK_THROWS_WITH(tube.add_blob(P3(std::numeric_limits<double>::infinity(), 0, 0), 1, 1), Catch::Contains("centre"));
  CHECK_THROWS_WITH(tube.add_tube(std::vector<P3>{P3(0, 0, 0)}, 1, 1), Catch::Contains("two points"));
  CHECK_THROWS_WITH(tube.add_tube(std::vector<P3>{P3(1, 1, 1), P3(1, 1, 1)}, 1, 1), Catch::Contains("zero length"));
  CHECK_THROWS_WITH(tube.add_tube(line, 1, -1), Catch::Contains("width"));
  CHECK(tube.number_of_blobs() == 41);
  tube.clear();
  CHECK(tube.number_of_blobs() == 0);
}

TEST_CASE("Scalar_field_speed: F = s f + c H, with its terms", "[scalar_field_deformation]")
{
  DS::Gaussian_blobs_3<K> blobs;
  blobs.add_blob(P3(0, 0, 1), 2, 0.5);
  const DS::Scalar_field_speed<DS::Gaussian_blobs_3<K> > speed(blobs, 0.5, 0.1);
  DS::Front_point<K> q;
  q.position = P3(0, 0.5, 1);
  q.normal = V3(0, 1, 0);
  q.curvature = -1;
  const double f = 2 * std::exp(-0.5);
  CHECK(speed(q) == Approx(0.5 * f - 0.1));
  const auto t = speed.terms(q);
  CHECK(t.propagation == Approx(0.5 * f));
  CHECK(t.curvature_weight == 0.1);
  CHECK(t.advection == CGAL::NULL_VECTOR);
  // any implicit field works as f
  const auto plane = DS::make_implicit_field<K>([](const P3& p) { return p.z(); });
  const auto by_height = DS::make_scalar_field_speed(plane, 2.0);
  CHECK(by_height(q) == Approx(2.0));
  CHECK_THROWS_WITH(DS::make_scalar_field_speed(blobs, 1.0, -0.1), Catch::Contains("curvature_weight"));
  CHECK_THROWS_WITH(DS::make_scalar_field_speed(blobs, std::numeric_limits<double>::infinity()), Catch::Contains("scale"));
}

TEST_CASE("a blob of amplitude a applied for a time t raises a bump of height a t; a negative one digs a dent; far away nothing moves", "[scalar_field_deformation]")
{
  const double s = 0.3, t = 0.1;
  for(const double a : {1.0, -1.0}) {
    INFO("amplitude " << a);
    Mesh m = unit_sphere();
    DS::Gaussian_blobs_3<K> blobs;
    blobs.add_blob(P3(0, 0, 1), a, s);
    Counting_visitor visitor;
    const DS::Scalar_field_deformation_status st =
      DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(t, CGAL::parameters::visitor(std::ref(visitor))));
    // the stable step: cfl 0.6 h / max |F| = 0.25 * 0.6 * 0.0752 / 1 = 0.0113: 9 equal steps
    CHECK(st.steps == 9);
    CHECK(st.last_time_step == Approx(t / 9).epsilon(1e-14));
    CHECK(st.replans == 0);
    CHECK(visitor.steps == 9);
    CHECK(visitor.finished == 1);
    // the time: nine equal steps adding up to t (the reports carry the sum of the steps)
    for(double dt : visitor.time_steps())
      CHECK(dt == Approx(t / 9).epsilon(1e-12));
    CHECK(visitor.last_time == st.time);
    CHECK(visitor.sum_of_time_steps() == Approx(t).epsilon(1e-12));
    CHECK(st.time == Approx(t).epsilon(1e-12));
    CHECK(st.merges == 0);
    CHECK(st.genus == 0);
    CHECK(st.components == 1);
    // the displacement of the surface point under the centre, along the normal (the z axis)
    const double height = ray_extent(m, P3(0, 0, 0), V3(0, 0, 1)) - 1;
    CHECK(height == Approx(a * t).epsilon(0.05));
    // and to higher order: the top moves along the axis at a exp(-z^2 / (2 s^2)) (1.8% less than
    // a t; the steps are second order in dt)
    CHECK(height == Approx(axis_height(0, 0, a, s, t)).epsilon(0.002));
    // far from the blob (beyond 5 widths: exp(-12.5) a t = 4e-7) the vertices do not move
    double far_move = 0;
    std::size_t far = 0;
    for(auto v : m.vertices())
      if(CGAL::squared_distance(m.point(v), P3(0, 0, 1)) > 1.5 * 1.5) {
        far_move = (std::max)(far_move, std::abs(radius(m.point(v)) - 1));
        ++far;
      }
    CHECK(far > 600);
    CHECK(far_move < 1e-6);
    check_sound(m);
    CHECK(st.small_angle_fraction == 0);
    CHECK(st.minimum_angle > 45);
  }
}

TEST_CASE("the time is exact when the speed grows on the way: the remaining time is replanned", "[scalar_field_deformation]")
{
  // a dent whose centre is 0.4 inside the surface: the surface moves in towards the centre, where
  // the field is 3.6 times stronger than at the start
  const double s = 0.25, a = -1, t = 0.4;
  Mesh m = unit_sphere();
  DS::Gaussian_blobs_3<K> blobs;
  blobs.add_blob(P3(0, 0, 0.6), a, s);
  Counting_visitor visitor;
  const DS::Scalar_field_deformation_status st =
    DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(t, CGAL::parameters::visitor(std::ref(visitor))));
  CHECK(st.replans >= 1);
  CHECK(st.time == Approx(t).epsilon(1e-12));
  // the steps shortened on the way (not longer than the first), adding up to t
  REQUIRE(visitor.steps == st.steps);
  const std::vector<double> dts = visitor.time_steps();
  CHECK(dts.back() < 0.7 * dts.front());
  for(double dt : dts)
    CHECK(dt <= dts.front() * (1 + 1e-12));
  CHECK(visitor.sum_of_time_steps() == Approx(t).epsilon(1e-12));
  CHECK(visitor.planned.back() == st.steps);
  CHECK(visitor.planned.front() < st.steps);
  const double depth = 1 - ray_extent(m, P3(0, 0, 0), V3(0, 0, 1));
  const double expected = 1 - axis_height(1, 0.6, a, s, t);
  INFO("depth " << depth << ", expected " << expected);
  CHECK(expected > 0.15);
  CHECK(depth == Approx(expected).epsilon(0.01)); // the midpoint rule: 0.14% (explicit Euler: 5%)
  check_sound(m);
}

TEST_CASE("a tube of blobs along an arc joining two points of a sphere grows a handle: genus 1", "[scalar_field_deformation]")
{
  // the arc: a circle of radius 0.6 about the north pole, in the plane y = 0, from where it meets
  // the sphere on one side over the top to where it meets it on the other (length 2.25); the two
  // fingers that grow from its ends meet over the top
  Mesh m = unit_sphere();
  const double rho = 0.6, z = 1 - rho * rho / 2, x = std::sqrt(1 - z * z);
  const double from = std::atan2(z - 1, x), to = CGAL_PI - from;
  std::vector<P3> arc;
  for(int i = 0; i <= 80; ++i) {
    const double phi = from + (to - from) * i / 80;
    arc.push_back(P3(rho * std::cos(phi), 0, 1 + rho * std::sin(phi)));
  }
  CHECK(radius(arc.front()) == Approx(1));
  CHECK(radius(arc.back()) == Approx(1));
  DS::Gaussian_blobs_3<K> tube;
  tube.add_tube(arc, 1.0, 0.12);
  Counting_visitor visitor;
  const DS::Scalar_field_deformation_status st =
    DS::deform_by_scalar_field(m, tube, DSP::evolution_time(1.3, CGAL::parameters::visitor(std::ref(visitor))));
  CHECK(st.merges == 1);
  CHECK(visitor.topology_changes == 1);
  CHECK(st.genus == 1);
  CHECK(st.components == 1);
  const DS::Mesh_topology topology = DS::mesh_topology(m);
  CHECK(topology.genus == 1);
  CHECK(topology.boundary_loops == 0);
  check_sound(m);
  // the handle passes over the top with the hole under it: the ray up from the centre leaves the
  // sphere at the pole, enters the handle under the arc and leaves it above
  const std::vector<double> up = ray_crossings(m, P3(0, 0, 0), V3(0, 0, 1));
  REQUIRE(up.size() == 3);
  CHECK(up[0] == Approx(1).margin(1e-4));
  CHECK(up[1] > 1 + rho - 0.3);
  CHECK(up[1] < 1 + rho);
  CHECK(up[2] > 1 + rho);
  // and the pole under it did not move
  double pole = std::numeric_limits<double>::infinity();
  for(auto v : m.vertices())
    if(m.point(v).z() > 0 && std::hypot(m.point(v).x(), m.point(v).y()) < 0.05)
      pole = (std::min)(pole, m.point(v).z());
  CHECK(pole == Approx(1).margin(1e-4));
  CHECK(st.small_angle_fraction <= 0.05);
}

TEST_CASE("five bumps and dents in sequence keep the mesh valid, closed, free of self-intersections and well shaped", "[scalar_field_deformation]")
{
  Mesh m = unit_sphere();
  DS::Shape_design_3<Mesh> design(m);
  CHECK(design.target_edge_length() == Approx(0.0752).epsilon(0.01));
  struct Edit
  {
    P3 centre;
    double amplitude, width, time;
  };
  const std::vector<Edit> edits = {{P3(0, 0, 1), 1, 0.3, 0.3},          {P3(1, 0, 0), -1, 0.3, 0.25},
                                   {P3(0, 0, 1.2), -1, 0.15, 0.1},      {P3(0, -1, 0), 1.5, 0.2, 0.2},
                                   {P3(0.6, 0, 0.8), 1, 0.25, 0.2}};
  std::vector<P3> before_last;
  for(std::size_t i = 0; i < edits.size(); ++i) {
    INFO("edit " << i);
    if(i + 1 == edits.size())
      before_last = sorted_positions(m);
    DS::Gaussian_blobs_3<K> blob;
    blob.add_blob(edits[i].centre, edits[i].amplitude, edits[i].width);
    const DS::Scalar_field_deformation_status st = design.apply(blob, edits[i].time);
    CHECK(st.time == Approx(edits[i].time).epsilon(1e-12));
    check_sound(m);
    CHECK(st.genus == 0);
    CHECK(st.small_angle_fraction <= 0.05);
    CHECK(st.minimum_angle > 15);
  }
  REQUIRE(design.number_of_edits() == 5);
  CHECK(design.history()[3].time == Approx(0.2).epsilon(1e-12));
  CHECK(design.number_of_undoable_edits() == 5);
  // the first bump (0.3 high to first order) is still there, with the dent of the third edit in it
  CHECK(ray_extent(m, P3(0, 0, 0), V3(1, 0, 0)) < 1 - 0.2);
  CHECK(ray_extent(m, P3(0, 0, 0), V3(0, -1, 0)) > 1 + 0.2);
  // undo restores the mesh before the last edit
  CHECK(design.undo());
  CHECK(design.number_of_edits() == 4);
  CHECK(sorted_positions(m) == before_last);
  const DS::Triangle_angle_quality q = DS::triangle_angle_quality(m);
  CHECK(q.triangles == m.number_of_faces());
  CHECK(q.small_angle_fraction <= 0.05);
  // a failed edit changes nothing and records nothing
  DS::Gaussian_blobs_3<K> blob;
  blob.add_blob(P3(0, 0, 1), 1, 0.3);
  CHECK_THROWS_WITH(design.apply(blob, 0), Catch::Contains("evolution_time"));
  CHECK(design.number_of_edits() == 4);
  CHECK(sorted_positions(m) == before_last);
  while(design.undo()) {}
  CHECK(m.number_of_vertices() == 2562);
  CHECK(!design.undo());
}

TEST_CASE("the painted field interpolates the painted values at the vertices and across the faces", "[scalar_field_deformation]")
{
  Mesh painted = unit_sphere();
  auto values = painted.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  for(auto v : painted.vertices()) {
    const P3& p = painted.point(v);
    values[v] = std::sin(3 * p.x()) + p.y() * p.z() + 2;
  }
  const DS::Painted_surface_field_3<Mesh, decltype(values)> field(painted, values);
  CHECK(field.number_of_triangles() == 5120);
  CHECK(field.transition_width() == 0);
  for(auto v : painted.vertices())
    CHECK(field.value(painted.point(v)) == Approx(values[v]).margin(1e-12));
  // at the centroid of a face: the mean of its corners; along the normal outside: the same value
  for(auto f : painted.faces()) {
    double mean = 0;
    V3 centroid = CGAL::NULL_VECTOR;
    for(auto v : CGAL::vertices_around_face(painted.halfedge(f), painted)) {
      mean += values[v] / 3;
      centroid = centroid + (painted.point(v) - CGAL::ORIGIN) / 3;
    }
    const P3 c = CGAL::ORIGIN + centroid;
    CHECK(field.value(c) == Approx(mean).margin(1e-12));
    const V3 n = PMP::compute_face_normal(f, painted);
    CHECK(field.value(c + 0.03 * n) == Approx(mean).margin(1e-12));
    if(f.idx() > 50)
      break;
  }
  // a falloff of width w: the value times exp(-d^2 / (2 w^2))
  const DS::Painted_surface_field_3<Mesh, decltype(values)> soft(painted, values, DSP::transition_width(0.2));
  const auto v0 = *painted.vertices().begin();
  const P3 p0 = painted.point(v0);
  CHECK(soft.value(CGAL::ORIGIN + 1.1 * (p0 - CGAL::ORIGIN)) == Approx(values[v0] * std::exp(-0.01 / 0.08)).epsilon(1e-9));
  CHECK(soft.closest_point(CGAL::ORIGIN + 1.1 * (p0 - CGAL::ORIGIN)) == p0);

  // the gradient of a linear painting of a flat sheet: the painting's slope in the sheet's plane,
  // 0 across it (no falloff)
  Mesh sheet = ds_test::unit_square_sheet<Mesh>(11);
  auto linear = sheet.add_property_map<Mesh::Vertex_index, double>("v:linear", 0).first;
  for(auto v : sheet.vertices())
    linear[v] = 2 * sheet.point(v).x() - 3 * sheet.point(v).y();
  const DS::Painted_surface_field_3<Mesh, decltype(linear)> slope(sheet, linear);
  const V3 g = slope.gradient(P3(0.43, 0.61, 0.2));
  CHECK(g.x() == Approx(2).epsilon(1e-6));
  CHECK(g.y() == Approx(-3).epsilon(1e-6));
  CHECK(g.z() == Approx(0).margin(1e-9));
  CHECK(slope.value(P3(0.43, 0.61, -0.3)) == Approx(2 * 0.43 - 3 * 0.61).epsilon(1e-12));
}

TEST_CASE("a painted patch raises only that patch", "[scalar_field_deformation]")
{
  // 1 painted on the cap z > 0.8 of the sphere, 0 elsewhere; the field of a copy (the reference
  // stays while the mesh moves)
  Mesh m = unit_sphere();
  auto paint = m.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  for(auto v : m.vertices())
    paint[v] = m.point(v).z() > 0.8 ? 1 : 0;
  const DS::Painted_surface_field_3<Mesh, decltype(paint)> field(m, paint);
  const double t = 0.12;
  const DS::Scalar_field_deformation_status st = DS::deform_by_scalar_field(m, field, DSP::evolution_time(t));
  CHECK(st.time == Approx(t).epsilon(1e-12));
  check_sound(m);
  // the cap rose by t (inside it, the painted value is 1 wherever the surface is)
  for(const V3& d : {V3(0, 0, 1), V3(0.3, 0, 0.954), V3(0, -0.3, 0.954)}) {
    const V3 u = d / std::sqrt(d.squared_length());
    CHECK(ray_extent(m, P3(0, 0, 0), u) - 1 == Approx(t).epsilon(0.03));
  }
  // outside the cap and the faces around its rim, nothing moved at all
  std::size_t still = 0;
  for(auto v : m.vertices())
    if(m.point(v).z() < 0.7) {
      CHECK(std::abs(radius(m.point(v)) - 1) < 1e-12);
      ++still;
    }
  CHECK(still > 2000);
}

TEST_CASE("the result does not depend on the concurrency tag", "[scalar_field_deformation]")
{
  auto run = [](auto tag) {
    Mesh m = unit_sphere();
    DS::Gaussian_blobs_3<K> blobs;
    blobs.add_blob(P3(0.2, 0.1, 1), 1.0, 0.25);
    blobs.add_blob(P3(-1, 0, 0), -0.5, 0.3);
    DS::deform_by_scalar_field<decltype(tag)>(m, blobs, DSP::evolution_time(0.2, DSP::curvature_weight(0.01)));
    return ds_test::positions(m);
  };
  CHECK(run(CGAL::Sequential_tag()) == run(CGAL::Parallel_tag()));
}

TEST_CASE("a visitor can stop the deformation; the curvature term smooths", "[scalar_field_deformation]")
{
  Mesh m = unit_sphere();
  DS::Gaussian_blobs_3<K> blobs;
  blobs.add_blob(P3(0, 0, 1), 1, 0.3);
  Counting_visitor stop_after_3;
  stop_after_3.stop = 3;
  const auto st = DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, CGAL::parameters::visitor(std::ref(stop_after_3))));
  CHECK(st.cancelled);
  CHECK(st.steps == 3);
  CHECK(stop_after_3.steps == 3);
  CHECK(stop_after_3.finished == 1);
  CHECK(st.time == Approx(3 * 0.1 / 9).epsilon(1e-12));
  // the mesh deformed until then replaced the input: the top rose by about 3/9 of a t
  CHECK(ray_extent(m, P3(0, 0, 0), V3(0, 0, 1)) - 1 == Approx(0.1 / 3).epsilon(0.05));
  // with a smoothing weight c, the sphere away from the blob shrinks as dr/dt = -c / r
  Mesh smooth = unit_sphere();
  const double c = 0.05, t = 0.2;
  Counting_visitor semi_visitor;
  const auto ss = DS::deform_by_scalar_field(smooth, blobs, DSP::evolution_time(t, DSP::curvature_weight(c, CGAL::parameters::visitor(std::ref(semi_visitor)))));
  CHECK(ss.time == Approx(t).epsilon(1e-12));
  const double r = ray_extent(smooth, P3(0, 0, 0), V3(0, 0, -1));
  CHECK(r == Approx(std::sqrt(1 - 2 * c * t)).epsilon(0.0005)); // a move of 0.01, within 5%
  check_sound(smooth);
  // the same with an explicit curvature term: the step is bounded by cfl l^2 / c, with l the
  // shortest edge of the relaxation (0.6 h = 0.0451; the sphere's edges are longer): 0.01018, so
  // 20 steps for t = 0.2 (the field alone, semi-implicit: 0.95 at the most, 17 steps)
  Mesh explicit_smooth = unit_sphere();
  Counting_visitor explicit_visitor;
  const double l = 0.6 * ds_test_mean_edge(explicit_smooth);
  const auto es = DS::deform_by_scalar_field(
    explicit_smooth, blobs,
    DSP::evolution_time(t, DSP::curvature_weight(c, DSP::semi_implicit(false, CGAL::parameters::visitor(std::ref(explicit_visitor))))));
  CHECK(explicit_visitor.planned.front() == std::size_t(std::ceil(t / (0.25 * l * l / c))));
  CHECK(explicit_visitor.planned.front() == 20);
  CHECK(semi_visitor.planned.front() < 20);
  CHECK(es.time == Approx(t).epsilon(1e-12));
  CHECK(ray_extent(explicit_smooth, P3(0, 0, 0), V3(0, 0, -1)) == Approx(std::sqrt(1 - 2 * c * t)).epsilon(0.0005));
  CHECK(ray_extent(explicit_smooth, P3(0, 0, 0), V3(0, 0, 1)) == Approx(ray_extent(smooth, P3(0, 0, 0), V3(0, 0, 1))).epsilon(0.01));
  check_sound(explicit_smooth);
}

TEST_CASE("bad input gives clear errors and leaves the mesh unchanged", "[scalar_field_deformation]")
{
  Mesh m = unit_sphere();
  const std::vector<P3> original = ds_test::positions(m), sorted_original = sorted_positions(m);
  DS::Gaussian_blobs_3<K> blobs;
  blobs.add_blob(P3(0, 0, 1), 1, 0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs), Catch::Contains("'evolution_time' is required"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.0)), Catch::Contains("evolution_time"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(-1.0)), Catch::Contains("evolution_time"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(nan)), Catch::Contains("evolution_time"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, DSP::curvature_weight(-0.1))),
                    Catch::Contains("curvature_weight"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, DSP::velocity(nan))), Catch::Contains("velocity"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, DSP::target_edge_length(-0.1))),
                    Catch::Contains("target_edge_length"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, DSP::cfl_number(1.5))), Catch::Contains("cfl_number"));
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1, CGAL::parameters::number_of_iterations(5u))),
                    Catch::Contains("number_of_iterations"));
  CHECK(ds_test::positions(m) == original);

  Mesh empty;
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(empty, blobs, DSP::evolution_time(0.1)), Catch::Contains("empty"));
  Mesh open = ds_test::hemisphere<K>(4, 12, 1);
  const std::vector<P3> open_points = ds_test::positions(open);
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(open, blobs, DSP::evolution_time(0.1)), Catch::Contains("closed"));
  CHECK(ds_test::positions(open) == open_points);
  CHECK_THROWS_WITH(DS::Shape_design_3<Mesh>(open), Catch::Contains("closed"));

  // a field that is not finite at a vertex: found before anything moves
  const auto holed = DS::make_implicit_field<K>([](const P3& p) { return p.z() > 0.95 ? std::numeric_limits<double>::quiet_NaN() : 1.0; });
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, holed, DSP::evolution_time(0.1)), Catch::Contains("not finite at the vertex"));
  CHECK(ds_test::positions(m) == original);
  // a field that is not finite where the surface goes: found on the way; the mesh is not touched
  // (the same vertices in the same order, and a property map that the caller holds stays)
  auto mark = m.add_property_map<Mesh::Vertex_index, int>("v:mark", 0).first;
  for(auto v : m.vertices())
    mark[v] = int(v.idx()) * 7 + 1;
  const auto ceiling = DS::make_implicit_field<K>([&](const P3& p) {
    return p.z() > 1.04 ? std::numeric_limits<double>::quiet_NaN() : double(blobs.value(p));
  });
  CHECK_THROWS_AS(DS::deform_by_scalar_field(m, ceiling, DSP::evolution_time(0.1)), std::runtime_error);
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, ceiling, DSP::evolution_time(0.1)), Catch::Contains("not finite"));
  CHECK(ds_test::positions(m) == original);
  CHECK(m.number_of_faces() == 5120);
  REQUIRE(m.property_map<Mesh::Vertex_index, int>("v:mark").second);
  bool marks_kept = true;
  for(auto v : m.vertices())
    marks_kept = marks_kept && mark[v] == int(v.idx()) * 7 + 1;
  CHECK(marks_kept);
  check_sound(m);
  // a replan beyond number_of_iterations: the dent that deepens into a stronger field, allowed only
  // the steps of its first plan
  DS::Gaussian_blobs_3<K> deep;
  deep.add_blob(P3(0, 0, 0.6), -1, 0.25);
  Counting_visitor first_plan;
  first_plan.stop = 1;
  {
    Mesh probe = unit_sphere();
    DS::deform_by_scalar_field(probe, deep, DSP::evolution_time(0.4, CGAL::parameters::visitor(std::ref(first_plan))));
  }
  REQUIRE(first_plan.planned.size() == 1);
  const unsigned allowed = unsigned(first_plan.planned.front());
  CHECK_THROWS_AS(DS::deform_by_scalar_field(m, deep, DSP::evolution_time(0.4, CGAL::parameters::number_of_iterations(allowed))),
                  std::runtime_error);
  CHECK_THROWS_WITH(DS::deform_by_scalar_field(m, deep, DSP::evolution_time(0.4, CGAL::parameters::number_of_iterations(allowed))),
                    Catch::Contains("grew on the way"));
  CHECK(ds_test::positions(m) == original);
  for(auto v : m.vertices())
    marks_kept = marks_kept && mark[v] == int(v.idx()) * 7 + 1;
  CHECK(marks_kept);
  // and a session's failed edit keeps it too
  DS::Shape_design_3<Mesh> session(m);
  CHECK_THROWS_AS(session.apply(ceiling, 0.1), std::runtime_error);
  CHECK(session.number_of_edits() == 0);
  CHECK(ds_test::positions(m) == original);
  for(auto v : m.vertices())
    marks_kept = marks_kept && mark[v] == int(v.idx()) * 7 + 1;
  CHECK(marks_kept);
  // a successful deformation is as if in place: the caller's property map stays the same map, and
  // its values stay with the vertices that the flow kept (those far from the blob, which did not
  // move, keep the value of their place); new vertices get its default value
  Mesh other = unit_sphere();
  const P3 unset(9, 9, 9);
  auto origin = other.add_property_map<Mesh::Vertex_index, P3>("v:origin", unset).first;
  for(auto v : other.vertices())
    origin[v] = other.point(v);
  const std::size_t before_vertices = other.number_of_vertices();
  DS::deform_by_scalar_field(other, blobs, DSP::evolution_time(0.2));
  REQUIRE(other.property_map<Mesh::Vertex_index, P3>("v:origin").second);
  std::size_t far_kept = 0, far = 0, fresh = 0;
  for(auto v : other.vertices()) {
    if(other.point(v).z() < 0) {
      ++far;
      far_kept += CGAL::squared_distance(origin[v], other.point(v)) < 1e-8 ? 1 : 0;
    }
    fresh += origin[v] == unset ? 1 : 0;
  }
  CHECK(far > 1000);
  CHECK(far_kept == far);
  CHECK(other.number_of_vertices() > before_vertices); // the bump's faces were split
  CHECK(fresh > 0);
  (void)sorted_original;

  // the painted field's input
  auto paint = m.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  using Painted = DS::Painted_surface_field_3<Mesh, decltype(paint)>;
  CHECK_THROWS_WITH(Painted(m, paint, DSP::transition_width(-1.0)), Catch::Contains("transition_width"));
  paint[*m.vertices().begin()] = nan;
  CHECK_THROWS_WITH(Painted(m, paint), Catch::Contains("not finite"));
  auto empty_paint = empty.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  CHECK_THROWS_WITH(Painted(empty, empty_paint), Catch::Contains("empty"));
}

TEST_CASE("the deformation works with a Simple_cartesian kernel", "[scalar_field_deformation]")
{
  using SK = CGAL::Simple_cartesian<double>;
  using SMesh = CGAL::Surface_mesh<SK::Point_3>;
  SMesh m;
  DS::add_seed_sphere(m, SK::Point_3(0, 0, 0), 1, 0.08);
  DS::Gaussian_blobs_3<SK> blobs;
  blobs.add_blob(SK::Point_3(1, 0, 0), 1, 0.3);
  const auto st = DS::deform_by_scalar_field(m, blobs, DSP::evolution_time(0.1));
  CHECK(st.time == Approx(0.1).epsilon(1e-12));
  double x = 0;
  for(auto v : m.vertices())
    x = (std::max)(x, m.point(v).x());
  CHECK(x - 1 == Approx(0.1).epsilon(0.05));
}

TEST_CASE("Gaussian_blobs_3: blobs beyond 8 widths are left out, many blobs are found through a grid", "[scalar_field_deformation]")
{
  // 60 blobs (indexed) of two widths, against the sum over every blob within 8 of its widths
  DS::Gaussian_blobs_3<K> many;
  std::vector<DS::Gaussian_blobs_3<K>::Blob> list;
  for(int i = 0; i < 60; ++i) {
    const P3 c(std::cos(0.37 * i) * (1 + 0.01 * i), std::sin(0.61 * i), 0.05 * i - 1.5);
    const double a = i % 3 == 0 ? -0.8 : 1.1, w = i % 2 == 0 ? 0.05 : 0.2;
    many.add_blob(c, a, w);
    list.push_back({c, a, w});
  }
  const auto brute = [&](const P3& p, bool cut) {
    double f = 0;
    V3 g = CGAL::NULL_VECTOR;
    for(const auto& b : list) {
      const double d2 = CGAL::squared_distance(p, b.centre);
      if(cut && d2 > 64 * b.width * b.width)
        continue;
      const double e = b.amplitude * std::exp(-d2 / (2 * b.width * b.width));
      f += e;
      g = g - (e / (b.width * b.width)) * (p - b.centre);
    }
    return std::make_pair(f, g);
  };
  std::size_t compared = 0;
  for(int i = 0; i < 200; ++i) {
    const P3 p(std::sin(1.3 * i) * 1.2, std::cos(0.7 * i) * 1.1, 0.016 * i - 1.6);
    const auto expected = brute(p, true), uncut = brute(p, false);
    CHECK(many.value(p) == Approx(expected.first).margin(1e-14));
    CHECK(many.value(p) == Approx(uncut.first).margin(1e-12)); // the cut-off changes the sum by less than 1.3e-14 per blob
    const V3 g = many.gradient(p);
    CHECK(std::sqrt((g - expected.second).squared_length()) < 1e-12);
    compared += std::abs(expected.first) > 1e-3 ? 1 : 0;
  }
  CHECK(compared > 50);
  // 8 widths from the only blob in reach: the Gaussian's value; just beyond: nothing
  DS::Gaussian_blobs_3<K> one;
  one.add_blob(P3(0, 0, 0), 2, 0.1);
  CHECK(one.value(P3(0.799, 0, 0)) == Approx(2 * std::exp(-0.799 * 0.799 / 0.02)).epsilon(1e-12));
  CHECK(one.value(P3(0.801, 0, 0)) == 0);
  CHECK(many.value(P3(30, 0, 0)) == 0);
  CHECK(many.gradient(P3(30, 0, 0)) == CGAL::NULL_VECTOR);
  // a copy evaluates the same, and clear() empties the grid too
  const DS::Gaussian_blobs_3<K> copy = many;
  CHECK(copy.value(P3(0.3, 0.2, -0.4)) == many.value(P3(0.3, 0.2, -0.4)));
  many.clear();
  CHECK(many.value(P3(1, 0, -1.5)) == 0);
}

TEST_CASE("Gaussian_blobs_3: a tube too long for its width is refused", "[scalar_field_deformation]")
{
  DS::Gaussian_blobs_3<K> tube;
  const std::vector<P3> line = {P3(0, 0, 0), P3(2, 0, 0)};
  // (2 / 1e-7 = 2e7 widths; 1e7 is the most, 2e7 + 1 blobs)
  CHECK_THROWS_WITH(tube.add_tube(line, 1, 1e-7), Catch::Contains("widths long"));
  CHECK_THROWS_WITH(tube.add_tube(line, 1, 1e-300), Catch::Contains("'width' is too small"));
  CHECK_THROWS_WITH(tube.add_tube(line, 1, std::numeric_limits<double>::denorm_min()), Catch::Contains("'width' is too small"));
  CHECK_THROWS_WITH(tube.add_tube(std::vector<P3>{P3(0, 0, 0), P3(1e308, 0, 0), P3(-1e308, 0, 0)}, 1, 1), Catch::Contains("widths long"));
  CHECK(tube.number_of_blobs() == 0);
  CHECK(tube.add_tube(line, 1, 2e-4) == 20001); // 1e4 widths
  CHECK(tube.value(P3(1, 0, 0)) == Approx(1).epsilon(1e-12));
}

TEST_CASE("the stable step takes the shortest edge at each vertex, not a nominal one", "[scalar_field_deformation]")
{
  // a target edge length of 0.2 on the sphere of edges 0.053 to 0.079: the relaxation's shortest
  // edge 0.6 h = 0.12 is longer than the mesh's edges; each vertex moves by at most cfl times its
  // own shortest edge
  const double t = 0.1, h = 0.2, cfl = 0.25;
  Mesh m = unit_sphere();
  DS::Gaussian_blobs_3<K> blob;
  blob.add_blob(P3(0, 0, 1), 1, 0.3);
  const std::vector<double> l = shortest_edges(m, 0.6 * h);
  double rate = 0;
  std::size_t i = 0;
  for(auto v : m.vertices())
    rate = (std::max)(rate, std::abs(blob.value(m.point(v))) / l[i++]);
  const std::size_t expected = std::size_t(std::ceil(t * rate / cfl * (1 - 1e-12)));
  Counting_visitor visitor;
  const auto st = DS::deform_by_scalar_field(m, blob, DSP::evolution_time(t, DSP::target_edge_length(h, CGAL::parameters::visitor(std::ref(visitor)))));
  REQUIRE(!visitor.planned.empty());
  CHECK(visitor.planned.front() == expected);
  CHECK(expected >= 6); // against 4 steps for moves of cfl 0.6 h
  CHECK(st.steps >= expected);
  CHECK(st.time == Approx(t).epsilon(1e-12));
  // the highest vertex rose by about a t (0.098 for the top's equation; the relaxation to the
  // coarse target collapses the edges around the top and smooths the peak: 0.090)
  double top = 0;
  for(auto v : m.vertices())
    top = (std::max)(top, m.point(v).z());
  CHECK(top - 1 > 0.085);
  CHECK(top - 1 < axis_height(0, 0, 1, 0.3, t));
  check_sound(m);

  // a given time_step bounds the step: 25 steps of 0.004
  Mesh fixed = unit_sphere();
  const auto sf = DS::deform_by_scalar_field(fixed, blob, DSP::evolution_time(t, DSP::time_step(0.004)));
  CHECK(sf.steps == 25);
  CHECK(sf.last_time_step == Approx(0.004).epsilon(1e-12));
  CHECK(ray_extent(fixed, P3(0, 0, 0), V3(0, 0, 1)) - 1 == Approx(axis_height(0, 0, 1, 0.3, t)).epsilon(0.002));
}

TEST_CASE("a replan keeps the bound of the field's gradient", "[scalar_field_deformation]")
{
  // f = 0.1 below the plane z = z1 just above the sphere, 0.1 + k (z - z1) above it: at the start
  // the gradient is 0 at every vertex, the step is cfl 0.6 h / 0.1 (two equal steps); in the first
  // step the top crosses the plane and f doubles there, so the rest is replanned; from then on a
  // vertex is above the plane, where |grad f| = k, and every step is at most 1 / k (the speed's
  // bound alone would allow 30% more)
  Mesh m = unit_sphere();
  double top = -1;
  for(auto v : m.vertices())
    top = (std::max)(top, m.point(v).z());
  const double dts = 0.25 * 0.6 * ds_test_mean_edge(m) / 0.1, k = 2.5 / dts, z1 = top + 0.64 * 0.1 * dts;
  const auto ramp = DS::make_implicit_field<K>([=](const P3& p) { return 0.1 + k * (std::max)(0.0, p.z() - z1); },
                                               [=](const P3& p) { return p.z() > z1 ? V3(0, 0, k) : V3(0, 0, 0); });
  Counting_visitor visitor;
  const auto st = DS::deform_by_scalar_field(m, ramp, DSP::evolution_time(2 * dts, CGAL::parameters::visitor(std::ref(visitor))));
  REQUIRE(visitor.planned.size() >= 3);
  CHECK(visitor.planned.front() == 2);
  CHECK(st.replans >= 1);
  const std::vector<double> dt = visitor.time_steps();
  CHECK(dt.front() == Approx(dts).epsilon(1e-9));
  for(std::size_t i = 1; i < dt.size(); ++i)
    CHECK(dt[i] <= (1 / k) * (1 + 1e-9));
  CHECK(st.time == Approx(2 * dts).epsilon(1e-12));
  check_sound(m);
}

TEST_CASE("the painted field's gradient: in a face, along an edge, at a corner, with a falloff, and bounded at a ridge", "[scalar_field_deformation]")
{
  // the linear painting 2 x - 3 y of the unit square
  Mesh sheet = ds_test::unit_square_sheet<Mesh>(11);
  auto linear = sheet.add_property_map<Mesh::Vertex_index, double>("v:linear", 0).first;
  for(auto v : sheet.vertices())
    linear[v] = 2 * sheet.point(v).x() - 3 * sheet.point(v).y();
  const DS::Painted_surface_field_3<Mesh, decltype(linear)> slope(sheet, linear);
  const auto central = [](const auto& field, const P3& p) {
    const double e = 1e-6;
    return V3((field.value(p + V3(e, 0, 0)) - field.value(p - V3(e, 0, 0))) / (2 * e),
              (field.value(p + V3(0, e, 0)) - field.value(p - V3(0, e, 0))) / (2 * e),
              (field.value(p + V3(0, 0, e)) - field.value(p - V3(0, 0, e))) / (2 * e));
  };
  const auto near = [](const V3& a, const V3& b, double tolerance) { return std::sqrt((a - b).squared_length()) < tolerance; };
  // beside the edge x = 1: the closest point moves along the edge only
  const P3 beside(1.3, 0.52, 0.2);
  CHECK(near(slope.gradient(beside), V3(0, -3, 0), 1e-9));
  CHECK(near(central(slope, beside), V3(0, -3, 0), 1e-5));
  // beyond the corner (1, 1): the closest point stays there
  CHECK(near(slope.gradient(P3(1.3, 1.2, -0.1)), CGAL::NULL_VECTOR, 1e-12));
  CHECK(near(central(slope, P3(1.3, 1.2, -0.1)), CGAL::NULL_VECTOR, 1e-6));
  // over a face, with a falloff of width 0.3: g (2, -3, 0) - v g (p - q) / w^2
  const DS::Painted_surface_field_3<Mesh, decltype(linear)> soft(sheet, linear, DSP::transition_width(0.3));
  const P3 over(0.43, 0.61, 0.2);
  const double v = 2 * 0.43 - 3 * 0.61, g = std::exp(-0.04 / 0.18);
  CHECK(soft.value(over) == Approx(v * g).epsilon(1e-12));
  CHECK(near(soft.gradient(over), V3(2 * g, -3 * g, -v * g * 0.2 / 0.09), 1e-9));
  CHECK(near(central(soft, over), soft.gradient(over), 1e-5));

  // a ridge: a box painted 1 on its top and 0 at its bottom corners; just off its centre the
  // closest face changes from the top to the bottom and the value jumps, but the gradient is that
  // of the closest face (0 on the top, where the painting is constant)
  Mesh box;
  DS::add_seed_box(box, CGAL::Bbox_3(0, 0, 0, 1, 1, 0.2), 0.25);
  auto paint = box.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  for(auto w : box.vertices())
    paint[w] = box.point(w).z() > 0.1 ? 1 : 0;
  const DS::Painted_surface_field_3<Mesh, decltype(paint)> painted(box, paint);
  CHECK(painted.value(P3(0.5, 0.5, 0.1001)) == 1);
  CHECK(painted.value(P3(0.5, 0.5, 0.0999)) == 0);
  CHECK(near(painted.gradient(P3(0.5, 0.5, 0.1001)), CGAL::NULL_VECTOR, 1e-12));
  CHECK(near(painted.gradient(P3(0.5, 0.5, 0.0999)), CGAL::NULL_VECTOR, 1e-12));
}

TEST_CASE("a painted field with a ridge through a vertex plans its steps by the painting, not by the jump", "[scalar_field_deformation]")
{
  // two sheets 0.3 above and below a vertex of the sphere near its equator, painted 1 (above) and
  // 0.5 (below): that vertex is on the ridge where the closest sheet changes; the steps are those
  // of |F| <= 1 (9 for t = 0.1), the upper half rises by t and the lower half by t / 2
  Mesh m = unit_sphere();
  double z0 = 1;
  for(auto v : m.vertices())
    if(std::abs(m.point(v).z()) < std::abs(z0))
      z0 = m.point(v).z();
  Mesh sheets;
  for(const double z : {z0 + 0.3, z0 - 0.3}) {
    Mesh s = ds_test::unit_square_sheet<Mesh>(11);
    for(auto v : s.vertices())
      s.point(v) = P3(4 * s.point(v).x() - 2, 4 * s.point(v).y() - 2, z);
    sheets.join(s);
  }
  auto paint = sheets.add_property_map<Mesh::Vertex_index, double>("v:paint", 0).first;
  for(auto v : sheets.vertices())
    paint[v] = sheets.point(v).z() > z0 ? 1 : 0.5;
  const DS::Painted_surface_field_3<Mesh, decltype(paint)> field(sheets, paint);
  Counting_visitor visitor;
  const double t = 0.1;
  const auto st = DS::deform_by_scalar_field(m, field, DSP::evolution_time(t, CGAL::parameters::visitor(std::ref(visitor))));
  REQUIRE(!visitor.planned.empty());
  CHECK(visitor.planned.front() == 9);
  CHECK(st.steps == 9);
  double upper = 0, lower = 0;
  for(auto v : m.vertices()) {
    if(m.point(v).z() > z0 + 0.3)
      upper = (std::max)(upper, std::abs(radius(m.point(v)) - 1 - t));
    if(m.point(v).z() < z0 - 0.3)
      lower = (std::max)(lower, std::abs(radius(m.point(v)) - 1 - t / 2));
  }
  CHECK(upper < 2e-3);
  CHECK(lower < 2e-3);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
}

TEST_CASE("the painted field takes the points of a given vertex_point_map, of another kernel", "[scalar_field_deformation]")
{
  using SK = CGAL::Simple_cartesian<double>;
  Mesh sheet = ds_test::unit_square_sheet<Mesh>(5);
  auto lifted = sheet.add_property_map<Mesh::Vertex_index, SK::Point_3>("v:lifted").first;
  auto values = sheet.add_property_map<Mesh::Vertex_index, double>("v:value", 0).first;
  for(auto v : sheet.vertices()) {
    lifted[v] = SK::Point_3(sheet.point(v).x(), sheet.point(v).y(), 1); // the sheet at z = 1
    values[v] = sheet.point(v).x();
  }
  using Field = DS::Painted_surface_field_3<Mesh, decltype(values), decltype(lifted)>;
  static_assert(std::is_same<Field::Point_3, SK::Point_3>::value, "the map's point type");
  const Field field(sheet, values, CGAL::parameters::vertex_point_map(lifted));
  const SK::Point_3 q = field.closest_point(SK::Point_3(0.3, 0.4, 3));
  CHECK(q.x() == Approx(0.3).epsilon(1e-12));
  CHECK(q.y() == Approx(0.4).epsilon(1e-12));
  CHECK(q.z() == Approx(1).epsilon(1e-12));
  CHECK(field.value(SK::Point_3(0.3, 0.4, 3)) == Approx(0.3).epsilon(1e-12));
  const DS::Painted_surface_field_3<Mesh, decltype(values), decltype(lifted)> soft(sheet, values,
                                                                                  DSP::transition_width(0.5, CGAL::parameters::vertex_point_map(lifted)));
  CHECK(soft.value(SK::Point_3(0.3, 0.4, 1.5)) == Approx(0.3 * std::exp(-0.5)).epsilon(1e-12));
  CHECK(soft.gradient(SK::Point_3(0.3, 0.4, 1.5)).x() == Approx(std::exp(-0.5)).epsilon(1e-9));
}

TEST_CASE("without topology changes, the fingers of a tube do not merge", "[scalar_field_deformation]")
{
  // the arc of the handle test, for a time before the fingers meet (about 1.12): no merge either
  // way; without topology changes the flow looks for no collision at all
  Mesh with = unit_sphere(), without = unit_sphere();
  const double rho = 0.6, z = 1 - rho * rho / 2, x = std::sqrt(1 - z * z);
  const double from = std::atan2(z - 1, x), to = CGAL_PI - from;
  std::vector<P3> arc;
  for(int i = 0; i <= 80; ++i) {
    const double phi = from + (to - from) * i / 80;
    arc.push_back(P3(rho * std::cos(phi), 0, 1 + rho * std::sin(phi)));
  }
  DS::Gaussian_blobs_3<K> tube;
  tube.add_tube(arc, 1.0, 0.12);
  const auto a = DS::deform_by_scalar_field(without, tube, DSP::evolution_time(0.9, DSP::topology_changes(false)));
  const auto b = DS::deform_by_scalar_field(with, tube, DSP::evolution_time(0.9));
  CHECK(a.merges == 0);
  CHECK(a.re_extractions == 0);
  CHECK(a.genus == 0);
  CHECK(b.merges == 0);
  CHECK(b.genus == 0);
  // the fingers grew alike (no collision to handle yet): the same shape
  CHECK(a.vertices == b.vertices);
  CHECK(ds_test::positions(with) == ds_test::positions(without));
  check_sound(without);
}

TEST_CASE("a session forwards its parameters, reports progress, can be cancelled and bounds its undo", "[scalar_field_deformation]")
{
  Mesh m = unit_sphere();
  DS::Gaussian_blobs_3<K> blob;
  blob.add_blob(P3(0, 0, 1), 1, 0.3);
  // a time_step, an undo depth of 2
  DS::Shape_design_3<Mesh> design(m, DSP::time_step(0.004, DSP::undo_depth(std::size_t(2))));
  const DS::Scalar_field_deformation_status first = design.apply(blob, 0.1);
  CHECK(first.steps == 25);
  CHECK(first.last_time_step == Approx(0.004).epsilon(1e-12));
  // a visitor that stops the second edit after 2 steps: recorded, cancelled
  Counting_visitor stop;
  stop.stop = 2;
  const DS::Scalar_field_deformation_status second = design.apply(blob, 0.1, CGAL::parameters::visitor(std::ref(stop)));
  CHECK(second.cancelled);
  CHECK(second.steps == 2);
  CHECK(stop.steps == 2);
  CHECK(stop.planned.front() == 25);
  CHECK(design.number_of_edits() == 2);
  const std::vector<P3> after_second = sorted_positions(m), positions_after_second = ds_test::positions(m);
  auto height = m.add_property_map<Mesh::Vertex_index, double>("v:height", 0).first;
  for(auto v : m.vertices())
    height[v] = m.point(v).z();
  DS::Gaussian_blobs_3<K> dent;
  dent.add_blob(P3(1, 0, 0), -1, 0.3);
  design.apply(dent, 0.05);
  CHECK(design.number_of_edits() == 3);
  CHECK(design.number_of_undoable_edits() == 2);
  // undo puts back the same vertices, and the values of a property map as they were
  // (and a map added since stays a map, with its default value)
  auto mark = m.add_property_map<Mesh::Vertex_index, double>("v:mark", -1).first;
  CHECK(design.undo());
  REQUIRE(m.property_map<Mesh::Vertex_index, double>("v:mark").second);
  bool marks_default = true;
  for(auto v : m.vertices())
    marks_default = marks_default && mark[v] == -1;
  CHECK(marks_default);
  CHECK(sorted_positions(m) == after_second);
  CHECK(ds_test::positions(m) == positions_after_second);
  REQUIRE(m.property_map<Mesh::Vertex_index, double>("v:height").second);
  bool heights_kept = true;
  for(auto v : m.vertices())
    heights_kept = heights_kept && height[v] == m.point(v).z();
  CHECK(heights_kept);
  CHECK(design.undo());
  CHECK(!design.undo()); // the first edit is beyond the depth
  CHECK(design.number_of_edits() == 1);
  CHECK(design.history().front().steps == 25);

  // number_of_iterations and semi_implicit, collision_distance and the curvature weight forwarded
  Mesh n = unit_sphere();
  DS::Shape_design_3<Mesh> few(n, CGAL::parameters::number_of_iterations(5u));
  CHECK_THROWS_WITH(few.apply(blob, 0.1), Catch::Contains("number_of_iterations"));
  CHECK(few.number_of_edits() == 0);
  Mesh e = unit_sphere();
  DS::Shape_design_3<Mesh> explicit_design(e, DSP::curvature_weight(0.05, DSP::semi_implicit(false, DSP::collision_distance(0.1))));
  Counting_visitor plan;
  explicit_design.apply(blob, 0.2, CGAL::parameters::visitor(std::ref(plan)));
  CHECK(plan.planned.front() == 20); // the explicit bound cfl l^2 / c (see the curvature test)
  CHECK_THROWS_WITH(DS::Shape_design_3<Mesh>(e, DSP::collision_distance(-1.0)), Catch::Contains("collision_distance"));
  CHECK_THROWS_WITH(DS::Shape_design_3<Mesh>(e, DSP::time_step(-1.0)), Catch::Contains("time_step"));
  CHECK_THROWS_WITH(DS::Shape_design_3<Mesh>(e, CGAL::parameters::number_of_iterations(0u)), Catch::Contains("number_of_iterations"));
}
