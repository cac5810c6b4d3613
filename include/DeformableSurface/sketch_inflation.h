// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SKETCH_INFLATION_H
#define CGAL_DEFORMABLE_SURFACE_SKETCH_INFLATION_H

/// \file sketch_inflation.h
/// Shape from a rough sketch: closed strokes drawn in a view plane become a closed surface, a seed
/// inflated by the intelligent flow until it stops on the silhouette of the strokes, extruded along
/// the view direction and bounded in depth by a thickness profile.

#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Origin.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields

  The plane in which a sketch is drawn: an origin `o` and two orthonormal in-plane axes `x` and
  `y`; the view direction is `w = x ^ y` (their cross product). A point `p` has the plane
  coordinates `(x . (p - o), y . (p - o))` and the depth `w . (p - o)`; the plane point `(a, b)` at
  depth `z` is `o + a x + b y + z w`.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Sketch_plane_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_2 = typename GeomTraits::Point_2;   ///< a point in plane coordinates
  using Point_3 = typename GeomTraits::Point_3;   ///< a point in space
  using Vector_3 = typename GeomTraits::Vector_3; ///< a vector in space
  /// @}

  /// How far from orthonormal the axes may be: `| |x| - 1 |`, `| |y| - 1 |` and `|x . y|` at most this.
  static constexpr double orthonormality_tolerance = 1e-6;

  /// The plane `z = 0` of the world: origin at the world's origin, axes along `x` and `y`, view
  /// direction `z`.
  Sketch_plane_3() : origin_(CGAL::ORIGIN), x_(1, 0, 0), y_(0, 1, 0), w_(0, 0, 1) {}

  /*!
    The plane through `origin` with the axes `x_axis` and `y_axis`.
    \param origin the origin `o`, the point of plane coordinates `(0, 0)`.
    \param x_axis the first in-plane axis `x`, of unit length.
    \param y_axis the second in-plane axis `y`, of unit length and orthogonal to `x_axis`.
    \throws std::invalid_argument if a coordinate is not finite or the axes are not orthonormal
    (within `orthonormality_tolerance`).
  */
  Sketch_plane_3(const Point_3& origin, const Vector_3& x_axis, const Vector_3& y_axis)
    : origin_(origin), x_(x_axis), y_(y_axis), w_(CGAL::cross_product(x_axis, y_axis))
  {
    const char* where = "Sketch_plane_3";
    if(!internal::is_finite_point_3(origin) || !internal::is_finite_point_3(CGAL::ORIGIN + x_axis) ||
       !internal::is_finite_point_3(CGAL::ORIGIN + y_axis))
      internal::throw_invalid_argument(where, "the origin and the axes must be finite");
    const double lx = std::sqrt(CGAL::to_double(x_axis.squared_length()));
    const double ly = std::sqrt(CGAL::to_double(y_axis.squared_length()));
    const double dot = CGAL::to_double(x_axis * y_axis);
    if(!(std::abs(lx - 1) <= orthonormality_tolerance && std::abs(ly - 1) <= orthonormality_tolerance &&
         std::abs(dot) <= orthonormality_tolerance)) {
      std::ostringstream os;
      os.precision(17);
      os << "the axes must be orthonormal (|x| = " << lx << ", |y| = " << ly << ", x . y = " << dot << ")";
      internal::throw_invalid_argument(where, os.str());
    }
  }

  /// The origin.
  const Point_3& origin() const { return origin_; }
  /// The first in-plane axis.
  const Vector_3& x_axis() const { return x_; }
  /// The second in-plane axis.
  const Vector_3& y_axis() const { return y_; }
  /// The view direction `x_axis() ^ y_axis()`.
  const Vector_3& view_direction() const { return w_; }

  /// The plane coordinates of `p` (of its projection along the view direction).
  Point_2 to_plane(const Point_3& p) const
  {
    const Vector_3 d = p - origin_;
    return Point_2(d * x_, d * y_);
  }
  /// The depth of `p` along the view direction.
  double depth(const Point_3& p) const { return CGAL::to_double((p - origin_) * w_); }
  /// The point of plane coordinates `q` at depth `z`.
  Point_3 to_3(const Point_2& q, double z = 0) const { return origin_ + (q.x() * x_ + q.y() * y_ + FT(z) * w_); }

private:
  Point_3 origin_;
  Vector_3 x_, y_, w_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

using Sketch_xy = std::array<double, 2>;
using Sketch_segment = std::array<double, 4>; // ax, ay, bx, by

// The squared distance from (x, y) to the segment g, and the closest point (cx, cy).
inline double sketch_segment_distance2(const Sketch_segment& g, double x, double y, double& cx, double& cy)
{
  const double dx = g[2] - g[0], dy = g[3] - g[1], l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((x - g[0]) * dx + (y - g[1]) * dy) / l2, 0.0, 1.0) : 0.0;
  cx = g[0] + t * dx;
  cy = g[1] + t * dy;
  return (x - cx) * (x - cx) + (y - cy) * (y - cy);
}

inline double sketch_segment_distance2(const Sketch_segment& g, double x, double y)
{
  double cx, cy;
  return sketch_segment_distance2(g, x, y, cx, cy);
}

