// Level sets in 2D and 3D: rates of motion with known answers, reinitialization, topology changes,
// extraction, segmentation of an image with a known surface, and bad input.
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/speed_functions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <cmath>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Polyline = std::vector<P2>;

namespace {

template <class LS>
std::vector<Polyline> contours(const LS& ls)
{
  std::vector<Polyline> out;
  ls.extract_contours(out);
  return out;
}

double mean_distance_to(const Polyline& poly, const P2& c)
{
  double s = 0;
  for(const P2& p : poly)
    s += std::sqrt(CGAL::squared_distance(p, c));
  return s / double(poly.size());
}

double signed_area(const Polyline& poly)
{
  double a = 0;
  for(std::size_t i = 0; i < poly.size(); ++i) {
    const P2& p = poly[i];
    const P2& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

double mean_distance_to_sphere(const Mesh& m, const P3& c, double r, double* worst = nullptr)
{
  double s = 0, w = 0;
  for(auto v : m.vertices()) {
    const double d = std::abs(std::sqrt(CGAL::squared_distance(m.point(v), c)) - r);
    s += d;
    w = (std::max)(w, d);
  }
  if(worst)
    *worst = w;
  return s / double(m.number_of_vertices());
}

// |grad phi| by central differences at the band samples within `within` of the front.
template <class LS>
std::pair<double, double> gradient_norm_range_2(const LS& ls, double within)
{
  double lo = 1e300, hi = 0;
  const auto& d = ls.dimensions();
  const double h = ls.spacing()[0];
  for(std::size_t j = 1; j + 1 < d[1]; ++j)
    for(std::size_t i = 1; i + 1 < d[0]; ++i) {
      if(std::abs(ls.value(i, j)) > within)
        continue;
      const double gx = (ls.value(i + 1, j) - ls.value(i - 1, j)) / (2 * h);
      const double gy = (ls.value(i, j + 1) - ls.value(i, j - 1)) / (2 * h);
      const double g = std::sqrt(gx * gx + gy * gy);
      lo = (std::min)(lo, g);
      hi = (std::max)(hi, g);
    }
  return {lo, hi};
}

} // namespace

TEST_CASE("a circle under constant speed grows at the speed, with either scheme", "[level_set]")
{
  for(auto scheme : {DS::Level_set_scheme::FIRST_ORDER_UPWIND, DS::Level_set_scheme::WENO5}) {
    DS::Level_set_2<K, DS::Constant_speed> ls({100, 100}, {1, 1}, P2(0, 0), DS::Constant_speed(1),
                                              DSP::spatial_scheme(scheme, CGAL::parameters::number_of_iterations(50)));
    ls.initialize_from_circles(std::vector<K::Circle_2>{K::Circle_2(P2(50.3, 49.6), 10 * 10)});
    const DS::Level_set_status s = ls.run();
    CHECK(s.iterations == 50);
    CHECK(!s.converged);
    CHECK(s.time == Approx(25).epsilon(1e-9)); // unit speed, h = 1, CFL 0.5
    const auto c = contours(ls);
    REQUIRE(c.size() == 1);
    CHECK(std::abs(mean_distance_to(c[0], P2(50.3, 49.6)) - (10 + s.time)) < 1.0);
    CHECK(signed_area(c[0]) > 0); // counter-clockwise around the inside
  }
}

TEST_CASE("a sphere under constant speed grows at the speed and extracts as a closed sphere", "[level_set]")
{
  DS::Level_set_3<K, DS::Constant_speed> ls({64, 64, 64}, {0.5, 0.5, 0.5}, P3(-16, -16, -16), DS::Constant_speed(1),
                                            CGAL::parameters::number_of_iterations(50));
  ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(0.1, -0.2, 0.3), 3 * 3)});
  const auto s = ls.run();
  CHECK(s.time == Approx(12.5).epsilon(1e-9));
  Mesh m;
  ls.extract_surface(m);
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  const auto t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
  CHECK(std::abs(mean_distance_to_sphere(m, P3(0.1, -0.2, 0.3), 3 + s.time) ) < 0.5);
}

TEST_CASE("marching cubes of a sphere is a closed oriented manifold within half a cell", "[level_set]")
{
  for(double h : {1.0, 0.37}) {
    DS::Level_set_3<K, DS::Constant_speed> ls({40, 40, 40}, {h, h, h}, P3(-20 * h, -20 * h, -20 * h),
                                              DS::Constant_speed(0));
    const double r = 11.3 * h;
    ls.initialize_from_function([&](const P3& p) { return std::sqrt(CGAL::squared_distance(p, P3(0.2 * h, 0, 0))) - r; });
    Mesh m;
    ls.extract_surface(m);
    REQUIRE(CGAL::is_valid_polygon_mesh(m));
    const auto t = DS::mesh_topology(m);
    CHECK(t.components == 1);
    CHECK(t.boundary_loops == 0);
    CHECK(t.euler_characteristic == 2);
    double worst = 0;
    mean_distance_to_sphere(m, P3(0.2 * h, 0, 0), r, &worst);
    CHECK(worst < 0.5 * h);
    for(auto f : m.faces())
      CHECK(!CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, m));
    // outward: the enclosed volume is positive
    CHECK(CGAL::Polygon_mesh_processing::volume(m) > 0);
    CHECK(CGAL::Polygon_mesh_processing::volume(m) == Approx(4.0 / 3 * CGAL_PI * r * r * r).epsilon(0.02));
  }
}

