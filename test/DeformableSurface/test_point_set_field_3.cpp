#include <DeformableSurface/point_set_field_3.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/compute_average_spacing.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

namespace {

template <class K>
double angle_degrees(const typename K::Vector_3& a, const typename K::Vector_3& b)
{
  const double c = std::abs(CGAL::to_double(a * b)) /
                   std::sqrt(CGAL::to_double(a.squared_length() * b.squared_length()));
  return std::acos(std::min(1.0, c)) * 180 / CGAL_PI;
}

} // namespace

TEMPLATE_TEST_CASE("PCA normal of points on a plane is exact", "[point_set_field_3]", Epick, Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  using V = typename K::Vector_3;
  // the plane through o spanned by u, w, far from the origin
  const P o(1000.25, -2000.5, 300.125);
  const V u(0.6, 0.8, 0), w(-0.32, 0.24, 0.916515138991168);
  const V truth = CGAL::cross_product(u, w) / std::sqrt(CGAL::to_double(CGAL::cross_product(u, w).squared_length()));
  CGAL::Random rng(7);
  std::vector<P> points;
  for(int i = 0; i < 2000; ++i)
    points.push_back(o + rng.get_double(-10, 10) * u + rng.get_double(-10, 10) * w);
  DS::Point_set_field_3<K> field(points);
  REQUIRE(field.size() == 2000);
  REQUIRE(field.number_of_neighbors() == 5);
  for(std::size_t i = 0; i < field.size(); i += 7) {
    const auto plane = field.tangent_plane_at(i);
    CHECK(std::abs(std::abs(CGAL::to_double(plane.normal * truth)) - 1) < 1e-9);
    CHECK(std::abs(CGAL::to_double((plane.centroid - o) * truth)) < 1e-9);
  }
  // projection of off-plane queries lands on the plane
  for(int i = 0; i < 200; ++i) {
    const P q = o + rng.get_double(-9, 9) * u + rng.get_double(-9, 9) * w + rng.get_double(-0.5, 0.5) * truth;
    const P p = field.project(q);
    CHECK(std::abs(CGAL::to_double((p - o) * truth)) < 1e-9);
    // the projection moves along the normal only
    CHECK(CGAL::to_double(CGAL::cross_product(q - p, truth).squared_length()) < 1e-18);
    CHECK(std::abs(CGAL::to_double(field.distance_to_surface(q)) - std::abs(CGAL::to_double((q - o) * truth))) < 1e-9);
  }
}

TEMPLATE_TEST_CASE("PCA normals of a dense sphere and cylinder are within 1 degree", "[point_set_field_3]", Epick,
                   Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  using V = typename K::Vector_3;
  SECTION("sphere")
  {
    const P c(1, 2, 3);
    const auto points = ds_test::fibonacci_sphere<K>(100000, 2.0, c);
    DS::Point_set_field_3<K> field(points);
    const auto planes = field.tangent_planes();
    double worst = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, angle_degrees<K>(planes[i].normal, points[i] - c));
    CHECK(worst < 1.0);
  }
  SECTION("cylinder")
  {
    std::vector<P> points;
    const int na = 600, nz = 300;
    const double r = 1.5, h = 4.0;
    for(int j = 0; j < nz; ++j)
      for(int i = 0; i < na; ++i) {
        const double a = 2 * CGAL_PI * (i + 0.5 * (j % 2)) / na;
        points.emplace_back(r * std::cos(a), r * std::sin(a), h * j / nz);
      }
    DS::Point_set_field_3<K> field(points);
    const auto planes = field.tangent_planes();
    double worst = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, angle_degrees<K>(planes[i].normal, V(points[i].x(), points[i].y(), 0)));
    CHECK(worst < 1.0);
  }
}