// The strokes as closed polygons, checked (see Sketch_field_3): repeated points removed, the last
// point dropped when it repeats the first.
template <class StrokeRange>
std::vector<std::vector<Sketch_xy> > checked_sketch_strokes(const StrokeRange& strokes, const std::string& where)
{
  std::vector<std::vector<Sketch_xy> > out;
  std::size_t index = 0;
  for(const auto& stroke : strokes) {
    std::vector<Sketch_xy> raw;
    std::size_t j = 0;
    for(const auto& p : stroke) {
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
      if(!std::isfinite(x) || !std::isfinite(y))
        throw_invalid_argument(where, "stroke " + std::to_string(index) + " has a non-finite coordinate (point " +
                                        std::to_string(j) + ")");
      raw.push_back({x, y});
      ++j;
    }
    if(raw.size() < 3)
      throw_invalid_argument(where, "stroke " + std::to_string(index) + " has fewer than 3 points (" +
                                      std::to_string(raw.size()) + ")");
    double extent = 0;
    for(const Sketch_xy& p : raw)
      extent = (std::max)({extent, std::abs(p[0] - raw[0][0]), std::abs(p[1] - raw[0][1])});
    const double same = 1e-12 * extent;
    std::vector<Sketch_xy> pts;
    for(const Sketch_xy& p : raw)
      if(pts.empty() || std::hypot(p[0] - pts.back()[0], p[1] - pts.back()[1]) > same)
        pts.push_back(p);
    while(pts.size() > 1 && std::hypot(pts.back()[0] - pts.front()[0], pts.back()[1] - pts.front()[1]) <= same)
      pts.pop_back();
    if(pts.size() < 3)
      throw_invalid_argument(where, "stroke " + std::to_string(index) + " has fewer than 3 distinct points (" +
                                      std::to_string(pts.size()) + ")");
    double longest = 0, perimeter = 0, area = 0;
    for(std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const double l = std::hypot(pts[k + 1][0] - pts[k][0], pts[k + 1][1] - pts[k][1]);
      longest = (std::max)(longest, l);
      perimeter += l;
    }
    const double gap = std::hypot(pts.front()[0] - pts.back()[0], pts.front()[1] - pts.back()[1]);
    if(gap > 2 * longest) {
      std::ostringstream os;
      os.precision(6);
      os << "stroke " << index << " is not closed: its ends are " << gap << " apart, more than twice its longest segment ("
         << longest << ")";
      throw_invalid_argument(where, os.str());
    }
    perimeter += gap;
    // the shoelace formula on coordinates relative to the first point (on absolute coordinates, a
    // small stroke far from the origin would lose its area to cancellation)
    for(std::size_t k = 0; k < pts.size(); ++k) {
      const Sketch_xy& a = pts[k];
      const Sketch_xy& b = pts[(k + 1) % pts.size()];
      const double ax = a[0] - pts[0][0], ay = a[1] - pts[0][1], bx = b[0] - pts[0][0], by = b[1] - pts[0][1];
      area += ax * by - ay * bx;
    }
    area = 0.5 * std::abs(area);
    if(!(area > 1e-6 * perimeter * perimeter))
      throw_invalid_argument(where, "stroke " + std::to_string(index) + " is degenerate: it encloses no area");
    out.push_back(std::move(pts));
    ++index;
  }
  if(out.empty())
    throw_invalid_argument(where, "the sketch is empty: no stroke");
  return out;
}

// What the field of a sketch precomputes: the stroke segments, a grid of nodes that each know their
// nearest segment (a vector distance transform) and their signed distance, the regions inside the
// strokes (even-odd rule, 4-connected nodes) with their deepest points.
struct Sketch_grid
{
  std::vector<std::vector<Sketch_xy> > strokes;
  std::vector<Sketch_segment> segments;
  std::vector<int> segment_region; // the region on the inside of each segment (-1: none)
  std::vector<int> previous_segment, next_segment; // the neighbours of each segment along its stroke
  std::size_t nx = 0, ny = 0;
  double x0 = 0, y0 = 0, spacing = 1, thickness = 1;
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0; // the strokes' box
  std::vector<int> nearest;
  std::vector<double> signed_distance;
  std::vector<int> region;
  std::vector<Sketch_xy> deepest;
  std::vector<double> inner_distance;
  std::vector<std::size_t> region_nodes;

  double node_x(std::size_t i) const { return x0 + double(i) * spacing; }
  double node_y(std::size_t j) const { return y0 + double(j) * spacing; }

  // The signed distance d at (x, y) (negative inside), exact to the nearest segments of the four
  // nodes around, its sign from the bilinear interpolation of the nodes' signed distances; the
  // nearest segment (-1 when there is none) and the closest point on it.
  double planar(double x, double y, int& segment, double& cx, double& cy) const
  {
    segment = -1;
    if(!std::isfinite(x) || !std::isfinite(y))
      return std::numeric_limits<double>::quiet_NaN();
    const double qx = std::clamp(x, x0, node_x(nx - 1)), qy = std::clamp(y, y0, node_y(ny - 1));
    const double fx = (qx - x0) / spacing, fy = (qy - y0) / spacing;
    const std::size_t i = (std::min)(std::size_t(fx), nx - 2), j = (std::min)(std::size_t(fy), ny - 2);
    const double tx = fx - double(i), ty = fy - double(j);
    const std::size_t n00 = i + nx * j, n10 = n00 + 1, n01 = n00 + nx, n11 = n01 + 1;
    // the candidates: the nearest segments of the four nodes, and their neighbours along their
    // strokes (the nearest segment of a point changes to a neighbour where the nodes do not see it)
    int candidates[12];
    int count = 0;
    for(std::size_t n : {n00, n10, n01, n11}) {
      const int k = nearest[n];
      if(k < 0)
        continue;
      for(int c : {k, previous_segment[std::size_t(k)], next_segment[std::size_t(k)]})
        if(std::find(candidates, candidates + count, c) == candidates + count)
          candidates[count++] = c;
    }
    double best = std::numeric_limits<double>::infinity();
    for(int a = 0; a < count; ++a) {
      double px, py;
      const double d2 = sketch_segment_distance2(segments[std::size_t(candidates[a])], x, y, px, py);
      if(d2 < best) {
        best = d2;
        segment = candidates[a];
        cx = px;
        cy = py;
      }
    }
    const double b = (1 - tx) * (1 - ty) * signed_distance[n00] + tx * (1 - ty) * signed_distance[n10] +
                     (1 - tx) * ty * signed_distance[n01] + tx * ty * signed_distance[n11];
    const bool outside_grid = qx != x || qy != y;
    const double d = std::sqrt(best);
    return (b < 0 && !outside_grid) ? -d : d;
  }
  double planar(double x, double y) const
  {
    int k;
    double cx, cy;
    return planar(x, y, k, cx, cy);
  }
  double region_inner_distance(int segment) const
  {
    if(segment < 0)
      return 0;
    const int r = segment_region[std::size_t(segment)];
    return r < 0 ? 0.0 : inner_distance[std::size_t(r)];
  }

