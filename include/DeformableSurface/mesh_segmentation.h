// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_MESH_SEGMENTATION_H
#define CGAL_DEFORMABLE_SURFACE_MESH_SEGMENTATION_H

/// \file mesh_segmentation.h
/// Marker-controlled segmentation of a mesh whose boundaries fall on concave creases.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/vec3.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <cstddef>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSweepers
  What `marker_controlled_segmentation()` found.
*/
struct Segmentation_report
{
  std::vector<std::size_t> faces_per_region; ///< the number of faces of each marker's region, in the order of the markers
  std::size_t unreached_faces = 0;           ///< faces of components that hold no marker (labelled with the number of markers)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The concavity of the interior edge of `h`: the angle between the normals of its two faces when the
// far vertex of the other face is above the plane of face(h) (a valley), 0 on convex and flat edges.
template <class Mesh, class VPM>
double edge_concavity(typename boost::graph_traits<Mesh>::halfedge_descriptor h, const Mesh& m, const VPM& vpm)
{
  const auto o = opposite(h, m);
  const Vec3 p = vec3_of(get(vpm, source(h, m))), q = vec3_of(get(vpm, target(h, m)));
  const Vec3 r = vec3_of(get(vpm, target(next(h, m), m))), s = vec3_of(get(vpm, target(next(o, m), m)));
  const Vec3 n1 = cross3(q - p, r - p); // normal of face(h)
  const Vec3 n2 = cross3(p - q, s - q); // normal of face(o)
  if(!(norm3(n1) > 0) || !(norm3(n2) > 0))
    return 0;
  const double angle = std::atan2(norm3(cross3(n1, n2)), dot3(n1, n2));
  return dot3(s - p, n1) > 0 ? angle : 0.0;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSweepers

  Splits the faces of `tm` into one region per marker vertex, so that the boundaries between regions
  fall on concave creases (the minima rule of human perception). This is the marker-controlled,
  watershed-like segmentation of Zhang, Zhang, Li and Wang (ICIG 2004) that Li, Ge and Wang use to
  limit a rubber sweeper to one part of a model (section 4.5): every marker owns the faces around
  it; then, in the order of a priority queue, the region of the face across the cheapest edge of
  all the regions' frontiers grows by that face (ties in the order of arrival, so on flat or convex
  parts the regions grow at the same pace). The cost of crossing an edge is its concavity: the
  angle between the normals of its faces on a valley edge, zero on convex and flat ones. A region
  thus floods its convex part before it crosses a crease, and two regions meet on the deepest
  creases between their markers (the flooding of a minimum spanning forest).

  \tparam TriangleMesh a model of `FaceListGraph` (faces may be any polygon; the concavity uses the
  next vertex of each face).
  \tparam VertexRange a range of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`.
  \tparam FacePatchMap a model of `WritablePropertyMap` from faces to an integer type.

  \param tm the mesh
  \param markers the marker vertices, one per region (the first marker's region gets patch 0, ...)
  \param face_patch_map receives the region of every face: the index of its marker, or the number of
         markers for faces that no marker reaches
  \param np `vertex_point_map`, as in CGAL

  \throws std::invalid_argument if `markers` is empty or holds a vertex twice, an isolated vertex or
  a vertex that is not in `tm`, or if a vertex of `tm` has a coordinate that is not finite.
*/
template <class TriangleMesh, class VertexRange, class FacePatchMap,
          class NamedParameters = parameters::Default_named_parameters>
Segmentation_report marker_controlled_segmentation(const TriangleMesh& tm, const VertexRange& markers,
                                                   FacePatchMap face_patch_map,
                                                   const NamedParameters& np = parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const char* where = "marker_controlled_segmentation";
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));

  std::vector<vertex_descriptor> seeds(std::begin(markers), std::end(markers));
  if(seeds.empty())
    internal::throw_invalid_argument(where, "no marker given");
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  for(vertex_descriptor v : vertices(tm))
    if(!internal::is_finite_point_3(get(vpm, v)))
      internal::throw_invalid_argument(where, "a vertex has a coordinate that is not finite");
  for(std::size_t i = 0; i < seeds.size(); ++i) {
    if(std::size_t(get(vim, seeds[i])) >= num_vertices(tm))
      internal::throw_invalid_argument(where, "marker " + std::to_string(i) + " is not a vertex of the mesh");
    for(std::size_t j = 0; j < i; ++j)
      if(seeds[i] == seeds[j])
        internal::throw_invalid_argument(where, "marker " + std::to_string(i) + " repeats marker " + std::to_string(j));
    if(halfedge(seeds[i], tm) == GT::null_halfedge())
      internal::throw_invalid_argument(where, "marker " + std::to_string(i) + " is an isolated vertex");
  }

  const std::size_t none = seeds.size();
  auto label = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  for(face_descriptor f : faces(tm))
    put(label, f, none);
  Segmentation_report report;
  report.faces_per_region.assign(seeds.size(), 0);

  // (cost, arrival, face, region): the smallest cost first, then the earliest arrival
  using Entry = std::tuple<double, std::size_t, face_descriptor, std::size_t>;
  auto later = [](const Entry& a, const Entry& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) > std::get<0>(b) : std::get<1>(a) > std::get<1>(b);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
  std::size_t arrival = 0;
  auto claim = [&](face_descriptor f, std::size_t region) {
    put(label, f, region);
    ++report.faces_per_region[region];
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const halfedge_descriptor o = opposite(h, tm);
      if(is_border(o, tm) || get(label, face(o, tm)) != none)
        continue;
      queue.emplace(internal::edge_concavity(h, tm, vpm), arrival++, face(o, tm), region);
    }
  };
  for(std::size_t i = 0; i < seeds.size(); ++i)
    for(face_descriptor f : CGAL::faces_around_target(halfedge(seeds[i], tm), tm))
      if(f != GT::null_face() && get(label, f) == none)
        claim(f, i);
  while(!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    if(get(label, std::get<2>(e)) == none)
      claim(std::get<2>(e), std::get<3>(e));
  }
  for(face_descriptor f : faces(tm)) {
    const std::size_t l = get(label, f);
    put(face_patch_map, f, static_cast<typename boost::property_traits<FacePatchMap>::value_type>(l));
    if(l == none)
      ++report.unreached_faces;
  }
  return report;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
