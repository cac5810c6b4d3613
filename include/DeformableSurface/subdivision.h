// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SUBDIVISION_H
#define CGAL_DEFORMABLE_SURFACE_SUBDIVISION_H

/// \file subdivision.h
/// Subdivision masks with sharp features (piecewise-smooth Loop, crease Catmull-Clark), the modified
/// butterfly, and uniform refinement that carries the sharp-edge tags from level to level.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/subdivision_hosts.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/Subdivision_method_3/subdivision_masks_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  The role of a vertex in a subdivision with sharp features (Hoppe et al. 1994), from the number
  of sharp edges around it (border edges count as sharp) and from the corner tags.
*/
enum class Vertex_sharpness
{
  SMOOTH, ///< no sharp edge: the scheme's smooth rule
  DART,   ///< one sharp edge: the smooth rule
  CREASE, ///< two sharp edges: the curve rule along them
  CORNER  ///< three sharp edges or more, or tagged as a corner: fixed
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Per-vertex sharpness and, for creases, the two neighbours along the sharp edges. Built once per
// refinement step; a mesh without tags and without border skips it.
template <class Mesh, class EdgeSharpMap, class VertexCornerMap>
class Sharpness_classifier
{
public:
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  using edge_descriptor = typename boost::graph_traits<Mesh>::edge_descriptor;
  struct Info
  {
    Vertex_sharpness type = Vertex_sharpness::SMOOTH;
    vertex_descriptor n1{}, n2{};
  };

  Sharpness_classifier(const Mesh& m, EdgeSharpMap sharp, VertexCornerMap corners)
    : m_(&m), sharp_(sharp), corners_(corners)
  {
    constexpr bool no_tags =
      std::is_same<EdgeSharpMap, No_edge_tags>::value && std::is_same<VertexCornerMap, No_vertex_tags>::value;
    trivial_ = no_tags && CGAL::is_closed(m);
    if(trivial_)
      return;
    info_ = get(CGAL::dynamic_vertex_property_t<Info>(), m);
    for(vertex_descriptor v : vertices(m)) {
      Info info;
      std::size_t count = 0;
      if(halfedge(v, m) != boost::graph_traits<Mesh>::null_halfedge()) {
        for(halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(v, m), m)) {
          if(!is_sharp(edge(h, m)))
            continue;
          ++count;
          (count == 1 ? info.n1 : info.n2) = source(h, m);
        }
      }
      if(tag_of(corners_, v) || count >= 3)
        info.type = Vertex_sharpness::CORNER;
      else if(count == 2)
        info.type = Vertex_sharpness::CREASE;
      else if(count == 1)
        info.type = Vertex_sharpness::DART;
      put(info_, v, info);
    }
  }

  bool trivial() const { return trivial_; }
  bool is_sharp(edge_descriptor e) const { return is_border(e, *m_) || tag_of(sharp_, e); }
  Info info(vertex_descriptor v) const { return trivial_ ? Info() : get(info_, v); }
  Vertex_sharpness type(vertex_descriptor v) const { return info(v).type; }

  // The number of faces of the sector around `source(h)` that contains the smooth edge of `h`
  // (bounded by sharp or border edges), and the sum of their angles at `source(h)`.
  template <class VPM>
  std::pair<std::size_t, double> sector(halfedge_descriptor h, const VPM& vpm) const
  {
    const Mesh& m = *m_;
    const auto c = get(vpm, source(h, m));
    std::size_t k = 0;
    double angle = 0;
    auto add_face = [&](vertex_descriptor u, vertex_descriptor w) {
      const auto a = get(vpm, u) - c, b = get(vpm, w) - c;
      angle += std::atan2(std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length())),
                          CGAL::to_double(a * b));
      ++k;
    };
    // one way: the faces of the outgoing halfedges h, opposite(prev(h)), ...
    for(halfedge_descriptor g = h; !is_border(g, m);) {
      add_face(target(g, m), target(next(g, m), m));
      const halfedge_descriptor p = prev(g, m);
      if(is_sharp(edge(p, m)))
        break;
      g = opposite(p, m);
      if(g == h)
        return {k, angle}; // a full turn: no sharp edge around
    }
    // the other way: the faces of the incoming halfedges opposite(h), ...
    for(halfedge_descriptor g = h;;) {
      const halfedge_descriptor o = opposite(g, m);
      if(is_border(o, m))
        break;
      const halfedge_descriptor n = next(o, m);
      add_face(source(o, m), target(n, m));
      if(is_sharp(edge(n, m)))
        break;
      g = n;
    }
    return {k, angle};
  }

