// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTELLIGENT_FLOW_H
#define CGAL_DEFORMABLE_SURFACE_INTELLIGENT_FLOW_H

/// \file intelligent_flow.h
/// The intelligent flow of Duan and Qin: an explicit triangle mesh moved by `ds/dt = F n` with an
/// application speed `F` (a `SpeedFunction`), kept well shaped by the relaxation toolkit, merging and
/// splitting on the fly by a local change of its signed distance and a re-extraction.

#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/differential_operators.h>
#include <DeformableSurface/feature_recovery.h>
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/deforming_surface.h>
#include <DeformableSurface/internal/grid_components.h>
#include <DeformableSurface/internal/mesh_signed_distance.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/spatial_hash.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceModels
  What an intelligent-flow run did.
*/
struct Intelligent_flow_status
{
  std::size_t steps = 0;           ///< steps done
  std::size_t merges = 0;          ///< topology changes in which fronts met and merged
  std::size_t splits = 0;          ///< topology changes in which a thin part of the inside pinched off
  std::size_t re_extractions = 0;  ///< topology changes (re-extractions of the surface from its signed distance)
  std::size_t local_re_extractions = 0; ///< those of the `re_extractions` done in boxes around the collisions (the others re-extracted the whole surface)
  std::size_t removed_specks = 0;  ///< times that components smaller than a target edge, with an edge under 0.3 target edges, were removed (below the model's resolution)
  double time = 0;                 ///< the evolution time reached (sum of the time steps)
  double last_time_step = 0;       ///< the time step of the last step
  double front_change = 0;         ///< how fast the surface moves: the RMS displacement of the vertices in the last step, in target edge lengths, scaled up to the nominal time step (see `Intelligent_flow_3`)
  std::size_t refinement_levels = 0; ///< levels of the refinement that fits the data (see `Intelligent_flow_3::refine()`)
  std::size_t refined_faces = 0;   ///< faces that those levels refined (their fitting error was above the `fitting_tolerance`)
  std::size_t sharp_edges = 0;     ///< edges on the sharp edges recovered at the end of `run()` (see `sharpness_angle`)
  double seconds = 0;              ///< wall-clock seconds of `run()`
  bool converged = false;          ///< the surface became stationary (see `convergence_tolerance`)
  bool vanished = false;           ///< the surface shrank to nothing
  bool cancelled = false;          ///< a visitor stopped the run
};

/*!
  \ingroup PkgDeformableSurfaceModels
  What `Intelligent_flow_3::refine()` did.
*/
struct Flow_refinement_report
{
  std::size_t levels = 0;               ///< levels done (not counting an undone one)
  std::vector<std::size_t> faces_above; ///< the faces above the `fitting_tolerance` before each level tried
  std::size_t faces_above_at_end = 0;   ///< the faces still above it at the end
  double max_error_at_end = 0;          ///< the largest fitting error of a face at the end (of the faces that are measured, see `refine()`)
  bool converged = false;               ///< no face is above the tolerance any more
  bool undone = false;                  ///< the last level tried left the mesh self-intersecting, and was undone
};

