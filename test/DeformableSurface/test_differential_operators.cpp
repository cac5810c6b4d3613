#include <DeformableSurface/differential_operators.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

TEMPLATE_TEST_CASE("mean curvature of a sphere is -1/r within 2% at every vertex", "[differential_operators]", Epick,
                   Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  const double r = 2.5;
  const P c(1, -2, 0.5);
  const auto mesh = ds_test::icosphere<K>(4, r, c);
  double total_area = 0, total_defect = 0;
  for(auto v : mesh.vertices()) {
    const auto q = DS::vertex_curvature(v, mesh);
    CHECK(q.mean_curvature == Approx(-1 / r).epsilon(0.02));
    // the normal points outward
    const auto radial = (mesh.point(v) - c) / r;
    CHECK(CGAL::to_double(q.normal * radial) > 0.999);
    // the mean curvature normal points inward, H n with H < 0
    CHECK(CGAL::to_double(q.mean_curvature_normal * radial) < 0);
    CHECK(q.gaussian_curvature == Approx(1 / (r * r)).epsilon(0.05));
    total_area += q.area;
    total_defect += q.gaussian_curvature * q.area;
  }
  // the mixed areas tile the surface; Gauss-Bonnet holds exactly for the angle defects
  CHECK(total_area == Approx(CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh))).epsilon(1e-9));
  CHECK(total_defect == Approx(4 * CGAL_PI).epsilon(1e-9));
  const auto v0 = *mesh.vertices().begin();
  CHECK(DS::mean_curvature(v0, mesh) == DS::vertex_curvature(v0, mesh).mean_curvature);
  CHECK(DS::gaussian_curvature(v0, mesh) == DS::vertex_curvature(v0, mesh).gaussian_curvature);
  CHECK(DS::mixed_voronoi_area(v0, mesh) == DS::vertex_curvature(v0, mesh).area);
  CHECK(DS::vertex_normal(v0, mesh) == DS::vertex_curvature(v0, mesh).normal);
  CHECK(DS::mean_curvature_normal(v0, mesh) == DS::vertex_curvature(v0, mesh).mean_curvature_normal);
}

TEST_CASE("a flat disc has zero curvature, on its boundary too", "[differential_operators]")
{
  const auto mesh = ds_test::polar_disc<Epick>(6, 24, 3.0);
  for(auto v : mesh.vertices()) {
    const auto q = DS::vertex_curvature(v, mesh);
    CHECK(q.mean_curvature == Approx(0).margin(1e-12));
    CHECK(CGAL::to_double(q.mean_curvature_normal.squared_length()) == Approx(0).margin(1e-20));
    CHECK(q.normal.z() == Approx(1));
    // on the border too: the angle defect there is the border's geodesic curvature, not K
    CHECK(q.gaussian_curvature == Approx(0).margin(1e-9));
  }
}

TEST_CASE("the rim of a hemisphere has the sphere's mean curvature", "[differential_operators]")
{
  const double r = 1.5;
  const auto mesh = ds_test::hemisphere<Epick>(24, 96, r);
  std::size_t rim = 0;
  for(auto v : mesh.vertices()) {
    const auto q = DS::vertex_curvature(v, mesh);
    if(CGAL::is_border(v, mesh)) {
      ++rim;
      CHECK(q.mean_curvature == Approx(-1 / r).epsilon(0.02));
      CHECK(q.gaussian_curvature == Approx(1 / (r * r)).epsilon(0.05));
      CHECK(CGAL::to_double(q.mean_curvature_normal * q.normal) == Approx(q.mean_curvature));
    }
  }
  CHECK(rim == 96);
}

TEST_CASE("a strip with no interior vertex keeps the one-sided estimate", "[differential_operators]")
{
  using P = Epick::Point_3;
  // a flat strip of two triangles: every vertex is on the border, the boundary term cancels the ring's sum
  CGAL::Surface_mesh<P> m;
  const auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(1, 1, 0)),
             d = m.add_vertex(P(0, 1, 0));
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  for(auto v : m.vertices())
    CHECK(CGAL::to_double(DS::mean_curvature_normal(v, m).squared_length()) == Approx(0).margin(1e-24));
}

TEST_CASE("a vertex of degenerate faces gets zero quantities", "[differential_operators]")
{
  using P = Epick::Point_3;
  CGAL::Surface_mesh<P> m;
  const auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(2, 0, 0));
  m.add_face(a, b, c);
  const auto q = DS::vertex_curvature(b, m);
  CHECK(q.area == 0);
  CHECK(q.normal == CGAL::NULL_VECTOR);
  CHECK(q.mean_curvature == 0);
}
