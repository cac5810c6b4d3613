#include <DeformableSurface/speed_functions.h>

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/implicit_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;
using V = K::Vector_3;
using FP = DS::Front_point<K>;

namespace {
FP front(P p, V n, double curvature)
{
  FP q;
  q.position = p;
  q.normal = n;
  q.curvature = curvature;
  return q;
}
} // namespace

TEST_CASE("speed functions follow their formulas with the design's signs", "[speed_functions]")
{
  const FP q = front(P(2, 0, 0), V(1, 0, 0), -0.5); // on a sphere of radius 2: H = -1/2
  CHECK(DS::Constant_speed(3)(q) == 3);
  CHECK(DS::Curvature_speed(2)(q) == -1); // mean-curvature flow shrinks the sphere
  CHECK(DS::Stopped_curvature_speed<DS::Unit_field<K>>(1, {})(q) == Approx(0.5));

  // g(p) = x with gradient (1, 0, 0): F = g (v + H) - grad g . n
  const auto g = DS::make_implicit_field<K>([](const P& p) { return p.x(); }, [](const P&) { return V(1, 0, 0); });
  const DS::Weighted_minimal_surface_speed<decltype(g)> wms(1, g);
  CHECK(wms(q) == Approx(2 * (1 - 0.5) - 1));
  // facing down the gradient, the advection term pushes forward
  CHECK(wms(front(P(2, 0, 0), V(-1, 0, 0), -0.5)) == Approx(2 * 0.5 + 1));
  CHECK(DS::Stopped_curvature_speed<decltype(g)>(1, g)(q) == Approx(2 * 0.5));

  // an image as the stopping field: its edge-stopping g is ~0 on the edge, so the front stops there
  const auto step = DS::Image_field_3<K>::sample(
    DS::make_implicit_field<K>([](const P& p) { return p.x() < 5 ? 0.0 : 100.0; }), {21, 5, 5}, {0.5, 0.5, 0.5}, P(0, 0, 0));
  const auto stop = step.edge_stopping(0.5);
  const DS::Stopped_curvature_speed<DS::Image_field_3<K>> grow(1, stop);
  CHECK(grow(front(P(1, 1, 1), V(1, 0, 0), 0)) > 0.99);
  CHECK(std::abs(grow(front(P(5, 1, 1), V(1, 0, 0), 0))) < 0.01);

  const DS::Region_speed<decltype(g)> region(g, 0, 3, 2);
  CHECK(region(q) == 2);
  CHECK(region(front(P(4, 0, 0), V(1, 0, 0), 0)) == -2);
  // with a ramp: continuous across the ends of the range, zero on them, v deep inside
  const DS::Region_speed<decltype(g)> ramp(g, 0, std::numeric_limits<double>::infinity(), 2, 0.5);
  CHECK(ramp(front(P(0, 0, 0), V(1, 0, 0), 0)) == 0);
  CHECK(ramp(front(P(0.25, 0, 0), V(1, 0, 0), 0)) == Approx(1));
  CHECK(ramp(front(P(-0.1, 0, 0), V(1, 0, 0), 0)) == Approx(-0.4));
  CHECK(ramp(front(P(7, 0, 0), V(1, 0, 0), 0)) == 2);
  CHECK(ramp(front(P(-7, 0, 0), V(1, 0, 0), 0)) == -2);

  // sums, products and a user's lambda
  const auto lambda = [](const FP& p) { return p.position.y() + 10; };
  CHECK(DS::make_sum_speed(DS::Constant_speed(1), DS::Curvature_speed(), 2, 4)(q) == Approx(2 - 2));
  CHECK(DS::make_product_speed(DS::Constant_speed(3), lambda)(q) == 30);
  CHECK(DS::make_sum_speed(lambda, wms)(q) == Approx(10));
}

TEST_CASE("bad speed parameters are rejected", "[speed_functions]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(DS::Constant_speed(nan), Catch::Contains("'v'"));
  CHECK_THROWS_AS(DS::Curvature_speed(std::numeric_limits<double>::infinity()), std::invalid_argument);
  const auto g = DS::make_implicit_field<K>([](const P& p) { return p.x(); });
  CHECK_THROWS_WITH((DS::Region_speed<decltype(g)>(g, 3, 1)), Catch::Contains("low"));
  CHECK_THROWS_WITH((DS::Region_speed<decltype(g)>(g, 0, 1, 1, -1)), Catch::Contains("width"));
  CHECK_THROWS_AS((DS::Region_speed<decltype(g)>(g, nan, 1)), std::invalid_argument);
  CHECK_THROWS_AS((DS::Weighted_minimal_surface_speed<decltype(g)>(nan, g)), std::invalid_argument);
}

TEST_CASE("the terms of a speed add up to the speed", "[speed_functions]")
{
  // F = propagation + curvature_weight * curvature + advection . normal, at two different front points
  const auto g = DS::make_implicit_field<K>([](const P& p) { return 1 + p.x() * p.x(); },
                                           [](const P& p) { return V(2 * p.x(), 0, 0); });
  auto check = [](const auto& speed, const FP& q) {
    const auto t = speed.terms(q);
    CHECK(speed(q) == Approx(t.propagation + t.curvature_weight * q.curvature + CGAL::to_double(t.advection * q.normal)));
  };
  for(const FP& q : {front(P(0.5, 1, 0), V(0.6, 0.8, 0), -0.25), front(P(-2, 0, 3), V(0, 0, 1), 0.7)}) {
    check(DS::Constant_speed(-2), q);
    check(DS::Curvature_speed(3), q);
    check(DS::Stopped_curvature_speed<decltype(g)>(1.5, g), q);
    check(DS::Weighted_minimal_surface_speed<decltype(g)>(0.5, g), q);
    check(DS::Region_speed<decltype(g)>(g, 1, 2, 0.7), q);
    check(DS::make_sum_speed(DS::Weighted_minimal_surface_speed<decltype(g)>(0.5, g), DS::Curvature_speed(1), 2, -1), q);
  }
  // which speeds let a level set keep their terms per sample
  CHECK(DS::Weighted_minimal_surface_speed<decltype(g)>::terms_depend_on_position_only);
  CHECK(decltype(DS::make_sum_speed(DS::Constant_speed(1), DS::Curvature_speed(1)))::terms_depend_on_position_only);
}
