// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_MESH_TOPOLOGY_H
#define CGAL_DEFORMABLE_SURFACE_MESH_TOPOLOGY_H

/// \file mesh_topology.h
/// The topology of a surface mesh: components, boundary loops, Euler characteristic and genus.

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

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

} // namespace Deformable_surface
} // namespace CGAL

#endif