TEST_CASE("the quadric projection removes the plane's bias on a sphere and keeps planes exact", "[point_set_field_3]")
{
  const double R = 1.0;
  const std::vector<Epick::Point_3> pts = ds_test::fibonacci_sphere<Epick>(6000, R);
  const DS::Point_set_field_3<Epick> field(pts, DS::parameters::number_of_neighbors(10));
  CGAL::Random rng(11);
  double plane_error = 0, quadric_error = 0;
  const int n = 200;
  for(int i = 0; i < n; ++i) {
    // a point off the sphere by up to 2% of the radius
    const Epick::Vector_3 d(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Epick::Point_3 q = CGAL::ORIGIN + (R * (1 + rng.get_double(-0.02, 0.02)) / std::sqrt(CGAL::to_double(d.squared_length()))) * d;
    auto radial = [&](const Epick::Point_3& p) { return std::abs(std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) - R); };
    plane_error += radial(field.project(q)) / n;
    quadric_error += radial(field.project_onto_quadric(q)) / n;
  }
  CHECK(plane_error > 1e-3);             // the centroid of the neighbours lies inside the sphere
  CHECK(quadric_error < 0.05 * plane_error); // the jet follows the curvature
  CHECK(quadric_error < 1e-4);

  // on a plane both are exact; with fewer than 6 neighbours the quadric falls back to the plane
  std::vector<Epick::Point_3> flat;
  for(int i = 0; i < 30; ++i)
    for(int j = 0; j < 30; ++j)
      flat.emplace_back(0.1 * i + 0.01 * (j % 3), 0.1 * j, 0.5);
  const DS::Point_set_field_3<Epick> plane_field(flat, DS::parameters::number_of_neighbors(8));
  const Epick::Point_3 q(1.234, 1.5, 0.9);
  CHECK(plane_field.project_onto_quadric(q).z() == Approx(0.5).margin(1e-9));
  CHECK(plane_field.project_onto_quadric(q).x() == Approx(1.234).margin(1e-9));
  const DS::Point_set_field_3<Epick> few(flat, DS::parameters::number_of_neighbors(4));
  CHECK(few.project_onto_quadric(q) == few.project(q));
}

TEST_CASE("nearest neighbours match a brute-force search", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  CGAL::Random rng(3);
  std::vector<P> points;
  for(int i = 0; i < 3000; ++i)
    points.emplace_back(rng.get_double(), rng.get_double(), rng.get_double());
  DS::Point_set_field_3<Epick> field(points, DS::parameters::number_of_neighbors(8));
  REQUIRE(field.number_of_neighbors() == 8);
  for(int t = 0; t < 50; ++t) {
    const P q(rng.get_double(-0.2, 1.2), rng.get_double(-0.2, 1.2), rng.get_double(-0.2, 1.2));
    std::vector<std::size_t> got;
    field.nearest_neighbors(q, 8, std::back_inserter(got));
    std::vector<std::pair<double, std::size_t>> all;
    for(std::size_t i = 0; i < points.size(); ++i)
      all.emplace_back(CGAL::squared_distance(q, points[i]), i);
    std::sort(all.begin(), all.end());
    REQUIRE(got.size() == 8);
    for(std::size_t i = 0; i < 8; ++i)
      CHECK(got[i] == all[i].second);
    CHECK(field.nearest_point(q) == all[0].second);
    // the centroid distance is the distance to the mean of the 8 nearest
    double cx = 0, cy = 0, cz = 0;
    for(std::size_t i = 0; i < 8; ++i) {
      cx += points[all[i].second].x() / 8;
      cy += points[all[i].second].y() / 8;
      cz += points[all[i].second].z() / 8;
    }
    CHECK(CGAL::to_double(field.distance_to_centroid(q)) ==
          Approx(std::sqrt(CGAL::squared_distance(q, P(cx, cy, cz)))).epsilon(1e-12));
  }
  // a data point is its own nearest neighbour
  CHECK(field.nearest_point(points[1234]) == 1234);
}

TEST_CASE("the centroid distance grows past the border of an open surface", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  std::vector<P> points;
  const double s = 0.01;
  for(int i = 0; i <= 100; ++i)
    for(int j = 0; j <= 100; ++j)
      points.emplace_back(i * s, j * s, 0);
  DS::Point_set_field_3<Epick> field(points);
  const double inside = CGAL::to_double(field.distance_to_centroid(P(0.505, 0.505, 0)));
  const double beyond = CGAL::to_double(field.distance_to_centroid(P(1.05, 0.5, 0)));
  CHECK(inside < 0.5 * s);
  CHECK(beyond > 4 * s);
}

