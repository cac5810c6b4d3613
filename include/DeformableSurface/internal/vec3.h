// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: a point or vector in double precision with the few operations the mesh
// toolkit's inner loops need, independent of the kernel.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_VEC3_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_VEC3_H

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

// a struct (not std::array), so that its operators are found by ADL
struct Vec3
{
  double c[3];
  double& operator[](std::size_t i) { return c[i]; }
  double operator[](std::size_t i) const { return c[i]; }
};
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm3(const Vec3& a) { return std::sqrt(dot3(a, a)); }
inline bool finite3(const Vec3& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

// a kernel point or vector (anything with operator[]) in double precision
template <class P>
Vec3 vec3_of(const P& p)
{
  return {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
