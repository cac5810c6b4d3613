#include <DeformableSurface/rubber_sweeper.h>

#include <DeformableSurface/mesh_segmentation.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;
using K = Epick;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;
using Spline = DS::Cubic_spline_trajectory_3<K>;

namespace {

template <class P>
double dist(const P& a, const P& b)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
}

template <class M>
typename M::Vertex_index extreme_vertex(const M& m, int axis, bool largest)
{
  auto best = *vertices(m).begin();
  for(auto v : vertices(m))
    if(largest ? m.point(v)[axis] > m.point(best)[axis] : m.point(v)[axis] < m.point(best)[axis])
      best = v;
  return best;
}

} // namespace

TEMPLATE_TEST_CASE("one curve: the handle lands at P(1), the farthest vertex stays, s animates", "[rubber_sweeper]",
                   Epick, Cartesian)
{
  using P = typename TestType::Point_3;
  using M = CGAL::Surface_mesh<P>;
  M m = ds_test::icosphere<TestType>(3);
  const auto h = extreme_vertex(m, 0, true);
  const auto far = extreme_vertex(m, 0, false);
  const P start = m.point(h);
  const std::vector<P> path{start, P(1.5, 0.3, 0.2), P(2.0, 1.0, 0.5)};
  const DS::Cubic_spline_trajectory_3<TestType> curve(path);
  DS::Rubber_sweeper_deformation_3<M> sweeper(m);
  const std::size_t i = sweeper.add_handle(curve, DS::parameters::index_factor(3.0));
  CHECK(sweeper.handle_vertex(i) == h);
  REQUIRE(sweeper.preprocess());
  CHECK(sweeper.global_parameter(i, h) == 0);
  CHECK(sweeper.sweeping_parameter(i, h) == 1);
  const auto report = sweeper.deform();
  CHECK(dist(m.point(h), path.back()) < 1e-12);
  CHECK(report.moved_vertices == num_vertices(m) - 1); // every vertex but the farthest
  // the farthest vertex by edge path has G = 1 and does not move
  double largest = 0;
  auto farthest = far;
  for(auto v : vertices(m))
    if(sweeper.distance_to_handle(i, v) > largest) {
      largest = sweeper.distance_to_handle(i, v);
      farthest = v;
    }
  CHECK(sweeper.global_parameter(i, farthest) == 1);
  CHECK(m.point(farthest) == sweeper.original_position(farthest));
  // G grows with the distance, H = (1 - G)^alpha
  for(auto v : vertices(m)) {
    CHECK(sweeper.global_parameter(i, v) == Approx(sweeper.distance_to_handle(i, v) / largest));
    CHECK(sweeper.sweeping_parameter(i, v) == Approx(std::pow(1 - sweeper.global_parameter(i, v), 3.0)).margin(1e-15));
  }
  // animation: s = 0 is the original mesh, s = 1/2 puts the handle at P(1/2)
  sweeper.deform(0);
  for(auto v : vertices(m))
    REQUIRE(dist(m.point(v), sweeper.original_position(v)) < 1e-12);
  sweeper.deform(0.5);
  CHECK(dist(m.point(h), curve.point(0.5)) < 1e-12);
  sweeper.reset();
  CHECK(m.point(h) == start);
}

TEST_CASE("alpha = 1 on a straight trajectory: a translation scaled linearly along the distance", "[rubber_sweeper]")
{
  for(DS::Moving_frame frame : {DS::Moving_frame::ROTATION_MINIMIZING, DS::Moving_frame::FRENET}) {
    Mesh m = ds_test::icosphere<K>(2);
    const VD h = extreme_vertex(m, 2, true);
    const Vector d(0.3, -0.2, 1.1);
    const Spline line(std::vector<Point>{m.point(h), m.point(h) + d});
    DS::Rubber_sweeper_deformation_3<Mesh, Mesh::Property_map<VD, Point>, CGAL::Sequential_tag> sweeper(m);
    const std::size_t i = sweeper.add_handle(h, line, DS::parameters::moving_frame(frame));
    sweeper.deform();
    for(VD v : vertices(m)) {
      const Vector moved = m.point(v) - sweeper.original_position(v);
      const double H = 1 - sweeper.global_parameter(i, v);
      REQUIRE(dist(CGAL::ORIGIN + moved, CGAL::ORIGIN + H * d) < 1e-12);
    }
  }
}

