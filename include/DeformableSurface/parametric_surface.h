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
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParametric

  Tessellates the parametric surface `surface` (a model of `ParametricSurface_3`) into `tm`
  (cleared first): a grid of `(resolution_u + 1) x (resolution_v + 1)` parameter points over the
  domain, each grid cell split into two triangles along its shorter diagonal.

  - A periodic direction shares its first and last row of the grid, so the mesh closes there.
  - A row of the grid whose points all coincide (within `1e-12` of the surface's size: a pole, as
    at the tips of a sphere or a superquadric) becomes a single vertex, so the mesh is closed
    there too, with a fan of triangles instead of degenerate ones.

  The faces are oriented so that their normals point along `s_u x s_v`. Returns the number of faces.

  \tparam ParametricSurface a model of `ParametricSurface_3`
  \tparam TriangleMesh a model of `MutableFaceGraph` whose point type is the surface's `Point_3`

  \throws std::invalid_argument if a resolution is 0 or a point of the surface is not finite.
*/
template <class ParametricSurface, class TriangleMesh>
std::size_t tessellate_parametric_surface(const ParametricSurface& surface, TriangleMesh& tm, std::size_t resolution_u,
                                          std::size_t resolution_v)
{
  constexpr const char* where = "tessellate_parametric_surface";
  if(resolution_u == 0 || resolution_v == 0)
    internal::throw_invalid_argument(where, "the resolutions must be at least 1");
  using Point_3 = typename ParametricSurface::Point_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const bool pu = surface.is_periodic_u(), pv = surface.is_periodic_v();
  const std::size_t cu = pu ? resolution_u : resolution_u + 1, cv = pv ? resolution_v : resolution_v + 1;
  const auto du = surface.domain_u(), dv = surface.domain_v();
  std::vector<Point_3> points(cu * cv);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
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
      }
    }
  const double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double tol2 = (1e-12 * size) * (1e-12 * size);
  auto sq = [](const Point_3& a, const Point_3& b) {
    const double x = CGAL::to_double(a.x() - b.x()), y = CGAL::to_double(a.y() - b.y()), z = CGAL::to_double(a.z() - b.z());
    return x * x + y * y + z * z;
  };

  // the vertex of each grid point: a pole row (along u or along v) shares one vertex
  std::vector<std::size_t> id(cu * cv);
  for(std::size_t k = 0; k < id.size(); ++k)
    id[k] = k;
  auto collapse_row_v = [&](std::size_t j) { // the points (i, j), i = 0 .. cu - 1
    for(std::size_t i = 1; i < cu; ++i)
      if(sq(points[i + cu * j], points[cu * j]) > tol2)
        return;
    for(std::size_t i = 1; i < cu; ++i)
      id[i + cu * j] = id[cu * j];
  };
  auto collapse_row_u = [&](std::size_t i) { // the points (i, j), j = 0 .. cv - 1
    for(std::size_t j = 1; j < cv; ++j)
      if(sq(points[i + cu * j], points[i]) > tol2)
        return;
    for(std::size_t j = 1; j < cv; ++j)
      id[i + cu * j] = id[i];
  };
  if(!pv) {
    collapse_row_v(0);
    collapse_row_v(cv - 1);
  }
  if(!pu) {
    collapse_row_u(0);
    collapse_row_u(cu - 1);
  }

  clear(tm);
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
          continue; // a collapsed or a degenerate periodic triangle
        const std::array<vertex_descriptor, 3> vs{vertex_of(f[0]), vertex_of(f[1]), vertex_of(f[2])};
        if(CGAL::Euler::add_face(vs, tm) != boost::graph_traits<TriangleMesh>::null_face())
          ++faces;
      }
    }
  return faces;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
