#include <DeformableSurface/tensor_product_surface.h>

#include <DeformableSurface/mesh_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Surface = DS::Tensor_product_surface_3<K>;
using Basis = DS::B_spline_basis;

namespace {
constexpr double pi = 3.14159265358979323846;

double length(const Vector& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }

// a NURBS cylinder of radius 1 and height 2: the exact circle from 9 control points (degree 2,
// knots 0 0 0 1/4 1/4 1/2 1/2 3/4 3/4 1 1 1, weights 1, sqrt(2)/2, ...) times a line
Surface cylinder()
{
  const double w = std::sqrt(0.5);
  const double circle[9][3] = {{1, 0, 1}, {1, 1, w}, {0, 1, 1}, {-1, 1, w}, {-1, 0, 1}, {-1, -1, w}, {0, -1, 1}, {1, -1, w}, {1, 0, 1}};
  std::vector<Point> control;
  std::vector<double> weights;
  for(int j = 0; j < 2; ++j)
    for(const auto& c : circle) {
      control.emplace_back(c[0], c[1], 2.0 * j);
      weights.push_back(c[2]);
    }
  return Surface(Basis(2, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}), Basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED),
                 control, weights);
}
} // namespace

TEST_CASE("B-spline bases: partition of unity, derivatives, knot types", "[tensor_product_surface]")
{
  for(auto type : {DS::Knot_vector_type::CLAMPED, DS::Knot_vector_type::OPEN, DS::Knot_vector_type::PERIODIC})
    for(int p : {0, 1, 2, 3, 5}) {
      if(p == 0 && type == DS::Knot_vector_type::PERIODIC)
        continue;
      const Basis b = Basis::uniform(p, 8, type);
      CHECK(b.number_of_functions() == 8);
      const auto dom = b.domain();
      for(int s = 0; s <= 40; ++s) {
        const double u = dom.first + (dom.second - dom.first) * s / 40.0;
        Eigen::MatrixXd N;
        b.evaluate(u, 2, N);
        CHECK(N.row(0).sum() == Approx(1).epsilon(1e-12));
        CHECK(N.row(0).minCoeff() >= -1e-14);
        if(p >= 1)
          CHECK(N.row(1).sum() == Approx(0).margin(1e-9));
        // derivatives against central differences of the values (inside a span)
        if(p >= 2 && s > 0 && s < 40) {
          const double h = 1e-6;
          Eigen::MatrixXd Np, Nm;
          const std::size_t f = b.evaluate(u, 0, N), fp = b.evaluate(u + h, 0, Np), fm = b.evaluate(u - h, 0, Nm);
          Eigen::MatrixXd D;
          b.evaluate(u, 1, D);
          if(f == fp && f == fm)
            for(int j = 0; j <= p; ++j)
              CHECK(D(1, j) == Approx((Np(0, j) - Nm(0, j)) / (2 * h)).margin(1e-5));
        }
      }
    }
  // a clamped basis interpolates: N_0(0) = 1, N_{n-1}(1) = 1
  Eigen::MatrixXd N;
  const Basis c = Basis::uniform(3, 6, DS::Knot_vector_type::CLAMPED);
  CHECK(c.evaluate(0, 0, N) == 0);
  CHECK(N(0, 0) == Approx(1));
  CHECK(c.evaluate(1, 0, N) == 2);
  CHECK(N(0, 3) == Approx(1));
}