private:
  const Mesh* m_;
  EdgeSharpMap sharp_;
  VertexCornerMap corners_;
  bool trivial_ = false;
  typename boost::property_map<Mesh, CGAL::dynamic_vertex_property_t<Info> >::const_type info_;
};

// The sharp vertex rules shared by the masks: a corner stays, a crease vertex takes (1/8, 3/4, 1/8)
// along its two sharp edges. Returns false for smooth and dart vertices (the scheme's own rule).
template <class Classifier, class VPM, class Vertex, class Point>
bool sharp_vertex_rule(const Classifier& classifier, const VPM& vpm, Vertex v, Point& pt)
{
  const auto info = classifier.info(v);
  const auto& s = get(vpm, v);
  if(info.type == Vertex_sharpness::CORNER) {
    pt = s;
    return true;
  }
  if(info.type != Vertex_sharpness::CREASE)
    return false;
  const auto& a = get(vpm, info.n1);
  const auto& b = get(vpm, info.n2);
  pt = Point((a[0] + 6 * s[0] + b[0]) / 8, (a[1] + 6 * s[1] + b[1]) / 8, (a[2] + 6 * s[2] + b[2]) / 8);
  return true;
}

template <class Point>
Point weighted_point(const Point& a, double wa, const Point& b, double wb, const Point& c, double wc,
                     const Point& d, double wd)
{
  return Point(wa * a[0] + wb * b[0] + wc * c[0] + wd * d[0], wa * a[1] + wb * b[1] + wc * c[1] + wd * d[1],
               wa * a[2] + wb * b[2] + wc * c[2] + wd * d[2]);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  The piecewise-smooth Loop mask (Hoppe, DeRose, Duchamp, Halstead, Jin, McDonald, Schweitzer,
  Stuetzle, "Piecewise smooth surface reconstruction", SIGGRAPH 1994) for CGAL's `PTQ` host or the
  package's `piecewise_smooth_loop_subdivision()`:

  - edges tagged sharp and border edges are creases: their new vertex is the midpoint;
  - vertices are classified by `Vertex_sharpness`: smooth and dart vertices take Loop's rule,
    crease vertices `(1/8, 3/4, 1/8)` along their two sharp edges, corners stay fixed;
  - a smooth edge takes Loop's `(3/8, 3/8, 1/8, 1/8)`, except next to a crease or corner vertex
    whose sector has `k` faces: there its endpoint weights are `3/4 - gamma` and `gamma` with
    `gamma = 1/2 - cos(theta) / 4`, `theta = pi / k` for a crease and `alpha / k` for a corner of
    sector angle `alpha` (Biermann, Levin, Zorin 2000), which is Loop's mask at a regular crease.

  Without tags on a closed mesh, every rule is the one of `CGAL::Loop_mask_3`, computed the same way.

  Non-manifold junctions of a mesh stored as sheets (the package's representation) are borders of
  their sheets, hence creases; tag their vertices as corners to keep them fixed.

  \tparam Mesh a model of `MutableFaceGraph` with triangle faces.
  \tparam VertexPointMap a model of `ReadWritePropertyMap` for the vertex points.
  \tparam EdgeSharpMap a model of `ReadablePropertyMap` from edges to `bool`, or the internal no-tag type.
  \tparam VertexCornerMap a model of `ReadablePropertyMap` from vertices to `bool`, or the internal no-tag type.
*/
template <class Mesh,
          class VertexPointMap = typename boost::property_map<Mesh, CGAL::vertex_point_t>::type,
          class EdgeSharpMap = internal::No_edge_tags, class VertexCornerMap = internal::No_vertex_tags>
class Piecewise_smooth_loop_mask_3 : public CGAL::Loop_mask_3<Mesh, VertexPointMap>
{
  using Base = CGAL::Loop_mask_3<Mesh, VertexPointMap>;
  using Classifier = internal::Sharpness_classifier<Mesh, EdgeSharpMap, VertexCornerMap>;

public:
  /// \name Types
  /// @{

  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor; ///< vertex
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor; ///< halfedge
  using Point = typename boost::property_traits<VertexPointMap>::value_type; ///< the point type
  /// @}

  /// The mask of `*mesh` with the given tags; the vertex classification is computed here, so build
  /// the mask right before the refinement step.
  Piecewise_smooth_loop_mask_3(Mesh* mesh, VertexPointMap vpm, EdgeSharpMap sharp = EdgeSharpMap(),
                               VertexCornerMap corners = VertexCornerMap())
    : Base(mesh, vpm), classifier_(*mesh, sharp, corners)
  {}

  /// The role of vertex `v` at this level.
  Vertex_sharpness sharpness(vertex_descriptor v) const { return classifier_.type(v); }

  /// The new vertex of the interior edge of `h`.
  void edge_node(halfedge_descriptor h, Point& pt)
  {
    if(classifier_.trivial())
      return Base::edge_node(h, pt);
    const Mesh& m = *(this->pmesh);
    const auto& vpm = this->vpmap;
    const auto p1 = get(vpm, target(h, m)), p2 = get(vpm, source(h, m));
    if(classifier_.is_sharp(edge(h, m))) {
      pt = internal::midpoint_of(p1, p2);
      return;
    }
    const auto t1 = classifier_.type(target(h, m)), t2 = classifier_.type(source(h, m));
    const bool s1 = t1 == Vertex_sharpness::CREASE || t1 == Vertex_sharpness::CORNER;
    const bool s2 = t2 == Vertex_sharpness::CREASE || t2 == Vertex_sharpness::CORNER;
    if(!s1 && !s2)
      return Base::edge_node(h, pt);
    // one-sided masks at the crease / corner endpoints, averaged when both are
    const auto f1 = get(vpm, target(next(h, m), m)), f2 = get(vpm, target(next(opposite(h, m), m), m));
    double w1 = 0, w2 = 0, n = 0;
    if(s1) {
      const double g = gamma(opposite(h, m), t1); // sector around target(h)
      w1 += 0.75 - g;
      w2 += g;
      ++n;
    }
    if(s2) {
      const double g = gamma(h, t2);
      w2 += 0.75 - g;
      w1 += g;
      ++n;
    }
    pt = internal::weighted_point(p1, w1 / n, p2, w2 / n, f1, 0.125, f2, 0.125);
  }

  /// The new position of the interior vertex `v`.
  void vertex_node(vertex_descriptor v, Point& pt)
  {
    if(classifier_.trivial() || !internal::sharp_vertex_rule(classifier_, this->vpmap, v, pt))
      Base::vertex_node(v, pt);
  }

  /// The new vertex of the border edge of `h` (`h` is the edge's interior halfedge) and the new
  /// position of `target(h)`.
  void border_node(halfedge_descriptor h, Point& ept, Point& vpt)
  {
    const Mesh& m = *(this->pmesh);
    ept = internal::midpoint_of(get(this->vpmap, target(h, m)), get(this->vpmap, source(h, m)));
    vertex_node(target(h, m), vpt);
  }

private:
  // gamma of the sector of the smooth halfedge h around its source of type t
  double gamma(halfedge_descriptor h, Vertex_sharpness t) const
  {
    const auto sector = classifier_.sector(h, this->vpmap);
    const double k = double((std::max)(sector.first, std::size_t(1)));
    const double theta = t == Vertex_sharpness::CORNER ? sector.second / k : CGAL_PI / k;
    return 0.5 - 0.25 * std::cos(theta);
  }

  Classifier classifier_;
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  The modified butterfly mask (Zorin, Schröder, Sweldens, "Interpolating subdivision for meshes with
  arbitrary topology", SIGGRAPH 1996) for a `PTQ` host: interpolating (old vertices stay), and
  affine, so planes are reproduced exactly.

  - both endpoints regular (valence 6): the 8-point butterfly `1/2, 1/8, -1/16` (the 10-point
    stencil with `w = 0`);
  - one endpoint extraordinary (valence `k != 6`): that vertex's stencil, `3/4` on it and `s_j` on
    its neighbours, `s_j = (1/4 + cos(2 pi j / k) + cos(4 pi j / k) / 2) / k` for `k >= 5`,
    `(5/12, -1/12, -1/12)` for `k = 3`, `(3/8, 0, -1/8, 0)` for `k = 4`; both extraordinary: the
    average of the two;
  - border edges: the four-point rule `(-1/16, 9/16, 9/16, -1/16)` along the border;
  - near the border, a stencil vertex that does not exist is replaced by its reflection
    (`a + b - c` across the edge it would lie beyond), and a border endpoint uses the stencil of the
    other endpoint when that one is extraordinary.

  \tparam Mesh a model of `MutableFaceGraph` with triangle faces.
  \tparam VertexPointMap a model of `ReadWritePropertyMap` for the vertex points.
*/
template <class Mesh, class VertexPointMap = typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>
class Modified_butterfly_mask_3
{
public:
  /// \name Types
  /// @{

  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor; ///< vertex
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor; ///< halfedge
  using Point = typename boost::property_traits<VertexPointMap>::value_type; ///< the point type
  /// @}

  /// The mask of `*mesh`.
  Modified_butterfly_mask_3(Mesh* mesh, VertexPointMap vpm) : m_(mesh), vpm_(vpm) {}
  /// The mask of `*mesh` with its internal vertex point map.
  explicit Modified_butterfly_mask_3(Mesh* mesh) : m_(mesh), vpm_(get(CGAL::vertex_point, *mesh)) {}

  /// The new vertex of the interior edge of `h`.
  void edge_node(halfedge_descriptor h, Point& pt)
  {
    const Mesh& m = *m_;
    const vertex_descriptor a = target(h, m), b = source(h, m);
    const bool ba = bool(CGAL::is_border(a, m)), bb = bool(CGAL::is_border(b, m));
    const std::size_t ka = degree(a, m), kb = degree(b, m);
    const bool ea = !ba && ka != 6, eb = !bb && kb != 6;
    double acc[3] = {0, 0, 0};
    int parts = 0;
    if(ea) {
      add_extraordinary(opposite(h, m), acc); // around a, starting at b
      ++parts;
    }
    if(eb) {
      add_extraordinary(h, acc); // around b, starting at a
      ++parts;
    }
    if(parts == 0) {
      add_butterfly(h, acc);
      parts = 1;
    }
    pt = Point(acc[0] / parts, acc[1] / parts, acc[2] / parts);
  }

  /// Old vertices are interpolated.
  void vertex_node(vertex_descriptor v, Point& pt) { pt = get(vpm_, v); }

  /// The four-point rule on the border edge of `h` (its interior halfedge); `target(h)` stays.
  void border_node(halfedge_descriptor h, Point& ept, Point& vpt)
  {
    const Mesh& m = *m_;
    const halfedge_descriptor hb = opposite(h, m); // border halfedge, from target(h) to source(h)
    const auto& p1 = get(vpm_, source(hb, m));
    const auto& p2 = get(vpm_, target(hb, m));
    const auto& p0 = get(vpm_, source(prev(hb, m), m));
    const auto& p3 = get(vpm_, target(next(hb, m), m));
    ept = internal::weighted_point(p0, -1.0 / 16, p1, 9.0 / 16, p2, 9.0 / 16, p3, -1.0 / 16);
    vpt = get(vpm_, target(h, m));
  }

private:
  using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;

  void add(double* acc, const Point& p, double w) const
  {
    acc[0] += w * CGAL::to_double(p[0]);
    acc[1] += w * CGAL::to_double(p[1]);
    acc[2] += w * CGAL::to_double(p[2]);
  }

  // The vertex across the edge g from the face of g (opposite the face), or its reflection.
  Point across(halfedge_descriptor g) const
  {
    const Mesh& m = *m_;
    const halfedge_descriptor o = opposite(g, m);
    if(!is_border(o, m))
      return get(vpm_, target(next(o, m), m));
    const auto& s = get(vpm_, source(g, m));
    const auto& t = get(vpm_, target(g, m));
    const auto& c = get(vpm_, target(next(g, m), m));
    return s + (t - c); // the reflection of c across the edge g
  }

  // The 8-point butterfly of the interior edge of h; missing wing vertices are reflected.
  void add_butterfly(halfedge_descriptor h, double* acc) const
  {
    const Mesh& m = *m_;
    const halfedge_descriptor o = opposite(h, m);
    add(acc, get(vpm_, target(h, m)), 0.5);
    add(acc, get(vpm_, source(h, m)), 0.5);
    for(halfedge_descriptor g : {h, o}) {
      add(acc, get(vpm_, target(next(g, m), m)), 0.125); // the apex of the face of g
      add(acc, across(next(g, m)), -0.0625);             // the wings beyond its two other edges
      add(acc, across(prev(g, m)), -0.0625);
    }
  }

  // The stencil of the extraordinary source of h (interior, valence k), with j = 0 at target(h).
  void add_extraordinary(halfedge_descriptor h, double* acc) const
  {
    const Mesh& m = *m_;
    const vertex_descriptor c = source(h, m);
    const std::size_t k = degree(c, m);
    add(acc, get(vpm_, c), 0.75);
    halfedge_descriptor g = h; // (c -> neighbour j)
    for(std::size_t j = 0; j < k; ++j) {
      double s;
      if(k == 3)
        s = j == 0 ? 5.0 / 12 : -1.0 / 12;
      else if(k == 4)
        s = j == 0 ? 3.0 / 8 : (j == 2 ? -1.0 / 8 : 0.0);
      else
        s = (0.25 + std::cos(2 * CGAL_PI * double(j) / double(k)) +
             0.5 * std::cos(4 * CGAL_PI * double(j) / double(k))) / double(k);
      add(acc, get(vpm_, target(g, m)), s);
      g = next(opposite(g, m), m); // the next neighbour around c
    }
  }

  Mesh* m_;
  VertexPointMap vpm_;
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  The Catmull-Clark mask with sharp edges for a `PQQ` host (CGAL's, or the package's
  `crease_catmull_clark_subdivision()`): CGAL's `CatmullClark_mask_3` for the smooth parts, and the
  rules of `Piecewise_smooth_loop_mask_3` for the sharp ones (tagged and border edges get their
  midpoint, crease vertices `(1/8, 3/4, 1/8)`, corners stay).

  \tparam Mesh a model of `MutableFaceGraph`.
  \tparam VertexPointMap a model of `ReadWritePropertyMap` for the vertex points.
  \tparam EdgeSharpMap a model of `ReadablePropertyMap` from edges to `bool`, or the internal no-tag type.
  \tparam VertexCornerMap a model of `ReadablePropertyMap` from vertices to `bool`, or the internal no-tag type.
*/
template <class Mesh,
          class VertexPointMap = typename boost::property_map<Mesh, CGAL::vertex_point_t>::type,
          class EdgeSharpMap = internal::No_edge_tags, class VertexCornerMap = internal::No_vertex_tags>
class Crease_catmull_clark_mask_3 : public CGAL::CatmullClark_mask_3<Mesh, VertexPointMap>
{
  using Base = CGAL::CatmullClark_mask_3<Mesh, VertexPointMap>;

public:
  /// \name Types
  /// @{

  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor; ///< vertex
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor; ///< halfedge
  using Point = typename boost::property_traits<VertexPointMap>::value_type; ///< the point type
  /// @}

  /// The mask of `*mesh` with the given tags (classified here: build it right before the step).
  Crease_catmull_clark_mask_3(Mesh* mesh, VertexPointMap vpm, EdgeSharpMap sharp = EdgeSharpMap(),
                              VertexCornerMap corners = VertexCornerMap())
    : Base(mesh, vpm), classifier_(*mesh, sharp, corners)
  {}

  /// The role of vertex `v` at this level.
  Vertex_sharpness sharpness(vertex_descriptor v) const { return classifier_.type(v); }

  /// The new vertex of the interior edge of `h`: the midpoint when it is sharp.
  void edge_node(halfedge_descriptor h, Point& pt)
  {
    const Mesh& m = *(this->pmesh);
    if(!classifier_.trivial() && classifier_.is_sharp(edge(h, m))) {
      pt = internal::midpoint_of(get(this->vpmap, target(h, m)), get(this->vpmap, source(h, m)));
      return;
    }
    Base::edge_node(h, pt);
  }

  /// The new position of the interior vertex `v`.
  void vertex_node(vertex_descriptor v, Point& pt)
  {
    if(classifier_.trivial() || !internal::sharp_vertex_rule(classifier_, this->vpmap, v, pt))
      Base::vertex_node(v, pt);
  }

  /// The new vertex of the border edge of `h` and the new position of `target(h)`.
  void border_node(halfedge_descriptor h, Point& ept, Point& vpt)
  {
    const Mesh& m = *(this->pmesh);
    ept = internal::midpoint_of(get(this->vpmap, target(h, m)), get(this->vpmap, source(h, m)));
    vertex_node(target(h, m), vpt);
  }

private:
  internal::Sharpness_classifier<Mesh, EdgeSharpMap, VertexCornerMap> classifier_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <template <class, class, class, class> class Mask, bool Quads, class Mesh, class NamedParameters>
void run_tagged_subdivision(Mesh& m, const NamedParameters& np, const char* where)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, m));
  const unsigned levels = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1u);
  auto sharp = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained), No_edge_tags());
  const auto corners = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained), No_vertex_tags());
  using VPM = std::decay_t<decltype(vpm)>;
  using Sharp = std::decay_t<decltype(sharp)>;
  using Corners = std::decay_t<decltype(corners)>;
  if(!Quads && !CGAL::is_triangle_mesh(m))
    throw_invalid_argument(where, "the mesh is not a triangle mesh");
  for(auto v : vertices(m))
    if(!is_finite_point_3(get(vpm, v)))
      throw_invalid_argument(where, "a vertex has a coordinate that is not finite");
  auto observer = choose_parameter(get_parameter(np, Deformable_surface::internal_np::edge_split_visitor),
                                   No_split_observer());
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  Step_report report;
  report.maximum_iterations = levels;
  report.phase = "subdividing";
  for(unsigned level = 0; level < levels; ++level) {
    Mask<Mesh, VPM, Sharp, Corners> mask(&m, vpm, sharp, corners);
    if constexpr(Quads)
      pqq_1step(m, vpm, mask, sharp, observer);
    else
      ptq_1step(m, vpm, mask, sharp, observer);
    report.iteration = level + 1;
    report.active = static_cast<std::size_t>(num_faces(m));
    if(!visit_step(visitor, report))
      break;
  }
  visit_finish(visitor, report);
}