TEST_CASE("average spacing agrees with CGAL::compute_average_spacing", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  CGAL::Random rng(11);
  std::vector<P> points;
  for(int i = 0; i < 5000; ++i)
    points.emplace_back(rng.get_double(), rng.get_double(), rng.get_double());
  DS::Point_set_field_3<Epick> field(points);
  const double ours = CGAL::to_double(field.average_spacing(6));
  const double cgal = CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6);
  CHECK(ours == Approx(cgal).epsilon(1e-9));
}

TEST_CASE("points within a distance of a mesh are marked visited", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  using Mesh = CGAL::Surface_mesh<P>;
  // a unit square of two triangles in z = 0, and points above it at known heights
  Mesh m;
  const auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(1, 1, 0)),
             d = m.add_vertex(P(0, 1, 0));
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  std::vector<P> points;
  for(int i = 0; i < 10; ++i)
    for(int j = 0; j < 10; ++j)
      for(int k = 0; k < 5; ++k)
        points.emplace_back(0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.1 * k); // heights 0, 0.1, ..., 0.4
  points.emplace_back(1.5, 0.5, 0);                                  // 0.5 beside the square
  DS::Point_set_field_3<Epick> field(points);
  CHECK(field.number_of_visited() == 0);
  const std::size_t first = field.mark_visited_near(m, 0.15);
  CHECK(first == 200); // heights 0 and 0.1
  CHECK(field.number_of_visited() == 200);
  for(std::size_t i = 0; i + 1 < points.size(); ++i)
    CHECK(field.is_visited(i) == (CGAL::to_double(points[i].z()) < 0.15));
  // a second pass with a larger distance marks only the new ones
  CHECK(field.mark_visited_near(m, 0.25) == 100);
  CHECK(field.mark_visited_near(m, 0.6) == 201);
  CHECK(field.number_of_visited() == points.size());
  field.reset_visited();
  CHECK(field.number_of_visited() == 0);
  // one face only
  std::vector<Mesh::Face_index> one{*m.faces().begin()};
  const std::size_t half = field.mark_visited_near(one, m, 0.01);
  CHECK(half > 0);
  CHECK(half < 100);
  CHECK_THROWS_WITH(field.mark_visited_near(m, -1.0), Catch::Contains("'d'"));
}

TEST_CASE("sequential and parallel fields give identical results", "[point_set_field_3]")
{
  const auto points = ds_test::fibonacci_sphere<Epick>(20000, 1.0);
  DS::Point_set_field_3<Epick, CGAL::Sequential_tag> seq(points);
  DS::Point_set_field_3<Epick, CGAL::Parallel_tag> par(points);
  const auto a = seq.tangent_planes(), b = par.tangent_planes();
  REQUIRE(a.size() == b.size());
  for(std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].normal == b[i].normal);
    CHECK(a[i].centroid == b[i].centroid);
  }
  const auto qa = seq.tangent_planes(std::vector<Epick::Point_3>{Epick::Point_3(2, 0, 0), Epick::Point_3(0, 0, 0.5)});
  const auto qb = par.tangent_planes(std::vector<Epick::Point_3>{Epick::Point_3(2, 0, 0), Epick::Point_3(0, 0, 0.5)});
  CHECK(qa[0].normal == qb[0].normal);
  CHECK(qa[1].centroid == qb[1].centroid);
}

TEST_CASE("point maps and normal maps are read", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  using V = Epick::Vector_3;
  using PN = std::pair<P, V>;
  std::vector<PN> pn;
  for(int i = 0; i < 10; ++i)
    pn.emplace_back(P(i, i * i, 0), V(0, 0, 1));
  DS::Point_set_field_3<Epick> with(pn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
                                          .normal_map(CGAL::Second_of_pair_property_map<PN>()));
  CHECK(with.has_normals());
  CHECK(with.point(3) == P(3, 9, 0));
  CHECK(with.normal(3) == V(0, 0, 1));
  DS::Point_set_field_3<Epick> without(pn, DS::parameters::number_of_neighbors(
                                             4, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())));
  CHECK(!without.has_normals());
  CHECK(without.number_of_neighbors() == 4);
}

