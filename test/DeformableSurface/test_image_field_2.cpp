#include <DeformableSurface/image_field_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
using Img = DS::Image_field_2<K>;

namespace {
struct Disc
{
  double value(const P& p) const { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) < 5 ? 100 : 0; }
};
struct Linear
{
  double value(const P& p) const { return 2 * p.x() - 3 * p.y(); }
};
} // namespace

TEST_CASE("bilinear value and gradient of a linear image", "[image_field_2]")
{
  const Img img = Img::sample(Linear(), {10, 8}, {0.5, 2.0}, P(-2, 1));
  CHECK(img.pixel(3, 2) == Approx(2 * (-0.5) - 3 * 5));
  CHECK(img.value(P(0.3, 4.1)) == Approx(2 * 0.3 - 3 * 4.1));
  CHECK(img.gradient(P(0.3, 4.1)).x() == Approx(2));
  CHECK(img.gradient(P(0.3, 4.1)).y() == Approx(-3));
  // outside: clamped
  CHECK(img.value(P(-10, 4.1)) == Approx(2 * (-2) - 3 * 4.1));
  CHECK(img.gradient(P(-10, 4.1)).x() == 0);
  CHECK(!img.contains(P(-10, 4.1)));
}

TEST_CASE("edge stopping of a disc is minimal on its circle", "[image_field_2]")
{
  const Img img = Img::sample(Disc(), {81, 81}, {0.25, 0.25}, P(-10, -10));
  const Img g = img.edge_stopping(0.75);
  CHECK(g.value(P(0, 0)) > 0.99);
  CHECK(g.value(P(8.5, 0)) > 0.99);
  CHECK(g.value(P(5, 0)) < 0.01);
  CHECK(g.value(P(0, -5)) < 0.01);
  const Img pot = img.potential(0.75);
  CHECK(pot.value(P(5, 0)) < pot.value(P(2, 0)));
  CHECK(img.gaussian_smoothed(1.0).value(P(0, 0)) == Approx(100));
}

TEST_CASE("bad 2D images are rejected", "[image_field_2]")
{
  CHECK_THROWS_WITH(Img({3, 0}, {1, 1}, P(0, 0), {}), Catch::Contains("empty"));
  CHECK_THROWS_WITH(Img({2, 2}, {-1, 1}, P(0, 0), std::vector<double>(4, 0.0)), Catch::Contains("spacing"));
  CHECK_THROWS_AS(Img({2, 2}, {1, 1}, P(0, 0), std::vector<double>(3, 0.0)), std::invalid_argument);
}
