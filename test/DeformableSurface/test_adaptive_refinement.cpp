#include <DeformableSurface/adaptive_refinement.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;
using P = Epick::Point_3;
using Mesh = CGAL::Surface_mesh<P>;

namespace {

// an n x n grid of unit squares in z = 0, two triangles each
Mesh grid(int n)
{
  Mesh m;
  std::vector<std::vector<Mesh::Vertex_index>> v(n + 1, std::vector<Mesh::Vertex_index>(n + 1));
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      v[i][j] = m.add_vertex(P(i, j, 0));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      m.add_face(v[i][j], v[i + 1][j], v[i + 1][j + 1]);
      m.add_face(v[i][j], v[i + 1][j + 1], v[i][j + 1]);
    }
  return m;
}

bool all_triangles(const Mesh& m)
{
  for(auto f : m.faces())
    if(CGAL::halfedges_around_face(m.halfedge(f), m).size() != 3)
      return false;
  return true;
}

// no vertex lies inside an edge it is not an endpoint of (a hanging vertex)
bool no_t_junctions(const Mesh& m)
{
  for(auto e : m.edges()) {
    const P& a = m.point(m.source(m.halfedge(e)));
    const P& b = m.point(m.target(m.halfedge(e)));
    for(auto v : m.vertices()) {
      const P& p = m.point(v);
      if(p == a || p == b)
        continue;
      if(CGAL::collinear(a, b, p) && CGAL::collinear_are_strictly_ordered_along_line(a, p, b))
        return false;
    }
  }
  return true;
}

