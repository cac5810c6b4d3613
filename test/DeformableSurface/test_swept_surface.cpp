#include <DeformableSurface/swept_surface.h>

#include <DeformableSurface/level_set.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/tensor_product_surface.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Curve = DS::B_spline_curve_3<K>;
using Trajectory = DS::B_spline_trajectory_3<K>;
using Sweep = DS::Swept_surface_3<K, Trajectory, Curve>;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {
constexpr double pi = 3.14159265358979323846;

double length(const Vector& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }
double dot(const Vector& a, const Vector& b) { return CGAL::to_double(a * b); }
double distance_to_axis_z(const Point& p) { return std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y())); }
double torus_distance(const Point& p, double R, double r)
{
  return std::abs(std::hypot(distance_to_axis_z(p) - R, CGAL::to_double(p.z())) - r);
}

// the helix (cos w t, sin w t, c t) of two turns: curvature w^2 / (w^2 + c^2), torsion c w / (w^2 + c^2)
struct Helix
{
  double w = 4 * pi, c = 2;
  Point point(double t) const { return Point(std::cos(w * t), std::sin(w * t), c * t); }
  Vector derivative(double t) const { return Vector(-w * std::sin(w * t), w * std::cos(w * t), c); }
  Vector second_derivative(double t) const { return Vector(-w * w * std::cos(w * t), -w * w * std::sin(w * t), 0); }
};

// the signed volume enclosed by a closed mesh (positive when its faces are oriented outward)
double signed_volume(const Mesh& m)
{
  double v = 0;
  for(auto f : m.faces()) {
    auto h = m.halfedge(f);
    const Point a = m.point(m.target(h)), b = m.point(m.target(m.next(h))), c = m.point(m.source(h));
    v += CGAL::to_double(CGAL::determinant(a - CGAL::ORIGIN, b - CGAL::ORIGIN, c - CGAL::ORIGIN)) / 6;
  }
  return v;
}
} // namespace

