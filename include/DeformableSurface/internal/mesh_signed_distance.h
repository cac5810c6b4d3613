// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_MESH_SIGNED_DISTANCE_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_MESH_SIGNED_DISTANCE_H

// The signed distance of the samples of a regular 3D grid to a closed triangle mesh (negative
// inside), exact within a band of a cell and a half around the faces, +-far beyond; and the
// marching-cubes surface of sampled values as a polygon mesh. Shared by the level set (its
// initialization from a mesh) and the intelligent flow (its re-extraction after a topology change).

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/marching.h>
#include <DeformableSurface/internal/parallel.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

// A regular 3D grid's geometry: dims samples along each axis, x fastest.
struct Grid_frame_3
{
  std::array<std::size_t, 3> dims{{0, 0, 0}};
  std::array<double, 3> spacing{{1, 1, 1}};
  std::array<double, 3> origin{{0, 0, 0}};

  std::size_t size() const { return dims[0] * dims[1] * dims[2]; }
  std::size_t linear(std::size_t i, std::size_t j, std::size_t k) const { return i + dims[0] * (j + dims[1] * k); }
  std::array<std::size_t, 3> unravel(std::size_t l) const
  {
    return {{l % dims[0], (l / dims[0]) % dims[1], l / (dims[0] * dims[1])}};
  }
  // Calls `f(l)` with the linear index of every sample of the box from `lo` to `hi` (coordinates),
  // widened by `pad` cells and clipped to the grid.
  template <class F>
  void for_each_sample(const std::array<double, 3>& lo, const std::array<double, 3>& hi, double pad, F&& f) const
  {
    std::array<std::size_t, 3> i0, i1;
    for(int a = 0; a < 3; ++a) {
      const double t0 = std::floor((lo[a] - origin[a]) / spacing[a] - pad);
      const double t1 = std::ceil((hi[a] - origin[a]) / spacing[a] + pad);
      if(!(t1 >= 0 && t0 <= double(dims[a] - 1)))
        return;
      i0[a] = std::size_t((std::max)(t0, 0.0));
      i1[a] = std::size_t((std::min)(t1, double(dims[a] - 1)));
    }
    for(std::size_t k = i0[2]; k <= i1[2]; ++k)
      for(std::size_t j = i0[1]; j <= i1[1]; ++j)
        for(std::size_t i = i0[0]; i <= i1[0]; ++i)
          f(linear(i, j, k));
  }
  std::array<double, 3> position(std::size_t l) const
  {
    const auto idx = unravel(l);
    return {{origin[0] + double(idx[0]) * spacing[0], origin[1] + double(idx[1]) * spacing[1],
             origin[2] + double(idx[2]) * spacing[2]}};
  }
};

// The signed distance to the closed triangle mesh `tm` at the samples of regular grids: exact (AABB
// tree and Side_of_triangle_mesh) at the samples within a cell and a half of a face's box, +-far at
// the others, which take the side of the connected region of such samples they belong to (one side
// test per region, by flood fill). The tree is built once, for as many grids as needed. Throws
// std::invalid_argument (from `where`) when `tm` is empty or not a closed triangle mesh.
template <class GeomTraits, class TriangleMesh, class VertexPointMap>
class Mesh_signed_distance_3
{
  using Point_3 = typename GeomTraits::Point_3;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive> >;

public:
  Mesh_signed_distance_3(const TriangleMesh& tm, VertexPointMap vpm, const char* where)
    : tm_(checked(tm, vpm, where)), vpm_(vpm), tree_(faces(tm).first, faces(tm).second, tm, vpm), side_(tree_)
  {
    tree_.accelerate_distance_queries();
  }

