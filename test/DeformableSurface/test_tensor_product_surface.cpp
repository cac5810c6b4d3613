#include <DeformableSurface/tensor_product_surface.h>

#include <DeformableSurface/mesh_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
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
  CHECK(tm.number_of_vertices() == 33 * 5); // the seam is duplicated: the clamped circle is not periodic
  CHECK(DS::mesh_topology(tm).components == 1);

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
