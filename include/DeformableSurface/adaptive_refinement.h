// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_ADAPTIVE_REFINEMENT_H
#define CGAL_DEFORMABLE_SURFACE_ADAPTIVE_REFINEMENT_H

/// \file adaptive_refinement.h
/// Local (red-green) refinement of a face subset and refinement levels guided by the fitting error.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/subdivision_hosts.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/subdivision.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  Where the new vertices of a local refinement go; old vertices never move in a local refinement.
*/
enum class Refinement_rule
{
  MIDPOINT,  ///< the midpoint of the split edge (linear)
  LOOP,      ///< the edge rule of `Piecewise_smooth_loop_mask_3` (sharp and border edges: midpoint)
  BUTTERFLY  ///< the edge rule of `Modified_butterfly_mask_3` (interpolating, smooth)
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  How `refine_by_fitting_error()` refines a level.
*/
enum class Refinement_mode
{
  AUTOMATIC, ///< global when at least `global_fraction` of the faces are above the threshold, else adaptive
  GLOBAL,    ///< a level of piecewise-smooth Loop subdivision of the whole mesh
  ADAPTIVE   ///< `refine_faces()` of the faces above the threshold
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  What `refine_faces()` did.
*/
struct Refinement_report
{
  std::size_t selected_faces = 0; ///< faces asked for
  std::size_t red_faces = 0;      ///< faces split 1-to-4 (the selected ones and those promoted by the closure)
  std::size_t green_faces = 0;    ///< faces split 1-to-2 to close the refinement (no T-junction)
  std::size_t new_vertices = 0;   ///< vertices inserted (one per split edge)
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  The fitting error of a triangle (Duan, Yang, Qin, section 4): the distances `d_i` from the
  barycentres of its four sub-triangles (of the midpoint quadrisection) to the data.
*/
struct Fitting_error
{
  double mean = 0;     ///< `E[d]`
  double variance = 0; ///< `E[d^2] - E[d]^2`
};

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  What `refine_by_fitting_error()` did, level by level.
*/
struct Fitting_refinement_report
{
  std::size_t levels = 0;                 ///< levels done
  std::vector<Refinement_mode> modes;     ///< the mode of each level (`GLOBAL` or `ADAPTIVE`)
  std::vector<std::size_t> faces_above;   ///< the faces above the threshold before each level
  std::size_t faces_above_at_end = 0;     ///< the faces still above the threshold at the end
  double max_variance_at_end = 0;         ///< the largest variance at the end
  bool converged = false;                 ///< no face is above the threshold any more
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Identity_projection
{
  template <class P>
  const P& operator()(const P& p) const { return p; }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Splits 1-to-4 (quadrisection) every face of `face_range` and closes the refinement so that no
  T-junction is left, red-green style: a face with two or three split edges is split 1-to-4 as
  well (repeatedly), a face with one split edge is split 1-to-2 from the new vertex to the opposite
  corner. Old vertices do not move; new vertices go where `refinement_rule` says, then through the
  `projection_functor` (for example onto the data). This is the "local subdivision" of the models
  that deform and refine at once.

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces.
  \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::%face_descriptor`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_rule}
      \cgalParamDescription{where the new vertices go}
      \cgalParamType{`Refinement_rule`}
      \cgalParamDefault{`Refinement_rule::BUTTERFLY`}
    \cgalParamNEnd
    \cgalParamNBegin{projection_functor}
      \cgalParamDescription{applied to the position of every new vertex}
      \cgalParamType{a callable `Point_3(const Point_3&)`}
      \cgalParamDefault{the identity}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{sharp edges: split at their midpoint, both halves stay sharp}
      \cgalParamType{a model of `ReadWritePropertyMap` from edges to `bool`}
      \cgalParamDefault{no sharp edge}
    \cgalParamNEnd
    \cgalParamNBegin{edge_split_visitor}
      \cgalParamDescription{called as `visitor(new_vertex, a, b)` for every edge `(a, b)` split}
      \cgalParamType{a callable}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `tm` is not a triangle mesh or a vertex of the faces has a
  coordinate that is not finite (the mesh is unchanged).
*/
template <class TriangleMesh, class FaceRange, class NamedParameters = parameters::Default_named_parameters>
Refinement_report refine_faces(TriangleMesh& tm, const FaceRange& face_range,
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

  if(!CGAL::is_triangle_mesh(tm))
    internal::throw_invalid_argument("refine_faces", "the mesh is not a triangle mesh");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
  for(face_descriptor f : face_range)
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(!internal::is_finite_point_3(get(vpm, v)))
        internal::throw_invalid_argument("refine_faces", "a vertex of the faces has a coordinate that is not finite");
  using VPM = decltype(vpm);
  using Point = typename boost::property_traits<VPM>::value_type;
  const Refinement_rule rule =
    choose_parameter(get_parameter(np, internal_np::refinement_rule), Refinement_rule::BUTTERFLY);
  const auto project = choose_parameter(get_parameter(np, CGAL::internal_np::projection_functor),
                                        internal::Identity_projection());
  auto sharp = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained), internal::No_edge_tags());
  auto observer = choose_parameter(get_parameter(np, internal_np::edge_split_visitor), internal::No_split_observer());
  using Sharp = decltype(sharp);

  Refinement_report report;
  auto red = get(CGAL::dynamic_face_property_t<bool>(), tm);
  auto split = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  for(face_descriptor f : faces(tm))
    put(red, f, false);
  for(edge_descriptor e : edges(tm))
    put(split, e, false);

  // red faces and the closure: a face with two split edges or more becomes red
  std::vector<face_descriptor> reds, work;
  auto make_red = [&](face_descriptor f) {
    if(get(red, f))
      return;
    put(red, f, true);
    reds.push_back(f);
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      if(get(split, edge(h, tm)))
        continue;
      put(split, edge(h, tm), true);
      const halfedge_descriptor o = opposite(h, tm);
      if(!is_border(o, tm))
        work.push_back(face(o, tm));
    }
  };
  for(face_descriptor f : face_range) {
    ++report.selected_faces;
    make_red(f);
  }
  while(!work.empty()) {
    const face_descriptor f = work.back();
    work.pop_back();
    if(get(red, f))
      continue;
    int count = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      count += get(split, edge(h, tm)) ? 1 : 0;
    if(count >= 2)
      make_red(f);
  }
  // the faces with one split edge are green
  std::vector<face_descriptor> greens;
  std::vector<edge_descriptor> to_split;
  for(edge_descriptor e : edges(tm)) {
    if(!get(split, e))
      continue;
    to_split.push_back(e);
    for(halfedge_descriptor h : {halfedge(e, tm), opposite(halfedge(e, tm), tm)})
      if(!is_border(h, tm) && !get(red, face(h, tm)))
        greens.push_back(face(h, tm));
  }

  // positions of the new vertices, from the mesh before any change
  std::vector<Point> positions(to_split.size());
  {
    std::optional<Piecewise_smooth_loop_mask_3<TriangleMesh, VPM, Sharp> > loop; // classifies every vertex
    if(rule == Refinement_rule::LOOP)
      loop.emplace(&tm, vpm, sharp);
    Modified_butterfly_mask_3<TriangleMesh, VPM> butterfly(&tm, vpm);
    for(std::size_t i = 0; i < to_split.size(); ++i) {
      halfedge_descriptor h = halfedge(to_split[i], tm);
      const bool border = is_border(to_split[i], tm);
      if(border && is_border(h, tm))
        h = opposite(h, tm);
      Point unused;
      if(rule == Refinement_rule::MIDPOINT || internal::tag_of(sharp, to_split[i]))
        positions[i] = internal::midpoint_of(get(vpm, source(h, tm)), get(vpm, target(h, tm)));
      else if(rule == Refinement_rule::LOOP)
        border ? loop->border_node(h, positions[i], unused) : loop->edge_node(h, positions[i]);
      else
        border ? butterfly.border_node(h, positions[i], unused) : butterfly.edge_node(h, positions[i]);
      positions[i] = project(positions[i]);
    }
  }

  // split the edges, then the red faces 1-to-4 and the green ones 1-to-2
  auto is_new = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
  for(vertex_descriptor v : vertices(tm))
    put(is_new, v, false);
  for(std::size_t i = 0; i < to_split.size(); ++i)
    put(is_new, target(internal::split_edge_at(tm, vpm, to_split[i], positions[i], sharp, observer), tm), true);
  report.new_vertices = to_split.size();
  for(face_descriptor f : reds) {
    halfedge_descriptor e1 = halfedge(f, tm);
    while(!get(is_new, target(e1, tm)))
      e1 = next(e1, tm);
    const halfedge_descriptor e2 = next(next(e1, tm), tm), e3 = next(next(e2, tm), tm);
    const halfedge_descriptor n2 = SI::insert_edge(tm, e1, e2);
    const halfedge_descriptor n3 = SI::insert_edge(tm, n2, e3);
    const halfedge_descriptor n1 = SI::insert_edge(tm, n3, e1);
    for(halfedge_descriptor n : {n1, n2, n3})
      internal::set_tag(sharp, edge(n, tm), false);
  }
  for(face_descriptor f : greens) {
    halfedge_descriptor h = halfedge(f, tm);
    while(!get(is_new, target(h, tm)))
      h = next(h, tm);
    internal::set_tag(sharp, edge(SI::insert_edge(tm, h, next(next(h, tm), tm)), tm), false);
  }
  report.red_faces = reds.size();
  report.green_faces = greens.size();
  return report;
}

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  The fitting error of face `f`: the distances, given by `distance(p)`, from the barycentres of the
  four sub-triangles of its midpoint quadrisection to the data; their mean and variance.

  \tparam Distance a callable `FT(const Point_3&)`: signed or unsigned distance to the data, for
  example `[&](const Point_3& p) { return field.distance_to_surface(p); }` for a `Point_set_field_3`.
*/
template <class TriangleMesh, class Distance, class NamedParameters = parameters::Default_named_parameters>
Fitting_error fitting_error(typename boost::graph_traits<TriangleMesh>::face_descriptor f, const TriangleMesh& tm,
                            const Distance& distance, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  using Point = typename boost::property_traits<std::decay_t<decltype(vpm)> >::value_type;
  const auto h = halfedge(f, tm);
  const Point& a = get(vpm, source(h, tm));
  const Point& b = get(vpm, target(h, tm));
  const Point& c = get(vpm, target(next(h, tm), tm));
  // barycentres of (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)
  const double w[4][3] = {{4, 1, 1}, {1, 4, 1}, {1, 1, 4}, {2, 2, 2}};
  Fitting_error out;
  double sum = 0, sum2 = 0;
  for(const auto& wi : w) {
    const Point p((wi[0] * a[0] + wi[1] * b[0] + wi[2] * c[0]) / 6, (wi[0] * a[1] + wi[1] * b[1] + wi[2] * c[1]) / 6,
                  (wi[0] * a[2] + wi[1] * b[2] + wi[2] * c[2]) / 6);
    const double d = CGAL::to_double(distance(p));
    sum += d;
    sum2 += d * d;
  }
  out.mean = sum / 4;
  out.variance = (std::max)(0.0, sum2 / 4 - out.mean * out.mean);
  return out;
}

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Refines `tm` by levels until the fitting error of every face is at most `variance_threshold`
  (Duan, Yang, Qin, section 4), or `number_of_iterations` levels are done. Each level measures
  `fitting_error()` on every face; in `ADAPTIVE` mode it calls `refine_faces()` on the faces above
  the threshold, in `GLOBAL` mode it does one level of `piecewise_smooth_loop_subdivision()` of the
  whole mesh; `AUTOMATIC` picks `GLOBAL` when at least `global_fraction` of the faces are above the
  threshold. The `projection_functor` is applied to the new vertices (in `GLOBAL` mode, to every
  vertex, since Loop's rule moves the old ones too).

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces.
  \tparam Distance a callable `FT(const Point_3&)`, see `fitting_error()`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{variance_threshold}
      \cgalParamDescription{the variance above which a face is refined}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the most levels}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{3}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_mode}
      \cgalParamDescription{how a level refines}
      \cgalParamType{`Refinement_mode`}
      \cgalParamDefault{`Refinement_mode::AUTOMATIC`}
    \cgalParamNEnd
    \cgalParamNBegin{global_fraction}
      \cgalParamDescription{in automatic mode, the fraction of faces above the threshold from which a level is global}
      \cgalParamType{`double`}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_rule, projection_functor, edge_is_constrained_map, edge_split_visitor, vertex_point_map}
      \cgalParamDescription{as for `refine_faces()` (the rule applies to adaptive levels)}
      \cgalParamType{see `refine_faces()`}
      \cgalParamDefault{see `refine_faces()`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `tm` is not a triangle mesh, `variance_threshold` is negative
  or `global_fraction` is not in `[0, 1]` (the mesh is unchanged).
*/
template <class TriangleMesh, class Distance, class NamedParameters = parameters::Default_named_parameters>
Fitting_refinement_report refine_by_fitting_error(TriangleMesh& tm, const Distance& distance,
                                                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  constexpr const char* where = "refine_by_fitting_error";
  const double threshold = choose_parameter(get_parameter(np, internal_np::variance_threshold), 0.0);
  const unsigned levels = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 3u);
  const Refinement_mode mode =
    choose_parameter(get_parameter(np, internal_np::refinement_mode), Refinement_mode::AUTOMATIC);
  const double global_fraction = choose_parameter(get_parameter(np, internal_np::global_fraction), 0.5);
  internal::check_non_negative(threshold, where, "variance_threshold");
  if(!(global_fraction >= 0 && global_fraction <= 1))
    internal::throw_invalid_argument(where, "parameter 'global_fraction' must be in [0, 1]");
  if(!CGAL::is_triangle_mesh(tm))
    internal::throw_invalid_argument(where, "the mesh is not a triangle mesh");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
  const auto project = choose_parameter(get_parameter(np, CGAL::internal_np::projection_functor),
                                        internal::Identity_projection());

  Fitting_refinement_report report;
  auto above = [&](std::vector<face_descriptor>& out) {
    out.clear();
    double worst = 0;
    for(face_descriptor f : faces(tm)) {
      const double v = fitting_error(f, tm, distance, CGAL::parameters::vertex_point_map(vpm)).variance;
      worst = (std::max)(worst, v);
      if(v > threshold)
        out.push_back(f);
    }
    return worst;
  };
  std::vector<face_descriptor> selected;
  double worst = above(selected);
  for(unsigned level = 0; level < levels && !selected.empty(); ++level) {
    const std::size_t n_faces = static_cast<std::size_t>(num_faces(tm));
    Refinement_mode m = mode;
    if(m == Refinement_mode::AUTOMATIC)
      m = double(selected.size()) >= global_fraction * double(n_faces) ? Refinement_mode::GLOBAL : Refinement_mode::ADAPTIVE;
    report.modes.push_back(m);
    report.faces_above.push_back(selected.size());
    if(m == Refinement_mode::GLOBAL) {
      piecewise_smooth_loop_subdivision(tm, np.number_of_iterations(1u));
      for(auto v : vertices(tm))
        put(vpm, v, project(get(vpm, v)));
    } else {
      refine_faces(tm, selected, np);
    }
    ++report.levels;
    worst = above(selected);
  }
  report.faces_above_at_end = selected.size();
  report.max_variance_at_end = worst;
  report.converged = selected.empty();
  return report;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
