#include <DeformableSurface/mesh_relaxation.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = Epick::Point_3;
using Mesh = CGAL::Surface_mesh<P>;

namespace {

Mesh grid(int n, double h)
{
  Mesh m;
  std::vector<std::vector<Mesh::Vertex_index>> v(n + 1, std::vector<Mesh::Vertex_index>(n + 1));
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      v[i][j] = m.add_vertex(P(i * h, j * h, 0));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      m.add_face(v[i][j], v[i + 1][j], v[i + 1][j + 1]);
      m.add_face(v[i][j], v[i + 1][j + 1], v[i][j + 1]);
    }
  return m;
}

std::vector<Mesh::Face_index> all_faces(const Mesh& m) { return {m.faces().begin(), m.faces().end()}; }

double longest_edge(const Mesh& m)
{
  double l = 0;
  for(auto e : m.edges())
    l = std::max(l, std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e))))));
  return l;
}

double shortest_edge(const Mesh& m)
{
  double l = 1e300;
  for(auto e : m.edges())
    l = std::min(l, std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e))))));
  return l;
}

long valence_energy(const Mesh& m)
{
  long s = 0;
  for(auto v : m.vertices()) {
    const long d = long(m.degree(v)) - (m.is_border(v) ? 4 : 6);
    s += d * d;
  }
  return s;
}

bool all_normals_up(const Mesh& m)
{
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if(CGAL::normal(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))).z() <= 0)
      return false;
  }
  return true;
}

} // namespace

TEST_CASE("long edges are split until none is longer than the maximum", "[mesh_relaxation]")
{
  Mesh m = grid(3, 1.0);
  const double area = PMP::area(m);
  const auto r = DS::relax_mesh_region(m, all_faces(m), DS::parameters::maximum_edge_length(0.3));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_triangle_mesh(m));
  CHECK(r.splits > 0);
  CHECK(longest_edge(m) <= 0.3);
  CHECK(PMP::area(m) == Approx(area));
  CHECK(all_normals_up(m));
  for(auto v : m.vertices())
    CHECK(m.point(v).z() == 0);
}

TEST_CASE("short edges are collapsed without folds, constrained vertices stay", "[mesh_relaxation]")
{
  Mesh m = grid(6, 1.0);
  // squeeze column 3 against column 2: the edges between them become short
  for(auto v : m.vertices())
    if(m.point(v).x() == 3)
      m.point(v) = P(2.05, m.point(v).y(), 0);
  auto fixed = m.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  const Mesh::Vertex_index pinned(0);
  fixed[pinned] = true;
  const P pinned_at = m.point(pinned);
  const std::size_t faces_before = m.number_of_faces();
  const auto r = DS::relax_mesh_region(m, all_faces(m),
                                       DS::parameters::minimum_edge_length(0.2, CGAL::parameters::vertex_is_constrained_map(fixed))
                                         .do_flip(false));
  m.collect_garbage();
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(r.collapses >= 4); // the interior ones; border vertices pairs are kept
  CHECK(m.number_of_faces() < faces_before);
  CHECK(all_normals_up(m));
  CHECK(m.point(pinned) == pinned_at);
}

TEST_CASE("a short edge among edges near the maximum collapses when a collapse may stretch them", "[mesh_relaxation]")
{
  // a strip whose interior edge ab (0.3 long) has neighbours p and q 1.4 away on its line: the
  // midpoint is 1.55 from them, above the maximum of 1.42
  auto strip = []() {
    Mesh m;
    const auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(0.3, 0, 0)), p = m.add_vertex(P(-1.4, 0, 0)),
               q = m.add_vertex(P(1.7, 0, 0)), t1 = m.add_vertex(P(-0.7, 1.2, 0)), t2 = m.add_vertex(P(0.15, 1.2, 0)),
               t3 = m.add_vertex(P(1.0, 1.2, 0)), s1 = m.add_vertex(P(-0.7, -1.2, 0)), s2 = m.add_vertex(P(0.15, -1.2, 0)),
               s3 = m.add_vertex(P(1.0, -1.2, 0));
    for(const auto& f : {std::array<Mesh::Vertex_index, 3>{p, a, t1}, {a, t2, t1}, {a, b, t2}, {b, t3, t2}, {b, q, t3},
                         {a, p, s1}, {a, s1, s2}, {b, a, s2}, {b, s2, s3}, {q, b, s3}})
      REQUIRE(m.add_face(f[0], f[1], f[2]) != Mesh::null_face());
    return m;
  };
  const auto np = DS::parameters::maximum_edge_length(1.42, DS::parameters::minimum_edge_length(0.6)).do_flip(false);
  Mesh kept = strip();
  const double area = PMP::area(kept);
  CHECK(DS::relax_mesh_region(kept, all_faces(kept), np).collapses == 0);
  CHECK(shortest_edge(kept) == Approx(0.3));

  Mesh m = strip();
  const auto r = DS::relax_mesh_region(m, all_faces(m), DS::parameters::maximum_length_after_collapse(1.6, np));
  m.collect_garbage();
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(r.collapses == 1);
  CHECK(r.splits >= 2); // the stretched edges (at least those to p and q), split after the collapse
  CHECK(shortest_edge(m) >= 0.6);
  CHECK(longest_edge(m) <= 1.42);
  CHECK(all_normals_up(m));
  CHECK(PMP::area(m) == Approx(area));

  CHECK_THROWS_WITH(DS::relax_mesh_region(m, all_faces(m), DS::parameters::maximum_length_after_collapse(1.0, np)),
                    Catch::Contains("maximum_length_after_collapse"));
}