  void build(std::vector<std::vector<Sketch_xy> > closed, double grid_spacing, double t, const std::string& where)
  {
    strokes = std::move(closed);
    thickness = t;
    xmin = ymin = std::numeric_limits<double>::infinity();
    xmax = ymax = -std::numeric_limits<double>::infinity();
    for(const auto& s : strokes)
      for(std::size_t k = 0; k < s.size(); ++k) {
        const Sketch_xy& a = s[k];
        const Sketch_xy& b = s[(k + 1) % s.size()];
        const int first = int(segments.size() - k), count = int(s.size());
        previous_segment.push_back(first + (int(k) + count - 1) % count);
        next_segment.push_back(first + (int(k) + 1) % count);
        segments.push_back({a[0], a[1], b[0], b[1]});
        xmin = (std::min)(xmin, a[0]), xmax = (std::max)(xmax, a[0]);
        ymin = (std::min)(ymin, a[1]), ymax = (std::max)(ymax, a[1]);
      }
    const double size = (std::max)(xmax - xmin, ymax - ymin);
    spacing = grid_spacing > 0 ? grid_spacing : size / 256;
    check_positive(spacing, where.c_str(), "grid_spacing");
    const double margin = 0.1 * size + 3 * spacing;
    x0 = xmin - margin;
    y0 = ymin - margin;
    const double cells_x = std::ceil((xmax - xmin + 2 * margin) / spacing), cells_y = std::ceil((ymax - ymin + 2 * margin) / spacing);
    if(!(cells_x < double(max_nodes) && cells_y < double(max_nodes))) {
      std::ostringstream os;
      os << "parameter 'grid_spacing' is too small for the sketch (" << spacing << "): at most " << max_nodes
         << " grid nodes along a side";
      throw_invalid_argument(where, os.str());
    }
    nx = std::size_t(cells_x) + 1;
    ny = std::size_t(cells_y) + 1;
    const std::size_t n = nx * ny;
    nearest.assign(n, -1);
    std::vector<double> d2(n, std::numeric_limits<double>::infinity());
    // the nodes within one and a half cells of each segment
    for(std::size_t k = 0; k < segments.size(); ++k) {
      const Sketch_segment& g = segments[k];
      const double r = 1.5 * spacing;
      const auto lo = [&](double v, double origin) { return std::size_t((std::max)(0.0, std::floor((v - r - origin) / spacing))); };
      const auto hi = [&](double v, double origin, std::size_t m) {
        return (std::min)(m - 1, std::size_t((std::max)(0.0, std::ceil((v + r - origin) / spacing))));
      };
      const std::size_t i0 = lo((std::min)(g[0], g[2]), x0), i1 = hi((std::max)(g[0], g[2]), x0, nx);
      const std::size_t j0 = lo((std::min)(g[1], g[3]), y0), j1 = hi((std::max)(g[1], g[3]), y0, ny);
      for(std::size_t j = j0; j <= j1; ++j)
        for(std::size_t i = i0; i <= i1; ++i) {
          const double e = sketch_segment_distance2(g, node_x(i), node_y(j));
          const std::size_t m = i + nx * j;
          if(e < d2[m]) {
            d2[m] = e;
            nearest[m] = int(k);
          }
        }
    }
    // the nearest segments propagated over the grid (two rounds of forward and backward sweeps)
    const auto relax = [&](std::size_t m, std::size_t from, std::size_t i, std::size_t j) {
      const int k = nearest[from];
      if(k < 0 || k == nearest[m])
        return;
      const double e = sketch_segment_distance2(segments[std::size_t(k)], node_x(i), node_y(j));
      if(e < d2[m]) {
        d2[m] = e;
        nearest[m] = k;
      }
    };
    for(int round = 0; round < 2; ++round) {
      for(std::size_t j = 0; j < ny; ++j) {
        for(std::size_t i = 0; i < nx; ++i) {
          const std::size_t m = i + nx * j;
          if(i > 0)
            relax(m, m - 1, i, j);
          if(j > 0) {
            relax(m, m - nx, i, j);
            if(i > 0)
              relax(m, m - nx - 1, i, j);
            if(i + 1 < nx)
              relax(m, m - nx + 1, i, j);
          }
        }
        for(std::size_t i = nx - 1; i-- > 0;)
          relax(i + nx * j, i + 1 + nx * j, i, j);
      }
      for(std::size_t j = ny; j-- > 0;) {
        for(std::size_t i = nx; i-- > 0;) {
          const std::size_t m = i + nx * j;
          if(i + 1 < nx)
            relax(m, m + 1, i, j);
          if(j + 1 < ny) {
            relax(m, m + nx, i, j);
            if(i + 1 < nx)
              relax(m, m + nx + 1, i, j);
            if(i > 0)
              relax(m, m + nx - 1, i, j);
          }
        }
        for(std::size_t i = 1; i < nx; ++i)
          relax(i + nx * j, i - 1 + nx * j, i, j);
      }
    }
    // inside by the even-odd rule: the crossings of each row with the segments
    std::vector<char> inside(n, 0);
    std::vector<double> crossings;
    for(std::size_t j = 0; j < ny; ++j) {
      const double y = node_y(j);
      crossings.clear();
      for(const Sketch_segment& g : segments)
        if((g[1] > y) != (g[3] > y))
          crossings.push_back(g[0] + (y - g[1]) * (g[2] - g[0]) / (g[3] - g[1]));
      std::sort(crossings.begin(), crossings.end());
      std::size_t c = 0;
      for(std::size_t i = 0; i < nx; ++i) {
        const double x = node_x(i);
        while(c < crossings.size() && crossings[c] < x)
          ++c;
        inside[i + nx * j] = char(c % 2);
      }
    }
    signed_distance.resize(n);
    for(std::size_t m = 0; m < n; ++m)
      signed_distance[m] = inside[m] ? -std::sqrt(d2[m]) : std::sqrt(d2[m]);
    // the regions: 4-connected inside nodes
    region.assign(n, -1);
    std::vector<std::size_t> stack;
    for(std::size_t start = 0; start < n; ++start) {
      if(!inside[start] || region[start] >= 0)
        continue;
      const int r = int(region_nodes.size());
      region_nodes.push_back(0);
      std::size_t deepest_node = start;
      region[start] = r;
      stack.push_back(start);
      while(!stack.empty()) {
        const std::size_t m = stack.back();
        stack.pop_back();
        ++region_nodes.back();
        if(signed_distance[m] < signed_distance[deepest_node])
          deepest_node = m;
        const std::size_t i = m % nx, j = m / nx;
        const std::size_t next[4] = {i > 0 ? m - 1 : m, i + 1 < nx ? m + 1 : m, j > 0 ? m - nx : m, j + 1 < ny ? m + nx : m};
        for(std::size_t q : next)
          if(q != m && inside[q] && region[q] < 0) {
            region[q] = r;
            stack.push_back(q);
          }
      }
      // the deepest point: a pattern search of the largest inner distance from the deepest node
      double x = node_x(deepest_node % nx), y = node_y(deepest_node / nx), best = planar(x, y);
      double step = 0.5 * spacing;
      for(int iteration = 0; iteration < 200 && step > 1e-4 * spacing; ++iteration) {
        double bx = x, by = y;
        for(int a = 0; a < 8; ++a) {
          const double angle = a * CGAL_PI / 4;
          const double px = x + step * std::cos(angle), py = y + step * std::sin(angle), v = planar(px, py);
          if(v < best) {
            best = v;
            bx = px;
            by = py;
          }
        }
        if(bx == x && by == y)
          step *= 0.5;
        x = bx;
        y = by;
      }
      deepest.push_back({x, y});
      inner_distance.push_back((std::max)(0.0, -best));
    }
    // the region on the inside of each segment: the region of most of the inside nodes nearest to
    // it, else that of a neighbour along its stroke
    segment_region.assign(segments.size(), -1);
    {
      std::vector<std::vector<std::pair<int, std::size_t> > > votes(segments.size());
      for(std::size_t m = 0; m < n; ++m)
        if(region[m] >= 0 && nearest[m] >= 0) {
          auto& v = votes[std::size_t(nearest[m])];
          auto it = std::find_if(v.begin(), v.end(), [&](const std::pair<int, std::size_t>& e) { return e.first == region[m]; });
          if(it == v.end())
            v.emplace_back(region[m], 1);
          else
            ++it->second;
        }
      for(std::size_t k = 0; k < segments.size(); ++k) {
        std::size_t most = 0;
        for(const auto& e : votes[k])
          if(e.second > most) {
            most = e.second;
            segment_region[k] = e.first;
          }
      }
      std::size_t first = 0;
      for(const auto& s : strokes) {
        const std::size_t count = s.size();
        for(int pass = 0; pass < 2; ++pass)
          for(std::size_t k = 0; k < count; ++k) {
            int& r = segment_region[first + k];
            if(r < 0)
              r = segment_region[first + (k + count - 1) % count];
          }
        for(std::size_t k = count; k-- > 0;) {
          int& r = segment_region[first + k];
          if(r < 0)
            r = segment_region[first + (k + 1) % count];
        }
        first += count;
      }
    }
  }

