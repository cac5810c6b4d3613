#include <DeformableSurface/topology_adaptive_snake_2.h>

#include "test_images_2.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
using Img = DS::Image_field_2<K>;
using T_snake = DS::Topology_adaptive_snake_2<K>;

namespace {

using Disc = ds_test::Disc_2<P>;

Img discs_image(std::size_t w, const std::vector<Disc>& discs) { return ds_test::discs_image_2<K>(w, discs); }

std::vector<P> circle(const P& c, double r, std::size_t n) { return ds_test::circle_2(c, r, n); }

double signed_area(const std::vector<P>& c)
{
  double a = 0;
  for(std::size_t k = 0; k < c.size(); ++k)
    a += CGAL::to_double(c[k].x() * c[(k + 1) % c.size()].y() - c[(k + 1) % c.size()].x() * c[k].y()) / 2;
  return a;
}

// the disc a contour surrounds (the nearest centre to its centroid) and its largest distance to the disc's edge
std::pair<std::size_t, double> fit(const std::vector<P>& contour, const std::vector<Disc>& discs)
{
  double cx = 0, cy = 0;
  for(const P& p : contour)
    cx += CGAL::to_double(p.x()) / double(contour.size()), cy += CGAL::to_double(p.y()) / double(contour.size());
  std::size_t best = 0;
  for(std::size_t d = 1; d < discs.size(); ++d)
    if(std::hypot(cx - discs[d].c.x(), cy - discs[d].c.y()) < std::hypot(cx - discs[best].c.x(), cy - discs[best].c.y()))
      best = d;
  double worst = 0;
  for(const P& p : contour)
    worst = (std::max)(worst, std::abs(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, discs[best].c))) - discs[best].r));
  return {best, worst};
}

} // namespace

TEST_CASE("a T-snake started around three blobs ends as three closed contours", "[topology_adaptive_snake_2]")
{
  const std::vector<Disc> discs{{P(35, 40), 12}, {P(92, 38), 14}, {P(62, 95), 13}};
  const Img image = discs_image(128, discs);
  const Img potential = DS::snake_image_potential(image, DS::parameters::smoothing_sigma(1.5));
  const std::vector<std::vector<P> > start{circle(P(64, 64), 58, 200)};
  T_snake snake(start, potential,
                DS::parameters::domain(CGAL::Bbox_2(0, 0, 127, 127),
                DS::parameters::grid_spacing(2., DS::parameters::balloon_weight(0.3,
                DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.05, DS::parameters::tension_weight(0.05)))))));
  const DS::Image_threshold_inflation<K> inflation(image, 0.5);
  snake.set_balloon_modulation(inflation);
  const DS::Topology_adaptive_snake_status s = snake.run();
  CHECK(s.converged);
  CHECK(!s.vanished);
  CHECK(s.topology_changes >= 1);
  REQUIRE(s.contours == 3);
  std::vector<int> found(3, 0);
  for(const auto& c : snake.contours()) {
    CHECK(signed_area(c) > 0); // counterclockwise: the inside on the left
    const auto [d, worst] = fit(c, discs);
    ++found[d];
    CHECK(worst < 1.5);
  }
  CHECK(found == std::vector<int>{1, 1, 1});
}

TEST_CASE("two T-snakes growing in one object merge into one", "[topology_adaptive_snake_2]")
{
  // a peanut: two overlapping discs; one seed in each lobe
  const std::vector<Disc> lobes{{P(40, 50), 18}, {P(72, 50), 18}};
  const Img image = discs_image(112, lobes);
  const Img potential = DS::snake_image_potential(image, DS::parameters::smoothing_sigma(1.5));
  const std::vector<std::vector<P> > seeds{circle(P(38, 50), 5, 30), circle(P(74, 50), 5, 30)};
  T_snake snake(seeds, potential,
                DS::parameters::domain(CGAL::Bbox_2(0, 0, 111, 111),
                DS::parameters::balloon_weight(0.3, DS::parameters::viscosity(1.,
                DS::parameters::rigidity_weight(0.05, DS::parameters::tension_weight(0.05))))));
  snake.set_balloon_modulation(DS::Image_threshold_inflation<K>(image, 0.5));
  CHECK(snake.number_of_contours() == 2);
  const auto s = snake.run();
  CHECK(s.converged);
  REQUIRE(s.contours == 1);
  CHECK(s.topology_changes >= 1);
  const std::vector<P> c = snake.contours()[0];
  // every point on the peanut's boundary: at the distance of a lobe's radius from the nearer centre
  for(const P& p : c) {
    const double d0 = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, lobes[0].c)));
    const double d1 = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, lobes[1].c)));
    CHECK(std::abs((std::min)(d0, d1) - 18) < 2.0);
  }
  CHECK(signed_area(c) > 0);
  // the area of the union of the two discs
  const double d = 32, r = 18;
  const double lens = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
  CHECK(signed_area(c) == Approx(2 * CGAL_PI * r * r - lens).epsilon(0.05));
}

