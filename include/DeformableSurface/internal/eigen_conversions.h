// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: a kernel point or vector (anything with x(), y(), z()) as an Eigen vector in
// double precision, and back.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_EIGEN_CONVERSIONS_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_EIGEN_CONVERSIONS_H

#include <CGAL/number_utils.h>

#include <Eigen/Core>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

// a Point_3 or a Vector_3 of any kernel as an Eigen vector (its coordinates rounded to double)
template <class P>
Eigen::Vector3d to_eigen(const P& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// an Eigen vector as a kernel Point_3 or Vector_3 (`T` names the type: `from_eigen<Point_3>(x)`)
template <class T>
T from_eigen(const Eigen::Vector3d& x)
{
  return T(x.x(), x.y(), x.z());
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
