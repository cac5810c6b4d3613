// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_NONMANIFOLD_JUNCTIONS_H
#define CGAL_DEFORMABLE_SURFACE_NONMANIFOLD_JUNCTIONS_H

/// \file nonmanifold_junctions.h
/// Non-manifold surfaces kept as manifold sheets plus a junction record: the curves along which
/// sheets meet, welding into a polygon soup, and the topology of such a soup.

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  A junction curve of a non-manifold surface that is stored as manifold sheets (a halfedge
  structure such as `CGAL::Surface_mesh` holds manifold meshes only). `sheet[i]` and `model[i]`
  are two coincident vertices: `sheet` runs along a boundary of one sheet, `model` along a path of
  edges of the surface the sheet meets (inside it: the sheet is attached there). Welded, each pair
  `(sheet[i], sheet[i+1])`, `(model[i], model[i+1])` becomes one non-manifold edge with three or
  more faces.
*/
template <class VertexDescriptor>
struct Junction_curve
{
  std::vector<VertexDescriptor> sheet;  ///< the vertices of the attached sheet, in order along its boundary
  std::vector<VertexDescriptor> model;  ///< the coincident vertices of the surface it meets, same order
  bool closed = false;                  ///< whether the curve is a loop (the last pair joins the first)
};

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  The topology of a polygon soup, manifold or not: its edges are the sides of its polygons, shared
  by index.
*/
struct Soup_topology
{
  std::size_t vertices = 0;           ///< points used by a polygon
  std::size_t edges = 0;              ///< distinct edges
  std::size_t faces = 0;              ///< polygons
  std::size_t components = 0;         ///< connected components (polygons joined through shared edges)
  std::size_t boundary_edges = 0;     ///< edges of one polygon
  std::size_t boundary_loops = 0;     ///< connected sets of boundary edges (two loops through one vertex count once)
  std::size_t nonmanifold_edges = 0;  ///< edges of three polygons or more
  long euler_characteristic = 0;      ///< `V - E + F`
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  Computes the `Soup_topology` of the polygons `polygons` (ranges of point indices) in
  `O(n log n)`. A polygon with a repeated or missing index is not a valid face.

