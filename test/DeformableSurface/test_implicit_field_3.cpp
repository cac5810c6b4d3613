#include <DeformableSurface/implicit_field_3.h>
#include <DeformableSurface/image_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

TEMPLATE_TEST_CASE("implicit fields: values, analytic and numerical gradients", "[implicit_field_3]", Epick, Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  using V = typename K::Vector_3;
  // a torus with radii 2 and 0.5 around the z axis
  const auto torus = [](const P& p) {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    const double q = std::sqrt(x * x + y * y) - 2;
    return std::sqrt(q * q + z * z) - 0.5;
  };
  const auto numeric = DS::make_implicit_field<K>(torus);
  CHECK(!numeric.has_analytic_gradient());
  CHECK(numeric.value(P(2.5, 0, 0)) == Approx(0).margin(1e-15));
  CHECK(numeric.value(P(2, 0, 0)) == Approx(-0.5));
  // the gradient of a distance function is its unit normal
  const V g = numeric.gradient(P(2, 0, 1));
  CHECK(CGAL::to_double(g.x()) == Approx(0).margin(1e-8));
  CHECK(CGAL::to_double(g.z()) == Approx(1).epsilon(1e-8));

  const auto sphere = DS::make_implicit_field<K>(
    [](const P& p) { return CGAL::to_double((p - CGAL::ORIGIN).squared_length()) - 1; },
    [](const P& p) { return V(2 * p.x(), 2 * p.y(), 2 * p.z()); });
  CHECK(sphere.has_analytic_gradient());
  CHECK(sphere.gradient(P(1, 2, 3)) == V(2, 4, 6));
  // the numerical gradient agrees with the analytic one
  const auto sphere_numeric =
    DS::make_implicit_field<K>([](const P& p) { return CGAL::to_double((p - CGAL::ORIGIN).squared_length()) - 1; }, 1e-4);
  const V gn = sphere_numeric.gradient(P(1, 2, 3));
  CHECK(CGAL::to_double(gn.y()) == Approx(4).epsilon(1e-8));
}

TEST_CASE("an implicit field makes a test image", "[implicit_field_3]")
{
  using P = Epick::Point_3;
  const auto ball = DS::make_implicit_field<Epick>(
    [](const P& p) { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) < 1 ? 1.0 : 0.0; });
  const auto img = DS::Image_field_3<Epick>::sample(ball, {21, 21, 21}, {0.125, 0.125, 0.125}, P(-1.25, -1.25, -1.25));
  CHECK(img.value(P(0, 0, 0)) == 1);
  CHECK(img.value(P(-1.25, -1.25, -1.25)) == 0);
  CHECK_THROWS_WITH(DS::make_implicit_field<Epick>([](const P&) { return 0.0; }, -1.0), Catch::Contains("'h'"));
}
