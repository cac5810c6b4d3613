#include <DeformableSurface/active_contour_2.h>

#include "test_images_2.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
using V = K::Vector_2;
using Img = DS::Image_field_2<K>;
using Snake = DS::Active_contour_2<K>;

namespace {

Img disc_image(std::size_t w, const P& c, double r) { return ds_test::discs_image_2<K>(w, {{c, r}}); }

std::vector<P> circle(const P& c, double r, std::size_t n) { return ds_test::circle_2(c, r, n); }

// the largest distance of a point of pts from the circle (c, r)
double worst_distance(const std::vector<P>& pts, const P& c, double r)
{
  double d = 0;
  for(const P& p : pts)
    d = (std::max)(d, std::abs(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, c))) - r));
  return d;
}

// a flat potential
struct Zero_field
{
  double value(const P&) const { return 0; }
  V gradient(const P&) const { return V(0, 0); }
};

// the largest turning angle (radians) between consecutive segments of a closed polyline
double largest_turn(const std::vector<P>& pts)
{
  double worst = 0;
  const std::size_t n = pts.size();
  for(std::size_t i = 0; i < n; ++i) {
    const V a = pts[i] - pts[(i + n - 1) % n], b = pts[(i + 1) % n] - pts[i];
    worst = (std::max)(worst, std::abs(std::atan2(CGAL::to_double(a.x() * b.y() - a.y() * b.x()),
                                                  CGAL::to_double(a * b))));
  }
  return worst;
}

using Flat_snake = DS::Active_contour_2<K, Zero_field>;

} // namespace

TEST_CASE("a circle snake locks onto the edge of a disc within one pixel", "[active_contour_2]")
{
  const P c(64.3, 63.8);
  const Img image = disc_image(128, c, 30);
  for(auto form : {DS::Edge_functional::SQUARED_GRADIENT, DS::Edge_functional::GRADIENT_MAGNITUDE}) {
    const Img potential = DS::snake_image_potential(
      image, DS::parameters::edge_functional(form, DS::parameters::edge_weight(form == DS::Edge_functional::SQUARED_GRADIENT ? 20. : 1., DS::parameters::smoothing_sigma(2.))));
    Snake snake(circle(c, 42, 200), potential,
                DS::parameters::maximum_move(1., DS::parameters::viscosity(0.001, DS::parameters::rigidity_weight(1., DS::parameters::tension_weight(0.015)))).number_of_iterations(3000));
    const DS::Active_contour_status s = snake.run();
    CHECK(s.converged);
    CHECK(s.steps < 3000);
    CHECK(s.points == 200);
    CHECK(worst_distance(snake.points(), c, 30) < 1.0);
  }
}

TEST_CASE("the image energy: line, edge and termination functionals", "[active_contour_2]")
{
  // C = distance from (0, 0): the level lines are circles, of curvature 1 / r
  std::vector<double> v(101 * 101);
  for(std::size_t j = 0; j < 101; ++j)
    for(std::size_t i = 0; i < 101; ++i)
      v[i + 101 * j] = std::hypot(double(i) - 50, double(j) - 50);
  const Img radial({101, 101}, {1, 1}, P(-50, -50), v);
  const Img term = DS::snake_image_potential(radial, DS::parameters::termination_weight(1., DS::parameters::edge_weight(0.)));
  CHECK(term.value(P(20, 0)) == Approx(1. / 20).epsilon(0.02));
  CHECK(term.value(P(0, -10)) == Approx(1. / 10).epsilon(0.02));
  // line: P = w C; edge: -|grad C|^2 = -1 (or -|grad C| = -1)
  const Img line = DS::snake_image_potential(radial, DS::parameters::edge_weight(0., DS::parameters::line_weight(2.)));
  CHECK(line.value(P(30, 0)) == Approx(60));
  const Img edge = DS::snake_image_potential(radial, DS::parameters::edge_weight(3.));
  CHECK(edge.value(P(-25, 10)) == Approx(-3).epsilon(1e-3));
  // sigma smooths first: a disc's edge energy is lowest on its circle
  const Img disc = disc_image(64, P(32, 32), 15);
  const Img e = DS::snake_image_potential(disc, DS::parameters::smoothing_sigma(1.5));
  CHECK(e.value(P(47, 32)) < e.value(P(44, 32)));
  CHECK(e.value(P(47, 32)) < e.value(P(50, 32)));
  CHECK_THROWS_WITH(DS::snake_image_potential(disc, DS::parameters::smoothing_sigma(-1.)), Catch::Contains("smoothing_sigma"));
  CHECK_THROWS_WITH(DS::snake_image_potential(disc, DS::parameters::edge_weight(std::nan(""))), Catch::Contains("finite"));
}

