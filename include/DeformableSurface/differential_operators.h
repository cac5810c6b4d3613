// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_DIFFERENTIAL_OPERATORS_H
#define CGAL_DEFORMABLE_SURFACE_DIFFERENTIAL_OPERATORS_H

/// \file differential_operators.h
/// Discrete differential operators at the vertices of a triangle mesh (Meyer, Desbrun, Schroeder, Barr).

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceOperators

  The discrete curvature quantities at a vertex, all with the package's sign conventions: `normal`
  points outward (for a consistently oriented closed mesh whose faces turn counterclockwise seen
  from outside), `mean_curvature_normal` is `H n = (1/2) Laplace-Beltrami(x)`, so a sphere of
  radius `r` has `mean_curvature = -1/r`.
*/
template <class GeomTraits>
struct Vertex_curvature_3
{
  /// The unit vertex normal (angle-weighted average of the incident face normals).
  typename GeomTraits::Vector_3 normal;
  /// `H n`: half the cotangent Laplace-Beltrami operator of the position, divided by the mixed area.
  typename GeomTraits::Vector_3 mean_curvature_normal;
  /// `H`, the signed length of `mean_curvature_normal` along `normal`.
  double mean_curvature = 0;
  /// `K`, the angle defect divided by the mixed area (`2 pi` for an interior vertex, `pi` for a
  /// boundary vertex, minus the sum of the incident angles).
  double gaussian_curvature = 0;
  /// The mixed Voronoi area of the vertex.
  double area = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Vector>
double vector_length(const Vector& v)
{
  return std::sqrt(CGAL::to_double(v.squared_length()));
}

// cot of the angle between u and v
template <class Vector>
double cotangent(const Vector& u, const Vector& v)
{
  const double dot = CGAL::to_double(u * v);
  const double cross = vector_length(CGAL::cross_product(u, v));
  return cross > 0 ? dot / cross : 0;
}

template <class Vector>
double angle_between(const Vector& u, const Vector& v)
{
  const double dot = CGAL::to_double(u * v);
  const double cross = vector_length(CGAL::cross_product(u, v));
  return std::atan2(cross, dot);
}

} // namespace internal
/// \endcond

/// \cond SKIP_IN_MANUAL
namespace internal {

// The one-ring estimates of Meyer et al. at v, with the boundary term of Green's formula at a boundary vertex.
template <class GT, class TriangleMesh, class VertexPointMap>
Vertex_curvature_3<GT> one_ring_curvature(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                          const TriangleMesh& tm, const VertexPointMap& vpm, bool* is_boundary)
{
  using Vector_3 = typename GT::Vector_3;

  Vertex_curvature_3<GT> out;
  out.normal = CGAL::NULL_VECTOR;
  out.mean_curvature_normal = CGAL::NULL_VECTOR;
  const auto& x = get(vpm, v);
  Vector_3 laplacian = CGAL::NULL_VECTOR; // sum (cot a + cot b)/2 (x_j - x_i) + boundary term
  Vector_3 normal_sum = CGAL::NULL_VECTOR;
  double angle_sum = 0, area = 0;
  bool boundary = false;

  for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
    // h: (p -> v); its face (if any) is (p, v, q) with q = target(next(h))
    if(is_border(h, tm)) {
      boundary = true;
      continue;
    }
    const auto& p = get(vpm, source(h, tm));
    const auto& q = get(vpm, target(next(h, tm), tm));
    const Vector_3 vp = p - x, vq = q - x, pq = q - p;
    const Vector_3 face_normal = CGAL::cross_product(vq, vp); // counterclockwise (p, v, q) seen from outside
    const double twice_area = internal::vector_length(face_normal);
    if(twice_area == 0)
      continue;
    const double angle_v = internal::angle_between(vp, vq);
    angle_sum += angle_v;
    normal_sum = normal_sum + (angle_v / twice_area) * face_normal;
    // cotangents of the angles at p and q, opposite to the edges (v, q) and (v, p)
    const double cot_p = internal::cotangent(Vector_3(x - p), pq);
    const double cot_q = internal::cotangent(Vector_3(x - q), Vector_3(p - q));
    laplacian = laplacian + (0.5 * cot_q) * vp + (0.5 * cot_p) * vq;
    // mixed area
    const double tri_area = 0.5 * twice_area;
    const bool obtuse_v = CGAL::to_double(vp * vq) < 0;
    const bool obtuse_p = CGAL::to_double(Vector_3(x - p) * pq) < 0;
    const bool obtuse_q = CGAL::to_double(Vector_3(x - q) * Vector_3(p - q)) < 0;
    if(obtuse_v)
      area += tri_area / 2;
    else if(obtuse_p || obtuse_q)
      area += tri_area / 4;
    else
      area += (CGAL::to_double(vp.squared_length()) * cot_q + CGAL::to_double(vq.squared_length()) * cot_p) / 8;
    // boundary term: the conormals of the face's edges that lie on the border
    const auto ho = opposite(h, tm);                // (v -> p)
    const auto hn = next(h, tm);                    // (v -> q)
    if(is_border(ho, tm)) {                         // edge (p, v) on the border; face on the side of q
      const double len2 = CGAL::to_double(vp.squared_length());
      const Vector_3 inward = vq - (CGAL::to_double(vq * vp) / len2) * vp;
      const double il = internal::vector_length(inward);
      if(il > 0)
        laplacian = laplacian - (0.5 * std::sqrt(len2) / il) * inward;
    }
    if(is_border(opposite(hn, tm), tm)) {           // edge (v, q) on the border; face on the side of p
      const double len2 = CGAL::to_double(vq.squared_length());
      const Vector_3 inward = vp - (CGAL::to_double(vp * vq) / len2) * vq;
      const double il = internal::vector_length(inward);
      if(il > 0)
        laplacian = laplacian - (0.5 * std::sqrt(len2) / il) * inward;
    }
  }
  const double nl = internal::vector_length(normal_sum);
  if(is_boundary)
    *is_boundary = boundary;
  if(nl == 0 || area == 0)
    return out;
  out.normal = normal_sum / nl;
  out.area = area;
  out.mean_curvature_normal = laplacian / (2 * area);
  out.mean_curvature = CGAL::to_double(out.mean_curvature_normal * out.normal);
  out.gaussian_curvature = ((boundary ? CGAL_PI : 2 * CGAL_PI) - angle_sum) / area;
  if(is_boundary)
    *is_boundary = boundary;
  return out;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceOperators

  Computes the discrete differential quantities at vertex `v` of a triangle mesh, following
  Meyer, Desbrun, Schroeder and Barr, "Discrete differential-geometry operators for triangulated
  2-manifolds" (2003): the cotangent formula for the Laplace-Beltrami operator, the mixed Voronoi
  area (Voronoi area of non-obtuse triangles, half or quarter of the area of obtuse ones) and the
  angle defect.

  At a **boundary vertex** a one-sided ring sees the bending across its border edges only through
  the tilt of its faces, and its angle defect (taken from `pi`) measures the geodesic curvature of
  the border rather than `K`. So there `mean_curvature` and `gaussian_curvature` are extrapolated
  from the interior vertices of its one-ring (their area-weighted mean), and
  `mean_curvature_normal` is `H normal`: a vertex on the rim of a hemisphere gets the sphere's
  curvatures, one on the border of a flat patch gets zero. When no neighbour is interior, the
  one-sided estimate is kept, with the boundary term of Green's formula
  (`sum over the border edges e of (|e| / 2) nu_e`, `nu_e` the outward unit conormal of `e`) added
  to the Laplace-Beltrami sum.

  A vertex whose incident faces all have zero area, or an isolated vertex, gets null vectors and
  zero curvatures.

  \tparam TriangleMesh a model of `FaceGraph` with triangle faces.
  \tparam NamedParameters a sequence of named parameters.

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

  \throws std::invalid_argument if a vertex of the one-ring of `v` has a coordinate that is not finite
  or a face around `v` is not a triangle.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Vertex_curvature_3<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
vertex_curvature(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                 const NamedParameters& np = parameters::default_values())
{
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge()) {
    constexpr const char* where = "vertex_curvature";
    if(!internal::is_finite_point_3(get(vpm, v)))
      internal::throw_invalid_argument(where, "the vertex has a coordinate that is not finite");
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      if(!internal::is_finite_point_3(get(vpm, source(h, tm))))
        internal::throw_invalid_argument(where, "a neighbour of the vertex has a coordinate that is not finite");
      if(!is_border(h, tm) && next(next(next(h, tm), tm), tm) != h)
        internal::throw_invalid_argument(where, "a face around the vertex is not a triangle");
    }
  }
  bool boundary = false;
  Vertex_curvature_3<GT> out = internal::one_ring_curvature<GT>(v, tm, vpm, &boundary);
  if(!boundary || out.area == 0)
    return out;
  // A one-sided ring sees the curvature across its border edges only through the tilted face
  // planes, and its angle defect measures the border's geodesic curvature: extrapolate H and K
  // from the interior vertices of the ring (area-weighted), keep the one-sided normal and area.
  double h = 0, k = 0, w = 0;
  for(auto u : CGAL::vertices_around_target(halfedge(v, tm), tm)) {
    bool u_boundary = false;
    const Vertex_curvature_3<GT> q = internal::one_ring_curvature<GT>(u, tm, vpm, &u_boundary);
    if(u_boundary || q.area == 0)
      continue;
    h += q.area * q.mean_curvature;
    k += q.area * q.gaussian_curvature;
    w += q.area;
  }
  if(w > 0) {
    out.mean_curvature = h / w;
    out.gaussian_curvature = k / w;
    out.mean_curvature_normal = out.mean_curvature * out.normal;
  }
  return out;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The unit vertex normal of `v` (angle-weighted; outward on an outward-oriented mesh); see `vertex_curvature()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3
vertex_normal(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
              const NamedParameters& np = parameters::default_values())
{
  return vertex_curvature(v, tm, np).normal;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The mean-curvature normal `H n = (1/2) Laplace-Beltrami(x)` at `v`; see `vertex_curvature()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3
mean_curvature_normal(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                      const NamedParameters& np = parameters::default_values())
{
  return vertex_curvature(v, tm, np).mean_curvature_normal;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The signed mean curvature `H` at `v` (`-1/r` on a sphere of radius `r`); see `vertex_curvature()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double mean_curvature(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                      const NamedParameters& np = parameters::default_values())
{
  return vertex_curvature(v, tm, np).mean_curvature;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The Gaussian curvature `K` at `v` (`1/r^2` on a sphere of radius `r`); see `vertex_curvature()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double gaussian_curvature(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                          const NamedParameters& np = parameters::default_values())
{
  return vertex_curvature(v, tm, np).gaussian_curvature;
}

/*!
  \ingroup PkgDeformableSurfaceOperators
  The mixed Voronoi area of `v`; see `vertex_curvature()`.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double mixed_voronoi_area(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                          const NamedParameters& np = parameters::default_values())
{
  return vertex_curvature(v, tm, np).area;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
