// Generated point clouds with known surfaces, shared by the examples, the benchmarks and the tests.
#ifndef DS_EXAMPLE_CLOUDS_H
#define DS_EXAMPLE_CLOUDS_H

#include "example_support.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ds_example {

namespace detail {

// Whether an ASCII OFF file's counts fit in the file: CGAL 5.5's OFF reader allocates the counts
// of vertices and faces, and each face's size, before it reads them (a corrupt count of 10^12
// asks for terabytes, a negative face size is converted to a huge one). The reader works line by
// line (a vertex or a face per line), and so does this scan; a binary OFF is left to the reader.
inline bool plausible_off(const std::string& bytes)
{
  std::istringstream in(bytes);
  std::vector<std::string> lines;
  for(std::string line; std::getline(in, line);) {
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos)
      line.erase(hash);
    if(line.find_first_not_of(" \t\r") != std::string::npos)
      lines.push_back(line);
  }
  if(lines.empty())
    return false;
  std::istringstream header(lines[0]);
  std::string keyword;
  header >> keyword;
  if(keyword.find("OFF") == std::string::npos)
    return true; // not an OFF header: the reader decides
  std::string word;
  std::size_t first = 1;
  std::vector<double> counts;
  for(double x; header >> word;) {
    if(word == "BINARY")
      return true;
    std::istringstream number(word);
    if(number >> x)
      counts.push_back(x);
  }
  if(counts.empty() && lines.size() > 1) {
    std::istringstream next(lines[1]);
    for(double x; next >> x;)
      counts.push_back(x);
    first = 2;
  }
  const double size = double(bytes.size());
  // a vertex takes a few bytes at least, a face of k corners 2 k
  if(counts.size() < 2 || !(counts[0] >= 0 && counts[0] <= size / 2) || !(counts[1] >= 0 && counts[1] <= size / 2))
    return false;
  const std::size_t nv = std::size_t(counts[0]), nf = std::size_t(counts[1]);
  for(std::size_t f = 0; f < nf && first + nv + f < lines.size(); ++f) {
    std::istringstream face(lines[first + nv + f]);
    double k = 0;
    if(face >> k && !(k >= 0 && k <= size / 2))
      return false;
  }
  return true;
}

// false for an OFF file that plausible_off() rejects, or a file that cannot be opened
inline bool readable(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    return false;
  if(extension(path) != "off")
    return true;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return plausible_off(bytes);
}

} // namespace detail

// Reads a polygon mesh (any format of CGAL::IO::read_polygon_mesh) into `mesh`, false when it
// cannot. Unlike CGAL's reader alone, an OFF file whose counts do not fit in it is rejected before
// anything is allocated, and the reader's std::length_error or std::bad_alloc on a corrupt file is
// a failure to read, not an exception.
template <class Mesh>
bool read_mesh(const std::string& path, Mesh& mesh)
{
  if(!detail::readable(path))
    return false;
  try {
    return CGAL::IO::read_polygon_mesh(path, mesh);
  } catch(const std::length_error&) {
  } catch(const std::bad_alloc&) {
  }
  CGAL::clear(mesh);
  return false;
}

// Reads a polygon soup (CGAL::IO::read_polygon_soup) with the checks of read_mesh().
template <class PointRange, class PolygonRange>
bool read_soup(const std::string& path, PointRange& points, PolygonRange& polygons)
{
  if(!detail::readable(path))
    return false;
  try {
    return CGAL::IO::read_polygon_soup(path, points, polygons);
  } catch(const std::length_error&) {
  } catch(const std::bad_alloc&) {
  }
  points.clear();
  polygons.clear();
  return false;
}

// n points spread evenly on the sphere of radius r centred at c (a Fibonacci spiral)
template <class Point>
std::vector<Point> fibonacci_sphere(std::size_t n, double r = 1, const Point& c = Point(0, 0, 0))
{
  std::vector<Point> pts;
  pts.reserve(n);
  const double golden = CGAL_PI * (3 - std::sqrt(5.0));
  for(std::size_t i = 0; i < n; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(n);
    const double s = std::sqrt(1 - z * z);
    const double t = golden * double(i);
    pts.emplace_back(c.x() + r * s * std::cos(t), c.y() + r * s * std::sin(t), c.z() + r * z);
  }
  return pts;
}

// "Saturn": the unit sphere (`sphere_points` points) and a flat ring in the plane z = 0 from
// radius 1 to `outer`, sampled at random with the same density: a non-manifold surface whose
// junction is the equator
template <class Point>
std::vector<Point> saturn_cloud(std::size_t sphere_points = 8000, double outer = 1.8, unsigned seed = 13)
{
  std::vector<Point> pts = fibonacci_sphere<Point>(sphere_points);
  const std::size_t ring_points = std::size_t(double(sphere_points) * (outer * outer - 1) / 4 + 0.5);
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-outer, outer);
  for(std::size_t n = 0; n < ring_points;) {
    const double x = u(g), y = u(g), r2 = x * x + y * y;
    if(r2 < 1 || r2 > outer * outer)
      continue;
    pts.emplace_back(x, y, 0);
    ++n;
  }
  return pts;
}