TEST_CASE("with only internal energy a closed snake shrinks and stays smooth", "[active_contour_2]")
{
  Zero_field flat;
  // a noisy circle
  std::vector<P> pts = circle(P(0, 0), 20, 120);
  for(std::size_t k = 0; k < pts.size(); ++k)
    pts[k] = pts[k] + V(0.4 * std::sin(7.3 * double(k)), 0.4 * std::cos(11.1 * double(k)));
  const double turn0 = largest_turn(pts);
  Flat_snake snake(pts, flat, DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.5, DS::parameters::tension_weight(0.3))).number_of_iterations(200));
  double previous = snake.energy();
  double area0 = 0;
  for(std::size_t k = 0; k < pts.size(); ++k)
    area0 += CGAL::to_double(pts[k].x() * pts[(k + 1) % pts.size()].y() - pts[(k + 1) % pts.size()].x() * pts[k].y()) / 2;
  for(int s = 0; s < 200; ++s) {
    snake.step();
    const double e = snake.energy();
    CHECK(e <= previous + 1e-12); // gradient descent of a convex energy
    previous = e;
  }
  const std::vector<P> out = snake.points();
  double area = 0, cx = 0, cy = 0;
  for(std::size_t k = 0; k < out.size(); ++k) {
    area += CGAL::to_double(out[k].x() * out[(k + 1) % out.size()].y() - out[(k + 1) % out.size()].x() * out[k].y()) / 2;
    cx += CGAL::to_double(out[k].x()) / double(out.size());
    cy += CGAL::to_double(out[k].y()) / double(out.size());
  }
  CHECK(area > 0);
  CHECK(area < 0.8 * area0);
  CHECK(std::abs(cx) < 0.1);
  CHECK(std::abs(cy) < 0.1);
  CHECK(largest_turn(out) < 0.5 * turn0);
  CHECK(largest_turn(out) < 2 * 2 * CGAL_PI / 120);
}

TEST_CASE("per-point weights: a snake moves only where it has internal energy", "[active_contour_2]")
{
  Zero_field flat;
  std::vector<P> pts = circle(P(0, 0), 10, 40);
  Flat_snake snake(pts, flat, DS::parameters::viscosity(1.).number_of_iterations(20));
  // alpha and beta 0 on the first half: the energy there is 0; the second half shrinks
  std::vector<double> alpha(40, 0.5), beta(40, 0.5);
  for(std::size_t k = 0; k < 20; ++k)
    alpha[k] = beta[k] = 0;
  snake.set_weights(alpha, beta);
  for(int k = 0; k < 20; ++k)
    snake.step();
  const std::vector<P> out = snake.points();
  // points 2..17 have no weight and no weighted neighbour term reaching them: they stay
  for(std::size_t k = 2; k < 18; ++k)
    CHECK(CGAL::squared_distance(out[k], pts[k]) < 1e-20);
  for(std::size_t k = 24; k < 37; ++k)
    CHECK(CGAL::squared_distance(out[k], pts[k]) > 1e-4);
}