TEST_CASE("Sweeps: a circle along a line is a cylinder, along a circle a torus", "[swept_surface]")
{
  const Curve profile = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0.5); // in the frame's xy plane
  // along a straight spine: the cylinder of radius 1/2 around the spine, z = 3 t, no twist
  const Sweep cyl(Curve::segment(Point(0, 0, 0), Point(0, 0, 3)).trajectory(), profile, Vector(1, 0, 0));
  CHECK(cyl.is_periodic_u());
  CHECK(!cyl.is_periodic_v());
  for(double t : {0.0, 0.3, 1.0}) {
    const auto f = cyl.frame(t);
    CHECK(length(f.tangent - Vector(0, 0, 1)) < 1e-15);
    CHECK(length(f.normal - Vector(1, 0, 0)) < 1e-15); // the first normal, carried without rotation
    CHECK(length(f.binormal - Vector(0, 1, 0)) < 1e-15);
    CHECK(length(cyl.point(0, t) - Point(0.5, 0, 3 * t)) < 1e-15); // the profile's x axis is N
  }
  Mesh tm;
  CHECK(cyl.tessellate(tm, 40, 6) == 2 * 40 * 6);
  double worst = 0;
  for(auto v : tm.vertices())
    worst = (std::max)(worst, std::abs(distance_to_axis_z(tm.point(v)) - 0.5));
  CHECK(worst < 1e-15);
  auto topo = DS::mesh_topology(tm);
  CHECK(topo.components == 1);
  CHECK(topo.boundary_loops == 2); // an open tube: an annulus
  CHECK(topo.genus == 0);
  CHECK(tm.number_of_vertices() == 40 * 7);
  CHECK(CGAL::is_closed(tm) == false);
  // the free function, and the Simple_cartesian kernel
  const auto same = DS::make_swept_surface<K>(Curve::segment(Point(0, 0, 0), Point(0, 0, 3)).trajectory(), profile);
  CHECK(std::abs(distance_to_axis_z(same.point(0.3, 0.6)) - 0.5) < 1e-15);
  using CK = CGAL::Simple_cartesian<double>;
  using CCurve = DS::B_spline_curve_3<CK>;
  const auto ck = DS::make_swept_surface<CK>(CCurve::segment(CK::Point_3(0, 0, 0), CK::Point_3(0, 0, 3)).trajectory(),
                                             CCurve::circle(CK::Point_3(0, 0, 0), CK::Vector_3(0, 0, 1), 0.5));
  CHECK(ck.point(0.3, 0.6).z() == Approx(1.8).epsilon(1e-15));

  // along a circle of radius 3: the torus of radii 3 and 1/2. On a planar spine the double reflection
  // is exact (both reflections keep the plane's normal), so the only error is rounding: 1e-12
  const Curve ring = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 3);
  for(auto type : {DS::Moving_frame::ROTATION_MINIMIZING, DS::Moving_frame::FRENET}) {
    const Sweep torus(ring.trajectory(), profile, type);
    CHECK(torus.frame_type() == type);
    CHECK(torus.is_periodic_u());
    CHECK(torus.is_periodic_v()); // the frame comes back to itself
    CHECK(torus.tessellate(tm, 32, 64) == 2 * 32 * 64);
    worst = 0;
    for(auto v : tm.vertices())
      worst = (std::max)(worst, torus_distance(tm.point(v), 3, 0.5));
    for(int a = 0; a <= 37; ++a)
      for(int b = 0; b <= 101; ++b)
        worst = (std::max)(worst, torus_distance(torus.point(a / 37.0, b / 101.0), 3, 0.5));
    CHECK(worst < 1e-12);
    topo = DS::mesh_topology(tm);
    CHECK(CGAL::is_closed(tm));
    CHECK(topo.components == 1);
    CHECK(topo.genus == 1);
    CHECK(topo.euler_characteristic == 0);
    CHECK(tm.number_of_vertices() == 32 * 64);
    CHECK(signed_volume(tm) > 0); // oriented outward (counterclockwise profile)
    CHECK(signed_volume(tm) == Approx(2 * pi * pi * 3 * 0.25).epsilon(0.02));
  }
  // the Frenet frame of a circle: N points to the center
  const Sweep frenet(ring.trajectory(), profile, DS::Moving_frame::FRENET);
  const auto f = frenet.frame(0.3);
  const Point p = ring.trajectory().point(0.3);
  CHECK(length(f.normal + (p - CGAL::ORIGIN) / 3) < 1e-12);
}

TEST_CASE("Sweeps: the rotation-minimizing frame does not twist along a helix", "[swept_surface]")
{
  const Helix helix;
  const double speed = std::sqrt(helix.w * helix.w + helix.c * helix.c);
  const double torsion = helix.c * helix.w / (speed * speed), length_of_helix = speed;
  const Curve tube = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0.2);
  using Helix_sweep = DS::Swept_surface_3<K, Helix, Curve>;
  const Helix_sweep rmf(helix, tube), fr(helix, tube, DS::Moving_frame::FRENET);
  CHECK(!rmf.is_periodic_v());

  // both frames are orthonormal with T = P' / |P'|, and the tube is at distance 0.2 from the spine in the normal plane
  for(const Helix_sweep* s : {&rmf, &fr})
    for(int k = 0; k <= 50; ++k) {
      const double t = k / 50.0;
      const auto f = s->frame(t);
      CHECK(length(f.tangent - helix.derivative(t) / speed) < 1e-12);
      CHECK(std::abs(dot(f.normal, f.tangent)) < 1e-12);
      CHECK(length(f.binormal - CGAL::cross_product(f.tangent, f.normal)) < 1e-12);
      for(double u : {0.0, 0.3, 0.8}) {
        const Vector d = s->point(u, t) - helix.point(t);
        CHECK(length(d) == Approx(0.2).epsilon(1e-12));
        CHECK(std::abs(dot(d, f.tangent)) < 1e-12);
      }
    }

  // the twist: the normal's turn about the tangent, the integral of N'(t) . B(t) over [0, 1] (N' by
  // central differences, the midpoint rule over 2000 intervals). The rotation-minimizing frame has
  // none (its angular velocity has no tangential part); the Frenet frame turns by the total torsion
  // tau L = c w / |P'| (1.98 rad here). And the angle from the Frenet normal to the
  // rotation-minimizing normal changes by exactly -tau L along the helix.
  auto twist = [](const Helix_sweep& s) {
    double sum = 0;
    const int n = 2000;
    const double h = 1e-6;
    for(int k = 0; k < n; ++k) {
      const double t = (k + 0.5) / n;
      const Vector dn = (s.frame(t + h).normal - s.frame(t - h).normal) / (2 * h);
      sum += dot(dn, s.frame(t).binormal) / n;
    }
    return sum;
  };
  CHECK(std::abs(twist(rmf)) < 1e-6);
  CHECK(twist(fr) == Approx(torsion * length_of_helix).epsilon(1e-6));
  auto angle = [&](double t) {
    const auto r = rmf.frame(t), f = fr.frame(t);
    return std::atan2(dot(r.normal, f.binormal), dot(r.normal, f.normal));
  };
  double turned = 0, previous = angle(0);
  for(int k = 1; k <= 200; ++k) {
    const double a = angle(k / 200.0);
    turned += std::remainder(a - previous, 2 * pi);
    previous = a;
  }
  CHECK(turned == Approx(-torsion * length_of_helix).epsilon(1e-9));

  // the tube tessellates as an open, genus-0 annulus
  Mesh tm;
  rmf.tessellate(tm, 16, 200);
  const auto topo = DS::mesh_topology(tm);
  CHECK(topo.components == 1);
  CHECK(topo.boundary_loops == 2);
  CHECK(topo.genus == 0);
}