TEST_CASE("locked vertices and the boundary constraint hold", "[rubber_sweeper]")
{
  Mesh m = ds_test::unit_square_sheet<Mesh>(21);
  VD centre;
  for(VD v : vertices(m))
    if(dist(m.point(v), Point(0.5, 0.5, 0)) < 1e-9)
      centre = v;
  const Spline up(std::vector<Point>{Point(0.5, 0.5, 0), Point(0.5, 0.6, 0.3), Point(0.5, 0.5, 0.6)});
  const std::vector<Point> before = ds_test::positions(m);

  SECTION("without constraint the border moves")
  {
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
    sweeper.add_handle(centre, up);
    sweeper.deform();
    std::size_t moved_border = 0;
    for(VD v : vertices(m))
      moved_border += (m.is_border(v) && m.point(v) != before[std::size_t(v)]) ? 1 : 0;
    CHECK(moved_border > 40);
  }
  SECTION("with the boundary constraint the border stays and the handle still lands")
  {
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m, DS::parameters::boundary_constraint(true));
    const std::size_t i = sweeper.add_handle(centre, up, DS::parameters::index_factor(2.0));
    sweeper.deform();
    std::size_t inner_moved = 0;
    for(VD v : vertices(m)) {
      if(m.is_border(v))
        REQUIRE(m.point(v) == before[std::size_t(v)]);
      else
        inner_moved += m.point(v) != before[std::size_t(v)] ? 1 : 0;
      // G = D / (D + B)
      if(v != centre && !m.is_border(v))
        CHECK(sweeper.global_parameter(i, v) > 0);
    }
    CHECK(inner_moved == 19 * 19);
    CHECK(dist(m.point(centre), Point(0.5, 0.5, 0.6)) < 1e-12);
  }
  SECTION("locked vertices (several) do not move; their neighbours do")
  {
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
    sweeper.add_handle(centre, up);
    const std::vector<VD> locked{VD(0), VD(20), VD(5 + 21 * 12), VD(15 + 21 * 9)};
    sweeper.insert_locked_vertices(locked);
    sweeper.deform();
    for(VD l : locked) {
      CHECK(m.point(l) == before[std::size_t(l)]);
      CHECK(sweeper.global_parameter(0, l) == 1);
    }
    CHECK(m.point(VD(6 + 21 * 12)) != before[6 + 21 * 12]);
    CHECK(dist(m.point(centre), Point(0.5, 0.5, 0.6)) < 1e-12);
    // with one lock the formula is the paper's G = D / (D + D(v, l))
    sweeper.clear_locked_vertices();
    sweeper.insert_locked_vertex(VD(0));
    sweeper.preprocess();
    sweeper.reset(); // the distances below are measured on the original sheet, as the sweeper's
    const VD v(3 + 21 * 7);
    auto dl = m.add_property_map<VD, double>("v:dl", 0).first;
    DS::topological_distances(m, std::vector<VD>{VD(0)}, dl);
    const double D = sweeper.distance_to_handle(0, v);
    CHECK(sweeper.global_parameter(0, v) == Approx(D / (D + get(dl, v))));
  }
}

