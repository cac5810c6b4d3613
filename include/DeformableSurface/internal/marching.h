// Copyright (c) 2026 DeformableSurface contributors.
// Private helpers: the zero level of a sampled function on a regular grid, as closed oriented
// polylines (marching squares) or a closed, manifold, oriented triangle soup (marching cubes).
//
// Both treat the samples outside the grid as positive (outside), so every contour is closed. A value
// of exactly 0 counts as positive. An ambiguous face (diagonal corners of one sign, the other diagonal
// of the other) is resolved by the asymptotic decider, which depends on the face's four values only,
// so the two cells sharing the face decide alike and the surface has no holes. Each vertex is the
// crossing on one grid edge (no duplicates); crossings are kept a little away from the edge ends, so no
// face is degenerate. A cell's boundary loop is triangulated by a fan whose diagonals never join two
// vertices of one cube face (such a diagonal could also appear in the neighbouring cell and make an
// edge non-manifold), or, when no fan qualifies, around the loop's centroid.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_MARCHING_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_MARCHING_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

// The corner values of a cell, the grid around them, and the map from grid edges to soup vertices.
template <int D>
class Marching_grid
{
public:
  using Index = std::array<std::size_t, D>;
  using Coords = std::array<double, D>;

  Marching_grid(const Index& dims, const Coords& spacing, const Coords& origin, const std::vector<double>& values,
                double outside_value)
    : dims_(dims), spacing_(spacing), origin_(origin), values_(values), outside_(outside_value)
  {}

  // The value at sample c (coordinates may be -1 or dims: the virtual outside layer).
  double value(const std::array<long, D>& c) const
  {
    std::size_t l = 0, stride = 1;
    for(int a = 0; a < D; ++a) {
      if(c[a] < 0 || c[a] >= long(dims_[a]))
        return outside_;
      l += std::size_t(c[a]) * stride;
      stride *= dims_[a];
    }
    return values_[l];
  }

  // The soup vertex on the grid edge from sample c along axis a (created on first use).
  std::size_t edge_vertex(const std::array<long, D>& c, int a, double v0, double v1, std::vector<Coords>& points)
  {
    std::uint64_t key = std::uint64_t(a);
    std::uint64_t mult = D;
    for(int b = 0; b < D; ++b) {
      key += std::uint64_t(c[b] + 1) * mult;
      mult *= std::uint64_t(dims_[b] + 2);
    }
    auto it = map_.find(key);
    if(it != map_.end())
      return it->second;
    double t = v0 / (v0 - v1);
    constexpr double margin = 1e-3;
    t = t < margin ? margin : (t > 1 - margin ? 1 - margin : t);
    Coords p;
    for(int b = 0; b < D; ++b)
      p[b] = origin_[b] + (double(c[b]) + (b == a ? t : 0.0)) * spacing_[b];
    points.push_back(p);
    map_.emplace(key, points.size() - 1);
    return points.size() - 1;
  }

  const Index& dims() const { return dims_; }

private:
  Index dims_;
  Coords spacing_, origin_;
  const std::vector<double>& values_;
  double outside_;
  std::unordered_map<std::uint64_t, std::size_t> map_;
};

inline bool is_inside_value(double v) { return v < 0; }

// The segments of one square face with corner values q[0..3] in counter-clockwise order (seen from
// the side the face normal points to) and crossing ids e[0..3] on the sides (q[i], q[i+1]); each
// segment is directed with the negative corners on its right. Returns the number of segments.
inline int face_segments(const double q[4], const long e[4], long seg[2][2])
{
  unsigned mask = 0;
  for(int i = 0; i < 4; ++i)
    if(is_inside_value(q[i]))
      mask |= 1u << i;
  if(mask == 0 || mask == 15)
    return 0;
  // sides crossed, walking counter-clockwise: entering a negative run, leaving it
  auto crossed = [&](int i) { return is_inside_value(q[i]) != is_inside_value(q[(i + 1) % 4]); };
  if(mask == 5 || mask == 10) {
    // ambiguous: the asymptotic decider. The bilinear interpolant's saddle value
    // (n1 n2 - p1 p2) / (n1 + n2 - p1 - p2), with n the negative and p the positive diagonal, has a
    // negative denominator, so the negatives are joined exactly when n1 n2 > p1 p2; products commute
    // exactly, so the two cells sharing the face decide alike.
    const bool even_negative = mask == 5;
    const double nn = even_negative ? q[0] * q[2] : q[1] * q[3];
    const double pp = even_negative ? q[1] * q[3] : q[0] * q[2];
    const bool negatives_joined = nn > pp;
    // each corner whose sign is cut off gets the segment between its two sides
    int n = 0;
    for(int c = 0; c < 4; ++c) {
      const bool negative = is_inside_value(q[c]);
      if(negative == negatives_joined)
        continue; // this corner belongs to the joined pair
      const long before = e[(c + 3) % 4], after = e[c];
      // negative on the right: around a negative corner from the side before it to the side after it
      seg[n][0] = negative ? before : after;
      seg[n][1] = negative ? after : before;
      ++n;
    }
    return n;
  }
  // one segment: from the side where the walk enters the negatives to the side where it leaves them
  int enter = -1, leave = -1;
  for(int i = 0; i < 4; ++i) {
    if(!crossed(i))
      continue;
    if(is_inside_value(q[(i + 1) % 4]))
      enter = i;
    else
      leave = i;
  }
  seg[0][0] = e[enter];
  seg[0][1] = e[leave];
  return 1;
}