TEST_CASE("Quadrics: exact values and gradients, the sign, the parametric ellipsoid", "[swept_surface]")
{
  using Q = DS::Quadric_3<K>;
  const Point c(1, -2, 0.5);
  const Q sphere = Q::sphere(c, 2);
  const DS::Ellipsoid_3<K> ball = DS::Ellipsoid_3<K>::sphere(c, 2);
  const DS::Ellipsoid_3<K> egg(c, 3, 2, 1);
  const Q ellipsoid = egg.quadric();
  for(int a = 0; a < 12; ++a)
    for(int b = 0; b <= 6; ++b) {
      const double u = 2 * pi * a / 12, v = -pi / 2 + pi * b / 6;
      const Point p = ball.point(u, v), e = egg.point(u, v);
      CHECK(std::abs(CGAL::to_double(sphere.value(p))) < 1e-12);
      CHECK(length(sphere.gradient(p) - 2 * (p - c)) < 1e-12);
      CHECK(std::abs(CGAL::to_double(ellipsoid.value(e))) < 1e-12);
      // the gradient is the outward normal, times |grad|
      const Vector g = ellipsoid.gradient(e);
      CHECK(length(g / length(g) - egg.normal(u, v)) < 1e-12);
      CHECK(length(g - Vector(2 * (e.x() - c.x()) / 9, 2 * (e.y() - c.y()) / 4, 2 * (e.z() - c.z()))) < 1e-12);
    }
  // negative inside, positive outside
  CHECK(sphere.value(c) == -4);
  CHECK(sphere.value(c + Vector(2.001, 0, 0)) > 0);
  CHECK(sphere.value(c + Vector(1.999, 0, 0)) < 0);
  CHECK(ellipsoid.value(c + Vector(2.9, 0, 0)) < 0);
  CHECK(ellipsoid.value(c + Vector(0, 0, 1.1)) > 0);
  CHECK(ellipsoid.value(c + Vector(0, 2.1, 0)) > 0);

  // the cylinder and the cone
  const Q cyl = Q::cylinder(Point(0, 0, 1), Vector(0, 0, 5), 2);
  CHECK(cyl.value(Point(2, 0, 17)) == 0);
  CHECK(cyl.value(Point(0, 0, -3)) < 0);
  CHECK(cyl.value(Point(1.5, 1.5, 0)) > 0);
  const Vector axis(1, 1, 1);
  const Q cone = Q::cone(Point(1, 0, 0), axis, pi / 6);
  // a point at 30 degrees from the axis, on either nappe
  const Vector a = axis / length(axis), perpendicular = Vector(1, -1, 0) / std::sqrt(2.0);
  for(double s : {-2.0, 0.5, 3.0}) {
    const Point on = Point(1, 0, 0) + s * (std::cos(pi / 6) * a + std::sin(pi / 6) * perpendicular);
    CHECK(std::abs(CGAL::to_double(cone.value(on))) < 1e-12);
    CHECK(cone.value(Point(1, 0, 0) + s * a) < 0);               // on the axis: inside
    CHECK(cone.value(Point(1, 0, 0) + s * perpendicular) > 0);   // at 90 degrees: outside
  }

  // a general quadric: the gradient and the Hessian against central differences
  const Q general({1.5, -0.5, 2, 0.3, -1.2, 0.7, 0.4, -2, 1, -3});
  const double h = 1e-5;
  for(const Point& p : {Point(0.3, -0.7, 1.1), Point(-2, 1, 0.5), Point(4, 3, -1)}) {
    const Vector g = general.gradient(p);
    const Vector fd((general.value(p + Vector(h, 0, 0)) - general.value(p - Vector(h, 0, 0))) / (2 * h),
                    (general.value(p + Vector(0, h, 0)) - general.value(p - Vector(0, h, 0))) / (2 * h),
                    (general.value(p + Vector(0, 0, h)) - general.value(p - Vector(0, 0, h))) / (2 * h));
    CHECK(length(g - fd) < 1e-8 * (1 + length(g)));
    const auto H = general.hessian();
    const Vector e[3] = {Vector(1, 0, 0), Vector(0, 1, 0), Vector(0, 0, 1)};
    for(int i = 0; i < 3; ++i) {
      const Vector col = (general.gradient(p + h * e[i]) - general.gradient(p - h * e[i])) / (2 * h);
      for(int j = 0; j < 3; ++j)
        CHECK(CGAL::to_double(H[std::size_t(j)][std::size_t(i)]) == Approx(CGAL::to_double(col[j])).margin(1e-8));
    }
  }
  CHECK(general.coefficients()[9] == -3);

  // the parametric ellipsoid tessellates closed, genus 0, outward, every vertex on the quadric
  Mesh tm;
  CHECK(egg.tessellate(tm, 48, 24) == 2 * 48 * 24 - 2 * 48);
  const auto topo = DS::mesh_topology(tm);
  CHECK(CGAL::is_closed(tm));
  CHECK(topo.components == 1);
  CHECK(topo.genus == 0);
  CHECK(topo.euler_characteristic == 2);
  CHECK(tm.number_of_vertices() == 48 * 23 + 2);
  double worst = 0;
  for(auto v : tm.vertices())
    worst = (std::max)(worst, std::abs(CGAL::to_double(ellipsoid.value(tm.point(v)))));
  CHECK(worst < 1e-12);
  CHECK(signed_volume(tm) == Approx(4.0 / 3 * pi * 3 * 2 * 1).epsilon(0.01));

  // on the Simple_cartesian kernel
  using CK = CGAL::Simple_cartesian<double>;
  CHECK(DS::Quadric_3<CK>::sphere(CK::Point_3(0, 0, 0), 1).value(CK::Point_3(1, 0, 0)) == 0);
}

