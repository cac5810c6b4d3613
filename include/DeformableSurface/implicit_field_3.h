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
  explicit Implicit_field_3(Function f, double h = 1e-5) : f_(std::move(f)), h_(h)
  {
    internal::check_positive(h, "Implicit_field_3", "h");
  }

  /// The field of `f` with the analytic gradient `grad`.
  Implicit_field_3(Function f, Gradient grad) : f_(std::move(f)), grad_(std::move(grad)), h_(0) {}

  /// `f(p)`.
  FT value(const Point_3& p) const { return FT(f_(p)); }

  /// The analytic gradient at `p`, or its central-difference estimate.
  Vector_3 gradient(const Point_3& p) const
  {
    if constexpr(has_analytic_gradient()) {
      return grad_(p);
    } else {
      const FT h(h_), two_h(2 * h_);
      const FT gx = (FT(f_(Point_3(p.x() + h, p.y(), p.z()))) - FT(f_(Point_3(p.x() - h, p.y(), p.z())))) / two_h;
      const FT gy = (FT(f_(Point_3(p.x(), p.y() + h, p.z()))) - FT(f_(Point_3(p.x(), p.y() - h, p.z())))) / two_h;
      const FT gz = (FT(f_(Point_3(p.x(), p.y(), p.z() + h))) - FT(f_(Point_3(p.x(), p.y(), p.z() - h)))) / two_h;
      return Vector_3(gx, gy, gz);
    }
  }

  /// Whether the gradient is analytic.
  static constexpr bool has_analytic_gradient() { return !std::is_same<Gradient, internal::No_gradient>::value; }

  /// The function.
  const Function& function() const { return f_; }

private:
  Function f_;
  Gradient grad_{};
  double h_;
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
