// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_DEFORMABLE_SUPERQUADRIC_H
#define CGAL_DEFORMABLE_SURFACE_DEFORMABLE_SUPERQUADRIC_H

/// \file deformable_superquadric.h
/// Superquadrics with global deformations (tapering, bending) and deformable superquadrics: the
/// dynamic models of Terzopoulos and Metaxas, with local displacements, fitted to points.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/eigen_conversions.h>
#include <DeformableSurface/parametric_surface.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParametric

  The parameters of a `Superquadric_3`, named as in Terzopoulos and Metaxas (1991): the size `a`,
  the aspect ratios `a1, a2, a3` (the semi-axes are `a a1`, `a a2`, `a a3`), the squareness `e1`
  along the latitude and `e2` along the longitude, the tapering `t1, t2` and the bending `b` along
  the model's z axis, and the pose: the centre `c` and the rotation `R`, a unit quaternion.
  The defaults make the unit sphere at the origin.
*/
struct Superquadric_parameters
{
  double a = 1;  ///< the size (> 0)
  double a1 = 1; ///< the aspect ratio along the model's x axis (> 0)
  double a2 = 1; ///< the aspect ratio along the model's y axis (> 0)
  double a3 = 1; ///< the aspect ratio along the model's z axis (> 0)
  double e1 = 1; ///< the squareness along the latitude `v` (the profile in z), in `[0.05, 4]`
  double e2 = 1; ///< the squareness along the longitude `u` (the cross-section in x-y), in `[0.05, 4]`
  double t1 = 0; ///< the tapering of x along z, in `(-1, 1)`
  double t2 = 0; ///< the tapering of y along z, in `(-1, 1)`
  double b = 0;  ///< the bending along z in the x-z plane (dimensionless, any finite value)
  std::array<double, 3> center = {{0, 0, 0}};      ///< the centre `c` (world coordinates)
  std::array<double, 4> rotation = {{1, 0, 0, 0}}; ///< the rotation `R` as a quaternion `(w, x, y, z)` (normalized by `Superquadric_3`)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// sgn(x) |x|^e, with 0 at 0
inline double sq_spow(double x, double e)
{
  if(x == 0)
    return 0.0;
  return x > 0 ? std::pow(x, e) : -std::pow(-x, e);
}

// cos and sin whose values at the multiples of pi / 2 are exactly 0 (so the poles coincide)
inline double sq_snap(double c) { return std::abs(c) < 1e-15 ? 0.0 : c; }

// the cosines and sines of (u, v), v clamped to [-pi/2, pi/2]
struct Sq_trig
{
  double cu, su, cv, sv;
};
inline Sq_trig sq_trig(double u, double v)
{
  v = std::clamp(v, -CGAL_PI / 2, CGAL_PI / 2);
  return Sq_trig{sq_snap(std::cos(u)), sq_snap(std::sin(u)), sq_snap(std::cos(v)), sq_snap(std::sin(v))};
}

// the semi-axis a a_{i+1} along the model's axis i
inline double sq_semi_axis(const Superquadric_parameters& p, int i) { return p.a * (i == 0 ? p.a1 : (i == 1 ? p.a2 : p.a3)); }

inline Eigen::Quaterniond sq_quaternion(const Superquadric_parameters& p)
{
  return Eigen::Quaterniond(p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3]);
}

inline Eigen::Matrix3d sq_rotation_matrix(const Superquadric_parameters& p) { return sq_quaternion(p).toRotationMatrix(); }

inline double& sq_shape_parameter(Superquadric_parameters& p, int k)
{
  switch(k) {
  case 0: return p.a;
  case 1: return p.a1;
  case 2: return p.a2;
  case 3: return p.a3;
  case 4: return p.e1;
  case 5: return p.e2;
  case 6: return p.t1;
  case 7: return p.t2;
  default: return p.b;
  }
}

// the superellipsoid before the global deformations, from the cosines and sines
inline Eigen::Vector3d sq_undeformed(const Superquadric_parameters& p, double cu, double su, double cv, double sv)
{
  const double lat = sq_spow(cv, p.e1);
  return Eigen::Vector3d(p.a * p.a1 * lat * sq_spow(cu, p.e2), p.a * p.a2 * lat * sq_spow(su, p.e2),
                         p.a * p.a3 * sq_spow(sv, p.e1));
}

// tapering then bending: x' = (t1 z / A3 + 1) x, y' = (t2 z / A3 + 1) y, then x_b = x' + b z^2 / A3
inline Eigen::Vector3d sq_deform(const Superquadric_parameters& p, const Eigen::Vector3d& x)
{
  const double A3 = p.a * p.a3, zeta = x.z() / A3;
  return Eigen::Vector3d((p.t1 * zeta + 1) * x.x() + p.b * x.z() * zeta, (p.t2 * zeta + 1) * x.y(), x.z());
}

// d sq_deform / dx at x
inline Eigen::Matrix3d sq_deformation_jacobian(const Superquadric_parameters& p, const Eigen::Vector3d& x)
{
  const double A3 = p.a * p.a3, zeta = x.z() / A3;
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 0) = p.t1 * zeta + 1;
  J(0, 2) = p.t1 * x.x() / A3 + 2 * p.b * zeta;
  J(1, 1) = p.t2 * zeta + 1;
  J(1, 2) = p.t2 * x.y() / A3;
  return J;
}

// the tapering factor 1 + t zeta, held at 1e-12 beyond the apex of the tapering (where it would
// be <= 0; the point is outside anyway, as |z| > A3 there); `clamped` tells which
inline double sq_taper_factor(double t, double zeta, bool& clamped)
{
  const double f = t * zeta + 1;
  clamped = !(f > 1e-12);
  return clamped ? 1e-12 : f;
}

// the inverse of sq_deform (with the tapering factors clamped beyond an apex)
inline Eigen::Vector3d sq_undeform(const Superquadric_parameters& p, const Eigen::Vector3d& X)
{
  const double A3 = p.a * p.a3, zeta = X.z() / A3;
  bool c1, c2;
  const double f1 = sq_taper_factor(p.t1, zeta, c1), f2 = sq_taper_factor(p.t2, zeta, c2);
  return Eigen::Vector3d((X.x() - p.b * X.z() * zeta) / f1, X.y() / f2, X.z());
}

// d sq_undeform / dX at X: the inverse of sq_deformation_jacobian where no tapering factor is
// clamped, and the derivative of the clamped map beyond an apex (the factor is constant there)
inline Eigen::Matrix3d sq_undeform_jacobian(const Superquadric_parameters& p, const Eigen::Vector3d& X)
{
  const double A3 = p.a * p.a3, zeta = X.z() / A3;
  bool c1, c2;
  const double f1 = sq_taper_factor(p.t1, zeta, c1), f2 = sq_taper_factor(p.t2, zeta, c2);
  const double x0 = (X.x() - p.b * X.z() * zeta) / f1, y0 = X.y() / f2;
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 0) = 1 / f1;
  J(0, 2) = -(2 * p.b * zeta + (c1 ? 0.0 : p.t1 * x0 / A3)) / f1;
  J(1, 1) = 1 / f2;
  J(1, 2) = -(c2 ? 0.0 : p.t2 * y0 / A3) / f2;
  return J;
}

inline Eigen::Vector3d sq_shape_point(const Superquadric_parameters& p, double cu, double su, double cv, double sv)
{
  return sq_deform(p, sq_undeformed(p, cu, su, cv, sv));
}

// a direction normal to the undeformed superellipsoid at (u, v) (not normalized; null at the
// cusps of a squareness above 2): (C_v^(2-e1) C_u^(2-e2) / A1, C_v^(2-e1) S_u^(2-e2) / A2, S_v^(2-e1) / A3),
// multiplied through by |C S|^(e-2) where e > 2 so that it stays finite
inline Eigen::Vector3d sq_undeformed_normal(const Superquadric_parameters& p, double cu, double su, double cv, double sv)
{
  auto pair = [](double c, double s, double e, double& pc, double& ps, double& scale) {
    if(e <= 2) {
      pc = sq_spow(c, 2 - e);
      ps = sq_spow(s, 2 - e);
      scale = 1;
    } else {
      pc = (c > 0 ? 1.0 : (c < 0 ? -1.0 : 0.0)) * std::pow(std::abs(s), e - 2);
      ps = (s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0)) * std::pow(std::abs(c), e - 2);
      scale = std::pow(std::abs(c * s), e - 2);
    }
  };
  double lx, ly, m, P, Q, unused;
  pair(cu, su, p.e2, lx, ly, m);
  pair(cv, sv, p.e1, P, Q, unused);
  return Eigen::Vector3d(P * lx / (p.a * p.a1), P * ly / (p.a * p.a2), Q * m / (p.a * p.a3));
}

// the inside-outside function of the undeformed superellipsoid. With m = max(|X|, |Y|) and
// (X, Y) = m (x, y): (|X|^(2/e2) + |Y|^(2/e2))^(e2/e1) = m^(2/e1) g^(e2/e1), g = |x|^(2/e2) + |y|^(2/e2)
// in [1, 2], so that nothing underflows near the axis (nor overflows before the result does)
inline double sq_F0(const Superquadric_parameters& p, const Eigen::Vector3d& x)
{
  const double X = x.x() / (p.a * p.a1), Y = x.y() / (p.a * p.a2), Z = x.z() / (p.a * p.a3);
  const double m = (std::max)(std::abs(X), std::abs(Y));
  double F = std::pow(std::abs(Z), 2 / p.e1);
  if(m > 0) {
    const double g = std::pow(std::abs(X) / m, 2 / p.e2) + std::pow(std::abs(Y) / m, 2 / p.e2);
    F += std::pow(m, 2 / p.e1) * std::pow(g, p.e2 / p.e1);
  }
  return F;
}