TEST_CASE("Bezier, B-spline and NURBS surfaces evaluate exactly", "[tensor_product_surface]")
{
  // a bilinear Bezier patch is the hyperbolic paraboloid through its corners
  const Surface hyperbolic = Surface::bezier(1, 1, {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 1)});
  for(double u : {0.0, 0.3, 1.0})
    for(double v : {0.0, 0.6, 1.0}) {
      const auto e = hyperbolic.evaluate(u, v);
      CHECK(CGAL::to_double(CGAL::squared_distance(e.point, Point(u, v, u * v))) < 1e-24);
      CHECK(length(e.du - Vector(1, 0, v)) < 1e-12);
      CHECK(length(e.dv - Vector(0, 1, u)) < 1e-12);
      CHECK(length(e.duv - Vector(0, 0, 1)) < 1e-12);
    }
  // a bicubic Bezier patch reproduces a cubic height field whose control net samples it (x, y linear)
  std::vector<Point> net;
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      net.emplace_back(i / 3.0, j / 3.0, 0.0);
  const Surface flat = Surface::bezier(3, 3, net);
  CHECK(CGAL::to_double(CGAL::squared_distance(flat.point(0.37, 0.81), Point(0.37, 0.81, 0))) < 1e-24);

  // the NURBS cylinder is exact: radius 1 everywhere, normals radial, derivatives consistent
  const Surface cyl = cylinder();
  double worst = 0, worst_normal = 0;
  for(int a = 0; a <= 50; ++a)
    for(int b = 0; b <= 4; ++b) {
      const auto e = cyl.evaluate(a / 50.0, b / 4.0);
      const double r = std::hypot(CGAL::to_double(e.point.x()), CGAL::to_double(e.point.y()));
      worst = (std::max)(worst, std::abs(r - 1));
      const Vector radial(e.point.x(), e.point.y(), 0);
      worst_normal = (std::max)(worst_normal, 1 - std::abs(CGAL::to_double(e.normal * radial)) / length(radial));
      // first and second derivatives against central differences
      const double h = 1e-5, u = std::clamp(a / 50.0, 0.01, 0.99), v = b / 4.0;
      const auto c = cyl.evaluate(u, v);
      // (the double knots of the circle make its parameterization only C0 there: skip them)
      if(std::abs(u - 0.25) > 0.02 && std::abs(u - 0.5) > 0.02 && std::abs(u - 0.75) > 0.02) {
        const Vector fd = (cyl.point(u + h, v) - cyl.point(u - h, v)) / (2 * h);
        CHECK(length(c.du - fd) < 1e-6 * (1 + length(fd)));
        const Vector fdd = (cyl.evaluate(u + h, v).du - cyl.evaluate(u - h, v).du) / (2 * h);
        CHECK(length(c.duu - fdd) < 1e-4 * (1 + length(fdd)));
      }
    }
  CHECK(worst < 1e-12);
  CHECK(worst_normal < 1e-12);
}

TEST_CASE("Tessellation: an open patch, a closed periodic tube", "[tensor_product_surface]")
{
  CGAL::Surface_mesh<Point> tm;
  const Surface cyl = cylinder();
  CHECK(cyl.tessellate(tm, 32, 4) == 2 * 32 * 4);
  // the clamped circle is not periodic, but its seam rows coincide: welded into a tube
  CHECK_FALSE(cyl.is_periodic_u());
  CHECK(tm.number_of_vertices() == 32 * 5);
  const auto tube = DS::mesh_topology(tm);
  CHECK(tube.components == 1);
  CHECK(tube.boundary_loops == 2);
  CHECK(tube.genus == 0);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  // an open patch (no weld): the whole grid
  const Surface patch = Surface::bezier(1, 1, {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 1)});
  CHECK(patch.tessellate(tm, 1, 1) == 2);
  CHECK(tm.number_of_vertices() == 4);
  CHECK(patch.tessellate(tm, 5, 3) == 2 * 5 * 3);
  CHECK(tm.number_of_vertices() == 6 * 4);
  // a resolution below 3 around the welded seam would double its edges
  CHECK_THROWS_WITH(cyl.tessellate(tm, 2, 4), "tessellate_parametric_surface: the surface closes along u (its first and last "
                                              "columns of points coincide): resolution_u must be at least 3 (got 2)");
  CHECK(tm.number_of_vertices() == 0); // left empty
  CHECK(cyl.tessellate(tm, 3, 1) == 2 * 3);

  // a periodic direction closes: a torus of periodic cubic B-splines in both directions
  const std::size_t n = 8, m = 6;
  std::vector<Point> control;
  for(std::size_t j = 0; j < m; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      const double a = 2 * pi * double(i) / double(n), b = 2 * pi * double(j) / double(m);
      control.emplace_back((3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b));
    }
  const Surface torus(Basis::uniform(3, n, DS::Knot_vector_type::PERIODIC), Basis::uniform(3, m, DS::Knot_vector_type::PERIODIC),
                      control);
  CHECK(torus.tessellate(tm, 40, 20) == 2 * 40 * 20);
  const auto t = DS::mesh_topology(tm);
  CHECK(t.is_closed());
  CHECK(t.genus == 1);
  CHECK(tm.number_of_vertices() == 40 * 20);
  // smooth across the seam: the point and the derivative agree at both ends of the period
  const auto dom = torus.basis_u().domain();
  CHECK(CGAL::to_double(CGAL::squared_distance(torus.point(dom.first, 0.3 + 3), torus.point(dom.second, 0.3 + 3))) < 1e-20);
  CHECK(length(torus.evaluate(dom.first, 4).du - torus.evaluate(dom.second, 4).du) < 1e-9);
}

