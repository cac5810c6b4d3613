// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SPEED_FUNCTIONS_H
#define CGAL_DEFORMABLE_SURFACE_SPEED_FUNCTIONS_H

/// \file speed_functions.h
/// The normal speed `F` of a front (`Front_point`, the `SpeedFunction` models): one speed object
/// drives an explicit surface, a boundary front and a level set alike.

#include <DeformableSurface/internal/checks.h>

#include <CGAL/Origin.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSpeeds

  The state of a point of a front that a `SpeedFunction` reads. For a surface (explicit or level
  set) `normal` is the outward unit normal and `curvature` the mean curvature `H` (`-1/r` on a sphere
  of radius `r`); for a boundary front growing in a tangent plane, `normal` is the tangential normal
  and `curvature` the tangential curvature `k` (negative where the contour is locally convex).
*/
template <class GeomTraits>
struct Front_point
{
  typename GeomTraits::Point_3 position;  ///< where the front is
  typename GeomTraits::Vector_3 normal;   ///< the unit normal along which `F` moves it
  double curvature = 0;                   ///< `H` for a surface, `k` for a boundary front
  double time = 0;                        ///< the evolution time
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds

  The state of a point of a planar front (a level set in 2D, a contour): `normal` is the outward
  unit normal and `curvature` the curvature `k` of the contour, `-1/r` on a circle of radius `r`.
*/
template <class GeomTraits>
struct Front_point_2
{
  typename GeomTraits::Point_2 position;  ///< where the front is
  typename GeomTraits::Vector_2 normal;   ///< the unit normal along which `F` moves it
  double curvature = 0;                   ///< the curvature `k` of the contour
  double time = 0;                        ///< the evolution time
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds

  The split of a speed into the terms that a grid scheme discretizes differently:
  `F = propagation + curvature_weight * curvature + advection * normal`. A `SpeedFunction` may
  return it from `terms(q)`; a level set then upwinds the propagation, takes the curvature term with
  central differences and upwinds the advection along `advection` (Osher-Sethian, Caselles-Kimmel-Sapiro).

  \tparam Vector the vector type of the front point (`Vector_2` or `Vector_3`).
*/
template <class Vector>
struct Speed_terms
{
  double propagation = 0;                  ///< the part of `F` that depends neither on the curvature nor on the normal
  double curvature_weight = 0;             ///< the factor `b` of the curvature in `F`
  Vector advection = Vector(CGAL::NULL_VECTOR); ///< the vector `a` whose dot product with the normal is in `F`
};

/// \cond SKIP_IN_MANUAL
namespace internal {
template <class FrontPoint>
using Front_vector = std::decay_t<decltype(std::declval<const FrontPoint&>().normal)>;

template <class Speed, class FrontPoint, class = void>
struct Has_speed_terms : std::false_type {};
template <class Speed, class FrontPoint>
struct Has_speed_terms<Speed, FrontPoint,
                       std::void_t<decltype(std::declval<const Speed&>().terms(std::declval<const FrontPoint&>()))> >
  : std::true_type {};

// Whether a speed says that its terms() read the front point's position only (not its normal,
// curvature or time), so that a grid engine may keep them per sample.
template <class Speed, class = void>
struct Terms_depend_on_position_only : std::false_type {};
template <class Speed>
struct Terms_depend_on_position_only<Speed, std::enable_if_t<Speed::terms_depend_on_position_only> > : std::true_type {};

template <class FrontPoint>
Speed_terms<Front_vector<FrontPoint> > speed_terms(double propagation, double curvature_weight)
{
  Speed_terms<Front_vector<FrontPoint> > t;
  t.propagation = propagation;
  t.curvature_weight = curvature_weight;
  return t;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`
  The constant speed `F = v` (a balloon force: `v > 0` inflates).
*/
class Constant_speed
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;
  /// The speed `v`. \throws std::invalid_argument if `v` is not finite.
  explicit Constant_speed(double v) : v_(v)
  {
    if(!std::isfinite(v))
      internal::throw_invalid_argument("Constant_speed", "parameter 'v' must be finite");
  }
  /// `v`.
  template <class FrontPoint>
  double operator()(const FrontPoint&) const { return v_; }
  /// The terms of `F`: all propagation.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint&) const
  {
    return internal::speed_terms<FrontPoint>(v_, 0);
  }

private:
  double v_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`
  The curvature speed `F = c H` (`c > 0`: the mean-curvature flow, which shrinks a sphere).
*/
class Curvature_speed
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;
  /// The weight `c`. \throws std::invalid_argument if `c` is not finite.
  explicit Curvature_speed(double c = 1) : c_(c)
  {
    if(!std::isfinite(c))
      internal::throw_invalid_argument("Curvature_speed", "parameter 'c' must be finite");
  }
  /// `c H`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const { return c_ * q.curvature; }
  /// The terms of `F`: a curvature weight `c`.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint&) const
  {
    return internal::speed_terms<FrontPoint>(0, c_);
  }

private:
  double c_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// A speed with a constant `v` and a stopping field `g`.
template <class StoppingField>
class Stopped_speed_base
{
public:
  Stopped_speed_base(double v, StoppingField g, const char* where) : v_(v), g_(std::move(g))
  {
    if(!std::isfinite(v))
      throw_invalid_argument(where, "parameter 'v' must be finite");
  }
  const StoppingField& stopping_field() const { return g_; }

protected:
  double v_;
  StoppingField g_;
};
} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`

  The speed of the 2.5D active contour and of Malladi-Sethian-Vemuri, `F = (v + k) g(p)`, with `g` a
  stopping field (a model of `ScalarField_3`, for example `Image_field_3::edge_stopping()`, or
  `Unit_field` for `g = 1`).
*/
template <class StoppingField>
class Stopped_curvature_speed : public internal::Stopped_speed_base<StoppingField>
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;
  /// `F = (v + k) g`. \throws std::invalid_argument if `v` is not finite.
  Stopped_curvature_speed(double v, StoppingField g)
    : internal::Stopped_speed_base<StoppingField>(v, std::move(g), "Stopped_curvature_speed")
  {}
  /// `(v + k) g(p)`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const
  {
    return (this->v_ + q.curvature) * CGAL::to_double(this->g_.value(q.position));
  }
  /// The terms of `F`: propagation `v g`, curvature weight `g`.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint& q) const
  {
    const double g = CGAL::to_double(this->g_.value(q.position));
    return internal::speed_terms<FrontPoint>(this->v_ * g, g);
  }
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`

