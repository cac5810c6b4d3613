// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_TANGENTIAL_FLOW_RECONSTRUCTION_H
#define CGAL_DEFORMABLE_SURFACE_TANGENTIAL_FLOW_RECONSTRUCTION_H

/// \file tangential_flow_reconstruction.h
/// The tangential flow (2.5D active contour): a surface grown over unorganized points from seed
/// triangles, its boundary fronts moving in the local tangent planes of the data.

#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/boundary_operators.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/spatial_hash.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Default.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceModels
  What a tangential-flow reconstruction did: returned by `reconstruct_by_tangential_flow()` and
  `Tangential_flow_reconstruction_3::run()`, and kept up to date step by step.
*/
struct Tangential_flow_status
{
  std::size_t iterations = 0;             ///< deformation steps done
  std::size_t seeds = 0;                  ///< seed triangles placed (automatic and given)
  std::size_t components = 0;             ///< connected components of the surface (sheets joined by a junction are one)
  std::size_t boundary_loops = 0;         ///< boundary loops of the surface (0 when every surface is closed; a sheet's border along a junction is not one)
  std::size_t junction_curves = 0;        ///< non-manifold junction curves (`Tangential_flow_reconstruction_3::junctions()`)
  std::size_t nonmanifold_edges = 0;      ///< edges of three faces or more of the welded surface (`weld_junctions()`)
  std::size_t vertices = 0;               ///< vertices of the mesh
  std::size_t faces = 0;                  ///< faces of the mesh
  std::size_t unvisited_points = 0;       ///< data points no front has flowed over
  std::size_t active_vertices = 0;        ///< boundary vertices still moving
  std::size_t collisions = 0;             ///< vertex-vertex and vertex-edge collisions between fronts
  std::size_t vertex_face_collisions = 0; ///< active vertices stopped by a non-adjacent interior face
  std::size_t stitches = 0;               ///< welds of two fronts while they move (on-the-fly stitching)
  std::size_t post_stitches = 0;          ///< welds of two stopped fronts (post stitching)
  std::size_t filled_holes = 0;           ///< small boundary loops closed by triangles
  std::size_t removed_components = 0;     ///< seeds that did not grow, removed at the end
  std::size_t refinement_levels = 0;      ///< levels of detail done after the initial shape
  double time = 0;                        ///< the evolution time reached (sum of the time steps)
  double seconds = 0;                     ///< wall-clock seconds of `run()`
  bool converged = false;                 ///< every front stopped (no active vertex, no stitch left)
  bool cancelled = false;                 ///< a visitor stopped the run
};

/*!
  \ingroup PkgDeformableSurfaceModels
  The state of a boundary vertex of a tangential-flow front.
*/
enum class Front_state : unsigned char
{
  ACTIVE,        ///< moves along its tangential normal
  COLLIDED,      ///< stopped by a collision with another front, waiting to be stitched
  STALLED,       ///< stopped because its tangential normal or its tangent plane was lost: on the border of an open object
  NON_MANIFOLD,  ///< stopped by a transverse face of another part of the surface: a vertex of a sheet that is attached there (a junction) when the deformation stops
  INTERIOR       ///< not on the boundary (any more)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class TriangleMesh>
struct Tangential_flow_kernel
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  using type = typename CGAL::Kernel_traits<Point>::Kernel;
};