TEST_CASE("Tensor-product surfaces: bad input", "[tensor_product_surface]")
{
  CHECK_THROWS_AS(Basis(-1, {0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(Basis(2, {0, 0, 1, 1}), std::invalid_argument);            // too few knots
  CHECK_THROWS_AS(Basis(1, {0, 1, 0.5, 2}), std::invalid_argument);          // decreasing
  CHECK_THROWS_AS(Basis(1, {0, 0, 0, 0}), std::invalid_argument);            // empty domain
  CHECK_THROWS_AS(Basis::uniform(3, 2, DS::Knot_vector_type::CLAMPED), std::invalid_argument);
  const double nan = std::nan("");
  CHECK_THROWS_AS(Basis(1, {0, nan, 1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(Surface::bezier(1, 1, {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}), std::invalid_argument);
  CHECK_THROWS_AS(Surface::bezier(1, 1, {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(nan, 1, 1)}), std::invalid_argument);
  CHECK_THROWS_AS(Surface(Basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED), Basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED),
                          {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 1)}, {1, 1, 0, 1}),
                  std::invalid_argument);
  CGAL::Surface_mesh<Point> tm;
  CHECK_THROWS_AS(cylinder().tessellate(tm, 0, 3), std::invalid_argument);
  // on the Simple_cartesian kernel
  using CK = CGAL::Simple_cartesian<double>;
  const auto s = DS::Tensor_product_surface_3<CK>::bezier(1, 1, {CK::Point_3(0, 0, 0), CK::Point_3(1, 0, 0), CK::Point_3(0, 1, 0), CK::Point_3(1, 1, 1)});
  CHECK(s.point(0.5, 0.5).z() == Approx(0.25));
}

// ---------------------------------------------------------------------------------------------
// NURBS curves and the NURBS constructions

using Curve = DS::B_spline_curve_3<K>;

namespace {
double distance_to_axis_z(const Point& p) { return std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y())); }

// the distance from p to the torus of radii R (around z) and r
double torus_distance(const Point& p, double R, double r)
{
  return std::abs(std::hypot(distance_to_axis_z(p) - R, CGAL::to_double(p.z())) - r);
}
} // namespace

TEST_CASE("NURBS curves: the exact circle, derivatives, the trajectory adapter", "[tensor_product_surface]")
{
  // a circle in a tilted plane: on the circle to the last bits, in the plane, tangent orthogonal to the radius
  const Point c(1, -2, 0.5);
  const Vector n(1, 2, 3);
  const double r = 2.5;
  const Curve circle = Curve::circle(c, n, r);
  CHECK(circle.number_of_control_points() == 9);
  CHECK(circle.degree() == 2);
  CHECK(circle.weight(1) == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(circle.basis().knots() == std::vector<double>{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1});
  double worst_radius = 0, worst_plane = 0, worst_tangent = 0;
  for(int s = 0; s <= 400; ++s) {
    const auto e = circle.evaluate(s / 400.0);
    const Vector q = e.point - c;
    worst_radius = (std::max)(worst_radius, std::abs(length(q) - r));
    worst_plane = (std::max)(worst_plane, std::abs(CGAL::to_double(q * n)) / length(n));
    worst_tangent = (std::max)(worst_tangent, std::abs(CGAL::to_double(q * e.derivative)) / (r * length(e.derivative)));
  }
  CHECK(worst_radius < 1e-12);
  CHECK(worst_plane < 1e-12);
  CHECK(worst_tangent < 1e-12);
  // it starts at c + r e1 (e1 from the axis least aligned with n: x here) and turns counterclockwise around n
  const Vector e1 = Vector(1, 0, 0) - (1.0 / 14) * n; // x minus its component along n (|n|^2 = 14)
  CHECK(length(circle.point(0) - (c + (r / length(e1)) * e1)) < 1e-12);
  CHECK(CGAL::to_double(CGAL::cross_product(circle.point(0) - c, circle.point(0.1) - c) * n) > 0);
  // a quarter of the parameter is a quarter turn
  CHECK(std::abs(CGAL::to_double((circle.point(0) - c) * (circle.point(0.25) - c))) < 1e-12);
  // C^1 across the double knots (the standard circle's derivative is continuous there)
  CHECK(length(circle.evaluate(0.25 - 1e-12).derivative - circle.evaluate(0.25 + 1e-12).derivative) < 1e-6);

  // the rational derivatives against central differences, on a cubic NURBS with unequal weights
  const Curve bumpy(Basis(3, {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1}),
                    {Point(0, 0, 0), Point(1, 2, 0), Point(2, -1, 1), Point(3, 3, 2), Point(4, 0, -1), Point(5, 1, 0)},
                    {1, 0.5, 2, 1.5, 0.7, 1});
  const double h = 1e-5;
  for(double t : {0.1, 0.2, 0.45, 0.6, 0.85, 0.95}) {
    const auto e = bumpy.evaluate(t);
    const Vector fd = (bumpy.point(t + h) - bumpy.point(t - h)) / (2 * h);
    const Vector fdd = (bumpy.evaluate(t + h).derivative - bumpy.evaluate(t - h).derivative) / (2 * h);
    CHECK(length(e.derivative - fd) < 1e-7 * (1 + length(fd)));
    CHECK(length(e.second_derivative - fdd) < 1e-5 * (1 + length(fdd)));
  }
  // the circle's derivatives inside the quarters, against central differences
  for(double t : {0.1, 0.4, 0.6, 0.9}) {
    const auto e = circle.evaluate(t);
    CHECK(length(e.derivative - (circle.point(t + h) - circle.point(t - h)) / (2 * h)) < 1e-6);
    CHECK(length(e.second_derivative - (circle.evaluate(t + h).derivative - circle.evaluate(t - h).derivative) / (2 * h)) < 1e-4);
  }

  // the trajectory maps [0, 1] to the domain: an open cubic basis has the domain [3, 6]
  const Curve open(Basis::uniform(3, 6, DS::Knot_vector_type::OPEN),
                   {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 1), Point(3, 1, 1), Point(4, 0, 0), Point(5, 1, 2)});
  CHECK(open.domain() == std::make_pair(3.0, 6.0));
  const auto traj = open.trajectory();
  CHECK(length(traj.point(0) - open.point(3)) == 0);
  CHECK(length(traj.point(1) - open.point(6)) == 0);
  CHECK(length(traj.point(0.5) - open.point(4.5)) == 0);
  CHECK(length(traj.derivative(0.3) - 3 * open.evaluate(3.9).derivative) < 1e-12);
  CHECK(length(traj.second_derivative(0.3) - 9 * open.evaluate(3.9).second_derivative) < 1e-12);
  const Vector fd = (traj.point(0.3 + h) - traj.point(0.3 - h)) / (2 * h);
  CHECK(length(traj.derivative(0.3) - fd) < 1e-7 * length(fd));
  // a segment
  const Curve seg = Curve::segment(Point(1, 2, 3), Point(3, 2, 1));
  CHECK(length(seg.point(0.25) - Point(1.5, 2, 2.5)) < 1e-15);
  CHECK(length(seg.evaluate(0.7).derivative - Vector(2, 0, -2)) < 1e-15);
}

TEST_CASE("Surfaces of revolution: the exact cylinder, cone and torus", "[tensor_product_surface]")
{
  const Point o(0, 0, 0);
  const Vector z(0, 0, 1);
  // a segment parallel to the axis: the cylinder of radius 1, height 2 (z = 2 v: the profile's parameter)
  const Surface cyl = DS::make_surface_of_revolution(Curve::segment(Point(1, 0, 0), Point(1, 0, 2)), o, z);
  CHECK(cyl.basis_u().knots() == std::vector<double>{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1});
  double worst = 0, worst_normal = 0;
  for(int a = 0; a <= 64; ++a)
    for(int b = 0; b <= 4; ++b) {
      const auto e = cyl.evaluate(a / 64.0, b / 4.0);
      worst = (std::max)({worst, std::abs(distance_to_axis_z(e.point) - 1), std::abs(CGAL::to_double(e.point.z()) - b / 2.0)});
      // outward: the normal is the radial direction
      worst_normal = (std::max)(worst_normal, length(e.normal - Vector(e.point.x(), e.point.y(), 0)));
    }
  CHECK(worst < 1e-12);
  CHECK(worst_normal < 1e-12);
  // u is the turn: counterclockwise around the axis, a quarter at u = 1/4
  CHECK(length(cyl.point(0.25, 0) - Point(0, 1, 0)) < 1e-15);

  // a segment from the axis: the cone r = 1 - z / 2, with its apex a pole (one vertex)
  const Surface cone = DS::make_surface_of_revolution(Curve::segment(Point(0, 0, 2), Point(1, 0, 0)), o, z);
  worst = 0;
  for(int a = 0; a <= 64; ++a)
    for(int b = 0; b <= 8; ++b) {
      const Point p = cone.point(a / 64.0, b / 8.0);
      worst = (std::max)(worst, std::abs(distance_to_axis_z(p) - (1 - CGAL::to_double(p.z()) / 2)));
    }
  CHECK(worst < 1e-12);
  CGAL::Surface_mesh<Point> tm;
  CHECK(cone.tessellate(tm, 32, 8) == 2 * 32 * 8 - 32);
  std::size_t apex = 0;
  for(auto v : tm.vertices())
    apex += distance_to_axis_z(tm.point(v)) < 1e-12 ? 1 : 0;
  CHECK(apex == 1);

  // a circle in a plane through the axis: the torus of radii 3 and 1, every tessellated vertex on it
  const Curve section = Curve::circle(Point(3, 0, 0), Vector(0, 1, 0), 1);
  const Surface torus = DS::make_surface_of_revolution(section, o, z);
  CHECK(torus.tessellate(tm, 48, 24) == 2 * 48 * 24);
  worst = 0;
  for(auto v : tm.vertices())
    worst = (std::max)(worst, torus_distance(tm.point(v), 3, 1));
  CHECK(worst < 1e-12);
  worst = 0;
  for(int a = 0; a <= 97; ++a)
    for(int b = 0; b <= 53; ++b)
      worst = (std::max)(worst, torus_distance(torus.point(a / 97.0, b / 53.0), 3, 1));
  CHECK(worst < 1e-12);
  // neither direction is a periodic basis, but the seam rows (the full turn, the closed section)
  // coincide: the tessellation welds them into a closed torus
  CHECK_FALSE(torus.is_periodic_u());
  CHECK_FALSE(torus.is_periodic_v());
  CHECK(tm.number_of_vertices() == 48 * 24);
  const auto topo = DS::mesh_topology(tm);
  CHECK(topo.is_closed());
  CHECK(topo.genus == 1);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  CGAL::Polygon_mesh_processing::stitch_borders(tm); // nothing left to stitch
  CHECK(tm.number_of_vertices() == 48 * 24);
  // the first derivatives against central differences (inside the arcs)
  for(double u : {0.1, 0.4, 0.6, 0.9})
    for(double v : {0.15, 0.35, 0.65}) {
      const double h = 1e-6;
      const auto e = torus.evaluate(u, v);
      CHECK(length(e.du - (torus.point(u + h, v) - torus.point(u - h, v)) / (2 * h)) < 1e-6 * length(e.du));
      CHECK(length(e.dv - (torus.point(u, v + h) - torus.point(u, v - h)) / (2 * h)) < 1e-6 * length(e.dv));
      CHECK(length(e.duv - (torus.evaluate(u + h, v).dv - torus.evaluate(u - h, v).dv) / (2 * h)) < 1e-4 * (1 + length(e.duv)));
    }

  // partial turns: 1, 2 and 3 arcs; the last row is at the angle, every point on the cylinder
  for(double angle : {CGAL_PI / 3, CGAL_PI, 1.5 * CGAL_PI, 1.75 * CGAL_PI}) {
    const Surface part = DS::make_surface_of_revolution(Curve::segment(Point(2, 0, 0), Point(2, 0, 1)), Point(0, 0, 5), z, angle);
    const int arcs = angle <= CGAL_PI / 2 ? 1 : angle <= CGAL_PI ? 2 : angle <= 1.5 * CGAL_PI ? 3 : 4;
    CHECK(part.basis_u().number_of_functions() == std::size_t(2 * arcs + 1));
    CHECK(length(part.point(1, 0) - Point(2 * std::cos(angle), 2 * std::sin(angle), 0)) < 1e-12);
    double w = 0;
    for(int a = 0; a <= 50; ++a)
      w = (std::max)(w, std::abs(distance_to_axis_z(part.point(a / 50.0, 0.5)) - 2));
    CHECK(w < 1e-12);
  }
  // an axis through another point, along another direction: distances to that axis are kept
  const Point q(1, 1, 1);
  const Vector d(1, -1, 2);
  const Curve prof = Curve::segment(Point(3, 0, 0), Point(2, 4, -1));
  const Surface tilted = DS::make_surface_of_revolution(prof, q, d);
  for(double v : {0.0, 0.3, 1.0}) {
    const Point p0 = prof.point(v);
    auto axis_distance = [&](const Point& p) { return length(CGAL::cross_product(p - q, d)) / length(d); };
    for(double u : {0.0, 0.2, 0.5, 0.77}) {
      const Point p = tilted.point(u, v);
      CHECK(axis_distance(p) == Approx(axis_distance(p0)).epsilon(1e-12));
      CHECK(CGAL::to_double((p - q) * d) == Approx(CGAL::to_double((p0 - q) * d)).epsilon(1e-12));
    }
  }
}

TEST_CASE("Surfaces of revolution: poles and the seam far from the origin", "[tensor_product_surface]")
{
  // a profile from the axis to the axis (an oblique one through (o, o, o)): a closed genus-0 mesh of
  // 15 parallels of 32 vertices and two poles, at every offset o
  const double n = std::sqrt(14.0), r5 = std::sqrt(5.0);
  const double d[3] = {1 / n, 2 / n, 3 / n}, e[3] = {2 / r5, -1 / r5, 0};
  for(double o : {0.0, 1e3, 1e6, 1e9, 1e12}) {
    const Curve profile(Basis(2, {0, 0, 0, 1, 1, 1}), {Point(o - d[0], o - d[1], o - d[2]), Point(o + e[0], o + e[1], o + e[2]),
                                                      Point(o + d[0], o + d[1], o + d[2])});
    const Surface s = DS::make_surface_of_revolution(profile, Point(o, o, o), Vector(1, 2, 3));
    // the pole rows are the profile's end points themselves
    for(std::size_t i = 0; i < s.basis_u().number_of_functions(); ++i) {
      CHECK(s.control_point(i, 0) == profile.control_point(0));
      CHECK(s.control_point(i, 2) == profile.control_point(2));
    }
    CGAL::Surface_mesh<Point> tm;
    CHECK(s.tessellate(tm, 32, 16) == 2 * 32 * 16 - 2 * 32);
    CHECK(tm.number_of_vertices() == 32 * 15 + 2);
    const auto topo = DS::mesh_topology(tm);
    CHECK(topo.is_closed());
    CHECK(topo.genus == 0);
    CHECK(topo.components == 1);
  }
}

TEST_CASE("Ruled surfaces: the bilinear patch, common bases", "[tensor_product_surface]")
{
  // two skew lines: the hyperbolic paraboloid z = x y
  const Surface hp = DS::make_ruled_surface(Curve::segment(Point(0, 0, 0), Point(1, 0, 0)), Curve::segment(Point(0, 1, 0), Point(1, 1, 1)));
  for(double u : {0.0, 0.25, 0.8, 1.0})
    for(double v : {0.0, 0.4, 1.0}) {
      const auto e = hp.evaluate(u, v);
      CHECK(length(e.point - Point(u, v, u * v)) < 1e-15);
      CHECK(length(e.du - Vector(1, 0, v)) < 1e-14);
      CHECK(length(e.dv - Vector(0, 1, u)) < 1e-14);
      CHECK(length(e.duv - Vector(0, 0, 1)) < 1e-14);
    }
  // the same basis: the control net is the two curves' (no refinement)
  const Curve c1 = Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 1), c2 = Curve::circle(Point(0, 0, 3), Vector(0, 0, 1), 2);
  const Surface frustum = DS::make_ruled_surface(c1, c2);
  CHECK(frustum.basis_u().knots() == c1.basis().knots());
  for(double u : {0.1, 0.3, 0.6})
    for(double v : {0.0, 0.5, 1.0}) {
      const Point p = frustum.point(u, v);
      CHECK(distance_to_axis_z(p) == Approx(1 + v).epsilon(1e-12)); // equal weights: the parameter v itself
      CHECK(CGAL::to_double(p.z()) == Approx(3 * v).margin(1e-12));
    }

  // different bases (degree 1 vs a rational quadratic circle vs a cubic over [0, 2]): brought to a
  // common one without changing either curve; the rulings are the segments a(u) b(u)
  const Curve line = Curve::segment(Point(-1, -1, -1), Point(1, 1, -1));
  const Curve cubic(Basis(3, {0, 0, 0, 0, 0.5, 1.5, 2, 2, 2, 2}),
                    {Point(0, 0, 1), Point(1, 2, 1), Point(2, 0, 2), Point(3, 3, 1), Point(4, 0, 1), Point(5, 1, 1)});
  struct Pair
  {
    const Curve *a, *b;
  };
  for(const Pair& pr : {Pair{&line, &c1}, Pair{&c1, &cubic}, Pair{&cubic, &line}, Pair{&line, &cubic}}) {
    const Curve &a = *pr.a, &b = *pr.b;
    const Surface s = DS::make_ruled_surface(a, b);
    CHECK(s.basis_u().degree() == (std::max)(a.degree(), b.degree()));
    CHECK(s.domain_u() == a.domain());
    const auto da = a.domain(), db = b.domain();
    double w = 0, off = 0;
    for(int k = 0; k <= 40; ++k) {
      const double x = k / 40.0, ua = da.first + x * (da.second - da.first), ub = db.first + x * (db.second - db.first);
      const Point pa = a.point(ua), pb = b.point(ub);
      w = (std::max)({w, length(s.point(ua, 0) - pa), length(s.point(ua, 1) - pb)});
      const Point m = s.point(ua, 0.37);
      off = (std::max)(off, length(CGAL::cross_product(m - pa, pb - pa)) / length(pb - pa)); // on the segment's line
      CHECK(CGAL::to_double((m - pa) * (pb - m)) >= -1e-12);                                 // between its ends
    }
    CHECK(w < 1e-12);
    CHECK(off < 1e-12);
  }
}