TEST_CASE("two symmetric curves give a symmetric result", "[rubber_sweeper]")
{
  // an octahedron refined by midpoint subdivision: symmetric under x -> -x, vertex for vertex
  Mesh m;
  {
    const Point p[6] = {Point(1, 0, 0), Point(-1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1), Point(0, 0, -1)};
    VD v[6];
    for(int i = 0; i < 6; ++i)
      v[i] = m.add_vertex(p[i]);
    const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for(const auto& t : f)
      m.add_face(v[t[0]], v[t[1]], v[t[2]]);
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(3));
    for(VD w : vertices(m)) {
      const Vector d = m.point(w) - CGAL::ORIGIN;
      m.point(w) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
    }
  }
  const std::vector<Point> before = ds_test::positions(m);
  auto mirror = [](const Point& p) { return Point(-p.x(), p.y(), p.z()); };
  std::vector<VD> twin(num_vertices(m));
  for(VD v : vertices(m)) {
    VD best = v;
    for(VD w : vertices(m))
      if(dist(mirror(m.point(v)), m.point(w)) < dist(mirror(m.point(v)), m.point(best)))
        best = w;
    REQUIRE(dist(mirror(m.point(v)), m.point(best)) < 1e-12);
    twin[std::size_t(v)] = best;
  }
  DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
  const std::vector<Point> right{Point(1, 0, 0), Point(1.5, 0.2, 0.4), Point(1.8, 0.6, 0.9)};
  std::vector<Point> left;
  for(const Point& p : right)
    left.push_back(mirror(p));
  sweeper.add_handle(VD(0), Spline(right), DS::parameters::index_factor(3.0));
  sweeper.add_handle(VD(1), Spline(left), DS::parameters::index_factor(3.0));
  sweeper.deform();
  double worst = 0;
  for(VD v : vertices(m))
    worst = std::max(worst, dist(mirror(m.point(v)), m.point(twin[std::size_t(v)])));
  CHECK(worst < 1e-12);
  // each handle is the other's farthest vertex (H = 0 there), so the averaging of equation 6 leaves
  // it at the end of its curve; the top of the sphere, equally far from both, stays on the mirror plane
  CHECK(dist(m.point(VD(0)), right.back()) < 1e-12);
  CHECK(std::abs(m.point(VD(4)).x()) < 1e-12);
  CHECK(m.point(VD(4)).z() > 1.05);
}

TEST_CASE("adaptive subdivision leaves no deformed edge above the threshold and a valid mesh", "[rubber_sweeper]")
{
  Mesh m = ds_test::icosphere<K>(2);
  const std::size_t n0 = num_vertices(m);
  const VD h = extreme_vertex(m, 2, true);
  const std::vector<Point> before = ds_test::positions(m);
  DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
  sweeper.add_handle(h, Spline(std::vector<Point>{m.point(h), Point(0.2, 0, 1.8), Point(0.8, 0, 2.5)}),
                     DS::parameters::index_factor(4.0));
  sweeper.deform();
  double longest_before = 0;
  for(auto e : edges(m))
    longest_before = std::max(longest_before, dist(m.point(source(e, m)), m.point(target(e, m))));
  const double threshold = 0.25;
  REQUIRE(longest_before > 2 * threshold);
  const auto r = sweeper.refine(threshold);
  CHECK(r.converged);
  CHECK(r.new_vertices > 0);
  CHECK(num_vertices(m) == n0 + r.new_vertices);
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_triangle_mesh(m));
  CHECK(CGAL::is_closed(m));
  double longest = 0;
  for(auto e : edges(m))
    longest = std::max(longest, dist(m.point(source(e, m)), m.point(target(e, m))));
  CHECK(longest <= threshold);
  CHECK(r.longest_edge == Approx(longest));
  // the input's vertices keep their numbers; the handle still lands
  CHECK(dist(m.point(h), Point(0.8, 0, 2.5)) < 1e-12);
  sweeper.reset();
  for(std::size_t i = 0; i < n0; ++i)
    CHECK(m.point(VD(i)) == before[i]);
  // the new vertices interpolate G along their edges: G stays in [0, 1]
  sweeper.deform();
  for(VD v : vertices(m)) {
    CHECK(sweeper.global_parameter(0, v) >= 0);
    CHECK(sweeper.global_parameter(0, v) <= 1);
  }
}

