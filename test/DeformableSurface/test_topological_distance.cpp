#include <DeformableSurface/topological_distance.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

namespace {

// All-pairs shortest edge paths by Floyd-Warshall: the brute-force reference.
template <class Mesh>
std::vector<std::vector<double> > floyd_warshall(const Mesh& m)
{
  const std::size_t n = num_vertices(m);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double> > d(n, std::vector<double>(n, inf));
  for(auto v : vertices(m))
    d[std::size_t(v)][std::size_t(v)] = 0;
  for(auto e : edges(m)) {
    const auto a = source(e, m), b = target(e, m);
    const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(a), m.point(b))));
    d[std::size_t(a)][std::size_t(b)] = d[std::size_t(b)][std::size_t(a)] = l;
  }
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; j < n; ++j)
        d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

} // namespace

TEMPLATE_TEST_CASE("Dijkstra distances equal the Floyd-Warshall reference on small meshes", "[topological_distance]",
                   Epick, Cartesian)
{
  using Point = typename TestType::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<Mesh> meshes;
  meshes.push_back(ds_test::icosphere<TestType>(1));
  meshes.push_back(ds_test::unit_square_sheet<Mesh>(7));
  {
    // a jittered sheet: distances that are not multiples of one length
    Mesh m = ds_test::unit_square_sheet<Mesh>(6);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for(auto v : vertices(m))
      m.point(v) = Point(m.point(v).x() + u(rng), m.point(v).y() + u(rng), u(rng));
    meshes.push_back(m);
  }
  for(Mesh& m : meshes) {
    const auto ref = floyd_warshall(m);
    auto dist = m.template add_property_map<typename Mesh::Vertex_index, double>("v:d", -1).first;
    for(auto s : vertices(m)) {
      const double largest = DS::topological_distances(m, std::vector<typename Mesh::Vertex_index>{s}, dist);
      double ref_largest = 0;
      for(auto v : vertices(m)) {
        REQUIRE(get(dist, v) == Approx(ref[std::size_t(s)][std::size_t(v)]).margin(1e-12));
        ref_largest = std::max(ref_largest, ref[std::size_t(s)][std::size_t(v)]);
      }
      CHECK(largest == Approx(ref_largest));
    }
  }
}

TEST_CASE("several sources give the distance to the nearest; a region and other components stay unreached",
          "[topological_distance]")
{
  using Point = Epick::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  using VD = Mesh::Vertex_index;
  Mesh m = ds_test::unit_square_sheet<Mesh>(9);
  const auto ref = floyd_warshall(m);
  std::vector<VD> border;
  for(VD v : vertices(m))
    if(m.is_border(v))
      border.push_back(v);
  auto dist = m.add_property_map<VD, double>("v:d", -1).first;
  DS::topological_distances(m, border, dist);
  for(VD v : vertices(m)) {
    double best = std::numeric_limits<double>::infinity();
    for(VD b : border)
      best = std::min(best, ref[std::size_t(b)][std::size_t(v)]);
    REQUIRE(get(dist, v) == Approx(best).margin(1e-12));
  }
  // on this sheet the distance to the border is the grid distance to the nearest side
  const VD centre(40);
  CHECK(get(dist, centre) == Approx(0.5));

  // a region: the left half (x <= 0.5); paths cannot cross into the right half
  auto left = m.add_property_map<VD, bool>("v:left", false).first;
  for(VD v : vertices(m))
    put(left, v, m.point(v).x() <= 0.5 + 1e-9);
  DS::topological_distances(m, std::vector<VD>{VD(0)}, dist, DS::parameters::vertex_region_map(left));
  for(VD v : vertices(m)) {
    if(get(left, v))
      CHECK(get(dist, v) == Approx(ref[0][std::size_t(v)]).margin(1e-12)); // shortest paths of the left half stay in it
    else
      CHECK(std::isinf(get(dist, v)));
  }

  // another component is not reached; no source: every distance is infinite
  Mesh two = m;
  CGAL::make_tetrahedron(Point(5, 0, 0), Point(6, 0, 0), Point(5, 1, 0), Point(5, 0, 1), two);
  auto d2 = two.add_property_map<VD, double>("v:d2", -1).first;
  DS::topological_distances(two, std::vector<VD>{VD(0)}, d2);
  std::size_t unreached = 0;
  for(VD v : vertices(two))
    unreached += std::isinf(get(d2, v)) ? 1 : 0;
  CHECK(unreached == 4);
  CHECK(DS::topological_distances(two, std::vector<VD>{}, d2) == 0);
  CHECK(std::isinf(get(d2, VD(0))));
}
