// Signed distance functions of known shapes (negative inside, in voxels) and anti-aliased images of
// them (I = clamp(0.5 - sdf, 0, 1): 1 inside, 0 outside, the 0.5 iso-surface on the true surface).
#ifndef DS_TEST_SHAPES_H
#define DS_TEST_SHAPES_H

#include <DeformableSurface/image_field_3.h>

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>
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

// How much of the edges of the axis-aligned cube of center c and half side a the mesh `tm` has as
// sharp edges: the fraction of the middle 80% of the length of its 12 edges covered by mesh edges
// whose ends are within `tolerance` of the cube's edge and whose dihedral angle (between the face
// normals) is within `degrees` of 90.
template <class TriangleMesh>
double cube_sharp_edge_coverage(const TriangleMesh& tm, double c, double a, double tolerance = 0.25, double degrees = 10)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  auto coord = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, int i) { return double(get(vpm, v)[i]); };
  auto normal = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
    double p[3][3];
    const typename boost::graph_traits<TriangleMesh>::vertex_descriptor v[3] = {source(h, tm), target(h, tm), target(next(h, tm), tm)};
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i)
        p[k][i] = coord(v[k], i);
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double w[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    std::array<double, 3> n{{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& x : n)
      x = l > 0 ? x / l : 0;
    return n;
  };
  const double pi = std::acos(-1.0);
  double covered = 0;
  for(int axis = 0; axis < 3; ++axis)
    for(int s1 = -1; s1 <= 1; s1 += 2)
      for(int s2 = -1; s2 <= 1; s2 += 2) {
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        auto off = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) {
          return std::hypot(coord(v, u) - (c + s1 * a), coord(v, w) - (c + s2 * a));
        };
        std::vector<std::pair<double, double> > spans;
        for(auto e : edges(tm)) {
          const auto h = halfedge(e, tm);
          if(is_border_edge(h, tm) || off(source(h, tm)) > tolerance || off(target(h, tm)) > tolerance)
            continue;
          const auto n1 = normal(h), n2 = normal(opposite(h, tm));
          const double dot = std::clamp(n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2], -1.0, 1.0);
          if(std::abs(std::acos(dot) * 180 / pi - 90) <= degrees)
            spans.emplace_back((std::min)(coord(source(h, tm), axis), coord(target(h, tm), axis)),
                               (std::max)(coord(source(h, tm), axis), coord(target(h, tm), axis)));
        }
        std::sort(spans.begin(), spans.end());
        const double lo = c - 0.8 * a, hi = c + 0.8 * a;
        double reach = lo;
        for(const auto& s : spans) {
          const double from = (std::max)(s.first, reach), to = (std::min)(s.second, hi);
          if(to > from)
            covered += to - from;
          reach = (std::max)(reach, s.second);
        }
      }
  return covered / (12 * 1.6 * a);
}

} // namespace ds_test

#endif