TEST_CASE("regions of interest: by distance, by segmentation; Euclidean distance for separate pieces",
          "[rubber_sweeper]")
{
  SECTION("distance threshold")
  {
    Mesh m = ds_test::unit_square_sheet<Mesh>(21);
    const VD centre(220);
    const std::vector<Point> before = ds_test::positions(m);
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
    const std::size_t i = sweeper.add_handle(centre, Spline(std::vector<Point>{m.point(centre), Point(0.5, 0.5, 0.4)}),
                                             DS::parameters::region_of_interest_distance(0.31));
    sweeper.deform();
    std::size_t moved = 0;
    for(VD v : vertices(m)) {
      if(sweeper.distance_to_handle(i, v) >= 0.31)
        REQUIRE(m.point(v) == before[std::size_t(v)]);
      else
        moved += m.point(v) != before[std::size_t(v)] ? 1 : 0;
    }
    CHECK(moved > 50);
    CHECK(dist(m.point(centre), Point(0.5, 0.5, 0.4)) < 1e-12);
  }
  SECTION("a segment of the marker-controlled segmentation")
  {
    Mesh m = ds_test::icosphere<K>(3);
    const VD top = extreme_vertex(m, 2, true), bottom = extreme_vertex(m, 2, false);
    auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
    DS::marker_controlled_segmentation(m, std::vector<VD>{top, bottom}, patch);
    std::vector<Mesh::Face_index> upper;
    for(auto f : faces(m))
      if(get(patch, f) == 0)
        upper.push_back(f);
    const std::vector<Point> before = ds_test::positions(m);
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
    const std::size_t i = sweeper.add_handle(top, Spline(std::vector<Point>{m.point(top), Point(0.3, 0, 1.6)}));
    sweeper.set_region_of_interest(i, upper);
    sweeper.preprocess();
    const std::vector<double> from_faces = [&] {
      std::vector<double> g;
      for(VD v : vertices(m))
        g.push_back(sweeper.global_parameter(i, v));
      return g;
    }();
    sweeper.set_region_of_interest(i, patch, std::size_t(0)); // the same region from the patch map
    sweeper.preprocess();
    for(VD v : vertices(m))
      REQUIRE(sweeper.global_parameter(i, v) == from_faces[std::size_t(v)]);
    CHECK_THROWS_WITH(sweeper.set_region_of_interest(i, patch, std::size_t(1)), Catch::Contains("not inside the region"));
    sweeper.deform();
    std::size_t moved = 0;
    for(VD v : vertices(m)) {
      bool inside_only = true;
      for(auto f : faces_around_target(halfedge(v, m), m))
        inside_only = inside_only && get(patch, f) == 0;
      if(!inside_only)
        REQUIRE(m.point(v) == before[std::size_t(v)]);
      else
        moved += m.point(v) != before[std::size_t(v)] ? 1 : 0;
    }
    CHECK(moved > 100);
    CHECK(dist(m.point(top), Point(0.3, 0, 1.6)) < 1e-12);
    sweeper.clear_region_of_interest(i);
    sweeper.deform();
    CHECK(m.point(bottom) == before[std::size_t(bottom)]); // the farthest vertex
    CHECK(m.point(VD(std::size_t(bottom) == 0 ? 1 : 0)) != before[std::size_t(bottom) == 0 ? 1 : 0]);
  }
  SECTION("two separate pieces: the topological distance moves one, the Euclidean one both")
  {
    Mesh m = ds_test::icosphere<K>(2);
    Mesh other = ds_test::icosphere<K>(2, 1, Point(2.5, 0, 0));
    m.join(other);
    const VD h = extreme_vertex(m, 0, false);
    const std::vector<Point> before = ds_test::positions(m);
    const Spline path(std::vector<Point>{m.point(h), m.point(h) + Vector(-1, 0, 0)});
    for(DS::Distance_metric metric : {DS::Distance_metric::TOPOLOGICAL, DS::Distance_metric::EUCLIDEAN}) {
      Mesh copy = m;
      DS::Rubber_sweeper_deformation_3<Mesh> sweeper(copy, DS::parameters::distance_metric(metric));
      sweeper.add_handle(h, path);
      sweeper.deform();
      std::size_t moved_other = 0;
      for(VD v : vertices(copy))
        moved_other += (before[std::size_t(v)].x() > 1.4 && copy.point(v) != before[std::size_t(v)]) ? 1 : 0;
      if(metric == DS::Distance_metric::TOPOLOGICAL)
        CHECK(moved_other == 0);
      else
        CHECK(moved_other > 100);
      CHECK(dist(copy.point(h), before[std::size_t(h)] + Vector(-1, 0, 0)) < 1e-12);
    }
  }
}