TEST_CASE("Ruled surfaces: a curve that jumps at a knot of multiplicity p + 1, null basis functions", "[tensor_product_surface]")
{
  // the distance between s(., 0) and a, s(., 1) and b, away from the jumps at u = 0.5 (one-sided there)
  auto error = [](const Surface& s, const Curve& a, const Curve& b) {
    double e = 0;
    for(int k = 0; k <= 200; ++k) {
      const double u = k / 200.0;
      if(k == 100)
        continue;
      e = (std::max)({e, length(s.point(u, 0) - a.point(u)), length(s.point(u, 1) - b.point(u))});
    }
    for(double u : {0.5 - 1e-9, 0.5 + 1e-9})
      e = (std::max)({e, length(s.point(u, 0) - a.point(u)), length(s.point(u, 1) - b.point(u))});
    return e;
  };
  // a polyline that jumps at u = 1/2 (degree 1, the interior knot twice), elevated to degree 2
  const Curve jump(Basis(1, {0, 0, 0.5, 0.5, 1, 1}), {Point(0, 1, 0), Point(0.5, 1, 0), Point(0.6, 1, 1), Point(1, 1, 0)});
  const Curve arc(Basis(2, {0, 0, 0, 1, 1, 1}), {Point(0, 2, 0), Point(0.5, 2, 1), Point(1, 2, 0)});
  CHECK(length(jump.point(0.5 - 1e-12) - Point(0.5, 1, 0)) < 1e-9);
  CHECK(length(jump.point(0.5 + 1e-12) - Point(0.6, 1, 1)) < 1e-9);
  for(const bool swap : {false, true}) {
    const Curve &a = swap ? jump : arc, &b = swap ? arc : jump;
    const Surface s = DS::make_ruled_surface(a, b);
    CHECK(s.basis_u().degree() == 2);
    CHECK(error(s, a, b) < 1e-12);
    // the jump stays: the knot has multiplicity p + 1 = 3, and the rulings on both sides are the curves'
    const auto& t = s.basis_u().knots();
    CHECK(std::count(t.begin(), t.end(), 0.5) == 3);
  }
  // the discontinuous curve of the higher degree is not elevated, only refined
  const Curve jump2(Basis(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}),
                    {Point(0, 0, 0), Point(0.2, 0, 1), Point(0.5, 0, 0), Point(0.5, 0, 2), Point(0.8, 0, 3), Point(1, 0, 2)});
  const Curve seg = Curve::segment(Point(0, 1, 0), Point(1, 1, 0));
  CHECK(error(DS::make_ruled_surface(jump2, seg), jump2, seg) < 1e-12);
  CHECK(error(DS::make_ruled_surface(seg, jump2), seg, jump2) < 1e-12);
  CHECK(error(DS::make_ruled_surface(jump, jump2), jump, jump2) < 1e-12);
  // a knot repeated p + 2 times (at an end, inside) makes a basis function that vanishes: dropped,
  // whatever its control point
  const Curve extra(Basis(2, {0, 0, 0, 0, 1, 1, 1}), {Point(5, 5, 5), Point(0, 1, 0), Point(0.5, 1, 1), Point(1, 1, 0)});
  const Surface se = DS::make_ruled_surface(seg, extra);
  CHECK(error(se, seg, extra) < 1e-12);
  CHECK(se.basis_u().knots() == std::vector<double>{0, 0, 0, 1, 1, 1});
  CHECK(se.basis_u().number_of_functions() == 3);
  const Curve inner(Basis(1, {0, 0, 0.5, 0.5, 0.5, 1, 1}), {Point(0, 1, 0), Point(0.5, 1, 0), Point(9, 9, 9), Point(0.6, 1, 1), Point(1, 1, 0)});
  CHECK(error(DS::make_ruled_surface(arc, inner), arc, inner) < 1e-12);
}

