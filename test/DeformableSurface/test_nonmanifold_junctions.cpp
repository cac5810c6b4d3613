#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/mesh_topology.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = Epick::Point_3;
using Mesh = CGAL::Surface_mesh<P>;
using V = Mesh::Vertex_index;
using Curve = DS::Junction_curve<V>;

namespace {

// a square sheet of n x n quads split in triangles, hinged on the segment x = z = 0, 0 <= y <= 1,
// at the angle theta around it; `spine` gets the vertices on the hinge, y increasing
void add_fin(Mesh& m, int n, double theta, std::vector<V>& spine)
{
  std::vector<V> grid;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j) {
      const double r = double(i) / n, y = double(j) / n;
      grid.push_back(m.add_vertex(P(r * std::cos(theta), y, r * std::sin(theta))));
    }
  auto at = [&](int i, int j) { return grid[std::size_t(i * (n + 1) + j)]; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  spine.clear();
  for(int j = 0; j <= n; ++j)
    spine.push_back(at(0, j));
}

} // namespace

TEST_CASE("three fins welded along their hinge make one surface with non-manifold edges there only", "[nonmanifold_junctions]")
{
  const int n = 6;
  Mesh m;
  std::vector<V> s0, s1, s2;
  add_fin(m, n, 0.0, s0);
  add_fin(m, n, 2.0, s1);
  add_fin(m, n, 4.0, s2);
  REQUIRE(DS::mesh_topology(m).components == 3);
  // two curves: fin 1 on fin 0, fin 2 on fin 1 (the weld is transitive)
  std::vector<Curve> junctions(2);
  junctions[0].sheet = s1;
  junctions[0].model = s0;
  junctions[1].sheet = s2;
  junctions[1].model = s1;

  std::vector<P> points;
  std::vector<std::vector<std::size_t> > polygons;
  DS::weld_junctions(m, junctions, points, polygons);
  CHECK(points.size() == std::size_t(3 * (n + 1) * (n + 1) - 2 * (n + 1)));
  CHECK(polygons.size() == std::size_t(6 * n * n));
  const DS::Soup_topology t = DS::polygon_soup_topology(polygons);
  CHECK(t.components == 1);
  CHECK(t.nonmanifold_edges == std::size_t(n));
  CHECK(t.boundary_loops == 1);
  CHECK(t.boundary_edges == std::size_t(3 * 3 * n));
  CHECK(t.euler_characteristic == 1); // three discs (3) glued along a path: 2 (n + 1) vertices and 2 n edges fewer
  // welded_topology() counts the mesh directly: the same figures as the soup's
  const DS::Soup_topology w = DS::welded_topology(m, junctions);
  ds_test::check_same_counts(w, t);
  CHECK(w.boundary_edges == t.boundary_edges);
  CHECK(w.nonmanifold_edges == t.nonmanifold_edges);
  // every non-manifold edge lies on the hinge
  {
    std::map<std::pair<std::size_t, std::size_t>, int> count;
    for(const auto& f : polygons)
      for(std::size_t i = 0; i < f.size(); ++i) {
        const std::size_t a = f[i], b = f[(i + 1) % f.size()];
        ++count[std::make_pair((std::min)(a, b), (std::max)(a, b))];
      }
    for(const auto& e : count)
      if(e.second > 2)
        for(std::size_t v : {e.first.first, e.first.second}) {
          CHECK(std::abs(points[v].x()) < 1e-12);
          CHECK(std::abs(points[v].z()) < 1e-12);
        }
  }

  // written and read back, the file holds the same non-manifold surface
  const std::string file = "three_fins.off";
  REQUIRE(DS::write_nonmanifold_soup(file, m, junctions));
  std::vector<P> read_points;
  std::vector<std::vector<std::size_t> > read_polygons;
  REQUIRE(CGAL::IO::read_polygon_soup(file, read_points, read_polygons));
  CHECK(read_points.size() == points.size());
  const DS::Soup_topology r = DS::polygon_soup_topology(read_polygons);
  CHECK(r.nonmanifold_edges == t.nonmanifold_edges);
  CHECK(r.components == 1);
  std::remove(file.c_str());

  // without junctions: three separate fins
  const DS::Soup_topology apart = [&] {
    DS::weld_junctions(m, std::vector<Curve>(), points, polygons);
    return DS::polygon_soup_topology(polygons);
  }();
  CHECK(apart.components == 3);
  CHECK(apart.nonmanifold_edges == 0);
  CHECK(apart.boundary_loops == 3);
}

TEST_CASE("the topology of a manifold soup is the mesh's", "[nonmanifold_junctions]")
{
  for(const Mesh& m : {ds_test::icosphere<Epick>(2), ds_test::polar_disc<Epick>(3, 12, 1.0)}) {
    std::vector<P> points;
    std::vector<std::vector<std::size_t> > polygons;
    DS::weld_junctions(m, std::vector<Curve>(), points, polygons);
    const DS::Soup_topology s = DS::polygon_soup_topology(polygons);
    const DS::Mesh_topology t = DS::mesh_topology(m);
    ds_test::check_same_counts(s, t);
    CHECK(s.nonmanifold_edges == 0);
    ds_test::check_same_counts(DS::welded_topology(m, std::vector<Curve>()), t);
  }
}

TEST_CASE("bad junctions and polygons are refused", "[nonmanifold_junctions]")
{
  Mesh m;
  std::vector<V> s0, s1;
  add_fin(m, 2, 0.0, s0);
  add_fin(m, 2, 1.0, s1);
  std::vector<Curve> junctions(1);
  junctions[0].sheet = s1;
  junctions[0].model = std::vector<V>(s0.begin(), s0.begin() + 2);
  std::vector<P> points = {P(0, 0, 0)};
  std::vector<std::vector<std::size_t> > polygons = {{0, 0, 0}};
  CHECK_THROWS_WITH(DS::weld_junctions(m, junctions, points, polygons),
                    Catch::Contains("3 sheet vertices and 2 model vertices"));
  CHECK(points.size() == 1); // untouched
  CHECK(polygons.size() == 1);
  CHECK_THROWS_WITH(DS::polygon_soup_topology(polygons), Catch::Contains("polygon 0 has fewer than 3 distinct vertices"));
  CHECK_THROWS_AS(DS::polygon_soup_topology(std::vector<std::vector<std::size_t> >{{0, 1}}), std::invalid_argument);
}
