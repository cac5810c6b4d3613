// Multiple-view reconstruction: the pinhole camera, the RGB image, the renderer, the
// photo-consistency, the reconstruction of a textured sphere and of a textured torus (genus 1) from
// 12 rendered views, and bad input.
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/multi_view_reconstruction.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Camera = DS::Pinhole_camera_3<K>;
using View = DS::Calibrated_view_3<K>;
using Colour = DS::Rgb_image::Colour;

namespace {

// A solid texture with contrast at the scale of the shapes (unit size): three waves per channel
// along nine fixed directions, of wavelengths 0.45 to 0.8.
template <class Point>
Colour waves(const Point& p)
{
  static const double d[9][3] = {{0.8, 0.6, 0},   {0, 0.6, 0.8},  {-0.6, 0, 0.8},
                                 {0.577, -0.577, 0.577}, {0.6, 0, 0.8}, {0, 0.8, -0.6},
                                 {0.8, 0, -0.6},  {-0.577, 0.577, 0.577}, {0.6, 0.8, 0}};
  const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
  Colour c;
  for(int ch = 0; ch < 3; ++ch) {
    double v = 0.5;
    for(int k = 0; k < 3; ++k) {
      const double* u = d[3 * k + ch];
      v += 0.15 * std::sin(10 * (0.8 + 0.3 * k) * (u[0] * x + u[1] * y + u[2] * z) + 1.7 * ch + 2.3 * k);
    }
    c[std::size_t(ch)] = v;
  }
  return c;
}

// 12 cameras at the vertices of an icosahedron of radius 8 around the origin (turned so that none
// is at a pole: elevations from -70 to 70 degrees), looking at it with a 24 degree field of view.
template <class Kernel>
std::vector<DS::Pinhole_camera_3<Kernel> > icosahedron_cameras(std::size_t pixels)
{
  using P = typename Kernel::Point_3;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{0, 1, t}, {0, -1, t}, {0, 1, -t}, {0, -1, -t}, {1, t, 0},  {-1, t, 0},
                           {1, -t, 0}, {-1, -t, 0}, {t, 0, 1}, {-t, 0, 1}, {t, 0, -1}, {-t, 0, -1}};
  const double ax = 0.35, az = 0.2;
  std::vector<DS::Pinhole_camera_3<Kernel> > out;
  for(const auto& c : v) {
    const double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    double x = c[0] / l, y = c[1] / l, z = c[2] / l;
    const double y2 = std::cos(ax) * y - std::sin(ax) * z, z2 = std::sin(ax) * y + std::cos(ax) * z;
    const double x3 = std::cos(az) * x - std::sin(az) * y2, y3 = std::sin(az) * x + std::cos(az) * y2;
    x = x3, y = y3, z = z2;
    out.push_back(DS::Pinhole_camera_3<Kernel>::look_at(P(8 * x, 8 * y, 8 * z), P(0, 0, 0),
                                                         typename Kernel::Vector_3(0, 0, 1), 24, pixels, pixels));
  }
  return out;
}

std::vector<View> render_views(const Mesh& shape, std::size_t pixels)
{
  std::vector<View> views;
  for(const Camera& c : icosahedron_cameras<K>(pixels))
    views.emplace_back(c, DS::render_view(shape, waves<P3>, c, Colour{{0.2, 0.2, 0.2}}).image);
  return views;
}

// a torus of axis z, n x m quads split in two
Mesh torus_mesh(double R, double r, int n, int m)
{
  Mesh t;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double a = 2 * CGAL_PI * i / n, b = 2 * CGAL_PI * j / m;
      v.push_back(t.add_vertex(P3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const auto a = v[std::size_t(i * m + j)], b = v[std::size_t(((i + 1) % n) * m + j)],
                 c = v[std::size_t(((i + 1) % n) * m + (j + 1) % m)], d = v[std::size_t(i * m + (j + 1) % m)];
      t.add_face(a, b, c);
      t.add_face(a, c, d);
    }
  return t;
}

// the mean and the largest |sdf| over the vertices of m
std::pair<double, double> distances(const Mesh& m, const ds_test::Sdf& sdf)
{
  double mean = 0, worst = 0;
  for(auto v : m.vertices()) {
    const P3& p = m.point(v);
    const double d = std::abs(sdf(p.x(), p.y(), p.z()));
    mean += d;
    worst = (std::max)(worst, d);
  }
  return {mean / double(m.number_of_vertices()), worst};
}

// a closed box mesh around the unit sphere
Mesh start_box()
{
  Mesh m;
  DS::add_seed_box(m, CGAL::Bbox_3(-1.2, -1.2, -1.2, 1.2, 1.2, 1.2), 0.2);
  return m;
}

// whether a and b have the same vertices at the same places
bool same_mesh(const Mesh& a, const Mesh& b)
{
  return ds_test::positions(a) == ds_test::positions(b) && a.number_of_faces() == b.number_of_faces();
}

} // namespace

