// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_IMAGE_FIELD_2_H
#define CGAL_DEFORMABLE_SURFACE_IMAGE_FIELD_2_H

/// \file image_field_2.h
/// `Image_field_2`: a 2D gray-level image as a scalar field in world coordinates.

#include <DeformableSurface/internal/regular_grid.h>

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_2`

  The 2D counterpart of `Image_field_3`: pixel `(i, j)` sits at `origin + (i vx, j vy)`; `value()`
  is bilinear, `gradient()` the bilinear interpolation of central differences, and outside the
  image the field takes the value of the closest point of the image box (its gradient has no
  component along an axis on which the point is outside).

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Image_field_2
{
public:
  /// \name Types
  /// @{

  using Geom_traits = GeomTraits; ///< the geometric traits (kernel)
  using FT = typename GeomTraits::FT; ///< the number type
  using Point_2 = typename GeomTraits::Point_2; ///< the point type
  using Vector_2 = typename GeomTraits::Vector_2; ///< the vector type
  /// @}

  /// Builds the image from `values` in x-fastest order (`values[i + nx j]` is pixel `(i, j)`).
  /// \throws std::invalid_argument on a zero dimension, a non-positive spacing, a size mismatch
  /// or a value that is not finite.
  Image_field_2(const std::array<std::size_t, 2>& dims, const std::array<double, 2>& spacing,
                const Point_2& origin, std::vector<double> values)
    : grid_(dims, spacing, to_coords(origin), std::move(values), "Image_field_2")
  {}

  /// Samples `field.value(p)` at the pixel positions of a `dims` grid.
  template <class ScalarField>
  static Image_field_2 sample(const ScalarField& field, const std::array<std::size_t, 2>& dims,
                              const std::array<double, 2>& spacing, const Point_2& origin)
  {
    std::vector<double> values;
    values.reserve(dims[0] * dims[1]);
    for(std::size_t j = 0; j < dims[1]; ++j)
      for(std::size_t i = 0; i < dims[0]; ++i)
        values.push_back(CGAL::to_double(
          field.value(Point_2(origin.x() + double(i) * spacing[0], origin.y() + double(j) * spacing[1]))));
    return Image_field_2(dims, spacing, origin, std::move(values));
  }

  /// The number of pixels along x and y.
  const std::array<std::size_t, 2>& dimensions() const { return grid_.dims(); }
  /// The pixel size along x and y.
  const std::array<double, 2>& spacing() const { return grid_.spacing(); }
  /// The position of pixel `(0, 0)`.
  Point_2 origin() const { return Point_2(grid_.origin()[0], grid_.origin()[1]); }
  /// The value of pixel `(i, j)`.
  double pixel(std::size_t i, std::size_t j) const { return grid_.at({i, j}); }
  /// The pixel values in x-fastest order.
  const std::vector<double>& pixels() const { return grid_.values(); }
  /// Whether `p` lies in the box spanned by the pixel positions.
  bool contains(const Point_2& p) const { return grid_.contains(to_coords(p)); }

  /// The bilinear interpolation of the pixels at `p`.
  FT value(const Point_2& p) const { return FT(grid_.value(to_coords(p))); }
  /// The gradient at `p` in world units.
  Vector_2 gradient(const Point_2& p) const
  {
    const auto g = grid_.gradient(to_coords(p));
    return Vector_2(g[0], g[1]);
  }

  /// The image convolved with a Gaussian of standard deviation `sigma` (world units).
  /// \throws std::invalid_argument if `sigma` is negative or not finite, or if `3 sigma` spans more
  /// than 2^20 pixels along an axis.
  Image_field_2 gaussian_smoothed(double sigma) const
  {
    internal::check_non_negative(sigma, "Image_field_2::gaussian_smoothed", "sigma");
    return Image_field_2(grid_.gaussian_smoothed(sigma, "Image_field_2::gaussian_smoothed"));
  }
  /// The edge-stopping field `g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)`.
  Image_field_2 edge_stopping(double sigma, double lambda = 1) const
  {
    return Image_field_2(internal::edge_stopping_grid(grid_, sigma, lambda, "Image_field_2::edge_stopping"));
  }
  /// The potential `P = -c |grad(G_sigma * I)|`.
  Image_field_2 potential(double sigma, double c = 1) const
  {
    return Image_field_2(internal::potential_grid(grid_, sigma, c, "Image_field_2::potential"));
  }

private:
  using Grid = internal::Regular_grid<2>;
  explicit Image_field_2(Grid grid) : grid_(std::move(grid)) {}
  static std::array<double, 2> to_coords(const Point_2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }
  Grid grid_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