  static constexpr std::size_t max_nodes = 2048;
  // The finest spacing of a defaulted grid, in sketch sizes: the grid then has at most
  // 1.2 * 1600 + 7 nodes along a side (a margin of 0.1 size + 3 spacings on each side), under
  // max_nodes.
  static constexpr double finest_default_spacing = 1.0 / 1600;
  static_assert(1.2 * 1600 + 8 < double(max_nodes), "the finest default grid must fit");
};

// The access of inflate_sketch() to the constructor of Sketch_field_3 that names the caller in
// its error messages.
struct Sketch_field_access;

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  The field of a sketch: closed strokes drawn in a `Sketch_plane_3` (polylines of points in plane
  coordinates) inflated into a solid, as a signed distance-like function (negative inside).

  The strokes. Each stroke is a closed polygon: its last point is joined to its first when the gap
  between them is at most twice the longest of its other segments (so that a polygon given by its
  corners, and a densely sampled stroke that ends near its start, are both closed); a larger gap is
  an error. A last point that repeats the first is dropped, as are repeated consecutive points. A
  point is inside the sketch when a ray from it crosses the strokes an odd number of times (the
  even-odd rule): a stroke inside another bounds a hole, and a region inside the hole is an island.

  The planar distance. `d(q)` is the distance from the plane point `q` to the nearest stroke,
  negative inside. A grid of nodes over the strokes' box (with a margin of a tenth of its size),
  of spacing `grid_spacing`, holds at each node its nearest stroke segment (exact near the
  strokes, propagated to the other nodes by forward and backward sweeps: a vector distance
  transform) and its side by the even-odd rule along the grid's rows. `d(q)` is then the exact
  distance to the nearest of the segments of the four nodes around `q`, with the sign of the
  bilinear interpolation of their signed distances: a few operations per evaluation, whatever the
  number of strokes. Beyond the grid the distance is to the nearest segments of the closest
  grid cell, positive.

  The thickness profile. The regions of the sketch are the connected parts of its inside (of the
  grid nodes inside, 4-connected). In a region of largest inner distance `D` (the distance from its
  deepest point to the strokes), a point at the inner distance `delta = -d` is inflated to the
  half-thickness `h(delta) = t sqrt(delta (2 D - delta))`, `t` the `thickness`: the solid of the
  sketch is `|z| <= h(-d(q))`, `z` the depth along the view direction. A cross-section at `t = 1`
  is a half-disc over the inner distance: a circle of radius `R` becomes the sphere of radius `R`, a
  ring (a circle inside a circle) a torus whose tube is as wide as the ring; other values of `t`
  scale the depth.

  The field's value is `phi(p) = sqrt((D + d)^2 + (z / t)^2) - D`, with `d` and `z` the planar
  distance and the depth of `p` and `D` that of the region inside the nearest stroke segment:
  `phi <= 0` exactly on the solid above, and `phi` is the signed distance to it for a circle and
  `t = 1` (the sphere's `|p - c| - R`); it is a distance up to a factor between `min(1, 1/t)` and
  `max(1, 1/t)` in general. On the plane outside the sketch `phi = d`. The gradient is analytic (of
  the closest point on the nearest segment).

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Sketch_field_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_2 = typename GeomTraits::Point_2;   ///< a point in plane coordinates
  using Point_3 = typename GeomTraits::Point_3;   ///< a point in space
  using Vector_3 = typename GeomTraits::Vector_3; ///< a vector in space
  using Plane = Sketch_plane_3<GeomTraits>;       ///< the sketch plane

  /// A connected region inside the strokes.
  struct Region
  {
    Point_2 deepest_point;     ///< its point farthest from the strokes (plane coordinates)
    double inner_distance = 0; ///< `D`, the distance from the deepest point to the strokes
    double half_thickness = 0; ///< `t D`, the half-thickness of the solid at the deepest point
    std::size_t grid_nodes = 0; ///< the grid nodes inside it (its area over the squared spacing)
  };
  /// @}

  /*!
    The field of the closed strokes `strokes` drawn in `plane`.

    \tparam StrokeRange a range of ranges of points with `x()` and `y()` (plane coordinates), for
            example `std::vector<std::vector<Point_2> >`.
    \tparam NamedParameters a sequence of named parameters.

    \param strokes the strokes, each a polyline of points in the plane coordinates of `plane`
           (copied: the field keeps no reference to them).
    \param plane the sketch plane.
    \param np the named parameters below.

    \cgalNamedParamsBegin
      \cgalParamNBegin{thickness}
        \cgalParamDescription{the factor `t` of the thickness profile `h = t sqrt(delta (2 D - delta))` (1: a circle becomes a sphere)}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{grid_spacing}
        \cgalParamDescription{the spacing of the grid of the planar distance, in plane units; 0 is
          the default}
        \cgalParamType{`double`, positive or 0}
        \cgalParamDefault{0: the larger side of the strokes' box over 256}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument naming the stroke when the sketch is empty, or a stroke has a
    non-finite coordinate, fewer than 3 (distinct) points, is not closed (see above) or is
    degenerate (its area, by the shoelace formula, under a millionth of its squared perimeter:
    points on a line, or a figure eight whose lobes cancel); when the strokes enclose no region;
    when `thickness` is not positive (or not finite), `grid_spacing` is negative or not finite, or
    the grid would have more than 2048 nodes along a side (a given `grid_spacing` under about
    `L / 1700`, `L` the larger side of the strokes' box).
  */
  template <class StrokeRange, class NamedParameters = parameters::Default_named_parameters>
  Sketch_field_3(const StrokeRange& strokes, const Plane& plane, const NamedParameters& np = parameters::default_values())
    : Sketch_field_3(strokes, plane, np, "Sketch_field_3")
  {}

  /// \name Field
  /// @{

  /// `phi(p)`, negative inside the inflated solid.
  FT value(const Point_3& p) const
  {
    const Point_2 q = plane_.to_plane(p);
    int k;
    double cx, cy;
    const double d = grid_->planar(CGAL::to_double(q.x()), CGAL::to_double(q.y()), k, cx, cy);
    const double big_d = grid_->region_inner_distance(k), z = plane_.depth(p) / grid_->thickness;
    return FT(std::hypot(big_d + d, z) - big_d);
  }

  /// The gradient of `phi` at `p` (the null vector where it is not defined: on the strokes in the
  /// plane, and at the deepest points).
  Vector_3 gradient(const Point_3& p) const
  {
    const Point_2 q = plane_.to_plane(p);
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y());
    int k;
    double cx = x, cy = y;
    const double d = grid_->planar(x, y, k, cx, cy);
    const double big_d = grid_->region_inner_distance(k), t = grid_->thickness, z = plane_.depth(p);
    const double s = big_d + d, rho = std::hypot(s, z / t);
    if(!(rho > 0))
      return CGAL::NULL_VECTOR;
    // grad d: from the closest point, signed
    const double l = std::hypot(x - cx, y - cy);
    double gx = 0, gy = 0;
    if(l > 0) {
      const double sign = d < 0 ? -1 : 1;
      gx = sign * (x - cx) / l;
      gy = sign * (y - cy) / l;
    }
    const double a = s / rho;
    return FT(a * gx) * plane_.x_axis() + FT(a * gy) * plane_.y_axis() + FT(z / (t * t * rho)) * plane_.view_direction();
  }
  /// @}

  /// \name Sketch
  /// @{

  /// The signed planar distance `d(q)` to the strokes at the plane point `q` (negative inside).
  double planar_distance(const Point_2& q) const { return grid_->planar(CGAL::to_double(q.x()), CGAL::to_double(q.y())); }

  /// The half-thickness `h(-d(q))` of the solid over the plane point `q` (0 outside the sketch).
  double half_thickness(const Point_2& q) const
  {
    int k;
    double cx, cy;
    const double delta = -grid_->planar(CGAL::to_double(q.x()), CGAL::to_double(q.y()), k, cx, cy);
    if(!(delta > 0))
      return 0;
    const double big_d = grid_->region_inner_distance(k);
    return grid_->thickness * std::sqrt((std::max)(0.0, delta * (2 * big_d - delta)));
  }

  /// Whether the plane point `q` is inside the sketch (even-odd rule).
  bool is_inside(const Point_2& q) const { return planar_distance(q) < 0; }

  /// The regions inside the strokes, in the order of their first grid node (rows from the lowest).
  const std::vector<Region>& regions() const { return regions_; }

  /// The strokes as closed polygons (repeated points and a closing point that repeats the first removed).
  const std::vector<std::vector<Point_2> >& strokes() const { return strokes_; }

  /// The sketch plane.
  const Plane& plane() const { return plane_; }

  /// The thickness factor `t`.
  double thickness() const { return grid_->thickness; }

  /// The spacing of the grid of the planar distance.
  double grid_spacing() const { return grid_->spacing; }

  /// The box of the strokes, in plane coordinates.
  CGAL::Bbox_2 bbox_2() const { return CGAL::Bbox_2(grid_->xmin, grid_->ymin, grid_->xmax, grid_->ymax); }

  /// The larger side of `bbox_2()`: the size of the sketch.
  double size() const { return (std::max)(grid_->xmax - grid_->xmin, grid_->ymax - grid_->ymin); }

  /// A box in space around the inflated solid: the strokes' box, and the largest half-thickness
  /// `t D` on each side of the plane, grown by `margin`.
  CGAL::Bbox_3 bbox_3(double margin = 0) const
  {
    double depth = 0;
    for(const Region& r : regions_)
      depth = (std::max)(depth, r.half_thickness);
    depth += margin;
    CGAL::Bbox_3 box;
    for(double x : {grid_->xmin - margin, grid_->xmax + margin})
      for(double y : {grid_->ymin - margin, grid_->ymax + margin})
        for(double z : {-depth, depth})
          box += plane_.to_3(Point_2(x, y), z).bbox();
    return box;
  }
  /// @}

