// Copyright (c) 2026 DeformableSurface contributors.
// Private helpers: the refinement hosts of the subdivision toolkit. They run the same sequence of
// Euler operations as CGAL's PTQ and PQQ hosts (so that a mask gives the same mesh through either),
// and in addition carry the sharp-edge tags over to the child edges and report every edge split.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_SUBDIVISION_HOSTS_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_SUBDIVISION_HOSTS_H

#include <CGAL/Subdivision_method_3/internal/Euler_extensions.h>
#include <CGAL/Subdivision_method_3/internal/subdivision_hosts_impl_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

/// The edge-tag map of a run without tags.
struct No_edge_tags {};
/// The vertex-tag map of a run without tags.
struct No_vertex_tags {};

template <class Tags, class Key>
bool tag_of(const Tags& tags, const Key& k)
{
  if constexpr(std::is_same<Tags, No_edge_tags>::value || std::is_same<Tags, No_vertex_tags>::value) {
    (void)tags, (void)k;
    return false;
  } else {
    return static_cast<bool>(get(tags, k));
  }
}

template <class Tags, class Key>
void set_tag(Tags& tags, const Key& k, bool value)
{
  if constexpr(!std::is_same<Tags, No_edge_tags>::value && !std::is_same<Tags, No_vertex_tags>::value)
    put(tags, k, value);
  else
    (void)tags, (void)k, (void)value;
}

template <class Point>
Point midpoint_of(const Point& a, const Point& b)
{
  return Point((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
}

/// Told of every edge split: `new_vertex` was inserted on the edge `(a, b)`.
struct No_split_observer
{
  template <class V>
  void operator()(V /*new_vertex*/, V /*a*/, V /*b*/) const {}
};

// Computes the edge points and the vertex points of one refinement step, in CGAL's order.
template <class Mesh, class Mask, class Point>
void compute_stencils(Mesh& m, Mask& mask,
                      const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& verts,
                      const std::vector<typename boost::graph_traits<Mesh>::edge_descriptor>& edges_,
                      std::vector<Point>& vertex_points, std::vector<Point>& edge_points)
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  auto slot = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m);
  for(std::size_t i = 0; i < verts.size(); ++i)
    put(slot, verts[i], i);
  std::vector<char> on_border(verts.size(), 0);
  vertex_points.resize(verts.size());
  edge_points.resize(edges_.size());
  for(std::size_t i = 0; i < edges_.size(); ++i) {
    const auto e = edges_[i];
    if(!is_border(e, m)) {
      mask.edge_node(halfedge(e, m), edge_points[i]);
    } else {
      auto h = halfedge(e, m);
      if(is_border(h, m))
        h = opposite(h, m);
      const std::size_t v = get(slot, target(h, m));
      on_border[v] = 1;
      mask.border_node(h, edge_points[i], vertex_points[v]);
    }
  }
  for(std::size_t i = 0; i < verts.size(); ++i)
    if(!on_border[i])
      mask.vertex_node(static_cast<vertex_descriptor>(verts[i]), vertex_points[i]);
}

// Splits the edge `e` at a new vertex placed at `p`; both halves keep the edge's tag, the observer
// is told. Returns the halfedge that points to the new vertex: it lies in the face of
// `opposite(halfedge(e))`, and its `next` is the other half of the edge.
template <class Mesh, class VPM, class Point, class EdgeTags, class SplitObserver>
typename boost::graph_traits<Mesh>::halfedge_descriptor
split_edge_at(Mesh& m, VPM vpm, typename boost::graph_traits<Mesh>::edge_descriptor e, const Point& p,
              EdgeTags& tags, SplitObserver& observer)
{
  namespace SI = CGAL::Subdivision_method_3::internal;
  const auto h = halfedge(e, m);
  const auto a = source(h, m), b = target(h, m);
  const bool sharp = tag_of(tags, e);
  const auto hv = SI::insert_vertex_return_edge(m, h);
  const auto v = target(hv, m);
  put(vpm, v, p);
  set_tag(tags, edge(hv, m), sharp);
  set_tag(tags, edge(next(hv, m), m), sharp);
  observer(v, a, b);
  return hv;
}

// Splits the edge `e` of a triangle mesh at `p` (as `split_edge_at()`) and triangulates the faces on
// both sides from the new vertex; `on_diagonal(n, f)` is told of each new diagonal halfedge `n`
// inserted in the face `f` (which the diagonal cuts in two: `face(n)` and `face(opposite(n))`).
// Returns the two halves of `e`: the halfedge that points to the new vertex and the one that
// leaves it along the old edge.
template <class Mesh, class VPM, class Point, class EdgeTags, class SplitObserver, class DiagonalObserver>
std::pair<typename boost::graph_traits<Mesh>::halfedge_descriptor, typename boost::graph_traits<Mesh>::halfedge_descriptor>
split_triangle_edge_at(Mesh& m, VPM vpm, typename boost::graph_traits<Mesh>::edge_descriptor e, const Point& p,
                       EdgeTags& tags, SplitObserver& observer, const DiagonalObserver& on_diagonal)
{
  namespace SI = CGAL::Subdivision_method_3::internal;
  const auto hv = split_edge_at(m, vpm, e, p, tags, observer);
  const auto other_half = next(hv, m); // before the diagonals change `next`
  for(auto g : {hv, opposite(other_half, m)}) {
    if(is_border(g, m))
      continue;
    const auto f = face(g, m);
    const auto n = SI::insert_edge(m, g, next(next(g, m), m));
    set_tag(tags, edge(n, m), false);
    on_diagonal(n, f);
  }
  return {hv, other_half};
}