  The weighted minimal surface flow (the geodesic active contour of Caselles, Kimmel and Sapiro),
  `ds/dt = g (v + H) n - (grad g . n) n`, as the scalar speed `F = g (v + H) - grad g . n` with the
  design's signs: `v > 0` inflates, the curvature term smooths, and the advection term pulls the
  front into the valleys of `g` (the edges of an image).
*/
template <class StoppingField>
class Weighted_minimal_surface_speed : public internal::Stopped_speed_base<StoppingField>
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;
  /// `F = g (v + H) - grad g . n`. \throws std::invalid_argument if `v` is not finite.
  Weighted_minimal_surface_speed(double v, StoppingField g)
    : internal::Stopped_speed_base<StoppingField>(v, std::move(g), "Weighted_minimal_surface_speed")
  {}
  /// `g (v + H) - grad g . n` at `q`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const
  {
    const double g = CGAL::to_double(this->g_.value(q.position));
    return g * (this->v_ + q.curvature) - CGAL::to_double(this->g_.gradient(q.position) * q.normal);
  }
  /// The terms of `F`: propagation `v g`, curvature weight `g`, advection `-grad g`.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint& q) const
  {
    const double g = CGAL::to_double(this->g_.value(q.position));
    auto t = internal::speed_terms<FrontPoint>(this->v_ * g, g);
    t.advection = -this->g_.gradient(q.position);
    return t;
  }
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`

  The region speed: `F = v` where the field's value lies in `[low, high]` (the front grows into the
  region), `-v` elsewhere (it retreats from outside). With a ramp `width > 0` the speed is continuous:
  `F = v clamp(m / width, -1, 1)` with `m = min(x - low, high - x)` the signed margin of the value `x`
  inside the range, so that a front stops exactly on the iso-surfaces `x = low` and `x = high`
  instead of chattering across them.
*/
template <class ScalarField>
class Region_speed
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;
  /// The speed of magnitude `v` for the intensity range `[low, high]` of `field`, with a ramp of
  /// `width` intensity units on each side of the range's ends (0: a step).
  /// \throws std::invalid_argument if `low > high`, `width < 0` or a parameter is NaN (`high` may be
  /// `+infinity` and `low` `-infinity`).
  Region_speed(ScalarField field, double low, double high, double v = 1, double width = 0)
    : field_(std::move(field)), low_(low), high_(high), v_(v), width_(width)
  {
    if(std::isnan(low) || std::isnan(high) || !std::isfinite(v) || !std::isfinite(width) || width < 0 ||
       !(low <= high) || low == std::numeric_limits<double>::infinity() || high == -std::numeric_limits<double>::infinity())
      internal::throw_invalid_argument("Region_speed", "parameters 'low' <= 'high', 'v' and 'width' >= 0 must be finite");
  }
  /// `v` inside the range, `-v` outside (continuous across a ramp of `width`).
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const
  {
    const double x = CGAL::to_double(field_.value(q.position));
    if(width_ == 0)
      return (x >= low_ && x <= high_) ? v_ : -v_;
    const double m = (std::min)(x - low_, high_ - x);
    return v_ * std::clamp(m / width_, -1.0, 1.0);
  }
  /// The terms of `F`: all propagation.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint& q) const
  {
    return internal::speed_terms<FrontPoint>((*this)(q), 0);
  }

private:
  ScalarField field_;
  double low_, high_, v_, width_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`
  The weighted sum `F = a F1 + b F2` of two speeds.
*/
template <class Speed1, class Speed2>
class Sum_speed
{
public:
  /// `terms()` reads the position of the front point only when those of `F1` and `F2` do.
  static constexpr bool terms_depend_on_position_only =
    internal::Terms_depend_on_position_only<Speed1>::value && internal::Terms_depend_on_position_only<Speed2>::value;
  /// `a F1 + b F2`. \throws std::invalid_argument if `a` or `b` is not finite.
  Sum_speed(Speed1 f1, Speed2 f2, double a = 1, double b = 1) : f1_(std::move(f1)), f2_(std::move(f2)), a_(a), b_(b)
  {
    if(!std::isfinite(a) || !std::isfinite(b))
      internal::throw_invalid_argument("Sum_speed", "parameters 'a' and 'b' must be finite");
  }
  /// `a F1(q) + b F2(q)`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const { return a_ * f1_(q) + b_ * f2_(q); }
  /// The weighted sum of the terms of `F1` and `F2`; only when both have `terms()`.
  template <class FrontPoint, class S1 = Speed1, class S2 = Speed2>
  auto terms(const FrontPoint& q) const
    -> decltype(std::declval<const S1&>().terms(q), std::declval<const S2&>().terms(q))
  {
    auto t1 = f1_.terms(q);
    const auto t2 = f2_.terms(q);
    t1.propagation = a_ * t1.propagation + b_ * t2.propagation;
    t1.curvature_weight = a_ * t1.curvature_weight + b_ * t2.curvature_weight;
    t1.advection = a_ * t1.advection + b_ * t2.advection;
    return t1;
  }

private:
  Speed1 f1_;
  Speed2 f2_;
  double a_, b_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`
  The product `F = F1 F2` of two speeds (for example a speed gated by a stopping field).
*/
template <class Speed1, class Speed2>
class Product_speed
{
public:
  /// `F1 F2`.
  Product_speed(Speed1 f1, Speed2 f2) : f1_(std::move(f1)), f2_(std::move(f2)) {}
  /// `F1(q) F2(q)`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const { return f1_(q) * f2_(q); }

private:
  Speed1 f1_;
  Speed2 f2_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `ScalarField_3`
  The field `g = 1` everywhere (no stopping), with a zero gradient.
*/
template <class GeomTraits>
struct Unit_field
{
  /// 1.
  double value(const typename GeomTraits::Point_3&) const { return 1; }
  /// The null vector.
  typename GeomTraits::Vector_3 gradient(const typename GeomTraits::Point_3&) const { return CGAL::NULL_VECTOR; }
};

/// \ingroup PkgDeformableSurfaceSpeeds
/// `Sum_speed(f1, f2, a, b)`.
template <class Speed1, class Speed2>
Sum_speed<Speed1, Speed2> make_sum_speed(Speed1 f1, Speed2 f2, double a = 1, double b = 1)
{
  return Sum_speed<Speed1, Speed2>(std::move(f1), std::move(f2), a, b);
}

/// \ingroup PkgDeformableSurfaceSpeeds
/// `Product_speed(f1, f2)`.
template <class Speed1, class Speed2>
Product_speed<Speed1, Speed2> make_product_speed(Speed1 f1, Speed2 f2)
{
  return Product_speed<Speed1, Speed2>(std::move(f1), std::move(f2));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
