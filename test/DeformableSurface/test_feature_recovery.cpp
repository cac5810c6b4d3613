#include <DeformableSurface/feature_recovery.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/internal/mesh_signed_distance.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;
using Mesh = CGAL::Surface_mesh<P>;

namespace {

// the marching-cubes surface of a signed distance sampled on the unit grid [0, n)^3
Mesh marching_cubes(const ds_test::Sdf& sdf, std::size_t n)
{
  DS::internal::Grid_frame_3 grid;
  grid.dims = {{n, n, n}};
  std::vector<double> values(grid.size());
  for(std::size_t l = 0; l < grid.size(); ++l) {
    const auto p = grid.position(l);
    values[l] = sdf(p[0], p[1], p[2]);
  }
  Mesh m;
  DS::internal::marching_cubes_mesh(grid, values, 1.0, m);
  return m;
}

// a closed, valid, triangle mesh with no degenerate face and no self-intersection
void check_sound(Mesh& m)
{
  m.collect_garbage();
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  REQUIRE(CGAL::is_triangle_mesh(m));
  REQUIRE(CGAL::is_closed(m));
  for(auto f : faces(m))
    REQUIRE_FALSE(PMP::is_degenerate_triangle_face(f, m));
  REQUIRE_FALSE(PMP::does_self_intersect(m));
}

std::vector<P> positions(const Mesh& m) { return std::vector<P>(m.points().begin(), m.points().end()); }

} // namespace

TEST_CASE("recover_sharp_features: the edges of a marching-cubes cube become sharp", "[feature_recovery]")
{
  const double c = 10.3, a = 6.2; // faces off the grid: marching cubes cuts every edge off
  Mesh m = marching_cubes(ds_test::box_sdf(c, c, c, a), 22);
  const double true_volume = std::pow(2 * a, 3);
  const double volume_before = CGAL::to_double(PMP::volume(m));
  REQUIRE(ds_test::cube_sharp_edge_coverage(m, c, a) == 0);
  REQUIRE(std::abs(volume_before - true_volume) > 0.015 * true_volume);

  auto sharp = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m))
    put(sharp, e, false);
  const DS::Feature_recovery_report r = DS::recover_sharp_features(m, CGAL::parameters::edge_is_constrained_map(sharp));
  CHECK(r.feature_vertices > 0);
  CHECK(r.inserted_vertices > 0);
  // along the middle of its 12 edges, the mesh has edges of dihedral angle 90 +- 10 degrees
  CHECK(ds_test::cube_sharp_edge_coverage(m, c, a) >= 0.9);
  // the shape is the cube's: the volume within 0.3%, every vertex within 0.05 of its surface but
  // near the corners (which may stay cut off)
  CHECK(std::abs(CGAL::to_double(PMP::volume(m)) - true_volume) <= 0.003 * true_volume);
  const auto sdf = ds_test::box_sdf(c, c, c, a);
  for(auto v : vertices(m)) {
    const P& p = m.point(v);
    if(std::hypot(std::abs(p.x() - c) - a, std::abs(p.y() - c) - a, std::abs(p.z() - c) - a) > 2)
      CHECK(std::abs(sdf(p.x(), p.y(), p.z())) <= 0.05);
  }
  // the edges marked sharp are the report's, and lie on the cube's edges
  std::size_t marked = 0;
  for(auto e : edges(m)) {
    if(!get(sharp, e))
      continue;
    ++marked;
    for(auto v : {source(halfedge(e, m), m), target(halfedge(e, m), m)}) {
      const P& p = m.point(v);
      int on_faces = 0;
      for(int i = 0; i < 3; ++i)
        on_faces += std::abs(std::abs(p[i] - c) - a) <= 0.05;
      CHECK(on_faces >= 2);
    }
  }
  CHECK(marked == r.sharp_edges);
  check_sound(m);
}