TEST_CASE("trajectories: splines interpolate or smooth, sketches are simplified, frames", "[rubber_sweeper]")
{
  const std::vector<Point> pts{Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 1), Point(3, 2, 1), Point(4, 0, 0)};
  const Spline s(pts);
  REQUIRE(s.number_of_knots() == 5);
  for(std::size_t i = 0; i < pts.size(); ++i) {
    CHECK(dist(s.point(s.knots()[i]), pts[i]) < 1e-12);
    CHECK(s.knot_point(i) == pts[i]); // without smoothing the knots are the points
  }
  // with smoothing the knots move off the points, towards a straighter curve
  const Spline smooth(pts, 1e-3);
  double moved = 0, bend = 0, bend_smooth = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
    moved = std::max(moved, dist(smooth.knot_point(i), pts[i]));
  for(double u = 0; u <= 1; u += 0.01) {
    bend += std::sqrt(s.second_derivative(u).squared_length());
    bend_smooth += std::sqrt(smooth.second_derivative(u).squared_length());
  }
  CHECK(moved > 1e-3);
  CHECK(bend_smooth < bend);
  // natural ends, C2 inside
  CHECK(std::sqrt(s.second_derivative(0).squared_length()) < 1e-9);
  CHECK(std::sqrt(s.second_derivative(1).squared_length()) < 1e-9);
  for(std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const double u = s.knots()[i];
    CHECK(std::sqrt((s.derivative(u - 1e-9) - s.derivative(u + 1e-9)).squared_length()) < 1e-6);
  }
  // the derivative is the derivative of the point
  const double t = 0.37, e = 1e-6;
  CHECK(std::sqrt(((s.point(t + e) - s.point(t - e)) / (2 * e) - s.derivative(t)).squared_length()) < 1e-5);
  CHECK(std::sqrt(((s.derivative(t + e) - s.derivative(t - e)) / (2 * e) - s.second_derivative(t)).squared_length()) < 1e-4);

  // a noisy hand-drawn quarter circle of radius 1: simplified, then smoothed, it stays within the noise
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.004);
  std::vector<Point> sketch;
  for(int i = 0; i <= 400; ++i) {
    const double a = M_PI / 2 * i / 400;
    sketch.emplace_back(std::cos(a) + noise(rng), std::sin(a) + noise(rng), noise(rng));
  }
  const Spline fitted = DS::fit_sketch_trajectory<K>(sketch, 0.02);
  CHECK(fitted.number_of_knots() < 30);
  double worst = 0;
  for(int i = 0; i <= 100; ++i) {
    const Point p = fitted.point(i / 100.0);
    worst = std::max(worst, std::abs(std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()) - 1));
  }
  CHECK(worst < 0.025);

  // a planar arc: the Frenet frame and the rotation-minimizing frame turn alike
  auto arc = DS::make_parametric_trajectory<K>(
    [](double u) { return Point(std::cos(u * M_PI), std::sin(u * M_PI), 0); },
    [](double u) { return Vector(-M_PI * std::sin(u * M_PI), M_PI * std::cos(u * M_PI), 0); },
    [](double u) { return Vector(-M_PI * M_PI * std::cos(u * M_PI), -M_PI * M_PI * std::sin(u * M_PI), 0); });
  std::vector<Point> result[2];
  for(int k = 0; k < 2; ++k) {
    Mesh m = ds_test::icosphere<K>(2, 0.3, Point(1.3, 0, 0));
    const VD h = extreme_vertex(m, 0, false);
    m.point(h) = Point(1, 0, 0);
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
    sweeper.add_handle(h, arc, DS::parameters::moving_frame(k ? DS::Moving_frame::FRENET : DS::Moving_frame::ROTATION_MINIMIZING));
    sweeper.deform();
    CHECK(dist(m.point(h), Point(-1, 0, 0)) < 1e-12);
    result[k] = ds_test::positions(m);
  }
  double differ = 0;
  for(std::size_t i = 0; i < result[0].size(); ++i)
    differ = std::max(differ, dist(result[0][i], result[1][i]));
  CHECK(differ < 1e-6);
}

