// 2D shapes with known answers, shared by the tests of the snakes.
#ifndef DS_TEST_IMAGES_2_H
#define DS_TEST_IMAGES_2_H

#include <DeformableSurface/image_field_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ds_test {

/// `n` points on the circle (c, r), counterclockwise, the first at angle 0.
template <class Point>
std::vector<Point> circle_2(const Point& c, double r, std::size_t n)
{
  std::vector<Point> pts;
  for(std::size_t k = 0; k < n; ++k) {
    const double t = 2 * CGAL_PI * double(k) / double(n);
    pts.emplace_back(CGAL::to_double(c.x()) + r * std::cos(t), CGAL::to_double(c.y()) + r * std::sin(t));
  }
  return pts;
}

/// A disc of the image: centre and radius, in pixels.
template <class Point>
struct Disc_2
{
  Point c;
  double r;
};

/// Discs of intensity 1 on 0 in a w x w image of unit pixels (origin 0), anti-aliased:
/// `clamp(0.5 - (|x - c| - r), 0, 1)`, so that the edge is the circle of radius r.
template <class K>
CGAL::Deformable_surface::Image_field_2<K> discs_image_2(std::size_t w, const std::vector<Disc_2<typename K::Point_2> >& discs)
{
  std::vector<double> v(w * w, 0.);
  for(std::size_t j = 0; j < w; ++j)
    for(std::size_t i = 0; i < w; ++i)
      for(const auto& d : discs)
        v[i + w * j] = (std::max)(v[i + w * j], std::clamp(0.5 - (std::hypot(double(i) - CGAL::to_double(d.c.x()),
                                                                            double(j) - CGAL::to_double(d.c.y())) - d.r),
                                                           0., 1.));
  return CGAL::Deformable_surface::Image_field_2<K>({w, w}, {1, 1}, typename K::Point_2(0, 0), std::move(v));
}

} // namespace ds_test

#endif
