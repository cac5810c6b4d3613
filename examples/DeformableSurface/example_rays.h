// Copyright (c) 2026 DeformableSurface contributors.
// Where a line crosses a triangle mesh: what the examples (and their tests) measure a deformation
// with, e.g. the height of a bump along its normal.
#ifndef DS_EXAMPLE_RAYS_H
#define DS_EXAMPLE_RAYS_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ds_example {

// The crossings of the line o + l d (d a unit vector) with the triangles of `m`, as the signed
// distances l from `o`, in increasing order (Moller-Trumbore; triangles parallel to the line skipped).
template <class Mesh, class Point, class Vector>
std::vector<double> line_crossings(const Mesh& m, const Point& o, const Vector& d)
{
  std::vector<double> out;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const Point a = m.point(m.source(h)), b = m.point(m.target(h)), c = m.point(m.target(m.next(h)));
    const Vector e1 = b - a, e2 = c - a, p = CGAL::cross_product(d, e2);
    const double det = e1 * p;
    if(std::abs(det) < 1e-300)
      continue;
    const Vector s = o - a;
    const double u = (s * p) / det;
    if(u < 0 || u > 1)
      continue;
    const Vector q = CGAL::cross_product(s, e1);
    const double v = (d * q) / det;
    if(v < 0 || u + v > 1)
      continue;
    out.push_back((e2 * q) / det);
  }
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace ds_example

#endif