TEST_CASE("a spring pulls a point to its anchor and a repulsion pushes points away", "[active_contour_2]")
{
  Zero_field flat;
  // an open snake with fixed ends along y = 0; a spring pulls its middle point up to (10, 5)
  std::vector<P> line;
  for(int k = 0; k <= 20; ++k)
    line.emplace_back(double(k), 0.);
  Flat_snake snake(line, flat,
              DS::parameters::convergence_tolerance(1e-6, DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.01, DS::parameters::tension_weight(0.01, DS::parameters::contour_ends(DS::Contour_ends::FIXED_FIXED))))).number_of_iterations(5000));
  const std::size_t spring = snake.add_anchor_spring(10, P(10, 5), 10.);
  snake.run();
  std::vector<P> out = snake.points();
  CHECK(CGAL::squared_distance(out[10], P(10, 5)) < 0.01 * 0.01);
  CHECK(out.front() == P(0, 0));
  CHECK(out.back() == P(20, 0));
  CHECK(out[5].y() > 0.5); // the neighbours follow
  // the anchor dragged on: the point follows
  snake.move_anchor(spring, P(12, -3));
  snake.run();
  out = snake.points();
  CHECK(CGAL::squared_distance(out[10], P(12, -3)) < 0.02 * 0.02);
  // a spring between two points draws them together
  snake.clear_constraints();
  snake.add_spring(3, 17, 5.);
  snake.run();
  out = snake.points();
  CHECK(CGAL::squared_distance(out[3], out[17]) < 0.5 * 0.5);
  // repulsion
  Flat_snake ring(circle(P(0, 0), 10, 60), flat,
             DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.1, DS::parameters::tension_weight(0.))).number_of_iterations(50));
  ring.add_repulsion(P(8, 0), 5.);
  ring.run();
  double nearest = 1e9;
  for(const P& p : ring.points())
    nearest = (std::min)(nearest, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, P(8, 0)))));
  CHECK(nearest > 2.2);
}

TEST_CASE("open snakes: free ends move, fixed ends do not", "[active_contour_2]")
{
  Zero_field flat;
  std::vector<P> arc;
  for(int k = 0; k <= 30; ++k) {
    const double t = CGAL_PI * double(k) / 30;
    arc.emplace_back(10 * std::cos(t), 10 * std::sin(t));
  }
  // a membrane (no rigidity) with the given ends and tension
  auto open = [&](DS::Contour_ends ends, double alpha) {
    Flat_snake s(arc, flat, DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0., DS::parameters::tension_weight(alpha, DS::parameters::contour_ends(ends)))).number_of_iterations(100));
    CHECK(!s.is_closed());
    s.run();
    return s.points();
  };
  const std::vector<P> free_ends = open(DS::Contour_ends::FREE_FREE, 1.);
  // a free membrane contracts towards its centre of mass (the ends move in)
  CHECK(CGAL::squared_distance(free_ends.front(), free_ends.back()) < 19.5 * 19.5);
  const std::vector<P> fixed_start = open(DS::Contour_ends::FIXED_FREE, 0.1);
  CHECK(fixed_start.front() == arc.front());
  CHECK(fixed_start.back() != arc.back());
  const std::vector<P> fixed_end = open(DS::Contour_ends::FREE_FIXED, 0.1);
  CHECK(fixed_end.back() == arc.back());
  CHECK(fixed_end.front() != arc.front());
  const std::vector<P> both = open(DS::Contour_ends::FIXED_FIXED, 0.1);
  CHECK(both.front() == arc.front());
  CHECK(both.back() == arc.back());
}

TEST_CASE("the Lagrangian snake has inertia; the first-order one does not", "[active_contour_2]")
{
  Zero_field flat;
  std::vector<P> line;
  for(int k = 0; k <= 10; ++k)
    line.emplace_back(double(k), 0.);
  // a spring pulls the middle to y = 1: with mass and light damping the point overshoots
  auto peak = [&](double mass, double gamma) {
    Flat_snake s(line, flat,
            DS::parameters::convergence_tolerance(0., DS::parameters::time_step(0.1, DS::parameters::mass(mass, DS::parameters::viscosity(gamma, DS::parameters::rigidity_weight(0., DS::parameters::tension_weight(0.01, DS::parameters::contour_ends(DS::Contour_ends::FIXED_FIXED))))))).number_of_iterations(400));
    s.add_anchor_spring(5, P(5, 1), 1.);
    double highest = 0;
    for(int k = 0; k < 400; ++k) {
      s.step();
      highest = (std::max)(highest, CGAL::to_double(s.points()[5].y()));
    }
    return std::make_pair(highest, CGAL::to_double(s.points()[5].y()));
  };
  const auto first_order = peak(0., 1.);
  const auto dynamic = peak(1., 0.1);
  CHECK(first_order.first <= first_order.second + 1e-9); // monotone approach
  CHECK(dynamic.first > dynamic.second + 0.2);           // overshoot
  CHECK(dynamic.second == Approx(first_order.second).margin(0.05)); // the same rest position
}

