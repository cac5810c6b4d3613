#include <DeformableSurface/boundary_operators.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

TEMPLATE_TEST_CASE("the boundary circle of a disc: outward tangential normal, k = -1/r", "[boundary_operators]",
                   Epick, Cartesian)
{
  using K = TestType;
  const double R = 2.0;
  const auto mesh = ds_test::polar_disc<K>(5, 72, R);
  std::size_t n = 0;
  for(auto h : mesh.halfedges()) {
    if(!mesh.is_border(h))
      continue;
    ++n;
    const auto f = DS::boundary_vertex_frame(h, mesh);
    const auto p = mesh.point(mesh.target(h));
    const auto radial = (p - CGAL::ORIGIN) / R;
    CHECK(CGAL::to_double(f.tangential_normal * radial) == Approx(1).epsilon(1e-9));
    CHECK(CGAL::to_double(f.tangential_normal.squared_length()) == Approx(1));
    // locally convex contour: negative, magnitude 1/R within 2%
    CHECK(f.tangential_curvature < 0);
    CHECK(std::abs(f.tangential_curvature) == Approx(1 / R).epsilon(0.02));
    CHECK(DS::tangential_curvature(h, mesh) == f.tangential_curvature);
    CHECK(DS::tangential_normal(h, mesh) == f.tangential_normal);
  }
  CHECK(n == 72);
}

TEST_CASE("a concave contour has positive tangential curvature", "[boundary_operators]")
{
  using P = Epick::Point_3;
  // an annulus: the inner hole's boundary is concave seen from the mesh
  CGAL::Surface_mesh<P> m;
  const std::size_t k = 60;
  const double r_in = 1, r_out = 2;
  std::vector<CGAL::Surface_mesh<P>::Vertex_index> in, out;
  for(std::size_t j = 0; j < k; ++j) {
    const double a = 2 * CGAL_PI * double(j) / double(k);
    in.push_back(m.add_vertex(P(r_in * std::cos(a), r_in * std::sin(a), 0)));
    out.push_back(m.add_vertex(P(r_out * std::cos(a), r_out * std::sin(a), 0)));
  }
  for(std::size_t j = 0; j < k; ++j) {
    const std::size_t jn = (j + 1) % k;
    m.add_face(in[j], out[j], out[jn]);
    m.add_face(in[j], out[jn], in[jn]);
  }
  std::size_t inner = 0, outer = 0;
  for(auto h : m.halfedges()) {
    if(!m.is_border(h))
      continue;
    const auto f = DS::boundary_vertex_frame(h, m);
    const auto p = m.point(m.target(h));
    const double rad = std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length()));
    const auto radial = (p - CGAL::ORIGIN) / rad;
    if(rad < 1.5) {
      ++inner;
      CHECK(CGAL::to_double(f.tangential_normal * radial) == Approx(-1)); // into the hole
      CHECK(f.tangential_curvature == Approx(1 / r_in).epsilon(0.02));
    } else {
      ++outer;
      CHECK(CGAL::to_double(f.tangential_normal * radial) == Approx(1));
      CHECK(f.tangential_curvature == Approx(-1 / r_out).epsilon(0.02));
    }
  }
  CHECK(inner == k);
  CHECK(outer == k);
}

TEST_CASE("on a hemisphere rim the tangential normal lies in the tangent plane", "[boundary_operators]")
{
  const double r = 1.0;
  const auto mesh = ds_test::hemisphere<Epick>(12, 64, r);
  for(auto h : mesh.halfedges()) {
    if(!mesh.is_border(h))
      continue;
    const auto f = DS::boundary_vertex_frame(h, mesh);
    // the rim is at z = 0 and the mesh above it: the front would grow downwards, tangent to the sphere
    CHECK(CGAL::to_double(f.tangential_normal.z()) < -0.99);
    // the rim circle has radius r
    CHECK(std::abs(f.tangential_curvature) == Approx(1 / r).epsilon(0.02));
  }
}

TEST_CASE("collinear boundary vertices have zero curvature; interior halfedges are rejected", "[boundary_operators]")
{
  using P = Epick::Point_3;
  CGAL::Surface_mesh<P> m;
  const auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(2, 0, 0)),
             d = m.add_vertex(P(1, 1, 0));
  m.add_face(a, b, d);
  m.add_face(b, c, d);
  for(auto h : m.halfedges()) {
    if(m.is_border(h) && m.target(h) == b) {
      const auto f = DS::boundary_vertex_frame(h, m);
      CHECK(f.tangential_curvature == 0);
      CHECK(f.tangential_normal.y() == Approx(-1));
    }
    if(!m.is_border(h))
      CHECK_THROWS_WITH(DS::boundary_vertex_frame(h, m), Catch::Contains("not a border halfedge"));
  }
}