TEMPLATE_TEST_CASE("Pinhole_camera_3: a known point projects to the known pixel; look_at's orientation",
                   "[multi_view_reconstruction]", K, CGAL::Simple_cartesian<double>)
{
  using Cam = DS::Pinhole_camera_3<TestType>;
  using P = typename TestType::Point_3;
  using V = typename TestType::Vector_3;
  const typename Cam::Rotation identity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Cam c(100, 120, 32, 24, 64, 48, identity, P(0, 0, 0));
  const DS::Image_point q = c.project(P(1, 2, 10));
  CHECK(q.u == Approx(42));
  CHECK(q.v == Approx(48));
  CHECK(q.depth == Approx(10));
  CHECK(c.project(P(0, 0, -1)).depth == Approx(-1)); // behind
  CHECK(c.contains(42, 47.9));
  CHECK_FALSE(c.contains(65, 10));
  // the ray through a pixel goes through the points that project there
  const V r = c.ray_direction(42, 48);
  CHECK(std::sqrt(CGAL::to_double(r.squared_length())) == Approx(1));
  CHECK(CGAL::to_double(r.x() / r.z()) == Approx(0.1));
  CHECK(CGAL::to_double(r.y() / r.z()) == Approx(0.2));
  // the downsampled camera sees the point at half the pixel coordinates
  const DS::Image_point h = c.downsampled().project(P(1, 2, 10));
  CHECK(h.u == Approx(21));
  CHECK(h.v == Approx(24));
  CHECK(c.downsampled(2).width() == 16);

  // look_at: from (0, 0, 5) at the origin, up = +y, 90 degrees: the target at the centre, +y up in
  // the image (a smaller row), +x to the right
  const Cam l = Cam::look_at(P(0, 0, 5), P(0, 0, 0), V(0, 1, 0), 90, 100, 100);
  const DS::Image_point o = l.project(P(0, 0, 0)), up = l.project(P(0, 1, 0)), right = l.project(P(1, 0, 0));
  CHECK(o.u == Approx(50));
  CHECK(o.v == Approx(50));
  CHECK(o.depth == Approx(5));
  CHECK(up.u == Approx(50));
  CHECK(up.v == Approx(40)); // f = 50 pixels: 50 - 50 / 5
  CHECK(right.u == Approx(60));
  CHECK(right.v == Approx(50));
  CHECK(CGAL::to_double(l.viewing_direction().z()) == Approx(-1));
  CHECK(CGAL::to_double(l.centre().z()) == Approx(5));
  CHECK(l.fx() == Approx(50));
  const V axis = l.ray_direction(50, 50);
  CHECK(CGAL::to_double(axis.z()) == Approx(-1));
}

