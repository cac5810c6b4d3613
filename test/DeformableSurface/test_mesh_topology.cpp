#include <DeformableSurface/mesh_topology.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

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
