#include <DeformableSurface/mesh_topology.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = Epick::Point_3;
using Mesh = CGAL::Surface_mesh<P>;

TEST_CASE("topology of spheres, discs, annuli, tori and unions", "[mesh_topology]")
{
  const auto sphere = DS::mesh_topology(ds_test::icosphere<Epick>(2));
  CHECK(sphere.components == 1);
  CHECK(sphere.euler_characteristic == 2);
  CHECK(sphere.genus == 0);
  CHECK(sphere.is_closed());

  const auto disc = DS::mesh_topology(ds_test::polar_disc<Epick>(3, 12, 1.0));
  CHECK(disc.boundary_loops == 1);
  CHECK(disc.euler_characteristic == 1);
  CHECK(disc.genus == 0);
  CHECK(!disc.is_closed());

  // two spheres in one mesh
  Mesh two = ds_test::icosphere<Epick>(1);
  const Mesh other = ds_test::icosphere<Epick>(1, 1.0, P(5, 0, 0));
  two.join(other);
  const auto t2 = DS::mesh_topology(two);
  CHECK(t2.components == 2);
  CHECK(t2.euler_characteristic == 4);
  CHECK(t2.genus == 0);

  // CGAL's torus-like meshes
  Mesh torus;
  REQUIRE(CGAL::IO::read_polygon_mesh(ds_test::data_path("meshes/3torus.off"), torus));
  const auto t3 = DS::mesh_topology(torus);
  CHECK(t3.components == 1);
  CHECK(t3.genus == 3);
  CHECK(t3.is_closed());

  // an isolated vertex is not counted
  Mesh lonely = ds_test::icosphere<Epick>(0);
  lonely.add_vertex(P(9, 9, 9));
  CHECK(DS::mesh_topology(lonely).vertices == 12);
  CHECK(DS::mesh_topology(lonely).components == 1);
  CHECK(DS::mesh_topology(Mesh()).components == 0);
}

TEST_CASE("removed elements of a Surface_mesh that is not garbage-collected are not counted", "[mesh_topology]")
{
  Mesh m = ds_test::icosphere<Epick>(1);
  const auto before = DS::mesh_topology(m);
  // remove one face: a disc-topology hole, the removed face stays in the arrays until collect_garbage()
  CGAL::Euler::remove_face(m.halfedge(*m.faces().begin()), m);
  REQUIRE(m.has_garbage());
  const auto t = DS::mesh_topology(m);
  CHECK(t.faces == before.faces - 1);
  CHECK(t.edges == before.edges);
  CHECK(t.vertices == before.vertices);
  CHECK(t.boundary_loops == 1);
  CHECK(t.euler_characteristic == 1);
  CHECK(t.genus == 0);
  m.collect_garbage();
  CHECK(DS::mesh_topology(m).euler_characteristic == 1);
}

TEST_CASE("triangle_angle_quality: the angles of known triangles", "[mesh_topology]")
{
  // an equilateral triangle: every angle 60 degrees
  Mesh equilateral;
  CGAL::make_triangle(P(0, 0, 0), P(2, 0, 0), P(1, std::sqrt(3.0), 0), equilateral);
  const DS::Triangle_angle_quality e = DS::triangle_angle_quality(equilateral);
  CHECK(e.triangles == 1);
  CHECK(e.minimum_angle == Approx(60).epsilon(1e-12));
  CHECK(e.maximum_angle == Approx(60).epsilon(1e-12));
  CHECK(e.small_angle_triangles == 0);
  CHECK(e.small_angle_fraction == 0);

  // a right isosceles triangle (45, 45, 90) and a thin one (10, 10, 160) in one mesh
  Mesh two;
  CGAL::make_triangle(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), two);
  const double tan10 = std::tan(10 * CGAL_PI / 180);
  CGAL::make_triangle(P(5, 0, 0), P(7, 0, 0), P(6, tan10, 0), two);
  const DS::Triangle_angle_quality q = DS::triangle_angle_quality(two);
  CHECK(q.triangles == 2);
  CHECK(q.minimum_angle == Approx(10).epsilon(1e-12));
  CHECK(q.maximum_angle == Approx(160).epsilon(1e-12));
  CHECK(q.small_angle_triangles == 1);
  CHECK(q.small_angle_fraction == 0.5);
  // the right isosceles triangle alone
  Mesh right;
  CGAL::make_triangle(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), right);
  const DS::Triangle_angle_quality r = DS::triangle_angle_quality(right);
  CHECK(r.minimum_angle == Approx(45).epsilon(1e-12));
  CHECK(r.maximum_angle == Approx(90).epsilon(1e-12));

  // the positions of a vertex_point_map instead of the mesh's: the right triangle stretched to 2 x 1
  auto stretched = right.add_property_map<Mesh::Vertex_index, P>("v:stretched").first;
  for(auto v : right.vertices())
    stretched[v] = P(2 * right.point(v).x(), right.point(v).y(), 0);
  const DS::Triangle_angle_quality s = DS::triangle_angle_quality(right, CGAL::parameters::vertex_point_map(stretched));
  CHECK(s.minimum_angle == Approx(std::atan(0.5) * 180 / CGAL_PI).epsilon(1e-12));
  CHECK(s.maximum_angle == Approx(90).epsilon(1e-12));

  // a degenerate triangle (two corners at one point) has a smallest angle of 0; a quad is skipped
  Mesh degenerate;
  CGAL::make_triangle(P(0, 0, 0), P(1, 0, 0), P(1, 0, 0), degenerate);
  CHECK(DS::triangle_angle_quality(degenerate).minimum_angle == 0);
  CHECK(DS::triangle_angle_quality(degenerate).small_angle_fraction == 1);
  Mesh quad;
  CGAL::make_quad(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), quad);
  CHECK(DS::triangle_angle_quality(quad).triangles == 0);
  CHECK(DS::triangle_angle_quality(quad).minimum_angle == 0);
  CHECK(DS::triangle_angle_quality(Mesh()).small_angle_fraction == 0);

  // a subdivided icosahedron: its angles well away from 20 and 90 degrees
  const Mesh sphere = ds_test::icosphere<Epick>(2);
  const DS::Triangle_angle_quality i = DS::triangle_angle_quality(sphere);
  CHECK(i.triangles == 320);
  CHECK(i.minimum_angle > 40);
  CHECK(i.maximum_angle < 90);
}