TEST_CASE("under curvature flow a circle vanishes at t = r^2 / 2", "[level_set]")
{
  const double r = 20;
  DS::Level_set_2<K, DS::Curvature_speed> ls({61, 61}, {1, 1}, P2(-30, -30), DS::Curvature_speed(1));
  ls.initialize_from_circles(std::vector<K::Circle_2>{K::Circle_2(P2(0, 0), r * r)});
  const auto s = ls.run();
  CHECK(s.vanished);
  CHECK(!s.converged);
  CHECK(s.time == Approx(r * r / 2).epsilon(0.05));
}

TEST_CASE("under mean-curvature flow a sphere vanishes at t = r^2 / 2", "[level_set]")
{
  const double r = 10;
  DS::Level_set_3<K, DS::Curvature_speed> ls({31, 31, 31}, {1, 1, 1}, P3(-15, -15, -15), DS::Curvature_speed(1));
  ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(0, 0, 0), r * r)});
  const auto s = ls.run();
  CHECK(s.vanished);
  CHECK(s.time == Approx(r * r / 2).epsilon(0.05));
}

TEST_CASE("phi is a signed distance after reinitialization", "[level_set]")
{
  // a function with the right zero level but a gradient far from 1
  DS::Level_set_2<K, DS::Constant_speed> ls({80, 80}, {0.5, 0.5}, P2(-20, -20), DS::Constant_speed(1));
  ls.initialize_from_function([](const P2& p) { return 0.2 * (p.x() * p.x() / 4 + p.y() * p.y() - 81); });
  auto [lo, hi] = gradient_norm_range_2(ls, 1.0);
  CHECK(lo > 0.95);
  CHECK(hi < 1.05);
  // still after motion, its rebuilds and an explicit reinitialization
  for(int i = 0; i < 15; ++i)
    ls.step();
  ls.reinitialize();
  std::tie(lo, hi) = gradient_norm_range_2(ls, 1.0);
  CHECK(lo > 0.95);
  CHECK(hi < 1.05);
}

TEST_CASE("two growing circles merge into one", "[level_set]")
{
  DS::Level_set_2<K, DS::Constant_speed> ls({80, 60}, {1, 1}, P2(0, 0), DS::Constant_speed(1));
  ls.initialize_from_circles(std::vector<K::Circle_2>{K::Circle_2(P2(25, 30), 36), K::Circle_2(P2(55, 30), 36)});
  CHECK(contours(ls).size() == 2);
  for(int i = 0; i < 30; ++i) // t = 15: the radii reach 21, the gap (18) closed
    ls.step();
  const auto c = contours(ls);
  REQUIRE(c.size() == 1);
  CHECK(signed_area(c[0]) > 0);
}

TEST_CASE("a dumbbell under mean-curvature flow pinches off", "[level_set]")
{
  // (in the plane, curve shortening never splits a curve: Grayson's theorem; in space the neck pinches)
  // two balls of radius 7 joined by a cylinder of radius 2: the neck (H = -1/4) goes long before the balls
  DS::Level_set_3<K, DS::Curvature_speed> ls({48, 24, 24}, {1, 1, 1}, P3(0, 0, 0), DS::Curvature_speed(1));
  ls.initialize_from_function([](const P3& p) {
    const double d1 = std::sqrt(CGAL::squared_distance(p, P3(11, 11.5, 11.5))) - 7;
    const double d2 = std::sqrt(CGAL::squared_distance(p, P3(36, 11.5, 11.5))) - 7;
    const double radial = std::sqrt((p.y() - 11.5) * (p.y() - 11.5) + (p.z() - 11.5) * (p.z() - 11.5));
    const double bar = (std::max)(std::abs(p.x() - 23.5) - 12.5, radial - 2);
    return (std::min)({d1, d2, bar});
  });
  auto pieces = [&] {
    Mesh m;
    ls.extract_surface(m);
    return DS::mesh_topology(m).components;
  };
  REQUIRE(pieces() == 1);
  std::size_t n = 1;
  for(int i = 0; i < 400 && n == 1 && !ls.status().vanished; ++i) {
    ls.step();
    if(i % 10 == 0)
      n = pieces();
  }
  CHECK(n == 2);
  CHECK(ls.time() < 10); // the balls (t = 24.5 to vanish) are still there
  Mesh m;
  ls.extract_surface(m);
  const auto t = DS::mesh_topology(m);
  CHECK(t.euler_characteristic == 4); // two spheres
}