TEST_CASE("the reparameterization follows the winding number", "[topology_adaptive_snake_2]")
{
  struct Flat
  {
    double value(const P&) const { return 0; }
    K::Vector_2 gradient(const P&) const { return K::Vector_2(0, 0); }
  } flat;
  // two overlapping squares (counterclockwise): their union is inside
  auto square = [](double x0, double y0, double s) {
    std::vector<P> q;
    for(int k = 0; k < 10; ++k) q.emplace_back(x0 + s * k / 10., y0);
    for(int k = 0; k < 10; ++k) q.emplace_back(x0 + s, y0 + s * k / 10.);
    for(int k = 0; k < 10; ++k) q.emplace_back(x0 + s - s * k / 10., y0 + s);
    for(int k = 0; k < 10; ++k) q.emplace_back(x0, y0 + s - s * k / 10.);
    return q;
  };
  DS::Topology_adaptive_snake_2<K, Flat> union_snake(std::vector<std::vector<P> >{square(10, 10, 20), square(20, 15, 20)}, flat,
                                                     DS::parameters::grid_spacing(1.));
  union_snake.reparameterize();
  REQUIRE(union_snake.number_of_contours() == 1);
  CHECK(signed_area(union_snake.contours()[0]) == Approx(20 * 20 * 2 - 10 * 15).epsilon(0.03));
  // a square with a square hole (clockwise): an annulus, two contours, the hole's clockwise
  std::vector<P> hole = square(18, 18, 8);
  std::reverse(hole.begin(), hole.end());
  DS::Topology_adaptive_snake_2<K, Flat> annulus(std::vector<std::vector<P> >{square(10, 10, 24), hole}, flat,
                                                 DS::parameters::grid_spacing(1.));
  annulus.reparameterize();
  REQUIRE(annulus.number_of_contours() == 2);
  double total = 0;
  int negative = 0;
  for(const auto& c : annulus.contours()) {
    total += signed_area(c);
    negative += signed_area(c) < 0;
  }
  CHECK(negative == 1);
  CHECK(total == Approx(24 * 24 - 8 * 8).epsilon(0.05));
}

TEST_CASE("bad T-snake input gets a clear error", "[topology_adaptive_snake_2]")
{
  const Img image = discs_image(32, {{P(16, 16), 6}});
  const std::vector<std::vector<P> > none;
  CHECK_THROWS_WITH(T_snake(none, image), Catch::Contains("no contour"));
  CHECK_THROWS_WITH(T_snake(std::vector<std::vector<P> >{{P(1, 1), P(2, 1)}}, image), Catch::Contains("at least 3"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(T_snake(std::vector<std::vector<P> >{{P(1, 1), P(nan, 1), P(2, 2)}}, image),
                    Catch::Contains("not finite"));
  const std::vector<std::vector<P> > one{circle(P(16, 16), 10, 40)};
  CHECK_THROWS_WITH(T_snake(one, image, DS::parameters::grid_spacing(0.)), Catch::Contains("grid_spacing"));
  CHECK_THROWS_WITH(T_snake(one, image, DS::parameters::domain(CGAL::Bbox_2(0, 0, 20, 20))), Catch::Contains("leaves the domain"));
  CHECK_THROWS_WITH(T_snake(one, image, DS::parameters::reparameterization_period(0u)),
                    Catch::Contains("reparameterization_period"));
  CHECK_THROWS_WITH(DS::Image_threshold_inflation<K>(image, nan), Catch::Contains("threshold"));
}
