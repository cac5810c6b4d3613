#include <DeformableSurface/implicit_field_2.h>
#include <DeformableSurface/image_field_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
using V = K::Vector_2;

TEST_CASE("2D implicit fields: circle distance, gradients, sampling", "[implicit_field_2]")
{
  const auto circle = DS::make_implicit_field_2<K>([](const P& p) { return std::sqrt(p.x() * p.x() + p.y() * p.y()) - 2; });
  CHECK(!circle.has_analytic_gradient());
  CHECK(circle.value(P(3, 0)) == Approx(1));
  const V g = circle.gradient(P(0, -3));
  CHECK(g.x() == Approx(0).margin(1e-8));
  CHECK(g.y() == Approx(-1).epsilon(1e-8));
  const auto quad = DS::make_implicit_field_2<K>([](const P& p) { return p.x() * p.y(); },
                                                 [](const P& p) { return V(p.y(), p.x()); });
  CHECK(quad.has_analytic_gradient());
  CHECK(quad.gradient(P(2, 5)) == V(5, 2));
  const auto img = DS::Image_field_2<K>::sample(circle, {41, 41}, {0.25, 0.25}, P(-5, -5));
  CHECK(img.value(P(2, 0)) == Approx(0).margin(1e-12));
  CHECK_THROWS_WITH(DS::make_implicit_field_2<K>([](const P&) { return 0.0; }, 0.0), Catch::Contains("'h'"));
}