TEST_CASE("a balloon snake grows and gains points by resampling", "[active_contour_2]")
{
  Zero_field flat;
  Flat_snake snake(circle(P(0, 0), 3, 20), flat,
              DS::parameters::convergence_tolerance(0., DS::parameters::point_spacing(1., DS::parameters::balloon_weight(0.5, DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.01, DS::parameters::tension_weight(0.01)))))).number_of_iterations(40));
  const DS::Active_contour_status s = snake.run();
  CHECK(s.steps == 40);
  CHECK(!s.converged);
  CHECK(s.resamplings > 0);
  const std::vector<P> out = snake.points();
  double mean_r = 0;
  for(const P& p : out)
    mean_r += std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y())) / double(out.size());
  CHECK(mean_r > 15);
  CHECK(out.size() > 80); // about 2 pi r / h
  for(std::size_t k = 0; k < out.size(); ++k) {
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(out[k], out[(k + 1) % out.size()])));
    CHECK(d < 2.0);
  }
  // the same outward push from a clockwise contour: the orientation does not matter
  std::vector<P> cw = circle(P(0, 0), 3, 20);
  std::reverse(cw.begin(), cw.end());
  Flat_snake back(cw, flat, DS::parameters::convergence_tolerance(0., DS::parameters::balloon_weight(0.5, DS::parameters::viscosity(1., DS::parameters::rigidity_weight(0.01, DS::parameters::tension_weight(0.01))))).number_of_iterations(10));
  back.run();
  CHECK(CGAL::to_double(CGAL::squared_distance(back.points()[0], P(0, 0))) > 6 * 6);
  // a domain stops the growth at its box
  Flat_snake boxed(circle(P(0, 0), 3, 20), flat, DS::parameters::domain(CGAL::Bbox_2(-5, -5, 5, 4), DS::parameters::viscosity(1., DS::parameters::balloon_weight(0.5))).number_of_iterations(40));
  boxed.run();
  for(const P& p : boxed.points()) {
    CHECK(p.x() >= -5);
    CHECK(p.x() <= 5);
    CHECK(p.y() >= -5);
    CHECK(p.y() <= 4);
  }
}

TEST_CASE("tracking a disc that moves over a sequence of frames", "[active_contour_2]")
{
  std::vector<Img> frames;
  std::vector<P> centres;
  for(int f = 0; f < 5; ++f) {
    centres.emplace_back(40 + 2 * f, 42 + 1.5 * f);
    frames.push_back(DS::snake_image_potential(disc_image(96, centres.back(), 15),
                                               DS::parameters::edge_weight(20., DS::parameters::smoothing_sigma(2.))));
  }
  std::vector<std::vector<P> > tracks;
  const auto statuses =
    DS::track_active_contour<K>(circle(centres[0], 19, 100), frames, std::back_inserter(tracks),
                                DS::parameters::convergence_tolerance(0.01, DS::parameters::maximum_move(1., DS::parameters::viscosity(0.001, DS::parameters::rigidity_weight(1., DS::parameters::tension_weight(0.01))))));
  REQUIRE(tracks.size() == 5);
  REQUIRE(statuses.size() == 5);
  for(int f = 0; f < 5; ++f) {
    INFO("frame " << f << ", " << statuses[std::size_t(f)].steps << " steps");
    CHECK(statuses[std::size_t(f)].converged);
    CHECK(worst_distance(tracks[std::size_t(f)], centres[std::size_t(f)], 15) < 1.0);
  }
  CHECK_THROWS_WITH(DS::track_active_contour<K>(circle(centres[0], 19, 100), std::vector<Img>(), std::back_inserter(tracks)),
                    Catch::Contains("empty"));
}