TEST_CASE("the initial front from a mask, a mesh and the sequential and parallel runs agree", "[level_set]")
{
  // a mask of a ball: the front midway between the samples
  const std::size_t n = 32;
  std::vector<unsigned char> mask(n * n * n);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < n; ++i)
        mask[i + n * (j + n * k)] = (double(i) - 15.5) * (double(i) - 15.5) + (double(j) - 15.5) * (double(j) - 15.5) +
                                      (double(k) - 15.5) * (double(k) - 15.5) < 100;
  DS::Level_set_3<K, DS::Constant_speed> from_mask({n, n, n}, {1, 1, 1}, P3(0, 0, 0), DS::Constant_speed(0));
  from_mask.initialize_from_mask(mask);
  for(std::size_t l = 0; l < mask.size(); ++l)
    REQUIRE((from_mask.values()[l] < 0) == bool(mask[l]));

  // a closed mesh: phi is its signed distance near the front
  const Mesh sphere = ds_test::icosphere<K>(4, 9.0, P3(15.5, 15.2, 15.9));
  DS::Level_set_3<K, DS::Constant_speed> from_mesh({n, n, n}, {1, 1, 1}, P3(0, 0, 0), DS::Constant_speed(0));
  from_mesh.initialize_from_mesh(sphere);
  double worst = 0;
  for(std::size_t l : from_mesh.band()) {
    const std::size_t i = l % n, j = (l / n) % n, k = l / (n * n);
    const double exact = std::sqrt(CGAL::squared_distance(from_mesh.sample_position(i, j, k), P3(15.5, 15.2, 15.9))) - 9;
    if(std::abs(exact) < 1.5)
      worst = (std::max)(worst, std::abs(from_mesh.value(i, j, k) - exact));
  }
  CHECK(worst < 0.1); // the icosphere's chords are within 0.03 of the sphere

  // the same run under both tags gives the same phi
  auto run = [&](auto tag) {
    using Tag = decltype(tag);
    DS::Level_set_3<K, DS::Constant_speed, DS::Default_visitor, Tag> ls({n, n, n}, {1, 1, 1}, P3(0, 0, 0),
                                                                       DS::Constant_speed(-0.5),
                                                                       CGAL::parameters::number_of_iterations(12));
    ls.initialize_from_mesh(sphere);
    ls.run();
    return ls.values();
  };
  CHECK(run(CGAL::Sequential_tag()) == run(CGAL::Parallel_tag()));
}

TEST_CASE("the geodesic active contour segments a solid torus image as one genus-1 surface", "[level_set]")
{
  // a 48^3 image of a solid torus (R = 12, r = 5 voxels), anti-aliased: I = 1 inside, 0 outside
  const double R = 12, c = 23.7;
  const auto torus_sdf = ds_test::torus_sdf(c, c, c, R, 5);
  const DS::Image_field_3<K> image = ds_test::shape_image<K>(torus_sdf, 48);
  using G = DS::Image_field_3<K>;
  using Speed = DS::Weighted_minimal_surface_speed<G>;
  DS::Level_set_3<K, Speed> ls(image, Speed(1.0, image.edge_stopping(1.0, 0.05)));
  ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(c + R, c, c), 2 * 2)});
  const auto s = ls.run();
  CHECK(s.converged);
  Mesh m;
  ls.extract_surface(m);
  const auto t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.genus == 1);
  double sum = 0;
  for(auto v : m.vertices()) {
    const P3& p = m.point(v);
    sum += std::abs(torus_sdf(p.x(), p.y(), p.z()));
  }
  CHECK(sum / double(m.number_of_vertices()) < 1.0 / 3);
}

TEST_CASE("a speed without terms() is linearized in the curvature and gives the same motion", "[level_set]")
{
  auto lambda = [](const DS::Front_point_2<K>& q) { return 0.5 + q.curvature; };
  DS::Level_set_2<K, decltype(lambda)> a({60, 60}, {1, 1}, P2(0, 0), lambda, CGAL::parameters::number_of_iterations(40));
  auto sum = DS::make_sum_speed(DS::Constant_speed(0.5), DS::Curvature_speed(1));
  DS::Level_set_2<K, decltype(sum)> b({60, 60}, {1, 1}, P2(0, 0), sum, CGAL::parameters::number_of_iterations(40));
  const std::vector<K::Circle_2> seed{K::Circle_2(P2(30, 30), 64)};
  a.initialize_from_circles(seed);
  b.initialize_from_circles(seed);
  a.run();
  b.run();
  double worst = 0;
  for(std::size_t l = 0; l < a.values().size(); ++l)
    worst = (std::max)(worst, std::abs(a.values()[l] - b.values()[l]));
  CHECK(worst < 1e-9);
}

