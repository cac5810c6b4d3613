// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_MESH_RELAXATION_H
#define CGAL_DEFORMABLE_SURFACE_MESH_RELAXATION_H

/// \file mesh_relaxation.h
/// Relaxation of a region of a triangle mesh: edge split, edge collapse, valence-driven edge flips
/// and tangential smoothing, the mesh optimisation that the deforming models run after each step.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/subdivision_hosts.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceRelaxation
  What `relax_mesh_region()` did.
*/
struct Relaxation_report
{
  std::size_t splits = 0;    ///< edges split at their midpoint
  std::size_t collapses = 0; ///< edges collapsed
  std::size_t flips = 0;     ///< edges flipped
  std::size_t smoothed = 0;  ///< vertex moves of the tangential smoothing
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Vector>
double length_of(const Vector& v)
{
  return std::sqrt(CGAL::to_double(v.squared_length()));
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceRelaxation

  Relaxes the faces of `face_range` (a region of the triangle mesh `tm`, which grows with the faces
  the operations create), as in the 2.5D active contour's relaxation step (after Kobbelt et al.):

  1. every edge of the region longer than `maximum_edge_length` is split at its midpoint (the
     halves are split again until short enough), with the faces on both sides;
  2. every edge shorter than `minimum_edge_length` is collapsed when the link condition holds,
     no face folds over, no new edge gets longer than `maximum_length_after_collapse`, and at most
     one of its vertices is constrained or on the border (the surviving vertex takes that one's
     position, else the midpoint; the edge is left when the vertex that
     `CGAL::Euler::collapse_edge()` would remove is constrained); the edges that a collapse made
     longer than `maximum_edge_length` are then split as in 1 (their halves are longer than
     `minimum_edge_length`: a collapse and a split never undo each other);
  3. every interior edge is flipped when that lowers `sum (valence - target)^2` over its four
     vertices (target 6 inside, 4 on the border) and folds no face (up to three rounds over the
     region's edges, in the order of the edges);
  4. `number_of_relaxation_steps` rounds of tangential smoothing move every free vertex of the
     region towards the centroid of its neighbours, within its tangent plane (the normal component
     of the move is removed, so the shape is kept).

  Constrained vertices never move and are never removed; constrained edges are never collapsed or
  flipped (they may be split: both halves stay constrained), and the smoothing leaves their
  vertices where they are. Faces outside the region are not
  changed, except the ones across a split edge of the region's border, which are split in two.

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces.
  \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::%face_descriptor`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{maximum_edge_length}
      \cgalParamDescription{edges longer than this are split}
      \cgalParamType{`double`}
      \cgalParamDefault{no split}
    \cgalParamNEnd
    \cgalParamNBegin{minimum_edge_length}
      \cgalParamDescription{edges shorter than this are collapsed}
      \cgalParamType{`double`}
      \cgalParamDefault{no collapse}
      \cgalParamExtra{must be below half of `maximum_edge_length`, so that a collapse cannot undo a split}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_length_after_collapse}
      \cgalParamDescription{the longest edge that a collapse may make; the edges longer than
        `maximum_edge_length` that collapses made are split after the collapses (a value above
        `maximum_edge_length` lets a short edge among edges near the maximum go, as on a
        marching-cubes surface)}
      \cgalParamType{`double`}
      \cgalParamDefault{`maximum_edge_length`}
      \cgalParamExtra{must not be below `maximum_edge_length`}
    \cgalParamNEnd
    \cgalParamNBegin{do_flip}
      \cgalParamDescription{whether to flip edges for valence}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_relaxation_steps}
      \cgalParamDescription{rounds of tangential smoothing}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{vertices that must not move nor be removed}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{edges that must not be collapsed nor flipped}
      \cgalParamType{a model of `ReadWritePropertyMap` from edges to `bool`}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{edge_split_visitor}
      \cgalParamDescription{called as `visitor(new_vertex, a, b)` for every edge `(a, b)` split}
      \cgalParamType{a callable}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if a face of the region, or next to it, is not a triangle, a vertex of the
  region has a coordinate that is not finite, a length is not positive, or
  `minimum_edge_length` is not below half of `maximum_edge_length` (the mesh is unchanged).
*/
template <class TriangleMesh, class FaceRange, class NamedParameters = parameters::Default_named_parameters>
Relaxation_report relax_mesh_region(TriangleMesh& tm, const FaceRange& face_range,
                                    const NamedParameters& np = parameters::default_values())
{
  namespace SI = CGAL::Subdivision_method_3::internal;
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  constexpr const char* where = "relax_mesh_region";

  const double inf = std::numeric_limits<double>::infinity();
  const double max_len = choose_parameter(get_parameter(np, internal_np::maximum_edge_length), inf);
  const double min_len = choose_parameter(get_parameter(np, internal_np::minimum_edge_length), 0.0);
  const double collapse_len = choose_parameter(get_parameter(np, internal_np::maximum_length_after_collapse), max_len);
  const bool do_flip = choose_parameter(get_parameter(np, CGAL::internal_np::do_flip), true);
  const unsigned smoothing = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 0u);
  if(!(max_len > 0))
    internal::throw_invalid_argument(where, "parameter 'maximum_edge_length' must be positive");
  internal::check_non_negative(min_len, where, "minimum_edge_length");
  if(!(min_len < 0.5 * max_len))
    internal::throw_invalid_argument(where, "parameter 'minimum_edge_length' must be below half of 'maximum_edge_length'");
  if(!(collapse_len >= max_len))
    internal::throw_invalid_argument(where, "parameter 'maximum_length_after_collapse' must not be below 'maximum_edge_length'");
  // the region and the faces next to it must be triangles (checking the whole mesh would cost
  // more than relaxing a small region of a large one)
  auto is_triangle = [&](halfedge_descriptor g) { return next(next(next(g, tm), tm), tm) == g; };
  for(face_descriptor f : face_range)
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(!is_triangle(g) || (!is_border(opposite(g, tm), tm) && !is_triangle(opposite(g, tm))))
        internal::throw_invalid_argument(where, "the mesh is not a triangle mesh (in the region or next to it)");

  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
  for(face_descriptor f : face_range)
    for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(!internal::is_finite_point_3(get(vpm, target(g, tm))))
        internal::throw_invalid_argument(where, "a vertex of the region has a coordinate that is not finite");
  const auto fixed = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained), internal::No_vertex_tags());
  auto locked = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained), internal::No_edge_tags());
  auto observer = choose_parameter(get_parameter(np, internal_np::edge_split_visitor), internal::No_split_observer());
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;

  Relaxation_report report;
  // the region is tracked as a list of faces (plus a mark), so that the work is proportional to
  // the region, not to the mesh: a growing front relaxes a thin band of a large mesh at each step
  // (dynamic maps start at `false`)
  auto in_region = get(CGAL::dynamic_face_property_t<bool>(), tm);
  auto gone = get(CGAL::dynamic_face_property_t<bool>(), tm);
  std::vector<face_descriptor> region_faces(std::begin(face_range), std::end(face_range));
  std::sort(region_faces.begin(), region_faces.end());
  region_faces.erase(std::unique(region_faces.begin(), region_faces.end()), region_faces.end());
  for(face_descriptor f : region_faces)
    put(in_region, f, true);
  auto region_edges = [&]() {
    std::vector<edge_descriptor> es;
    es.reserve(3 * region_faces.size());
    for(face_descriptor f : region_faces)
      if(!get(gone, f))
        for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, tm), tm))
          es.push_back(edge(g, tm));
    std::sort(es.begin(), es.end());
    es.erase(std::unique(es.begin(), es.end()), es.end());
    return es;
  };
  auto is_fixed = [&](vertex_descriptor v) { return internal::tag_of(fixed, v); };
  auto len = [&](halfedge_descriptor h) { return internal::length_of(Vector(get(vpm, source(h, tm)), get(vpm, target(h, tm)))); };
  auto face_normal = [&](const Point& a, const Point& b, const Point& c) { return CGAL::cross_product(b - a, c - a); };

  // 1. splits, longest edge first: a new edge (a median) is never longer than the longest edge of
  // its face, so the longest length only decreases and the splits end (splitting in any order can
  // chase a diagonal forever)
  auto split_long_edges = [&](const std::vector<edge_descriptor>& initial) {
    using Item = std::pair<double, edge_descriptor>;
    auto shorter = [](const Item& x, const Item& y) { return x.first < y.first; };
    std::priority_queue<Item, std::vector<Item>, decltype(shorter)> queue(shorter);
    auto push = [&](edge_descriptor e) {
      const double l = len(halfedge(e, tm));
      if(l > max_len)
        queue.emplace(l, e);
    };
    for(edge_descriptor e : initial)
      push(e);
    // a bound that only degenerate faces reach (coincident vertices make a median as long as the
    // edge it splits): well-shaped regions need a few splits per edge
    const std::size_t max_splits = 64 * initial.size() + 1024;
    while(!queue.empty() && report.splits < max_splits) {
      const Item item = queue.top();
      queue.pop();
      const edge_descriptor e = item.second;
      const halfedge_descriptor h = halfedge(e, tm);
      if(len(h) != item.first)
        continue; // stale
      const Point mid = internal::midpoint_of(get(vpm, source(h, tm)), get(vpm, target(h, tm)));
      // split, and triangulate the faces on both sides from the new vertex
      const auto halves = internal::split_triangle_edge_at(
        tm, vpm, e, mid, locked, observer, [&](halfedge_descriptor n, face_descriptor old) {
          const bool region = get(in_region, old);
          put(in_region, face(n, tm), region);
          put(in_region, face(opposite(n, tm), tm), region);
          if(region) {
            region_faces.push_back(face(n, tm));
            region_faces.push_back(face(opposite(n, tm), tm));
            push(edge(n, tm));
          }
        });
      const edge_descriptor half1 = edge(halves.first, tm), half2 = edge(halves.second, tm);
      ++report.splits;
      push(half1);
      push(half2);
    }
  };
  if(max_len < inf)
    split_long_edges(region_edges());

  // 2. collapses
  if(min_len > 0) {
    std::vector<edge_descriptor> candidates;
    std::sort(region_faces.begin(), region_faces.end());
    region_faces.erase(std::unique(region_faces.begin(), region_faces.end()), region_faces.end());
    for(edge_descriptor e : region_edges())
      if(len(halfedge(e, tm)) < min_len)
        candidates.push_back(e);
    auto removed = get(CGAL::dynamic_edge_property_t<bool>(), tm);
    // a collapse may make an edge longer than max_len (up to collapse_len): such edges are split
    // after the collapses (their halves are longer than min_len, so that they do not collapse again)
    const bool resplit = collapse_len > max_len && collapse_len < inf;
    std::vector<vertex_descriptor> stretched, removed_vertices; // only when resplit
    for(edge_descriptor e : candidates) {
      if(get(removed, e))
        continue;
      const halfedge_descriptor h = halfedge(e, tm);
      if(len(h) >= min_len || internal::tag_of(locked, e) || !CGAL::Euler::does_satisfy_link_condition(e, tm))
        continue;
      const vertex_descriptor a = source(h, tm), b = target(h, tm);
      // collapse_edge keeps b = target(h): a constrained vertex must not be a
      const bool ka = is_fixed(a) || bool(CGAL::is_border(a, tm)), kb = is_fixed(b) || bool(CGAL::is_border(b, tm));
      if((ka && kb) || is_fixed(a))
        continue;
      const Point target_point = ka ? get(vpm, a) : kb ? get(vpm, b) : internal::midpoint_of(get(vpm, a), get(vpm, b));
      // the faces around a and b that survive: no fold, no long edge
      bool ok = true;
      for(vertex_descriptor moving : {a, b}) {
        for(halfedge_descriptor g : CGAL::halfedges_around_target(halfedge(moving, tm), tm)) {
          if(is_border(g, tm))
            continue;
          const vertex_descriptor p = source(g, tm), q = target(next(g, tm), tm);
          if(p == a || p == b || q == a || q == b)
            continue; // a face of the edge: it disappears
          const Point& pp = get(vpm, p);
          const Point& qq = get(vpm, q);
          const Vector before = face_normal(pp, get(vpm, moving), qq);
          const Vector after = face_normal(pp, target_point, qq);
          if(CGAL::to_double(before * after) <= 0 || internal::length_of(Vector(pp, target_point)) > collapse_len)
            ok = false;
        }
      }
      if(!ok)
        continue;
      // the edges of the two faces of e that disappear with it
      for(halfedge_descriptor g : {h, opposite(h, tm)})
        if(!is_border(g, tm)) {
          put(removed, edge(next(g, tm), tm), true);
          put(removed, edge(prev(g, tm), tm), true);
          put(gone, face(g, tm), true);
        }
      const vertex_descriptor kept = CGAL::Euler::collapse_edge(e, tm);
      put(vpm, kept, target_point);
      ++report.collapses;
      if(resplit) {
        removed_vertices.push_back(a);
        stretched.push_back(kept);
      }
    }
    if(resplit) {
      std::sort(removed_vertices.begin(), removed_vertices.end());
      std::vector<edge_descriptor> long_edges;
      for(vertex_descriptor v : stretched)
        if(!std::binary_search(removed_vertices.begin(), removed_vertices.end(), v))
          for(halfedge_descriptor g : CGAL::halfedges_around_target(halfedge(v, tm), tm))
            if(len(g) > max_len)
              long_edges.push_back(edge(g, tm));
      split_long_edges(long_edges);
    }
  }

  // 3. flips for valence; the valences and the border marks of the vertices met are computed once
  // and kept up to date (a flip changes four valences), since each candidate edge reads eight
  if(do_flip) {
    auto valence = get(CGAL::dynamic_vertex_property_t<int>(), tm); // 0: not known yet, else 1 + valence
    auto border = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
    auto degree_of = [&](vertex_descriptor v) {
      int d = get(valence, v);
      if(d == 0) {
        bool on_border = false;
        for(halfedge_descriptor g : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
          ++d;
          on_border = on_border || is_border(g, tm);
        }
        put(border, v, on_border);
        put(valence, v, ++d);
      }
      return d - 1;
    };
    auto dev = [&](vertex_descriptor v, int delta) {
      const int d = degree_of(v) + delta - (get(border, v) ? 4 : 6);
      return d * d;
    };
    auto add_to_valence = [&](vertex_descriptor v, int delta) { put(valence, v, get(valence, v) + delta); };
    for(int round = 0; round < 3; ++round) {
      std::size_t flipped = 0;
      for(edge_descriptor e : region_edges()) {
        if(is_border(e, tm) || internal::tag_of(locked, e))
          continue;
        const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
        const vertex_descriptor a = source(h, tm), b = target(h, tm);
        const vertex_descriptor c = target(next(h, tm), tm), d = target(next(o, tm), tm);
        if(c == d || degree_of(a) <= 3 || degree_of(b) <= 3)
          continue;
        const int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
        const int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
        if(after >= before)
          continue;
        if(halfedge(c, d, tm).second)
          continue; // the flipped edge exists already
        // no fold: the two new faces (c, d, b) and (d, c, a) keep the orientation of the old ones
        const Point &pa = get(vpm, a), &pb = get(vpm, b), &pc = get(vpm, c), &pd = get(vpm, d);
        const Vector n_old = face_normal(pa, pb, pc) + face_normal(pb, pa, pd);
        const Vector n1 = face_normal(pc, pd, pb), n2 = face_normal(pd, pc, pa);
        if(CGAL::to_double(n1 * n_old) <= 0 || CGAL::to_double(n2 * n_old) <= 0 ||
           CGAL::to_double(n1 * n2) <= 0)
          continue;
        const bool region = get(in_region, face(h, tm)) || get(in_region, face(o, tm));
        CGAL::Euler::flip_edge(h, tm);
        add_to_valence(a, -1);
        add_to_valence(b, -1);
        add_to_valence(c, 1);
        add_to_valence(d, 1);
        put(in_region, face(h, tm), region);
        put(in_region, face(opposite(h, tm), tm), region);
        ++flipped;
      }
      report.flips += flipped;
      if(flipped == 0)
        break;
    }
  }

  // 4. tangential smoothing
  std::vector<vertex_descriptor> region_vertices;
  if(smoothing > 0) {
    for(face_descriptor f : region_faces)
      if(!get(gone, f))
        for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
          region_vertices.push_back(v);
    std::sort(region_vertices.begin(), region_vertices.end());
    region_vertices.erase(std::unique(region_vertices.begin(), region_vertices.end()), region_vertices.end());
  }
  for(unsigned step = 0; step < smoothing; ++step) {
    std::vector<std::pair<vertex_descriptor, Point> > moves;
    for(vertex_descriptor v : region_vertices) {
      if(is_fixed(v) || CGAL::is_border(v, tm) || halfedge(v, tm) == GT::null_halfedge())
        continue;
      bool touches_region = false, touches_locked = false;
      Vector normal = CGAL::NULL_VECTOR;
      Vector sum = CGAL::NULL_VECTOR;
      std::size_t n = 0;
      const Point& p = get(vpm, v);
      for(halfedge_descriptor g : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
        touches_region = touches_region || get(in_region, face(g, tm));
        touches_locked = touches_locked || internal::tag_of(locked, edge(g, tm));
        sum = sum + (get(vpm, source(g, tm)) - p);
        normal = normal + face_normal(get(vpm, source(g, tm)), p, get(vpm, target(next(g, tm), tm)));
        ++n;
      }
      if(!touches_region || touches_locked || n == 0)
        continue;
      Vector move = sum / double(n);
      const double nl2 = CGAL::to_double(normal.squared_length());
      if(nl2 > 0)
        move = move - (CGAL::to_double(move * normal) / nl2) * normal;
      moves.emplace_back(v, p + 0.5 * move);
    }
    for(const auto& m : moves)
      put(vpm, m.first, m.second);
    report.smoothed += moves.size();
  }
  return report;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
