// Copyright (c) 2026 DeformableSurface contributors.
// Shape tracking through sequences of 3D images of moving, deforming objects whose surfaces are
// known: the vertex correspondence while the topology stays, the distance to the true surface in
// every frame, the motion prediction, a merge, and bad input.
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/shape_tracking.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = CGAL::Deformable_surface::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Image = DS::Image_field_3<K>;

namespace {

// the nx x n x n image of unit voxels at the origin of the shape
Image frame_image(const ds_test::Sdf& sdf, std::size_t nx, std::size_t n)
{
  std::vector<double> voxels(nx * n * n);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < nx; ++i)
        voxels[i + nx * (j + n * k)] = std::clamp(0.5 - sdf(double(i), double(j), double(k)), 0.0, 1.0);
  return Image({nx, n, n}, {1, 1, 1}, P3(0, 0, 0), voxels);
}

double max_distance(const Mesh& m, const ds_test::Sdf& sdf)
{
  double d = 0;
  for(auto v : m.vertices())
    d = (std::max)(d, std::abs(sdf(m.point(v).x(), m.point(v).y(), m.point(v).z())));
  return d;
}

// a ball of radius r whose centre moves along x by `step` voxels a frame
struct Moving_ball
{
  double x0, step, r;
  ds_test::Sdf sdf(std::size_t f) const { return ds_test::ball_sdf(x0 + step * double(f), 16, 16, r); }
};

} // namespace

TEST_CASE("tracking a translating ball over 10 frames keeps the vertices and lands within half a voxel", "[shape_tracking]")
{
  const Moving_ball ball{12, 1.5, 7};
  std::vector<Image> frames;
  for(std::size_t f = 0; f < 10; ++f)
    frames.push_back(frame_image(ball.sdf(f), 44, 32));
  for(const bool prediction : {true, false}) {
    INFO("motion prediction: " << prediction);
    Mesh m; // empty: the first frame is segmented
    std::vector<Mesh> surfaces;
    const DS::Shape_tracking_status s =
      DS::track_surface(frames, 0.5, m, std::back_inserter(surfaces), DSP::motion_prediction(prediction));
    REQUIRE(s.frames.size() == 10);
    REQUIRE(surfaces.size() == 10);
    CHECK_FALSE(s.frames[0].correspondence); // segmented, not tracked
    CHECK(s.frames_with_correspondence == 9);
    for(std::size_t f = 0; f < 10; ++f) {
      INFO("frame " << f);
      const Mesh& sf = surfaces[f];
      CHECK(s.frames[f].converged);
      CHECK(CGAL::is_valid_polygon_mesh(sf));
      CHECK(CGAL::is_closed(sf));
      CHECK_FALSE(PMP::does_self_intersect(sf));
      CHECK(max_distance(sf, ball.sdf(f)) < 0.5);
      CHECK(sf.number_of_vertices() == surfaces[0].number_of_vertices());
      CHECK(s.frames[f].vertices == sf.number_of_vertices());
      if(f > 0) {
        CHECK(s.frames[f].correspondence);
        CHECK(s.frames[f].topology_changes == 0);
        // the centroid follows the ball
        CHECK(s.frames[f].motion[0] == Approx(ball.step).margin(prediction ? 0.1 : 0.2));
        CHECK(std::abs(s.frames[f].motion[1]) < 0.1);
        CHECK(std::abs(s.frames[f].motion[2]) < 0.1);
        // corresponding vertices move with the ball when the tracker translates them; the normal
        // flow alone moves a vertex along its normal, by the translation times n_x, whose mean
        // square over a sphere is a third (in the first frames: then the vertices pile up behind
        // the ball, and the smoothing drags them along)
        double dx = 0, dy = 0;
        for(auto v : sf.vertices()) {
          dx += sf.point(v).x() - surfaces[f - 1].point(v).x();
          dy += sf.point(v).y() - surfaces[f - 1].point(v).y();
        }
        if(prediction || f == 1)
          CHECK(dx / double(sf.number_of_vertices()) == Approx(prediction ? ball.step : ball.step / 3).margin(0.15));
        CHECK(std::abs(dy / double(sf.number_of_vertices())) < 0.15);
        // the frame starts where the measured (or the steady) motion takes it
        if(prediction)
          CHECK(s.frames[f].prediction[0] == Approx(ball.step).margin(0.1));
      }
      if(!prediction || f == 0)
        CHECK(s.frames[f].prediction[0] == 0);
    }
  }
}

