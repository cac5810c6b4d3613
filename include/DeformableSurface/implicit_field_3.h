// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_IMPLICIT_FIELD_3_H
#define CGAL_DEFORMABLE_SURFACE_IMPLICIT_FIELD_3_H

/// \file implicit_field_3.h
/// `Implicit_field_3`: any callable `FT(Point_3)` as a scalar field.

#include <DeformableSurface/internal/checks.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

struct No_gradient {};

template <class Point>
Point offset_along_axis(const Point& p, int axis, double h, std::integral_constant<int, 2>)
{
  return Point(p.x() + (axis == 0 ? h : 0), p.y() + (axis == 1 ? h : 0));
}
template <class Point>
Point offset_along_axis(const Point& p, int axis, double h, std::integral_constant<int, 3>)
{
  return Point(p.x() + (axis == 0 ? h : 0), p.y() + (axis == 1 ? h : 0), p.z() + (axis == 2 ? h : 0));
}

// The function, its optional analytic gradient, and central differences of step h: the body of
// Implicit_field_2 and Implicit_field_3.
template <int D, class FT, class Point, class Vector, class Function, class Gradient>
class Implicit_function
{
public:
  Implicit_function(Function f, double h, const char* where) : f_(std::move(f)), h_(h) { check_positive(h, where, "h"); }
  Implicit_function(Function f, Gradient grad) : f_(std::move(f)), grad_(std::move(grad)), h_(0) {}

  static constexpr bool has_analytic_gradient() { return !std::is_same<Gradient, No_gradient>::value; }
  FT value(const Point& p) const { return FT(f_(p)); }
  Vector gradient(const Point& p) const
  {
    if constexpr(has_analytic_gradient()) {
      return grad_(p);
    } else {
      FT g[D];
      for(int a = 0; a < D; ++a)
        g[a] = (value(offset_along_axis(p, a, h_, std::integral_constant<int, D>())) -
                value(offset_along_axis(p, a, -h_, std::integral_constant<int, D>()))) / FT(2 * h_);
      if constexpr(D == 2)
        return Vector(g[0], g[1]);
      else
        return Vector(g[0], g[1], g[2]);
    }
  }
  const Function& function() const { return f_; }

private:
  Function f_;
  Gradient grad_{};
  double h_;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  A scalar field given by a function: `value(p) = f(p)`. Its gradient is the given analytic
  gradient when there is one, otherwise central differences `(f(p + h e_i) - f(p - h e_i)) / 2h`
  with a step `h` fixed at construction. Used for implicit shapes (a sphere `|p - c| - r`, a torus)
  as targets of known shape, and to make test images with `Image_field_3::sample()`.

  Make one with `make_implicit_field()`.

  \tparam GeomTraits a model of `Kernel`.
  \tparam Function a callable `FT(const Point_3&)`.
  \tparam Gradient a callable `Vector_3(const Point_3&)`, or an internal tag when there is none.
*/
template <class GeomTraits, class Function, class Gradient = internal::No_gradient>
class Implicit_field_3
{
public:
  /// \name Types
  /// @{

  using Geom_traits = GeomTraits; ///< the geometric traits (kernel)
  using FT = typename GeomTraits::FT; ///< the number type
  using Point_3 = typename GeomTraits::Point_3; ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  /// @}

  /// The field of `f` with a central-difference gradient of step `h`.
  /// \throws std::invalid_argument if `h` is not positive.
  explicit Implicit_field_3(Function f, double h = 1e-5) : impl_(std::move(f), h, "Implicit_field_3") {}

  /// The field of `f` with the analytic gradient `grad`.
  Implicit_field_3(Function f, Gradient grad) : impl_(std::move(f), std::move(grad)) {}

  /// `f(p)`.
  FT value(const Point_3& p) const { return impl_.value(p); }

  /// The analytic gradient at `p`, or its central-difference estimate.
  Vector_3 gradient(const Point_3& p) const { return impl_.gradient(p); }

  /// Whether the gradient is analytic.
  static constexpr bool has_analytic_gradient() { return Impl::has_analytic_gradient(); }

  /// The function.
  const Function& function() const { return impl_.function(); }

private:
  using Impl = internal::Implicit_function<3, FT, Point_3, Vector_3, Function, Gradient>;
  Impl impl_;
};

/*!
  \ingroup PkgDeformableSurfaceFields
  The field of `f` with central-difference gradients of step `h`:
  `auto sphere = DS::make_implicit_field<K>([](const K::Point_3& p) { return std::sqrt(CGAL::to_double(p - CGAL::ORIGIN).squared_length()) - 1; });`
*/
template <class GeomTraits, class Function>
Implicit_field_3<GeomTraits, Function> make_implicit_field(Function f, double h = 1e-5)
{
  return Implicit_field_3<GeomTraits, Function>(std::move(f), h);
}

/*!
  \ingroup PkgDeformableSurfaceFields
  The field of `f` with the analytic gradient `grad`.
*/
template <class GeomTraits, class Function, class Gradient>
Implicit_field_3<GeomTraits, Function, Gradient> make_implicit_field(Function f, Gradient grad)
{
  return Implicit_field_3<GeomTraits, Function, Gradient>(std::move(f), std::move(grad));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