TEST_CASE("Pinhole_camera_3: bad intrinsics and poses are errors", "[multi_view_reconstruction]")
{
  const Camera::Rotation identity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Camera::Rotation skew{{{1, 0.1, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Camera::Rotation mirror{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(Camera(0, 100, 32, 32, 64, 64, identity, P3(0, 0, 0)), Catch::Contains("parameter 'fx' must be a positive"));
  CHECK_THROWS_WITH(Camera(100, nan, 32, 32, 64, 64, identity, P3(0, 0, 0)), Catch::Contains("parameter 'fy' must be a positive"));
  CHECK_THROWS_WITH(Camera(100, 100, nan, 32, 64, 64, identity, P3(0, 0, 0)), Catch::Contains("principal point must be finite"));
  CHECK_THROWS_WITH(Camera(100, 100, 32, 32, 0, 64, identity, P3(0, 0, 0)), Catch::Contains("image size must not be zero (got 0 x 64)"));
  CHECK_THROWS_WITH(Camera(100, 100, 32, 32, 64, 64, skew, P3(0, 0, 0)), Catch::Contains("orthonormal"));
  CHECK_THROWS_WITH(Camera(100, 100, 32, 32, 64, 64, mirror, P3(0, 0, 0)), Catch::Contains("determinant +1"));
  CHECK_THROWS_WITH(Camera(100, 100, 32, 32, 64, 64, identity, P3(nan, 0, 0)), Catch::Contains("centre must be finite"));
  CHECK_THROWS_WITH(Camera::look_at(P3(nan, 0, 5), P3(0, 0, 0), V3(0, 1, 0), 40, 64, 64), Catch::Contains("must be finite"));
  CHECK_THROWS_WITH(Camera::look_at(P3(0, 0, 5), P3(0, 0, 5), V3(0, 1, 0), 40, 64, 64), Catch::Contains("must differ"));
  CHECK_THROWS_WITH(Camera::look_at(P3(0, 0, 5), P3(0, 0, 0), V3(0, 0, 1), 40, 64, 64), Catch::Contains("parallel to the viewing direction"));
  CHECK_THROWS_WITH(Camera::look_at(P3(0, 0, 5), P3(0, 0, 0), V3(0, 1, 0), 180, 64, 64), Catch::Contains("vertical_fov_degrees"));
}

TEST_CASE("Rgb_image: bilinear sampling, the foreground colour, the downsampling", "[multi_view_reconstruction]")
{
  DS::Rgb_image im(2, 2, Colour{{0, 0, 0}});
  im.set_colour(0, 0, Colour{{1, 0, 0}});
  im.set_colour(1, 0, Colour{{0, 1, 0}});
  im.set_colour(0, 1, Colour{{0, 0, 1}});
  im.set_colour(1, 1, Colour{{1, 1, 1}});
  im.set_mask(0, 0, 1);
  im.set_mask(1, 0, 1);
  // the pixel centres, and the middle of the four
  CHECK(im.colour_at(0.5, 0.5)[0] == Approx(1));
  CHECK(im.colour_at(1.5, 0.5)[1] == Approx(1));
  const Colour mid = im.colour_at(1, 1);
  CHECK(mid[0] == Approx(0.5));
  CHECK(mid[1] == Approx(0.5));
  CHECK(mid[2] == Approx(0.5));
  CHECK(im.mask_at(1, 1) == Approx(0.5));
  CHECK(im.mask_at(1, 0.5) == Approx(1));
  // the foreground colour leaves the two background pixels out
  const Colour fg = im.foreground_colour_at(1, 1);
  CHECK(fg[0] == Approx(0.5));
  CHECK(fg[1] == Approx(0.5));
  CHECK(fg[2] == Approx(0));
  const DS::Rgb_image half = im.downsampled();
  CHECK(half.width() == 1);
  CHECK(half.height() == 1);
  CHECK(half.colour(0, 0)[2] == Approx(0.5));
  CHECK(half.mask(0, 0) == Approx(0.5));
  CHECK(half.is_foreground(0, 0));
  CHECK_THROWS_WITH(im.set_colour(0, 0, Colour{{1.5, 0, 0}}), Catch::Contains("in [0, 1]"));
  CHECK_THROWS_WITH(DS::Rgb_image(0, 3), Catch::Contains("size must not be zero"));
}

TEMPLATE_TEST_CASE("render_view: the depth of a plane and of a sphere, the mask, the occlusion by a near object",
                   "[multi_view_reconstruction]", K, CGAL::Simple_cartesian<double>)
{
  using P = typename TestType::Point_3;
  using V = typename TestType::Vector_3;
  using M = CGAL::Surface_mesh<P>;
  using Cam = DS::Pinhole_camera_3<TestType>;
  const Cam camera = Cam::look_at(P(0, 0, 5), P(0, 0, 0), V(0, 1, 0), 60, 80, 60);
  const Colour grey{{0.25, 0.25, 0.25}};
  // the colour tells where the ray hit: (x, y, z) mapped into [0, 1]
  const auto where = [](const P& p) {
    return Colour{{0.5 + 0.1 * CGAL::to_double(p.x()), 0.5 + 0.1 * CGAL::to_double(p.y()), 0.5 + 0.2 * CGAL::to_double(p.z())}};
  };

  SECTION("a plane across the view: depth 5 everywhere, the hit points on the pixel rays")
  {
    M plane;
    const auto a = plane.add_vertex(P(-5, -5, 0)), b = plane.add_vertex(P(5, -5, 0)), c = plane.add_vertex(P(5, 5, 0)),
               d = plane.add_vertex(P(-5, 5, 0));
    plane.add_face(a, b, c);
    plane.add_face(a, c, d);
    const DS::Rendered_view r = DS::render_view(plane, where, camera, grey);
    for(std::size_t j : {0, 17, 30, 59})
      for(std::size_t i : {0, 23, 40, 79}) {
        CHECK(r.depth_at(i, j) == Approx(5));
        CHECK(r.image.mask(i, j) == 1);
        const V ray = camera.ray_direction(double(i) + 0.5, double(j) + 0.5);
        const double t = 5 / -CGAL::to_double(ray.z()); // the ray's parameter at z = 0
        const Colour expected = where(P(0, 0, 5) + t * ray);
        CHECK(r.image.colour(i, j)[0] == Approx(expected[0]));
        CHECK(r.image.colour(i, j)[1] == Approx(expected[1]));
      }
  }

  SECTION("a unit sphere at distance 5: depth 4 at the centre, its disc as the mask, background elsewhere")
  {
    const M sphere = ds_test::icosphere<TestType>(4, 1.0);
    const DS::Rendered_view r = DS::render_view(sphere, where, camera, grey);
    // the centre pixels (the principal point is at the corner of four pixels)
    CHECK(r.depth_at(40, 30) == Approx(4).margin(3e-3)); // the faces are within 3e-3 of the sphere
    CHECK(r.image.is_foreground(40, 30));
    CHECK_FALSE(r.image.is_foreground(0, 0));
    CHECK(r.depth_at(0, 0) == std::numeric_limits<double>::infinity());
    CHECK(r.image.colour(0, 0)[0] == Approx(0.25));
    // the silhouette is the disc of radius f tan(asin(1 / 5))
    std::size_t covered = 0;
    for(std::size_t j = 0; j < 60; ++j)
      for(std::size_t i = 0; i < 80; ++i)
        covered += r.image.is_foreground(i, j) ? 1 : 0;
    const double radius = camera.fy() * std::tan(std::asin(0.2));
    CHECK(double(covered) == Approx(CGAL_PI * radius * radius).epsilon(0.04));
  }

  SECTION("a small square in front of the sphere hides it")
  {
    M scene = ds_test::icosphere<TestType>(3, 1.0);
    const auto a = scene.add_vertex(P(-0.3, -0.3, 2)), b = scene.add_vertex(P(0.3, -0.3, 2)),
               c = scene.add_vertex(P(0.3, 0.3, 2)), d = scene.add_vertex(P(-0.3, 0.3, 2));
    scene.add_face(a, b, c);
    scene.add_face(a, c, d);
    const DS::Rendered_view r = DS::render_view(scene, where, camera, grey);
    CHECK(r.depth_at(40, 30) == Approx(3));                 // the square
    CHECK(r.image.colour(40, 30)[2] == Approx(0.5 + 0.2 * 2)); // its colour (z = 2)
    // beside the square (0.5 from the axis at the sphere's front): the sphere, behind
    const DS::Image_point q = camera.project(P(0.5, 0, std::sqrt(0.75)));
    const std::size_t i = std::size_t(q.u), j = std::size_t(q.v);
    CHECK(r.depth_at(i, j) > 4);
    CHECK(r.image.colour(i, j)[2] < 0.5 + 0.2 * 1.01);
  }
}

TEST_CASE("Photo_consistency_3: near 0 on the true surface, large off it, 1 outside the visual hull",
          "[multi_view_reconstruction]")
{
  const Mesh sphere = ds_test::icosphere<K>(4, 1.0);
  const std::vector<View> views = render_views(sphere, 128);
  const DS::Photo_consistency_3<K> g(views, 0.05);
  const std::vector<P3> directions = ds_test::fibonacci_sphere<K>(400);
  // the mean, and the 95th percentile (on the surface) or 5th percentile (off it), of g at the
  // distance t from the sphere along the radial normal
  const auto stats = [&](double t, bool high) {
    std::vector<double> values;
    for(const P3& d : directions) {
      const V3 n = d - CGAL::ORIGIN;
      values.push_back(g(CGAL::ORIGIN + (1 + t) * n, n));
    }
    std::sort(values.begin(), values.end());
    double mean = 0;
    for(double v : values)
      mean += v;
    return std::make_pair(mean / double(values.size()), values[high ? values.size() * 95 / 100 : values.size() / 20]);
  };
  const auto on = stats(0, true);
  INFO("on the surface: mean " << on.first << ", 95th percentile " << on.second);
  CHECK(on.first < 0.01);
  CHECK(on.second < 0.03);
  for(double t : {-0.05, 0.05}) {
    const auto off = stats(t, false);
    INFO("at " << t << ": mean " << off.first << ", 5th percentile " << off.second);
    CHECK(off.first > 0.6);
    CHECK(off.second > 0.2);
  }
  // outside the visual hull: a view sees the background there
  const DS::Photo_consistency_sample s = g.evaluate(P3(0, 0, 1.6), V3(0, 0, 1));
  CHECK(s.value == Approx(1));
  CHECK(s.background);
  // a point of the surface has many views, in agreement
  const DS::Photo_consistency_sample t = g.evaluate(P3(0.6, 0, 0.8), V3(0.6, 0, 0.8));
  CHECK(t.cameras >= 2);
  CHECK(t.confidence == Approx(1));
  CHECK(t.silhouette == Approx(1));
  CHECK(t.value < 0.05);

  // the depth maps of the current surface hide the far side: a point behind the front of a
  // surface (here the sphere itself, seen through from behind) has no view left
  DS::Photo_consistency_3<K> hidden(views, 0.05);
  hidden.update_visibility(sphere, 0.05);
  CHECK(hidden.has_visibility());
  const DS::Photo_consistency_sample inner = hidden.evaluate(P3(0, 0, 0.5), V3(0, 0, 1));
  CHECK(inner.cameras == 0);
  CHECK(inner.value == Approx(0)); // no evidence either way
  CHECK(hidden.evaluate(P3(0.6, 0, 0.8), V3(0.6, 0, 0.8)).cameras == t.cameras); // the surface itself is seen

  // the bounding box of the visual hull encloses the sphere tightly
  const CGAL::Bbox_3 box = DS::visual_hull_bounding_box(views);
  for(int a = 0; a < 3; ++a) {
    CHECK(box.min(a) < -1);
    CHECK(box.max(a) > 1);
    CHECK(box.min(a) > -1.25);
    CHECK(box.max(a) < 1.25);
  }
}

TEST_CASE("a textured sphere seen in 12 views is reconstructed from the box of its visual hull",
          "[multi_view_reconstruction]")
{
  const Mesh truth = ds_test::icosphere<K>(4, 1.0);
  const std::vector<View> views = render_views(truth, 128);
  Mesh m;
  const DS::Multi_view_reconstruction_status s = DS::reconstruct_from_views(
    views, m, DSP::target_edge_length(0.1, DSP::number_of_resolution_levels(2u, CGAL::parameters::number_of_iterations(200u))));
  m.collect_garbage();
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  CHECK(t.components == 1);
  CHECK(t.genus == 0);
  CHECK(s.levels == 2);
  CHECK(s.level_steps.size() == 2);
  CHECK(s.target_edge_length == Approx(0.1));
  CHECK(s.visibility_updates >= 2);
  CHECK_FALSE(s.vanished);
  const auto d = distances(m, ds_test::ball_sdf(0, 0, 0, 1));
  INFO("steps " << s.steps << ", mean |r - 1| " << d.first << ", max " << d.second << ", " << t.vertices << " vertices");
  CHECK(d.first < 0.005);
  CHECK(d.second < 0.02);
}

TEST_CASE("a textured torus seen in 12 views: the box shrinking onto it opens its hole (genus 1)",
          "[multi_view_reconstruction]")
{
  const double R = 1, r = 0.4;
  const Mesh truth = torus_mesh(R, r, 96, 40);
  const std::vector<View> views = render_views(truth, 128);
  Mesh m;
  DS::add_seed_box(m, DS::visual_hull_bounding_box(views), 0.2);
  std::size_t steps = 0, bad = 0;
  auto check = [&](const DS::Step_report&) {
    ++steps;
    if(!CGAL::is_valid_polygon_mesh(m) || !CGAL::is_closed(m))
      ++bad;
    return true;
  };
  DS::Multi_view_reconstruction_3<Mesh> reconstruction(
    m, views, DSP::target_edge_length(0.1, CGAL::parameters::number_of_iterations(250u).visitor(std::ref(check))));
  CHECK(reconstruction.number_of_levels() == 2);
  CHECK(reconstruction.level_views(0)[0].image.width() == 64);
  const DS::Multi_view_reconstruction_status s = reconstruction.run();
  m.collect_garbage();
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(steps == s.steps);
  CHECK(bad == 0);
  CHECK(CGAL::is_closed(m));
  CHECK(t.components == 1);
  CHECK(t.euler_characteristic == 0);
  CHECK(t.genus == 1);
  CHECK(s.splits >= 1);
  CHECK(s.converged);
  CHECK_FALSE(s.vanished);
  CHECK(reconstruction.current_level() == 2);
  const auto d = distances(m, ds_test::torus_sdf(0, 0, 0, R, r));
  std::vector<double> all;
  const ds_test::Sdf sdf = ds_test::torus_sdf(0, 0, 0, R, r);
  for(auto v : m.vertices())
    all.push_back(std::abs(sdf(m.point(v).x(), m.point(v).y(), m.point(v).z())));
  std::sort(all.begin(), all.end());
  const double p99 = all[all.size() * 99 / 100];
  INFO("steps " << s.steps << ", mean distance " << d.first << ", 99th percentile " << p99 << ", max " << d.second << ", "
                << t.vertices << " vertices");
  CHECK(t.vertices > 1500); // the whole torus at the edge length 0.1 (its area is 15.8)
  CHECK(d.first < 0.005 * R);
  CHECK(p99 < 0.02 * R);
  // the inner equator is seen only through the hole, by few views at grazing angles: a few vertices
  // there stay in shallow dents
  CHECK(d.second < 0.1 * R);
}

TEST_CASE("multiple-view reconstruction: bad input is an error naming it, the mesh unchanged", "[multi_view_reconstruction]")
{
  const Mesh sphere = ds_test::icosphere<K>(3, 1.0);
  std::vector<View> views = render_views(sphere, 32);
  const Mesh box = start_box();
  Mesh m = box;

  CHECK_THROWS_WITH(DS::reconstruct_from_views(std::vector<View>(), m), Catch::Contains("no views"));
  CHECK(same_mesh(m, box));
  CHECK_THROWS_WITH(DS::reconstruct_from_views(std::vector<View>(1, views[0]), m), Catch::Contains("at least 2 views are needed (got 1)"));
  CHECK(same_mesh(m, box));
  Mesh empty;
  CHECK_THROWS_WITH(DS::reconstruct_from_views(std::vector<View>(1, views[0]), empty), Catch::Contains("at least 2 views"));
  CHECK(empty.number_of_vertices() == 0);

  // a camera inside the start box (behind some of its corners)
  std::vector<View> inside = views;
  inside.emplace_back(Camera::look_at(P3(0, 0, 0.5), P3(0, 0, 2), V3(0, 1, 0), 40, 32, 32), views[0].image);
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, inside), Catch::Contains("camera 12 is behind the object"));
  CHECK(same_mesh(m, box));

  // an image of the wrong size: at the view's creation, and in a view changed afterwards
  CHECK_THROWS_WITH(View(views[0].camera, DS::Rgb_image(16, 32)), Catch::Contains("the image is 16 x 32 pixels but its camera's is 32 x 32"));
  std::vector<View> wrong = views;
  wrong[3].image = DS::Rgb_image(16, 16);
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, wrong), Catch::Contains("view 3: the image is 16 x 16"));
  CHECK_THROWS_WITH(DS::reconstruct_from_views(wrong, empty), Catch::Contains("view 3"));
  CHECK(same_mesh(m, box));
  CHECK(empty.number_of_vertices() == 0);

  // parameters
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, views, DSP::colour_sigma(0)), Catch::Contains("colour_sigma"));
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, views, DSP::velocity(-1)), Catch::Contains("velocity"));
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, views, DSP::number_of_resolution_levels(0u)),
                    Catch::Contains("from 1 to 6"));
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, views, DSP::number_of_resolution_levels(4u)),
                    Catch::Contains("too large for the 32 x 32 image of view 0"));
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(m, views, DSP::target_edge_length(std::numeric_limits<double>::quiet_NaN())),
                    Catch::Contains("target_edge_length"));
  CHECK_THROWS_WITH(DS::Photo_consistency_3<K>(views, 0.05, 1.0), Catch::Contains("minimum_cosine"));
  // a start surface that is not closed
  Mesh open = box;
  CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
  const Mesh open_copy = open;
  CHECK_THROWS_WITH(DS::Multi_view_reconstruction_3<Mesh>(open, views), Catch::Contains("closed triangle mesh"));
  CHECK(same_mesh(open, open_copy));
  CHECK(same_mesh(m, box));
  // masks with no foreground: no visual hull
  std::vector<View> blank;
  for(const View& v : views)
    blank.emplace_back(v.camera, DS::Rgb_image(32, 32));
  CHECK_THROWS_WITH(DS::reconstruct_from_views(blank, empty), Catch::Contains("no point is seen on the foreground of every view"));
  CHECK(empty.number_of_vertices() == 0);
}
