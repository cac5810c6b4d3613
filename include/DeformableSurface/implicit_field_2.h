// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_IMPLICIT_FIELD_2_H
#define CGAL_DEFORMABLE_SURFACE_IMPLICIT_FIELD_2_H

/// \file implicit_field_2.h
/// `Implicit_field_2`: any callable `FT(Point_2)` as a 2D scalar field.

#include <DeformableSurface/implicit_field_3.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_2`

  The 2D counterpart of `Implicit_field_3`: `value(p) = f(p)`, and the gradient is the given analytic
  gradient or central differences of step `h`. Make one with `make_implicit_field_2()`.

  \tparam GeomTraits a model of `Kernel`.
  \tparam Function a callable `FT(const Point_2&)`.
  \tparam Gradient a callable `Vector_2(const Point_2&)`, or an internal tag when there is none.
*/
template <class GeomTraits, class Function, class Gradient = internal::No_gradient>
class Implicit_field_2
{
public:
  /// \name Types
  /// @{

  using Geom_traits = GeomTraits; ///< the geometric traits (kernel)
  using FT = typename GeomTraits::FT; ///< the number type
  using Point_2 = typename GeomTraits::Point_2; ///< the point type
  using Vector_2 = typename GeomTraits::Vector_2; ///< the vector type
  /// @}

  /// The field of `f` with a central-difference gradient of step `h`.
  /// \throws std::invalid_argument if `h` is not positive.
  explicit Implicit_field_2(Function f, double h = 1e-5) : impl_(std::move(f), h, "Implicit_field_2") {}
  /// The field of `f` with the analytic gradient `grad`.
  Implicit_field_2(Function f, Gradient grad) : impl_(std::move(f), std::move(grad)) {}

  /// `f(p)`.
  FT value(const Point_2& p) const { return impl_.value(p); }
  /// The analytic gradient at `p`, or its central-difference estimate.
  Vector_2 gradient(const Point_2& p) const { return impl_.gradient(p); }
  /// Whether the gradient is analytic.
  static constexpr bool has_analytic_gradient() { return Impl::has_analytic_gradient(); }
  /// The function.
  const Function& function() const { return impl_.function(); }

private:
  using Impl = internal::Implicit_function<2, FT, Point_2, Vector_2, Function, Gradient>;
  Impl impl_;
};

/*!
  \ingroup PkgDeformableSurfaceFields
  The 2D field of `f` with central-difference gradients of step `h`.
*/
template <class GeomTraits, class Function>
Implicit_field_2<GeomTraits, Function> make_implicit_field_2(Function f, double h = 1e-5)
{
  return Implicit_field_2<GeomTraits, Function>(std::move(f), h);
}

/*!
  \ingroup PkgDeformableSurfaceFields
  The 2D field of `f` with the analytic gradient `grad`.
*/
template <class GeomTraits, class Function, class Gradient>
Implicit_field_2<GeomTraits, Function, Gradient> make_implicit_field_2(Function f, Gradient grad)
{
  return Implicit_field_2<GeomTraits, Function, Gradient>(std::move(f), std::move(grad));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