TEST_CASE("the motion prediction follows a ball moving by more than the collision distance per frame", "[shape_tracking]")
{
  // 4 voxels a frame, two thirds of the radius: the normal flow alone would pile the vertices up
  // behind the ball
  const Moving_ball ball{10, 4, 6};
  std::vector<Image> frames;
  for(std::size_t f = 0; f < 6; ++f)
    frames.push_back(frame_image(ball.sdf(f), 48, 32));
  Mesh m;
  std::vector<Mesh> surfaces;
  const auto s = DS::track_surface(frames, 0.5, m, std::back_inserter(surfaces));
  CHECK(s.frames_with_correspondence == frames.size() - 1);
  for(std::size_t f = 0; f < frames.size(); ++f) {
    INFO("frame " << f);
    CHECK(s.frames[f].converged);
    CHECK(max_distance(surfaces[f], ball.sdf(f)) < 0.5);
    if(f == 0)
      continue;
    double dx = 0;
    for(auto v : surfaces[f].vertices())
      dx += surfaces[f].point(v).x() - surfaces[f - 1].point(v).x();
    CHECK(dx / double(surfaces[f].number_of_vertices()) == Approx(ball.step).margin(0.15));
    // the first tracked frame measures the motion (and runs again from it); the next ones start
    // from the steady motion and only correct it
    if(f >= 2)
      CHECK(s.frames[f].steps < s.frames[1].steps / 2);
  }
}

TEST_CASE("a pulsating ball keeps its vertices while it grows and shrinks", "[shape_tracking]")
{
  const double radii[] = {6, 7, 8, 9, 8, 7, 6};
  std::vector<Image> frames;
  for(double r : radii)
    frames.push_back(frame_image(ds_test::ball_sdf(16, 16, 16, r), 32, 32));
  Mesh m;
  DS::add_seed_sphere(m, P3(16, 16, 16), 6, 1.5);
  const std::size_t n = m.number_of_vertices();
  DS::Surface_tracker_3<Mesh> tracker(m);
  CHECK(tracker.target_edge_length() > 0);
  for(std::size_t f = 0; f < frames.size(); ++f) {
    INFO("frame " << f);
    const Mesh before = m;
    const DS::Tracked_frame t = tracker.track(frames[f], 0.5);
    CHECK(t.frame == f);
    CHECK(t.correspondence);
    CHECK(m.number_of_vertices() == n);
    CHECK(max_distance(m, ds_test::ball_sdf(16, 16, 16, radii[f])) < 0.5);
    CHECK_FALSE(PMP::does_self_intersect(m));
    // a vertex moves radially with the pulsation (the smoothing slides it little)
    double radial = 0;
    for(auto v : m.vertices()) {
      const auto a = before.point(v) - P3(16, 16, 16), b = m.point(v) - P3(16, 16, 16);
      radial += std::sqrt(b.squared_length()) - std::sqrt(a.squared_length());
    }
    const double expected = f == 0 ? 0 : radii[f] - radii[f - 1];
    CHECK(radial / double(n) == Approx(expected).margin(0.2));
  }
  CHECK(tracker.frames().size() == frames.size());
}

TEST_CASE("two balls that meet merge: that frame loses the correspondence, the next ones keep the new one", "[shape_tracking]")
{
  // two balls of radius 6 approach each other along x until they overlap
  const double gaps[] = {6, 4, 2, -1, -2, -2};
  auto sdf = [&](std::size_t f) {
    const double d = 6 + gaps[f] / 2; // centre to the middle
    return ds_test::union_sdf(ds_test::ball_sdf(24 - d, 16, 16, 6), ds_test::ball_sdf(24 + d, 16, 16, 6));
  };
  std::vector<Image> frames;
  for(std::size_t f = 0; f < 6; ++f)
    frames.push_back(frame_image(sdf(f), 48, 32));
  Mesh m;
  std::vector<Mesh> surfaces;
  const auto s = DS::track_surface(frames, 0.5, m, std::back_inserter(surfaces), DSP::target_edge_length(1.5));
  REQUIRE(s.frames.size() == 6);
  CHECK(DS::mesh_topology(surfaces[0]).components == 2);
  CHECK(DS::mesh_topology(surfaces[5]).components == 1);
  CHECK(DS::mesh_topology(surfaces[5]).genus == 0);
  std::size_t merged = 6;
  for(std::size_t f = 0; f < 6; ++f)
    if(s.frames[f].topology_changes > 0 && merged == 6)
      merged = f;
  REQUIRE(merged < 6);
  CHECK(merged >= 3); // not before the balls touch
  CHECK_FALSE(s.frames[merged].correspondence);
  for(std::size_t f = 1; f < 6; ++f) {
    INFO("frame " << f);
    CHECK(CGAL::is_closed(surfaces[f]));
    CHECK(max_distance(surfaces[f], sdf(f)) < 0.6);
    if(f != merged)
      CHECK(s.frames[f].correspondence == (s.frames[f].topology_changes == 0));
  }
  CHECK(surfaces[5].number_of_vertices() == s.frames[5].vertices);
}