private:
  friend struct internal::Sketch_field_access;

  // the field, its errors named after `where` (the caller)
  template <class StrokeRange, class NamedParameters>
  Sketch_field_3(const StrokeRange& strokes, const Plane& plane, const NamedParameters& np, const std::string& where)
    : plane_(plane)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double t = double(choose_parameter(get_parameter(np, internal_np::thickness), 1.0));
    internal::check_positive(t, where.c_str(), "thickness");
    const double spacing = double(choose_parameter(get_parameter(np, internal_np::grid_spacing), 0.0));
    internal::check_non_negative(spacing, where.c_str(), "grid_spacing"); // 0: the default
    auto closed = internal::checked_sketch_strokes(strokes, where);
    auto grid = std::make_shared<internal::Sketch_grid>();
    grid->build(std::move(closed), spacing, t, where);
    if(grid->inner_distance.empty())
    {
      std::ostringstream os;
      os << "the strokes enclose no region (even-odd rule) on the grid of spacing " << grid->spacing;
      internal::throw_invalid_argument(where, os.str());
    }
    grid_ = std::move(grid);
    for(std::size_t r = 0; r < grid_->inner_distance.size(); ++r) {
      Region region;
      region.deepest_point = Point_2(grid_->deepest[r][0], grid_->deepest[r][1]);
      region.inner_distance = grid_->inner_distance[r];
      region.half_thickness = t * grid_->inner_distance[r];
      region.grid_nodes = grid_->region_nodes[r];
      regions_.push_back(region);
    }
    for(const auto& s : grid_->strokes) {
      strokes_.emplace_back();
      for(const auto& p : s)
        strokes_.back().emplace_back(p[0], p[1]);
    }
  }

  Plane plane_;
  std::shared_ptr<const internal::Sketch_grid> grid_;
  std::vector<Region> regions_;
  std::vector<std::vector<Point_2> > strokes_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Sketch_field_access
{
  template <class GeomTraits, class StrokeRange, class NamedParameters>
  static Sketch_field_3<GeomTraits> make(const StrokeRange& strokes, const Sketch_plane_3<GeomTraits>& plane,
                                         const NamedParameters& np, const std::string& where)
  {
    return Sketch_field_3<GeomTraits>(strokes, plane, np, where);
  }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSpeeds

  The speed that inflates a sketch: `F = v clamp(-phi / w, -1, 1) + c H`, with `phi` a
  `Sketch_field_3`: the region speed of the inside `phi <= 0` (`Region_speed` with the range
  `(-infinity, 0]`), which grows the surface at `v` deep inside the solid and stops it on its
  boundary, plus the curvature term `c H` (`Curvature_speed`) that smooths it.

  \tparam GeomTraits the kernel of the field (a model of `Kernel`).
*/
template <class GeomTraits>
using Sketch_speed = Sum_speed<Region_speed<Sketch_field_3<GeomTraits> >, Curvature_speed>;

/*!
  \ingroup PkgDeformableSurfaceSpeeds

  The `Sketch_speed` `F = v clamp(-phi / w, -1, 1) + c H` of `field`, with `v = velocity`,
  `c = curvature_weight` and `w = width`.

  \tparam GeomTraits the kernel of the field (a model of `Kernel`).

  \param field the field `phi` of the sketch (copied; the copy shares its grid with `field`).
  \param velocity the inflation speed `v` deep inside the solid, in world units per unit time.
  \param curvature_weight the weight `c` of the mean curvature `H`, in squared world units per unit time.
  \param width the width `w` of the ramp of `F` across the boundary of the solid, in world units.

  \returns the speed, a model of `SpeedFunction` with `terms()` (so that it can drive the
  semi-implicit flow).

  \throws std::invalid_argument if `velocity` or `width` is not positive or `curvature_weight` is
  negative (or not finite).
*/
template <class GeomTraits>
Sketch_speed<GeomTraits> make_sketch_speed(const Sketch_field_3<GeomTraits>& field, double velocity,
                                           double curvature_weight, double width)
{
  internal::check_positive(velocity, "make_sketch_speed", "velocity");
  internal::check_non_negative(curvature_weight, "make_sketch_speed", "curvature_weight");
  internal::check_positive(width, "make_sketch_speed", "width");
  return make_sum_speed(Region_speed<Sketch_field_3<GeomTraits> >(field, -std::numeric_limits<double>::infinity(), 0.0,
                                                                  velocity, width),
                        Curvature_speed(curvature_weight));
}

/*!
  \ingroup PkgDeformableSurfaceModels

  The seeds of a sketch: a ball in each region of `field` at its deepest point (in the sketch
  plane), of radius half the smaller of its inner distance `D` and its half-thickness `t D`, so
  that it lies inside the inflated solid. The regions whose ball would be smaller than
  `minimum_radius` are skipped.

  \tparam GeomTraits the kernel of the field (a model of `Kernel`).

  \param field the field of the sketch.
  \param minimum_radius the smallest radius of a seed, in world units (0: every region gets one).

  \returns the seeds as `GeomTraits::Sphere_3` (center and squared radius), in the order of
  `Sketch_field_3::regions()`.
*/
template <class GeomTraits>
std::vector<typename GeomTraits::Sphere_3> sketch_seed_spheres(const Sketch_field_3<GeomTraits>& field,
                                                               double minimum_radius = 0)
{
  std::vector<typename GeomTraits::Sphere_3> seeds;
  for(const auto& r : field.regions()) {
    const double radius = 0.5 * (std::min)(r.inner_distance, r.half_thickness);
    if(radius > 0 && radius >= minimum_radius)
      seeds.emplace_back(field.plane().to_3(r.deepest_point, 0), radius * radius);
  }
  return seeds;
}

/*!
  \ingroup PkgDeformableSurfaceModels
  What `inflate_sketch()` did.
*/
struct Sketch_inflation_status
{
  std::size_t strokes = 0;          ///< strokes of the sketch
  std::size_t regions = 0;          ///< connected regions inside the strokes (even-odd rule)
  std::size_t seeds = 0;            ///< seeds placed (the regions thick enough for the target edge length)
  std::size_t components = 0;       ///< connected components of the surface
  long genus = 0;                   ///< the total genus of the surface
  std::size_t steps = 0;            ///< steps of the flow
  std::size_t merges = 0;           ///< topology changes in which fronts met and merged
  std::size_t splits = 0;           ///< topology changes in which the surface split
  std::size_t re_extractions = 0;   ///< topology changes (re-extractions of the surface, see `Intelligent_flow_3`)
  double time = 0;                  ///< the evolution time that the flow reached
  double target_edge_length = 0;    ///< the target edge length used
  double grid_spacing = 0;          ///< the spacing of the grid of the planar distance used
  double seconds = 0;               ///< wall-clock seconds of the whole call
  bool converged = false;           ///< the surface became stationary
  bool cancelled = false;           ///< a visitor stopped the flow
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Shape from a rough sketch: adds to `tm` the closed surface inflated from the closed strokes
  `strokes` drawn in `plane` (the intelligent flow of Duan and Qin applied to a sketch).

  1. the field `phi` of the sketch (`Sketch_field_3`, with the `thickness` profile);
  2. a small sphere at the deepest point of each region of the sketch (`sketch_seed_spheres()`;
     a region whose seed radius, half the smaller of `D` and `t D`, is under one target edge length
     gets no seed: it is thinner than the mesh can follow);
  3. the intelligent flow (`Intelligent_flow_3`) of the seeds under the `Sketch_speed`
     `F = v clamp(-phi / w, -1, 1) + c H`, merging where fronts meet (a ring closes into a torus),
     in the box of the solid (`Sketch_field_3::bbox_3()`) grown by two target edge lengths, until
     stationary. The sharp-edge recovery of the flow is off (an inflated sketch is smooth).

  Two strokes side by side give two components; a stroke inside another a torus. The surface is
  built in a mesh of its own and added to `tm` at the end (the other faces of `tm` are untouched):
  on an error, also one thrown by the visitor, `tm` is unchanged.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the flow's); the result does not depend on it.
  \tparam StrokeRange a range of ranges of points with `x()` and `y()`, in plane coordinates.
  \tparam GeomTraits the kernel of the plane (a model of `Kernel`), deduced from `plane`.
  \tparam TriangleMesh a model of `MutableFaceGraph` whose points are `GeomTraits::Point_3`
          (tested with `CGAL::Surface_mesh`).
  \tparam NamedParameters a sequence of named parameters.

  \param strokes the closed strokes, in the plane coordinates of `plane` (see `Sketch_field_3`).
  \param plane the sketch plane.
  \param tm the mesh that the surface is added to.
  \param np the named parameters below.

  \cgalNamedParamsBegin
    \cgalParamNBegin{thickness}
      \cgalParamDescription{the factor `t` of the thickness profile (see `Sketch_field_3`)}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{velocity}
      \cgalParamDescription{the inflation speed `v`, in world units per unit time}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{curvature_weight}
      \cgalParamDescription{the weight `c` of the mean curvature `H` in `F`, in squared world units per unit time}
      \cgalParamType{`double`}
      \cgalParamDefault{a quarter of the velocity times the target edge length}
    \cgalParamNEnd
    \cgalParamNBegin{transition_width}
      \cgalParamDescription{the width `w` of the ramp of `F` across the solid's boundary}
      \cgalParamType{`double`}
      \cgalParamDefault{the target edge length}
    \cgalParamNEnd
    \cgalParamNBegin{target_edge_length}
      \cgalParamDescription{the edge length of the surface; 0 is the default}
      \cgalParamType{`double`, positive or 0}
      \cgalParamDefault{0: the size `L` of the sketch (the larger side of its box) over 40, or less
        for a thin region: `min(L / 40, max(L / 120, m / 3))`, `m` the smallest `min(D, t D)` of
        the regions}
    \cgalParamNEnd
    \cgalParamNBegin{grid_spacing}
      \cgalParamDescription{the spacing of the grid of the planar distance (see `Sketch_field_3`); 0
        is the default}
      \cgalParamType{`double`, positive or 0}
      \cgalParamDefault{0: `min(L / 256, max(target_edge_length / 3, L / 1600))` (the grid always
        fits, whatever the target edge length)}
    \cgalParamNEnd
    \cgalParamNBegin{collision_distance}
      \cgalParamDescription{how close two fronts come before they merge (see `Intelligent_flow_3`)}
      \cgalParamType{`double`}
      \cgalParamDefault{1.5 times the target edge length}
    \cgalParamNEnd
    \cgalParamNBegin{topology_changes}
      \cgalParamDescription{whether fronts that meet merge (else they stop where they meet: a ring
        stays of genus 0, its fronts pressing on each other, and the flow may not become stationary
        before `number_of_iterations`)}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{cfl_number}
      \cgalParamDescription{the fraction of the stable time step of the flow taken}
      \cgalParamType{`double` in (0, 1]}
      \cgalParamDefault{0.25}
    \cgalParamNEnd
    \cgalParamNBegin{semi_implicit}
      \cgalParamDescription{whether the flow integrates the curvature term implicitly}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{convergence_tolerance}
      \cgalParamDescription{stationary when the vertices move less than this many target edge lengths per step (RMS, see `Intelligent_flow_3`)}
      \cgalParamType{`double`}
      \cgalParamDefault{`1e-3`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the most steps of the flow (positive)}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{10000}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after every step of the flow (`false` stops it)}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the sketch's strokes, regions and seeds, the steps and topology changes of the flow,
  whether it converged (or a visitor stopped it), the topology of the surface added to `tm`, the
  target edge length and grid spacing used, and the seconds.

  \throws std::invalid_argument for bad strokes (see `Sketch_field_3`: the message names the
  stroke), a parameter out of range (`thickness`, `velocity` or `transition_width` not positive,
  `curvature_weight`, `target_edge_length`, `grid_spacing` or `convergence_tolerance` negative,
  one of them not finite, `number_of_iterations` zero, `collision_distance` not positive,
  `cfl_number` not in (0, 1]), a given `grid_spacing` too small for the sketch, or a sketch whose
  regions are all too thin for the target edge length; `tm` is unchanged.
  \throws std::runtime_error from the flow (`Intelligent_flow_3::step()`); `tm` is unchanged. An
  exception thrown by the visitor goes through, `tm` unchanged.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class StrokeRange, class GeomTraits,
          class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Sketch_inflation_status inflate_sketch(const StrokeRange& strokes, const Sketch_plane_3<GeomTraits>& plane,
                                       TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Point_3 = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  static_assert(std::is_same<Point_3, typename GeomTraits::Point_3>::value,
                "inflate_sketch: the mesh's points must be the plane's GeomTraits::Point_3");
  const char* where = "inflate_sketch";
  const auto start = std::chrono::steady_clock::now();

  // every check before the mesh changes
  const double t = double(choose_parameter(get_parameter(np, internal_np::thickness), 1.0));
  internal::check_positive(t, where, "thickness");
  const double v = double(choose_parameter(get_parameter(np, internal_np::velocity), 1.0));
  internal::check_positive(v, where, "velocity");
  const double given_h = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), 0.0));
  internal::check_non_negative(given_h, where, "target_edge_length"); // 0: the default
  const double given_spacing = double(choose_parameter(get_parameter(np, internal_np::grid_spacing), 0.0));
  internal::check_non_negative(given_spacing, where, "grid_spacing"); // 0: the default
  const double tolerance = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 1e-3));
  internal::check_non_negative(tolerance, where, "convergence_tolerance");
  const unsigned iterations = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10000u));
  if(iterations == 0)
    internal::throw_invalid_argument(where, "parameter 'number_of_iterations' must be positive");
  const double cfl = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.25));
  internal::check_positive(cfl, where, "cfl_number");
  if(cfl > 1)
    internal::throw_invalid_argument(where, "parameter 'cfl_number' must be at most 1");
  const bool topology = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
  const bool semi = bool(choose_parameter(get_parameter(np, internal_np::semi_implicit), false));

  // the field at the default resolution tells the regions, which tell the default edge length
  using Field = Sketch_field_3<GeomTraits>;
  using Access = internal::Sketch_field_access;
  Field field = Access::make(strokes, plane, parameters::thickness(t, parameters::grid_spacing(given_spacing)), where);
  const double size = field.size();
  double h = given_h;
  if(h == 0) {
    double thinnest = std::numeric_limits<double>::infinity();
    for(const auto& r : field.regions())
      thinnest = (std::min)(thinnest, (std::min)(r.inner_distance, r.half_thickness));
    h = (std::min)(size / 40, (std::max)(size / 120, thinnest / 3));
  }
  // a defaulted grid refined to a third of the edge, but not below the finest grid that fits
  if(given_spacing == 0 && field.grid_spacing() > h / 3)
    field = Access::make(strokes, plane,
                         parameters::thickness(t, parameters::grid_spacing(
                           (std::max)(h / 3, size * internal::Sketch_grid::finest_default_spacing))),
                         where);
  const double c = double(choose_parameter(get_parameter(np, internal_np::curvature_weight), 0.25 * v * h));
  internal::check_non_negative(c, where, "curvature_weight");
  const double w = double(choose_parameter(get_parameter(np, internal_np::transition_width), h));
  internal::check_positive(w, where, "transition_width");
  const double delta = double(choose_parameter(get_parameter(np, internal_np::collision_distance), 1.5 * h));
  internal::check_positive(delta, where, "collision_distance");

  const std::vector<typename GeomTraits::Sphere_3> seeds = sketch_seed_spheres(field, h);
  if(seeds.empty()) {
    std::ostringstream os;
    os << "every region of the sketch is too thin for the target edge length " << h
       << " (a seed needs half the smaller of its inner distance and half-thickness to be at least one edge)";
    internal::throw_invalid_argument(where, os.str());
  }

  // the surface in a mesh of its own, added to tm once the flow is done
  TriangleMesh mesh;
  for(const auto& s : seeds)
    add_seed_sphere(mesh, s.center(), std::sqrt(CGAL::to_double(s.squared_radius())), h);
  const Sketch_speed<GeomTraits> speed = make_sketch_speed(field, v, c, w);
  Intelligent_flow_3<TriangleMesh, Sketch_speed<GeomTraits>, ConcurrencyTag> flow(
    mesh, speed,
    parameters::target_edge_length(h, parameters::collision_distance(delta, parameters::cfl_number(cfl,
      parameters::topology_changes(topology, parameters::semi_implicit(semi, parameters::domain(field.bbox_3(2 * h),
      parameters::convergence_tolerance(tolerance, CGAL::parameters::number_of_iterations(iterations))))))))
      .sharpness_angle(0.0));
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  const Intelligent_flow_status f = flow.run(visitor);
  const Mesh_topology topology_at_end = mesh_topology(mesh);
  CGAL::copy_face_graph(mesh, tm);

  Sketch_inflation_status status;
  status.strokes = field.strokes().size();
  status.regions = field.regions().size();
  status.seeds = seeds.size();
  status.components = topology_at_end.components;
  status.genus = topology_at_end.genus;
  status.steps = f.steps;
  status.merges = f.merges;
  status.splits = f.splits;
  status.re_extractions = f.re_extractions;
  status.time = f.time;
  status.target_edge_length = h;
  status.grid_spacing = field.grid_spacing();
  status.converged = f.converged;
  status.cancelled = f.cancelled;
  status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