TEST_CASE("the Frenet frame of a spline that starts straight does not jump near the start", "[rubber_sweeper]")
{
  // a natural spline has P''(0) = 0: the frame there is carried back from where the curve bends
  Mesh m = ds_test::icosphere<K>(2, 0.3, Point(0, 0, -0.3));
  const VD h = extreme_vertex(m, 2, true);
  m.point(h) = Point(0, 0, 0);
  const Spline bend(std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(2, 1, 0)});
  for(DS::Moving_frame frame : {DS::Moving_frame::FRENET, DS::Moving_frame::ROTATION_MINIMIZING}) {
    Mesh copy = m;
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(copy);
    sweeper.add_handle(h, bend, DS::parameters::moving_frame(frame));
    const auto r = sweeper.deform(1e-4);
    CHECK(r.largest_displacement < 1e-3);
    sweeper.deform(1);
    CHECK(dist(copy.point(h), Point(2, 1, 0)) < 1e-12);
  }
}

TEST_CASE("the smooth sweeping function: equal to the power function half way, flat at both ends", "[rubber_sweeper]")
{
  // a very large index factor keeps the half-way value (the closed form of S^-1 would lose it)
  CHECK(DS::internal::sweeping_parameter(0.5, 60.0, DS::Sweeping_function::SMOOTH) == Approx(std::pow(0.5, 60.0)));
  for(double alpha : {0.7, 1.0, 3.0, 7.0}) {
    const auto H = [&](double G) { return DS::internal::sweeping_parameter(G, alpha, DS::Sweeping_function::SMOOTH); };
    CHECK(H(0) == Approx(1));
    CHECK(H(1) == 0);
    CHECK(H(0.5) == Approx(std::pow(0.5, alpha)));
    const double e = 1e-7;
    CHECK(std::abs(H(e) - H(0)) / e < 1e-3);     // no cone at the handle
    CHECK(std::abs(H(1 - e) - H(1)) / e < 1e-3); // no crease at the far end
    for(double G = 0; G < 1; G += 0.01)
      REQUIRE(H(G + 0.01) <= H(G) + 1e-15); // decreasing
    const auto P = [&](double G) { return DS::internal::sweeping_parameter(G, alpha, DS::Sweeping_function::POWER); };
    CHECK(P(0.3) == Approx(std::pow(0.7, alpha)));
  }
}