TEST_CASE("valence flips lower the valence energy and keep the mesh flat", "[mesh_relaxation]")
{
  // a fan of 12 triangles around one vertex inside a ring: valence 12 at the centre
  Mesh m = ds_test::polar_disc<Epick>(3, 12, 3.0);
  const long before = valence_energy(m);
  const auto r = DS::relax_mesh_region(m, all_faces(m));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(r.flips > 0);
  CHECK(valence_energy(m) < before);
  CHECK(all_normals_up(m));
}

TEST_CASE("constrained edges are neither flipped nor collapsed; faces outside the region stay", "[mesh_relaxation]")
{
  Mesh m = ds_test::polar_disc<Epick>(3, 12, 3.0);
  auto locked = m.add_property_map<Mesh::Edge_index, bool>("e:locked", true).first;
  const auto r = DS::relax_mesh_region(m, all_faces(m), CGAL::parameters::edge_is_constrained_map(locked));
  CHECK(r.flips == 0);
  // only half of the disc is the region: the faces of the other half are untouched
  Mesh half = ds_test::polar_disc<Epick>(4, 16, 3.0);
  std::vector<Mesh::Face_index> region;
  std::set<std::vector<std::size_t>> outside_before;
  for(auto f : half.faces()) {
    const auto h = half.halfedge(f);
    const P c = CGAL::centroid(half.point(half.source(h)), half.point(half.target(h)), half.point(half.target(half.next(h))));
    std::vector<std::size_t> t;
    for(auto v : CGAL::vertices_around_face(h, half))
      t.push_back(std::size_t(v));
    if(c.x() < 0)
      region.push_back(f);
    else if(c.x() > 1)
      outside_before.insert(t);
  }
  DS::relax_mesh_region(half, region, DS::parameters::maximum_edge_length(0.4).number_of_relaxation_steps(3u));
  REQUIRE(CGAL::is_valid_polygon_mesh(half));
  std::set<std::vector<std::size_t>> after;
  for(auto f : half.faces()) {
    std::vector<std::size_t> t;
    for(auto v : CGAL::vertices_around_face(half.halfedge(f), half))
      t.push_back(std::size_t(v));
    after.insert(t);
  }
  for(const auto& t : outside_before)
    CHECK(after.count(t) == 1);
}

TEST_CASE("tangential smoothing keeps a sphere's shape and evens its edges", "[mesh_relaxation]")
{
  Mesh m = ds_test::icosphere<Epick>(3, 1.0);
  CGAL::Random rng(5);
  for(auto v : m.vertices()) {
    // jitter within the tangent plane, then back onto the sphere
    const auto n = (m.point(v) - CGAL::ORIGIN);
    const auto t = CGAL::cross_product(n, Epick::Vector_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1)));
    const P q = m.point(v) + 0.03 * t;
    m.point(v) = CGAL::ORIGIN + (q - CGAL::ORIGIN) / std::sqrt((q - CGAL::ORIGIN).squared_length());
  }
  const double ratio_before = shortest_edge(m) / longest_edge(m);
  DS::relax_mesh_region(m, all_faces(m), CGAL::parameters::number_of_relaxation_steps(5u).do_flip(false));
  const double ratio_after = shortest_edge(m) / longest_edge(m);
  CHECK(ratio_after > ratio_before);
  double worst = 0;
  for(auto v : m.vertices())
    worst = std::max(worst, std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - 1));
  CHECK(worst < 0.01); // the edges are about 0.15: tangential moves leave only a second-order drift
}

TEST_CASE("split vertices are reported for property interpolation; bad parameters are rejected", "[mesh_relaxation]")
{
  Mesh m = grid(2, 1.0);
  auto u = m.add_property_map<Mesh::Vertex_index, double>("v:u", 0).first;
  for(auto v : m.vertices())
    u[v] = m.point(v).x() + 3 * m.point(v).y();
  DS::relax_mesh_region(m, all_faces(m),
                        DS::parameters::maximum_edge_length(0.6, DS::parameters::edge_split_visitor(
                                                                   [&](Mesh::Vertex_index v, Mesh::Vertex_index a, Mesh::Vertex_index b) {
                                                                     u[v] = (u[a] + u[b]) / 2;
                                                                   }))
                          .do_flip(false));
  for(auto v : m.vertices())
    CHECK(u[v] == Approx(m.point(v).x() + 3 * m.point(v).y()));
  const std::size_t nv = m.number_of_vertices();
  CHECK_THROWS_WITH(DS::relax_mesh_region(m, all_faces(m), DS::parameters::maximum_edge_length(-1.0)),
                    Catch::Contains("maximum_edge_length"));
  CHECK_THROWS_WITH(DS::relax_mesh_region(m, all_faces(m), DS::parameters::minimum_edge_length(0.6, DS::parameters::maximum_edge_length(1.0))),
                    Catch::Contains("half"));
  CHECK(m.number_of_vertices() == nv);
}