template <class TriangleMesh>
using Default_tangential_speed = Stopped_curvature_speed<Unit_field<typename Tangential_flow_kernel<TriangleMesh>::type> >;

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceModels

  The tangential flow of Duan, Yang and Qin, "2.5D active contour for surface reconstruction"
  \cgalCite{duan2004active}: a triangle mesh grown over an unorganized point set (no normals
  needed) from seed triangles. Only the boundary of the mesh moves: each active boundary vertex
  goes along its tangential normal by the explicit step `C(t + dt) = C(t) + F n dt`, with the speed
  `F = (v + k) g` by default (`k` the tangential curvature, `v` a constant velocity, `g = 1`), and
  is projected back onto the local tangent plane of its `k` nearest data points. After each step the
  active region is relaxed (quadrisection of large faces, edge splits and collapses, valence flips,
  tangential smoothing: `relax_mesh_region()`), collisions between fronts are detected by distance
  (vertex-vertex, vertex-edge, vertex-face) and fronts that meet are stitched, on the fly while they
  move and after they stop. When a model stops and some data points are still unvisited, a new seed
  starts among them, so each object of the data becomes one connected component.

  The class is for stateful use: `step()` runs one deformation step, `run()` runs to the end, and the
  accessors give what a visitor needs to draw snapshots (the mesh, the state of each front vertex, the
  status). The one-call form is `reconstruct_by_tangential_flow()`.

  How a step works:
  1. new seeds, when no front is active: a random unvisited data point (seeded generator), its
     nearest unvisited point and the unvisited point nearest to their midpoint that is not collinear
     (`Point_set_field_3::seed_triangle()`), `number_of_seeds` at a time;
  2. growth of every active boundary vertex, with `F` clamped to `[0, 0.5 L / dt]` (`L` the target edge
     length: a front never retracts over its own mesh, nor jumps past a collision), then projection;
     a vertex whose tangent plane is lost (its position far from the centroid of its neighbours)
     stalls, and so does one farther than `L` from that centroid with no data point ahead of it within
     `maximum_gap_size` (past the border of an open object);
  3. relaxation of the faces within two rings of the active vertices, and projection of their
     vertices onto the data;
  4. collisions: an active boundary vertex within `collision_distance` of a boundary vertex (or of the
     midpoint of a boundary edge) that is not one of its neighbours along the front, on the same sheet
     (the two are in each other's tangent plane and their normals agree), is welded to it by two bridge
     triangles and an edge collapse; the notch that opens next to the weld is zipped (ears whose outer
     angle is below 70 degrees are closed by a triangle, and the two vertices that come together are
     merged) — the on-the-fly stitching; an active vertex near a non-adjacent interior face stops
     (`Front_state::NON_MANIFOLD` when the face is transverse). A weld between two boundary loops of
     one component adds a handle, so it needs the two vertices at least 16 edges apart in the mesh
     (fronts that met around a tunnel of the object; fronts that crawl through a crease of the data
     meet again a few edges away). A small loop (at most seven vertices) is closed only when it
     closes a hole: a loop whose vertices all move across its plane to one side, with unvisited
     data points ahead, is the cross-section of a thin tube that the front still climbs, and stays
     open. A lone seed triangle grows at the velocity alone (at the corners of a seed much smaller
     than `L` the tangential curvature would cancel it);
  5. post stitching, when every front has stopped: the closest pair of boundary vertices of two
     stopped fronts within `2.5 L` (facing each other) is welded, the vertices around the weld are
     activated and the growth goes on; then the holes left, boundary loops of at most 64 vertices,
     are triangulated where the triangulation lies on the data.

  When the deformation stops, every stalled boundary vertex (the border of an open object) moves
  back onto the data border: along the outward direction of the data there (from the centroid of
  its `2 k` nearest points to it, in their plane) to the outermost of those points, four times as
  the neighbours change, then onto their tangent plane; the faces around the border are relaxed
  with the border fixed. Then the chains of non-manifold vertices (section 3.2 of the paper: runs of
  boundary vertices within the collision distance of a transverse face of another part of the
  mesh, where that surface goes on at both sides of the sheet and the data behind the chain has
  the sheet's tangent plane) are attached to the surface they meet by vertex snapping: the surface
  vertex closest to the first chain vertex's projection moves there; for each next chain vertex,
  the closest vertex of the one-ring of the previous surface vertex moves to its projection when
  that is within the one-ring's reach, else a chain vertex is inserted midway first. The chain
  vertices take their surface vertices' positions; `junctions()` records the pairs, and
  `weld_junctions()` / `write_nonmanifold_soup()` give the non-manifold surface. A non-manifold
  vertex that is in no chain when the fronts stop is only collided (stitched and filled as such).
  A front vertex that has moved less than `L / 4` in 32 steps (held between two nearly touching
  surfaces) stops.

  Fronts of two seeds that meet with opposite orientations are reconciled by reversing the
  orientation of one of the two components first.

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces and an internal vertex
  point property map (tested with `CGAL::Surface_mesh`).
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`: how the projections onto the data run. Results do not depend on it.
  \tparam SpeedFunction a model of `SpeedFunction`, or `CGAL::Default` for
  `Stopped_curvature_speed<Unit_field<K>>` (`F = v + k`).
*/
template <class TriangleMesh, class ConcurrencyTag = CGAL::Parallel_if_available_tag, class SpeedFunction = CGAL::Default>
class Tangential_flow_reconstruction_3
{
public:
  /// \name Types
  /// @{

  using Triangle_mesh = TriangleMesh;   ///< the mesh type
  using Concurrency_tag = ConcurrencyTag; ///< how the projections run
  using Geom_traits = typename internal::Tangential_flow_kernel<TriangleMesh>::type; ///< the kernel
  /// the speed function type
  using Speed_function = typename CGAL::Default::Get<SpeedFunction, internal::Default_tangential_speed<TriangleMesh> >::type;
  using FT = typename Geom_traits::FT;           ///< the number type
  using Point_3 = typename Geom_traits::Point_3; ///< the point type
  using Vector_3 = typename Geom_traits::Vector_3; ///< the vector type
  using Field = Point_set_field_3<Geom_traits, ConcurrencyTag>; ///< the data field
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;     ///< a vertex
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor; ///< a halfedge
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;         ///< an edge
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;         ///< a face
  /// @}

  /// \name Construction
  /// @{

  /*!
    Prepares the reconstruction of `points` into `tm`, which must be empty. The points are copied
    into a `Point_set_field_3`.

    \tparam PointRange a model of `ConstRange` whose value type is the key type of the point map.

    \cgalNamedParamsBegin
      \cgalParamNBegin{point_map}
        \cgalParamDescription{a property map associating points to the elements of `points`}
        \cgalParamType{a model of `ReadablePropertyMap` with value type `Point_3`}
        \cgalParamDefault{`CGAL::Identity_property_map<Point_3>`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_neighbors}
        \cgalParamDescription{the number `k` of nearest points of a local tangent plane}
        \cgalParamType{`std::size_t`}
        \cgalParamDefault{10}
      \cgalParamNEnd
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the edge length `L` of the mesh}
        \cgalParamType{`double`}
        \cgalParamDefault{2 times the average spacing `s` of the points (`CGAL::compute_average_spacing()` with 6 neighbours)}
      \cgalParamNEnd
      \cgalParamNBegin{maximum_edge_length}
        \cgalParamDescription{edges of the active region longer than this are split}
        \cgalParamType{`double`}
        \cgalParamDefault{`4/3 L`}
      \cgalParamNEnd
      \cgalParamNBegin{minimum_edge_length}
        \cgalParamDescription{edges of the active region shorter than this are collapsed}
        \cgalParamType{`double`}
        \cgalParamDefault{`0.6 L`}
        \cgalParamExtra{below half of `maximum_edge_length`}
      \cgalParamNEnd
      \cgalParamNBegin{collision_distance}
        \cgalParamDescription{two fronts closer than this collide}
        \cgalParamType{`double`}
        \cgalParamDefault{`0.75 L`}
      \cgalParamNEnd
      \cgalParamNBegin{visited_distance}
        \cgalParamDescription{a data point within this distance of the mesh is visited}
        \cgalParamType{`double`}
        \cgalParamDefault{`2 s`}
      \cgalParamNEnd
      \cgalParamNBegin{maximum_gap_size}
        \cgalParamDescription{a front that has moved past its nearest points (farther than `L` from their centroid) stops there, on the border of an open surface, when no data point lies ahead of it within this distance; a narrower gap of the sampling is bridged}
        \cgalParamType{`double`}
        \cgalParamDefault{`3 L`}
      \cgalParamNEnd
      \cgalParamNBegin{velocity}
        \cgalParamDescription{the constant `v` of the default speed `F = (v + k) g`, in inverse length units (as the curvature `k`)}
        \cgalParamType{`double`}
        \cgalParamDefault{`8 / L`}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{the explicit time step `dt`}
        \cgalParamType{`double`}
        \cgalParamDefault{`0.3 L / v`: a straight front advances `0.3 L` per step}
      \cgalParamNEnd
      \cgalParamNBegin{speed_function}
        \cgalParamDescription{the speed `F` of the fronts; it then replaces `velocity`}
        \cgalParamType{a model of `SpeedFunction`}
        \cgalParamDefault{`Stopped_curvature_speed<Unit_field<K>>(v, {})`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_seeds}
        \cgalParamDescription{the seeds placed at once each time no front is active}
        \cgalParamType{`std::size_t`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{random_seed}
        \cgalParamDescription{the seed of the random generator that picks the seed points}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most deformation steps of `run()`}
        \cgalParamType{`std::size_t`}
        \cgalParamDefault{`100` times the bounding-box diagonal over `L`, plus 1000}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_refinement_levels}
        \cgalParamDescription{levels of detail after the initial shape (`refine()`, run at the end of `run()`)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{refinement_mode}
        \cgalParamDescription{how the levels refine: `GLOBAL` (piecewise-smooth Loop), `ADAPTIVE` (the faces whose fitting error is above the threshold) or `AUTOMATIC` (from the variance of the fitting error)}
        \cgalParamType{`Refinement_mode`}
        \cgalParamDefault{`Refinement_mode::AUTOMATIC`}
      \cgalParamNEnd
      \cgalParamNBegin{variance_threshold}
        \cgalParamDescription{the fitting-error variance above which a face is refined}
        \cgalParamType{`double`}
        \cgalParamDefault{`(s / 20)^2`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `tm` is not empty, there are fewer than 3 points, a coordinate
    is not finite, all points are collinear, or a parameter is out of range (a length that is not
    positive, `number_of_neighbors` below 3, `number_of_seeds` 0). `tm` is unchanged then.
  */
  template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
  Tangential_flow_reconstruction_3(const PointRange& points, TriangleMesh& tm,
                                   const NamedParameters& np = parameters::default_values())
    : tm_(tm),
      field_(checked_points(points, tm, np),
             parameters::number_of_neighbors(
               parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_neighbors), std::size_t(10)),
               np)),
      speed_(make_speed(np, 1.0)),
      state_(get(CGAL::dynamic_vertex_property_t<unsigned char>(), tm)),
      vertex_stamp_(get(CGAL::dynamic_vertex_property_t<unsigned>(), tm)),
      face_stamp_(get(CGAL::dynamic_face_property_t<unsigned>(), tm))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    constexpr const char* where = "Tangential_flow_reconstruction_3";
    check_not_collinear(where);

    spacing_ = CGAL::to_double(field_.average_spacing(6));
    if(!(spacing_ > 0))
      internal::throw_invalid_argument(where, "the points have no spread (all points coincide)");
    L_ = choose_parameter(get_parameter(np, internal_np::target_edge_length), 2 * spacing_);
    internal::check_positive(L_, where, "target_edge_length");
    max_len_ = choose_parameter(get_parameter(np, internal_np::maximum_edge_length), 4.0 / 3.0 * L_);
    min_len_ = choose_parameter(get_parameter(np, internal_np::minimum_edge_length), 0.6 * L_);
    collision_ = choose_parameter(get_parameter(np, internal_np::collision_distance), 0.75 * L_);
    visited_ = choose_parameter(get_parameter(np, internal_np::visited_distance), 2 * spacing_);
    gap_ = choose_parameter(get_parameter(np, internal_np::maximum_gap_size), 3 * L_);
    velocity_ = choose_parameter(get_parameter(np, internal_np::velocity), 8.0 / L_);
    internal::check_positive(max_len_, where, "maximum_edge_length");
    internal::check_positive(min_len_, where, "minimum_edge_length");
    if(!(min_len_ < 0.5 * max_len_))
      internal::throw_invalid_argument(where, "parameter 'minimum_edge_length' must be below half of 'maximum_edge_length'");
    internal::check_positive(collision_, where, "collision_distance");
    internal::check_positive(visited_, where, "visited_distance");
    internal::check_positive(gap_, where, "maximum_gap_size");
    internal::check_positive(velocity_, where, "velocity");
    dt_ = choose_parameter(get_parameter(np, internal_np::time_step), 0.3 * L_ / velocity_);
    internal::check_positive(dt_, where, "time_step");
    speed_ = make_speed(np, velocity_);
    seeds_at_once_ = choose_parameter(get_parameter(np, internal_np::number_of_seeds), std::size_t(1));
    if(seeds_at_once_ == 0)
      internal::throw_invalid_argument(where, "parameter 'number_of_seeds' must be at least 1");
    rng_.seed(choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u));
    const double diagonal = bbox_diagonal();
    max_iterations_ = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                       static_cast<std::size_t>(100 * diagonal / L_) + 1000);
    levels_ = choose_parameter(get_parameter(np, internal_np::number_of_refinement_levels), 0u);
    mode_ = choose_parameter(get_parameter(np, internal_np::refinement_mode), Refinement_mode::AUTOMATIC);
    variance_threshold_ = choose_parameter(get_parameter(np, internal_np::variance_threshold),
                                           (spacing_ / 20) * (spacing_ / 20));
    internal::check_non_negative(variance_threshold_, where, "variance_threshold");
  }
  /// @}

  /// \name Seeds
  /// @{

  /*!
    Adds the seed triangle `(p, q, r)` (points on or near the data; they are projected onto it).
    The next step grows it. \throws std::invalid_argument if the triangle is degenerate or a
    coordinate is not finite.
  */
  void add_seed_triangle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    constexpr const char* where = "Tangential_flow_reconstruction_3::add_seed_triangle";
    for(const Point_3* x : {&p, &q, &r})
      if(!internal::is_finite_point_3(*x))
        internal::throw_invalid_argument(where, "a seed point has a coordinate that is not finite");
    if(CGAL::collinear(p, q, r))
      internal::throw_invalid_argument(where, "the seed triangle is degenerate");
    place_seed(field_.project(p), field_.project(q), field_.project(r));
  }
  /// @}

  /// \name Evolution
  /// @{

  /*!
    Runs one deformation step (seeding first when no front is active, post stitching when all
    fronts have stopped). Returns `false` when there is nothing left to do (then the status says
    `converged`), `true` otherwise. The mesh is valid after every step.
  */
  bool step() { return advance(true); }

  /*!
    Runs `step()` until it returns `false`, the visitor stops it or `number_of_iterations` steps are
    done; then removes the components of fewer than 8 faces (seeds that did not grow), and does
    `number_of_refinement_levels` levels of detail (`refine()`). The visitor is called after every
    step with a `Step_report` (phase `"growing"`), then with phase `"refining"` after each level.

    \tparam Visitor a model of `Visitor` (or a `std::reference_wrapper` of one).
  */
  template <class Visitor = Default_visitor>
  Tangential_flow_status run(Visitor&& visitor = Visitor())
  {
    const auto start = std::chrono::steady_clock::now();
    Step_report report;
    report.maximum_iterations = max_iterations_;
    report.phase = "growing";
    while(status_.iterations < max_iterations_ && advance(false)) {
      report.iteration = status_.iterations;
      report.active = status_.active_vertices;
      report.time = time_;
      if(!internal::visit_step(visitor, report)) {
        status_.cancelled = true;
        break;
      }
    }
    if(!status_.cancelled) {
      snap_border();
      remove_small_components();
      attach_junctions();
      for(unsigned level = 0; level < levels_; ++level) {
        refine(1);
        report.phase = "refining";
        report.iteration = status_.iterations;
        if(!internal::visit_step(visitor, report)) {
          status_.cancelled = true;
          break;
        }
      }
    }
    update_status();
    status_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    internal::visit_finish(visitor, report);
    return status_;
  }

  /*!
    Does `levels` levels of detail (Duan, Yang, Qin, section 4) with `refine_by_fitting_error()`:
    piecewise-smooth Loop of the whole mesh or adaptive refinement of the faces whose fitting-error
    variance is above `variance_threshold`, as `refinement_mode` says; every new vertex is projected
    onto the local tangent plane of its `k` nearest points. Returns the refinement report.
  */
  Fitting_refinement_report refine(unsigned levels)
  {
    const Field& field = field_;
    auto distance = [&field](const Point_3& p) { return field.distance_to_surface(p); };
    auto project = [&field](const Point_3& p) { return field.project_onto_quadric(p); };
    // the junctions are creases with corners (the paper's rule for non-manifold edges): their
    // vertices keep their places, the new vertices on their edges go to the midpoints
    std::vector<std::vector<Point_3> > corners;
    for(const auto& curve : junctions_) {
      corners.emplace_back();
      for(vertex_descriptor v : curve.model)
        corners.back().push_back(pos(v));
    }
    const Fitting_refinement_report report = refine_by_fitting_error(
      tm_, distance,
      parameters::variance_threshold(variance_threshold_,
                                     parameters::refinement_mode(mode_, CGAL::parameters::number_of_iterations(levels)
                                                                          .projection_functor(project))));
    for(std::size_t c = 0; c < junctions_.size(); ++c)
      refine_junction(junctions_[c], corners[c]);
    status_.refinement_levels += report.levels;
    update_status();
    return report;
  }
  /// @}

  /// \name Access
  /// @{

  /// The mesh being grown.
  const TriangleMesh& mesh() const { return tm_; }
  /// The data field (points, tangent planes, visited marks).
  const Field& field() const { return field_; }
  /// The status so far.
  const Tangential_flow_status& status() const { return status_; }
  /// The state of boundary vertex `v` (meaningless for interior vertices).
  Front_state front_state(vertex_descriptor v) const { return static_cast<Front_state>(get(state_, v)); }
  /// Whether `v` is a boundary vertex that still moves.
  bool is_active(vertex_descriptor v) const { return front_state(v) == Front_state::ACTIVE && is_border_vertex(v); }
  /// The vertices stopped by a vertex-face collision with a transverse interior face (non-manifold
  /// candidates), in the order of detection; some may have been removed from the mesh since, and
  /// those in no junction chain were demoted to `Front_state::COLLIDED`.
  const std::vector<vertex_descriptor>& non_manifold_vertices() const { return non_manifold_; }
  /// The junction curves of the non-manifold surface (`run()` attaches them when the deformation
  /// stops): pairs of coincident vertices of two sheets of the mesh, welded by `weld_junctions()` and
  /// `write_nonmanifold_soup()`. A chain whose weld would merge two corners of a face (two chains
  /// attached along the same vertices) is not recorded: its sheet keeps a border there.
  const std::vector<Junction_curve<vertex_descriptor> >& junctions() const { return junctions_; }
  /// The average spacing `s` of the points.
  double average_spacing() const { return spacing_; }
  /// The target edge length `L`.
  double target_edge_length() const { return L_; }
  /// The time step `dt`.
  double time_step() const { return dt_; }
  /// @}

private:
  // ---------------------------------------------------------------- construction helpers
  template <class PointRange, class NamedParameters>
  static const PointRange& checked_points(const PointRange& points, const TriangleMesh& tm, const NamedParameters& np)
  {
    constexpr const char* where = "Tangential_flow_reconstruction_3";
    if(!CGAL::is_empty(tm))
      internal::throw_invalid_argument(where, "the output mesh must be empty");
    const std::size_t n = static_cast<std::size_t>(std::distance(std::begin(points), std::end(points)));
    if(n < 3)
      internal::throw_invalid_argument(where, "at least 3 points are needed, got " + std::to_string(n));
    // checked here too, so that the message names this class rather than its point-set field
    if(parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_neighbors), std::size_t(10)) < 3)
      internal::throw_invalid_argument(where, "parameter 'number_of_neighbors' must be at least 3");
    const auto point_map = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::get_const_point_map(points, np);
    std::size_t i = 0;
    for(const auto& item : points) {
      if(!internal::is_finite_point_3(get(point_map, item)))
        internal::throw_invalid_argument(where, "point " + std::to_string(i) + " has a coordinate that is not finite");
      ++i;
    }
    return points;
  }

  template <class NamedParameters>
  static Speed_function make_speed(const NamedParameters& np, double v)
  {
    using parameters::get_parameter;
    using Given = std::decay_t<decltype(get_parameter(np, internal_np::speed_function))>;
    if constexpr(std::is_same<Given, CGAL::internal_np::Param_not_found>::value)
      return Speed_function(v, Unit_field<Geom_traits>());
    else
      return get_parameter(np, internal_np::speed_function);
  }

  void check_not_collinear(const char* where) const
  {
    // the covariance of all the points: its middle eigenvalue vanishes when they are collinear
    const std::size_t n = field_.size();
    double c[3] = {0, 0, 0};
    for(std::size_t i = 0; i < n; ++i)
      for(int d = 0; d < 3; ++d)
        c[d] += CGAL::to_double(field_.point(i)[d]) / double(n);
    double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for(std::size_t i = 0; i < n; ++i) {
      double x[3];
      for(int d = 0; d < 3; ++d)
        x[d] = CGAL::to_double(field_.point(i)[d]) - c[d];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b)
          m[a][b] += x[a] * x[b];
    }
    // collinear iff the covariance has rank <= 1: every 2x2 minor vanishes (relative to the trace)
    const double trace = m[0][0] + m[1][1] + m[2][2];
    double minor = 0;
    for(int a = 0; a < 3; ++a)
      for(int b = a + 1; b < 3; ++b)
        minor += m[a][a] * m[b][b] - m[a][b] * m[a][b];
    if(!(trace > 0) || !(minor > 1e-12 * trace * trace))
      internal::throw_invalid_argument(where, "all points are collinear (or coincide): no surface to reconstruct");
  }

  double bbox_diagonal() const
  {
    CGAL::Bbox_3 box;
    for(std::size_t i = 0; i < field_.size(); ++i)
      box += field_.point(i).bbox();
    return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin()));
  }

  // ---------------------------------------------------------------- mesh helpers
  const Point_3& pos(vertex_descriptor v) const { return get(CGAL::vertex_point, tm_, v); }
  void set_pos(vertex_descriptor v, const Point_3& p) { put(get(CGAL::vertex_point, tm_), v, p); }
  void set_state(vertex_descriptor v, Front_state s) { put(state_, v, static_cast<unsigned char>(s)); }

  // a stamp that no element has yet (after 2^32 of them, every stamp is cleared first)
  template <class StampMap, class Range>
  static unsigned next_generation(StampMap& stamp, unsigned& generation, const Range& all)
  {
    if(++generation == 0) {
      for(auto x : all)
        put(stamp, x, 0u);
      generation = 1;
    }
    return generation;
  }
  unsigned next_vertex_generation() const { return next_generation(vertex_stamp_, vertex_generation_, vertices(tm_)); }
  unsigned next_face_generation() const { return next_generation(face_stamp_, face_generation_, faces(tm_)); }

  // sorts `xs` and removes its repeated elements (marked off in one pass first: the lists
  // gathered around the front repeat each element several times)
  template <class Descriptor, class StampMap>
  static void remove_repeated(std::vector<Descriptor>& xs, StampMap& stamp, unsigned generation)
  {
    xs.erase(std::remove_if(xs.begin(), xs.end(),
                            [&](Descriptor x) {
                              if(get(stamp, x) == generation)
                                return true;
                              put(stamp, x, generation);
                              return false;
                            }),
             xs.end());
    std::sort(xs.begin(), xs.end());
  }
  void remove_repeated(std::vector<vertex_descriptor>& vs) const { remove_repeated(vs, vertex_stamp_, next_vertex_generation()); }
  void remove_repeated(std::vector<face_descriptor>& fs) const { remove_repeated(fs, face_stamp_, next_face_generation()); }
  static double len(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }
  double dist(vertex_descriptor a, vertex_descriptor b) const { return len(pos(b) - pos(a)); }

  bool is_border_vertex(vertex_descriptor v) const { return border_in(v) != boost::graph_traits<TriangleMesh>::null_halfedge(); }

  // the border halfedge whose target is `v`, or null
  halfedge_descriptor border_in(vertex_descriptor v) const
  {
    const halfedge_descriptor h0 = halfedge(v, tm_);
    if(h0 == boost::graph_traits<TriangleMesh>::null_halfedge())
      return h0;
    for(halfedge_descriptor h : halfedges_around_target(h0, tm_))
      if(is_border(h, tm_))
        return h;
    return boost::graph_traits<TriangleMesh>::null_halfedge();
  }

  Vector_3 face_normal(face_descriptor f) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    const Point_3& a = pos(source(h, tm_));
    return CGAL::cross_product(pos(target(h, tm_)) - a, pos(target(next(h, tm_), tm_)) - a);
  }

  // the area-weighted normal of the faces around `v`, normalised
  Vector_3 vertex_normal(vertex_descriptor v) const
  {
    Vector_3 n = CGAL::NULL_VECTOR;
    for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
      if(f != boost::graph_traits<TriangleMesh>::null_face())
        n = n + face_normal(f);
    const double l = len(n);
    return l > 0 ? n / l : n;
  }

  // the outer angle of the boundary at `v`: 2 pi minus the angles of its faces at `v`
  double outer_angle(vertex_descriptor v) const
  {
    double sum = 0;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm_), tm_)) {
      if(is_border(h, tm_))
        continue;
      const Vector_3 a = pos(source(h, tm_)) - pos(v), b = pos(target(next(h, tm_), tm_)) - pos(v);
      const double la = len(a), lb = len(b);
      if(la > 0 && lb > 0)
        sum += std::acos((std::max)(-1.0, (std::min)(1.0, CGAL::to_double(a * b) / (la * lb))));
    }
    return 2 * CGAL_PI - sum;
  }

  // the mesh distance (in edges) below which a weld of two loops of one component is not a handle
  static constexpr int handle_hops = 16;

  // whether b is within `hops` steps of a along a's boundary loop
  bool near_along_front(halfedge_descriptor ha, vertex_descriptor b, int hops) const
  {
    halfedge_descriptor f = ha, r = ha;
    for(int i = 0; i < hops; ++i) {
      f = next(f, tm_);
      r = prev(r, tm_);
      if(target(f, tm_) == b || source(r, tm_) == b)
        return true;
    }
    return false;
  }

  // breadth first from a, ring by ring, up to `hops` rings: the number of the ring that holds
  // `target` (then it stops), else `hops + 1`; `seen` (if not null) gets the vertices reached. The
  // vertices reached are marked with the shared vertex stamps: one search at a time (the mesh
  // distance of a weld runs for many pairs of vertices, up to 16 rings).
  int mesh_rings(vertex_descriptor a, int hops, vertex_descriptor target, std::vector<vertex_descriptor>* seen) const
  {
    const unsigned reached = next_vertex_generation();
    std::vector<vertex_descriptor> ring = {a}, next_ring;
    put(vertex_stamp_, a, reached);
    if(seen)
      *seen = {a};
    for(int i = 1; i <= hops && !ring.empty(); ++i) {
      next_ring.clear();
      bool found = false;
      for(vertex_descriptor v : ring)
        for(vertex_descriptor w : vertices_around_target(halfedge(v, tm_), tm_))
          if(get(vertex_stamp_, w) != reached) {
            put(vertex_stamp_, w, reached);
            next_ring.push_back(w);
            found = found || w == target;
          }
      if(seen)
        seen->insert(seen->end(), next_ring.begin(), next_ring.end());
      if(found)
        return i;
      ring.swap(next_ring);
    }
    return hops + 1;
  }

  // the vertices within `hops` edges of a, sorted
  std::vector<vertex_descriptor> mesh_ring(vertex_descriptor a, int hops) const
  {
    std::vector<vertex_descriptor> seen;
    mesh_rings(a, hops, boost::graph_traits<TriangleMesh>::null_vertex(), &seen);
    std::sort(seen.begin(), seen.end());
    return seen;
  }

  // the number of edges from a to b in the mesh, counted up to `hops + 1` (two fronts that meet
  // are far apart in it)
  int mesh_distance(vertex_descriptor a, vertex_descriptor b, int hops) const
  {
    return mesh_rings(a, hops, b, nullptr);
  }

  // the number of edges of the border loop of h, counted up to `cap`
  std::size_t loop_size(halfedge_descriptor h, std::size_t cap = 8) const
  {
    std::size_t n = 0;
    halfedge_descriptor g = h;
    do {
      ++n;
      g = next(g, tm_);
    } while(g != h && n < cap);
    return n;
  }

  // splits the edge (u, v) at p, its two faces in two each; the new vertex, or null when (u, v) is
  // no edge
  vertex_descriptor split_edge_at(vertex_descriptor u, vertex_descriptor v, const Point_3& p)
  {
    const auto uv = halfedge(u, v, tm_);
    if(!uv.second)
      return boost::graph_traits<TriangleMesh>::null_vertex();
    internal::No_edge_tags no_tags;
    internal::No_split_observer no_observer;
    const halfedge_descriptor h = internal::split_triangle_edge_at(tm_, get(CGAL::vertex_point, tm_), edge(uv.first, tm_), p, no_tags,
                                                                   no_observer, [](halfedge_descriptor, face_descriptor) {})
                                    .first;
    return target(h, tm_) == u || target(h, tm_) == v ? source(h, tm_) : target(h, tm_);
  }

  // the faces around the vertices `vs`, sorted, each once
  template <class VertexRange>
  std::vector<face_descriptor> incident_faces(const VertexRange& vs) const
  {
    std::vector<face_descriptor> fs;
    for(vertex_descriptor x : vs)
      for(face_descriptor f : faces_around_target(halfedge(x, tm_), tm_))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          fs.push_back(f);
    remove_repeated(fs);
    return fs;
  }

  // ---------------------------------------------------------------- seeding
  face_descriptor place_seed(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    std::array<vertex_descriptor, 3> v;
    const Point_3 ps[3] = {p, q, r};
    for(int i = 0; i < 3; ++i) {
      v[i] = add_vertex(tm_);
      set_pos(v[i], ps[i]);
      set_state(v[i], Front_state::ACTIVE);
    }
    const face_descriptor f = CGAL::Euler::add_face(v, tm_);
    ++status_.seeds;
    std::array<face_descriptor, 1> fs = {f};
    field_.mark_visited_near(fs, tm_, FT(visited_));
    return f;
  }

  // whether the border halfedge h is one of a triangle with no neighbour
  bool lone_triangle(halfedge_descriptor h) const
  {
    const halfedge_descriptor o = opposite(h, tm_);
    return is_border(opposite(next(o, tm_), tm_), tm_) && is_border(opposite(prev(o, tm_), tm_), tm_);
  }

  // whether a vertex of the mesh lies within `r` of `p` (the grid is rebuilt before seeding and
  // takes the vertices of each new seed)
  bool mesh_near(const Point_3& p, double r)
  {
    bool found = false;
    all_vertices_.for_each_near(p, r, [&](vertex_descriptor, double) { found = true; });
    return found;
  }

  bool start_seeds()
  {
    const std::size_t n = field_.size();
    std::size_t placed = 0;
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    rebuild_vertex_grid();
    for(std::size_t attempts = 0; placed < seeds_at_once_ && attempts < n + 64; ++attempts) {
      // a random unvisited point, else the next unvisited one after a rotating cursor
      std::size_t i = pick(rng_);
      if(field_.is_visited(i)) {
        while(cursor_ < n && field_.is_visited(cursor_))
          ++cursor_;
        if(cursor_ >= n)
          break;
        i = cursor_;
      }
      if(mesh_near(field_.point(i), 2 * L_)) {
        field_.set_visited(i); // under the mesh already (noise farther than visited_distance)
        continue;
      }
      std::array<std::size_t, 3> tri;
      if(!field_.seed_triangle(i, tri)) {
        field_.set_visited(i); // an isolated point: no seed, and it stays unvisited in the status
        ++isolated_;
        continue;
      }
      const face_descriptor f = place_seed(field_.project(field_.point(tri[0])), field_.project(field_.point(tri[1])),
                                           field_.project(field_.point(tri[2])));
      for(std::size_t j : tri)
        field_.set_visited(j);
      ++placed;
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_))
        all_vertices_.insert(pos(v), v);
    }
    return placed > 0;
  }

  // ---------------------------------------------------------------- growth
  // step(); the topology of the surface is counted when the deformation ends only if
  // `count_topology` (run() counts it once, after the final steps)
  bool advance(bool count_topology)
  {
    if(finished_)
      return false;
    std::size_t active = count_active();
    if(active == 0) {
      demote_lone_non_manifold();
      active = count_active();
    }
    if(active == 0 && !post_stitch() && !start_seeds()) {
      close_small_loops();
      finished_ = true;
      update_status(count_topology);
      status_.converged = true;
      return false;
    }
    ++status_.iterations;
    if(active == 0) // a stitch or a new seed: fronts that count_active() has not seen
      collect_front();
    grow();
    relax();
    detect_collisions();
    if(status_.iterations % progress_period == 0)
      stop_stuck_vertices();
    time_ += dt_;
    update_status(false);
    return true;
  }

  // the border halfedges whose targets are active (a scan of the vertices: reading a mark is cheap,
  // and only the active ones are walked around)
  void collect_front()
  {
    front_.clear();
    for(vertex_descriptor v : vertices(tm_)) {
      if(front_state(v) != Front_state::ACTIVE)
        continue;
      const halfedge_descriptor h = border_in(v);
      if(h == boost::graph_traits<TriangleMesh>::null_halfedge())
        set_state(v, Front_state::INTERIOR);
      else
        front_.push_back(h);
    }
  }

  std::size_t count_active()
  {
    collect_front();
    return front_.size();
  }

  // (front_ as collect_front() left it)
  void grow()
  {
    const std::size_t n = front_.size();
    std::vector<Point_3> target_point(n);
    std::vector<unsigned char> stalled(n, 0);
    const double max_step = 0.5 * L_;
    const Field& field = field_;
    const Speed_function& speed = speed_;
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      const halfedge_descriptor h = front_[i];
      const Point_3& p = pos(target(h, tm_));
      const auto frame = boundary_vertex_frame(h, tm_);
      if(frame.tangential_normal == CGAL::NULL_VECTOR) {
        stalled[i] = 1;
        target_point[i] = p;
        return;
      }
      Front_point<Geom_traits> q;
      q.position = p;
      q.normal = frame.tangential_normal;
      // (a lone seed triangle grows at the velocity alone: at the corners of a seed much smaller
      // than L the tangential curvature would cancel it, and the seed would never grow)
      q.curvature = lone_triangle(h) ? FT(0) : frame.tangential_curvature;
      q.time = time_;
      const double F = CGAL::to_double(speed(q));
      const double s = std::isfinite(F) ? (std::min)(max_step, (std::max)(0.0, F * dt_)) : 0.0;
      const Point_3 moved = p + s * frame.tangential_normal;
      const auto plane = field.tangent_plane(moved);
      const Point_3 projected = Field::project(moved, plane);
      // the neighbours lie around their centroid within their in-plane spread: a position much
      // farther has left the data (an open border, or a gap), so the vertex stops there
      const double spread = std::sqrt((std::max)(0.0, plane.eigenvalues[1] + plane.eigenvalues[2]));
      const double off_centre = len(projected - plane.centroid);
      if(!internal::is_finite_point_3(projected) || off_centre > 3 * spread + 0.5 * L_ ||
         (off_centre > L_ && !data_ahead(projected, plane.normal, frame.tangential_normal))) {
        stalled[i] = 1;
        target_point[i] = p;
        return;
      }
      target_point[i] = projected;
    });
    for(std::size_t i = 0; i < n; ++i) {
      const vertex_descriptor v = target(front_[i], tm_);
      if(stalled[i])
        set_state(v, Front_state::STALLED);
      else
        set_pos(v, target_point[i]);
    }
  }

  // the period, in steps, of the progress check of the fronts
  static constexpr std::size_t progress_period = 32;

  // an active vertex that moved less than L/4 in the last `progress_period` steps is held between
  // projections that undo its moves (where two surfaces of the data nearly touch): it stops, so
  // that the run ends
  void stop_stuck_vertices()
  {
    collect_front();
    std::vector<std::pair<vertex_descriptor, Point_3> > now;
    for(halfedge_descriptor h : front_)
      now.emplace_back(target(h, tm_), pos(target(h, tm_)));
    std::sort(now.begin(), now.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for(const auto& before : front_positions_) {
      const auto it = std::lower_bound(now.begin(), now.end(), before,
                                       [](const auto& x, const auto& y) { return x.first < y.first; });
      if(it != now.end() && it->first == before.first && len(it->second - before.second) < 0.25 * L_)
        set_state(before.first, Front_state::COLLIDED);
    }
    front_positions_.swap(now);
  }

  // whether a data point lies ahead of a front vertex at p (moving along t on the plane of normal
  // N), within the largest gap of the sampling that the fronts bridge: none past the border of an
  // open surface
  bool data_ahead(const Point_3& p, const Vector_3& N, const Vector_3& t) const
  {
    return count_points_near(p, gap_, 1, [&](std::size_t, const Vector_3& pq, double d) {
             return CGAL::to_double(pq * t) > 0.25 * L_ && std::abs(CGAL::to_double(pq * N)) < 0.5 * d;
           }) > 0;
  }

  // the data points i within distance r of c for which accept(i, q_i - c, |q_i - c|) holds,
  // counted up to `enough`
  template <class Accept>
  std::size_t count_points_near(const Point_3& c, double r, std::size_t enough, const Accept& accept) const
  {
    const Vector_3 half(r, r, r);
    std::vector<std::size_t> near;
    field_.points_in_box(c - half, c + half, std::back_inserter(near));
    std::size_t n = 0;
    for(std::size_t i : near) {
      const Vector_3 cq = field_.point(i) - c;
      const double d = len(cq);
      if(d < r && accept(i, cq, d) && ++n >= enough)
        break;
    }
    return n;
  }

  // ---------------------------------------------------------------- relaxation
  void collect_region(std::vector<face_descriptor>& region) const
  {
    region.clear();
    std::vector<vertex_descriptor> ring;
    for(halfedge_descriptor h : front_)
      ring.push_back(target(h, tm_));
    // two rings of faces around the front
    for(int r = 0; r < 2; ++r) {
      std::vector<vertex_descriptor> next_ring;
      for(vertex_descriptor v : ring)
        for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
          if(f != boost::graph_traits<TriangleMesh>::null_face()) {
            region.push_back(f);
            if(r == 0)
              for(vertex_descriptor w : vertices_around_face(halfedge(f, tm_), tm_))
                next_ring.push_back(w);
          }
      remove_repeated(next_ring);
      ring.swap(next_ring);
    }
    remove_repeated(region);
  }

  void relax()
  {
    std::vector<face_descriptor> region;
    collect_region(region);
    if(region.empty())
      return;
    // the stopped boundary vertices stay where they are until they are stitched
    auto fixed = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    for(face_descriptor f : region)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_)) {
        put(fixed, v, front_state(v) != Front_state::ACTIVE && is_border_vertex(v));
      }
    auto on_split = [&](vertex_descriptor nv, vertex_descriptor a, vertex_descriptor b) {
      // a new vertex of a boundary edge is active when one end is
      const bool border = is_border_vertex(nv);
      const bool stopped = border && front_state(a) != Front_state::ACTIVE && front_state(b) != Front_state::ACTIVE;
      const bool on_border = stopped && front_state(a) == Front_state::STALLED && front_state(b) == Front_state::STALLED;
      const bool junction = stopped && front_state(a) == Front_state::NON_MANIFOLD && front_state(b) == Front_state::NON_MANIFOLD;
      set_state(nv, !border      ? Front_state::INTERIOR
                    : on_border ? Front_state::STALLED
                    : junction  ? Front_state::NON_MANIFOLD
                    : stopped   ? Front_state::COLLIDED
                                : Front_state::ACTIVE);
      put(fixed, nv, stopped);
    };
    // 1. local subdivision: active faces much larger than the target get quadrisected
    const double max_area = 2 * std::sqrt(3.0) / 4 * max_len_ * max_len_;
    std::vector<face_descriptor> large;
    for(face_descriptor f : region)
      if(len(face_normal(f)) / 2 > max_area)
        large.push_back(f);
    if(!large.empty()) {
      const Field& field = field_;
      refine_faces(tm_, large,
                   parameters::refinement_rule(Refinement_rule::MIDPOINT,
                                               parameters::edge_split_visitor(std::ref(on_split)))
                     .projection_functor([&field](const Point_3& p) { return field.project_onto_quadric(p); }));
      collect_region(region);
    }
    // 2. splits, collapses, flips and one round of tangential smoothing
    relax_mesh_region(tm_, region,
                      parameters::maximum_edge_length(max_len_,
                                                      parameters::minimum_edge_length(
                                                        min_len_, parameters::edge_split_visitor(std::ref(on_split))))
                        .vertex_is_constrained_map(fixed)
                        .number_of_relaxation_steps(1));
    // 3. every vertex of the region back onto the data
    collect_front();
    collect_region(region);
    std::vector<vertex_descriptor> vs;
    bool activated = false;
    for(face_descriptor f : region)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_)) {
        const bool border = is_border_vertex(v);
        if(border && front_state(v) == Front_state::INTERIOR) {
          set_state(v, Front_state::ACTIVE); // an interior vertex that a collapse moved onto the front
          activated = true;
        }
        if(!(front_state(v) != Front_state::ACTIVE && border))
          vs.push_back(v);
      }
    remove_repeated(vs);
    std::vector<Point_3> projected(vs.size());
    const Field& field = field_;
    internal::parallel_for<ConcurrencyTag>(vs.size(), [&](std::size_t i) { projected[i] = field.project_onto_quadric(pos(vs[i])); });
    for(std::size_t i = 0; i < vs.size(); ++i)
      if(internal::is_finite_point_3(projected[i]))
        set_pos(vs[i], projected[i]);
    // the data under the faces of the front (the new ones) are flowed over
    std::vector<face_descriptor> band;
    for(halfedge_descriptor h : front_)
      for(face_descriptor f : faces_around_target(h, tm_))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          band.push_back(f);
    remove_repeated(band);
    field_.mark_visited_near(band, tm_, FT(visited_));
    if(activated) // (front_ is the front of the relaxed mesh for the collision search)
      collect_front();
  }

  // ---------------------------------------------------------------- collisions and stitching
  void rebuild_vertex_grid()
  {
    all_vertices_.clear(max_len_ + collision_);
    for(vertex_descriptor v : vertices(tm_))
      if(halfedge(v, tm_) != boost::graph_traits<TriangleMesh>::null_halfedge())
        all_vertices_.insert(pos(v), v);
  }

  // the tests of weldable() that only read the mesh (no shared marks, so several threads may run
  // them at once) and are cheap: a pair that fails them cannot be welded
  bool may_weld(halfedge_descriptor ha, vertex_descriptor b, const Vector_3& na, double max_distance) const
  {
    const vertex_descriptor a = target(ha, tm_);
    if(b == a)
      return false;
    const Vector_3 ab = pos(b) - pos(a);
    const double d = len(ab);
    if(d > max_distance)
      return false;
    // in a's tangent plane, and on a sheet facing the same way (or another component)
    if(d > 0 && std::abs(CGAL::to_double(na * ab)) > 0.5 * d)
      return false;
    const halfedge_descriptor hb = border_in(b);
    if(hb == boost::graph_traits<TriangleMesh>::null_halfedge() || halfedge(a, b, tm_).second)
      return false;
    // the two fronts face each other: each lies ahead of the other's tangential normal (across
    // the seam of an earlier weld, the vertices turn their backs to each other)
    const Vector_3 ta = boundary_vertex_frame(ha, tm_).tangential_normal;
    const Vector_3 tb = boundary_vertex_frame(hb, tm_).tangential_normal;
    if(CGAL::to_double(ta * ab) < 0 || CGAL::to_double(tb * ab) > 0)
      return false;
    // fronts that meet are far apart in the mesh: vertices a few edges apart are one front (or the
    // two sides of a seam), and welding them would add a spurious handle
    return !near_along_front(ha, b, 3);
  }

  // whether b can be welded to a: a boundary vertex of another part of the front, on the same sheet
  bool weldable(halfedge_descriptor ha, vertex_descriptor b, const Vector_3& na, double max_distance) const
  {
    // the cheap tests first: this runs for every pair of nearby boundary vertices
    if(!may_weld(ha, b, na, max_distance))
      return false;
    const vertex_descriptor a = target(ha, tm_);
    const halfedge_descriptor hb = border_in(b);
    // one search: vertices a few edges apart are one front (or the two sides of a seam); and a weld
    // between two boundary loops of one component adds a handle: only fronts that met around a
    // tunnel of the object (far apart in the mesh) make one; fronts crawling through a crease of
    // the data meet again a few edges away, and a handle there is spurious
    const int hops = mesh_distance(a, b, handle_hops);
    if(!(hops > 6 && (hops > handle_hops || on_loop(ha, b))))
      return false;
    // near the border of the data, the seam lies on the data (two fronts at the rim of a hole in
    // the data would close off a bay of the hole)
    bool at_border = true; // (both fronts)
    for(halfedge_descriptor h : {ha, hb}) {
      bool stalled = false;
      for(vertex_descriptor x : {source(h, tm_), target(h, tm_), target(next(h, tm_), tm_)})
        stalled = stalled || front_state(x) == Front_state::STALLED;
      at_border = at_border && stalled;
    }
    if(!at_border)
      return true;
    // (the data is off the seam's midpoint along the normal where the seam crosses a concave
    // part, beside it where the seam crosses a hole)
    const Point_3 mid = CGAL::midpoint(pos(a), pos(b));
    const Vector_3 offset = field_.point(field_.nearest_point(mid)) - mid;
    return len(offset - CGAL::to_double(offset * na) * na) <= 0.6 * L_;
  }

  // whether b is on the border loop of h
  bool on_loop(halfedge_descriptor h, vertex_descriptor b) const
  {
    halfedge_descriptor g = h;
    do {
      if(target(g, tm_) == b)
        return true;
      g = next(g, tm_);
    } while(g != h);
    return false;
  }

  // what an active boundary vertex ran into
  enum class Hit { NONE, VERTEX, EDGE, FACE_TRANSVERSE, FACE_ALONG };
  struct Collision
  {
    Hit hit = Hit::NONE;
    vertex_descriptor b = boost::graph_traits<TriangleMesh>::null_vertex(); // (VERTEX)
    halfedge_descriptor edge = boost::graph_traits<TriangleMesh>::null_halfedge(); // (EDGE: its midpoint)
  };

  // the collision of the active boundary vertex a (the border halfedge ha ends there), without
  // changing the mesh: vertex-vertex and vertex-edge first (the closest boundary vertex or
  // boundary-edge midpoint it can be welded to), then vertex-face (one search at a time: the
  // searches mark vertices and faces with the shared stamps)
  Collision find_collision(halfedge_descriptor ha) const
  {
    const vertex_descriptor a = target(ha, tm_);
    const Vector_3 na = vertex_normal(a);
    Collision c;
    double best_d = collision_;
    std::vector<vertex_descriptor> near;
    all_vertices_.for_each_near(pos(a), collision_ + max_len_, [&](vertex_descriptor b, double) { near.push_back(b); });
    for(vertex_descriptor b : near) {
      if(is_dead(b))
        continue;
      if(weldable(ha, b, na, best_d)) {
        best_d = dist(a, b);
        c.hit = Hit::VERTEX;
        c.b = b;
      }
      // the boundary edge that ends at b: its midpoint
      const halfedge_descriptor hb = border_in(b);
      if(hb == boost::graph_traits<TriangleMesh>::null_halfedge() || source(hb, tm_) == a || b == a)
        continue;
      const Point_3 mid = CGAL::midpoint(pos(source(hb, tm_)), pos(b));
      const double dm = len(mid - pos(a));
      if(dm < best_d && weldable(ha, b, na, collision_ + max_len_) && weldable(ha, source(hb, tm_), na, collision_ + max_len_) &&
         std::abs(CGAL::to_double(na * (mid - pos(a)))) <= 0.5 * dm) {
        best_d = dm;
        c.hit = Hit::EDGE;
        c.edge = hb;
      }
    }
    if(c.hit == Hit::NONE)
      c.hit = face_collision(a, na, near);
    return c;
  }

  // whether find_collision(ha) may find something: the necessary conditions that only read the
  // mesh, so that all active vertices are screened in parallel (most find nothing at a step)
  bool may_collide(halfedge_descriptor ha) const
  {
    const vertex_descriptor a = target(ha, tm_);
    const Vector_3 na = vertex_normal(a);
    const double reach = collision_ + max_len_;
    thread_local std::vector<vertex_descriptor> near;
    near.clear();
    all_vertices_.for_each_near(pos(a), reach, [&](vertex_descriptor b, double) { near.push_back(b); });
    // a vertex or an edge hit welds to b (an edge hit also to the edge's other end)
    for(vertex_descriptor b : near)
      if(may_weld(ha, b, na, reach))
        return true;
    // a face hit: an interior face near a, not one of a's one-ring (as face_collision()); each
    // face once
    thread_local std::vector<face_descriptor> fs;
    fs.clear();
    for(vertex_descriptor w : near)
      for(face_descriptor f : faces_around_target(halfedge(w, tm_), tm_))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          fs.push_back(f);
    std::sort(fs.begin(), fs.end());
    fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
    thread_local std::vector<vertex_descriptor> one_ring;
    one_ring.assign(1, a);
    for(vertex_descriptor x : vertices_around_target(halfedge(a, tm_), tm_))
      one_ring.push_back(x);
    const double reach2 = CGAL::square(0.5 * collision_);
    const Point_3& pa = pos(a);
    auto within = [&](const Point_3& s) { return CGAL::to_double(CGAL::squared_distance(s, pa)) <= reach2; };
    for(face_descriptor f : fs) {
      const halfedge_descriptor h = halfedge(f, tm_);
      const halfedge_descriptor hs[3] = {h, next(h, tm_), prev(h, tm_)};
      bool interior = true;
      for(halfedge_descriptor g : hs)
        interior = interior && !is_border(opposite(g, tm_), tm_);
      if(!interior)
        continue;
      const Point_3& p = pos(source(h, tm_));
      const Point_3& q = pos(target(h, tm_));
      const Point_3& r = pos(target(next(h, tm_), tm_));
      if(!(within(p) || within(q) || within(r) || within(CGAL::midpoint(p, q)) || within(CGAL::midpoint(q, r)) ||
           within(CGAL::midpoint(r, p)) || within(CGAL::centroid(p, q, r))))
        continue;
      bool touches_a = false;
      for(halfedge_descriptor g : hs)
        touches_a = touches_a || std::find(one_ring.begin(), one_ring.end(), target(g, tm_)) != one_ring.end();
      if(!touches_a)
        return true;
    }
    return false;
  }

  void detect_collisions()
  {
    rebuild_vertex_grid();
    all_vertices_.prepare();
    std::vector<vertex_descriptor> actives; // (front_ as relax() left it)
    for(halfedge_descriptor h : front_)
      actives.push_back(target(h, tm_));
    // screened in parallel; then one by one: each weld changes the mesh, and so what the next
    // vertices meet (after the first change, the screening is stale: every vertex is searched)
    std::vector<unsigned char> maybe(actives.size(), 1);
    internal::parallel_for<ConcurrencyTag>(actives.size(), [&](std::size_t i) { maybe[i] = may_collide(front_[i]) ? 1 : 0; });
    bool changed = false;
    for(std::size_t i = 0; i < actives.size(); ++i) {
      const vertex_descriptor a = actives[i];
      const halfedge_descriptor ha = border_in(a);
      if(ha == boost::graph_traits<TriangleMesh>::null_halfedge() || front_state(a) != Front_state::ACTIVE)
        continue; // welded or zipped into the interior meanwhile
      if(!changed && !maybe[i])
        continue;
      const Collision c = find_collision(ha);
      changed = changed || c.hit != Hit::NONE;
      if(c.hit == Hit::VERTEX || c.hit == Hit::EDGE) {
        ++status_.collisions;
        vertex_descriptor b = c.b;
        if(c.hit == Hit::EDGE) {
          // split the boundary edge at its midpoint and weld to the new vertex
          const Point_3 mid = CGAL::midpoint(pos(source(c.edge, tm_)), pos(target(c.edge, tm_)));
          b = split_edge_at(source(c.edge, tm_), target(c.edge, tm_), mid);
          set_state(b, Front_state::COLLIDED);
        }
        if(weld(a, b))
          ++status_.stitches;
        else
          set_state(a, Front_state::COLLIDED);
      } else if(c.hit != Hit::NONE) {
        ++status_.vertex_face_collisions;
        if(c.hit == Hit::FACE_TRANSVERSE) {
          // a transverse sheet: a non-manifold vertex, attached to that sheet when the deformation
          // stops (`attach_junctions()`)
          set_state(a, Front_state::NON_MANIFOLD);
          non_manifold_.push_back(a);
        } else
          set_state(a, Front_state::COLLIDED); // sliding over the mesh itself: stop, stitch later
      }
    }
    // a front that shrinks keeps its density: short edges between active vertices are collapsed
    if(changed)
      collect_front();
    bool collapsed = false;
    for(halfedge_descriptor h : front_) {
      const vertex_descriptor u = source(h, tm_), v = target(h, tm_);
      if(is_dead(u) || is_dead(v))
        continue;
      const auto uv = halfedge(u, v, tm_);
      if(!uv.second || uv.first != h || !is_border(h, tm_) || front_state(u) != Front_state::ACTIVE ||
         front_state(v) != Front_state::ACTIVE || dist(u, v) >= min_len_ || loop_size(h) <= 3 ||
         !CGAL::Euler::does_satisfy_link_condition(edge(h, tm_), tm_))
        continue;
      const Point_3 mid = CGAL::midpoint(pos(u), pos(v));
      const vertex_descriptor w = CGAL::Euler::collapse_edge(edge(h, tm_), tm_);
      dead_.push_back(w == u ? v : u);
      set_pos(w, mid);
      collapsed = true;
    }
    // fronts that close sharp notches (ears) and small loops
    if(collapsed)
      collect_front();
    std::vector<vertex_descriptor> ears;
    for(halfedge_descriptor h : front_)
      ears.push_back(target(h, tm_));
    zip(ears);
    dead_.clear();
  }

  bool is_dead(vertex_descriptor v) const { return std::find(dead_.begin(), dead_.end(), v) != dead_.end(); }

  // a non-adjacent interior face near a: transverse to a's sheet, or along it (the front slides
  // over the mesh itself)
  Hit face_collision(vertex_descriptor a, const Vector_3& na, const std::vector<vertex_descriptor>& near) const
  {
    // the faces with a vertex within six rings of a are adjacent (the fronts that collide are
    // farther apart); the ring is gathered only when a face is near enough to matter
    std::vector<vertex_descriptor> ring, one_ring;
    for(vertex_descriptor x : vertices_around_target(halfedge(a, tm_), tm_))
      one_ring.push_back(x);
    bool has_ring = false;
    const double reach = 0.5 * collision_;
    const unsigned seen = next_face_generation(); // (a face met again from another corner gives the same answer)
    for(vertex_descriptor w : near) {
      if(is_dead(w))
        continue;
      for(face_descriptor f : faces_around_target(halfedge(w, tm_), tm_)) {
        if(f == boost::graph_traits<TriangleMesh>::null_face() || get(face_stamp_, f) == seen)
          continue;
        put(face_stamp_, f, seen);
        // an interior face: none of its edges on the border
        bool interior = true;
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
          interior = interior && !is_border(opposite(h, tm_), tm_);
        if(!interior)
          continue;
        const halfedge_descriptor h = halfedge(f, tm_);
        const Point_3& p = pos(source(h, tm_));
        const Point_3& q = pos(target(h, tm_));
        const Point_3& r = pos(target(next(h, tm_), tm_));
        const Point_3 samples[7] = {p, q, r, CGAL::midpoint(p, q), CGAL::midpoint(q, r), CGAL::midpoint(r, p), CGAL::centroid(p, q, r)};
        double d = std::numeric_limits<double>::infinity();
        for(const Point_3& s : samples)
          d = (std::min)(d, len(s - pos(a)));
        if(d > reach)
          continue;
        bool touches_a = false; // the faces of a's one-ring are always near: skip them cheaply
        for(vertex_descriptor x : vertices_around_face(halfedge(f, tm_), tm_))
          touches_a = touches_a || x == a || std::find(one_ring.begin(), one_ring.end(), x) != one_ring.end();
        if(touches_a)
          continue;
        if(!has_ring) {
          ring = mesh_ring(a, 6);
          has_ring = true;
        }
        bool adjacent = false;
        for(vertex_descriptor x : vertices_around_face(halfedge(f, tm_), tm_))
          adjacent = adjacent || std::binary_search(ring.begin(), ring.end(), x);
        if(adjacent)
          continue;
        Vector_3 nf = face_normal(f);
        const double lf = len(nf);
        if(!(lf > 0))
          continue;
        nf = nf / lf;
        const double cosine = std::abs(CGAL::to_double(nf * na));
        const double off_plane = std::abs(CGAL::to_double(nf * (pos(a) - CGAL::centroid(p, q, r))));
        if(cosine < 0.5)
          return Hit::FACE_TRANSVERSE;
        if(off_plane < 0.3 * collision_)
          return Hit::FACE_ALONG;
      }
    }
    return Hit::NONE;
  }

  // whether the faces around a and b face the same way, reversing b's component when they do not
  // and it is another component; false when they are two sheets of one component
  bool reconcile_orientations(vertex_descriptor a, vertex_descriptor b)
  {
    if(CGAL::to_double(vertex_normal(a) * vertex_normal(b)) >= 0)
      return true;
    // the faces of b's component (breadth first), and whether a is among its vertices
    auto seen = get(CGAL::dynamic_face_property_t<bool>(), tm_);
    for(face_descriptor f : faces(tm_))
      put(seen, f, false);
    std::vector<face_descriptor> component, stack;
    const face_descriptor fb = face(opposite(border_in(b), tm_), tm_);
    stack.push_back(fb);
    put(seen, fb, true);
    bool has_a = false;
    while(!stack.empty()) {
      const face_descriptor f = stack.back();
      stack.pop_back();
      component.push_back(f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_)) {
        has_a = has_a || target(h, tm_) == a;
        const halfedge_descriptor o = opposite(h, tm_);
        if(!is_border(o, tm_) && !get(seen, face(o, tm_))) {
          put(seen, face(o, tm_), true);
          stack.push_back(face(o, tm_));
        }
      }
    }
    if(has_a)
      return false;
    CGAL::Polygon_mesh_processing::reverse_face_orientations(component, tm_);
    return true;
  }

  // welds the boundary vertices a and b (of two fronts): two bridge triangles on the side where the
  // fronts are closer, then the collapse of the edge (a, b); the notch next to it is zipped
  bool weld(vertex_descriptor a, vertex_descriptor b)
  {
    if(!reconcile_orientations(a, b))
      return false;
    const halfedge_descriptor ha_in = border_in(a), hb_in = border_in(b);
    if(ha_in == boost::graph_traits<TriangleMesh>::null_halfedge() || hb_in == boost::graph_traits<TriangleMesh>::null_halfedge())
      return false;
    const vertex_descriptor a_prev = source(ha_in, tm_), a_next = target(next(ha_in, tm_), tm_);
    const vertex_descriptor b_prev = source(hb_in, tm_), b_next = target(next(hb_in, tm_), tm_);
    if(a_prev == b_next || a_next == b_prev || a_next == b || b_next == a)
      return false;
    std::array<vertex_descriptor, 3> f1, f2;
    if(dist(a_next, b_prev) <= dist(a_prev, b_next)) {
      f1 = {b_prev, b, a};
      f2 = {a, a_next, b_prev};
    } else {
      f1 = {a_prev, a, b};
      f2 = {b, b_next, a_prev};
    }
    if(!CGAL::Euler::can_add_face(f1, tm_))
      return false;
    CGAL::Euler::add_face(f1, tm_);
    if(!CGAL::Euler::can_add_face(f2, tm_) || CGAL::Euler::add_face(f2, tm_) == boost::graph_traits<TriangleMesh>::null_face()) {
      // undo the first bridge triangle: the mesh is as before
      const auto hf = halfedge(a, b, tm_);
      CGAL::Euler::remove_face(is_border(hf.first, tm_) ? opposite(hf.first, tm_) : hf.first, tm_);
      return false;
    }
    const Point_3 mid = CGAL::midpoint(pos(a), pos(b));
    vertex_descriptor w = a;
    const edge_descriptor e = edge(halfedge(a, b, tm_).first, tm_);
    if(CGAL::Euler::does_satisfy_link_condition(e, tm_)) {
      const vertex_descriptor removed_candidate_a = a, removed_candidate_b = b;
      w = CGAL::Euler::collapse_edge(e, tm_);
      dead_.push_back(w == removed_candidate_a ? removed_candidate_b : removed_candidate_a);
      set_pos(w, mid);
    }
    set_state(w, Front_state::COLLIDED);
    std::vector<vertex_descriptor> seam = {w};
    zip(seam);
    fill_pockets({w, a_prev, a_next, b_prev, b_next});
    return true;
  }

  // a weld inside one loop can cut off a pocket between two places where the fronts met: a loop of
  // 4 to 16 vertices, shorter than 16 L, whose ears are too open to zip; its fronts, left to move
  // into each other, fold over. It is filled at once when it closes a hole on the data.
  void fill_pockets(const std::array<vertex_descriptor, 5>& around)
  {
    for(vertex_descriptor v : around) {
      if(is_dead(v))
        continue;
      const halfedge_descriptor h = border_in(v);
      if(h == boost::graph_traits<TriangleMesh>::null_halfedge())
        continue;
      const std::size_t n = loop_size(h, 17);
      if(n < 4 || n > 16)
        continue;
      double length = 0;
      bool moving = true; // (a border of the data or a junction stays open)
      for(halfedge_descriptor g : halfedges_around_face(h, tm_)) {
        length += dist(source(g, tm_), target(g, tm_));
        moving = moving && front_state(target(g, tm_)) != Front_state::STALLED &&
                 front_state(target(g, tm_)) != Front_state::NON_MANIFOLD;
      }
      if(moving && length < 16 * L_ && closes_hole(h) && fill_hole(h))
        ++status_.filled_holes;
    }
  }

  // whether the triangle (p, q, r) lies on the data: a data point near its centroid (a triangle that
  // would cap a thin tube, or bridge a gap of the data, has none)
  // (`relative` also accepts the sagitta of a larger triangle on a curved surface: a fraction of its longest edge)
  bool on_data(vertex_descriptor p, vertex_descriptor q, vertex_descriptor r, double relative = 0) const
  {
    const Point_3 c = CGAL::centroid(pos(p), pos(q), pos(r));
    const double longest = (std::max)({dist(p, q), dist(q, r), dist(r, p)});
    return len(field_.point(field_.nearest_point(c)) - c) <= (std::max)(0.6 * L_, relative * longest);
  }

  // whether the triangle (p, q, r) lies on the data where the random sampling left a gap (its
  // centroid up to 2 spacings from the nearest point): the nearest points are planar around the
  // centroid, the centroid is on their plane and the triangle lies along it (the cap of a thin tube
  // fails: the points around it form a ring, not a plane)
  bool on_sparse_data(vertex_descriptor p, vertex_descriptor q, vertex_descriptor r) const
  {
    const Point_3 c = CGAL::centroid(pos(p), pos(q), pos(r));
    if(len(field_.point(field_.nearest_point(c)) - c) > L_)
      return false;
    const auto plane = field_.tangent_plane(c);
    const Vector_3 n = CGAL::cross_product(pos(q) - pos(p), pos(r) - pos(p));
    const double nn = len(n);
    return plane.normal != CGAL::NULL_VECTOR && nn > 0 &&
           plane.eigenvalues[0] <= 0.05 * (plane.eigenvalues[1] + plane.eigenvalues[2]) &&
           std::abs(CGAL::to_double((c - plane.centroid) * plane.normal)) <= 0.2 * L_ &&
           std::abs(CGAL::to_double(n * plane.normal)) >= 0.9 * nn;
  }

  // whether the small border loop of h closes a hole, or is the cross-section of a thin tube that
  // the front still climbs: its vertices move across its plane, all to one side, and there are
  // unvisited data points ahead of them
  bool closes_hole(halfedge_descriptor h) const
  {
    Vector_3 sum = CGAL::NULL_VECTOR;
    std::size_t n = 0;
    halfedge_descriptor g = h;
    do {
      sum = sum + (pos(target(g, tm_)) - CGAL::ORIGIN);
      ++n;
      g = next(g, tm_);
    } while(g != h);
    const Point_3 c = CGAL::ORIGIN + sum / double(n);
    Vector_3 normal = CGAL::NULL_VECTOR; // Newell's normal of the loop
    g = h;
    do {
      normal = normal + CGAL::cross_product(pos(source(g, tm_)) - c, pos(target(g, tm_)) - c);
      g = next(g, tm_);
    } while(g != h);
    const double area2 = len(normal);
    if(area2 == 0)
      return true;
    normal = normal / area2;
    // the tangential normals of a closing hole lie in its plane, those of a tube's cross-section
    // run along the tube: across the plane, all to one side
    double along = 0;
    g = h;
    do {
      along += CGAL::to_double(boundary_vertex_frame(g, tm_).tangential_normal * normal);
      g = next(g, tm_);
    } while(g != h);
    along /= double(n);
    if(std::abs(along) < 0.5)
      return true;
    if(along < 0)
      normal = -normal;
    // (a few, not one: a noisy point far off the surface is no tube)
    return count_points_near(c, 2 * L_, 3, [&](std::size_t i, const Vector_3& cq, double) {
             return !field_.is_visited(i) && CGAL::to_double(normal * cq) > 0.75 * L_;
           }) < 3;
  }

  // closes the ears of the boundary at the given vertices and at the vertices they bring together
  void zip(std::vector<vertex_descriptor>& stack)
  {
    const double max_outer = 70.0 * CGAL_PI / 180.0;
    std::size_t budget = 16 * stack.size() + 64;
    while(!stack.empty() && budget-- > 0) {
      const vertex_descriptor v = stack.back();
      stack.pop_back();
      if(is_dead(v))
        continue;
      const halfedge_descriptor h_in = border_in(v);
      if(h_in == boost::graph_traits<TriangleMesh>::null_halfedge())
        continue;
      const halfedge_descriptor h_out = next(h_in, tm_);
      const vertex_descriptor u = source(h_in, tm_), x = target(h_out, tm_);
      const std::size_t loop = loop_size(h_in);
      const double outer = outer_angle(v);
      if(loop == 3 && outer < CGAL_PI) { // (not the border of a lone triangle: its outer angles exceed pi)
        // a triangular hole: close it
        std::array<vertex_descriptor, 3> f = {u, v, x};
        if(CGAL::Euler::can_add_face(f, tm_) && on_data(u, v, x) && closes_hole(h_in)) {
          CGAL::Euler::add_face(f, tm_);
          ++status_.filled_holes;
        }
        continue;
      }
      if(loop == 3 || u == x || halfedge(u, x, tm_).second)
        continue; // closing this ear would make an edge non-manifold
      const bool small_loop = loop <= 7 && dist(u, x) < 2 * max_len_;
      // (a small loop with data still unvisited near it is the cross-section of a thin tube that
      // the front still climbs: no cap)
      if(!(outer < max_outer || (small_loop && outer < CGAL_PI && closes_hole(h_in))))
        continue;
      std::array<vertex_descriptor, 3> f = {u, v, x};
      if(!CGAL::Euler::can_add_face(f, tm_) || !on_data(u, v, x))
        continue;
      CGAL::Euler::add_face(f, tm_);
      // the two vertices the ear brings together merge when close
      const auto ux = halfedge(u, x, tm_);
      if(dist(u, x) < collision_ && ux.second && CGAL::Euler::does_satisfy_link_condition(edge(ux.first, tm_), tm_)) {
        const Point_3 mid = CGAL::midpoint(pos(u), pos(x));
        const bool stopped = front_state(u) != Front_state::ACTIVE && front_state(x) != Front_state::ACTIVE;
        const vertex_descriptor w = CGAL::Euler::collapse_edge(edge(ux.first, tm_), tm_);
        dead_.push_back(w == u ? x : u);
        set_pos(w, mid);
        set_state(w, stopped ? Front_state::COLLIDED : Front_state::ACTIVE);
        stack.push_back(w);
      } else {
        stack.push_back(u);
        stack.push_back(x);
      }
    }
  }

  // post stitching: the closest pair of boundary vertices of stopped fronts that face each other
  bool post_stitch()
  {
    if(post_stitch_budget_ == 0)
      return false;
    rebuild_vertex_grid();
    const double reach = 2.5 * L_;
    double best_d = reach;
    vertex_descriptor best_a = boost::graph_traits<TriangleMesh>::null_vertex(), best_b = best_a;
    for(halfedge_descriptor ha : halfedges(tm_)) {
      if(!is_border(ha, tm_))
        continue;
      const vertex_descriptor a = target(ha, tm_);
      if(front_state(a) == Front_state::NON_MANIFOLD)
        continue;
      const Vector_3 na = vertex_normal(a);
      all_vertices_.for_each_near(pos(a), reach, [&](vertex_descriptor b, double) {
        if(!weldable(ha, b, na, best_d) ||
           std::find(failed_pairs_.begin(), failed_pairs_.end(), std::make_pair(a, b)) != failed_pairs_.end())
          return;
        best_d = dist(a, b);
        best_a = a;
        best_b = b;
      });
    }
    if(best_a == boost::graph_traits<TriangleMesh>::null_vertex())
      return false;
    --post_stitch_budget_;
    // activate the stopped vertices around the pair, then weld
    for(vertex_descriptor v : {best_a, best_b}) {
      halfedge_descriptor h = border_in(v);
      for(int i = 0; i < 3; ++i) {
        set_state(target(h, tm_), Front_state::ACTIVE);
        set_state(source(h, tm_), Front_state::ACTIVE);
        h = next(h, tm_);
      }
    }
    const bool ok = weld(best_a, best_b);
    if(ok)
      ++status_.post_stitches;
    else {
      failed_pairs_.emplace_back(best_a, best_b);
      failed_pairs_.emplace_back(best_b, best_a);
    }
    return true;
  }

  // the holes left when every front has stopped: loops of at most 64 vertices, none of them
  // non-manifold, are triangulated (`Polygon_mesh_processing::triangulate_hole()`) when every
  // triangle of the patch lies on the data (else the patch is removed again: a loop around a thin
  // tube, or around a gap of the data, stays open), then the patch is relaxed and projected
  void close_small_loops()
  {
    std::vector<halfedge_descriptor> loops;
    auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm_);
    for(halfedge_descriptor h : halfedges(tm_)) {
      if(!is_border(h, tm_) || get(seen, h))
        continue;
      bool fillable = loop_size(h, 65) <= 64;
      for(halfedge_descriptor g : halfedges_around_face(h, tm_)) {
        put(seen, g, true);
        fillable = fillable && front_state(target(g, tm_)) != Front_state::NON_MANIFOLD;
      }
      if(fillable)
        loops.push_back(h);
    }
    for(halfedge_descriptor h : loops)
      if(fill_hole(h))
        ++status_.filled_holes;
  }

  bool patch_on_data(const std::vector<face_descriptor>& patch) const
  {
    bool on = !patch.empty();
    for(face_descriptor f : patch) {
      const halfedge_descriptor g = halfedge(f, tm_);
      const vertex_descriptor p = source(g, tm_), q = target(g, tm_), r = target(next(g, tm_), tm_);
      on = on && (on_data(p, q, r, 0.3) || on_sparse_data(p, q, r));
    }
    return on;
  }

  void remove_patch(const std::vector<face_descriptor>& patch)
  {
    for(face_descriptor f : patch)
      CGAL::Euler::remove_face(halfedge(f, tm_), tm_);
  }

  bool fill_hole(halfedge_descriptor h)
  {
    std::vector<face_descriptor> patch;
    CGAL::Polygon_mesh_processing::triangulate_hole(tm_, h, std::back_inserter(patch));
    if(!patch_on_data(patch)) {
      remove_patch(patch);
      return false;
    }
    for(face_descriptor f : patch)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_))
        if(!is_border_vertex(v))
          set_state(v, Front_state::INTERIOR);
    // valence flips and smoothing of the patch (no splits: the patch of a long hole can hold
    // slivers whose splits never end), then its vertices back onto the data
    relax_mesh_region(tm_, patch, CGAL::parameters::number_of_relaxation_steps(2));
    for(face_descriptor f : patch)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_))
        set_pos(v, field_.project_onto_quadric(pos(v)));
    field_.mark_visited_near(patch, tm_, FT(visited_)); // (no seed starts under the patch)
    return true;
  }

  // ---------------------------------------------------------------- non-manifold junctions
  // the closest point to the boundary vertex a on a face transverse to a's sheet (normals at more
  // than 60 degrees) and not adjacent to a (no vertex within six rings of it), within `reach`
  // (`strict` false: any such face, for a vertex in a short gap of a chain)
  bool transverse_target(vertex_descriptor a, double reach, Point_3& closest, bool strict = true)
  {
    // the sheet's normal from the faces within two rings (the faces at a front that stopped can
    // be ruffled)
    Vector_3 na = CGAL::NULL_VECTOR;
    const std::vector<face_descriptor> sheet_faces = incident_faces(mesh_ring(a, 2));
    for(face_descriptor f : sheet_faces)
      na = na + face_normal(f);
    if(!(len(na) > 0))
      return false;
    na = na / len(na);
    std::vector<vertex_descriptor> near;
    all_vertices_.for_each_near(pos(a), reach + max_len_, [&](vertex_descriptor w, double) { near.push_back(w); });
    const std::vector<face_descriptor> near_faces = incident_faces(near);
    std::vector<vertex_descriptor> ring;
    double best = reach;
    bool found = false;
    for(face_descriptor f : near_faces) {
      const Point_3 c = closest_on_face(f, pos(a));
      const double d = len(c - pos(a));
      if(d > best)
        continue;
      if(ring.empty())
        ring = mesh_ring(a, 6);
      bool adjacent = false;
      for(vertex_descriptor x : vertices_around_face(halfedge(f, tm_), tm_))
        adjacent = adjacent || std::binary_search(ring.begin(), ring.end(), x);
      bool on_border = false; // (the surface met goes on around the junction)
      for(vertex_descriptor x : vertices_around_face(halfedge(f, tm_), tm_))
        on_border = on_border || is_border_vertex(x);
      const Vector_3 nf = face_normal(f);
      const double lf = len(nf);
      if(adjacent || on_border || !(lf > 0) || (strict && std::abs(CGAL::to_double(nf * na)) / lf >= 0.5))
        continue;
      best = d;
      closest = c;
      found = true;
    }
    if(!found || !strict)
      return found;
    // the sheet is on data of its own: into the sheet from a, the tangent plane of the data is the
    // sheet's (a fold of a front between two close surfaces is not)
    Vector_3 inward = CGAL::NULL_VECTOR;
    for(face_descriptor f : sheet_faces)
      inward = inward + (CGAL::centroid(pos(source(halfedge(f, tm_), tm_)), pos(target(halfedge(f, tm_), tm_)),
                                        pos(target(next(halfedge(f, tm_), tm_), tm_))) - pos(a));
    inward = inward - CGAL::to_double(inward * na) * na;
    if(!(len(inward) > 0))
      return false;
    const auto plane = field_.tangent_plane(pos(a) + 1.5 * L_ * inward / len(inward));
    if(std::abs(CGAL::to_double(plane.normal * na)) < 0.9)
      return false;
    // the surface met goes on at both sides of the sheet (a sheet that only comes near a surface,
    // a crease or a fold of one surface, has it at one side only)
    auto model_near = [&](const Point_3& p) {
      bool any = false;
      all_vertices_.for_each_near(p, 0.75 * L_, [&](vertex_descriptor w, double) {
        any = any || !std::binary_search(ring.begin(), ring.end(), w);
      });
      return any;
    };
    const bool both_sides = model_near(closest + 1.5 * L_ * na) && model_near(closest - 1.5 * L_ * na);
    return both_sides;
  }

  Point_3 closest_on_face(face_descriptor f, const Point_3& p) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    const typename Geom_traits::Triangle_3 t(pos(source(h, tm_)), pos(target(h, tm_)), pos(target(next(h, tm_), tm_)));
    return Geom_traits().construct_projected_point_3_object()(t, p);
  }

  // the closest point to p on the faces within two rings of the model vertex s
  Point_3 closest_near(vertex_descriptor s, const Point_3& p) const
  {
    Point_3 best = pos(s);
    double best_d = len(p - best);
    for(face_descriptor f : incident_faces(mesh_ring(s, 1))) {
      const Point_3 c = closest_on_face(f, p);
      if(len(c - p) < best_d) {
        best_d = len(c - p);
        best = c;
      }
    }
    return best;
  }

  // moves the model vertex w to t, or as far towards it as its faces stay unflipped and keep a
  // fifth of their area
  void snap_model_vertex(vertex_descriptor w, const Point_3& t)
  {
    const Point_3 start = pos(w);
    std::vector<std::pair<face_descriptor, Vector_3> > before;
    for(face_descriptor f : faces_around_target(halfedge(w, tm_), tm_))
      if(f != boost::graph_traits<TriangleMesh>::null_face())
        before.emplace_back(f, face_normal(f));
    for(double fraction : {1.0, 0.5, 0.25}) {
      set_pos(w, start + fraction * (t - start));
      bool fine = true;
      for(const auto& fn : before) {
        const Vector_3 n = face_normal(fn.first);
        fine = fine && CGAL::to_double(n * fn.second) > 0.2 * CGAL::to_double(fn.second.squared_length());
      }
      if(fine)
        return;
    }
    set_pos(w, start);
  }

  // splits the sheet's border edge (a, b) at its midpoint; the new vertex is a junction vertex
  // (null when a and b are no edge)
  vertex_descriptor split_border_edge(vertex_descriptor a, vertex_descriptor b)
  {
    const vertex_descriptor m = split_edge_at(a, b, CGAL::midpoint(pos(a), pos(b)));
    if(m != boost::graph_traits<TriangleMesh>::null_vertex())
      set_state(m, Front_state::NON_MANIFOLD);
    return m;
  }

  // Duan, Yang, Qin, section 3.2: the chain of non-manifold vertices is merged with the surface it
  // meets by vertex snapping. The model vertex closest to the first chain vertex's projection moves
  // there; for each next chain vertex, when its projection is within the reach of the one-ring of
  // the previous model vertex, the closest vertex of that one-ring moves to it, else a chain vertex
  // is inserted midway and merged first. The chain vertices take the model vertices' positions, so
  // consecutive pairs of each side are coincident edges: welded, the non-manifold edges.
  void attach_chain(std::vector<vertex_descriptor> chain, std::vector<Point_3> targets, bool closed)
  {
    using Curve = Junction_curve<vertex_descriptor>;
    // a model vertex: inside the surface met, not yet on the curve, and far from the chain in the
    // mesh (welded to a vertex of one of its faces, a face would collapse)
    std::vector<vertex_descriptor> sheet_ring;
    auto is_model = [&](vertex_descriptor w, const Curve& curve) {
      return !is_border_vertex(w) && std::find(curve.model.begin(), curve.model.end(), w) == curve.model.end() &&
             !std::binary_search(sheet_ring.begin(), sheet_ring.end(), w);
    };
    auto near_sheet = [&](vertex_descriptor c) {
      sheet_ring = mesh_ring(c, 3);
      for(vertex_descriptor x : chain)
        sheet_ring.push_back(x);
      std::sort(sheet_ring.begin(), sheet_ring.end());
    };
    Curve curve;
    // the first model vertex: the closest to the first projection
    vertex_descriptor first = boost::graph_traits<TriangleMesh>::null_vertex();
    double best = max_len_;
    near_sheet(chain[0]);
    all_vertices_.for_each_near(targets[0], max_len_, [&](vertex_descriptor w, double) {
      if(is_model(w, curve) && len(pos(w) - targets[0]) < best) {
        best = len(pos(w) - targets[0]);
        first = w;
      }
    });
    if(first == boost::graph_traits<TriangleMesh>::null_vertex())
      return;
    auto merge = [&](vertex_descriptor c, vertex_descriptor w, const Point_3& t) {
      snap_model_vertex(w, t);
      set_pos(c, pos(w));
      curve.sheet.push_back(c);
      curve.model.push_back(w);
    };
    merge(chain[0], first, targets[0]);
    // the next model vertex for a chain vertex whose projection is t: the closest of the one-ring
    // of the previous one, or null when t is beyond that one-ring (or the one-ring is used up)
    auto next_model = [&](const Point_3& t, bool closing) {
      const vertex_descriptor s = curve.model.back();
      vertex_descriptor best_w = boost::graph_traits<TriangleMesh>::null_vertex();
      double best_d = std::numeric_limits<double>::infinity(), reach = 0;
      for(vertex_descriptor w : vertices_around_target(halfedge(s, tm_), tm_)) {
        reach = (std::max)(reach, dist(s, w));
        if(!is_model(w, curve) || (closing && w == curve.model.front()))
          continue;
        if(len(pos(w) - t) < best_d) {
          best_d = len(pos(w) - t);
          best_w = w;
        }
      }
      return len(t - pos(s)) <= reach ? best_w : boost::graph_traits<TriangleMesh>::null_vertex();
    };
    std::size_t budget = 4 * chain.size() + 16;
    for(std::size_t i = 1; i < chain.size() && budget > 0; --budget) {
      near_sheet(chain[i]);
      const vertex_descriptor w = next_model(targets[i], false);
      if(w != boost::graph_traits<TriangleMesh>::null_vertex()) {
        merge(chain[i], w, targets[i]);
        ++i;
        continue;
      }
      if(dist(chain[i - 1], chain[i]) < 0.25 * L_)
        break; // no way along the model: the junction ends here
      const vertex_descriptor m = split_border_edge(chain[i - 1], chain[i]);
      if(m == boost::graph_traits<TriangleMesh>::null_vertex())
        break;
      chain.insert(chain.begin() + std::ptrdiff_t(i), m);
      targets.insert(targets.begin() + std::ptrdiff_t(i), closest_near(curve.model.back(), pos(m)));
    }
    curve.closed = false;
    if(closed && curve.sheet.size() == chain.size()) {
      // the last model vertex must be a neighbour of the first: chain vertices are inserted on the
      // closing edge until it is
      for(int k = 0; k < 8 && !curve.closed; ++k) {
        if(halfedge(curve.model.back(), curve.model.front(), tm_).second) {
          curve.closed = true;
          break;
        }
        const vertex_descriptor c = curve.sheet.back();
        if(dist(c, curve.sheet.front()) < 0.25 * L_)
          break;
        const vertex_descriptor m = split_border_edge(c, curve.sheet.front());
        if(m == boost::graph_traits<TriangleMesh>::null_vertex())
          break;
        chain.push_back(m);
        near_sheet(m);
        const Point_3 t = closest_near(curve.model.back(), pos(m));
        const vertex_descriptor w = next_model(t, true);
        if(w == boost::graph_traits<TriangleMesh>::null_vertex())
          break;
        merge(m, w, t);
      }
    }
    if(curve.sheet.size() >= 2)
      junctions_.push_back(std::move(curve));
  }

  // the vertex that a refinement put on the former edge (a, b): a common neighbour of a and b (the
  // closest to their midpoint; on the border when `border`), or null when (a, b) is still an edge
  vertex_descriptor edge_midpoint_vertex(vertex_descriptor a, vertex_descriptor b, bool border) const
  {
    if(halfedge(a, b, tm_).second)
      return boost::graph_traits<TriangleMesh>::null_vertex();
    std::vector<vertex_descriptor> around_b;
    for(vertex_descriptor w : vertices_around_target(halfedge(b, tm_), tm_))
      around_b.push_back(w);
    std::sort(around_b.begin(), around_b.end());
    const Point_3 mid = CGAL::midpoint(pos(a), pos(b));
    vertex_descriptor best = boost::graph_traits<TriangleMesh>::null_vertex();
    for(vertex_descriptor w : vertices_around_target(halfedge(a, tm_), tm_))
      if(std::binary_search(around_b.begin(), around_b.end(), w) && (!border || is_border_vertex(w)) &&
         (best == boost::graph_traits<TriangleMesh>::null_vertex() || len(pos(w) - mid) < len(pos(best) - mid)))
        best = w;
    return best;
  }

  // after a refinement: the junction vertices back at `corners`, the vertices that split its edges
  // (on both sheets; an edge split on one sheet only is split on the other) paired at the midpoints
  void refine_junction(Junction_curve<vertex_descriptor>& curve, const std::vector<Point_3>& corners)
  {
    Junction_curve<vertex_descriptor> refined;
    refined.closed = curve.closed;
    const std::size_t n = curve.sheet.size(), edges = curve.closed ? n : n - 1;
    for(std::size_t i = 0; i < n; ++i) {
      set_pos(curve.sheet[i], corners[i]);
      set_pos(curve.model[i], corners[i]);
    }
    for(std::size_t i = 0; i < n; ++i) {
      refined.sheet.push_back(curve.sheet[i]);
      refined.model.push_back(curve.model[i]);
      if(i >= edges)
        continue;
      const std::size_t j = (i + 1) % n;
      vertex_descriptor a = edge_midpoint_vertex(curve.sheet[i], curve.sheet[j], true);
      vertex_descriptor b = edge_midpoint_vertex(curve.model[i], curve.model[j], false);
      if(a == boost::graph_traits<TriangleMesh>::null_vertex() && b == boost::graph_traits<TriangleMesh>::null_vertex())
        continue;
      const Point_3 mid = CGAL::midpoint(corners[i], corners[j]);
      if(a == boost::graph_traits<TriangleMesh>::null_vertex())
        a = split_edge_at(curve.sheet[i], curve.sheet[j], mid);
      if(b == boost::graph_traits<TriangleMesh>::null_vertex())
        b = split_edge_at(curve.model[i], curve.model[j], mid);
      set_pos(a, mid);
      set_pos(b, mid);
      set_state(a, Front_state::NON_MANIFOLD);
      refined.sheet.push_back(a);
      refined.model.push_back(b);
    }
    curve = std::move(refined);
  }

  using Junction_chain = std::pair<std::vector<vertex_descriptor>, std::vector<Point_3> >;

  // the non-manifold vertices, in chains along their boundary loops: the runs of at least three
  // boundary vertices near a transverse face (with their closest points there), in the loops that
  // hold a vertex stopped as `NON_MANIFOLD`; `closed` says which chains are whole loops
  void junction_chains(std::vector<Junction_chain>& chains, std::vector<bool>& closed)
  {
    chains.clear();
    closed.clear();
    rebuild_vertex_grid();
    auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm_);
    for(halfedge_descriptor h : halfedges(tm_))
      put(seen, h, false);
    for(halfedge_descriptor h : halfedges(tm_)) {
      if(!is_border(h, tm_) || get(seen, h))
        continue;
      std::vector<vertex_descriptor> loop;
      bool any = false;
      for(halfedge_descriptor g : halfedges_around_face(h, tm_)) {
        put(seen, g, true);
        loop.push_back(target(g, tm_));
        any = any || front_state(target(g, tm_)) == Front_state::NON_MANIFOLD;
      }
      if(!any)
        continue;
      std::vector<Point_3> targets(loop.size());
      std::vector<char> near(loop.size());
      for(std::size_t i = 0; i < loop.size(); ++i)
        near[i] = transverse_target(loop[i], collision_, targets[i]);
      // gaps of one or two vertices between chain vertices belong to the chain (their sheet normal
      // can be off where the front stopped unevenly)
      const std::size_t n = loop.size();
      if(std::count(near.begin(), near.end(), char(1)) >= 3)
        for(std::size_t i = 0; i < n; ++i) {
          std::size_t gap = 0; // the run of vertices off the chain from i, after a chain vertex
          while(near[(i + n - 1) % n] && gap < 3 && !near[(i + gap) % n])
            ++gap;
          if(gap == 0 || gap > 2 || near[(i + gap) % n] != 1)
            continue;
          for(std::size_t k = i; k < i + gap; ++k)
            near[k % n] = transverse_target(loop[k % n], 2 * collision_, targets[k % n], false) ? 2 : 0;
        }
      const auto off = std::find(near.begin(), near.end(), char(0));
      if(off == near.end()) {
        chains.emplace_back(loop, targets);
        closed.push_back(true);
        continue;
      }
      // runs of near vertices, from a vertex that is not
      const std::size_t start = std::size_t(off - near.begin());
      Junction_chain run;
      for(std::size_t k = 1; k <= loop.size(); ++k) {
        const std::size_t i = (start + k) % loop.size();
        if(near[i]) {
          run.first.push_back(loop[i]);
          run.second.push_back(targets[i]);
        }
        if((!near[i] || k == loop.size()) && !run.first.empty()) {
          if(run.first.size() >= 3) {
            chains.push_back(run);
            closed.push_back(false);
          }
          run.first.clear();
          run.second.clear();
        }
      }
    }
  }

  // when the fronts stop: a vertex stopped as non-manifold that is in no chain (the face it met
  // was stitched away, or it met a fold of its own sheet) is only collided, so that the post
  // stitching and the hole fill take it
  void demote_lone_non_manifold()
  {
    if(non_manifold_.size() == non_manifold_checked_)
      return;
    non_manifold_checked_ = non_manifold_.size();
    std::vector<Junction_chain> chains;
    std::vector<bool> closed;
    junction_chains(chains, closed);
    std::vector<vertex_descriptor> kept;
    for(const Junction_chain& chain : chains)
      kept.insert(kept.end(), chain.first.begin(), chain.first.end());
    std::sort(kept.begin(), kept.end());
    for(halfedge_descriptor h : halfedges(tm_))
      if(is_border(h, tm_) && front_state(target(h, tm_)) == Front_state::NON_MANIFOLD &&
         !std::binary_search(kept.begin(), kept.end(), target(h, tm_)))
        set_state(target(h, tm_), Front_state::COLLIDED);
  }

  // the chains of non-manifold vertices are projected onto the surface they meet and attached to it
  void attach_junctions()
  {
    if(non_manifold_.empty())
      return;
    std::vector<Junction_chain> chains;
    std::vector<bool> closed;
    junction_chains(chains, closed);
    for(std::size_t i = 0; i < chains.size(); ++i)
      attach_chain(chains[i].first, chains[i].second, closed[i]);
    keep_weldable_junctions();
  }

  // A junction whose weld would merge two corners of a face is dropped (its sheet stays apart,
  // its border coincident with the model there): two chains attached along the same vertices of
  // the model, where a front folded onto itself, would weld two neighbours of a sheet into one
  // point. The junctions are kept in order, each when it welds cleanly with the ones kept before.
  void keep_weldable_junctions()
  {
    std::vector<Junction_curve<vertex_descriptor> > kept;
    for(const auto& junction : junctions_) {
      kept.push_back(junction);
      if(!welds_cleanly(kept))
        kept.pop_back();
    }
    junctions_.swap(kept);
  }

  // whether welding `junctions` leaves every face around their vertices with three distinct corners
  bool welds_cleanly(const std::vector<Junction_curve<vertex_descriptor> >& junctions) const
  {
    internal::Weld_classes<TriangleMesh> classes(tm_, junctions, "Tangential_flow_reconstruction_3");
    std::vector<vertex_descriptor> welded;
    for(const auto& junction : junctions) {
      welded.insert(welded.end(), junction.sheet.begin(), junction.sheet.end());
      welded.insert(welded.end(), junction.model.begin(), junction.model.end());
    }
    for(face_descriptor f : incident_faces(welded)) {
      std::vector<std::size_t> corners;
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm_), tm_))
        corners.push_back(classes.same.find(classes.of(v)));
      std::sort(corners.begin(), corners.end());
      if(std::adjacent_find(corners.begin(), corners.end()) != corners.end())
        return false;
    }
    return true;
  }

  // the border of an open object, where the fronts stalled: each stalled boundary vertex moves along
  // the outward direction of the data to the outermost of its nearest data points, then onto the
  // data; the faces around are relaxed with the border fixed
  void snap_border()
  {
    std::vector<vertex_descriptor> border;
    for(vertex_descriptor v : vertices(tm_))
      if(front_state(v) == Front_state::STALLED && is_border_vertex(v))
        border.push_back(v);
    if(border.empty())
      return;
    // the outward direction of the data border at a vertex: from the centroid of its nearest points
    // to it, in their plane (the data decide, not the ragged front)
    const std::size_t k = 2 * field_.number_of_neighbors();
    std::vector<std::size_t> near;
    for(vertex_descriptor v : border) {
      for(int round = 0; round < 4; ++round) { // (the nearest points change as the vertex moves)
        const auto plane = field_.tangent_plane(pos(v), k);
        Vector_3 u = pos(v) - plane.centroid;
        u = u - (u * plane.normal) * plane.normal;
        const double lu = len(u);
        if(!(lu > 0.1 * spacing_))
          break; // amid the data: no border here
        u = u / lu;
        near.clear();
        field_.nearest_neighbors(pos(v), k, std::back_inserter(near));
        double ahead = -std::numeric_limits<double>::infinity();
        for(std::size_t i : near)
          ahead = (std::max)(ahead, CGAL::to_double((field_.point(i) - pos(v)) * u));
        set_pos(v, field_.project(pos(v) + (std::max)(-4 * L_, (std::min)(L_, ahead)) * u));
      }
    }
    std::vector<face_descriptor> region;
    auto fixed = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    for(vertex_descriptor v : border) {
      put(fixed, v, true);
      for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          region.push_back(f);
    }
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    relax_mesh_region(tm_, region, parameters::minimum_edge_length(min_len_).vertex_is_constrained_map(fixed).number_of_relaxation_steps(2));
    // (the border vertices are fixed, so they survive the collapses; the faces around them are new)
    for(vertex_descriptor b : border)
      for(vertex_descriptor v : vertices_around_target(halfedge(b, tm_), tm_))
        if(!get(fixed, v))
          set_pos(v, field_.project_onto_quadric(pos(v)));
  }

  void remove_small_components()
  {
    auto component_of = get(CGAL::dynamic_face_property_t<std::size_t>(), tm_);
    const std::size_t none = std::size_t(-1);
    for(face_descriptor f : faces(tm_))
      put(component_of, f, none);
    std::vector<std::vector<face_descriptor> > small;
    std::size_t id = 0;
    for(face_descriptor seed : faces(tm_)) {
      if(get(component_of, seed) != none)
        continue;
      std::vector<face_descriptor> component, stack = {seed};
      put(component_of, seed, id);
      while(!stack.empty()) {
        const face_descriptor f = stack.back();
        stack.pop_back();
        component.push_back(f);
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_)) {
          const halfedge_descriptor o = opposite(h, tm_);
          if(!is_border(o, tm_) && get(component_of, face(o, tm_)) == none) {
            put(component_of, face(o, tm_), id);
            stack.push_back(face(o, tm_));
          }
        }
      }
      if(component.size() < 8)
        small.push_back(std::move(component));
      ++id;
    }
    for(const auto& component : small) {
      for(face_descriptor f : component)
        CGAL::Euler::remove_face(halfedge(f, tm_), tm_);
      ++status_.removed_components;
    }
  }

  void update_status(bool topology = true)
  {
    status_.vertices = static_cast<std::size_t>(std::distance(vertices(tm_).begin(), vertices(tm_).end()));
    status_.faces = static_cast<std::size_t>(std::distance(faces(tm_).begin(), faces(tm_).end()));
    status_.active_vertices = count_active();
    status_.unvisited_points = field_.size() - field_.number_of_visited() + isolated_;
    status_.time = time_;
    status_.junction_curves = junctions_.size();
    if(topology) {
      const Soup_topology t = welded_topology(tm_, junctions_); // counted on the welded surface
      status_.components = t.components;
      status_.boundary_loops = t.boundary_loops;
      status_.nonmanifold_edges = t.nonmanifold_edges;
    }
  }

  TriangleMesh& tm_;
  Field field_;
  Speed_function speed_;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<unsigned char> >::type state_;
  // marks that remove repeated elements from a list in one pass: an element is already in the
  // list being cleaned when its stamp is the current generation (no clearing)
  mutable typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<unsigned> >::type vertex_stamp_;
  mutable typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<unsigned> >::type face_stamp_;
  mutable unsigned vertex_generation_ = 0, face_generation_ = 0;
  double spacing_ = 0, L_ = 0, max_len_ = 0, min_len_ = 0, collision_ = 0, visited_ = 0, gap_ = 0, velocity_ = 0, dt_ = 0;
  double variance_threshold_ = 0;
  std::size_t seeds_at_once_ = 1, max_iterations_ = 0, cursor_ = 0, post_stitch_budget_ = 2000;
  unsigned levels_ = 0;
  Refinement_mode mode_ = Refinement_mode::AUTOMATIC;
  std::mt19937 rng_;
  double time_ = 0;
  bool finished_ = false;
  Tangential_flow_status status_;
  std::vector<halfedge_descriptor> front_;
  std::vector<std::pair<vertex_descriptor, Point_3> > front_positions_; // at the last progress check
  std::vector<vertex_descriptor> dead_, non_manifold_;
  std::vector<Junction_curve<vertex_descriptor> > junctions_;
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > failed_pairs_;
  std::size_t isolated_ = 0, non_manifold_checked_ = 0;
  internal::Spatial_hash_3<vertex_descriptor> all_vertices_;
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Reconstructs the surface of the unorganized points `points` into the empty mesh `tm` by the
  tangential flow (the 2.5D active contour): `Tangential_flow_reconstruction_3` run to the end.
  Each object of the data becomes a connected component of `tm`.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`.
  \tparam PointRange a model of `ConstRange` whose value type is the key type of the point map.
  \tparam TriangleMesh a model of `MutableFaceGraph` (tested with `CGAL::Surface_mesh`).

  \param points the data points (no normals needed).
  \param tm the output mesh, empty on entry.
  \param np the named parameters of the `Tangential_flow_reconstruction_3` constructor, and:

  \cgalNamedParamsBegin
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after each step}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the status of the run.
  \throws std::invalid_argument as the constructor does; `tm` is unchanged then.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
Tangential_flow_status reconstruct_by_tangential_flow(const PointRange& points, TriangleMesh& tm,
                                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Given = std::decay_t<decltype(get_parameter(np, internal_np::speed_function))>;
  using Speed = std::conditional_t<std::is_same<Given, CGAL::internal_np::Param_not_found>::value, CGAL::Default, Given>;
  Tangential_flow_reconstruction_3<TriangleMesh, ConcurrencyTag, Speed> reconstruction(points, tm, np);
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  return reconstruction.run(visitor);
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