TEST_CASE("Quadrics as scalar fields: a hyperboloid meshed by the level set's marching cubes", "[swept_surface]")
{
  // the one-sheet hyperboloid x^2 + y^2 - z^2 - 1 (no parametric form here), clipped to a box
  using Q = DS::Quadric_3<K>;
  const Q hyperboloid({1, 1, -1, 0, 0, 0, 0, 0, 0, -1});
  const double spacing = 0.1;
  DS::Level_set_3<K, DS::Constant_speed, DS::Default_visitor, CGAL::Sequential_tag> ls({41, 41, 31}, {spacing, spacing, spacing},
                                                                                         Point(-2, -2, -1.5), DS::Constant_speed(0));
  ls.initialize_from_function([&](const Point& p) { return hyperboloid.value(p); });
  Mesh tm;
  ls.extract_surface(tm);
  REQUIRE(tm.number_of_vertices() > 1000);
  // the vertices away from the box's border are on the surface to a fraction of the spacing
  // (|Q| / |grad Q| is the distance to first order)
  double worst = 0;
  for(auto v : tm.vertices()) {
    const Point p = tm.point(v);
    if(std::abs(CGAL::to_double(p.z())) < 1.3)
      worst = (std::max)(worst, std::abs(CGAL::to_double(hyperboloid.value(p))) / length(hyperboloid.gradient(p)));
  }
  CHECK(worst < 0.1 * spacing);
  CHECK(CGAL::is_closed(tm)); // closed by the box
}