TEST_CASE("the free function, a visitor and another kernel", "[active_contour_2]")
{
  using KS = CGAL::Simple_cartesian<double>;
  const P c(32, 32);
  const DS::Image_field_2<KS> image = [&] {
    std::vector<double> v(64 * 64);
    for(std::size_t j = 0; j < 64; ++j)
      for(std::size_t i = 0; i < 64; ++i)
        v[i + 64 * j] = std::hypot(double(i) - 32, double(j) - 32) < 12 ? 1 : 0;
    return DS::Image_field_2<KS>({64, 64}, {1, 1}, KS::Point_2(0, 0), std::move(v));
  }();
  const auto potential = DS::snake_image_potential(image, DS::parameters::edge_weight(20., DS::parameters::smoothing_sigma(1.5)));
  std::vector<KS::Point_2> contour;
  for(int k = 0; k < 80; ++k)
    contour.emplace_back(32 + 17 * std::cos(2 * CGAL_PI * k / 80), 32 + 17 * std::sin(2 * CGAL_PI * k / 80));
  const DS::Active_contour_status s = DS::evolve_active_contour<KS>(
    contour, potential, DS::parameters::maximum_move(1., DS::parameters::viscosity(0.001, DS::parameters::rigidity_weight(1., DS::parameters::tension_weight(0.01)))));
  CHECK(s.converged);
  double worst = 0;
  for(const auto& p : contour)
    worst = (std::max)(worst, std::abs(std::hypot(p.x() - 32, p.y() - 32) - 12));
  CHECK(worst < 1.0);
  // a visitor sees every step and stops the run
  struct Stop_at_10
  {
    std::size_t seen = 0;
    bool finished = false;
    bool operator()(const DS::Step_report& r)
    {
      ++seen;
      CHECK(std::isfinite(r.energy));
      return r.iteration < 10;
    }
    void on_finish(const DS::Step_report&) { finished = true; }
  } v;
  DS::Active_contour_2<KS> snake(contour, potential, DS::parameters::convergence_tolerance(0.));
  const auto r = snake.run(std::ref(v));
  CHECK(r.cancelled);
  CHECK(r.steps == 10);
  CHECK(v.seen == 10);
  CHECK(v.finished);
}

TEST_CASE("bad input gets a clear error and leaves the snake as it was", "[active_contour_2]")
{
  const Img image = disc_image(32, P(16, 16), 8);
  const std::vector<P> empty;
  CHECK_THROWS_WITH(Snake(empty, image), Catch::Contains("0 points"));
  CHECK_THROWS_WITH(Snake(std::vector<P>{P(0, 0), P(1, 0)}, image), Catch::Contains("at least 3"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(Snake(std::vector<P>{P(0, 0), P(nan, 0), P(1, 1)}, image), Catch::Contains("point 1 is not finite"));
  CHECK_THROWS_WITH(Img({0, 0}, {1, 1}, P(0, 0), {}), Catch::Contains("empty"));
  const std::vector<P> tri{P(1, 1), P(5, 1), P(3, 4)};
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::tension_weight(-1.)), Catch::Contains("tension_weight"));
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::rigidity_weight(std::numeric_limits<double>::infinity())),
                    Catch::Contains("rigidity_weight"));
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::viscosity(0.)), Catch::Contains("viscosity"));
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::time_step(0.)), Catch::Contains("time_step"));
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::maximum_move(0.)), Catch::Contains("maximum_move"));
  CHECK_THROWS_WITH(Snake(tri, image, CGAL::parameters::number_of_iterations(0)), Catch::Contains("number_of_iterations"));
  CHECK_THROWS_WITH(Snake(tri, image, DS::parameters::point_spacing(-2.)), Catch::Contains("point_spacing"));
  // an open snake of two points is fine without rigidity
  CHECK_NOTHROW(Snake(std::vector<P>{P(0, 0), P(1, 0)}, image,
                      DS::parameters::rigidity_weight(0., DS::parameters::contour_ends(DS::Contour_ends::FREE_FREE))));
  Snake snake(tri, image);
  CHECK_THROWS_WITH(snake.add_anchor_spring(3, P(0, 0), 1.), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(snake.add_anchor_spring(0, P(nan, 0), 1.), Catch::Contains("anchor"));
  CHECK_THROWS_WITH(snake.set_points(std::vector<P>{P(0, 0)}), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(snake.set_weights(std::vector<double>{1, 1}, std::vector<double>{1, 1, 1}), Catch::Contains("one alpha"));
  CHECK_THROWS_WITH(snake.set_weights(std::vector<double>{1, -1, 1}, std::vector<double>{1, 1, 1}), Catch::Contains("alpha"));
  CHECK(snake.number_of_points() == 3);
  CHECK(snake.points()[1] == P(5, 1));
  // a potential whose gradient is not finite: runtime_error, points unchanged
  struct Bad_field
  {
    double value(const P&) const { return 0; }
    V gradient(const P&) const { return V(std::numeric_limits<double>::quiet_NaN(), 0); }
  } bad;
  DS::Active_contour_2<K, Bad_field> b(tri, bad);
  CHECK_THROWS_WITH(b.step(), Catch::Contains("not finite"));
  CHECK(b.points()[2] == P(3, 4));
}