// The butterfly mask under the interface of the tagged masks (it has no sharp rules).
template <class Mesh, class VPM, class A, class B>
struct Butterfly_adapter : Modified_butterfly_mask_3<Mesh, VPM>
{
  Butterfly_adapter(Mesh* m, VPM vpm, const A&, const B&) : Modified_butterfly_mask_3<Mesh, VPM>(m, vpm) {}
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Refines the triangle mesh `tm` by `number_of_iterations` levels of piecewise-smooth Loop
  subdivision (`Piecewise_smooth_loop_mask_3`). The sharp-edge tags are carried to the child edges
  from level to level (both halves of a sharp edge are sharp, the new interior edges are not), so
  the `edge_is_constrained_map` must be writable and defined on new edges (a `Surface_mesh`
  property map is). Corner tags stay on their vertices. The connectivity is that of CGAL's `PTQ`
  host, so without tags on a closed mesh the result is the one of `CGAL::Subdivision_method_3::Loop_subdivision()`.

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces.

  \cgalNamedParamsBegin
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the number of refinement levels}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after each level with a `Step_report` (`iteration` = levels done,
                            `active` = faces); returning `false` stops after that level}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{the sharp (crease) edges, besides the border edges}
      \cgalParamType{a model of `ReadWritePropertyMap` from edges to `bool`}
      \cgalParamDefault{no sharp edge}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{the vertices tagged as corners (kept fixed)}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
      \cgalParamDefault{none: corners are the vertices with three sharp edges or more}
    \cgalParamNEnd
    \cgalParamNBegin{edge_split_visitor}
      \cgalParamDescription{called as `visitor(new_vertex, a, b)` for every edge `(a, b)` split, before
                            the vertex positions of the level are updated: to interpolate vertex properties}
      \cgalParamType{a callable}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `tm` is not a triangle mesh or a vertex has a coordinate that is
  not finite (the mesh is unchanged).
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void piecewise_smooth_loop_subdivision(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  internal::run_tagged_subdivision<Piecewise_smooth_loop_mask_3, false>(tm, np, "piecewise_smooth_loop_subdivision");
}

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Refines the triangle mesh `tm` by `number_of_iterations` levels of the modified butterfly scheme
  (`Modified_butterfly_mask_3`): interpolating, the old vertices do not move.

  \cgalNamedParamsBegin
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the number of refinement levels}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after each level with a `Step_report` (`iteration` = levels done,
                            `active` = faces); returning `false` stops after that level}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `tm` is not a triangle mesh or a vertex has a coordinate that is
  not finite (the mesh is unchanged).
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void modified_butterfly_subdivision(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  internal::run_tagged_subdivision<internal::Butterfly_adapter, false>(tm, np, "modified_butterfly_subdivision");
}

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Refines the polygon mesh `pm` by `number_of_iterations` levels of Catmull-Clark subdivision with
  sharp edges (`Crease_catmull_clark_mask_3`), carrying the tags from level to level like
  `piecewise_smooth_loop_subdivision()`. The connectivity is that of CGAL's `PQQ` host.

  \tparam PolygonMesh a model of `MutableFaceGraph`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the number of refinement levels}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after each level with a `Step_report` (`iteration` = levels done,
                            `active` = faces); returning `false` stops after that level}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `pm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{the sharp (crease) edges, besides the border edges}
      \cgalParamType{a model of `ReadWritePropertyMap` from edges to `bool`}
      \cgalParamDefault{no sharp edge}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{the vertices tagged as corners (kept fixed)}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if a vertex has a coordinate that is not finite (the mesh is unchanged).
*/
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
void crease_catmull_clark_subdivision(PolygonMesh& pm, const NamedParameters& np = parameters::default_values())
{
  internal::run_tagged_subdivision<Crease_catmull_clark_mask_3, true>(pm, np, "crease_catmull_clark_subdivision");
}

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Tags as sharp (`put(sharp, e, true)`) every interior edge of `tm` whose dihedral angle deviates
  from flat by more than `angle_degrees` (the angle between the normals of its two faces), and
  returns their number. Other edges are set to `false`.

  \throws std::invalid_argument unless `0 <= angle_degrees <= 180`, or if a vertex has a coordinate
  that is not finite.
*/
template <class TriangleMesh, class EdgeSharpMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t sharp_edges_by_dihedral_angle(const TriangleMesh& tm, double angle_degrees, EdgeSharpMap sharp,
                                          const NamedParameters& np = parameters::default_values())
{
  if(!(angle_degrees >= 0 && angle_degrees <= 180))
    internal::throw_invalid_argument("sharp_edges_by_dihedral_angle", "parameter 'angle_degrees' must be in [0, 180]");
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  for(auto v : vertices(tm))
    if(!internal::is_finite_point_3(get(vpm, v)))
      internal::throw_invalid_argument("sharp_edges_by_dihedral_angle", "a vertex has a coordinate that is not finite");
  const double cos_limit = std::cos(angle_degrees * CGAL_PI / 180);
  std::size_t count = 0;
  for(auto e : edges(tm)) {
    bool is_sharp = false;
    if(!is_border(e, tm)) {
      const auto h = halfedge(e, tm);
      const auto o = opposite(h, tm);
      const auto n1 = CGAL::normal(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
      const auto n2 = CGAL::normal(get(vpm, source(o, tm)), get(vpm, target(o, tm)), get(vpm, target(next(o, tm), tm)));
      const double l = std::sqrt(CGAL::to_double(n1.squared_length() * n2.squared_length()));
      is_sharp = l > 0 && CGAL::to_double(n1 * n2) / l < cos_limit;
    }
    put(sharp, e, is_sharp);
    count += is_sharp ? 1 : 0;
  }
  return count;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