  \tparam PolygonRange a range of ranges of `std::size_t`.
  \throws std::invalid_argument when a polygon has fewer than 3 distinct indices.
*/
template <class PolygonRange>
Soup_topology polygon_soup_topology(const PolygonRange& polygons)
{
  Soup_topology t;
  std::vector<std::pair<std::size_t, std::size_t> > sides; // (edge key, polygon)
  std::vector<std::pair<std::size_t, std::size_t> > edge_ends;
  std::vector<std::size_t> used;
  for(const auto& polygon : polygons) {
    std::vector<std::size_t> ids(polygon.begin(), polygon.end());
    std::vector<std::size_t> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    if(ids.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw std::invalid_argument("polygon_soup_topology(): polygon " + std::to_string(t.faces) +
                                  " has fewer than 3 distinct vertices");
    for(std::size_t i = 0; i < ids.size(); ++i) {
      const std::size_t a = ids[i], b = ids[(i + 1) % ids.size()];
      edge_ends.emplace_back((std::min)(a, b), (std::max)(a, b));
      sides.emplace_back(edge_ends.size() - 1, t.faces);
      used.push_back(a);
    }
    ++t.faces;
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  t.vertices = used.size();
  // the sides grouped by edge
  std::vector<std::size_t> order(edge_ends.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return edge_ends[i] < edge_ends[j]; });
  internal::Union_find faces_joined(t.faces);
  std::unordered_map<std::size_t, std::size_t> dense; // point index -> index among the used ones
  for(std::size_t i = 0; i < used.size(); ++i)
    dense.emplace(used[i], i);
  internal::Union_find borders(used.size());
  std::vector<bool> on_border(used.size(), false);
  for(std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while(j < order.size() && edge_ends[order[j]] == edge_ends[order[i]]) {
      faces_joined.unite(sides[order[j]].second, sides[order[i]].second);
      ++j;
    }
    ++t.edges;
    if(j - i == 1) {
      ++t.boundary_edges;
      const std::size_t a = dense[edge_ends[order[i]].first], b = dense[edge_ends[order[i]].second];
      borders.unite(a, b);
      on_border[a] = on_border[b] = true;
    } else if(j - i > 2)
      ++t.nonmanifold_edges;
    i = j;
  }
  for(std::size_t f = 0; f < t.faces; ++f)
    t.components += faces_joined.find(f) == f ? 1 : 0;
  for(std::size_t v = 0; v < used.size(); ++v)
    t.boundary_loops += on_border[v] && borders.find(v) == v ? 1 : 0;
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  return t;
}

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  Welds the sheets of `tm` along the junction curves `junctions` into a triangle soup: one point
  per vertex of `tm`, except that the coincident vertices of a junction (and every vertex
  coincident with those, transitively: three sheets can meet along one curve) share one point,
  at the mean of their positions. Isolated vertices are left out, and so are junction pairs with a
  vertex that is isolated or no longer in `tm`. `points` and `polygons` are replaced.

  \tparam FaceGraph a model of `FaceGraph` whose vertex point map gives the positions.
  \tparam JunctionRange a range of `Junction_curve<boost::graph_traits<FaceGraph>::vertex_descriptor>`.
  \throws std::invalid_argument when a junction curve's two chains differ in length.
*/
template <class FaceGraph, class JunctionRange, class Point>
void weld_junctions(const FaceGraph& tm, const JunctionRange& junctions, std::vector<Point>& points,
                    std::vector<std::vector<std::size_t> >& polygons)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  const auto vpm = get(CGAL::vertex_point, tm);
  std::unordered_map<vertex_descriptor, std::size_t> index;
  std::vector<vertex_descriptor> used;
  for(vertex_descriptor v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<FaceGraph>::null_halfedge()) {
      index.emplace(v, used.size());
      used.push_back(v);
    }
  internal::Union_find same(used.size());
  for(const auto& junction : junctions) {
    if(junction.sheet.size() != junction.model.size())
      throw std::invalid_argument("weld_junctions(): a junction curve has " + std::to_string(junction.sheet.size()) +
                                  " sheet vertices and " + std::to_string(junction.model.size()) + " model vertices");
    for(std::size_t i = 0; i < junction.sheet.size(); ++i) {
      const auto a = index.find(junction.sheet[i]), b = index.find(junction.model[i]);
      if(a != index.end() && b != index.end())
        same.unite(a->second, b->second);
    }
  }
  std::vector<std::size_t> point_of(used.size(), std::size_t(-1));
  std::vector<std::array<double, 4> > sums;
  for(std::size_t i = 0; i < used.size(); ++i) {
    const std::size_t root = same.find(i);
    if(point_of[root] == std::size_t(-1)) {
      point_of[root] = sums.size();
      sums.push_back({0, 0, 0, 0});
    }
    point_of[i] = point_of[root];
    const auto& p = get(vpm, used[i]);
    auto& s = sums[point_of[i]];
    s[0] += CGAL::to_double(p.x());
    s[1] += CGAL::to_double(p.y());
    s[2] += CGAL::to_double(p.z());
    s[3] += 1;
  }
  points.clear();
  for(const auto& s : sums)
    points.emplace_back(s[0] / s[3], s[1] / s[3], s[2] / s[3]);
  polygons.clear();
  for(auto f : faces(tm)) {
    std::vector<std::size_t> polygon;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      polygon.push_back(point_of[index.at(v)]);
    polygons.push_back(std::move(polygon));
  }
}

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  The `Soup_topology` of the sheets of `tm` welded along `junctions` (`weld_junctions()`): the
  topology of the surface that `write_nonmanifold_soup()` writes.
*/
template <class FaceGraph, class JunctionRange>
Soup_topology welded_topology(const FaceGraph& tm, const JunctionRange& junctions)
{
  using Point = typename boost::property_traits<typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::const_type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  weld_junctions(tm, junctions, points, polygons);
  return polygon_soup_topology(polygons);
}

/*!
  \ingroup PkgDeformableSurfaceNonManifold

  Writes the sheets of `tm` welded along `junctions` (`weld_junctions()`) to `filename`, in the
  format its extension names (OFF, PLY, OBJ, STL, VTP...: `CGAL::IO::write_polygon_soup()`), so
  the file holds the true non-manifold surface. Returns whether the file was written.

  \cgalNamedParamsBegin
    \cgalParamNBegin{stream_precision}
      \cgalParamDescription{the number of digits of the coordinates}
      \cgalParamType{int}
      \cgalParamDefault{`17`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class FaceGraph, class JunctionRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool write_nonmanifold_soup(const std::string& filename, const FaceGraph& tm, const JunctionRange& junctions,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using Point = typename boost::property_traits<typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::const_type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  weld_junctions(tm, junctions, points, polygons);
  const int precision = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::stream_precision), 17);
  return CGAL::IO::write_polygon_soup(filename, points, polygons, CGAL::parameters::stream_precision(precision));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