TEST_CASE("NURBS curves and constructions: bad input", "[tensor_product_surface]")
{
  const Basis quad = Basis::uniform(2, 4, DS::Knot_vector_type::CLAMPED);
  CHECK_THROWS_WITH(Curve(quad, {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)}),
                    "B_spline_curve_3: the basis needs 4 control points (got 3)");
  CHECK_THROWS_WITH(Curve(quad, {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0)}, {1, 1, 1}),
                    "B_spline_curve_3: there must be one weight per control point (4, got 3)");
  CHECK_THROWS_WITH(Curve(quad, {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0)}, {1, -1, 1, 1}),
                    "B_spline_curve_3: weight 1 must be positive and finite");
  const double nan = std::nan("");
  CHECK_THROWS_WITH(Curve(quad, {Point(0, 0, 0), Point(1, nan, 0), Point(2, 0, 0), Point(3, 0, 0)}),
                    "B_spline_curve_3: control point 1 is not finite");
  CHECK_THROWS_WITH(Curve::circle(Point(0, 0, 0), Vector(0, 0, 0), 1), "B_spline_curve_3::circle: the normal must be a finite non-zero vector");
  CHECK_THROWS_WITH(Curve::circle(Point(0, 0, 0), Vector(0, 0, 1), 0),
                    "B_spline_curve_3::circle: parameter 'radius' must be a positive finite number (got 0)");
  const Curve seg = Curve::segment(Point(1, 0, 0), Point(1, 0, 1));
  CHECK_THROWS_WITH(DS::make_surface_of_revolution(seg, Point(0, 0, 0), Vector(0, 0, 0)),
                    "make_surface_of_revolution: the axis direction must be a finite non-zero vector");
  CHECK_THROWS_WITH(DS::make_surface_of_revolution(seg, Point(0, 0, 0), Vector(0, 0, 1), 0.0),
                    "make_surface_of_revolution: the angle must be in (0, 2 pi] (got 0.000000)");
  CHECK_THROWS_AS(DS::make_surface_of_revolution(seg, Point(0, 0, 0), Vector(0, 0, 1), 7.0), std::invalid_argument);
  CHECK_THROWS_AS(DS::make_surface_of_revolution(seg, Point(0, 0, 0), Vector(0, 0, 1), nan), std::invalid_argument);
  CHECK_THROWS_AS(DS::make_surface_of_revolution(seg, Point(nan, 0, 0), Vector(0, 0, 1)), std::invalid_argument);
  // bases that cannot be brought to a common one
  const Curve periodic(Basis::uniform(3, 5, DS::Knot_vector_type::PERIODIC),
                       {Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 0), Point(1, 1, 1)});
  CHECK_THROWS_WITH(DS::make_ruled_surface(seg, periodic),
                    "make_ruled_surface: the curves' bases differ and the second curve's is periodic: only clamped bases can be brought to a common one");
  const Curve open(Basis::uniform(1, 3, DS::Knot_vector_type::OPEN), {Point(0, 0, 0), Point(1, 0, 0), Point(2, 1, 0)});
  CHECK_THROWS_WITH(DS::make_ruled_surface(open, seg),
                    "make_ruled_surface: the curves' bases differ and the first curve's is not clamped (end knots repeated p + 1 times): only clamped bases can be brought to a common one");
  const Curve steps(Basis::uniform(0, 2, DS::Knot_vector_type::CLAMPED), {Point(0, 0, 0), Point(1, 0, 0)});
  CHECK_THROWS_WITH(DS::make_ruled_surface(steps, seg),
                    "make_ruled_surface: the curves' degrees differ and the first curve has degree 0, which is not elevated");
  // a periodic curve with itself is fine (the same basis)
  CHECK(DS::make_ruled_surface(periodic, periodic).is_periodic_u());
}

TEST_CASE("Greville abscissae: control values at them reproduce the linear function", "[tensor_product_surface]")
{
  for(const Basis& b : {Basis::uniform(3, 7, DS::Knot_vector_type::CLAMPED), Basis(2, {0, 0, 0, 0.2, 0.7, 0.7, 1, 1, 1}),
                        Basis::uniform(1, 4, DS::Knot_vector_type::OPEN)}) {
    const std::vector<double> g = b.greville_abscissae();
    REQUIRE(g.size() == b.number_of_functions());
    const auto dom = b.domain();
    for(double u = dom.first; u <= dom.second; u += 0.05 * (dom.second - dom.first)) {
      Eigen::MatrixXd values;
      const std::size_t first = b.evaluate(u, 0, values);
      double x = 0;
      for(Eigen::Index j = 0; j < values.cols(); ++j)
        x += values(0, j) * g[first + std::size_t(j)];
      CHECK(x == Approx(u).margin(1e-13));
    }
  }
}
