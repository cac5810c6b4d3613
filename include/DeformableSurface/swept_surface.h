// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SWEPT_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_SWEPT_SURFACE_H

/// \file swept_surface.h
/// The parametric and implicit forms besides tensor products: sweeping surfaces
/// `S(u, t) = P(t) + F(t) C(u)` (`Swept_surface_3`), implicit quadrics (`Quadric_3`) and the
/// parametric ellipsoid (`Ellipsoid_3`), all tessellated by `tessellate_parametric_surface()`.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/moving_frame.h>
#include <DeformableSurface/internal/vec3.h>
#include <DeformableSurface/parametric_surface.h>

#include <CGAL/number_type_config.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParametric
  \cgalModels `ParametricSurface_3`

  A sweeping surface `S(u, t) = P(t) + F(t) C(u)`: the profile curve `C` carried along the spine
  `P(t)`, `t` in `[0, 1]`, by the moving frame `F(t) = [N(t) B(t) T(t)]` (the Frenet frame, or the
  rotation-minimizing frame of the double reflection method, Wang, Juttler, Zheng, Liu 2008, as in
  the rubber sweeper). The profile is given in the frame's coordinates: its `x` axis is the normal
  `N`, its `y` axis the binormal `B = T x N`, its `z` axis the unit tangent `T = P' / |P'|`, so a
  profile in the plane `z = 0` lies in the normal plane of the spine:
  `S(u, t) = P(t) + x(u) N(t) + y(u) B(t) + z(u) T(t)`. A surface of revolution is the sweep of a
  profile along a circle (exactly as NURBS: `make_surface_of_revolution()`).

  The parameters are `u` over the profile's domain and `v = t` over `[0, 1]`. For a profile turning
  counterclockwise in its `xy` plane the normal `s_u x s_v` points out of the tube. The surface is
  periodic along `u` when the profile is closed (its end points agree to `1e-12` of its size), and
  along `v` when its first and last rows agree (to `1e-9` of its size: a closed spine whose frame
  comes back to itself, as the rotation-minimizing frame does on a closed planar spine; on a
  closed spine that is not planar it generally does not, and the tessellation then has a seam).

  The rotation-minimizing frame is sampled at the 2049 parameters `t = k / 2048` by the double
  reflection method, each step from one sample to the next re-orthonormalized (the same samples as
  `Rubber_sweeper_deformation_3` makes); between the samples `F(t)` is one more double reflection
  from the sample below to the spine's exact point `P(t)` and unit tangent `P'(t) / |P'(t)|`. (The
  rubber sweeper instead takes `P` and `P'` between the samples from their cubic Hermite
  interpolation and does not re-orthonormalize that last step, so the two agree at the samples and
  differ elsewhere by the interpolation's error.) The Frenet frame is evaluated on the
  spine itself where it is curved. On a planar spine the rotation-minimizing frame is exact (the
  reflections keep the plane's normal); on a twisted spine the double reflection's error is of
  order `h^4` with `h = 1/2048` of the curve.

  \tparam GeomTraits a model of `Kernel`.
  \tparam Trajectory a model of `SweepTrajectory` (for example `B_spline_trajectory_3`,
  `Cubic_spline_trajectory_3`, `Parametric_trajectory_3`).
  \tparam Profile a curve with `Point_3 point(double u) const` (in the frame's coordinates) and
  `std::pair<double, double> domain() const` (for example `B_spline_curve_3`).
*/
template <class GeomTraits, class Trajectory, class Profile>
class Swept_surface_3
{
public:
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// The moving frame at a parameter `t`: orthonormal and right-handed (`binormal = tangent x normal`).
  struct Frame
  {
    Vector_3 tangent;  ///< `T(t)`, the profile's `z` axis
    Vector_3 normal;   ///< `N(t)`, the profile's `x` axis
    Vector_3 binormal; ///< `B(t)`, the profile's `y` axis
  };

  /*!
    The sweep of `profile` along `spine` with the moving frame `frame`. The first normal `N(0)` is
    the Frenet normal for `Moving_frame::FRENET` where the spine is curved at `t = 0`, otherwise a
    unit normal chosen from the coordinate axis least aligned with `P'(0)`; the other constructor
    sets it.
    \throws std::invalid_argument if the spine has a non-finite point or derivative or a vanishing
    derivative at one of the 2049 frame samples `t = k / 2048`, or has no length, or the profile's
    domain is empty or its ends are not finite. Where `P'` vanishes between two samples it is not
    detected: `F(t)` there keeps the unit tangent of the sample below (the last valid one), so the
    surface stays finite and continuous where `P' / |P'|` is (as through a stationary point of a
    spine that goes on in the same direction).
  */
  Swept_surface_3(const Trajectory& spine, const Profile& profile, Moving_frame frame = Moving_frame::ROTATION_MINIMIZING)
    : Swept_surface_3(spine, profile, nullptr, frame)
  {}

  /*!
    The sweep of `profile` along `spine` with the first normal `N(0)` set to `first_normal`
    projected into the normal plane of the spine at `t = 0` (for the Frenet frame, only where the
    spine is straight at `t = 0`).
    \throws std::invalid_argument as the other constructor, and if `first_normal` is not finite or
    is parallel to `P'(0)`.
  */
  Swept_surface_3(const Trajectory& spine, const Profile& profile, const Vector_3& first_normal,
                  Moving_frame frame = Moving_frame::ROTATION_MINIMIZING)
    : Swept_surface_3(spine, profile, &first_normal, frame)
  {}

  /// `S(u, v) = P(v) + F(v) C(u)` (`v` clamped to `[0, 1]`).
  Point_3 point(double u, double v) const
  {
    v = std::clamp(v, 0.0, 1.0);
    const internal::Frame3 f = path_.frame(v);
    const internal::Vec3 p = path_.point(v), c = internal::vec3_of(profile_.point(u));
    const internal::Vec3 s = p + c[0] * f.n + c[1] * f.b + c[2] * f.t;
    return Point_3(s[0], s[1], s[2]);
  }

  /// The frame `F(t)` (`t` clamped to `[0, 1]`).
  Frame frame(double t) const
  {
    const internal::Frame3 f = path_.frame(std::clamp(t, 0.0, 1.0));
    auto vec = [](const internal::Vec3& x) { return Vector_3(x[0], x[1], x[2]); };
    return {vec(f.t), vec(f.n), vec(f.b)};
  }

  /// The profile's domain.
  std::pair<double, double> domain_u() const { return profile_.domain(); }
  /// `[0, 1]`.
  std::pair<double, double> domain_v() const { return {0.0, 1.0}; }
  /// Whether the profile is closed.
  bool is_periodic_u() const { return periodic_u_; }
  /// Whether the first and last rows `S(., 0)` and `S(., 1)` agree.
  bool is_periodic_v() const { return periodic_v_; }

  /// The moving frame's type.
  Moving_frame frame_type() const { return path_.frame_type(); }
  /// The spine.
  const Trajectory& spine() const { return spine_->traj; }
  /// The profile.
  const Profile& profile() const { return profile_; }

  /*!
    Tessellates the surface into `tm` (cleared first) with `tessellate_parametric_surface()`:
    `(resolution_u + 1) x (resolution_v + 1)` parameter points, closed along a periodic direction,
    at a pole and where the first and last rows coincide. Returns the number of faces.
    \throws std::invalid_argument as `tessellate_parametric_surface()`: if a resolution is 0, below
    3 along a closed direction or below 2 between two poles.
  */
  template <class TriangleMesh>
  std::size_t tessellate(TriangleMesh& tm, std::size_t resolution_u, std::size_t resolution_v) const
  {
    return tessellate_parametric_surface(*this, tm, resolution_u, resolution_v);
  }

private:
  using Holder = internal::Trajectory_holder<Trajectory>;

  Swept_surface_3(const Trajectory& spine, const Profile& profile, const Vector_3* first_normal, Moving_frame frame)
    : spine_(std::make_shared<const Holder>(spine)), profile_(profile)
  {
    constexpr const char* where = "Swept_surface_3";
    const auto d = profile_.domain();
    if(!(std::isfinite(d.first) && std::isfinite(d.second) && d.first < d.second))
      internal::throw_invalid_argument(where, "the profile's domain must be a finite non-empty interval");
    internal::Vec3 normal{0, 0, 0};
    if(first_normal)
      normal = internal::vec3_of(*first_normal);
    path_ = internal::Swept_path(spine_, frame, where, first_normal ? &normal : nullptr);
    // closed along u: the profile's ends agree to 1e-12 of its size
    const internal::Vec3 c0 = internal::vec3_of(profile_.point(d.first)), c1 = internal::vec3_of(profile_.point(d.second));
    if(!internal::finite3(c0) || !internal::finite3(c1))
      internal::throw_invalid_argument(where, "the profile's end points are not finite");
    constexpr int samples = 16;
    double profile_size = 0, surface_size = 0;
    for(int i = 0; i <= samples; ++i) {
      const double u = d.first + (d.second - d.first) * i / samples;
      profile_size = (std::max)(profile_size, internal::norm3(internal::vec3_of(profile_.point(u)) - c0));
      for(int j = 0; j <= samples; ++j)
        surface_size = (std::max)(surface_size, internal::norm3(internal::vec3_of(point(u, double(j) / samples)) -
                                                                internal::vec3_of(point(d.first, 0))));
    }
    periodic_u_ = internal::norm3(c1 - c0) <= 1e-12 * profile_size;
    double gap = 0;
    for(int i = 0; i <= samples; ++i) {
      const double u = d.first + (d.second - d.first) * i / samples;
      gap = (std::max)(gap, internal::norm3(internal::vec3_of(point(u, 1)) - internal::vec3_of(point(u, 0))));
    }
    periodic_v_ = gap <= 1e-9 * surface_size;
  }

  std::shared_ptr<const Holder> spine_;
  Profile profile_;
  internal::Swept_path path_;
  bool periodic_u_ = false, periodic_v_ = false;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  The `Swept_surface_3` of `profile` along `spine` with the moving frame `frame` (the kernel given
  explicitly: `make_swept_surface<K>(spine, profile)`).
*/
template <class GeomTraits, class Trajectory, class Profile>
Swept_surface_3<GeomTraits, Trajectory, Profile> make_swept_surface(const Trajectory& spine, const Profile& profile,
                                                                    Moving_frame frame = Moving_frame::ROTATION_MINIMIZING)
{
  return Swept_surface_3<GeomTraits, Trajectory, Profile>(spine, profile, frame);
}

/*!
  \ingroup PkgDeformableSurfaceParametric
  \cgalModels `ScalarField_3`

  The quadric `Q(x, y, z) = a0 x^2 + a1 y^2 + a2 z^2 + a3 xy + a4 xz + a5 yz + a6 x + a7 y + a8 z + a9`,
  whose zero level is the surface. As a `ScalarField_3` its `value()` is `Q` and its `gradient()`
  the exact `grad Q`, so the package's image, level-set and flow tools take it (sampled with
  `Image_field_3::sample()`, or as `Level_set_3::initialize_from_function()`). `Q` is an algebraic,
  not a Euclidean distance: near the surface the distance is about `Q / |grad Q|`.

  The factories follow the package's sign convention: `Q < 0` inside the closed ones (the sphere,
  the ellipsoid), inside the infinite cylinder, and inside both nappes of the cone.

  To mesh a quadric: the ellipsoid and the sphere have the parametric form `Ellipsoid_3`
  (`tessellate()`); the cylinder and the cone are `make_surface_of_revolution()` of a segment; any
  quadric clipped to a box is meshed through a grid: `Level_set_3 ls(dims, spacing, origin, speed);
  ls.initialize_from_function([&](const Point_3& p) { return q.value(p); }); ls.extract_surface(mesh);`
  (marching cubes of the zero level, closed where the box cuts it; the vertices are within a small
  fraction of the spacing of the surface), or CGAL's `Mesh_3` with
  `Labeled_mesh_domain_3::create_implicit_mesh_domain()`.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Quadric_3
{
public:
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  using Hessian = std::array<std::array<FT, 3>, 3>; ///< a symmetric 3x3 matrix, row by row

  /*!
    The quadric of the coefficients `a0 .. a9` (in the order of the formula above).
    \throws std::invalid_argument if a coefficient is not finite, or every coefficient but `a9`
    is zero (no surface).
  */
  explicit Quadric_3(const std::array<FT, 10>& coefficients) : a_(coefficients)
  {
    bool nonconstant = false;
    for(std::size_t k = 0; k < 10; ++k) {
      if(!internal::is_finite_number(a_[k]))
        internal::throw_invalid_argument("Quadric_3", "coefficient a" + std::to_string(k) + " is not finite");
      if(k < 9 && a_[k] != FT(0))
        nonconstant = true;
    }
    if(!nonconstant)
      internal::throw_invalid_argument("Quadric_3", "the coefficients a0 .. a8 are all zero: the quadric is a constant");
  }

  /// The sphere `|p - center|^2 - radius^2`.
  /// \throws std::invalid_argument if `center` is not finite or `radius` is not positive.
  static Quadric_3 sphere(const Point_3& center, const FT& radius)
  {
    internal::check_positive(radius, "Quadric_3::sphere", "radius");
    const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, r = CGAL::to_double(radius);
    return centered(identity, center, -r * r, "Quadric_3::sphere");
  }

  /// The axis-aligned ellipsoid `((x - cx)/a)^2 + ((y - cy)/b)^2 + ((z - cz)/c)^2 - 1` of semi-axes `a`, `b`, `c`.
  /// \throws std::invalid_argument if `center` is not finite or a semi-axis is not positive.
  static Quadric_3 ellipsoid(const Point_3& center, const FT& a, const FT& b, const FT& c)
  {
    constexpr const char* where = "Quadric_3::ellipsoid";
    internal::check_positive(a, where, "a");
    internal::check_positive(b, where, "b");
    internal::check_positive(c, where, "c");
    const double s[3] = {CGAL::to_double(a), CGAL::to_double(b), CGAL::to_double(c)};
    double M[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for(int i = 0; i < 3; ++i)
      M[i][i] = 1 / (s[i] * s[i]);
    return centered(M, center, -1, where);
  }

  /// The infinite circular cylinder `|q|^2 - (q . d)^2 - radius^2`, `q = p - axis_point`, `d` the unit `axis`.
  /// \throws std::invalid_argument if `axis_point` is not finite, `axis` is null or not finite, or `radius` is not positive.
  static Quadric_3 cylinder(const Point_3& axis_point, const Vector_3& axis, const FT& radius)
  {
    constexpr const char* where = "Quadric_3::cylinder";
    internal::check_positive(radius, where, "radius");
    const std::array<double, 3> d = unit(axis, where);
    double M[3][3];
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        M[i][j] = (i == j ? 1.0 : 0.0) - d[std::size_t(i)] * d[std::size_t(j)];
    return centered(M, axis_point, -CGAL::to_double(radius) * CGAL::to_double(radius), where);
  }

  /// The infinite double cone `cos^2(half_angle) |q|^2 - (q . d)^2`, `q = p - apex`, `d` the unit
  /// `axis`: negative inside both nappes (where the angle between `q` and the axis line is below `half_angle`).
  /// \throws std::invalid_argument if `apex` is not finite, `axis` is null or not finite, or `half_angle` is not in `(0, pi/2)`.
  static Quadric_3 cone(const Point_3& apex, const Vector_3& axis, double half_angle)
  {
    constexpr const char* where = "Quadric_3::cone";
    if(!(half_angle > 0 && half_angle < CGAL_PI / 2))
      internal::throw_invalid_argument(where, "parameter 'half_angle' must be in (0, pi/2) (got " + std::to_string(half_angle) + ")");
    const std::array<double, 3> d = unit(axis, where);
    const double c2 = std::cos(half_angle) * std::cos(half_angle);
    double M[3][3];
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        M[i][j] = (i == j ? c2 : 0.0) - d[std::size_t(i)] * d[std::size_t(j)];
    return centered(M, apex, 0, where);
  }

  /// The coefficients `a0 .. a9`.
  const std::array<FT, 10>& coefficients() const { return a_; }

  /// `Q(p)`.
  FT value(const Point_3& p) const
  {
    const FT x = p.x(), y = p.y(), z = p.z();
    return a_[0] * x * x + a_[1] * y * y + a_[2] * z * z + a_[3] * x * y + a_[4] * x * z + a_[5] * y * z + a_[6] * x +
           a_[7] * y + a_[8] * z + a_[9];
  }

  /// `grad Q(p) = (2 a0 x + a3 y + a4 z + a6, 2 a1 y + a3 x + a5 z + a7, 2 a2 z + a4 x + a5 y + a8)`.
  Vector_3 gradient(const Point_3& p) const
  {
    const FT x = p.x(), y = p.y(), z = p.z();
    return Vector_3(2 * a_[0] * x + a_[3] * y + a_[4] * z + a_[6], 2 * a_[1] * y + a_[3] * x + a_[5] * z + a_[7],
                    2 * a_[2] * z + a_[4] * x + a_[5] * y + a_[8]);
  }

  /// The (constant) Hessian `[[2 a0, a3, a4], [a3, 2 a1, a5], [a4, a5, 2 a2]]`.
  Hessian hessian() const
  {
    return {{{2 * a_[0], a_[3], a_[4]}, {a_[3], 2 * a_[1], a_[5]}, {a_[4], a_[5], 2 * a_[2]}}};
  }

private:
  static std::array<double, 3> unit(const Vector_3& v, const char* where)
  {
    const double x = CGAL::to_double(v.x()), y = CGAL::to_double(v.y()), z = CGAL::to_double(v.z());
    const double l = std::sqrt(x * x + y * y + z * z);
    if(!(std::isfinite(l) && l > 0))
      internal::throw_invalid_argument(where, "the axis must be a finite non-zero vector");
    return {x / l, y / l, z / l};
  }

  // (p - o)^T M (p - o) + k for a symmetric M
  static Quadric_3 centered(const double (&M)[3][3], const Point_3& o, double k, const char* where)
  {
    if(!internal::is_finite_point_3(o))
      internal::throw_invalid_argument(where, "the center (axis point, apex) is not finite");
    const double c[3] = {CGAL::to_double(o.x()), CGAL::to_double(o.y()), CGAL::to_double(o.z())};
    double Mc[3], cMc = 0;
    for(int i = 0; i < 3; ++i) {
      Mc[i] = M[i][0] * c[0] + M[i][1] * c[1] + M[i][2] * c[2];
      cMc += c[i] * Mc[i];
    }
    return Quadric_3({FT(M[0][0]), FT(M[1][1]), FT(M[2][2]), FT(2 * M[0][1]), FT(2 * M[0][2]), FT(2 * M[1][2]),
                      FT(-2 * Mc[0]), FT(-2 * Mc[1]), FT(-2 * Mc[2]), FT(cMc + k)});
  }

  std::array<FT, 10> a_;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  \cgalModels `ParametricSurface_3`

  The axis-aligned ellipsoid of center `c` and semi-axes `a`, `b`, `c` in parametric form:
  `s(u, v) = center + (a cos v cos u, b cos v sin u, c sin v)`, `u` in `[0, 2 pi]` (periodic), `v`
  in `[-pi/2, pi/2]` (poles at both ends, exactly on the `z` axis). The normal `s_u x s_v` points
  outward, so `tessellate()` gives a closed genus-0 mesh oriented outward. `quadric()` is its
  implicit form, negative inside. A sphere is `Ellipsoid_3::sphere()`.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Ellipsoid_3
{
public:
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// The ellipsoid of center `center` and semi-axes `a`, `b`, `c` along `x`, `y`, `z`.
  /// \throws std::invalid_argument if `center` is not finite or a semi-axis is not positive.
  Ellipsoid_3(const Point_3& center, double a, double b, double c) : center_(center), axes_{{a, b, c}}
  {
    constexpr const char* where = "Ellipsoid_3";
    if(!internal::is_finite_point_3(center))
      internal::throw_invalid_argument(where, "the center is not finite");
    internal::check_positive(a, where, "a");
    internal::check_positive(b, where, "b");
    internal::check_positive(c, where, "c");
  }

  /// The sphere of center `center` and radius `radius`.
  /// \throws std::invalid_argument if `center` is not finite or `radius` is not positive.
  static Ellipsoid_3 sphere(const Point_3& center, double radius) { return Ellipsoid_3(center, radius, radius, radius); }

  /// The center.
  const Point_3& center() const { return center_; }
  /// The semi-axes `a`, `b`, `c`.
  const std::array<double, 3>& semi_axes() const { return axes_; }

  /// `s(u, v)`.
  Point_3 point(double u, double v) const
  {
    double cv = std::cos(v), sv = std::sin(v);
    if(v <= -CGAL_PI / 2 || v >= CGAL_PI / 2) { // the poles, exactly
      cv = 0;
      sv = v < 0 ? -1 : 1;
    }
    return Point_3(CGAL::to_double(center_.x()) + axes_[0] * cv * std::cos(u),
                   CGAL::to_double(center_.y()) + axes_[1] * cv * std::sin(u), CGAL::to_double(center_.z()) + axes_[2] * sv);
  }

  /// The unit outward normal at `s(u, v)`.
  Vector_3 normal(double u, double v) const
  {
    const Point_3 p = point(u, v);
    const double g[3] = {CGAL::to_double(p.x() - center_.x()) / (axes_[0] * axes_[0]),
                         CGAL::to_double(p.y() - center_.y()) / (axes_[1] * axes_[1]),
                         CGAL::to_double(p.z() - center_.z()) / (axes_[2] * axes_[2])};
    const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    return Vector_3(g[0] / l, g[1] / l, g[2] / l);
  }

  /// `[0, 2 pi]`.
  std::pair<double, double> domain_u() const { return {0.0, 2 * CGAL_PI}; }
  /// `[-pi/2, pi/2]`.
  std::pair<double, double> domain_v() const { return {-CGAL_PI / 2, CGAL_PI / 2}; }
  /// `true`.
  bool is_periodic_u() const { return true; }
  /// `false` (the ends are poles).
  bool is_periodic_v() const { return false; }

  /// The implicit form (`Quadric_3::ellipsoid()`), negative inside.
  Quadric_3<GeomTraits> quadric() const { return Quadric_3<GeomTraits>::ellipsoid(center_, axes_[0], axes_[1], axes_[2]); }

  /*!
    Tessellates the ellipsoid into `tm` (cleared first) with `tessellate_parametric_surface()`:
    `resolution_u` points around each parallel, `resolution_v - 1` parallels and the two poles (a
    closed genus-0 mesh). Returns the number of faces.
    \throws std::invalid_argument if `resolution_u < 3` (around the periodic `u`) or
    `resolution_v < 2` (between the two poles).
  */
  template <class TriangleMesh>
  std::size_t tessellate(TriangleMesh& tm, std::size_t resolution_u, std::size_t resolution_v) const
  {
    return tessellate_parametric_surface(*this, tm, resolution_u, resolution_v);
  }

private:
  Point_3 center_;
  std::array<double, 3> axes_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