namespace {
// the straight spine P(t) = ((t - t0)^3, 0, 0): P'(t0) = 0, while P' / |P'| is (1, 0, 0) on both sides
struct Stationary_spine
{
  double t0;
  Point point(double t) const { return Point((t - t0) * (t - t0) * (t - t0), 0, 0); }
  Vector derivative(double t) const { return Vector(3 * (t - t0) * (t - t0), 0, 0); }
  Vector second_derivative(double t) const { return Vector(6 * (t - t0), 0, 0); }
};
} // namespace

TEST_CASE("Sweeps: a spine whose derivative vanishes between the frame samples", "[swept_surface]")
{
  using Stationary_sweep = DS::Swept_surface_3<K, Stationary_spine, Curve>;
  const Curve profile = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0.1);
  const double t0 = 1.0 / 3; // not a sample k / 2048
  for(auto type : {DS::Moving_frame::ROTATION_MINIMIZING, DS::Moving_frame::FRENET}) {
    const Stationary_sweep s(Stationary_spine{t0}, profile, type);
    // the frame at t0 keeps the last valid tangent: on this straight spine the frame of t = 0
    const auto f = s.frame(t0), f0 = s.frame(0);
    CHECK(length(f.tangent - Vector(1, 0, 0)) < 1e-15);
    CHECK(length(f.normal - f0.normal) < 1e-15);
    CHECK(length(f.binormal - f0.binormal) < 1e-15);
    for(double u : {0.0, 0.2, 0.7}) {
      const Point p = s.point(u, t0);
      CHECK(std::isfinite(CGAL::to_double(p.x())));
      CHECK(std::isfinite(CGAL::to_double(p.y())));
      CHECK(std::isfinite(CGAL::to_double(p.z())));
      // the profile carried without rotation: continuous through t0
      CHECK(length(p - (s.point(u, 0) + (s.spine().point(t0) - s.spine().point(0)))) < 1e-15);
      CHECK(length(p - s.point(u, t0 + 1e-7)) < 1e-12);
    }
    Mesh tm;
    CHECK(s.tessellate(tm, 16, 3) == 2 * 16 * 3); // the grid line v = 1/3 runs through t0
    CHECK(CGAL::is_valid_polygon_mesh(tm));
  }
  // where P' vanishes at a sample, the constructor says so
  CHECK_THROWS_WITH(Stationary_sweep(Stationary_spine{0.5}, profile),
                    "Swept_surface_3: the trajectory is degenerate: its derivative vanishes at t = 0.500000");
}

TEST_CASE("Tessellation: too low resolutions throw instead of giving an invalid mesh", "[swept_surface]")
{
  const DS::Ellipsoid_3<K> egg(Point(1, 2, 3), 1, 2, 3);
  Mesh tm;
  CHECK(egg.tessellate(tm, 3, 2) == 6); // the smallest: a triangle and the two poles
  CHECK(tm.number_of_vertices() == 5);
  CHECK(CGAL::is_closed(tm));
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  CHECK(DS::mesh_topology(tm).genus == 0);
  for(std::size_t ru : {1, 2}) // around the periodic u: a parallel of 1 or 2 points has no area, its edges double
    for(std::size_t rv : {2, 3})
      CHECK_THROWS_WITH(egg.tessellate(tm, ru, rv), "tessellate_parametric_surface: the surface closes along u (periodic): "
                                                    "resolution_u must be at least 3 (got " + std::to_string(ru) + ")");
  CHECK(tm.number_of_vertices() == 0); // left empty
  CHECK(tm.number_of_faces() == 0);
  // between the poles: a single row of cells collapses entirely
  CHECK_THROWS_WITH(egg.tessellate(tm, 8, 1), "tessellate_parametric_surface: the surface has a pole at both ends along v: "
                                              "resolution_v must be at least 2 (got 1)");
  CHECK_THROWS_AS(egg.tessellate(tm, 0, 4), std::invalid_argument);
  // an open tube (no pole): one row of cells is a valid band
  const Curve profile = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0.5);
  const Sweep tube(Curve::segment(Point(0, 0, 0), Point(0, 0, 3)).trajectory(), profile);
  CHECK(tube.tessellate(tm, 3, 1) == 6);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  CHECK_THROWS_AS(tube.tessellate(tm, 2, 5), std::invalid_argument);
}