// an open wavy square sheet z = 0.1 sin(2x) cos(2y) over [-1, 1]^2 with a round hole of radius
// `hole` at its centre, `n` points at random: a surface with two boundary loops
template <class Point>
std::vector<Point> sheet_with_hole_cloud(std::size_t n = 6000, double hole = 0.3, unsigned seed = 11)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point> pts;
  while(pts.size() < n) {
    const double x = u(g), y = u(g);
    if(x * x + y * y >= hole * hole)
      pts.emplace_back(x, y, 0.1 * std::sin(2 * x) * std::cos(2 * y));
  }
  return pts;
}

// the unit sphere (`sphere_points` points) and a flat strip 4 x 1 in the plane z = 1 that touches
// it at its top, sampled at random with the same density: two surfaces, no junction
template <class Point>
std::vector<Point> sphere_and_tangent_strip_cloud(std::size_t sphere_points = 8000, unsigned seed = 13)
{
  std::vector<Point> pts = fibonacci_sphere<Point>(sphere_points);
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> x(-2, 2), y(-0.5, 0.5);
  const std::size_t strip_points = std::size_t(double(sphere_points) * 4 / (4 * CGAL_PI) + 0.5);
  for(std::size_t n = 0; n < strip_points; ++n)
    pts.emplace_back(x(g), y(g), 1.0);
  return pts;
}

// the points of a point file (.xyz, .ply, ...), or the vertices of an .off mesh file
template <class Point>
std::vector<Point> read_point_cloud(const std::string& input)
{
  if(!std::ifstream(input))
    throw std::runtime_error("cannot open '" + input + "'");
  std::vector<Point> points;
  if(extension(input) == "off") {
    CGAL::Surface_mesh<Point> m;
    if(read_mesh(input, m))
      points.assign(m.points().begin(), m.points().end());
  } else {
    CGAL::IO::read_points(input, std::back_inserter(points));
  }
  if(points.empty())
    throw std::runtime_error("cannot read points from '" + input + "'");
  return points;
}

// n points on the faces of `mesh` (polygons split into fans), each triangle chosen with a
// probability proportional to its area (a seeded generator: the same points on every run)
template <class Point>
std::vector<Point> sample_mesh_faces(const CGAL::Surface_mesh<Point>& mesh, std::size_t n)
{
  std::vector<std::array<Point, 3> > triangles;
  std::vector<double> cumulated;
  double total = 0;
  for(auto f : faces(mesh)) {
    std::vector<Point> p;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      p.push_back(mesh.point(v));
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      triangles.push_back({{p[0], p[k], p[k + 1]}});
      total += std::sqrt(CGAL::to_double(CGAL::squared_area(p[0], p[k], p[k + 1])));
      cumulated.push_back(total);
    }
  }
  if(!(total > 0))
    throw std::invalid_argument("the mesh has no face of positive area to sample");
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> out;
  out.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t t = std::size_t(std::lower_bound(cumulated.begin(), cumulated.end(), u(rng) * total) - cumulated.begin());
    const auto& tri = triangles[(std::min)(t, triangles.size() - 1)];
    double s = u(rng), r = u(rng);
    if(s + r > 1) {
      s = 1 - s;
      r = 1 - r;
    }
    out.push_back(tri[0] + s * (tri[1] - tri[0]) + r * (tri[2] - tri[0]));
  }
  return out;
}

// n points sampled on the faces of a mesh file (.off, .ply, .obj, .stl with faces), or the points of
// a point file (every k-th when there are more than n)
template <class Point>
std::vector<Point> read_or_sample_points(const std::string& input, std::size_t n)
{
  if(!std::ifstream(input))
    throw std::runtime_error("cannot open '" + input + "'");
  const std::string ext = extension(input);
  if(ext == "off" || ext == "ply" || ext == "obj" || ext == "stl") {
    CGAL::Surface_mesh<Point> m;
    if(read_mesh(input, m) && num_faces(m) > 0)
      return sample_mesh_faces(m, n);
    if(ext == "off")
      throw std::runtime_error("cannot read a mesh from '" + input + "'");
  }
  std::vector<Point> points;
  CGAL::IO::read_points(input, std::back_inserter(points));
  if(points.empty())
    throw std::runtime_error("cannot read points from '" + input + "'");
  if(points.size() > n) {
    std::vector<Point> kept;
    for(std::size_t i = 0; i < n; ++i)
      kept.push_back(points[i * points.size() / n]);
    points.swap(kept);
  }
  return points;
}

} // namespace ds_example

#endif