// its gradient, normalized as sq_F0: dF/dX = (2/e1) m^(2/e1 - 1) g^(e2/e1 - 1) x^(2/e2 - 1) / A1
// (finite off the axis for every squareness; 0 on it, where F is not differentiable for some)
inline Eigen::Vector3d sq_F0_gradient(const Superquadric_parameters& p, const Eigen::Vector3d& x)
{
  const double A1 = p.a * p.a1, A2 = p.a * p.a2, A3 = p.a * p.a3;
  const double X = x.x() / A1, Y = x.y() / A2, Z = x.z() / A3;
  const double m = (std::max)(std::abs(X), std::abs(Y));
  Eigen::Vector3d out(0, 0, 0);
  if(m > 0) {
    const double xs = X / m, ys = Y / m;
    const double g = std::pow(std::abs(xs), 2 / p.e2) + std::pow(std::abs(ys), 2 / p.e2);
    const double h = (2 / p.e1) * std::pow(m, 2 / p.e1 - 1) * std::pow(g, p.e2 / p.e1 - 1);
    if(xs != 0)
      out.x() = h * sq_spow(xs, 2 / p.e2 - 1) / A1;
    if(ys != 0)
      out.y() = h * sq_spow(ys, 2 / p.e2 - 1) / A2;
  }
  if(Z != 0)
    out.z() = (2 / p.e1) * sq_spow(Z, 2 / p.e1 - 1) / A3;
  return out;
}

// M g without the NaN of inf * 0: g scaled by its largest component first; where g overflowed,
// its direction (+-1 for each infinite component, 0 for the others) mapped by M, times infinity
inline Eigen::Vector3d sq_map_gradient(const Eigen::Matrix3d& M, const Eigen::Vector3d& g)
{
  const double s = g.cwiseAbs().maxCoeff();
  if(!(s > 0))
    return Eigen::Vector3d::Zero();
  if(std::isfinite(s)) {
    const Eigen::Vector3d r = M * (g / s);
    return Eigen::Vector3d(r.x() == 0 ? 0.0 : s * r.x(), r.y() == 0 ? 0.0 : s * r.y(), r.z() == 0 ? 0.0 : s * r.z());
  }
  Eigen::Vector3d d;
  for(int k = 0; k < 3; ++k)
    d[k] = std::isinf(g[k]) ? (g[k] > 0 ? 1.0 : -1.0) : 0.0;
  const Eigen::Vector3d r = M * d;
  const double inf = std::numeric_limits<double>::infinity();
  return Eigen::Vector3d(r.x() == 0 ? 0.0 : (r.x() > 0 ? inf : -inf), r.y() == 0 ? 0.0 : (r.y() > 0 ? inf : -inf),
                         r.z() == 0 ? 0.0 : (r.z() > 0 ? inf : -inf));
}

// the parameters (u, v) of the point of the undeformed superellipsoid on the ray from its centre
// through x (the radial projection)
inline std::pair<double, double> sq_radial_parameters(const Superquadric_parameters& p, const Eigen::Vector3d& x)
{
  Eigen::Vector3d X(x.x() / (p.a * p.a1), x.y() / (p.a * p.a2), x.z() / (p.a * p.a3));
  const double m = X.cwiseAbs().maxCoeff();
  if(!(m > 0) || !std::isfinite(m))
    return {0.0, 0.0};
  X /= m; // the parameters do not depend on the distance along the ray
  const double px = sq_spow(X.x(), 1 / p.e2), py = sq_spow(X.y(), 1 / p.e2);
  const double u = (px == 0 && py == 0) ? 0.0 : std::atan2(py, px);
  const double rho = std::pow(std::pow(std::abs(X.x()), 2 / p.e2) + std::pow(std::abs(X.y()), 2 / p.e2), p.e2 / 2);
  const double v = std::atan2(sq_spow(X.z(), 1 / p.e1), std::pow(rho, 1 / p.e1));
  return {u, v};
}