// Splits every edge of `edges_` at `edge_points[i]`.
template <class Mesh, class VPM, class Point, class EdgeTags, class SplitObserver>
void split_all_edges(Mesh& m, VPM vpm, const std::vector<typename boost::graph_traits<Mesh>::edge_descriptor>& edges_,
                     const std::vector<Point>& edge_points, EdgeTags& tags, SplitObserver& observer)
{
  for(std::size_t i = 0; i < edges_.size(); ++i)
    split_edge_at(m, vpm, edges_[i], edge_points[i], tags, observer);
}

// The elements of the mesh before a refinement step, in CGAL's iteration order.
template <class Mesh>
struct Step_elements
{
  using GT = boost::graph_traits<Mesh>;
  explicit Step_elements(const Mesh& m)
    : vertices_(vertices(m).first, vertices(m).second), faces_(faces(m).first, faces(m).second),
      edges_(edges(m).first, edges(m).second)
  {}
  std::vector<typename GT::vertex_descriptor> vertices_;
  std::vector<typename GT::face_descriptor> faces_;
  std::vector<typename GT::edge_descriptor> edges_;
};

/// One step of primal triangle quadrisection with `mask`, as CGAL's `PTQ`, carrying the tags.
template <class Mesh, class VPM, class Mask, class EdgeTags, class SplitObserver>
void ptq_1step(Mesh& m, VPM vpm, Mask& mask, EdgeTags& tags, SplitObserver& observer)
{
  namespace SI = CGAL::Subdivision_method_3::internal;
  using Point = typename boost::property_traits<VPM>::value_type;
  const Step_elements<Mesh> before(m);
  const auto& verts = before.vertices_;
  const auto& es = before.edges_;
  const auto& fs = before.faces_;
  SI::call_reserve(m, verts.size() + es.size(), 2 * 2 * es.size(), 4 * es.size() / 2);

  std::vector<Point> vertex_points, edge_points;
  compute_stencils(m, mask, verts, es, vertex_points, edge_points);
  split_all_edges(m, vpm, es, edge_points, tags, observer);
  for(const auto f : fs) {
    auto h = halfedge(f, m);
    // the face is a hexagon: corner, new vertex, corner, ... starting at halfedge(f)
    const auto e1 = next(h, m);
    const auto e2 = next(next(e1, m), m);
    const auto e3 = next(next(e2, m), m);
    const auto n2 = SI::insert_edge(m, e1, e2);
    const auto n3 = SI::insert_edge(m, n2, e3);
    const auto n1 = SI::insert_edge(m, n3, e1);
    set_tag(tags, edge(n1, m), false);
    set_tag(tags, edge(n2, m), false);
    set_tag(tags, edge(n3, m), false);
  }
  for(std::size_t i = 0; i < verts.size(); ++i)
    put(vpm, verts[i], vertex_points[i]);
}

/// One step of primal quadrilateral quadrisection with `mask`, as CGAL's `PQQ`, carrying the tags.
template <class Mesh, class VPM, class Mask, class EdgeTags, class SplitObserver>
void pqq_1step(Mesh& m, VPM vpm, Mask& mask, EdgeTags& tags, SplitObserver& observer)
{
  namespace SI = CGAL::Subdivision_method_3::internal;
  using Point = typename boost::property_traits<VPM>::value_type;
  const Step_elements<Mesh> before(m);
  const auto& verts = before.vertices_;
  const auto& es = before.edges_;
  const auto& fs = before.faces_;
  SI::call_reserve(m, verts.size() + es.size() + fs.size(), 4 * 2 * es.size(), 4 * es.size() / 2);

  std::vector<Point> face_points(fs.size());
  for(std::size_t i = 0; i < fs.size(); ++i)
    mask.face_node(fs[i], face_points[i]);
  std::vector<Point> vertex_points, edge_points;
  compute_stencils(m, mask, verts, es, vertex_points, edge_points);
  split_all_edges(m, vpm, es, edge_points, tags, observer);
  for(std::size_t i = 0; i < fs.size(); ++i) {
    // the face alternates corner and new vertex: join two new vertices, split that edge at the face
    // point, then join the other new vertices to it (CGAL's circulation, step for step)
    const auto h0 = halfedge(fs[i], m);
    auto c = next(h0, m);
    const auto e1 = c;
    c = next(next(c, m), m);
    const auto e2 = c;
    c = next(c, m);
    const auto newe = SI::insert_edge(m, e1, e2);
    set_tag(tags, edge(newe, m), false);
    auto newv = SI::insert_vertex_return_edge(m, newe);
    set_tag(tags, edge(newv, m), false);
    set_tag(tags, edge(next(newv, m), m), false);
    newv = prev(opposite(newv, m), m);
    put(vpm, target(newv, m), face_points[i]);
    while(c != h0) {
      c = next(c, m);
      const auto e = c;
      c = next(c, m);
      set_tag(tags, edge(SI::insert_edge(m, e, newv), m), false);
    }
  }
  for(std::size_t i = 0; i < verts.size(); ++i)
    put(vpm, verts[i], vertex_points[i]);
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