/*!
  \ingroup PkgDeformableSurfaceModels

  The intelligent flow (Duan and Qin, "PDE-based deformable surfaces"): the closed triangle mesh `tm`
  evolves by the initial-value problem `ds/dt = F(p, t, H, ...) n`, `s(0) = s0`, where `n` is the
  outward unit vertex normal, `H` the mean curvature (`-1/r` on a sphere) and `F` an application
  speed (a model of `SpeedFunction`: the weighted minimal surface flow `F = g (v + H) - grad g . n`
  of an image, a region speed, a distance to points, their sums...). `F > 0` grows the surface.

  One step:
  1. the vertex normals and mean curvatures (cotangent formula, `vertex_curvature()`), and `F` at
     every vertex (an error if it is not finite);
  2. an explicit step `p += dt F n` with the stable time step
     `dt = min(c l / max |F|, c l^2 / max b, 1 / max |dF/dn|)` (`l` the shortest edge, `b` the
     curvature weight of `F`, `c` the `cfl_number`, `dF/dn` the rate of change of `F` along the
     normal, by central differences over a twentieth of a target edge: the bound that keeps the step
     from overshooting the surface where `F` vanishes, which an image's edge can make steep on the
     scale of a coarse mesh), or the given `time_step`; vertices stay in the `domain` box. With
     `semi_implicit(true)`, the curvature term `b H n` (`H n` the cotangent Laplacian of the
     positions over twice the mixed area) is taken at the end of the step, as in the implicit
     fairing of Desbrun et al.: `(I - dt B L) p' = p + dt (F - b H) n`, solved by BiCGSTAB (a
     sparse system of the vertices, diagonally preconditioned); the bound `c l^2 / max b` goes,
     and `max |F|` is taken without the curvature term;
  3. collision detection: two vertices closer than the `collision_distance` whose normals face each
     other (their dot product below `-0.2`), or are at an angle (below `0.2`) while more than four
     edges apart on the mesh, and that approach each other (by at least a hundredth of the target
     edge length in the step), are on two sheets of the surface about to meet: where the
     thin region between them is outside, the fronts merge; where it is inside, the surface splits.
     The surface is then re-extracted in boxes around the collisions: its signed distance on a grid
     of a target edge length (AABB tree and side-of-mesh test, as
     `Level_set_3::initialize_from_mesh()`) is changed near the collisions only (the thin outside
     samples made inside for a merge, the thin inside samples made outside for a split), and the
     marching-cubes triangles inside the boxes replace the mesh's faces there; a strip of triangles
     (the least total rung length) joins each boundary loop of the hole to the loop of the patch
     that follows it, about an edge inside. The result is checked (closed, manifold, no
     self-intersection near the boxes); when a check fails, or the loops do not pair up (a sheet
     crossing a side of a box at a grazing angle), the boxes are grown twice by two edges, and then
     the whole surface is re-extracted by marching cubes. The new parts are relaxed. So the mesh
     never intersects itself, its topology follows the data, and the rest of the mesh is kept as it
     was (`Intelligent_flow_status::local_re_extractions` counts the local ones);
  4. the relaxation toolkit (`relax_mesh_region()`: splits, collapses, valence flips, tangential
     smoothing) keeps edges near the `target_edge_length` as the surface grows or shrinks;
  5. a component smaller than a target edge with an edge under 0.3 target edges is below the
     model's resolution and is removed (a marching-cubes bubble around one grid sample, a surface
     shrinking to nothing): the relaxation cannot collapse a tetrahedron, which would go on
     shrinking and bound the time step of the whole surface.

  The run stops when the surface is stationary: the RMS displacement of the vertices stays under
  `convergence_tolerance` target edge lengths per step for 10 steps, a step's displacement scaled
  up to the nominal time step when it was shorter (the CFL bound of a mesh whose shortest edge
  is the relaxation's minimum, 0.6 target edge lengths, without the bound of `dF/dn`), so that the
  short steps that a few short edges or a steep speed force (as after a re-extraction, or near an
  image's edge) do not pass for a stationary surface. The curvature term of a speed
  rounds the sharp edges and corners of the data off (by about a voxel for an image): at the end of
  `run()`, `recover_sharp_features()` cuts the mesh along the lines where the flat parts of the
  surface meet at more than the `sharpness_angle`, and leaves the smooth parts as they are. Then
  `refine()` refines, by up to `number_of_refinement_levels` levels, the faces that miss the data
  given by the `fitting_distance` by more than the `fitting_tolerance` (where the mesh is too
  coarse for the curvature, or misses a detail), and projects their vertices onto the data.

  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` property map
          (tested with `CGAL::Surface_mesh`).
  \tparam SpeedFunction a model of `SpeedFunction` called with `Front_point<GeomTraits>`.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag`; the result does not depend on it.
*/
template <class TriangleMesh, class SpeedFunction, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Intelligent_flow_3
{
public:
  /// \name Types
  /// @{
  using Triangle_mesh = TriangleMesh;   ///< the mesh type
  using Speed_function = SpeedFunction; ///< the speed type
  /// The mesh's internal vertex point map.
  using Vertex_point_map = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  /// The mesh's point type.
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type;
  /// The kernel of the mesh's points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  /// The kernel's vector type.
  using Vector_3 = typename Geom_traits::Vector_3;
  /// The mesh's vertex type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The mesh's face type.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// The signed distance to the data of `refine()` (see `fitting_distance`).
  using Distance = std::function<double(const Point_3&)>;
  /// @}

  /// \name Creation
  /// @{

  /*!
    Prepares the flow of `tm` (kept by reference and changed by `step()`) under `speed`.

    \cgalNamedParamsBegin
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the edge length that the relaxation keeps (edges are split above 4/3 of
          it and collapsed under 3/5 of it) and the spacing of the grid of a re-extraction}
        \cgalParamType{`double`}
        \cgalParamDefault{the mean edge length of `tm`}
      \cgalParamNEnd
      \cgalParamNBegin{collision_distance}
        \cgalParamDescription{how close two sheets of the surface come before they merge or split}
        \cgalParamType{`double`}
        \cgalParamDefault{1.5 `target_edge_length`}
      \cgalParamNEnd
      \cgalParamNBegin{cfl_number}
        \cgalParamDescription{the fraction of the stable time step taken; also the largest move of a
          vertex in one step, in shortest edge lengths}
        \cgalParamType{`double`}
        \cgalParamDefault{0.25}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{a fixed time step instead of the stable one}
        \cgalParamType{`double`}
        \cgalParamDefault{0: the stable time step}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the RMS displacement per step (scaled up to the nominal time step), in target edge lengths, under which the surface is stationary}
        \cgalParamType{`double`}
        \cgalParamDefault{`1e-3`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of `run()`}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{10000}
      \cgalParamNEnd
      \cgalParamNBegin{topology_changes}
        \cgalParamDescription{whether colliding sheets merge or split (else they stop where they meet)}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{domain}
        \cgalParamDescription{a box the vertices cannot leave (for an image: its bounding box)}
        \cgalParamType{`CGAL::Bbox_3`}
        \cgalParamDefault{unbounded}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_relaxation_steps}
        \cgalParamDescription{rounds of tangential smoothing of each relaxation}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{keep_connectivity}
        \cgalParamDescription{whether the relaxation of step 4 only smooths tangentially (no split,
          collapse or flip), so that the vertices and faces keep their identity from step to step
          while the topology does not change (a re-extraction makes a new mesh, relaxed as usual),
          and `run()` neither recovers sharp edges nor refines: for a surface that moves without
          growing or shrinking much, as in tracking}
        \cgalParamType{`bool`}
        \cgalParamDefault{`false`}
      \cgalParamNEnd
      \cgalParamNBegin{semi_implicit}
        \cgalParamDescription{whether the curvature term is integrated implicitly (needs a speed with
          `terms()`, whose `curvature_weight` is not negative)}
        \cgalParamType{`bool`}
        \cgalParamDefault{`false`}
      \cgalParamNEnd
      \cgalParamNBegin{sharpness_angle}
        \cgalParamDescription{the sharp edges recovered at the end of `run()`: where flat parts of the
          surface meet with normals at least this angle apart, in degrees (between 10 and 150; 0:
          none), see `recover_sharp_features()`}
        \cgalParamType{`double`}
        \cgalParamDefault{40}
      \cgalParamNEnd
      \cgalParamNBegin{fitting_distance}
        \cgalParamDescription{the signed distance to the data (positive outside), a callable
          `double(const Point_3&)`, that `refine()` fits: for an image, `[&](const Point_3& p) {
          return image.iso_surface_distance(p, iso); }`}
        \cgalParamType{a callable}
        \cgalParamDefault{none: `refine()` refines where the curvature is high}
      \cgalParamNEnd
      \cgalParamNBegin{fitting_tolerance}
        \cgalParamDescription{the fitting error of a face (see `refine()`) above which it is refined}
        \cgalParamType{`double`}
        \cgalParamDefault{a tenth of the `target_edge_length`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_refinement_levels}
        \cgalParamDescription{the levels of `refine()` at the end of `run()` (at most 6)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{2 with a `fitting_distance`, else 0}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument when `tm` is empty, not a closed triangle mesh, has a non-finite
    coordinate, encloses a negative volume (inward oriented) or leaves the `domain`, or a parameter
    is out of range (`tm` is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Intelligent_flow_3(TriangleMesh& tm, SpeedFunction speed, const NamedParameters& np = parameters::default_values())
    : tm_(tm), surface_(tm, where_), vpm_(surface_.vpm_), verts_(surface_.verts_), drift_(surface_.drift_),
      speed_(std::move(speed))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double mean = surface_.checked_mean_edge_length();
    h_ = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), mean));
    internal::check_positive(h_, where_, "target_edge_length");
    delta_ = double(choose_parameter(get_parameter(np, internal_np::collision_distance), 1.5 * h_));
    internal::check_positive(delta_, where_, "collision_distance");
    surface_.set_lengths(h_, delta_);
    cfl_ = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.25));
    internal::check_positive(cfl_, where_, "cfl_number");
    if(cfl_ > 1)
      internal::throw_invalid_argument(where_, "parameter 'cfl_number' must be at most 1");
    fixed_dt_ = double(choose_parameter(get_parameter(np, internal_np::time_step), 0.0));
    internal::check_non_negative(fixed_dt_, where_, "time_step");
    tolerance_ = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 1e-3));
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");
    max_iterations_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10000u));
    topology_ = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
    smoothing_ = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
    keep_connectivity_ = bool(choose_parameter(get_parameter(np, internal_np::keep_connectivity), false));
    semi_implicit_ = bool(choose_parameter(get_parameter(np, internal_np::semi_implicit), false));
    if(semi_implicit_ && !internal::Has_speed_terms<SpeedFunction, Front>::value)
      internal::throw_invalid_argument(where_, "parameter 'semi_implicit' needs a speed with terms() (its curvature weight)");
    sharpness_ = double(choose_parameter(get_parameter(np, CGAL::internal_np::sharpness_angle), 40.0));
    if(!(sharpness_ == 0 || (sharpness_ >= 10 && sharpness_ <= 150)))
      internal::throw_invalid_argument(where_, "parameter 'sharpness_angle' must be 0 or between 10 and 150 degrees");
    fitting_distance_ = choose_parameter(get_parameter(np, internal_np::fitting_distance), Distance());
    fitting_tolerance_ = double(choose_parameter(get_parameter(np, internal_np::fitting_tolerance), 0.1 * h_));
    internal::check_positive(fitting_tolerance_, where_, "fitting_tolerance");
    levels_ = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_refinement_levels), fitting_distance_ ? 2u : 0u));
    if(levels_ > max_refinement_levels)
      internal::throw_invalid_argument(where_, "parameter 'number_of_refinement_levels' must be at most 6");
    surface_.set_domain(choose_parameter(get_parameter(np, internal_np::domain), CGAL::Bbox_3(-inf(), -inf(), -inf(), inf(), inf(), inf())));
  }
  /// @}

  /// \name Evolution
  /// @{

  /*!
    One step of the flow (see the class description); `false` when the surface is stationary or
    vanished.
    \throws std::runtime_error when the speed is not finite at a vertex, a vertex would move by more
    than two target edge lengths (a given `time_step` far above the stable one), or, in a
    semi-implicit step, a curvature weight is negative or the solver does not converge (the mesh is
    left as it was before the step).
  */
  bool step()
  {
    if(vanished_ || faces(tm_).empty()) {
      vanished_ = true;
      return false;
    }
    sharp_pairs_.clear();
    evaluate();
    const double dt = time_step();
    std::vector<Point_3> next = semi_implicit_ ? semi_implicit_positions(dt) : std::vector<Point_3>();
    if(!semi_implicit_) {
      next.resize(verts_.size());
      for(std::size_t i = 0; i < verts_.size(); ++i)
        next[i] = get(vpm_, verts_[i]) + dt * speed_value_[i] * normal_[i];
    }
    double sum2 = 0, max_move = 0;
    moves_.resize(verts_.size());
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      next[i] = surface_.clamped(next[i]);
      const double d = internal::vector_length(next[i] - get(vpm_, verts_[i]));
      moves_[i] = d;
      sum2 += d * d;
      max_move = (std::max)(max_move, d);
    }
    // a stable step moves a vertex by a fraction of an edge; a given time step far above the
    // stable one makes the surface blow up
    if(max_move > 2 * h_)
      throw std::runtime_error(std::string(where_) + ": a vertex would move by more than two target edge lengths in one "
                               "step: the time step is too large for a stable step (the mesh is left as it was)");
    for(std::size_t i = 0; i < verts_.size(); ++i)
      put(vpm_, verts_[i], next[i]);
    if(drift_.size() != verts_.size())
      drift_.assign(verts_.size(), 0.0);
    double max_drift = 0;
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      drift_[i] += moves_[i];
      max_drift = (std::max)(max_drift, drift_[i]);
    }
    time_ += dt;
    last_dt_ = dt;
    ++steps_;
    // scaled up to the nominal step: a step that a short edge shortens moves the
    // vertices less, but the surface is no closer to stationary
    const double scale = dt > 0 ? (std::max)(1.0, nominal_dt_ / dt) : 1.0;
    front_change_ = verts_.empty() ? 0 : std::sqrt(sum2 / double(verts_.size())) / h_ * scale;
    calm_ = front_change_ <= tolerance_ ? calm_ + 1 : 0;

    bool changed = false;
    if(topology_) {
      // the displacements of the step without the domain's clamp
      std::vector<Vector_3> step_moves(verts_.size());
      for(std::size_t i = 0; i < verts_.size(); ++i)
        step_moves[i] = last_dt_ * speed_value_[i] * normal_[i];
      surface_.detect_collisions(normal_, step_moves);
      if(!surface_.collisions_.empty()) {
        surface_.re_extract();
        calm_ = 0;
        changed = true;
      }
    }
    // the parts of the surface that moved by a fifth of an edge since they were last relaxed are
    // relaxed again (with the faces around the vertices that moved by a fiftieth at least): a
    // surface that has reached the data in most places only relaxes its moving fronts
    if(!changed && max_drift >= 0.2 * h_)
      surface_.relax(smoothing_, 0.02 * h_, !keep_connectivity_);
    surface_.remove_specks();
    if(faces(tm_).empty())
      vanished_ = true;
    converged_ = !vanished_ && calm_ >= stationary_steps;
    return !(converged_ || vanished_);
  }

  /*!
    Runs `step()` until the surface is stationary or vanishes, `number_of_iterations` steps are
    done, or the visitor (a model of `Visitor`) returns `false`, then recovers the sharp edges
    (unless `sharpness_angle` is 0 or `keep_connectivity` is set) and refines the mesh where it does not fit the data (`refine()`
    with `number_of_refinement_levels`, unless `keep_connectivity` is set), unless the visitor stopped the run. The visitor is called after
    every step (`energy` is the front change), its `on_topology_change()` hook, when it has one,
    after every merge or split, and its `on_finish()` hook on the final mesh.
  */
  template <class Visitor = Default_visitor>
  Intelligent_flow_status run(Visitor&& visitor = Visitor())
  {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t first = steps_;
    bool cancelled = false;
    while(steps_ - first < max_iterations_) {
      const std::size_t changes = surface_.re_extractions_;
      const bool go_on = step();
      const Step_report report = step_report(first, "evolving");
      if(surface_.re_extractions_ != changes)
        internal::visit_topology_change(visitor, report);
      if(!internal::visit_step(visitor, report)) {
        cancelled = true;
        break;
      }
      if(!go_on)
        break;
    }
    if(!cancelled && !vanished_ && !keep_connectivity_ && sharpness_ > 0 && !faces(tm_).empty()) {
      auto sharp = get(CGAL::dynamic_edge_property_t<bool>(), tm_);
      for(auto e : edges(tm_))
        put(sharp, e, false);
      recover_sharp_features(tm_, CGAL::parameters::sharpness_angle(sharpness_).edge_is_constrained_map(sharp));
      sharp_pairs_.clear();
      for(auto e : edges(tm_))
        if(get(sharp, e))
          sharp_pairs_.emplace_back(source(halfedge(e, tm_), tm_), target(halfedge(e, tm_), tm_));
    }
    if(!cancelled && !vanished_ && !keep_connectivity_ && levels_ > 0 && !faces(tm_).empty())
      refine(levels_);
    sharp_edges_ = sharp_pairs_.size();
    internal::visit_finish(visitor, step_report(first, converged_ ? "converged" : (vanished_ ? "vanished" : "stopped")));
    Intelligent_flow_status s = status();
    s.cancelled = cancelled;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  }

  /*!
    Refines the mesh where it does not fit the data, by up to `levels` levels (the levels of detail
    of the 2.5D active contour, section 4, done with the toolkit's `refine_faces()`); `run()` calls
    it with `number_of_refinement_levels` before it recovers the sharp edges.

    The fitting error of a face: with a `fitting_distance` `d`, the RMS of `d` at the barycentres
    of the four sub-triangles of its midpoint quadrisection (see `fitting_error()`). For a face
    whose corners lie on the data this is its sag, about `k l^2 / 8` for a curvature `k` across an
    edge of length `l`: the error is high where the curvature is high for the size of the face, or
    where the face misses a detail (a corner that the flow rounded off). Without a fitting distance,
    the sag that the curvature predicts: the largest `l a / 8` over the face's edges, `a` the angle
    between the vertex normals at the edge's ends. Left as they are: the faces whose error is not
    finite or above two target edge lengths (where the surface did not reach the data); after the
    first level, those with a corner that the projection could not bring within the tolerance of
    the data; and the faces with a corner on a sharp edge that `run()` recovered, or at an edge
    sharper than the `sharpness_angle` (the planes of the feature shape them, not the data, whose
    edges the curvature term or the image's resolution rounded).

    Each level:
    1. the faces whose fitting error is above the `fitting_tolerance` are split 1-to-4 and the
       refinement is closed red-green (no T-junction); the new vertices go where the modified
       butterfly rule puts them;
    2. one round of valence flips and tangential smoothing over the faces around the new vertices
       and the corners of the refined faces (`relax_mesh_region()`);
    3. with a fitting distance, the vertices of those faces are projected onto the data along their
       normals (so that the faces keep their shape): Newton steps on `d(p + t n)`, the derivative by
       central differences, while `|d|` decreases and `|t|` stays under a quarter of a target edge
       length, kept only where `|d|` ends under a tenth of the tolerance; three rounds, with a
       round of tangential smoothing between them. The projection is undone at the corners of a
       face that it turns over, or that it makes intersect another face.

    The faces around a sharp edge keep their planes: their edges are split at the midpoints (the
    halves of a sharp edge stay sharp), and their vertices are neither smoothed nor projected. A
    level after which the mesh still intersects itself is undone, and the refinement stops there.
    The fitting distance is called concurrently with the `Parallel_tag`.

    The refinement is at the end of a run: a later `step()` relaxes the mesh to the
    `target_edge_length` again where the surface moves.

    \throws std::invalid_argument if `levels` is above 6.
  */
  Flow_refinement_report refine(unsigned levels)
  {
    if(levels > max_refinement_levels)
      internal::throw_invalid_argument(where_, "refine: at most 6 levels");
    Flow_refinement_report report;
    if(vanished_ || faces(tm_).empty())
      return report;
    for(unsigned level = 0;; ++level) {
      std::vector<face_descriptor> selected;
      double worst = 0;
      faces_to_refine(selected, worst, level > 0);
      if(level == levels || selected.empty()) {
        report.faces_above_at_end = selected.size();
        report.max_error_at_end = worst;
        report.converged = selected.empty();
        break;
      }
      report.faces_above.push_back(selected.size());
      // a copy to go back to, and the way from the mesh's vertices to the copy's
      TriangleMesh backup;
      std::vector<std::pair<vertex_descriptor, vertex_descriptor> > to_backup;
      CGAL::copy_face_graph(tm_, backup, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(to_backup)));
      const std::vector<std::pair<vertex_descriptor, vertex_descriptor> > sharp_before = sharp_pairs_;
      if(!refine_level(selected)) {
        CGAL::clear(tm_);
        std::vector<std::pair<vertex_descriptor, vertex_descriptor> > from_backup;
        CGAL::copy_face_graph(backup, tm_, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(from_backup)));
        vpm_ = get(CGAL::vertex_point, tm_);
        std::map<vertex_descriptor, vertex_descriptor> in_backup(to_backup.begin(), to_backup.end()),
          restored(from_backup.begin(), from_backup.end());
        sharp_pairs_.clear();
        for(const auto& uv : sharp_before)
          sharp_pairs_.emplace_back(restored[in_backup[uv.first]], restored[in_backup[uv.second]]);
        report.undone = true;
        report.faces_above_at_end = selected.size();
        report.max_error_at_end = worst;
        break;
      }
      ++report.levels;
      ++refinement_levels_;
      refined_faces_ += selected.size();
    }
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.assign(verts_.size(), 0.0);
    return report;
  }

  /// The state reached so far.
  Intelligent_flow_status status() const
  {
    Intelligent_flow_status s;
    s.steps = steps_;
    s.merges = surface_.merges_;
    s.splits = surface_.splits_;
    s.re_extractions = surface_.re_extractions_;
    s.local_re_extractions = surface_.local_re_extractions_;
    s.removed_specks = surface_.removed_specks_;
    s.refinement_levels = refinement_levels_;
    s.refined_faces = refined_faces_;
    s.sharp_edges = sharp_edges_;
    s.time = time_;
    s.last_time_step = last_dt_;
    s.front_change = front_change_;
    s.converged = converged_;
    s.vanished = vanished_;
    return s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The evolving mesh.
  const TriangleMesh& mesh() const { return tm_; }
  /// The speed.
  const SpeedFunction& speed() const { return speed_; }
  /// The evolution time reached.
  double time() const { return time_; }
  /// The target edge length.
  double target_edge_length() const { return h_; }
  /// The collision distance.
  double collision_distance() const { return delta_; }
  /// @}

private:
  static constexpr std::size_t stationary_steps = 10;
  // the relaxation's shortest edge, in target edge lengths (also the edge of the nominal time step)
  static constexpr double min_edge_ratio = internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag>::min_edge_ratio;
  static constexpr const char* where_ = "Intelligent_flow_3";
  static constexpr unsigned max_refinement_levels = 6;
  using Front = Front_point<Geom_traits>;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;

  static double inf() { return std::numeric_limits<double>::infinity(); }

  // refine(): the faces above the fitting tolerance (`worst`: the largest error measured); after
  // the first level, not those with a corner that the projection did not bring onto the data
  void faces_to_refine(std::vector<face_descriptor>& selected, double& worst, bool projected_corners) const
  {
    const std::vector<vertex_descriptor> vs(vertices(tm_).begin(), vertices(tm_).end());
    // the vertex normals (the sag without data) or the distances of the vertices to the data
    const std::vector<Vector_3> normals = fitting_distance_ ? std::vector<Vector_3>() : surface_.vertex_normals(vs);
    std::vector<double> distance(fitting_distance_ ? vs.size() : 0);
    internal::parallel_for<ConcurrencyTag>(distance.size(), [&](std::size_t i) {
      distance[i] = std::abs(fitting_distance_(get(vpm_, vs[i])));
    }, 256);
    auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm_);
    auto on_sharp = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    for(std::size_t i = 0; i < vs.size(); ++i) {
      put(index, vs[i], i);
      put(on_sharp, vs[i], false);
    }
    for(const auto& uv : sharp_pairs_) {
      put(on_sharp, uv.first, true);
      put(on_sharp, uv.second, true);
    }
    const std::vector<face_descriptor> fs(faces(tm_).begin(), faces(tm_).end());
    std::vector<double> error(fs.size());
    internal::parallel_for<ConcurrencyTag>(fs.size(), [&](std::size_t i) {
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(fs[i], tm_), tm_))
        if(get(on_sharp, v)) {
          error[i] = -1; // shaped by the planes of the sharp edge, not by the data
          return;
        }
      if(sharpness_ > 0)
        for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(fs[i], tm_), tm_))
          if(!is_border(opposite(g, tm_), tm_) && normal_angle(g) > sharpness_) {
            error[i] = -1; // at a crease that the recovery left
            return;
          }
      if(fitting_distance_) {
        const Fitting_error e = fitting_error(fs[i], tm_, fitting_distance_);
        error[i] = std::sqrt(e.variance + e.mean * e.mean);
        // a corner off the data: the flow stopped away from it (where the data is not a clear
        // surface), or the projection could not bring it there
        const double off = projected_corners ? fitting_tolerance_ : 2 * fitting_tolerance_;
        for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(fs[i], tm_), tm_))
          if(!(distance[get(index, v)] <= off))
            error[i] = -1;
        return;
      }
      double sag = 0;
      for(auto g : CGAL::halfedges_around_face(halfedge(fs[i], tm_), tm_)) {
        const double angle = angle_between(normals[get(index, source(g, tm_))], normals[get(index, target(g, tm_))]);
        sag = (std::max)(sag, surface_.edge_length(g) * angle / 8);
      }
      error[i] = sag;
    }, 256);
    for(std::size_t i = 0; i < fs.size(); ++i) {
      if(!(error[i] >= 0 && error[i] <= 2 * h_)) // not finite, or the surface did not reach the data there
        continue;
      worst = (std::max)(worst, error[i]);
      if(error[i] > fitting_tolerance_)
        selected.push_back(fs[i]);
    }
  }

  // the angle between `u` and `v`, in radians
  static double angle_between(const Vector_3& u, const Vector_3& v)
  {
    return std::atan2(internal::vector_length(CGAL::cross_product(u, v)), CGAL::to_double(u * v));
  }

  // the (area-weighted) normal of the face of `g`, its corners placed by `point(vertex)`
  template <class PointOf>
  Vector_3 face_normal(halfedge_descriptor g, const PointOf& point) const
  {
    const Point_3 a = point(source(g, tm_)), b = point(target(g, tm_)), c = point(target(next(g, tm_), tm_));
    return CGAL::cross_product(b - a, c - a);
  }

  // the angle between the normals of the faces on both sides of `g`, in degrees
  double normal_angle(halfedge_descriptor g) const
  {
    const auto at = [&](vertex_descriptor v) { return get(vpm_, v); };
    return angle_between(face_normal(g, at), face_normal(opposite(g, tm_), at)) * 180 / CGAL_PI;
  }

  // `p` moved along the unit vector `n` onto the data: Newton steps on the fitting distance (see refine())
  Point_3 projected(const Point_3& p, const Vector_3& n) const
  {
    double t = 0, d = fitting_distance_(p);
    if(!std::isfinite(d))
      return p;
    const double e = 0.05 * h_;
    for(int iteration = 0; iteration < 6 && std::abs(d) > 1e-4 * h_; ++iteration) {
      const double slope = (fitting_distance_(p + (t + e) * n) - fitting_distance_(p + (t - e) * n)) / (2 * e);
      if(!(std::abs(slope) > 1e-3) || !std::isfinite(slope))
        break;
      const double u = t - d / slope;
      const double du = fitting_distance_(surface_.clamped(p + u * n));
      if(!(std::abs(du) < std::abs(d)) || std::abs(u) > 0.25 * h_)
        break;
      t = u;
      d = du;
    }
    // only onto the data: where the iterations do not reach it (no data within a quarter of an edge
    // along the normal, a distance that is not a distance there), the vertex stays
    return std::abs(d) <= 0.1 * fitting_tolerance_ ? surface_.clamped(p + t * n) : p;
  }

  // the vertices of the faces around the vertices `vs`
  std::vector<vertex_descriptor> vertices_of_faces_around(const std::vector<vertex_descriptor>& vs) const
  {
    auto seen = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    std::vector<vertex_descriptor> out;
    for(vertex_descriptor v : vs)
      for(vertex_descriptor u : CGAL::vertices_around_target(halfedge(v, tm_), tm_))
        for(vertex_descriptor w : {u, v})
          if(!get(seen, w)) {
            put(seen, w, true);
            out.push_back(w);
          }
    return out;
  }

  // one level of refine() on the `selected` faces; the faces with a corner on a sharp edge (of
  // sharp_pairs_) keep their planes: their edges are split at the midpoints, and their vertices are
  // neither smoothed nor projected. False when the level made the mesh intersect itself (the caller
  // restores the mesh).
  bool refine_level(const std::vector<face_descriptor>& selected)
  {
    using Pair = std::pair<vertex_descriptor, vertex_descriptor>;
    const auto sorted = [](vertex_descriptor a, vertex_descriptor b) { return a < b ? Pair(a, b) : Pair(b, a); };
    auto straight = get(CGAL::dynamic_edge_property_t<bool>(), tm_);
    auto fixed = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    for(auto e : edges(tm_))
      put(straight, e, false);
    for(auto v : vertices(tm_))
      put(fixed, v, false);
    std::set<Pair> sharp;
    for(const auto& uv : sharp_pairs_) {
      sharp.insert(sorted(uv.first, uv.second));
      for(vertex_descriptor s : {uv.first, uv.second})
        for(halfedge_descriptor g : CGAL::halfedges_around_target(halfedge(s, tm_), tm_))
          for(halfedge_descriptor k : {g, opposite(g, tm_)})
            if(!is_border(k, tm_))
              for(halfedge_descriptor fe : CGAL::halfedges_around_face(k, tm_))
                put(straight, edge(fe, tm_), true);
    }
    auto seen = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    std::vector<vertex_descriptor> touched;
    for(face_descriptor f : selected)
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm_), tm_))
        if(!get(seen, v)) {
          put(seen, v, true);
          touched.push_back(v);
        }
    std::vector<Pair> halves;
    std::set<Pair> split_sharp;
    auto on_split = [&](vertex_descriptor v, vertex_descriptor a, vertex_descriptor b) {
      touched.push_back(v);
      if(sharp.count(sorted(a, b)) != 0) {
        split_sharp.insert(sorted(a, b));
        halves.emplace_back(a, v);
        halves.emplace_back(v, b);
      }
    };
    refine_faces(tm_, selected,
                 parameters::refinement_rule(Refinement_rule::BUTTERFLY,
                 parameters::edge_split_visitor(std::ref(on_split), CGAL::parameters::edge_is_constrained_map(straight))));
    std::vector<Pair> kept;
    for(const auto& uv : sharp_pairs_)
      if(split_sharp.count(sorted(uv.first, uv.second)) == 0)
        kept.push_back(uv);
    kept.insert(kept.end(), halves.begin(), halves.end());
    sharp_pairs_.swap(kept);
    // the halves of a split straight edge stay straight: the ends of the straight edges are the
    // vertices of the faces around the sharp edges, and the new vertices on their edges
    for(auto e : edges(tm_))
      if(get(straight, e)) {
        put(fixed, source(halfedge(e, tm_), tm_), true);
        put(fixed, target(halfedge(e, tm_), tm_), true);
      }
    std::vector<face_descriptor> region;
    {
      auto in_region = get(CGAL::dynamic_face_property_t<bool>(), tm_);
      for(vertex_descriptor v : touched)
        for(face_descriptor f : CGAL::faces_around_target(halfedge(v, tm_), tm_))
          if(f != boost::graph_traits<TriangleMesh>::null_face() && !get(in_region, f)) {
            put(in_region, f, true);
            region.push_back(f);
          }
    }
    const auto relax_region = [&](bool flip) {
      relax_mesh_region(tm_, region,
                        CGAL::parameters::do_flip(flip).number_of_relaxation_steps(1u).edge_is_constrained_map(straight)
                                         .vertex_is_constrained_map(fixed));
    };
    relax_region(true);
    if(!fitting_distance_)
      return !CGAL::Polygon_mesh_processing::does_self_intersect<ConcurrencyTag>(tm_);

    // the projection onto the data, along the vertex normals so that the faces keep their shape,
    // with tangential smoothing between the rounds; undone at the vertices of the faces that it
    // turns over or makes intersect others
    std::vector<vertex_descriptor> moved;
    for(vertex_descriptor v : vertices_of_faces_around(touched))
      if(!get(fixed, v))
        moved.push_back(v);
    auto before = get(CGAL::dynamic_vertex_property_t<Point_3>(), tm_);
    for(vertex_descriptor v : vertices(tm_))
      put(before, v, get(vpm_, v));
    std::vector<Point_3> ps(moved.size());
    for(int round = 0; round < 3; ++round) {
      const std::vector<Vector_3> ns = surface_.vertex_normals(moved);
      internal::parallel_for<ConcurrencyTag>(moved.size(), [&](std::size_t i) { ps[i] = projected(get(vpm_, moved[i]), ns[i]); }, 64);
      for(std::size_t i = 0; i < moved.size(); ++i)
        put(vpm_, moved[i], ps[i]);
      if(round < 2)
        relax_region(false); // no flip: the faces stay those of `before`
    }
    const auto now = [&](vertex_descriptor u) { return get(vpm_, u); };
    const auto then = [&](vertex_descriptor u) { return get(before, u); };
    const auto undo = [&](face_descriptor f) {
      for(vertex_descriptor u : CGAL::vertices_around_face(halfedge(f, tm_), tm_))
        put(vpm_, u, get(before, u));
    };
    for(int round = 0; round < 4; ++round) {
      bool folded = false;
      for(vertex_descriptor v : moved)
        for(face_descriptor f : CGAL::faces_around_target(halfedge(v, tm_), tm_))
          if(f != boost::graph_traits<TriangleMesh>::null_face() &&
             !(CGAL::to_double(face_normal(halfedge(f, tm_), now) * face_normal(halfedge(f, tm_), then)) > 0)) {
            undo(f);
            folded = true;
          }
      if(!folded)
        break;
    }
    for(int round = 0;; ++round) {
      std::vector<std::pair<face_descriptor, face_descriptor> > pairs;
      CGAL::Polygon_mesh_processing::self_intersections<ConcurrencyTag>(tm_, std::back_inserter(pairs));
      if(pairs.empty())
        return true;
      if(round == 3)
        return false;
      for(const auto& fg : pairs) {
        undo(fg.first);
        undo(fg.second);
      }
    }
  }

  // normals, curvatures and speeds at every vertex
  void evaluate()
  {
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    const std::size_t n = verts_.size();
    normal_.resize(n);
    speed_value_.resize(n);
    curvature_weight_.resize(n);
    signed_weight_.assign(n, 0);
    area_.resize(n);
    mean_curvature_.resize(n);
    stiffness_.resize(n);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      bool boundary = false;
      const auto c = internal::one_ring_curvature<Geom_traits>(verts_[i], tm_, vpm_, &boundary);
      Front q;
      q.position = get(vpm_, verts_[i]);
      q.normal = c.normal;
      q.curvature = c.mean_curvature;
      q.time = time_;
      normal_[i] = c.normal;
      speed_value_[i] = CGAL::to_double(speed_(q));
      // the rate of change of F along the normal (an explicit step overshoots the surface where
      // F = 0 when dt |dF/dn| > 1, and oscillates about it when above 2), by central differences
      // over a twentieth of an edge: a speed may change over much less than an edge (an image's
      // edge seen by a coarse mesh)
      {
        const double e = 0.05 * h_;
        Front a = q, b = q;
        a.position = q.position + e * c.normal;
        b.position = q.position - e * c.normal;
        stiffness_[i] = std::abs(CGAL::to_double(speed_(a)) - CGAL::to_double(speed_(b))) / (2 * e);
      }
      area_[i] = c.area;
      mean_curvature_[i] = c.mean_curvature;
      if constexpr(internal::Has_speed_terms<SpeedFunction, Front>::value) {
        signed_weight_[i] = double(speed_.terms(q).curvature_weight);
        curvature_weight_[i] = std::abs(signed_weight_[i]);
      } else {
        // the curvature weight by a difference quotient, for the stable time step
        Front r = q;
        const double e = 1e-3 / h_;
        r.curvature += e;
        curvature_weight_[i] = std::abs(CGAL::to_double(speed_(r)) - speed_value_[i]) / e;
      }
    }, 256);
    for(std::size_t i = 0; i < n; ++i)
      if(semi_implicit_ && signed_weight_[i] < 0) {
        std::ostringstream os;
        os.precision(17);
        os << where_ << ": a semi-implicit step needs a curvature weight that is not negative; it is "
           << signed_weight_[i] << " at the vertex (" << get(vpm_, verts_[i]) << ")";
        throw std::runtime_error(os.str());
      }
    for(std::size_t i = 0; i < n; ++i)
      if(!std::isfinite(speed_value_[i]) || !std::isfinite(curvature_weight_[i]) || !std::isfinite(stiffness_[i])) {
        std::ostringstream os;
        os.precision(17);
        os << where_ << ": the speed is not finite at the vertex (" << get(vpm_, verts_[i]) << ")";
        throw std::runtime_error(os.str());
      }
  }

  double time_step()
  {
    if(fixed_dt_ > 0)
      return nominal_dt_ = fixed_dt_;
    const double l = (std::max)(surface_.shortest_edge(), 1e-3 * h_);
    double max_f = 0, max_b = 0, max_k = 0;
    for(std::size_t i = 0; i < speed_value_.size(); ++i) {
      // the semi-implicit step takes the curvature term out of the explicit part
      const double f = semi_implicit_ ? speed_value_[i] - signed_weight_[i] * mean_curvature_[i] : speed_value_[i];
      max_f = (std::max)(max_f, std::abs(f));
      if(!semi_implicit_)
        max_b = (std::max)(max_b, curvature_weight_[i]);
      max_k = (std::max)(max_k, stiffness_[i]);
    }
    if(reference_speed_ == 0)
      reference_speed_ = max_f > 0 ? max_f : 1;
    // never longer than the first step's move of cfl * h at the first speed, so that a surface
    // whose speed vanishes everywhere does not take an unbounded step
    // the bound for an edge length l, and the nominal step: the bound for the shortest edge that
    // the relaxation keeps
    // (without the bound of the speed's rate of change, which a few vertices near where F vanishes
    // set, so that a surface slowed down by it does not pass for stationary)
    auto bound = [&](double length) {
      double t = cfl_ * h_ / reference_speed_;
      if(max_f > 0)
        t = (std::min)(t, cfl_ * length / max_f);
      if(max_b > 0)
        t = (std::min)(t, cfl_ * length * length / max_b);
      return t;
    };
    nominal_dt_ = bound(min_edge_ratio * h_);
    return max_k > 0 ? (std::min)(bound(l), 1 / max_k) : bound(l);
  }

  // The positions after a semi-implicit step: (I - dt B L) p' = p + dt (F - b H) n, where
  // (L p)_i = sum_j w_ij (p_j - p_i) / (2 A_i) is the mean curvature normal (cotangent weights w,
  // mixed areas A) and B the curvature weights.
  std::vector<Point_3> semi_implicit_positions(double dt)
  {
    const std::size_t n = verts_.size();
    auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm_);
    for(std::size_t i = 0; i < n; ++i)
      put(index, verts_[i], i);
    std::vector<Eigen::Triplet<double> > entries;
    entries.reserve(7 * n);
    std::vector<double> diagonal(n, 1.0);
    for(std::size_t i = 0; i < n; ++i) {
      if(!(area_[i] > 0) || signed_weight_[i] == 0)
        continue;
      const double scale = dt * signed_weight_[i] / (2 * area_[i]);
      for(auto h : CGAL::halfedges_around_target(halfedge(verts_[i], tm_), tm_)) {
        // the edge (source(h), v): cotangents of the angles opposite to it in its two faces
        double w = 0;
        for(auto g : {h, opposite(h, tm_)}) {
          if(is_border(g, tm_))
            continue;
          const auto& a = get(vpm_, source(g, tm_));
          const auto& b = get(vpm_, target(g, tm_));
          const auto& c = get(vpm_, target(next(g, tm_), tm_));
          w += 0.5 * internal::cotangent(Vector_3(a - c), Vector_3(b - c));
        }
        const std::size_t j = get(index, source(h, tm_));
        entries.emplace_back(int(i), int(j), -scale * w);
        diagonal[i] += scale * w;
      }
    }
    for(std::size_t i = 0; i < n; ++i)
      entries.emplace_back(int(i), int(i), diagonal[i]);
    const Eigen::Index size = static_cast<Eigen::Index>(n);
    Eigen::SparseMatrix<double> a(size, size);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::MatrixXd rhs(size, 3), guess(size, 3);
    for(std::size_t i = 0; i < n; ++i) {
      const Point_3& p = get(vpm_, verts_[i]);
      const double f = dt * (speed_value_[i] - signed_weight_[i] * mean_curvature_[i]);
      const Point_3 q = p + f * normal_[i];
      const Point_3 r = p + dt * speed_value_[i] * normal_[i]; // the explicit step, as a first guess
      for(int k = 0; k < 3; ++k) {
        rhs(int(i), k) = CGAL::to_double(q[k]);
        guess(int(i), k) = CGAL::to_double(r[k]);
      }
    }
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::DiagonalPreconditioner<double> > solver;
    solver.setTolerance(1e-10);
    solver.compute(a);
    Eigen::MatrixXd x(size, 3);
    for(int k = 0; k < 3; ++k)
      x.col(k) = solver.solveWithGuess(rhs.col(k), guess.col(k));
    if(solver.info() != Eigen::Success || !x.allFinite())
      throw std::runtime_error(std::string(where_) + ": the semi-implicit step did not converge (take a smaller time step)");
    std::vector<Point_3> out(n);
    for(std::size_t i = 0; i < n; ++i)
      out[i] = Point_3(x(int(i), 0), x(int(i), 1), x(int(i), 2));
    return out;
  }

  Step_report step_report(std::size_t first, const char* phase) const
  {
    Step_report r;
    r.iteration = steps_;
    r.maximum_iterations = first + max_iterations_;
    r.active = static_cast<std::size_t>(num_vertices(tm_));
    r.energy = front_change_;
    r.time = time_;
    r.phase = phase;
    return r;
  }

  TriangleMesh& tm_;
  // the mesh's relaxation, collisions and topology changes (the toolkit of the explicit surfaces)
  internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag> surface_;
  Vertex_point_map& vpm_;
  std::vector<vertex_descriptor>& verts_;
  std::vector<double>& drift_; // how far each vertex of verts_ moved since it was last relaxed
  SpeedFunction speed_;
  double h_ = 1, delta_ = 1.5, cfl_ = 0.25, fixed_dt_ = 0, tolerance_ = 1e-3, sharpness_ = 40;
  Distance fitting_distance_;
  double fitting_tolerance_ = 0.1;
  unsigned levels_ = 0;
  std::size_t refinement_levels_ = 0, refined_faces_ = 0;
  // the sharp edges recovered at the end of run() (kept by refine(); a step forgets them)
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > sharp_pairs_;
  std::size_t max_iterations_ = 10000;
  bool topology_ = true, semi_implicit_ = false, keep_connectivity_ = false;
  unsigned smoothing_ = 1;

  std::vector<double> moves_; // how far each vertex moves in this step
  std::vector<Vector_3> normal_;
  std::vector<double> speed_value_, curvature_weight_, signed_weight_, area_, mean_curvature_, stiffness_;
  double time_ = 0, last_dt_ = 0, nominal_dt_ = 0, front_change_ = 0, reference_speed_ = 0;
  std::size_t steps_ = 0, calm_ = 0, sharp_edges_ = 0;
  bool converged_ = false, vanished_ = false;
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Evolves the closed triangle mesh `tm` by the intelligent flow `ds/dt = F n` with the speed `speed`
  until it is stationary (see `Intelligent_flow_3`, whose named parameters it takes, plus `visitor`).

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag` (the default): the per-vertex work of `Intelligent_flow_3`; the
  result does not depend on it.

  \cgalNamedParamsBegin
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after every step}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class TriangleMesh, class SpeedFunction,
          class NamedParameters = parameters::Default_named_parameters>
Intelligent_flow_status evolve_surface(TriangleMesh& tm, const SpeedFunction& speed,
                                       const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Intelligent_flow_3<TriangleMesh, SpeedFunction, ConcurrencyTag> flow(tm, speed, np);
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  return flow.run(visitor);
}

/*!
  \ingroup PkgDeformableSurfaceModels

  Adds to `tm` a closed, outward-oriented triangulated sphere of center `c` and radius `r` whose edges
  are at most about `edge_length` long (an icosahedron refined by Loop subdivision, its vertices
  projected on the sphere): a seed for `Intelligent_flow_3`.

  \throws std::invalid_argument if `r` or `edge_length` is not positive, `c` is not finite, or the
  sphere would need more than 2^24 faces (`edge_length` below about `r / 490`); `tm` is unchanged.
*/
template <class TriangleMesh>
void add_seed_sphere(TriangleMesh& tm, const typename boost::property_traits<typename boost::property_map<
                                         TriangleMesh, CGAL::vertex_point_t>::type>::value_type& c,
                     double r, double edge_length)
{
  internal::check_positive(r, "add_seed_sphere", "r");
  internal::check_positive(edge_length, "add_seed_sphere", "edge_length");
  if(!internal::is_finite_point_3(c))
    internal::throw_invalid_argument("add_seed_sphere", "the center must be finite");
  // the icosahedron's edge is 1.05 r; each subdivision halves it and multiplies the 20 faces by 4
  double faces_needed = 20;
  for(double length = 1.05 * r; length > edge_length; length /= 2)
    if((faces_needed *= 4) > double(1 << 24))
      internal::throw_invalid_argument("add_seed_sphere", "parameter 'edge_length' is too small for the radius: the sphere would have more than 2^24 faces");
  TriangleMesh sphere;
  CGAL::make_icosahedron(sphere, c, r);
  double length = 1.05 * r;
  auto vpm = get(CGAL::vertex_point, sphere);
  while(length > edge_length) {
    CGAL::Subdivision_method_3::Loop_subdivision(sphere, CGAL::parameters::number_of_iterations(1));
    length /= 2;
    vpm = get(CGAL::vertex_point, sphere);
    for(auto v : vertices(sphere)) {
      const auto d = get(vpm, v) - c;
      const double l = internal::vector_length(d);
      if(l > 0)
        put(vpm, v, c + (r / l) * d);
    }
  }
  CGAL::copy_face_graph(sphere, tm);
}

/*!
  \ingroup PkgDeformableSurfaceModels

  Adds to `tm` the closed, outward-oriented triangulated surface of the box `box`, with edges at
  most 4/3 `edge_length`: a start shrinking onto the data for `Intelligent_flow_3`.

  \throws std::invalid_argument if the box is empty or not finite, `edge_length` is not positive, or
  the box's surface would need more than 2^24 faces of that size; `tm` is unchanged.
*/
template <class TriangleMesh>
void add_seed_box(TriangleMesh& tm, const CGAL::Bbox_3& box, double edge_length)
{
  using Point = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  internal::check_positive(edge_length, "add_seed_box", "edge_length");
  if(!(box.xmin() < box.xmax() && box.ymin() < box.ymax() && box.zmin() < box.zmax()) ||
     !std::isfinite(box.xmin() + box.xmax() + box.ymin() + box.ymax() + box.zmin() + box.zmax()))
    internal::throw_invalid_argument("add_seed_box", "the box must be finite and not flat");
  {
    // the faces of the surface once its edges are at most 4/3 edge_length (at least 0.6 edge_length):
    // about its area over that of an equilateral triangle of side 0.6 edge_length
    const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
    const double area = 2 * (dx * dy + dy * dz + dz * dx), l = 0.6 * edge_length;
    if(!(area / (0.43 * l * l) <= double(1 << 24)))
      internal::throw_invalid_argument("add_seed_box", "parameter 'edge_length' is too small for the box: its surface would have more than 2^24 faces");
  }
  TriangleMesh cube;
  // make_hexahedron's vertex order: the bottom face p0 p1 p2 p3 counterclockwise seen from below,
  // and the top face p4..p7 above p0, p3, p2, p1
  const Point p0(box.xmin(), box.ymin(), box.zmin()), p1(box.xmin(), box.ymax(), box.zmin()),
              p2(box.xmax(), box.ymax(), box.zmin()), p3(box.xmax(), box.ymin(), box.zmin()),
              p4(box.xmax(), box.ymin(), box.zmax()), p5(box.xmin(), box.ymin(), box.zmax()),
              p6(box.xmin(), box.ymax(), box.zmax()), p7(box.xmax(), box.ymax(), box.zmax());
  CGAL::make_hexahedron(p0, p1, p2, p3, p4, p5, p6, p7, cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  if(CGAL::to_double(CGAL::Polygon_mesh_processing::volume(cube)) < 0)
    CGAL::Polygon_mesh_processing::reverse_face_orientations(cube);
  relax_mesh_region(cube, faces(cube),
                    parameters::maximum_edge_length(4.0 / 3.0 * edge_length,
                    parameters::minimum_edge_length(0.6 * edge_length, CGAL::parameters::number_of_relaxation_steps(0u))));
  CGAL::copy_face_graph(cube, tm);
}

/*!
  \ingroup PkgDeformableSurfaceModels

  The speed of the surface extraction from an image: the weighted minimal surface flow with a region
  balloon, `F = g H - grad g . n + v clamp((I - iso) / width, -1, 1)`, with
  `g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)` (`Image_field_3::edge_stopping()`). The region
  term grows the surface where the image is above `iso` and shrinks it below, so the surface stops on
  the iso-surface; `g H` smooths it where the image is flat and `- grad g . n` pulls it into the
  image's edges. `sigma` is in world units, `v` in world units per unit time, `width` in intensity
  units, `lambda` in intensity units per world unit. `width = 0` takes an eighth of the image's
  intensity range and `lambda = 0` a tenth of the range per voxel (the smallest voxel side): the
  defaults of the `segment_image_surface` example.

  \throws std::invalid_argument if a parameter is not finite, `sigma` is not positive, or `width` or
  `lambda` is negative.
*/
template <class GeomTraits>
Sum_speed<Weighted_minimal_surface_speed<Image_field_3<GeomTraits> >, Region_speed<Image_field_3<GeomTraits> > >
make_image_surface_speed(const Image_field_3<GeomTraits>& image, double iso, double v, double sigma, double width = 0,
                         double lambda = 0)
{
  using Image = Image_field_3<GeomTraits>;
  internal::check_positive(sigma, "make_image_surface_speed", "sigma");
  internal::check_non_negative(width, "make_image_surface_speed", "width");
  internal::check_non_negative(lambda, "make_image_surface_speed", "lambda");
  if(!std::isfinite(iso))
    internal::throw_invalid_argument("make_image_surface_speed", "parameter 'iso' must be finite");
  if(width == 0 || lambda == 0) {
    const auto range = std::minmax_element(image.voxels().begin(), image.voxels().end());
    const double contrast = *range.second - *range.first;
    const double voxel = (std::min)({image.spacing()[0], image.spacing()[1], image.spacing()[2]});
    if(!(contrast > 0))
      internal::throw_invalid_argument("make_image_surface_speed", "the image is constant: give 'width' and 'lambda'");
    width = width == 0 ? contrast / 8 : width;
    lambda = lambda == 0 ? contrast / 10 / voxel : lambda;
  }
  return make_sum_speed(Weighted_minimal_surface_speed<Image>(0, image.edge_stopping(sigma, lambda)),
                        Region_speed<Image>(image, iso, std::numeric_limits<double>::infinity(), v, width));
}

/*!
  \ingroup PkgDeformableSurfaceModels

  Seeds placed automatically in an image: one ball in each connected component (6-connectivity) of
  the voxels whose value lies in `[low, high]`, centered at the component's voxel deepest inside it
  (the most steps from a voxel outside the range, the first in x-fastest order on ties), of radius
  half that depth (at least half a voxel). Components of fewer than `minimum_voxels` voxels are
  skipped. Deterministic; the balls come in the order of their components' first voxels.

  \throws std::invalid_argument if `low > high` or a bound is NaN.
*/
template <class GeomTraits>
std::vector<typename GeomTraits::Sphere_3> automatic_seed_spheres(const Image_field_3<GeomTraits>& image, double low,
                                                                  double high, std::size_t minimum_voxels = 8)
{
  if(!(low <= high))
    internal::throw_invalid_argument("automatic_seed_spheres", "parameters 'low' <= 'high' must not be NaN");
  const auto& d = image.dimensions();
  const std::size_t n = d[0] * d[1] * d[2];
  const std::vector<double>& values = image.voxels();
  std::vector<char> in(n);
  for(std::size_t l = 0; l < n; ++l)
    in[l] = values[l] >= low && values[l] <= high;
  std::vector<typename GeomTraits::Sphere_3> seeds;
  const double voxel = (std::min)({image.spacing()[0], image.spacing()[1], image.spacing()[2]});
  for(const auto& cell : internal::deepest_cells_of_components(d, in, minimum_voxels)) {
    const double r = (std::max)(0.5, 0.5 * double(cell.second - 1)) * voxel;
    const std::size_t l = cell.first, i = l % d[0], j = (l / d[0]) % d[1], k = l / (d[0] * d[1]);
    seeds.emplace_back(image.voxel_position(i, j, k), r * r);
  }
  return seeds;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
