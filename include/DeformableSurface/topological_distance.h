// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_TOPOLOGICAL_DISTANCE_H
#define CGAL_DEFORMABLE_SURFACE_TOPOLOGICAL_DISTANCE_H

/// \file topological_distance.h
/// Shortest edge-path ("topological") distances over a mesh, from one source or many.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/two_bit_color_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSweepers
  Which distance over a mesh a model measures.
*/
enum class Distance_metric
{
  TOPOLOGICAL, ///< the shortest path along the edges (Li, Ge, Wang's "topological distance"): follows the surface, needs a connected mesh
  EUCLIDEAN    ///< the straight-line distance between the positions: for meshes with bad connectivity (polygon soups of separate pieces)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct All_vertices_in_region
{
  template <class V>
  friend bool get(const All_vertices_in_region&, const V&) { return true; }
};

// The Euclidean length of an edge, or +infinity when an end is outside the region (so that the
// search never enters it).
template <class Graph, class VPM, class RegionMap>
struct Edge_length_in_region
{
  using key_type = typename boost::graph_traits<Graph>::edge_descriptor;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;

  const Graph* g;
  VPM vpm;
  RegionMap region;

  friend double get(const Edge_length_in_region& m, const key_type& e)
  {
    const auto a = source(e, *m.g), b = target(e, *m.g);
    if(!get(m.region, a) || !get(m.region, b))
      return std::numeric_limits<double>::infinity();
    const auto& p = get(m.vpm, a);
    const auto& q = get(m.vpm, b);
    const double dx = CGAL::to_double(p[0]) - CGAL::to_double(q[0]);
    const double dy = CGAL::to_double(p[1]) - CGAL::to_double(q[1]);
    const double dz = CGAL::to_double(p[2]) - CGAL::to_double(q[2]);
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSweepers

  Computes, for every vertex `v` of `tm`, the topological distance `D(v)`: the length of the
  shortest path along the edges of `tm` from `v` to the nearest vertex of `sources` (Li, Ge, Wang,
  section 3.3; with several sources, the distance to a set such as the border, their `B(v)` of
  section 4.2). It runs Boost Graph's Dijkstra search from all the sources at once, `O(n log n)`,
  and gives the exact values that the paper's FIFO-and-update procedure converges to. Vertices that
  no path reaches (another component, or outside the region) get `+infinity`.

  \tparam TriangleMesh a model of `FaceListGraph` (any polygon mesh).
  \tparam VertexRange a range of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`.
  \tparam VertexDistanceMap a model of `ReadWritePropertyMap` from vertices to `double`.

  \param tm the mesh
  \param sources the vertices at distance 0 (if empty, every distance is `+infinity`)
  \param distances receives the distances
  \param np an optional sequence of named parameters among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_index_map}
      \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
      \cgalParamDefault{an automatically indexed internal map}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_region_map}
      \cgalParamDescription{the vertices that a path may go through (`true`); the others keep `+infinity` (a source outside the region still gets 0)}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
      \cgalParamDefault{every vertex}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the largest finite distance (0 without sources).
  \throws std::invalid_argument if a source is not a vertex of `tm` or a vertex has a coordinate that
  is not finite (`distances` is unchanged).
*/
template <class TriangleMesh, class VertexRange, class VertexDistanceMap,
          class NamedParameters = parameters::Default_named_parameters>
double topological_distances(const TriangleMesh& tm, const VertexRange& sources, VertexDistanceMap distances,
                             const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto region = choose_parameter(get_parameter(np, internal_np::vertex_region_map),
                                       internal::All_vertices_in_region());
  using Weight = internal::Edge_length_in_region<TriangleMesh, std::decay_t<decltype(vpm)>, std::decay_t<decltype(region)> >;
  const Weight weight{&tm, vpm, region};

  constexpr const char* where = "topological_distances";
  for(vertex_descriptor v : vertices(tm)) {
    const auto& p = get(vpm, v); // read by operator[], as Edge_length_in_region does (any point type)
    if(!internal::is_finite_number(p[0]) || !internal::is_finite_number(p[1]) || !internal::is_finite_number(p[2]))
      internal::throw_invalid_argument(where, "a vertex has a coordinate that is not finite");
  }
  std::vector<vertex_descriptor> seeds;
  for(vertex_descriptor s : sources) {
    if(std::size_t(get(vim, s)) >= num_vertices(tm))
      internal::throw_invalid_argument(where, "a source is not a vertex of the mesh");
    seeds.push_back(s);
  }

  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(num_vertices(tm), inf);
  const auto dmap = boost::make_iterator_property_map(d.data(), vim);
  for(vertex_descriptor s : seeds)
    put(dmap, s, 0.0);
  if(!seeds.empty()) {
    boost::two_bit_color_map<std::decay_t<decltype(vim)> > color(num_vertices(tm), vim);
    boost::dijkstra_shortest_paths_no_init(tm, seeds.begin(), seeds.end(), boost::dummy_property_map(), dmap, weight,
                                           vim, std::less<double>(), boost::closed_plus<double>(inf), 0.0,
                                           boost::default_dijkstra_visitor(), color);
  }
  double largest = 0;
  for(vertex_descriptor v : vertices(tm)) {
    const double x = get(dmap, v);
    put(distances, v, x);
    if(x < inf && x > largest)
      largest = x;
  }
  return largest;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