std::set<std::vector<std::size_t>> face_set(const Mesh& m)
{
  std::set<std::vector<std::size_t>> s;
  for(auto f : m.faces()) {
    std::vector<std::size_t> t;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      t.push_back(std::size_t(v));
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

template <class M>
double mean_sphere_error(const M& m)
{
  // at the centroids and the edge midpoints, where a coarse mesh is farthest from its sphere
  double sum = 0;
  std::size_t n = 0;
  for(auto h : m.halfedges()) {
    if(m.is_border(h))
      continue;
    const auto mid = CGAL::midpoint(m.point(m.source(h)), m.point(m.target(h)));
    sum += std::abs(std::sqrt(CGAL::to_double((mid - CGAL::ORIGIN).squared_length())) - 1);
    ++n;
  }
  return sum / double(n);
}

} // namespace

TEST_CASE("refining one face leaves a valid conforming mesh", "[adaptive_refinement]")
{
  Mesh m = grid(6);
  const Mesh original = m;
  const auto before = face_set(m);
  std::vector<Mesh::Face_index> one{Mesh::Face_index(20)};
  const auto r = DS::refine_faces(m, one, DS::parameters::refinement_rule(DS::Refinement_rule::MIDPOINT));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(all_triangles(m));
  CHECK(no_t_junctions(m));
  CHECK(r.selected_faces == 1);
  CHECK(r.red_faces == 1);
  CHECK(r.new_vertices == 3);
  CHECK(r.green_faces == 3);
  CHECK(m.number_of_faces() == original.number_of_faces() + 3 + 3);
  // old vertices unmoved; faces away from the refined one untouched
  for(auto v : original.vertices())
    CHECK(m.point(v) == original.point(v));
  const auto after = face_set(m);
  std::size_t kept = 0;
  for(const auto& t : before)
    kept += after.count(t);
  CHECK(kept == before.size() - 4);
}

TEST_CASE("the red-green closure promotes faces with two split edges", "[adaptive_refinement]")
{
  Mesh m = grid(8);
  // two faces sharing a vertex-adjacent neighbour: a checkerboard of selected faces forces promotions
  std::vector<Mesh::Face_index> sel;
  for(std::size_t f = 40; f < 60; f += 2)
    sel.push_back(Mesh::Face_index(f));
  const auto r = DS::refine_faces(m, sel);
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(all_triangles(m));
  CHECK(no_t_junctions(m));
  CHECK(r.red_faces > sel.size()); // promoted
  // planar input, butterfly rule: the refinement stays in the plane
  for(auto v : m.vertices())
    CHECK(m.point(v).z() == Approx(0).margin(1e-12));
}

TEST_CASE("sharp tags, projection and interpolated vertex properties", "[adaptive_refinement]")
{
  Mesh m = grid(4);
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  auto u = m.add_property_map<Mesh::Vertex_index, double>("v:u", 0).first;
  for(auto v : m.vertices())
    u[v] = 2 * m.point(v).x() + m.point(v).y();
  // the edge (1,1)-(2,1) is sharp
  for(auto e : m.edges()) {
    const P a = m.point(m.source(m.halfedge(e))), b = m.point(m.target(m.halfedge(e)));
    if(std::min(a.x(), b.x()) == 1 && std::max(a.x(), b.x()) == 2 && a.y() == 1 && b.y() == 1)
      sharp[e] = true;
  }
  std::vector<Mesh::Face_index> all(m.faces().begin(), m.faces().end());
  const auto lift = [](const P& p) { return P(p.x(), p.y(), 0.5); };
  DS::refine_faces(m, all,
                   DS::parameters::edge_split_visitor(
                     [&](Mesh::Vertex_index v, Mesh::Vertex_index a, Mesh::Vertex_index b) { u[v] = (u[a] + u[b]) / 2; },
                     DS::parameters::refinement_rule(DS::Refinement_rule::MIDPOINT,
                                                     CGAL::parameters::edge_is_constrained_map(sharp).projection_functor(lift))));
  std::size_t sharp_count = 0, lifted = 0;
  for(auto e : m.edges())
    sharp_count += sharp[e] ? 1 : 0;
  CHECK(sharp_count == 2);
  for(auto v : m.vertices()) {
    if(m.point(v).z() == 0.5) {
      ++lifted;
      // the parameter is interpolated linearly: it still equals 2x + y at the (unprojected) midpoint
      CHECK(u[v] == Approx(2 * m.point(v).x() + m.point(v).y()));
    }
  }
  CHECK(lifted == 56); // one per edge of the 4 x 4 grid
}

TEST_CASE("only faces whose fitting error is above the threshold are refined", "[adaptive_refinement]")
{
  Mesh m = grid(10);
  // the data: z = 0, with a bump of height 1 over the disc of radius 2 around (5, 5)
  const auto bump = [](const P& p) {
    const double r2 = CGAL::square(p.x() - 5) + CGAL::square(p.y() - 5);
    return r2 < 4 ? std::exp(-r2) - std::exp(-4.0) : 0.0;
  };
  const auto distance = [&](const P& p) { return p.z() - bump(p); };
  std::size_t far_faces = 0;
  for(auto f : m.faces()) {
    const auto e = DS::fitting_error(f, m, distance);
    const P c = CGAL::centroid(m.point(m.source(m.halfedge(f))), m.point(m.target(m.halfedge(f))),
                               m.point(m.target(m.next(m.halfedge(f)))));
    const double r = std::sqrt(CGAL::square(c.x() - 5) + CGAL::square(c.y() - 5));
    if(r > 3.5) {
      ++far_faces;
      CHECK(e.variance == 0);
    }
  }
  const auto before = face_set(m);
  const auto report = DS::refine_by_fitting_error(
    m, distance,
    DS::parameters::variance_threshold(1e-6, DS::parameters::refinement_mode(DS::Refinement_mode::AUTOMATIC))
      .number_of_iterations(2u));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(all_triangles(m));
  CHECK(report.levels == 2);
  REQUIRE(report.modes.size() == 2);
  CHECK(report.modes[0] == DS::Refinement_mode::ADAPTIVE); // a small part of the mesh is above
  CHECK(report.faces_above[0] < 60);
  // faces far from the bump (and from its closure ring) are unchanged
  const auto after = face_set(m);
  std::size_t untouched = 0;
  for(const auto& t : before) {
    const P c = CGAL::centroid(m.point(Mesh::Vertex_index(t[0])), m.point(Mesh::Vertex_index(t[1])),
                               m.point(Mesh::Vertex_index(t[2])));
    if(std::sqrt(CGAL::square(c.x() - 5) + CGAL::square(c.y() - 5)) > 4.5)
      untouched += after.count(t) ? 0 : 1;
  }
  CHECK(untouched == 0);
  CHECK(m.number_of_faces() > 200);
}

TEMPLATE_TEST_CASE("refining a coarse sphere against its distance brings it closer at every level",
                   "[adaptive_refinement]", Epick, Cartesian)
{
  using K = TestType;
  using Q = typename K::Point_3;
  CGAL::Surface_mesh<Q> m;
  CGAL::make_icosahedron(m, Q(0, 0, 0), 1.0);
  const auto distance = [](const Q& p) { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) - 1; };
  const auto project = [](const Q& p) { return CGAL::ORIGIN + (p - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())); };
  double previous = mean_sphere_error(m);
  for(int level = 0; level < 3; ++level) {
    const auto r = DS::refine_by_fitting_error(
      m, distance,
      DS::parameters::refinement_mode(DS::Refinement_mode::ADAPTIVE,
                                      CGAL::parameters::number_of_iterations(1u).projection_functor(project)));
    CHECK(r.levels == 1);
    REQUIRE(r.modes.size() == 1);
    CHECK(r.modes[0] == DS::Refinement_mode::ADAPTIVE);
    REQUIRE(CGAL::is_valid_polygon_mesh(m));
    const double e = mean_sphere_error(m);
    CHECK(e < 0.6 * previous);
    previous = e;
  }
  // automatic mode on a uniformly coarse sphere chooses global levels
  CGAL::Surface_mesh<Q> g;
  CGAL::make_icosahedron(g, Q(0, 0, 0), 1.0);
  const auto r = DS::refine_by_fitting_error(
    g, distance, DS::parameters::variance_threshold(1e-9, CGAL::parameters::number_of_iterations(2u).projection_functor(project)));
  REQUIRE(r.modes.size() == 2);
  CHECK(r.modes[0] == DS::Refinement_mode::GLOBAL);
  CHECK(g.number_of_faces() == 20 * 16);
  CHECK(mean_sphere_error(g) < 0.015); // the sagitta of its edges, about 0.01
}

TEST_CASE("bad input to the refinements", "[adaptive_refinement]")
{
  Mesh quads;
  CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), quads);
  std::vector<Mesh::Face_index> all(quads.faces().begin(), quads.faces().end());
  const auto zero = [](const P&) { return 0.0; };
  CHECK_THROWS_WITH(DS::refine_faces(quads, all), Catch::Contains("not a triangle mesh"));
  CHECK_THROWS_WITH(DS::refine_by_fitting_error(quads, zero), Catch::Contains("not a triangle mesh"));
  CHECK(quads.number_of_faces() == 6);
  Mesh m = grid(2);
  CHECK_THROWS_WITH(DS::refine_by_fitting_error(m, zero, DS::parameters::variance_threshold(-1.0)),
                    Catch::Contains("variance_threshold"));
  CHECK_THROWS_WITH(DS::refine_by_fitting_error(m, zero, DS::parameters::global_fraction(2.0)),
                    Catch::Contains("global_fraction"));
  CHECK(m.number_of_faces() == 8);
  // nothing above the threshold: nothing done, converged
  const auto r = DS::refine_by_fitting_error(m, zero);
  CHECK(r.converged);
  CHECK(r.levels == 0);
  CHECK(m.number_of_faces() == 8);
}