TEST_CASE("the tracker with the full relaxation, and with a speed of the user's", "[shape_tracking]")
{
  // without keep_connectivity the relaxation remeshes: the surface is still tracked
  const Moving_ball ball{12, 1.5, 7};
  Mesh m;
  DS::add_seed_sphere(m, P3(12, 16, 16), 7, 1);
  DS::Surface_tracker_3<Mesh, CGAL::Sequential_tag> tracker(m, DSP::keep_connectivity(false));
  for(std::size_t f = 1; f < 4; ++f) {
    const auto t = tracker.track(frame_image(ball.sdf(f), 44, 32), 0.5);
    CHECK(t.converged);
    CHECK(max_distance(m, ball.sdf(f)) < 0.5);
  }
  // a constant speed over a fixed number of steps moves a sphere outward, in an unbounded domain
  Mesh s;
  DS::add_seed_sphere(s, P3(0, 0, 0), 5, 1);
  DS::Surface_tracker_3<Mesh> grow(s, CGAL::parameters::number_of_iterations(20u));
  const auto t = grow.track_speed(DS::Constant_speed(1));
  CHECK(t.steps == 20);
  CHECK(t.correspondence);
  CHECK_FALSE(t.converged);
  double r = 0;
  for(auto v : s.vertices())
    r += std::sqrt((s.point(v) - P3(0, 0, 0)).squared_length());
  CHECK(r / double(s.number_of_vertices()) > 5.2);
}

TEST_CASE("a visitor that stops ends the sequence after the frame", "[shape_tracking]")
{
  const Moving_ball ball{12, 1.5, 7};
  std::vector<Image> frames;
  for(std::size_t f = 0; f < 4; ++f)
    frames.push_back(frame_image(ball.sdf(f), 44, 32));
  Mesh m;
  DS::add_seed_sphere(m, P3(12, 16, 16), 6, 1.5);
  std::size_t calls = 0;
  auto stop_at_frame_two = [&](const DS::Step_report&) { return ++calls < 3; };
  std::vector<Mesh> surfaces;
  const auto s = DS::track_surface(frames, 0.5, m, std::back_inserter(surfaces), CGAL::parameters::visitor(stop_at_frame_two));
  CHECK(s.cancelled);
  CHECK(s.frames.size() == 1);
  CHECK(s.frames[0].cancelled);
  CHECK(surfaces.size() == 1);
  CHECK(CGAL::is_closed(m));
}

TEST_CASE("bad input to the tracker gets a clear error and leaves the mesh unchanged", "[shape_tracking]")
{
  const Image image = frame_image(ds_test::ball_sdf(16, 16, 16, 7), 32, 32);
  Mesh empty;
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(empty), Catch::Contains("Surface_tracker_3") && Catch::Contains("empty"));
  Mesh sheet = ds_test::unit_square_sheet<Mesh>(4);
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(sheet), Catch::Contains("closed"));
  Mesh m;
  DS::add_seed_sphere(m, P3(16, 16, 16), 5, 1.5);
  const auto before = ds_test::positions(m);
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(m, DSP::target_edge_length(-1.0)), Catch::Contains("target_edge_length"));
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(m, CGAL::parameters::number_of_iterations(0u)), Catch::Contains("number_of_iterations"));
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(m, DSP::velocity(0.0)), Catch::Contains("velocity"));
  CHECK_THROWS_WITH(DS::Surface_tracker_3<Mesh>(m, DSP::smoothing_sigma(-1.0)), Catch::Contains("smoothing_sigma"));
  DS::Surface_tracker_3<Mesh> tracker(m);
  CHECK_THROWS_WITH(tracker.track(image, std::nan("")), Catch::Contains("iso"));
  // a frame whose box does not hold the surface
  const Image small = frame_image(ds_test::ball_sdf(4, 4, 4, 3), 8, 8);
  CHECK_THROWS_WITH(tracker.track(small, 0.5), Catch::Contains("domain"));
  CHECK(ds_test::positions(m) == before);
  CHECK(tracker.frames().empty());
  std::vector<Image> none;
  std::vector<Mesh> out;
  CHECK_THROWS_WITH(DS::track_surface(none, 0.5, m, std::back_inserter(out)), Catch::Contains("no frames"));
  const std::vector<Image> blank{frame_image(ds_test::ball_sdf(-100, -100, -100, 1), 16, 16)};
  Mesh e;
  CHECK_THROWS_WITH(DS::track_surface(blank, 0.5, e, std::back_inserter(out)), Catch::Contains("no voxel above"));
  CHECK(out.empty());
  CHECK(ds_test::positions(m) == before);
}
