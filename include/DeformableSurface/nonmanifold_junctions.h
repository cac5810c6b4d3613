// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_NONMANIFOLD_JUNCTIONS_H
#define CGAL_DEFORMABLE_SURFACE_NONMANIFOLD_JUNCTIONS_H

/// \file nonmanifold_junctions.h
/// Non-manifold surfaces kept as manifold sheets plus a junction record: the curves along which
/// sheets meet, welding into a polygon soup, and the topology of such a soup.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/union_find.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_set>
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
  std::vector<std::size_t> ids, sorted; // (reused: one allocation, not two per polygon)
  for(const auto& polygon : polygons) {
    ids.assign(polygon.begin(), polygon.end());
    sorted = ids;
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
  std::vector<std::size_t> dense(used.empty() ? 0 : used.back() + 1); // point index -> index among the used ones
  for(std::size_t i = 0; i < used.size(); ++i)
    dense[used[i]] = i;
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

/// \cond SKIP_IN_MANUAL
namespace internal {

// The vertices of `tm` that have a face (`used`, in the order of vertices(tm)), each one's index
// among them (`index`: 1 + that index, 0 for an isolated vertex) and the classes of coincident
// junction vertices (`same`, over the used indices).
template <class FaceGraph>
struct Weld_classes
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  static constexpr std::size_t none = std::size_t(-1);
  std::vector<vertex_descriptor> used;
  typename boost::property_map<FaceGraph, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type index;
  Union_find same{0};

  template <class JunctionRange>
  Weld_classes(const FaceGraph& tm, const JunctionRange& junctions, const char* where)
    : index(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm))
  {
    // (a junction may name a vertex that is no longer in tm: the ones named are looked for)
    std::unordered_set<vertex_descriptor> named, alive;
    for(const auto& junction : junctions) {
      if(junction.sheet.size() != junction.model.size())
        throw std::invalid_argument(std::string(where) + "(): a junction curve has " + std::to_string(junction.sheet.size()) +
                                    " sheet vertices and " + std::to_string(junction.model.size()) + " model vertices");
      named.insert(junction.sheet.begin(), junction.sheet.end());
      named.insert(junction.model.begin(), junction.model.end());
    }
    for(vertex_descriptor v : vertices(tm))
      if(halfedge(v, tm) != boost::graph_traits<FaceGraph>::null_halfedge()) {
        used.push_back(v);
        put(index, v, used.size());
        if(!named.empty() && named.count(v))
          alive.insert(v);
      }
    same = Union_find(used.size());
    for(const auto& junction : junctions)
      for(std::size_t i = 0; i < junction.sheet.size(); ++i)
        if(alive.count(junction.sheet[i]) && alive.count(junction.model[i]))
          same.unite(of(junction.sheet[i]), of(junction.model[i]));
  }
  // the used index of a vertex that has a face
  std::size_t of(vertex_descriptor v) const { return get(index, v) - 1; }
};

} // namespace internal
/// \endcond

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
  internal::Weld_classes<FaceGraph> classes(tm, junctions, "weld_junctions");
  const std::vector<vertex_descriptor>& used = classes.used;
  internal::Union_find& same = classes.same;
  constexpr std::size_t none = internal::Weld_classes<FaceGraph>::none;
  std::vector<std::size_t> point_of(used.size(), none);
  std::vector<std::array<double, 4> > sums;
  for(std::size_t i = 0; i < used.size(); ++i) {
    const std::size_t root = same.find(i);
    if(point_of[root] == none) {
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
      polygon.push_back(point_of[classes.of(v)]);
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
  // the counts of polygon_soup_topology() on weld_junctions()'s soup, in linear time: only the
  // edges at welded vertices are sorted, to find the ones that the weld merges (a reconstruction
  // counts its surface after every run). The mesh has no two edges between the same vertices.
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<FaceGraph>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<FaceGraph>::face_descriptor;
  internal::Weld_classes<FaceGraph> classes(tm, junctions, "welded_topology");
  const std::size_t n = classes.used.size();
  std::vector<std::size_t> root(n), class_size(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    ++class_size[root[i] = classes.same.find(i)];
  Soup_topology t;
  for(std::size_t i = 0; i < n; ++i)
    t.vertices += root[i] == i ? 1 : 0;
  auto face_index = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  std::vector<std::size_t> corners;
  for(face_descriptor f : faces(tm)) {
    corners.clear();
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      corners.push_back(root[classes.of(v)]);
    std::sort(corners.begin(), corners.end());
    if(corners.size() < 3 || std::adjacent_find(corners.begin(), corners.end()) != corners.end())
      throw std::invalid_argument("welded_topology(): face " + std::to_string(t.faces) +
                                  " has fewer than 3 distinct vertices once welded");
    put(face_index, f, t.faces++);
  }
  internal::Union_find faces_joined(t.faces), borders(n);
  std::vector<bool> on_border(n, false);
  auto border_edge = [&](std::size_t a, std::size_t b) {
    ++t.boundary_edges;
    borders.unite(a, b);
    on_border[a] = on_border[b] = true;
  };
  // (welded end points, face) for each side of an edge with a welded end: the weld may merge it
  // with another edge
  std::vector<std::array<std::size_t, 3> > welded_sides;
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const std::size_t a = root[classes.of(source(h, tm))], b = root[classes.of(target(h, tm))];
    if(class_size[a] > 1 || class_size[b] > 1) {
      for(halfedge_descriptor g : {h, o})
        if(!is_border(g, tm))
          welded_sides.push_back({(std::min)(a, b), (std::max)(a, b), get(face_index, face(g, tm))});
      continue;
    }
    ++t.edges;
    if(is_border(h, tm) || is_border(o, tm))
      border_edge(a, b);
    else
      faces_joined.unite(get(face_index, face(h, tm)), get(face_index, face(o, tm)));
  }
  std::sort(welded_sides.begin(), welded_sides.end());
  for(std::size_t i = 0; i < welded_sides.size();) {
    std::size_t j = i;
    while(j < welded_sides.size() && welded_sides[j][0] == welded_sides[i][0] && welded_sides[j][1] == welded_sides[i][1]) {
      faces_joined.unite(welded_sides[j][2], welded_sides[i][2]);
      ++j;
    }
    ++t.edges;
    if(j - i == 1)
      border_edge(welded_sides[i][0], welded_sides[i][1]);
    else if(j - i > 2)
      ++t.nonmanifold_edges;
    i = j;
  }
  for(std::size_t f = 0; f < t.faces; ++f)
    t.components += faces_joined.find(f) == f ? 1 : 0;
  for(std::size_t v = 0; v < n; ++v)
    t.boundary_loops += on_border[v] && borders.find(v) == v ? 1 : 0;
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  return t;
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
  \throws std::invalid_argument if a vertex has a coordinate that is not finite (nothing is written),
  or as `weld_junctions()`.
*/
template <class FaceGraph, class JunctionRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool write_nonmanifold_soup(const std::string& filename, const FaceGraph& tm, const JunctionRange& junctions,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using Point = typename boost::property_traits<typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::const_type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  weld_junctions(tm, junctions, points, polygons);
  for(const Point& p : points)
    if(!internal::is_finite_point_3(p))
      throw std::invalid_argument("write_nonmanifold_soup(): a vertex has a coordinate that is not finite");
  const int precision = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::stream_precision), 17);
  return CGAL::IO::write_polygon_soup(filename, points, polygons, CGAL::parameters::stream_precision(precision));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
