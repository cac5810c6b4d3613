// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_PARAMETRIC_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_PARAMETRIC_SURFACE_H

/// \file parametric_surface.h
/// The tessellation of any model of `ParametricSurface_3` into a triangle mesh.

#include <DeformableSurface/internal/checks.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParametric

  Tessellates the parametric surface `surface` (a model of `ParametricSurface_3`) into `tm`
  (cleared first): a grid of `(resolution_u + 1) x (resolution_v + 1)` parameter points over the
  domain, each grid cell split into two triangles along its shorter diagonal.

  - A periodic direction shares its first and last row of the grid, so the mesh closes there.
  - A row of the grid whose points all coincide (a pole, as at the tips of a sphere or a
    superquadric) becomes a single vertex, so the mesh is closed there too, with a fan of triangles
    instead of degenerate ones.
  - Along a direction that is not periodic, a first and a last row of the grid that coincide point
    by point (as the seam of a full surface of revolution, or the ends of a closed profile that is
    not a periodic basis) are welded, so the mesh closes there as well, unless they are poles.

  Points coincide when they agree to `1e-12` of the surface's size (the diagonal of the grid
  points' bounding box) plus `1e-15` of their largest coordinate (a few units in the last place,
  so that a surface far from the origin behaves as one at the origin).

  The faces are oriented so that their normals point along `s_u x s_v`. Returns the number of faces.

  \tparam ParametricSurface a model of `ParametricSurface_3`
  \tparam TriangleMesh a model of `MutableFaceGraph` whose point type is the surface's `Point_3`

  \throws std::invalid_argument if a resolution is 0 or `resolution_u * resolution_v` is above 2^28,
  is below 3 along a direction that closes
  (periodic or welded), or is below 2 along a direction with a pole at both ends; if a point of the
  surface is not finite; or if the result would not be a valid, non-empty polygon mesh. `tm` is then
  left empty.