TEST_CASE("the level sets run on Simple_cartesian too", "[level_set]")
{
  using KS = CGAL::Simple_cartesian<double>;
  DS::Level_set_3<KS, DS::Constant_speed> ls({20, 20, 20}, {1, 1, 1}, KS::Point_3(0, 0, 0), DS::Constant_speed(1),
                                             CGAL::parameters::number_of_iterations(4));
  ls.initialize_from_spheres(std::vector<KS::Sphere_3>{KS::Sphere_3(KS::Point_3(10, 10, 10), 16)});
  ls.run();
  CGAL::Surface_mesh<KS::Point_3> m;
  ls.extract_surface(m);
  CHECK(DS::mesh_topology(m).euler_characteristic == 2);
}

TEST_CASE("bad input gets a clear error", "[level_set]")
{
  using LS2 = DS::Level_set_2<K, DS::Constant_speed>;
  using LS3 = DS::Level_set_3<K, DS::Constant_speed>;
  const DS::Constant_speed F(1);
  CHECK_THROWS_WITH(LS2({0, 10}, {1, 1}, P2(0, 0), F), Catch::Contains("the grid is empty"));
  CHECK_THROWS_WITH(LS3({10, 10, 10}, {1, 0, 1}, P3(0, 0, 0), F), Catch::Contains("'spacing'"));
  CHECK_THROWS_WITH(LS3({10, 10, 10}, {1, 1, 1}, P3(0, 0, 0), F, DSP::cfl_number(2.0)), Catch::Contains("cfl_number"));
  CHECK_THROWS_WITH(LS3({10, 10, 10}, {1, 1, 1}, P3(0, 0, 0), F,
                        DSP::spatial_scheme(DS::Level_set_scheme::WENO5, DSP::narrow_band_width(2.0))),
                    Catch::Contains("narrow_band_width"));
  LS3 ls({10, 10, 10}, {1, 1, 1}, P3(0, 0, 0), F);
  CHECK_THROWS_WITH(ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(20, 5, 5), 4)}),
                    Catch::Contains("seed 0 lies outside the grid"));
  CHECK_THROWS_WITH(ls.initialize_from_spheres(std::vector<K::Sphere_3>{}), Catch::Contains("no seed"));
  CHECK_THROWS_WITH(ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(5.5, 5.5, 5.5), 0.01)}),
                    Catch::Contains("the initial front is empty"));
  CHECK_THROWS_WITH(ls.initialize_from_mask(std::vector<bool>(7, true)), Catch::Contains("expected 1000 mask values"));
  CHECK_THROWS_WITH(ls.initialize_from_function([](const P3&) { return std::nan(""); }), Catch::Contains("NaN"));
  Mesh open;
  CGAL::make_triangle(P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), open);
  CHECK_THROWS_WITH(ls.initialize_from_mesh(open), Catch::Contains("closed triangle mesh"));
  CHECK_THROWS_WITH(ls.initialize_from_mesh(Mesh()), Catch::Contains("the mesh is empty"));
  // an uninitialized level set has nothing to move
  CHECK(!ls.step());
  CHECK(ls.status().vanished);
}

TEST_CASE("Zhao-Osher-Fedkiw: a level set around a point cloud shrinks onto it", "[level_set]")
{
  // 4000 points on a sphere of radius 8; the weighted minimal surface speed with g = the distance to
  // the points and v = 0 (F = d H - grad d . n) from a ball of radius 13 around them
  const auto points = ds_test::fibonacci_sphere<K>(4000, 8.0, P3(0.3, -0.2, 0.1));
  const DS::Point_set_field_3<K> field(points);
  using Distance = DS::Point_set_distance_field_3<K>;
  using Speed = DS::Weighted_minimal_surface_speed<Distance>;
  DS::Level_set_3<K, Speed> ls({40, 40, 40}, {0.75, 0.75, 0.75}, P3(-14.6, -14.6, -14.6), Speed(0, Distance(field)),
                               DSP::convergence_tolerance(0.01));
  ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(0, 0, 0), 13 * 13)});
  const auto s = ls.run();
  INFO("front change " << s.front_change << " after " << s.iterations << " steps");
  CHECK(s.converged);
  Mesh m;
  ls.extract_surface(m);
  const auto t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.genus == 0);
  double worst = 0;
  const double mean = mean_distance_to_sphere(m, P3(0.3, -0.2, 0.1), 8.0, &worst);
  CHECK(mean < 0.25 * 0.75);
  CHECK(worst < 0.75);
}