TEST_CASE("bad input gets a clear error and leaves the mesh as it was", "[rubber_sweeper]")
{
  Mesh m = ds_test::icosphere<K>(1);
  const std::vector<Point> before = ds_test::positions(m);
  const VD h(0);
  const Spline good(std::vector<Point>{m.point(h), Point(2, 2, 2)});
  DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
  CHECK_THROWS_WITH(sweeper.add_handle(VD(100000), good), Catch::Contains("not a vertex of the mesh"));
  CHECK_THROWS_AS(sweeper.add_handle(VD(100000), good), std::invalid_argument);
  CHECK_THROWS_WITH(sweeper.add_handle(h, good, DS::parameters::index_factor(0.0)), Catch::Contains("index_factor"));
  CHECK_THROWS_WITH(sweeper.add_handle(h, good, DS::parameters::index_factor(-2.0)), Catch::Contains("index_factor"));
  CHECK_THROWS_WITH(Spline(std::vector<Point>{Point(1, 1, 1), Point(1, 1, 1)}), Catch::Contains("degenerate"));
  CHECK_THROWS_WITH(Spline(std::vector<Point>{}), Catch::Contains("degenerate"));
  CHECK_THROWS_WITH(Spline(std::vector<Point>{Point(0, 0, 0), Point(std::nan(""), 0, 0)}), Catch::Contains("not finite"));
  auto still = DS::make_parametric_trajectory<K>([](double) { return Point(0, 0, 0); },
                                                 [](double) { return Vector(0, 0, 0); },
                                                 [](double) { return Vector(0, 0, 0); });
  CHECK_THROWS_WITH(sweeper.add_handle(h, still), Catch::Contains("degenerate"));
  CHECK(sweeper.number_of_handles() == 0);
  sweeper.add_handle(h, good);
  CHECK_THROWS_WITH(sweeper.deform(1.5), Catch::Contains("[0, 1]"));
  CHECK_THROWS_WITH(sweeper.set_index_factor(3, 1.0), Catch::Contains("no handle 3"));
  CHECK_THROWS_WITH(sweeper.insert_locked_vertex(h), Catch::Contains("handle"));
  CHECK_THROWS_WITH(sweeper.refine(-1.0), Catch::Contains("maximum_edge_length"));
  CHECK(ds_test::positions(m) == before);

  Mesh empty;
  CHECK_THROWS_WITH(DS::Rubber_sweeper_deformation_3<Mesh>(empty), Catch::Contains("no vertex"));
  Mesh bad = m;
  bad.point(VD(3)) = Point(std::numeric_limits<double>::infinity(), 0, 0);
  CHECK_THROWS_WITH(DS::Rubber_sweeper_deformation_3<Mesh>(bad), Catch::Contains("non-finite"));
  Mesh quads;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), quads);
  DS::Rubber_sweeper_deformation_3<Mesh> on_quads(quads);
  on_quads.add_handle(VD(0), Spline(std::vector<Point>{quads.point(VD(0)), Point(-1, -1, -1)}));
  const auto report = on_quads.deform(); // the sweep itself works on any polygon mesh
  CHECK(report.moved_vertices == 7);
  CHECK_THROWS_WITH(on_quads.refine(0.1), Catch::Contains("not a triangle mesh"));
  // the free function checks before it deforms
  Mesh quads2 = quads;
  const std::vector<Point> quads_before = ds_test::positions(quads2);
  CHECK_THROWS_WITH(DS::deform_by_rubber_sweeper(quads2, Spline(std::vector<Point>{quads2.point(VD(0)), Point(3, 3, 3)}),
                                                 DS::parameters::maximum_edge_length(0.1)),
                    Catch::Contains("not a triangle mesh"));
  CHECK(ds_test::positions(quads2) == quads_before);
  // a handle on the border that the boundary constraint holds is refused, in either order
  Mesh open = ds_test::unit_square_sheet<Mesh>(5);
  DS::Rubber_sweeper_deformation_3<Mesh> constrained(open, DS::parameters::boundary_constraint(true));
  const Spline lift(std::vector<Point>{open.point(VD(0)), Point(0, 0, 1)});
  CHECK_THROWS_WITH(constrained.add_handle(VD(0), lift), Catch::Contains("border"));
  DS::Rubber_sweeper_deformation_3<Mesh> later(open);
  later.add_handle(VD(0), lift);
  CHECK_THROWS_WITH(later.set_boundary_constraint(true), Catch::Contains("border"));
  CHECK(!later.boundary_constraint());
  CHECK_THROWS_WITH(later.insert_locked_vertices(std::vector<VD>{VD(3), VD(100000)}), Catch::Contains("not a vertex"));
  later.deform(); // still usable, nothing locked
  CHECK(open.point(VD(3)) != Point(0.75, 0, 0));
}

TEST_CASE("the free function bends a finger of CGAL's hand", "[rubber_sweeper]")
{
  Mesh m;
  REQUIRE(CGAL::IO::read_polygon_mesh(ds_test::data_path("meshes/hand.off"), m));
  const std::vector<Point> before = ds_test::positions(m);
  const VD tip = extreme_vertex(m, 2, true); // the tip of the longest finger
  const Point p0 = m.point(tip);
  const Spline bend(std::vector<Point>{p0, p0 + Vector(0, 0.02, 0.08), p0 + Vector(0, -0.05, 0.15)});
  auto locked = m.add_property_map<VD, bool>("v:locked", false).first;
  const VD palm = extreme_vertex(m, 2, false);
  put(locked, palm, true);
  const DS::Rubber_sweep_report r =
    DS::deform_by_rubber_sweeper(m, bend, DS::parameters::index_factor(4.0).vertex_is_constrained_map(locked));
  CHECK(dist(m.point(tip), p0 + Vector(0, -0.05, 0.15)) < 1e-12);
  CHECK(m.point(palm) == before[std::size_t(palm)]);
  CHECK(r.moved_vertices > 100);
  CHECK(r.largest_displacement >= dist(p0, p0 + Vector(0, -0.05, 0.15))); // the turning frame swings the finger further
  CHECK(CGAL::is_valid_polygon_mesh(m));
}
