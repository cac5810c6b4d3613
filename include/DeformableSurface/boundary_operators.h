// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_BOUNDARY_OPERATORS_H
#define CGAL_DEFORMABLE_SURFACE_BOUNDARY_OPERATORS_H

/// \file boundary_operators.h
/// The tangential normal and the tangential curvature of a boundary front (2.5D active contour, section 5).

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel/global_functions_3.h>

#include <cmath>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceOperators

  The state of a boundary vertex of a front that grows in its tangent plane.
*/
template <class GeomTraits>
struct Boundary_vertex_frame_3
{
  /// The tangential normal: unit, in the tangent plane of the surface, pointing out of the mesh
  /// (the bisector of the outer angle `V1 V V2`); the null vector when both boundary edges are degenerate.
  typename GeomTraits::Vector_3 tangential_normal;
  /// The signed tangential curvature `k`: `|k| = 4 A / (|V V1| |V1 V2| |V V2|)` (the inverse radius
  /// of the circle through `V1, V, V2`), negative where the contour is locally convex (the chord
  /// `V1 V2` on the side of the mesh) and positive where it is concave; 0 for collinear vertices.
  double tangential_curvature = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The unit vector perpendicular to the edge (a, b), in the plane of the face (a, b, c), pointing away from c.
template <class Vector>
Vector outward_edge_conormal(const Vector& ab, const Vector& ac)
{
  const double l2 = CGAL::to_double(ab.squared_length());
  if(l2 == 0)
    return CGAL::NULL_VECTOR;
  const Vector inward = ac - (CGAL::to_double(ac * ab) / l2) * ab;
  const double il = std::sqrt(CGAL::to_double(inward.squared_length()));
  return il > 0 ? -inward / il : Vector(CGAL::NULL_VECTOR);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceOperators

  The tangential normal and tangential curvature at the target `V` of the border halfedge `h`
  (`is_border(h, tm)`), following Duan, Yang and Qin, "2.5D active contour for surface
  reconstruction", section 5: with `V1 = source(h)` and `V2 = target(next(h))` the previous and next
  vertices of the boundary loop, the tangential normal is the normalised sum of the unit vectors
  perpendicular to the boundary edges `V1 V` and `V V2` in the planes of their faces, pointing out
  of the mesh; the curvature magnitude is `4 A / (|V V1| |V1 V2| |V V2|)` with `A` the area of the
  triangle `V V1 V2`, and its sign is negative where the contour is locally convex.

  \tparam TriangleMesh a model of `FaceGraph` with triangle faces.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the point type of the vertex point map}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `h` is not a border halfedge, or a vertex of the two faces
  along it has a coordinate that is not finite.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Boundary_vertex_frame_3<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
boundary_vertex_frame(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm,
                      const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vector_3 = typename GT::Vector_3;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if(h == boost::graph_traits<TriangleMesh>::null_halfedge() || !is_border(h, tm))
    internal::throw_invalid_argument("boundary_vertex_frame", "the halfedge is not a border halfedge");
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto hn = next(h, tm);
  const auto& v = get(vpm, target(h, tm));
  const auto& v1 = get(vpm, source(h, tm));
  const auto& v2 = get(vpm, target(hn, tm));
  // the faces across the two boundary edges, and their third vertices
  const auto& c1 = get(vpm, target(next(opposite(h, tm), tm), tm));
  const auto& c2 = get(vpm, target(next(opposite(hn, tm), tm), tm));
  for(const auto* p : {&v, &v1, &v2, &c1, &c2})
    if(!internal::is_finite_point_3(*p))
      internal::throw_invalid_argument("boundary_vertex_frame", "a vertex around the halfedge has a coordinate that is not finite");

  Boundary_vertex_frame_3<GT> out;
  const Vector_3 n1 = internal::outward_edge_conormal(Vector_3(v - v1), Vector_3(c1 - v1));
  const Vector_3 n2 = internal::outward_edge_conormal(Vector_3(v2 - v), Vector_3(c2 - v));
  const Vector_3 sum = n1 + n2;
  const double sl = std::sqrt(CGAL::to_double(sum.squared_length()));
  out.tangential_normal = sl > 0 ? sum / sl : Vector_3(CGAL::NULL_VECTOR);

  const Vector_3 a = v1 - v, b = v2 - v;
  const double la = std::sqrt(CGAL::to_double(a.squared_length()));
  const double lb = std::sqrt(CGAL::to_double(b.squared_length()));
  const double lc = std::sqrt(CGAL::to_double((v2 - v1).squared_length()));
  const double twice_area = std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length()));
  if(la > 0 && lb > 0 && lc > 0 && twice_area > 0) {
    const double magnitude = 2 * twice_area / (la * lb * lc);
    // the chord midpoint on the side of the mesh (against the tangential normal): locally convex
    const double side = CGAL::to_double((a + b) * out.tangential_normal);
    out.tangential_curvature = side < 0 ? -magnitude : (side > 0 ? magnitude : 0);
  }
  return out;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The tangential normal at the target of the border halfedge `h`; see `boundary_vertex_frame()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3
tangential_normal(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm,
                  const NamedParameters& np = parameters::default_values())
{
  return boundary_vertex_frame(h, tm, np).tangential_normal;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The signed tangential curvature at the target of the border halfedge `h`; see `boundary_vertex_frame()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double tangential_curvature(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                            const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  return boundary_vertex_frame(h, tm, np).tangential_curvature;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
