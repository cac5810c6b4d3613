// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_MESH_TOPOLOGY_H
#define CGAL_DEFORMABLE_SURFACE_MESH_TOPOLOGY_H

/// \file mesh_topology.h
/// The topology of a surface mesh (components, boundary loops, Euler characteristic and genus) and
/// the angle quality of its triangles.

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceOperators

  The topology of a surface mesh, as the examples report it and the tests check it.
*/
struct Mesh_topology
{
  std::size_t vertices = 0;        ///< vertices with at least one incident edge
  std::size_t edges = 0;           ///< edges
  std::size_t faces = 0;           ///< faces
  std::size_t components = 0;      ///< connected components (through edges)
  std::size_t boundary_loops = 0;  ///< cycles of border halfedges
  long euler_characteristic = 0;   ///< `V - E + F`
  /// The total genus, `(2 components - euler_characteristic - boundary_loops) / 2`: the sum over
  /// the components of their genus (a sphere 0, a torus 1, a disc 0, an annulus 0).
  long genus = 0;
  /// Whether every component is closed (no boundary loop).
  bool is_closed() const { return boundary_loops == 0; }
};

/*!
  \ingroup PkgDeformableSurfaceOperators

  Computes the `Mesh_topology` of `g` in linear time. Isolated vertices are not counted.

  \tparam FaceGraph a model of `FaceGraph`.
*/
template <class FaceGraph>
Mesh_topology mesh_topology(const FaceGraph& g)
{
  using GT = boost::graph_traits<FaceGraph>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  Mesh_topology t;
  auto seen = get(CGAL::dynamic_vertex_property_t<bool>(), g);
  for(vertex_descriptor v : vertices(g)) {
    put(seen, v, false);
    if(halfedge(v, g) != GT::null_halfedge())
      ++t.vertices;
  }
  // counted, not num_edges() / num_faces(): those include the removed elements of a
  // `Surface_mesh` that has not been garbage-collected
  for(auto e : edges(g)) {
    (void)e;
    ++t.edges;
  }
  for(auto f : faces(g)) {
    (void)f;
    ++t.faces;
  }
  // components: a search through the edges
  std::vector<vertex_descriptor> stack;
  for(vertex_descriptor v : vertices(g)) {
    if(get(seen, v) || halfedge(v, g) == GT::null_halfedge())
      continue;
    ++t.components;
    put(seen, v, true);
    stack.push_back(v);
    while(!stack.empty()) {
      const vertex_descriptor u = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(u, g), g)) {
        const vertex_descriptor w = source(h, g);
        if(!get(seen, w)) {
          put(seen, w, true);
          stack.push_back(w);
        }
      }
    }
  }
  // boundary loops
  auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), g);
  for(halfedge_descriptor h : halfedges(g))
    put(visited, h, false);
  for(halfedge_descriptor h : halfedges(g)) {
    if(!is_border(h, g) || get(visited, h))
      continue;
    ++t.boundary_loops;
    for(halfedge_descriptor c : CGAL::halfedges_around_face(h, g))
      put(visited, c, true);
  }
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  t.genus = (2 * long(t.components) - t.euler_characteristic - long(t.boundary_loops)) / 2;
  return t;
}

/*!
  \ingroup PkgDeformableSurfaceOperators

  The angles of the triangles of a mesh: the quality that a deforming or remeshed surface must keep.
*/
struct Triangle_angle_quality
{
  std::size_t triangles = 0;             ///< the triangles measured (faces of three edges)
  double minimum_angle = 0;              ///< the smallest angle of a triangle, in degrees (0 without a triangle)
  double maximum_angle = 0;              ///< the largest angle of a triangle, in degrees
  std::size_t small_angle_triangles = 0; ///< the triangles with an angle under 20 degrees
  double small_angle_fraction = 0;       ///< `small_angle_triangles / triangles` (0 without a triangle)
};

/*!
  \ingroup PkgDeformableSurfaceOperators

  The smallest and largest angles of the triangles of `tm`, and the fraction of them with an angle
  under 20 degrees, in linear time. Each angle is `atan2(|u x v|, u . v)` of the two edge vectors
  at the corner, in degrees; faces that are not triangles are skipped; a triangle with an edge of
  zero length has a smallest angle of 0 (so it counts as a small-angle triangle).

  \tparam FaceGraph a model of `FaceListGraph`.
  \tparam NamedParameters a sequence of named parameters.

  \param tm the mesh.
  \param np the named parameters below.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the positions of the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a point of a CGAL kernel}
      \cgalParamDefault{the internal vertex point map of `tm`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Triangle_angle_quality triangle_angle_quality(const FaceGraph& tm,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  constexpr double degrees = 57.295779513082320876798154814105; // 180 / pi
  // the angle at `at` of the triangle (at, u, v), in degrees
  const auto angle = [](const auto& at, const auto& u, const auto& v) {
    const double x[3] = {CGAL::to_double(u.x()) - CGAL::to_double(at.x()), CGAL::to_double(u.y()) - CGAL::to_double(at.y()),
                         CGAL::to_double(u.z()) - CGAL::to_double(at.z())};
    const double y[3] = {CGAL::to_double(v.x()) - CGAL::to_double(at.x()), CGAL::to_double(v.y()) - CGAL::to_double(at.y()),
                         CGAL::to_double(v.z()) - CGAL::to_double(at.z())};
    if((x[0] == 0 && x[1] == 0 && x[2] == 0) || (y[0] == 0 && y[1] == 0 && y[2] == 0))
      return 0.0;
    const double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    return std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), x[0] * y[0] + x[1] * y[1] + x[2] * y[2]) * degrees;
  };
  Triangle_angle_quality q;
  q.minimum_angle = 180;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
      continue;
    const auto a = get(vpm, source(h, tm));
    const auto b = get(vpm, target(h, tm));
    const auto c = get(vpm, target(next(h, tm), tm));
    double smallest = 180, largest = 0;
    for(double t : {angle(a, b, c), angle(b, c, a), angle(c, a, b)}) {
      smallest = (std::min)(smallest, t);
      largest = (std::max)(largest, t);
    }
    ++q.triangles;
    q.minimum_angle = (std::min)(q.minimum_angle, smallest);
    q.maximum_angle = (std::max)(q.maximum_angle, largest);
    if(smallest < 20)
      ++q.small_angle_triangles;
  }
  if(q.triangles == 0)
    q.minimum_angle = 0;
  else
    q.small_angle_fraction = double(q.small_angle_triangles) / double(q.triangles);
  return q;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
