// Shapes with known answers, and checks, shared by the tests.
#ifndef DS_TEST_HELPERS_H
#define DS_TEST_HELPERS_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>
#include <catch2/catch.hpp>

#include "../../examples/DeformableSurface/example_clouds.h"

#include <cmath>
#include <string>
#include <vector>

namespace ds_test {

inline std::string data_path(const std::string& relative) { return std::string(DS_DATA_DIR) + "/" + relative; }

/// The positions of the vertices of `m`, in the order of its vertices.
template <class Mesh>
std::vector<typename Mesh::Point> positions(const Mesh& m)
{
  std::vector<typename Mesh::Point> out;
  for(auto v : m.vertices())
    out.push_back(m.point(v));
  return out;
}

/// The unit square [0, 1]^2 in z = 0 with n x n vertices, each cell split along the diagonal from
/// (i, j) to (i + 1, j + 1).
template <class Mesh>
Mesh unit_square_sheet(int n)
{
  Mesh m;
  using P = typename Mesh::Point;
  std::vector<typename Mesh::Vertex_index> v;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      v.push_back(m.add_vertex(P(double(i) / (n - 1), double(j) / (n - 1), 0)));
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const auto a = v[std::size_t(i + n * j)], b = v[std::size_t(i + 1 + n * j)], c = v[std::size_t(i + 1 + n * (j + 1))],
                 d = v[std::size_t(i + n * (j + 1))];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  return m;
}

/// A sphere of radius r around c: an icosahedron refined by `levels` Loop steps, vertices projected.
template <class K>
CGAL::Surface_mesh<typename K::Point_3> icosphere(int levels, double r = 1,
                                                   typename K::Point_3 c = typename K::Point_3(0, 0, 0))
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  Mesh m;
  CGAL::make_icosahedron(m, typename K::Point_3(0, 0, 0), 1.0);
  if(levels > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  for(auto v : m.vertices()) {
    const auto d = m.point(v) - CGAL::ORIGIN;
    const double l = std::sqrt(CGAL::to_double(d.squared_length()));
    m.point(v) = c + (r / l) * d;
  }
  return m;
}

/// Points on a sphere of radius r around c, `n` of them on a Fibonacci spiral (near-uniform).
template <class K>
std::vector<typename K::Point_3> fibonacci_sphere(std::size_t n, double r = 1,
                                                  typename K::Point_3 c = typename K::Point_3(0, 0, 0))
{
  return ds_example::fibonacci_sphere(n, r, c);
}

/// A flat disc of radius R in the plane z = 0: a centre vertex and `rings` rings of `m` vertices each,
/// counterclockwise seen from +z (its normal is +z). The outer ring lies on the circle of radius R.
template <class K>
CGAL::Surface_mesh<typename K::Point_3> polar_disc(std::size_t rings, std::size_t m, double R)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using P = typename K::Point_3;
  Mesh mesh;
  std::vector<std::vector<typename Mesh::Vertex_index>> ring(rings + 1);
  ring[0].push_back(mesh.add_vertex(P(0, 0, 0)));
  for(std::size_t i = 1; i <= rings; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      const double a = 2 * CGAL_PI * double(j) / double(m), rad = R * double(i) / double(rings);
      ring[i].push_back(mesh.add_vertex(P(rad * std::cos(a), rad * std::sin(a), 0)));
    }
  for(std::size_t j = 0; j < m; ++j)
    mesh.add_face(ring[0][0], ring[1][j], ring[1][(j + 1) % m]);
  for(std::size_t i = 1; i < rings; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      const std::size_t jn = (j + 1) % m;
      mesh.add_face(ring[i][j], ring[i + 1][j], ring[i + 1][jn]);
      mesh.add_face(ring[i][j], ring[i + 1][jn], ring[i][jn]);
    }
  return mesh;
}

/// The upper half (z >= 0) of an icosphere-like mesh: a latitude-longitude hemisphere of radius r
/// with `m` vertices per latitude ring and `rings` rings from the rim (z = 0) to the pole.
template <class K>
CGAL::Surface_mesh<typename K::Point_3> hemisphere(std::size_t rings, std::size_t m, double r)
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  using P = typename K::Point_3;
  Mesh mesh;
  std::vector<std::vector<typename Mesh::Vertex_index>> ring(rings);
  for(std::size_t i = 0; i < rings; ++i) {
    const double phi = 0.5 * CGAL_PI * double(i) / double(rings); // latitude, 0 at the rim
    for(std::size_t j = 0; j < m; ++j) {
      const double a = 2 * CGAL_PI * (double(j) + 0.5 * double(i % 2)) / double(m);
      ring[i].push_back(mesh.add_vertex(P(r * std::cos(phi) * std::cos(a), r * std::cos(phi) * std::sin(a), r * std::sin(phi))));
    }
  }
  const auto pole = mesh.add_vertex(P(0, 0, r));
  for(std::size_t i = 0; i + 1 < rings; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      const std::size_t jn = (j + 1) % m;
      if(i % 2 == 0) {
        mesh.add_face(ring[i][j], ring[i][jn], ring[i + 1][j]);
        mesh.add_face(ring[i + 1][j], ring[i][jn], ring[i + 1][jn]);
      } else {
        mesh.add_face(ring[i][j], ring[i][jn], ring[i + 1][jn]);
        mesh.add_face(ring[i][j], ring[i + 1][jn], ring[i + 1][j]);
      }
    }
  for(std::size_t j = 0; j < m; ++j)
    mesh.add_face(ring[rings - 1][j], ring[rings - 1][(j + 1) % m], pole);
  return mesh;
}

// Checks that two topology summaries (DS::Mesh_topology, DS::Soup_topology) have the same counts.
template <class TopologyA, class TopologyB>
void check_same_counts(const TopologyA& a, const TopologyB& b)
{
  CHECK(a.vertices == b.vertices);
  CHECK(a.edges == b.edges);
  CHECK(a.faces == b.faces);
  CHECK(a.components == b.components);
  CHECK(a.boundary_loops == b.boundary_loops);
  CHECK(a.euler_characteristic == b.euler_characteristic);
}

} // namespace ds_test

#endif