  template <class ConcurrencyTag>
  std::vector<double> sample(const Grid_frame_3& grid, double far) const
  {
    const auto& dims = grid.dims;
    const std::size_t n = grid.size();
    const auto point = [&](std::size_t l) {
      const auto c = grid.position(l);
      return Point_3(c[0], c[1], c[2]);
    };
    std::vector<double> values(n, std::numeric_limits<double>::quiet_NaN());
    std::vector<std::size_t> near;
    for(auto f : faces(tm_)) {
      std::array<double, 3> lo, hi;
      lo.fill(std::numeric_limits<double>::infinity());
      hi.fill(-std::numeric_limits<double>::infinity());
      for(auto v : vertices_around_face(halfedge(f, tm_), tm_)) {
        const auto& p = get(vpm_, v);
        const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
        for(int a = 0; a < 3; ++a) {
          lo[a] = (std::min)(lo[a], c[a]);
          hi[a] = (std::max)(hi[a], c[a]);
        }
      }
      grid.for_each_sample(lo, hi, 1.5, [&](std::size_t l) {
        if(std::isnan(values[l])) {
          values[l] = 0; // marked; computed below
          near.push_back(l);
        }
      });
    }
    parallel_for<ConcurrencyTag>(near.size(), [&](std::size_t s) {
      const std::size_t l = near[s];
      const Point_3 p = point(l);
      const double d = std::sqrt(CGAL::to_double(tree_.squared_distance(p)));
      values[l] = side_(p) == CGAL::ON_BOUNDED_SIDE ? -d : d;
    }, 64);
    // the other samples: one side test per connected region of them
    std::vector<std::size_t> queue;
    for(std::size_t l0 = 0; l0 < n; ++l0) {
      if(!std::isnan(values[l0]))
        continue;
      const double value = side_(point(l0)) == CGAL::ON_BOUNDED_SIDE ? -far : far;
      values[l0] = value;
      queue.assign(1, l0);
      while(!queue.empty()) {
        const std::size_t l = queue.back();
        queue.pop_back();
        const auto idx = grid.unravel(l);
        for(int a = 0; a < 3; ++a)
          for(long o : {-1L, 1L}) {
            const long t = long(idx[a]) + o;
            if(t < 0 || t >= long(dims[a]))
              continue;
            auto nb = idx;
            nb[a] = std::size_t(t);
            const std::size_t m = grid.linear(nb[0], nb[1], nb[2]);
            if(std::isnan(values[m])) {
              values[m] = value;
              queue.push_back(m);
            }
          }
      }
    }
    return values;
  }

private:
  static const TriangleMesh& checked(const TriangleMesh& tm, const VertexPointMap& vpm, const char* where)
  {
    if(faces(tm).empty())
      throw_invalid_argument(where, "the mesh is empty");
    if(!CGAL::is_triangle_mesh(tm) || !CGAL::is_closed(tm))
      throw_invalid_argument(where, "the mesh must be a closed triangle mesh");
    for(auto v : vertices(tm))
      if(!is_finite_point_3(get(vpm, v)))
        throw_invalid_argument(where, "a vertex of the mesh has a coordinate that is not finite");
    return tm;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  Tree tree_;
  CGAL::Side_of_triangle_mesh<TriangleMesh, GeomTraits, VertexPointMap> side_;
};

// The signed distance to the closed triangle mesh `tm` at every sample of `grid` (see
// Mesh_signed_distance_3).
template <class GeomTraits, class ConcurrencyTag, class TriangleMesh, class VertexPointMap>
std::vector<double> mesh_signed_distance(const Grid_frame_3& grid, const TriangleMesh& tm, VertexPointMap vpm,
                                         double far, const char* where)
{
  return Mesh_signed_distance_3<GeomTraits, TriangleMesh, VertexPointMap>(tm, vpm, where)
    .template sample<ConcurrencyTag>(grid, far);
}

// Adds the zero level of the sampled `values` to `mesh` (marching cubes; samples outside the grid
// count as `outside_value`).
template <class FaceGraph>
void marching_cubes_mesh(const Grid_frame_3& grid, const std::vector<double>& values, double outside_value,
                         FaceGraph& mesh)
{
  std::vector<std::array<double, 3> > coords;
  std::vector<std::array<std::size_t, 3> > triangles;
  marching_cubes(grid.dims, grid.spacing, grid.origin, values, outside_value, coords, triangles);
  using Mesh_point =
    typename boost::property_traits<typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Mesh_point> points;
  points.reserve(coords.size());
  for(const auto& c : coords)
    points.emplace_back(c[0], c[1], c[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
