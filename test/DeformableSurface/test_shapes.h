// Signed distance functions of known shapes (negative inside, in voxels) and anti-aliased images of
// them (I = clamp(0.5 - sdf, 0, 1): 1 inside, 0 outside, the 0.5 iso-surface on the true surface).
#ifndef DS_TEST_SHAPES_H
#define DS_TEST_SHAPES_H

#include <DeformableSurface/image_field_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace ds_test {

using Sdf = std::function<double(double, double, double)>;

inline Sdf ball_sdf(double cx, double cy, double cz, double r)
{
  return [=](double x, double y, double z) {
    return std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) - r;
  };
}

// a solid torus of axis z
inline Sdf torus_sdf(double cx, double cy, double cz, double R, double r)
{
  return [=](double x, double y, double z) {
    const double q = std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy)) - R;
    return std::sqrt(q * q + (z - cz) * (z - cz)) - r;
  };
}

inline Sdf union_sdf(Sdf a, Sdf b)
{
  return [=](double x, double y, double z) { return (std::min)(a(x, y, z), b(x, y, z)); };
}

// a cylinder of radius r between x0 and x1 along x, through (y, z) = (cy, cz)
inline Sdf rod_sdf(double x0, double x1, double cy, double cz, double r)
{
  return [=](double x, double y, double z) {
    const double radial = std::sqrt((y - cy) * (y - cy) + (z - cz) * (z - cz)) - r;
    const double axial = (std::max)(x0 - x, x - x1);
    if(radial <= 0 || axial <= 0)
      return (std::max)(radial, axial);
    return std::sqrt(radial * radial + axial * axial);
  };
}

// an axis-aligned box of center c and half sides a
inline Sdf box_sdf(double cx, double cy, double cz, double a)
{
  return [=](double x, double y, double z) {
    const double q[3] = {std::abs(x - cx) - a, std::abs(y - cy) - a, std::abs(z - cz) - a};
    const double out = std::sqrt(std::pow((std::max)(q[0], 0.0), 2) + std::pow((std::max)(q[1], 0.0), 2) +
                                 std::pow((std::max)(q[2], 0.0), 2));
    return out + (std::min)((std::max)(q[0], (std::max)(q[1], q[2])), 0.0);
  };
}

// the n^3 image of unit voxels at the origin of the shape
template <class K>
CGAL::Deformable_surface::Image_field_3<K> shape_image(const Sdf& sdf, std::size_t n)
{
  std::vector<double> voxels(n * n * n);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < n; ++i)
        voxels[i + n * (j + n * k)] = std::clamp(0.5 - sdf(double(i), double(j), double(k)), 0.0, 1.0);
  return CGAL::Deformable_surface::Image_field_3<K>({n, n, n}, {1, 1, 1}, typename K::Point_3(0, 0, 0), voxels);
}

} // namespace ds_test

#endif