inline void check_superquadric_parameters(Superquadric_parameters& p, const char* where)
{
  check_positive(p.a, where, "a");
  check_positive(p.a1, where, "a1");
  check_positive(p.a2, where, "a2");
  check_positive(p.a3, where, "a3");
  auto squareness = [&](double e, const char* name) {
    if(!(std::isfinite(e) && e >= 0.05 && e <= 4))
      throw_invalid_argument(where, std::string("parameter '") + name + "' must be in [0.05, 4] (got " +
                                      std::to_string(e) + ")");
  };
  squareness(p.e1, "e1");
  squareness(p.e2, "e2");
  auto taper = [&](double t, const char* name) {
    if(!(std::isfinite(t) && t > -1 && t < 1))
      throw_invalid_argument(where, std::string("parameter '") + name + "' must be in (-1, 1) (got " +
                                      std::to_string(t) + ")");
  };
  taper(p.t1, "t1");
  taper(p.t2, "t2");
  if(!std::isfinite(p.b))
    throw_invalid_argument(where, "parameter 'b' must be finite");
  for(double c : p.center)
    if(!std::isfinite(c))
      throw_invalid_argument(where, "parameter 'center' must be finite");
  double n2 = 0;
  for(double q : p.rotation) {
    if(!std::isfinite(q))
      throw_invalid_argument(where, "parameter 'rotation' must be finite");
    n2 += q * q;
  }
  if(!(n2 > 1e-200))
    throw_invalid_argument(where, "parameter 'rotation' must be a non-null quaternion");
  const double n = std::sqrt(n2);
  for(double& q : p.rotation)
    q /= n;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceParametric

  A superquadric (Barr's superellipsoid) with the global deformations of Terzopoulos and Metaxas,
  "Dynamic 3D models with local and global deformations: deformable superquadrics", IEEE PAMI 13(7),
  1991. With `sgn(x) |x|^e` written `x^e`, `C_w = cos w`, `S_w = sin w`, the longitude
  `u` in `[-pi, pi)` and the latitude `v` in `[-pi/2, pi/2]`, the model-frame surface is
  - the superellipsoid `e(u, v) = a (a1 C_v^e1 C_u^e2, a2 C_v^e1 S_u^e2, a3 S_v^e1)`;
  - tapered along z: `x' = (t1 z / (a a3) + 1) x`, `y' = (t2 z / (a a3) + 1) y`, `z' = z`;
  - bent along z in the x-z plane: `x_b = x' + b z^2 / (a a3)`, `y_b = y'`, `z_b = z` (a
    parabolic bend: the ends `z = +-a a3` of the axis move by `b a a3` along x; it shifts every
    slice `z = const` along x, so it keeps the volume);

  and the surface is `s(u, v) = c + R (x_b, y_b, z_b)`. With `e1 = e2 = 1` and no deformation it is
  the ellipsoid with semi-axes `a a1, a a2, a a3` (a quadric); `e -> 0` makes it square (a box
  when both are small, a cylinder for a small `e1` and `e2 = 1`), `e1 = e2 = 2` makes it the
  octahedron `|x| / (a a1) + |y| / (a a2) + |z| / (a a3) = 1` (flat faces, sharp edges), and `e > 2`
  pinches it (its normal is undefined on the cusps).

  The inside-outside function is `F(x) = ((X / (a a1))^(2/e2) + (Y / (a a2))^(2/e2))^(e2/e1) + (Z / (a a3))^(2/e1)`
  with `(X, Y, Z)` the point in the undeformed model frame: `R^T (x - c)` with the bending and
  the tapering inverted exactly (both are invertible for `|t| < 1` where `|z| < a a3 / |t|`; beyond
  that apex of a tapering, outside the surface, the tapering factor `1 + t z / (a a3)` is held at
  `1e-12`). `F < 1` inside, `F = 1` on and `F > 1` outside the deformed surface.

  \tparam GeomTraits a model of `Kernel`.

  \cgalModels `ParametricSurface_3`
*/
template <class GeomTraits>
class Superquadric_3
{
public:
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  using Parameters = Superquadric_parameters;     ///< the parameters

  /*!
    The superquadric of `parameters` (its quaternion is normalized).
    \throws std::invalid_argument unless `a, a1, a2, a3 > 0`, `e1, e2` in `[0.05, 4]`,
    `t1, t2` in `(-1, 1)`, and every value finite, with a non-null quaternion (the message names the parameter).
  */
  explicit Superquadric_3(const Parameters& parameters = Parameters()) : p_(parameters)
  {
    internal::check_superquadric_parameters(p_, "Superquadric_3");
    R_ = internal::sq_rotation_matrix(p_);
  }

  /// The parameters (with the normalized quaternion).
  const Parameters& parameters() const { return p_; }
  /// The centre `c`.
  Point_3 center() const { return Point_3(p_.center[0], p_.center[1], p_.center[2]); }
  /// The rotation `R` as a unit quaternion `(w, x, y, z)`.
  const std::array<double, 4>& rotation() const { return p_.rotation; }
  /// The rotation `R` as a matrix.
  const Eigen::Matrix3d& rotation_matrix() const { return R_; }
  /// The direction of the model's axis `i` (0: x, 1: y, 2: z) in world coordinates: column `i` of `R`.
  Vector_3 axis(int i) const { return Vector_3(R_(0, i), R_(1, i), R_(2, i)); }
  /// The semi-axis `a a_{i+1}` along the model's axis `i` (0, 1, 2).
  double semi_axis(int i) const { return internal::sq_semi_axis(p_, i); }
  /// Whether it is an ellipsoid (a quadric): `e1 = e2 = 1`, no tapering, no bending.
  bool is_ellipsoid() const { return p_.e1 == 1 && p_.e2 == 1 && p_.t1 == 0 && p_.t2 == 0 && p_.b == 0; }

  /// The point `(x_b, y_b, z_b)` at `(u, v)` in the model frame (deformed, before the pose).
  Point_3 model_point(double u, double v) const
  {
    return internal::from_eigen<Point_3>(model(u, v));
  }

  /// The point `s(u, v)` (`u` is periodic, `v` is clamped to `[-pi/2, pi/2]`).
  Point_3 point(double u, double v) const
  {
    return internal::from_eigen<Point_3>(world(model(u, v)));
  }

  /*!
    The outward unit normal at `(u, v)`: the analytic normal of the superellipsoid mapped by the
    inverse transpose of the Jacobian of the deformations, then rotated. It is the null vector
    where the surface has no normal (on the cusps of a squareness above 2).
  */
  Vector_3 normal(double u, double v) const
  {
    const internal::Sq_trig t = internal::sq_trig(u, v);
    const Eigen::Vector3d x0 = internal::sq_undeformed(p_, t.cu, t.su, t.cv, t.sv);
    const Eigen::Vector3d n0 = internal::sq_undeformed_normal(p_, t.cu, t.su, t.cv, t.sv);
    Eigen::Vector3d n = R_ * internal::sq_deformation_jacobian(p_, x0).transpose().inverse() * n0;
    const double l = n.norm();
    if(!(l > 0) || !std::isfinite(l))
      return CGAL::NULL_VECTOR;
    return internal::from_eigen<Vector_3>(n / l);
  }

  /// `p` in the undeformed model frame: `R^T (p - c)` with the bending and the tapering inverted.
  Point_3 to_model_frame(const Point_3& p) const
  {
    return internal::from_eigen<Point_3>(internal::sq_undeform(p_, local(p)));
  }

  /// The inside-outside function `F(p)`: `< 1` inside, `1` on the surface, `> 1` outside.
  double inside_outside_function(const Point_3& p) const
  {
    return internal::sq_F0(p_, internal::sq_undeform(p_, local(p)));
  }

  /*!
    The gradient of `F` at `p` (world coordinates): the gradient of `F` in the undeformed frame
    mapped by `R U^T`, `U` the Jacobian of the inverse deformations (`J^-1`, `J` the Jacobian of the
    deformations; beyond the apex of a tapering, the Jacobian of the clamped inverse, so that it
    is the gradient of `inside_outside_function()` everywhere). On the model's z axis, where `F`
    is not differentiable for some squareness, the components across the axis are 0. It is finite
    wherever `F` is (near the axis too); where the powers overflow (far outside, for a small
    squareness) its components are infinite, never NaN.
  */
  Vector_3 inside_outside_gradient(const Point_3& p) const
  {
    const Eigen::Vector3d X = local(p), x0 = internal::sq_undeform(p_, X);
    const Eigen::Matrix3d M = R_ * internal::sq_undeform_jacobian(p_, X).transpose();
    return internal::from_eigen<Vector_3>(internal::sq_map_gradient(M, internal::sq_F0_gradient(p_, x0)));
  }

  /*!
    The enclosed volume: `A1 A2 A3 S(e2) e1 (B(e1/2, e1 + 1) + t1 t2 B(3 e1/2, e1 + 1))` with
    `A_i = a a_i`, `B` the Beta function and `S(e) = 4 Gamma(1 + e/2)^2 / Gamma(1 + e)` the area of the
    unit superellipse (the bending keeps the volume; the tapering scales each slice).
  */
  double volume() const
  {
    auto beta = [](double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); };
    const double S = 4 * std::exp(2 * std::lgamma(1 + p_.e2 / 2) - std::lgamma(1 + p_.e2));
    return semi_axis(0) * semi_axis(1) * semi_axis(2) * S * p_.e1 *
           (beta(p_.e1 / 2, p_.e1 + 1) + p_.t1 * p_.t2 * beta(1.5 * p_.e1, p_.e1 + 1));
  }

  /// The domain of `u`, `[-pi, pi]` (periodic).
  std::pair<double, double> domain_u() const { return {-CGAL_PI, CGAL_PI}; }
  /// The domain of `v`, `[-pi/2, pi/2]` (the poles at its ends).
  std::pair<double, double> domain_v() const { return {-CGAL_PI / 2, CGAL_PI / 2}; }
  /// `true`: the surface closes along `u`.
  bool is_periodic_u() const { return true; }
  /// `false`: `v` runs from pole to pole.
  bool is_periodic_v() const { return false; }

  /*!
    Tessellates the surface into `tm` (cleared first) with `tessellate_parametric_surface()`: a
    closed mesh (the poles collapse to one vertex each). Returns the number of faces.
    \throws std::invalid_argument as `tessellate_parametric_surface()`: if a resolution is too low for a closed mesh (below 3 around, below 2 between the poles).
  */
  template <class TriangleMesh>
  std::size_t tessellate(TriangleMesh& tm, std::size_t resolution_u = 64, std::size_t resolution_v = 32) const
  {
    return tessellate_parametric_surface(*this, tm, resolution_u, resolution_v);
  }

private:
  Eigen::Vector3d model(double u, double v) const
  {
    const internal::Sq_trig t = internal::sq_trig(u, v);
    return internal::sq_shape_point(p_, t.cu, t.su, t.cv, t.sv);
  }
  Eigen::Vector3d world(const Eigen::Vector3d& x) const
  {
    return R_ * x + Eigen::Vector3d(p_.center[0], p_.center[1], p_.center[2]);
  }
  Eigen::Vector3d local(const Point_3& p) const
  {
    return R_.transpose() * (internal::to_eigen(p) - Eigen::Vector3d(p_.center[0], p_.center[1], p_.center[2]));
  }

  Parameters p_;
  Eigen::Matrix3d R_;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  The parameters of a `Deformable_superquadric_3`. The energy of the model is
  `E = (1 / 2N) sum_j |p_j - x_j|^2 + E_local`: the `N` data points `p_j` pulled by springs of
  stiffness `1 / N` to their closest model points `x_j`, and the stiffness of the local displacements
  `E_local = 1/2 (membrane_weight / n_e) sum_edges |d_a - d_b|^2 + 1/2 (thin_plate_weight / n) sum_nodes |L d|^2 + 1/2 (displacement_weight / n) sum_nodes |d|^2`
  over the `n` nodes and `n_e` edges of the grid, `L` the umbrella operator (the mean of the
  neighbours minus the node): a membrane, a thin plate and a weak spring to the global shape.
*/
struct Deformable_superquadric_parameters
{
  /// The nodes of the grid of local displacements along the longitude `u` (at least 3; with
  /// `resolution_v`, at most 2^20 nodes).
  std::size_t resolution_u = 32;
  /// The intervals of the grid along the latitude `v` (at least 2; the two pole rows are one node each).
  std::size_t resolution_v = 16;
  /// Whether the local displacements are degrees of freedom (else only the global parameters move).
  bool local_deformation = false;
  /// Whether the tapering `t1, t2` is a degree of freedom (else it keeps its start value).
  bool tapering = true;
  /// Whether the bending `b` is a degree of freedom (else it keeps its start value).
  bool bending = true;
  /// The membrane weight of the local displacements (per grid edge).
  double membrane_weight = 0.1;
  /// The thin-plate weight of the local displacements (per node).
  double thin_plate_weight = 0.1;
  /// The weight of the spring of every local displacement to 0 (per node; it removes the drift
  /// of the displacements along the global degrees of freedom).
  double displacement_weight = 0.01;
  /// The start time step `dt` of the implicit Euler steps `(D + dt (K + H)) dq = dt (f_q - K q)`, in
  /// units of each degree of freedom's relaxation time (the damping is `D = diag(K + H)`); it
  /// adapts during a run (and restarts from this value at `set_superquadric()`).
  double time_step = 100;
  /// The smallest squareness `e1, e2` the dynamics reach (at least 0.05).
  double minimum_squareness = 0.1;
  /// The largest squareness `e1, e2` the dynamics reach (at most 4). The default 2 (the
  /// octahedron) keeps the model convex; raise it (up to 4) to reach pinched shapes.
  double maximum_squareness = 2;
  /// The largest `|t1|, |t2|` the dynamics reach (below 1).
  double maximum_tapering = 0.9;
  /// `run()` stops when a step lowers the energy by less than this fraction of it.
  double convergence_tolerance = 1e-5;
  /// The Gauss-Newton iterations of the closest-point search of each data point.
  std::size_t closest_point_iterations = 6;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  What one `Deformable_superquadric_3::step()` did.
*/
struct Deformable_superquadric_step
{
  double previous_energy = 0; ///< the energy before the step
  double energy = 0;          ///< the energy after the step (the previous one if it was rejected)
  double rms_distance = 0;    ///< the root mean square distance of the data points to the model after the step
  double max_distance = 0;    ///< the largest distance of a data point to the model after the step
  double time_step = 0;       ///< the time step of the accepted trial (or of the last one tried)
  std::size_t trials = 0;     ///< the time steps tried (each rejected one was a quarter of the previous one)
  bool accepted = false;      ///< whether a trial lowered the energy (else the model did not move)
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  What `Deformable_superquadric_3::run()` did.
*/
struct Deformable_superquadric_run
{
  std::size_t steps = 0;   ///< steps taken
  bool converged = false;  ///< the last step lowered the energy by less than the tolerance, or no time step lowered it
  bool cancelled = false;  ///< the visitor stopped the run
  double energy = 0;       ///< the energy at the end
  double rms_distance = 0; ///< the root mean square distance of the data points to the model at the end
  double max_distance = 0; ///< the largest distance of a data point to the model at the end
  double seconds = 0;      ///< wall-clock time
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  A deformable superquadric (Terzopoulos and Metaxas, 1991): the global shape of a
  `Superquadric_3` plus local displacements `d(u, v)` on a grid over the parameter domain,
  `x(u, v) = c + R (s(u, v; q_s) + d(u, v))`, `d` the bilinear interpolation of the node
  displacements (the `resolution_u x (resolution_v - 1)` inner nodes and one node per pole, so
  the surface stays closed). The generalized coordinates are
  `q = (q_g, q_d)`: the 15 global ones `q_g = (c_x, c_y, c_z, theta_x, theta_y, theta_z, a, a1, a2, a3, e1, e2, t1, t2, b)`,
  `theta` a rotation vector of an increment to the rotation (`R <- exp([theta]_x) R`), and the
  three coordinates of every node's displacement (model frame).

  \b Jacobian. `L = dx/dq` at `(u, v)`: the identity for `c`, `-[R (s + d)]_x` for `theta`,
  `R ds/dq_s` by central differences for the shape `q_s = (a, a1, ..., b)`, and `R` times the
  bilinear weight of each node for `q_d` (`global_jacobian()` returns the global part).

  \b Forces. Every data point `p_j` is tied by a spring to its closest point `x_j = x(u_j, v_j)`
  on the model (a Gauss-Newton search in `(u, v)` started from the better of the point's last
  parameters and its radial projection on the global shape). The spring's force
  `f_j = (p_j - x_j) / N` acts on the model at `x_j`; the generalized force is
  `f_q = sum_j L_j^T f_j` (`generalized_force()`). The stiffness `K` acts on the local
  displacements (`Deformable_superquadric_parameters` gives the energy).

  \b Dynamics. The first-order Lagrangian equations `D dq/dt + K q = f_q` (the massless limit
  Terzopoulos and Metaxas use for fitting), integrated by linearized implicit Euler steps
  `(D + dt (K + H)) dq = dt (f_q - K q)`, with `H = sum_j L_j^T n_j n_j^T L_j / N` the
  stiffness of the springs along the surface normal `n_j` (the closest-point springs pull along
  the normal; the step takes the normal component of each spring force, which is all of it at a
  true closest point) and the damping `D = diag(K + H)` (each degree of freedom relaxes in unit time;
  a floor of `1e-12` times the largest diagonal keeps the system definite). The system is solved
  with the dimensionless global coordinates (the rotation, the aspect ratios, the squareness, the
  tapering and the bending) multiplied by the size of the data (the diagonal of its bounding box),
  so that every degree of freedom is a length and a fit does not depend on the scale of the data.
  The time step adapts: a step that does not lower the energy is retried with `dt / 4`, an accepted
  one lets the next be `2 dt` (so a run turns into Gauss-Newton steps near a fit). After every step
  the squareness, the tapering and the sizes are clamped to their ranges, and `a` takes the
  geometric mean of `a a1, a a2, a a3` (so `a1 a2 a3 = 1`; the shape does not change).

  \tparam GeomTraits a model of `Kernel`.

  \cgalModels `ParametricSurface_3`
*/
template <class GeomTraits>
class Deformable_superquadric_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                      ///< the kernel
  using FT = typename GeomTraits::FT;                  ///< the number type
  using Point_3 = typename GeomTraits::Point_3;        ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3;      ///< the vector type
  using Superquadric = Superquadric_3<GeomTraits>;     ///< the global shape
  using Parameters = Deformable_superquadric_parameters; ///< the parameters
  using Global_jacobian = Eigen::Matrix<double, 3, 15>;  ///< `dx/dq_g` at a point
  /// @}

  /// The number of global degrees of freedom.
  static constexpr std::size_t number_of_global_dofs = 15;

  /*!
    The model with the global shape `initial` (its squareness and tapering clamped to the ranges of
    `parameters`), no local displacement and no data.
    \throws std::invalid_argument if a parameter is out of range (the message names it).
  */
  explicit Deformable_superquadric_3(const Superquadric& initial = Superquadric(), const Parameters& parameters = Parameters())
    : prm_(parameters), p_(initial.parameters())
  {
    constexpr const char* where = "Deformable_superquadric_3";
    if(prm_.resolution_u < 3)
      internal::throw_invalid_argument(where, "parameter 'resolution_u' must be at least 3");
    if(prm_.resolution_v < 2)
      internal::throw_invalid_argument(where, "parameter 'resolution_v' must be at least 2");
    if(double(prm_.resolution_u) * double(prm_.resolution_v) > double(std::size_t(1) << 20))
      internal::throw_invalid_argument(where, "parameters 'resolution_u' and 'resolution_v' give more than 2^20 nodes");
    internal::check_non_negative(prm_.membrane_weight, where, "membrane_weight");
    internal::check_non_negative(prm_.thin_plate_weight, where, "thin_plate_weight");
    internal::check_non_negative(prm_.displacement_weight, where, "displacement_weight");
    internal::check_positive(prm_.time_step, where, "time_step");
    internal::check_non_negative(prm_.convergence_tolerance, where, "convergence_tolerance");
    if(!(prm_.minimum_squareness >= 0.05 && prm_.maximum_squareness <= 4 &&
         prm_.minimum_squareness < prm_.maximum_squareness))
      internal::throw_invalid_argument(where, "parameters 'minimum_squareness' and 'maximum_squareness' must satisfy "
                                              "0.05 <= minimum_squareness < maximum_squareness <= 4");
    if(!(prm_.maximum_tapering >= 0 && prm_.maximum_tapering < 1))
      internal::throw_invalid_argument(where, "parameter 'maximum_tapering' must be in [0, 1)");
    if(prm_.closest_point_iterations < 1)
      internal::throw_invalid_argument(where, "parameter 'closest_point_iterations' must be at least 1");
    nu_ = prm_.resolution_u;
    nv_ = prm_.resolution_v;
    d_.assign(number_of_nodes(), Eigen::Vector3d::Zero());
    scale_ = std::cbrt(internal::sq_semi_axis(p_, 0) * internal::sq_semi_axis(p_, 1) * internal::sq_semi_axis(p_, 2));
    clamp(p_);
    dt_ = prm_.time_step;
    build_stiffness();
  }

  /// \name Data
  /// @{

  /*!
    Sets the data points (copied) that the springs pull the model to, and finds their closest points.
    \tparam PointRange a range of `Point_3`.
    \throws std::invalid_argument if a point is not finite or there is no point.
  */
  template <class PointRange>
  void set_data(const PointRange& points)
  {
    std::vector<Eigen::Vector3d> data;
    for(const auto& p : points) {
      if(!internal::is_finite_point_3(p))
        internal::throw_invalid_argument("Deformable_superquadric_3::set_data", "point " + std::to_string(data.size()) +
                                                                                  " has a coordinate that is not finite");
      data.push_back(internal::to_eigen(p));
    }
    if(data.empty())
      internal::throw_invalid_argument("Deformable_superquadric_3::set_data", "there must be at least one point");
    data_ = std::move(data);
    Eigen::Vector3d lo = data_[0], hi = data_[0];
    for(const auto& x : data_) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    scale_ = (std::max)((hi - lo).norm(), 1e-300);
    match_.assign(data_.size(), Match());
    for(std::size_t j = 0; j < data_.size(); ++j)
      match_[j].u = match_[j].v = std::numeric_limits<double>::quiet_NaN();
    update_matches(p_, d_, match_);
    energy_ = energy_of(d_, match_);
  }

  /// The number of data points.
  std::size_t number_of_data_points() const { return data_.size(); }
  /// The closest model point of data point `j`.
  Point_3 closest_point(std::size_t j) const
  {
    return internal::from_eigen<Point_3>(to_world(p_, match_.at(j).x));
  }
  /// The parameters `(u, v)` of the closest model point of data point `j`.
  std::pair<double, double> closest_point_parameters(std::size_t j) const { return {match_.at(j).u, match_.at(j).v}; }
  /// @}

  /// \name State
  /// @{

  /// The parameters.
  const Parameters& parameters() const { return prm_; }
  /// Turns the local displacements into degrees of freedom (`true`) or freezes them (`false`; they are kept).
  void set_local_deformation(bool on) { prm_.local_deformation = on; }
  /// Whether the local displacements are degrees of freedom.
  bool has_local_deformation() const { return prm_.local_deformation; }
  /// The global shape (without the local displacements).
  Superquadric superquadric() const { return Superquadric(p_); }
  /// The global parameters.
  const Superquadric_parameters& global_parameters() const { return p_; }
  /// Replaces the global shape (its squareness and tapering clamped to the ranges of the
  /// parameters), keeps the local displacements, restarts the time step from `time_step`, and
  /// finds the closest points again.
  void set_superquadric(const Superquadric& s)
  {
    p_ = s.parameters();
    clamp(p_);
    dt_ = prm_.time_step;
    if(!data_.empty()) {
      update_matches(p_, d_, match_);
      energy_ = energy_of(d_, match_);
    }
  }
  /// The global generalized coordinates `q_g` (the rotation as the rotation vector of `R`).
  Eigen::Matrix<double, 15, 1> global_coordinates() const
  {
    Eigen::Matrix<double, 15, 1> q;
    const Eigen::AngleAxisd aa(internal::sq_quaternion(p_));
    const Eigen::Vector3d theta = aa.angle() * aa.axis();
    for(int k = 0; k < 3; ++k) {
      q[k] = p_.center[std::size_t(k)];
      q[3 + k] = theta[k];
    }
    Superquadric_parameters p = p_;
    for(int k = 0; k < 9; ++k)
      q[6 + k] = internal::sq_shape_parameter(p, k);
    return q;
  }
  /// The number of nodes of the grid: `resolution_u (resolution_v - 1) + 2`.
  std::size_t number_of_nodes() const { return nu_ * (nv_ - 1) + 2; }
  /// The node at grid position `(i, j)`, `i` in `[0, resolution_u)` along `u`, `j` in `[0, resolution_v]` along `v` (0 and `resolution_v` are the poles).
  std::size_t node(std::size_t i, std::size_t j) const
  {
    if(j == 0)
      return 0;
    if(j >= nv_)
      return number_of_nodes() - 1;
    return 1 + (j - 1) * nu_ + (i % nu_);
  }
  /// The local displacement of node `k` (model frame).
  Vector_3 displacement(std::size_t k) const
  {
    return internal::from_eigen<Vector_3>(d_.at(k));
  }
  /// The energy `E` (data springs and local stiffness) at the current state.
  double energy() const { return energy_; }
  /// The root mean square distance of the data points to the model.
  double rms_distance() const { return distance_stats(match_).first; }
  /// The largest distance of a data point to the model.
  double max_distance() const { return distance_stats(match_).second; }
  /// @}

  /// \name Surface (a model of `ParametricSurface_3`)
  /// @{

  /// The point `x(u, v) = c + R (s(u, v) + d(u, v))`.
  Point_3 point(double u, double v) const
  {
    return internal::from_eigen<Point_3>(to_world(p_, model_point(p_, d_, u, v)));
  }
  /// The domain of `u`, `[-pi, pi]` (periodic).
  std::pair<double, double> domain_u() const { return {-CGAL_PI, CGAL_PI}; }
  /// The domain of `v`, `[-pi/2, pi/2]`.
  std::pair<double, double> domain_v() const { return {-CGAL_PI / 2, CGAL_PI / 2}; }
  /// `true`.
  bool is_periodic_u() const { return true; }
  /// `false`.
  bool is_periodic_v() const { return false; }

  /*!
    The deformed grid as a closed triangle mesh in `tm` (cleared first; its vertices are the
    nodes, each pole one vertex), by `tessellate_parametric_surface()`. Returns the number of faces.
  */
  template <class TriangleMesh>
  std::size_t mesh(TriangleMesh& tm) const
  {
    return tessellate_parametric_surface(*this, tm, nu_, nv_);
  }
  /// @}

  /// \name Dynamics
  /// @{

  /// The Jacobian `dx/dq_g` (3 x 15, world coordinates) of the model point at `(u, v)`.
  Global_jacobian global_jacobian(double u, double v) const
  {
    return jacobian(p_, d_, u, v, internal::sq_trig(u, v));
  }

  /*!
    The generalized force `f_q = sum_j L_j^T f_j` of the data springs at the current closest points:
    the 15 global components, followed (when the local displacements are degrees of freedom) by
    three per node.
  */
  Eigen::VectorXd generalized_force() const
  {
    const std::size_t n = 15 + (prm_.local_deformation ? 3 * number_of_nodes() : 0);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(Eigen::Index(n));
    const Eigen::Matrix3d R = internal::sq_rotation_matrix(p_);
    const double w = 1.0 / double((std::max)(data_.size(), std::size_t(1)));
    for(std::size_t j = 0; j < data_.size(); ++j) {
      const Match& m = match_[j];
      const Eigen::Vector3d fj = w * (data_[j] - to_world(p_, m.x));
      f.head<15>() += jacobian(p_, d_, m.u, m.v, internal::sq_trig(m.u, m.v)).transpose() * fj;
      if(prm_.local_deformation) {
        std::array<std::size_t, 4> nodes;
        std::array<double, 4> weights;
        cell(m.u, m.v, nodes, weights);
        for(int c = 0; c < 4; ++c)
          f.segment<3>(Eigen::Index(15 + 3 * nodes[std::size_t(c)])) += weights[std::size_t(c)] * (R.transpose() * fj);
      }
    }
    return f;
  }

  /*!
    One implicit Euler step of the dynamics (see the class description).
    \throws std::invalid_argument if there is no data.
  */
  Deformable_superquadric_step step()
  {
    if(data_.empty())
      internal::throw_invalid_argument("Deformable_superquadric_3::step", "there is no data (call set_data())");
    Deformable_superquadric_step out;
    out.previous_energy = energy_;
    const bool local = prm_.local_deformation;
    const std::size_t M = number_of_nodes();
    const std::size_t n = 15 + (local ? 3 * M : 0);
    const double w = 1.0 / double(data_.size());
    const Eigen::Matrix3d R = internal::sq_rotation_matrix(p_);
    // The system is solved for the global degrees of freedom in units of length, q_k unit_k:
    // the centre and the size a are lengths (unit 1), the rotation, the aspect ratios, the
    // squareness, the tapering and the bending are dimensionless (unit scale_, the size of the
    // data). Then every entry of H is dimensionless, and the floor of the diagonal below does not
    // depend on the scale of the data (the local displacements are lengths already).
    Eigen::Matrix<double, 15, 1> unit = Eigen::Matrix<double, 15, 1>::Constant(scale_);
    unit.head<3>().setOnes();
    unit[6] = 1;

    // the linearized system: H = sum J^T J / N (J = n^T L), g = f_q along the normals - K q
    Eigen::Matrix<double, 15, 15> Hgg = Eigen::Matrix<double, 15, 15>::Zero();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(Eigen::Index(n));
    Eigen::MatrixXd Hgl;
    std::vector<Eigen::Triplet<double> > triplets;
    if(local) {
      Hgl = Eigen::MatrixXd::Zero(15, Eigen::Index(3 * M));
      triplets.reserve(data_.size() * 144 + 9 * std::size_t(K_.nonZeros()));
    }
    for(std::size_t j = 0; j < data_.size(); ++j) {
      const Match& m = match_[j];
      const Eigen::Vector3d nw = R * m.n;
      const double r = nw.dot(data_[j] - to_world(p_, m.x));
      // in units of length: the columns of the dimensionless degrees of freedom divided by scale_
      const Eigen::Matrix<double, 15, 1> Jg =
        unit.cwiseInverse().cwiseProduct(jacobian(p_, d_, m.u, m.v, internal::sq_trig(m.u, m.v)).transpose() * nw);
      Hgg += w * Jg * Jg.transpose();
      g.head<15>() += w * r * Jg;
      if(local) {
        std::array<std::size_t, 4> nodes;
        std::array<double, 4> weights;
        cell(m.u, m.v, nodes, weights);
        for(int a = 0; a < 4; ++a) {
          const std::size_t na = nodes[std::size_t(a)];
          const double wa = weights[std::size_t(a)];
          if(wa == 0)
            continue;
          const Eigen::Vector3d Ja = wa * m.n; // d(n^T x)/d(d_a) = w_a n^T R, and n^T R = m.n^T
          g.segment<3>(Eigen::Index(15 + 3 * na)) += w * r * Ja;
          Hgl.block<15, 3>(0, Eigen::Index(3 * na)) += w * Jg * Ja.transpose();
          for(int b = 0; b < 4; ++b) {
            const std::size_t nb = nodes[std::size_t(b)];
            const double wb = weights[std::size_t(b)];
            if(wb == 0)
              continue;
            const Eigen::Matrix3d blk = w * wa * wb * m.n * m.n.transpose();
            for(int x = 0; x < 3; ++x)
              for(int y = 0; y < 3; ++y)
                triplets.emplace_back(int(3 * na + std::size_t(x)), int(3 * nb + std::size_t(y)), blk(x, y));
          }
        }
      }
    }
    std::array<bool, 15> frozen{};
    frozen[12] = frozen[13] = !prm_.tapering;
    frozen[14] = !prm_.bending;
    if(local) {
      // - K d
      for(int c = 0; c < 3; ++c) {
        Eigen::VectorXd dc(static_cast<Eigen::Index>(M));
        for(std::size_t k = 0; k < M; ++k)
          dc[Eigen::Index(k)] = d_[k][c];
        const Eigen::VectorXd Kd = K_ * dc;
        for(std::size_t k = 0; k < M; ++k)
          g[Eigen::Index(15 + 3 * k + std::size_t(c))] -= Kd[Eigen::Index(k)];
      }
      for(int k = 0; k < K_.outerSize(); ++k)
        for(Eigen::SparseMatrix<double>::InnerIterator it(K_, k); it; ++it)
          for(int c = 0; c < 3; ++c)
            triplets.emplace_back(int(3 * std::size_t(it.row()) + std::size_t(c)), int(3 * std::size_t(it.col()) + std::size_t(c)),
                                  it.value());
    }
    for(int k = 0; k < 15; ++k)
      if(frozen[std::size_t(k)]) {
        g[k] = 0;
        if(local)
          Hgl.row(k).setZero();
      }

    // the local block is sparse (a grid); the global one couples to every node and is
    // eliminated by its Schur complement
    Eigen::SparseMatrix<double> Hll;
    Eigen::VectorXd diag_l;
    const Eigen::Matrix<double, 15, 1> diag_g = Hgg.diagonal();
    double max_diag = diag_g.maxCoeff();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver;
    if(local) {
      Hll.resize(Eigen::Index(3 * M), Eigen::Index(3 * M));
      Hll.setFromTriplets(triplets.begin(), triplets.end());
      diag_l = Hll.diagonal();
      max_diag = (std::max)(max_diag, diag_l.maxCoeff());
      solver.analyzePattern(Hll); // the trials change the diagonal only
    }
    const double floor_diag = 1e-12 * (std::max)(max_diag, 1e-300);

    Superquadric_parameters trial_p;
    std::vector<Eigen::Vector3d> trial_d;
    std::vector<Match> trial_match;
    for(out.trials = 1; out.trials <= 12; ++out.trials) {
      out.time_step = dt_;
      const double mu = 1.0 / dt_;
      Eigen::Matrix<double, 15, 15> Agg = Hgg;
      for(int k = 0; k < 15; ++k) {
        if(frozen[std::size_t(k)]) {
          Agg.row(k).setZero();
          Agg.col(k).setZero();
          Agg(k, k) = 1;
        } else {
          Agg(k, k) = diag_g[k] * (1 + mu) + floor_diag;
        }
      }
      Eigen::VectorXd dq = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
      if(local) {
        Eigen::SparseMatrix<double> All = Hll;
        for(Eigen::Index k = 0; k < All.rows(); ++k)
          All.coeffRef(k, k) = diag_l[k] * (1 + mu) + floor_diag;
        solver.factorize(All);
        if(solver.info() != Eigen::Success) {
          dt_ = (std::max)(dt_ / 4, 1e-12);
          continue;
        }
        const Eigen::MatrixXd Y = solver.solve(Eigen::MatrixXd(Hgl.transpose())); // All^-1 Hlg
        const Eigen::VectorXd z = solver.solve(Eigen::VectorXd(g.tail(Eigen::Index(3 * M))));
        const Eigen::Matrix<double, 15, 15> S = Agg - Hgl * Y;
        const Eigen::Matrix<double, 15, 1> dg = S.ldlt().solve(g.head<15>() - Hgl * z);
        dq.head<15>() = dg;
        dq.tail(Eigen::Index(3 * M)) = z - Y * dg;
      } else {
        dq = Agg.ldlt().solve(g.head<15>());
      }
      dq.head<15>() = dq.head<15>().cwiseQuotient(unit); // back to the units of the coordinates
      if(!dq.allFinite()) {
        dt_ /= 4;
        continue;
      }
      trial_p = p_;
      trial_d = d_;
      apply(dq, trial_p, trial_d);
      trial_match = match_;
      update_matches(trial_p, trial_d, trial_match);
      const double e = energy_of(trial_d, trial_match);
      if(e < energy_) {
        p_ = trial_p;
        d_.swap(trial_d);
        match_.swap(trial_match);
        energy_ = e;
        out.accepted = true;
        dt_ = (std::min)(dt_ * 2, 1e12);
        break;
      }
      dt_ = (std::max)(dt_ / 4, 1e-12);
    }
    if(out.trials > 12)
      out.trials = 12;
    out.energy = energy_;
    const auto stats = distance_stats(match_);
    out.rms_distance = stats.first;
    out.max_distance = stats.second;
    return out;
  }

  /*!
    Steps until convergence (a step lowers the energy by less than `convergence_tolerance` times
    the energy, or no time step lowers it: a minimum), the visitor stops the run, or `max_steps` steps.
    \tparam Visitor a model of `Visitor` (`Step_report::energy` is the energy).
    \throws std::invalid_argument if there is no data.
  */
  template <class Visitor = Default_visitor>
  Deformable_superquadric_run run(std::size_t max_steps, Visitor visitor = Visitor())
  {
    const auto start = std::chrono::steady_clock::now();
    Deformable_superquadric_run out;
    auto& vis = internal::unwrap_visitor(visitor);
    for(std::size_t s = 0; s < max_steps; ++s) {
      const Deformable_superquadric_step st = step();
      ++out.steps;
      Step_report report;
      report.iteration = out.steps;
      report.maximum_iterations = max_steps;
      report.active = data_.size();
      report.energy = st.energy;
      report.phase = prm_.local_deformation ? "global+local" : "global";
      const bool done = !st.accepted || st.previous_energy - st.energy <= prm_.convergence_tolerance * st.previous_energy ||
                        st.rms_distance <= 1e-12 * scale_;
      if(done)
        out.converged = true;
      if(!vis(report)) {
        out.cancelled = true;
        break;
      }
      if(done)
        break;
    }
    if constexpr(internal::Has_on_finish<std::remove_reference_t<decltype(vis)> >::value) {
      Step_report last;
      last.iteration = out.steps;
      last.maximum_iterations = max_steps;
      last.energy = energy_;
      vis.on_finish(last);
    }
    out.energy = energy_;
    const auto stats = distance_stats(match_);
    out.rms_distance = stats.first;
    out.max_distance = stats.second;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }
  /// @}

private:
  struct Match
  {
    double u = 0, v = 0;
    Eigen::Vector3d x = Eigen::Vector3d::Zero(); // model frame
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ(); // model frame, unit
    double d2 = 0;
  };
  static Eigen::Vector3d to_world(const Superquadric_parameters& p, const Eigen::Vector3d& x)
  {
    return internal::sq_rotation_matrix(p) * x + Eigen::Vector3d(p.center[0], p.center[1], p.center[2]);
  }

  // the four nodes around (u, v) and their bilinear weights
  void cell(double u, double v, std::array<std::size_t, 4>& nodes, std::array<double, 4>& weights) const
  {
    double s = (u + CGAL_PI) / (2 * CGAL_PI) * double(nu_);
    s -= double(nu_) * std::floor(s / double(nu_));
    double fi = std::floor(s);
    double fu = s - fi;
    std::size_t i0 = std::size_t(fi);
    if(i0 >= nu_) {
      i0 = 0;
      fu = 0;
    }
    const std::size_t i1 = (i0 + 1) % nu_;
    const double t = std::clamp((v + CGAL_PI / 2) / CGAL_PI * double(nv_), 0.0, double(nv_));
    std::size_t j0 = (std::min)(std::size_t(std::floor(t)), nv_ - 1);
    const double fv = t - double(j0);
    nodes = {{node(i0, j0), node(i1, j0), node(i1, j0 + 1), node(i0, j0 + 1)}};
    weights = {{(1 - fu) * (1 - fv), fu * (1 - fv), fu * fv, (1 - fu) * fv}};
  }

  Eigen::Vector3d displacement_at(const std::vector<Eigen::Vector3d>& d, double u, double v) const
  {
    std::array<std::size_t, 4> nodes;
    std::array<double, 4> weights;
    cell(u, v, nodes, weights);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for(int c = 0; c < 4; ++c)
      if(weights[std::size_t(c)] != 0)
        x += weights[std::size_t(c)] * d[nodes[std::size_t(c)]];
    return x;
  }

  // s(u, v) + d(u, v), model frame
  Eigen::Vector3d model_point(const Superquadric_parameters& p, const std::vector<Eigen::Vector3d>& d, double u, double v) const
  {
    const internal::Sq_trig t = internal::sq_trig(u, v);
    return internal::sq_shape_point(p, t.cu, t.su, t.cv, t.sv) + displacement_at(d, u, v);
  }

  Global_jacobian jacobian(const Superquadric_parameters& p, const std::vector<Eigen::Vector3d>& d, double u, double v,
                           const internal::Sq_trig& t) const
  {
    const Eigen::Matrix3d R = internal::sq_rotation_matrix(p);
    const Eigen::Vector3d xm = internal::sq_shape_point(p, t.cu, t.su, t.cv, t.sv) + displacement_at(d, u, v);
    const Eigen::Vector3d xr = R * xm;
    Global_jacobian L;
    L.block<3, 3>(0, 0).setIdentity();
    for(int k = 0; k < 3; ++k)
      L.col(3 + k) = Eigen::Vector3d::Unit(k).cross(xr);
    Superquadric_parameters q = p;
    for(int k = 0; k < 9; ++k) {
      double& value = internal::sq_shape_parameter(q, k);
      const double v0 = value;
      // relative to the size a (a length), to the aspect ratios (at least 1e-3), absolute for the rest
      const double h = 1e-6 * (k == 0 ? v0 : (k < 4 ? (std::max)(std::abs(v0), 1e-3) : 1.0));
      value = v0 + h;
      const Eigen::Vector3d xp = internal::sq_shape_point(q, t.cu, t.su, t.cv, t.sv);
      value = v0 - h;
      const Eigen::Vector3d xq = internal::sq_shape_point(q, t.cu, t.su, t.cv, t.sv);
      value = v0;
      L.col(6 + k) = R * (xp - xq) / (2 * h);
    }
    return L;
  }

  // the closest point of every data point on the model (p, d)
  void update_matches(const Superquadric_parameters& p, const std::vector<Eigen::Vector3d>& d, std::vector<Match>& match) const
  {
    const Eigen::Matrix3d Rt = internal::sq_rotation_matrix(p).transpose();
    const Eigen::Vector3d c(p.center[0], p.center[1], p.center[2]);
    const double vmax = CGAL_PI / 2;
    for(std::size_t j = 0; j < data_.size(); ++j) {
      const Eigen::Vector3d q = Rt * (data_[j] - c);
      Match& m = match[j];
      // the better start: the radial projection on the global shape, or the last parameters
      const auto radial = internal::sq_radial_parameters(p, internal::sq_undeform(p, q));
      double u = radial.first, v = radial.second;
      Eigen::Vector3d x = model_point(p, d, u, v);
      double best = (q - x).squaredNorm();
      if(std::isfinite(m.u) && std::isfinite(m.v)) {
        const Eigen::Vector3d y = model_point(p, d, m.u, m.v);
        const double e = (q - y).squaredNorm();
        if(e < best) {
          best = e;
          u = m.u;
          v = m.v;
          x = y;
        }
      }
      // Gauss-Newton on |q - x(u, v)|^2 with step halving
      Eigen::Vector3d xu, xv;
      auto derivatives = [&](double uu, double vv) {
        const double h = 1e-6;
        xu = (model_point(p, d, uu + h, vv) - model_point(p, d, uu - h, vv)) / (2 * h);
        const double v1 = (std::min)(vv + h, vmax), v0 = (std::max)(vv - h, -vmax);
        xv = (model_point(p, d, uu, v1) - model_point(p, d, uu, v0)) / (v1 - v0);
      };
      for(std::size_t it = 0; it < prm_.closest_point_iterations; ++it) {
        derivatives(u, v);
        const Eigen::Vector3d r = q - x;
        Eigen::Matrix2d A;
        A << xu.dot(xu), xu.dot(xv), xu.dot(xv), xv.dot(xv);
        const double tr = A.trace();
        if(!(tr > 0) || !std::isfinite(tr))
          break;
        A(0, 0) += 1e-10 * tr;
        A(1, 1) += 1e-10 * tr;
        const Eigen::Vector2d delta = A.ldlt().solve(Eigen::Vector2d(xu.dot(r), xv.dot(r)));
        if(!delta.allFinite())
          break;
        bool moved = false;
        double scale = 1;
        for(int halving = 0; halving < 8; ++halving, scale /= 2) {
          const double un = u + scale * delta[0], vn = std::clamp(v + scale * delta[1], -vmax, vmax);
          const Eigen::Vector3d y = model_point(p, d, un, vn);
          const double e = (q - y).squaredNorm();
          if(e < best) {
            best = e;
            u = un;
            v = vn;
            x = y;
            moved = true;
            break;
          }
        }
        if(!moved || scale * delta.norm() < 1e-12)
          break;
      }
      u -= 2 * CGAL_PI * std::floor((u + CGAL_PI) / (2 * CGAL_PI));
      derivatives(u, v);
      Eigen::Vector3d n = xu.cross(xv);
      const double ln = n.norm();
      if(ln > 1e-12 * xu.norm() * xv.norm() && ln > 0 && std::isfinite(ln)) {
        n /= ln;
      } else { // a pole: the normal of the global shape
        const internal::Sq_trig t = internal::sq_trig(u, v);
        const Eigen::Vector3d x0 = internal::sq_undeformed(p, t.cu, t.su, t.cv, t.sv);
        n = internal::sq_deformation_jacobian(p, x0).transpose().inverse() *
            internal::sq_undeformed_normal(p, t.cu, t.su, t.cv, t.sv);
        if(!(n.norm() > 0) || !n.allFinite())
          n = (q - x).norm() > 0 ? Eigen::Vector3d((q - x).normalized()) : Eigen::Vector3d(0, 0, v >= 0 ? 1 : -1);
        n.normalize();
      }
      m.u = u;
      m.v = v;
      m.x = x;
      m.n = n;
      m.d2 = best;
    }
  }

  double energy_of(const std::vector<Eigen::Vector3d>& d, const std::vector<Match>& match) const
  {
    double e = 0;
    for(const Match& m : match)
      e += m.d2;
    e /= 2 * double((std::max)(match.size(), std::size_t(1)));
    for(int c = 0; c < 3; ++c) {
      Eigen::VectorXd dc(static_cast<Eigen::Index>(d.size()));
      for(std::size_t k = 0; k < d.size(); ++k)
        dc[Eigen::Index(k)] = d[k][c];
      e += 0.5 * dc.dot(K_ * dc);
    }
    return e;
  }

  std::pair<double, double> distance_stats(const std::vector<Match>& match) const
  {
    double s = 0, mx = 0;
    for(const Match& m : match) {
      s += m.d2;
      mx = (std::max)(mx, m.d2);
    }
    return {match.empty() ? 0.0 : std::sqrt(s / double(match.size())), std::sqrt(mx)};
  }

  void clamp(Superquadric_parameters& p) const
  {
    p.e1 = std::clamp(p.e1, prm_.minimum_squareness, prm_.maximum_squareness);
    p.e2 = std::clamp(p.e2, prm_.minimum_squareness, prm_.maximum_squareness);
    p.t1 = std::clamp(p.t1, -prm_.maximum_tapering, prm_.maximum_tapering);
    p.t2 = std::clamp(p.t2, -prm_.maximum_tapering, prm_.maximum_tapering);
    const double floor_size = 1e-6 * scale_;
    double A[3] = {internal::sq_semi_axis(p, 0), internal::sq_semi_axis(p, 1), internal::sq_semi_axis(p, 2)};
    for(double& x : A)
      if(!(x > floor_size))
        x = floor_size;
    p.a = std::cbrt(A[0] * A[1] * A[2]);
    p.a1 = A[0] / p.a;
    p.a2 = A[1] / p.a;
    p.a3 = A[2] / p.a;
  }

  void apply(const Eigen::VectorXd& dq, Superquadric_parameters& p, std::vector<Eigen::Vector3d>& d) const
  {
    for(int k = 0; k < 3; ++k)
      p.center[std::size_t(k)] += dq[k];
    const Eigen::Vector3d theta(dq[3], dq[4], dq[5]);
    const double angle = theta.norm();
    if(angle > 0) {
      Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle)) * internal::sq_quaternion(p);
      q.normalize();
      p.rotation = {{q.w(), q.x(), q.y(), q.z()}};
    }
    for(int k = 0; k < 9; ++k)
      internal::sq_shape_parameter(p, k) += dq[6 + k];
    // the sizes stay positive: a step that would make one negative halves it instead
    for(int k = 0; k < 4; ++k) {
      double& value = internal::sq_shape_parameter(p, k);
      const double before = value - dq[6 + k];
      if(!(value > 0))
        value = before / 2;
    }
    clamp(p);
    if(dq.size() > 15)
      for(std::size_t k = 0; k < d.size(); ++k)
        d[k] += dq.segment<3>(Eigen::Index(15 + 3 * k));
  }

  void build_stiffness()
  {
    const std::size_t M = number_of_nodes();
    std::vector<std::vector<std::size_t> > adjacent(M);
    std::size_t edges = 0;
    auto link = [&](std::size_t a, std::size_t b) {
      if(a == b)
        return;
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
      ++edges;
    };
    for(std::size_t j = 1; j < nv_; ++j)
      for(std::size_t i = 0; i < nu_; ++i)
        link(node(i, j), node(i + 1, j));
    for(std::size_t j = 0; j < nv_; ++j)
      for(std::size_t i = 0; i < nu_; ++i)
        link(node(i, j), node(i, j + 1));
    std::vector<Eigen::Triplet<double> > lap, umb;
    for(std::size_t k = 0; k < M; ++k) {
      lap.emplace_back(int(k), int(k), double(adjacent[k].size()));
      umb.emplace_back(int(k), int(k), -1.0);
      for(std::size_t l : adjacent[k]) {
        lap.emplace_back(int(k), int(l), -1.0);
        umb.emplace_back(int(k), int(l), 1.0 / double(adjacent[k].size()));
      }
    }
    const Eigen::Index m = static_cast<Eigen::Index>(M);
    Eigen::SparseMatrix<double> L(m, m), U(m, m), I(m, m);
    L.setFromTriplets(lap.begin(), lap.end());
    U.setFromTriplets(umb.begin(), umb.end());
    I.setIdentity();
    const Eigen::SparseMatrix<double> UtU = Eigen::SparseMatrix<double>(U.transpose()) * U;
    K_ = (prm_.membrane_weight / double(edges)) * L + (prm_.thin_plate_weight / double(M)) * UtU +
         (prm_.displacement_weight / double(M)) * I;
    K_.makeCompressed();
  }

  Parameters prm_;
  Superquadric_parameters p_;
  std::size_t nu_ = 0, nv_ = 0;
  std::vector<Eigen::Vector3d> d_;
  std::vector<Eigen::Vector3d> data_;
  std::vector<Match> match_;
  Eigen::SparseMatrix<double> K_;
  double scale_ = 1, dt_ = 1, energy_ = 0;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  The parameters of `fit_deformable_superquadric()`: those of the model it runs (a
  `Deformable_superquadric_parameters`, all of them: the grid, the weights, the time step, the
  ranges of the squareness and the tapering, the tolerance, ...) and the number of steps.

  Two fields mean something more for the fit: `local_deformation` asks for a second stage in
  which the local displacements move too (the first stage always fits the global shape alone),
  and `convergence_tolerance` ends each stage. The squareness `e1, e2` of the fit stays in
  `[minimum_squareness, maximum_squareness]`, `[0.1, 2]` by default: convex shapes, from a near
  box to the octahedron; raise `maximum_squareness` (up to 4) to fit pinched shapes.
*/
struct Superquadric_fit_parameters : Deformable_superquadric_parameters
{
  /// The most steps of each stage (global, then global and local).
  std::size_t number_of_iterations = 100;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  What `fit_deformable_superquadric()` found.
*/
template <class GeomTraits>
struct Superquadric_fit
{
  Superquadric_3<GeomTraits> superquadric;          ///< the fitted global shape
  Deformable_superquadric_3<GeomTraits> model;      ///< the dynamic model at the end (with its local displacements; `model.mesh(tm)` meshes it)
  std::size_t iterations = 0;        ///< the steps of the kept start (both stages)
  std::size_t global_iterations = 0; ///< the steps of the global stage
  std::size_t local_iterations = 0;  ///< the steps of the global and local stage
  std::size_t steps = 0;             ///< every dynamic step, the trial starts included: the steps the visitor saw
  bool converged = false;            ///< the last stage converged
  bool cancelled = false;            ///< the visitor stopped the fit
  double rms_distance = 0;           ///< the root mean square distance of the points to the model at the end
  double max_distance = 0;           ///< the largest distance of a point to the model at the end
  double global_rms_distance = 0;    ///< the root mean square distance after the global stage
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  Fits a deformable superquadric (Terzopoulos and Metaxas, 1991) to `points`: the principal axes
  of the points (about their centroid) give the start rotation, and their extents along the axes
  the start centre and semi-axes, with `e1 = e2 = 1` (an ellipsoid). Each of the three axes is
  tried as the model's z axis (the axis of the latitude squareness) for up to 10 steps of the
  global dynamics, the best one runs on until it converges or `number_of_iterations` steps; then,
  if `local_deformation` is set, the global parameters and the local displacements run together.

  Every dynamic step (of the trial starts too) is reported to `visitor` (see
  `Deformable_superquadric_3::run()`); when it returns `false` the fit ends there, with the best
  start so far as the result and `cancelled` set.

  \tparam PointRange a range of `Point_3` of a `Kernel`.
  \tparam Visitor a model of `Visitor`.

  \throws std::invalid_argument with fewer than 10 points, a point that is not finite, points all on a
  plane or on a line (their extent across the plane, or across the line, at most `1e-9` times
  their largest extent along the principal axes), or a parameter out of range.
*/
template <class PointRange, class Visitor = Default_visitor>
Superquadric_fit<typename CGAL::Kernel_traits<std::decay_t<decltype(*std::begin(std::declval<const PointRange&>()))> >::Kernel>
fit_deformable_superquadric(const PointRange& points, const Superquadric_fit_parameters& parameters = Superquadric_fit_parameters(),
                            Visitor visitor = Visitor())
{
  using Point_3 = std::decay_t<decltype(*std::begin(points))>;
  using GT = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using Model = Deformable_superquadric_3<GT>;
  constexpr const char* where = "fit_deformable_superquadric";
  if(parameters.number_of_iterations < 1)
    internal::throw_invalid_argument(where, "parameter 'number_of_iterations' must be at least 1");

  std::vector<Point_3> pts;
  for(const auto& p : points) {
    if(!internal::is_finite_point_3(p))
      internal::throw_invalid_argument(where, "point " + std::to_string(pts.size()) + " has a coordinate that is not finite");
    pts.push_back(p);
  }
  if(pts.size() < 10)
    internal::throw_invalid_argument(where, "at least 10 points are needed (got " + std::to_string(pts.size()) + ")");

  // principal axes
  std::vector<Eigen::Vector3d> x(pts.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < pts.size(); ++i) {
    x[i] = internal::to_eigen(pts[i]);
    centroid += x[i];
  }
  centroid /= double(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const auto& y : x)
    C += (y - centroid) * (y - centroid).transpose();
  C /= double(pts.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(C);
  Eigen::Matrix3d axes = eigen.eigenvectors(); // by increasing variance
  if(axes.determinant() < 0)
    axes.col(0) = -axes.col(0);
  // the extents along the principal axes (the variances cannot tell a relative thickness below
  // about 1e-8 from 0: their rounding is about 1e-16 times the largest)
  Eigen::Vector3d extent;
  for(int k = 0; k < 3; ++k) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for(const auto& y : x) {
      const double l = axes.col(k).dot(y - centroid);
      lo = (std::min)(lo, l);
      hi = (std::max)(hi, l);
    }
    extent[k] = hi - lo;
  }
  std::array<double, 3> sorted = {{extent[0], extent[1], extent[2]}};
  std::sort(sorted.begin(), sorted.end());
  const double relative_flatness = 1e-9, largest = sorted[2];
  if(!(largest > 0) || sorted[1] <= relative_flatness * largest)
    internal::throw_invalid_argument(where, "the points are all on a line (or all equal): their extent across it is at most "
                                            "1e-9 times their extent along it");
  if(sorted[0] <= relative_flatness * largest)
    internal::throw_invalid_argument(where, "the points are all on a plane: their extent across it is at most 1e-9 times "
                                            "their extent along it");

  // the model: the first stage fits the global shape alone
  Deformable_superquadric_parameters dp = parameters;
  dp.local_deformation = false;

  // the three starts: principal axis k as the model's z axis
  std::vector<Model> starts;
  std::vector<Deformable_superquadric_run> runs;
  const std::size_t trial_steps = (std::min)(parameters.number_of_iterations, std::size_t(10));
  for(int k = 0; k < 3; ++k) {
    Eigen::Matrix3d frame;
    frame.col(0) = axes.col((k + 1) % 3);
    frame.col(1) = axes.col((k + 2) % 3);
    frame.col(2) = axes.col(k);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for(const auto& y : x) {
      const Eigen::Vector3d l = frame.transpose() * (y - centroid);
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(l);
    }
    const Eigen::Vector3d half = (hi - lo) / 2, mid = centroid + frame * ((hi + lo) / 2);
    Superquadric_parameters sp;
    sp.a = std::cbrt(half[0] * half[1] * half[2]); // > 0: no extent is 0 (checked above)
    sp.a1 = half[0] / sp.a;
    sp.a2 = half[1] / sp.a;
    sp.a3 = half[2] / sp.a;
    sp.center = {{mid.x(), mid.y(), mid.z()}};
    const Eigen::Quaterniond q(frame);
    sp.rotation = {{q.w(), q.x(), q.y(), q.z()}};
    starts.emplace_back(Superquadric_3<GT>(sp), dp);
    starts.back().set_data(pts);
    runs.push_back(starts.back().run(trial_steps, std::ref(visitor)));
    if(runs.back().cancelled)
      break;
  }
  Superquadric_fit<GT> out;
  std::size_t best = 0;
  for(std::size_t k = 0; k < starts.size(); ++k) {
    out.steps += runs[k].steps;
    if(starts[k].energy() < starts[best].energy())
      best = k;
  }
  out.cancelled = runs.back().cancelled;
  Model model = starts[best];
  Deformable_superquadric_run run = runs[best];
  out.global_iterations = run.steps;
  if(!out.cancelled && !run.converged && parameters.number_of_iterations > trial_steps) {
    run = model.run(parameters.number_of_iterations - trial_steps, std::ref(visitor));
    out.global_iterations += run.steps;
    out.steps += run.steps;
    out.cancelled = run.cancelled;
  }
  out.global_rms_distance = model.rms_distance();
  out.converged = run.converged;
  if(!out.cancelled && parameters.local_deformation) {
    model.set_local_deformation(true);
    run = model.run(parameters.number_of_iterations, std::ref(visitor));
    out.local_iterations = run.steps;
    out.steps += run.steps;
    out.converged = run.converged;
    out.cancelled = run.cancelled;
  }
  out.iterations = out.global_iterations + out.local_iterations;
  out.rms_distance = model.rms_distance();
  out.max_distance = model.max_distance();
  out.superquadric = model.superquadric();
  out.model = std::move(model);
  return out;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