TEST_CASE("recover_sharp_features: a concave edge (two overlapping boxes)", "[feature_recovery]")
{
  const double c = 10.3, a = 6.2;
  const auto sdf = ds_test::union_sdf(ds_test::box_sdf(c, c, c, a), ds_test::box_sdf(c + a, c + a, c, a));
  Mesh m = marching_cubes(sdf, 30);
  DS::recover_sharp_features(m);
  check_sound(m);
  // the two concave edges, along z: where the face x = c + a of the first box meets the face y = c
  // of the second, and the face y = c + a of the first meets the face x = c of the second
  auto covered = [&](double lx, double ly) {
    double best = 0;
    std::vector<std::pair<double, double> > spans;
    for(auto e : edges(m)) {
      const auto h = halfedge(e, m);
      const P &p = m.point(source(h, m)), &q = m.point(target(h, m));
      auto off = [&](const P& x) { return std::hypot(x.x() - lx, x.y() - ly); };
      if(off(p) > 0.25 || off(q) > 0.25)
        continue;
      const auto n1 = PMP::compute_face_normal(face(h, m), m), n2 = PMP::compute_face_normal(face(opposite(h, m), m), m);
      if(std::abs(std::acos(std::clamp(CGAL::to_double(n1 * n2), -1.0, 1.0)) * 180 / CGAL_PI - 90) <= 10)
        spans.emplace_back((std::min)(p.z(), q.z()), (std::max)(p.z(), q.z()));
    }
    std::sort(spans.begin(), spans.end());
    double reach = c - 0.8 * a;
    for(const auto& s : spans) {
      const double from = (std::max)(s.first, reach), to = (std::min)(s.second, c + 0.8 * a);
      if(to > from)
        best += to - from;
      reach = (std::max)(reach, s.second);
    }
    return best / (1.6 * a);
  };
  CHECK(covered(c + a, c) >= 0.9);
  CHECK(covered(c, c + a) >= 0.9);
  // the vertices near the middle of the concave edges are on the surface
  for(auto v : vertices(m)) {
    const P& p = m.point(v);
    if(std::abs(p.z() - c) <= 0.8 * a &&
       (std::hypot(p.x() - (c + a), p.y() - c) <= 1.5 || std::hypot(p.x() - c, p.y() - (c + a)) <= 1.5))
      CHECK(std::abs(sdf(p.x(), p.y(), p.z())) <= 0.05);
  }
}

TEST_CASE("recover_sharp_features: smooth surfaces are left as they are", "[feature_recovery]")
{
  for(const double r : {10.0, 100.0}) { // curved faces, and faces flat to 0.4 degree
    Mesh m = ds_test::icosphere<K>(4, r);
    const std::vector<P> before = positions(m);
    const DS::Feature_recovery_report report = DS::recover_sharp_features(m);
    CHECK(report.feature_vertices == 0);
    CHECK(positions(m) == before);
  }
  Mesh ball = marching_cubes(ds_test::ball_sdf(10.3, 10.3, 10.3, 7), 22);
  const std::vector<P> before = positions(ball);
  DS::recover_sharp_features(ball);
  CHECK(positions(ball) == before);
}

TEST_CASE("recover_sharp_features: a mesh that is already sharp keeps its shape", "[feature_recovery]")
{
  Mesh m;
  CGAL::make_hexahedron(P(0, 0, 0), P(8, 0, 0), P(8, 8, 0), P(0, 8, 0), P(0, 8, 8), P(0, 0, 8), P(8, 0, 8), P(8, 8, 8), m);
  PMP::triangulate_faces(m);
  for(int level = 0; level < 3; ++level) {
    const std::vector<Mesh::Face_index> all(m.faces().begin(), m.faces().end());
    DS::refine_faces(m, all, DS::parameters::refinement_rule(DS::Refinement_rule::MIDPOINT));
  }
  const double volume = CGAL::to_double(PMP::volume(m));
  REQUIRE(volume == Approx(512));
  REQUIRE(ds_test::cube_sharp_edge_coverage(m, 4, 4) == Approx(1));
  DS::recover_sharp_features(m);
  check_sound(m);
  CHECK(CGAL::to_double(PMP::volume(m)) == Approx(512).epsilon(1e-9));
  CHECK(ds_test::cube_sharp_edge_coverage(m, 4, 4) == Approx(1));
  for(auto v : vertices(m))
    CHECK(std::abs(ds_test::box_sdf(4, 4, 4, 4)(m.point(v).x(), m.point(v).y(), m.point(v).z())) <= 1e-9);
}

TEST_CASE("recover_sharp_features: bad input", "[feature_recovery]")
{
  Mesh quads;
  CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), quads);
  const std::vector<P> before = positions(quads);
  CHECK_THROWS_WITH(DS::recover_sharp_features(quads), Catch::Contains("not a triangle mesh"));
  CHECK(positions(quads) == before);
  CHECK(quads.number_of_faces() == 6);

  Mesh ball = ds_test::icosphere<K>(2, 1);
  const std::vector<P> ball_before = positions(ball);
  CHECK_THROWS_WITH(DS::recover_sharp_features(ball, CGAL::parameters::sharpness_angle(5)), Catch::Contains("sharpness_angle"));
  CHECK_THROWS_WITH(DS::recover_sharp_features(ball, CGAL::parameters::sharpness_angle(std::nan(""))), Catch::Contains("sharpness_angle"));
  CHECK_THROWS_WITH(DS::recover_sharp_features(ball, CGAL::parameters::neighbor_radius(-1)), Catch::Contains("neighbor_radius"));
  CHECK(positions(ball) == ball_before);

  Mesh empty;
  const DS::Feature_recovery_report r = DS::recover_sharp_features(empty);
  CHECK(r.feature_vertices == 0);
  CHECK(empty.number_of_vertices() == 0);
}