/// Marching squares: the closed polylines of the zero level of `values` (x-fastest), each counter-
/// clockwise around the negative region (clockwise around a hole).
inline void marching_squares(const std::array<std::size_t, 2>& dims, const std::array<double, 2>& spacing,
                             const std::array<double, 2>& origin, const std::vector<double>& values,
                             double outside_value, std::vector<std::array<double, 2> >& points,
                             std::vector<std::vector<std::size_t> >& polylines)
{
  Marching_grid<2> grid(dims, spacing, origin, values, outside_value);
  std::vector<std::size_t> next;
  for(long j = -1; j < long(dims[1]); ++j)
    for(long i = -1; i < long(dims[0]); ++i) {
      // corners counter-clockwise: (i,j) (i+1,j) (i+1,j+1) (i,j+1)
      const std::array<long, 2> c[4] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      double q[4];
      unsigned mask = 0;
      for(int k = 0; k < 4; ++k) {
        q[k] = grid.value(c[k]);
        mask |= unsigned(is_inside_value(q[k])) << k;
      }
      if(mask == 0 || mask == 15)
        continue;
      long e[4];
      for(int k = 0; k < 4; ++k) {
        const int kn = (k + 1) % 4;
        if(is_inside_value(q[k]) == is_inside_value(q[kn])) {
          e[k] = -1;
          continue;
        }
        // the side from corner k to corner kn, as the grid edge from its lower sample
        const int axis = (k % 2 == 0) ? 0 : 1;
        const bool forward = k < 2;
        const std::array<long, 2>& lo = forward ? c[k] : c[kn];
        const double v0 = forward ? q[k] : q[kn], v1 = forward ? q[kn] : q[k];
        e[k] = long(grid.edge_vertex(lo, axis, v0, v1, points));
      }
      long seg[2][2];
      const int n = face_segments(q, e, seg);
      if(next.size() < points.size())
        next.resize(points.size(), std::size_t(-1));
      // the segments have the negatives on their right: reversed, they go counter-clockwise around them
      for(int s = 0; s < n; ++s)
        next[std::size_t(seg[s][1])] = std::size_t(seg[s][0]);
    }
  next.resize(points.size(), std::size_t(-1));
  std::vector<char> done(points.size(), 0);
  for(std::size_t v = 0; v < points.size(); ++v) {
    if(done[v])
      continue;
    std::vector<std::size_t> loop;
    for(std::size_t w = v; w != std::size_t(-1) && !done[w]; w = next[w]) {
      done[w] = 1;
      loop.push_back(w);
    }
    polylines.push_back(std::move(loop));
  }
}