TEST_CASE("Sweeps: the default first normal is the circle's first direction", "[swept_surface]")
{
  // B_spline_curve_3::circle() starts along the frame the sweep picks for a tangent along its normal
  for(const Vector& n : {Vector(0, 0, 1), Vector(1, 2, 3), Vector(-3, 0.5, 0.1), Vector(0, 1, 1), Vector(1, 1, 1)}) {
    const Point c(0.5, -1, 2);
    const Curve circle = Curve::circle(c, n, 1);
    const Sweep along(Curve::segment(c, c + n).trajectory(), circle);
    const auto f = along.frame(0);
    CHECK(length((circle.point(0) - c) - f.normal) < 1e-15);
    CHECK(length((circle.point(0.25) - c) - f.binormal) < 1e-15);
  }
}

TEST_CASE("Sweeps and quadrics: bad input", "[swept_surface]")
{
  const Curve profile = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0.5);
  // a spine that does not move
  const Curve still(DS::B_spline_basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED), {Point(1, 1, 1), Point(1, 1, 1)});
  CHECK_THROWS_WITH(Sweep(still.trajectory(), profile),
                    "Swept_surface_3: the trajectory is degenerate: its derivative vanishes at t = 0.000000");
  const Trajectory line = Curve::segment(Point(0, 0, 0), Point(0, 0, 1)).trajectory();
  CHECK_THROWS_WITH(Sweep(line, profile, Vector(0, 0, 2)),
                    "Swept_surface_3: the first normal must be finite and not parallel to the tangent P'(0)");
  const double nan = std::nan("");
  CHECK_THROWS_AS(Sweep(line, profile, Vector(nan, 0, 0)), std::invalid_argument);
  Mesh tm;
  CHECK_THROWS_AS(Sweep(line, profile).tessellate(tm, 0, 4), std::invalid_argument);

  using Q = DS::Quadric_3<K>;
  CHECK_THROWS_WITH(Q({0, 0, 0, 0, 0, 0, 0, 0, 0, 1}), "Quadric_3: the coefficients a0 .. a8 are all zero: the quadric is a constant");
  CHECK_THROWS_WITH(Q({1, 1, 1, 0, 0, nan, 0, 0, 0, 1}), "Quadric_3: coefficient a5 is not finite");
  CHECK_THROWS_WITH(Q::sphere(Point(0, 0, 0), -1), "Quadric_3::sphere: parameter 'radius' must be a positive finite number (got -1)");
  CHECK_THROWS_WITH(Q::cylinder(Point(0, 0, 0), Vector(0, 0, 0), 1), "Quadric_3::cylinder: the axis must be a finite non-zero vector");
  CHECK_THROWS_WITH(Q::cone(Point(0, 0, 0), Vector(0, 0, 1), pi / 2),
                    "Quadric_3::cone: parameter 'half_angle' must be in (0, pi/2) (got 1.570796)");
  CHECK_THROWS_WITH(Q::ellipsoid(Point(nan, 0, 0), 1, 1, 1), "Quadric_3::ellipsoid: the center (axis point, apex) is not finite");
  CHECK_THROWS_WITH(DS::Ellipsoid_3<K>(Point(0, 0, 0), 1, 0, 1), "Ellipsoid_3: parameter 'b' must be a positive finite number (got 0)");
}