*/
template <class ParametricSurface, class TriangleMesh>
std::size_t tessellate_parametric_surface(const ParametricSurface& surface, TriangleMesh& tm, std::size_t resolution_u,
                                          std::size_t resolution_v)
{
  constexpr const char* where = "tessellate_parametric_surface";
  clear(tm);
  if(resolution_u == 0 || resolution_v == 0)
    internal::throw_invalid_argument(where, "the resolutions must be at least 1");
  using Point_3 = typename ParametricSurface::Point_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const bool pu = surface.is_periodic_u(), pv = surface.is_periodic_v();
  auto closed_needs_3 = [&](bool closed, std::size_t resolution, const char* name, const char* why) {
    if(closed && resolution < 3)
      internal::throw_invalid_argument(where, std::string("the surface closes along ") + name + " (" + why +
                                                "): resolution_" + name + " must be at least 3 (got " +
                                                std::to_string(resolution) + ")");
  };
  closed_needs_3(pu, resolution_u, "u", "periodic");
  closed_needs_3(pv, resolution_v, "v", "periodic");
  if(double(resolution_u) * double(resolution_v) > double(std::size_t(1) << 28))
    internal::throw_invalid_argument(where, "the resolutions are too large (more than 2^28 grid cells)");
  const std::size_t cu = pu ? resolution_u : resolution_u + 1, cv = pv ? resolution_v : resolution_v + 1;
  const auto du = surface.domain_u(), dv = surface.domain_v();
  std::vector<Point_3> points(cu * cv);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, largest = 0;
  for(std::size_t j = 0; j < cv; ++j)
    for(std::size_t i = 0; i < cu; ++i) {
      const double u = du.first + (du.second - du.first) * double(i) / double(resolution_u);
      const double v = dv.first + (dv.second - dv.first) * double(j) / double(resolution_v);
      const Point_3 p = surface.point(u, v);
      if(!internal::is_finite_point_3(p))
        internal::throw_invalid_argument(where, "the surface point at (" + std::to_string(u) + ", " + std::to_string(v) +
                                                  ") is not finite");
      points[i + cu * j] = p;
      const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      for(int k = 0; k < 3; ++k) {
        lo[k] = (std::min)(lo[k], c[k]);
        hi[k] = (std::max)(hi[k], c[k]);
        largest = (std::max)(largest, std::abs(c[k]));
      }
    }
  const double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double tol = 1e-12 * size + 1e-15 * largest, tol2 = tol * tol;
  auto sq = [](const Point_3& a, const Point_3& b) {
    const double x = CGAL::to_double(a.x() - b.x()), y = CGAL::to_double(a.y() - b.y()), z = CGAL::to_double(a.z() - b.z());
    return x * x + y * y + z * z;
  };

  // the vertex of each grid point (a union-find: the smallest grid index of a class is its vertex):
  // a pole row shares one vertex, a welded last row the vertices of the first one
  std::vector<std::size_t> id(cu * cv);
  for(std::size_t k = 0; k < id.size(); ++k)
    id[k] = k;
  auto find = [&](std::size_t k) {
    while(id[k] != k)
      k = id[k] = id[id[k]];
    return k;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if(a != b)
      id[(std::max)(a, b)] = (std::min)(a, b);
  };
  auto grid = [&](bool along_u, std::size_t row, std::size_t k) { // point k of a row along u (or along v)
    return along_u ? k + cu * row : row + cu * k;
  };
  // a row (j fixed, i = 0 .. cu - 1, along_u) or a column (i fixed, along v) whose points coincide
  auto collapse = [&](bool along_u, std::size_t row) {
    const std::size_t n = along_u ? cu : cv;
    for(std::size_t k = 1; k < n; ++k)
      if(sq(points[grid(along_u, row, k)], points[grid(along_u, row, 0)]) > tol2)
        return false;
    for(std::size_t k = 1; k < n; ++k)
      unite(grid(along_u, row, k), grid(along_u, row, 0));
    return true;
  };
  // the last row welded to the first one where they coincide point by point
  auto weld = [&](bool along_u, std::size_t last) {
    const std::size_t n = along_u ? cu : cv;
    for(std::size_t k = 0; k < n; ++k)
      if(sq(points[grid(along_u, last, k)], points[grid(along_u, 0, k)]) > tol2)
        return false;
    for(std::size_t k = 0; k < n; ++k)
      unite(grid(along_u, last, k), grid(along_u, 0, k));
    return true;
  };
  bool poles_v[2] = {false, false}, poles_u[2] = {false, false}; // the rows j = 0, cv - 1; the columns i = 0, cu - 1
  if(!pv) {
    poles_v[0] = collapse(true, 0);
    poles_v[1] = collapse(true, cv - 1);
  }
  if(!pu) {
    poles_u[0] = collapse(false, 0);
    poles_u[1] = collapse(false, cu - 1);
  }
  // (two poles are not welded: two fans meeting at one vertex are not a manifold)
  const bool welded_v = !pv && !poles_v[0] && !poles_v[1] && weld(true, cv - 1);
  const bool welded_u = !pu && !poles_u[0] && !poles_u[1] && weld(false, cu - 1);
  closed_needs_3(welded_u, resolution_u, "u", "its first and last columns of points coincide");
  closed_needs_3(welded_v, resolution_v, "v", "its first and last rows of points coincide");
  auto poles_need_2 = [&](const bool (&poles)[2], std::size_t resolution, const char* name) {
    if(poles[0] && poles[1] && resolution < 2)
      internal::throw_invalid_argument(where, std::string("the surface has a pole at both ends along ") + name +
                                                ": resolution_" + name + " must be at least 2 (got " +
                                                std::to_string(resolution) + ")");
  };
  poles_need_2(poles_v, resolution_v, "v");
  poles_need_2(poles_u, resolution_u, "u");
  for(std::size_t k = 0; k < id.size(); ++k)
    id[k] = find(k);

  auto fail = [&](const std::string& why) {
    clear(tm);
    internal::throw_invalid_argument(where, "the tessellation at the resolutions " + std::to_string(resolution_u) + " x " +
                                              std::to_string(resolution_v) + " is not a valid polygon mesh: " + why);
  };
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<vertex_descriptor> vertex(cu * cv, boost::graph_traits<TriangleMesh>::null_vertex());
  auto vertex_of = [&](std::size_t k) {
    const std::size_t r = id[k];
    if(vertex[r] == boost::graph_traits<TriangleMesh>::null_vertex()) {
      vertex[r] = add_vertex(tm);
      put(vpm, vertex[r], points[r]);
    }
    return vertex[r];
  };
  std::size_t faces = 0;
  auto at = [&](std::size_t i, std::size_t j) { return (i % cu) + cu * (j % cv); };
  for(std::size_t j = 0; j < resolution_v; ++j)
    for(std::size_t i = 0; i < resolution_u; ++i) {
      const std::size_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      std::array<std::array<std::size_t, 3>, 2> t;
      // a cell with a collapsed side keeps the diagonal that avoids a degenerate triangle
      const bool ab = id[a] == id[b], bc = id[b] == id[c], cd = id[c] == id[d], da = id[d] == id[a];
      if(ab || cd)
        t = {{{a, b, c}, {a, c, d}}};
      else if(bc || da)
        t = {{{a, b, d}, {b, c, d}}};
      else if(sq(points[a], points[c]) <= sq(points[b], points[d]))
        t = {{{a, b, c}, {a, c, d}}};
      else
        t = {{{a, b, d}, {b, c, d}}};
      for(const auto& f : t) {
        if(id[f[0]] == id[f[1]] || id[f[1]] == id[f[2]] || id[f[0]] == id[f[2]])
          continue; // a collapsed triangle
        const std::array<vertex_descriptor, 3> vs{vertex_of(f[0]), vertex_of(f[1]), vertex_of(f[2])};
        if(CGAL::Euler::add_face(vs, tm) == boost::graph_traits<TriangleMesh>::null_face())
          fail("the triangle of the cell (" + std::to_string(i) + ", " + std::to_string(j) +
               ") would make an edge or a vertex non-manifold");
        ++faces;
      }
    }
  if(faces == 0)
    fail("every triangle collapses");
  if(!CGAL::is_valid_polygon_mesh(tm))
    fail("its halfedge structure is invalid");
  return faces;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