/// Marching cubes: the zero level of `values` (x-fastest) as a closed, manifold triangle soup whose
/// faces are oriented counter-clockwise seen from the positive side (normals towards increasing values).
inline void marching_cubes(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing,
                           const std::array<double, 3>& origin, const std::vector<double>& values,
                           double outside_value, std::vector<std::array<double, 3> >& points,
                           std::vector<std::array<std::size_t, 3> >& triangles)
{
  // corner k of a cube is at offset (k & 1, k >> 1 & 1, k >> 2 & 1); edge id = 4 * axis + the two
  // other offset bits (lower axis first)
  static const int corner_of_edge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                            {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  // faces: corners counter-clockwise seen from outside the cube
  static const int face_corners[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  static const auto edge_between = [](int c0, int c1) {
    for(int e = 0; e < 12; ++e)
      if((corner_of_edge[e][0] == c0 && corner_of_edge[e][1] == c1) ||
         (corner_of_edge[e][0] == c1 && corner_of_edge[e][1] == c0))
        return e;
    return -1;
  };
  // whether two cube edges lie on a common face
  static const auto share_face = [](int e0, int e1) {
    for(int f = 0; f < 6; ++f) {
      int hits = 0;
      for(int k = 0; k < 4; ++k) {
        const int e = edge_between(face_corners[f][k], face_corners[f][(k + 1) % 4]);
        hits += (e == e0) + (e == e1);
      }
      if(hits == 2)
        return true;
    }
    return false;
  };
  static const std::array<std::array<bool, 12>, 12> same_face = [] {
    std::array<std::array<bool, 12>, 12> t{};
    for(int a = 0; a < 12; ++a)
      for(int b = 0; b < 12; ++b)
        t[std::size_t(a)][std::size_t(b)] = a != b && share_face(a, b);
    return t;
  }();

  Marching_grid<3> grid(dims, spacing, origin, values, outside_value);
  std::vector<int> loop_edges;
  std::vector<std::size_t> loop;
  for(long k = -1; k < long(dims[2]); ++k)
    for(long j = -1; j < long(dims[1]); ++j)
      for(long i = -1; i < long(dims[0]); ++i) {
        std::array<long, 3> c[8];
        double v[8];
        unsigned mask = 0;
        for(int n = 0; n < 8; ++n) {
          c[n] = {i + (n & 1), j + (n >> 1 & 1), k + (n >> 2 & 1)};
          v[n] = grid.value(c[n]);
          mask |= unsigned(is_inside_value(v[n])) << n;
        }
        if(mask == 0 || mask == 255)
          continue;
        long vertex_of_edge[12];
        for(int e = 0; e < 12; ++e) {
          const int c0 = corner_of_edge[e][0], c1 = corner_of_edge[e][1];
          vertex_of_edge[e] = is_inside_value(v[c0]) == is_inside_value(v[c1])
                                ? -1
                                : long(grid.edge_vertex(c[c0], e / 4, v[c0], v[c1], points));
        }
        // directed segments on the faces, as cube-edge ids: next_edge[e] follows e
        int next_edge[12];
        for(int e = 0; e < 12; ++e)
          next_edge[e] = -1;
        for(int f = 0; f < 6; ++f) {
          double q[4];
          long e[4];
          for(int n = 0; n < 4; ++n) {
            q[n] = v[face_corners[f][n]];
            e[n] = edge_between(face_corners[f][n], face_corners[f][(n + 1) % 4]);
            if(vertex_of_edge[e[n]] < 0)
              e[n] = -1;
          }
          long seg[2][2];
          const int ns = face_segments(q, e, seg);
          for(int s = 0; s < ns; ++s)
            next_edge[seg[s][0]] = int(seg[s][1]);
        }
        for(int e0 = 0; e0 < 12; ++e0) {
          if(next_edge[e0] < 0)
            continue;
          loop_edges.clear();
          int e = e0;
          do {
            loop_edges.push_back(e);
            const int n = next_edge[e];
            next_edge[e] = -1;
            e = n;
          } while(e >= 0 && e != e0);
          const std::size_t m = loop_edges.size();
          loop.clear();
          for(int e : loop_edges)
            loop.push_back(std::size_t(vertex_of_edge[e]));
          if(m == 3) {
            triangles.push_back({loop[0], loop[1], loop[2]});
            continue;
          }
          // a fan from a vertex none of whose diagonals joins two vertices of one face
          std::size_t apex = m;
          for(std::size_t s = 0; s < m && apex == m; ++s) {
            bool ok = true;
            for(std::size_t d = 2; d + 1 < m && ok; ++d)
              ok = !same_face[std::size_t(loop_edges[s])][std::size_t(loop_edges[(s + d) % m])];
            if(ok)
              apex = s;
          }
          if(apex < m) {
            for(std::size_t d = 1; d + 1 < m; ++d)
              triangles.push_back({loop[apex], loop[(apex + d) % m], loop[(apex + d + 1) % m]});
            continue;
          }
          std::array<double, 3> centroid{0, 0, 0};
          for(std::size_t w : loop)
            for(int a = 0; a < 3; ++a)
              centroid[a] += points[w][a] / double(m);
          points.push_back(centroid);
          const std::size_t center = points.size() - 1;
          for(std::size_t s = 0; s < m; ++s)
            triangles.push_back({loop[s], loop[(s + 1) % m], center});
        }
      }
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