TEST_CASE("kitten: PCA normals agree with the file's normals", "[point_set_field_3][data]")
{
  using P = Epick::Point_3;
  using V = Epick::Vector_3;
  using PN = std::pair<P, V>;
  std::vector<PN> pn;
  REQUIRE(CGAL::IO::read_points(ds_test::data_path("points_3/kitten.xyz"), std::back_inserter(pn),
                                CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
                                  .normal_map(CGAL::Second_of_pair_property_map<PN>())));
  REQUIRE(pn.size() > 5000);
  DS::Point_set_field_3<Epick> field(pn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>()));
  const auto planes = field.tangent_planes();
  double mean = 0;
  for(std::size_t i = 0; i < pn.size(); ++i)
    mean += std::abs(CGAL::to_double(planes[i].normal * pn[i].second)) /
            std::sqrt(CGAL::to_double(pn[i].second.squared_length()));
  mean /= double(pn.size());
  CHECK(mean > 0.95);
}

TEST_CASE("a seed triangle of near, unvisited, non-collinear points", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  const auto points = ds_test::fibonacci_sphere<Epick>(5000, 1.0);
  DS::Point_set_field_3<Epick> field(points);
  const double spacing = CGAL::to_double(field.average_spacing());
  std::array<std::size_t, 3> t{};
  REQUIRE(field.seed_triangle(17, t));
  CHECK(t[0] == 17);
  std::vector<std::size_t> nn;
  field.nearest_neighbors(points[17], 2, std::back_inserter(nn));
  CHECK(t[1] == nn[1]); // the nearest other point
  CHECK(!CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]));
  for(int i = 0; i < 3; ++i)
    CHECK(std::sqrt(CGAL::squared_distance(points[t[i]], points[t[(i + 1) % 3]])) < 4 * spacing);
  // visited points are not used
  field.set_visited(t[1]);
  std::array<std::size_t, 3> u{};
  REQUIRE(field.seed_triangle(17, u));
  CHECK(u[1] != t[1]);
  CHECK(u[2] != t[1]);
  // points on a line give no seed
  std::vector<P> line;
  for(int i = 0; i < 50; ++i)
    line.emplace_back(i, 2 * i, 3 * i);
  DS::Point_set_field_3<Epick> collinear(line);
  std::array<std::size_t, 3> w{{9, 9, 9}};
  CHECK(!collinear.seed_triangle(10, w));
  CHECK(w[0] == 9);
}

TEST_CASE("bad input is rejected with a clear error", "[point_set_field_3]")
{
  using P = Epick::Point_3;
  std::vector<P> empty;
  CHECK_THROWS_AS(DS::Point_set_field_3<Epick>(empty), std::invalid_argument);
  CHECK_THROWS_WITH(DS::Point_set_field_3<Epick>(empty), Catch::Contains("empty"));
  std::vector<P> nan{P(0, 0, 0), P(1, 0, 0), P(0, std::numeric_limits<double>::quiet_NaN(), 0)};
  CHECK_THROWS_WITH(DS::Point_set_field_3<Epick>(nan), Catch::Contains("point 2") && Catch::Contains("not finite"));
  std::vector<P> inf{P(std::numeric_limits<double>::infinity(), 0, 0)};
  CHECK_THROWS_AS(DS::Point_set_field_3<Epick>(inf), std::invalid_argument);
  std::vector<P> ok{P(0, 0, 0), P(1, 0, 0), P(0, 1, 0)};
  CHECK_THROWS_WITH(DS::Point_set_field_3<Epick>(ok, DS::parameters::number_of_neighbors(2)),
                    Catch::Contains("number_of_neighbors"));
  // k is capped to the number of points; a single point has no normal
  DS::Point_set_field_3<Epick> three(ok);
  CHECK(three.number_of_neighbors() == 3);
  CHECK(std::abs(CGAL::to_double(three.tangent_plane(P(0.2, 0.2, 5)).normal.z())) == Approx(1.0));
  DS::Point_set_field_3<Epick> single(std::vector<P>{P(1, 2, 3)});
  CHECK(single.tangent_plane(P(0, 0, 0)).normal == CGAL::NULL_VECTOR);
  CHECK(single.project(P(0, 0, 0)) == P(0, 0, 0));
}
