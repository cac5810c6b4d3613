// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_NAMED_PARAMETERS_H
#define CGAL_DEFORMABLE_SURFACE_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

/// \file named_parameters.h
/// The package's own named parameters.

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define CGAL_DS_NAMED_PARAMETER_TAG(TAG, NAME) enum TAG { NAME };
CGAL_DS_NAMED_PARAMETER_TAG(number_of_neighbors_t, number_of_neighbors)
CGAL_DS_NAMED_PARAMETER_TAG(refinement_rule_t, refinement_rule)
CGAL_DS_NAMED_PARAMETER_TAG(refinement_mode_t, refinement_mode)
CGAL_DS_NAMED_PARAMETER_TAG(variance_threshold_t, variance_threshold)
CGAL_DS_NAMED_PARAMETER_TAG(global_fraction_t, global_fraction)
CGAL_DS_NAMED_PARAMETER_TAG(edge_split_visitor_t, edge_split_visitor)
CGAL_DS_NAMED_PARAMETER_TAG(maximum_edge_length_t, maximum_edge_length)
CGAL_DS_NAMED_PARAMETER_TAG(minimum_edge_length_t, minimum_edge_length)
CGAL_DS_NAMED_PARAMETER_TAG(velocity_t, velocity)
CGAL_DS_NAMED_PARAMETER_TAG(time_step_t, time_step)
CGAL_DS_NAMED_PARAMETER_TAG(target_edge_length_t, target_edge_length)
CGAL_DS_NAMED_PARAMETER_TAG(collision_distance_t, collision_distance)
CGAL_DS_NAMED_PARAMETER_TAG(visited_distance_t, visited_distance)
CGAL_DS_NAMED_PARAMETER_TAG(maximum_gap_size_t, maximum_gap_size)
CGAL_DS_NAMED_PARAMETER_TAG(number_of_seeds_t, number_of_seeds)
CGAL_DS_NAMED_PARAMETER_TAG(speed_function_t, speed_function)
CGAL_DS_NAMED_PARAMETER_TAG(number_of_refinement_levels_t, number_of_refinement_levels)
CGAL_DS_NAMED_PARAMETER_TAG(spatial_scheme_t, spatial_scheme)
CGAL_DS_NAMED_PARAMETER_TAG(narrow_band_width_t, narrow_band_width)
CGAL_DS_NAMED_PARAMETER_TAG(cfl_number_t, cfl_number)
CGAL_DS_NAMED_PARAMETER_TAG(convergence_tolerance_t, convergence_tolerance)
CGAL_DS_NAMED_PARAMETER_TAG(topology_changes_t, topology_changes)
CGAL_DS_NAMED_PARAMETER_TAG(domain_t, domain)
CGAL_DS_NAMED_PARAMETER_TAG(semi_implicit_t, semi_implicit)
CGAL_DS_NAMED_PARAMETER_TAG(maximum_length_after_collapse_t, maximum_length_after_collapse)
CGAL_DS_NAMED_PARAMETER_TAG(fitting_distance_t, fitting_distance)
CGAL_DS_NAMED_PARAMETER_TAG(fitting_tolerance_t, fitting_tolerance)
CGAL_DS_NAMED_PARAMETER_TAG(deformation_weight_t, deformation_weight)
CGAL_DS_NAMED_PARAMETER_TAG(boundary_weight_t, boundary_weight)
CGAL_DS_NAMED_PARAMETER_TAG(curvature_weight_t, curvature_weight)
CGAL_DS_NAMED_PARAMETER_TAG(angular_weight_t, angular_weight)
CGAL_DS_NAMED_PARAMETER_TAG(number_of_subdivision_levels_t, number_of_subdivision_levels)
CGAL_DS_NAMED_PARAMETER_TAG(descent_step_t, descent_step)
CGAL_DS_NAMED_PARAMETER_TAG(transition_width_t, transition_width)
CGAL_DS_NAMED_PARAMETER_TAG(tension_weight_t, tension_weight)
CGAL_DS_NAMED_PARAMETER_TAG(rigidity_weight_t, rigidity_weight)
CGAL_DS_NAMED_PARAMETER_TAG(viscosity_t, viscosity)
CGAL_DS_NAMED_PARAMETER_TAG(mass_t, mass)
CGAL_DS_NAMED_PARAMETER_TAG(balloon_weight_t, balloon_weight)
CGAL_DS_NAMED_PARAMETER_TAG(maximum_move_t, maximum_move)
CGAL_DS_NAMED_PARAMETER_TAG(point_spacing_t, point_spacing)
CGAL_DS_NAMED_PARAMETER_TAG(contour_ends_t, contour_ends)
CGAL_DS_NAMED_PARAMETER_TAG(oscillation_damping_t, oscillation_damping)
CGAL_DS_NAMED_PARAMETER_TAG(grid_spacing_t, grid_spacing)
CGAL_DS_NAMED_PARAMETER_TAG(reparameterization_period_t, reparameterization_period)
CGAL_DS_NAMED_PARAMETER_TAG(laplacian_weights_t, laplacian_weights)
CGAL_DS_NAMED_PARAMETER_TAG(time_integration_t, time_integration)
CGAL_DS_NAMED_PARAMETER_TAG(line_weight_t, line_weight)
CGAL_DS_NAMED_PARAMETER_TAG(edge_weight_t, edge_weight)
CGAL_DS_NAMED_PARAMETER_TAG(termination_weight_t, termination_weight)
CGAL_DS_NAMED_PARAMETER_TAG(smoothing_sigma_t, smoothing_sigma)
CGAL_DS_NAMED_PARAMETER_TAG(edge_functional_t, edge_functional)
CGAL_DS_NAMED_PARAMETER_TAG(distance_metric_t, distance_metric)
CGAL_DS_NAMED_PARAMETER_TAG(boundary_constraint_t, boundary_constraint)
CGAL_DS_NAMED_PARAMETER_TAG(sweeping_function_t, sweeping_function)
CGAL_DS_NAMED_PARAMETER_TAG(index_factor_t, index_factor)
CGAL_DS_NAMED_PARAMETER_TAG(moving_frame_t, moving_frame)
CGAL_DS_NAMED_PARAMETER_TAG(vertex_region_map_t, vertex_region_map)
CGAL_DS_NAMED_PARAMETER_TAG(region_of_interest_distance_t, region_of_interest_distance)
CGAL_DS_NAMED_PARAMETER_TAG(constraint_weight_t, constraint_weight)
CGAL_DS_NAMED_PARAMETER_TAG(link_weight_t, link_weight)
CGAL_DS_NAMED_PARAMETER_TAG(number_of_particles_t, number_of_particles)
CGAL_DS_NAMED_PARAMETER_TAG(particle_output_t, particle_output)
CGAL_DS_NAMED_PARAMETER_TAG(keep_connectivity_t, keep_connectivity)
CGAL_DS_NAMED_PARAMETER_TAG(motion_prediction_t, motion_prediction)
CGAL_DS_NAMED_PARAMETER_TAG(colour_sigma_t, colour_sigma)
CGAL_DS_NAMED_PARAMETER_TAG(number_of_resolution_levels_t, number_of_resolution_levels)
CGAL_DS_NAMED_PARAMETER_TAG(evolution_time_t, evolution_time)
CGAL_DS_NAMED_PARAMETER_TAG(thickness_t, thickness)
CGAL_DS_NAMED_PARAMETER_TAG(undo_depth_t, undo_depth)
#undef CGAL_DS_NAMED_PARAMETER_TAG
} // namespace internal_np
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceRef

  Named parameters of the package, mixing with CGAL's own.

  CGAL 5.5 cannot add member functions to `CGAL::Named_function_parameters`, so every
  parameter of this namespace has two overloads: one that starts a pack,
  `DS::parameters::number_of_neighbors(8)`, and one that appends to an existing pack,
  `DS::parameters::number_of_neighbors(8, CGAL::parameters::point_map(pm))`. The result is a
  `CGAL::Named_function_parameters`, so CGAL's parameters can be chained after it:
  `DS::parameters::number_of_neighbors(8).point_map(pm)`.

  The functions of CGAL's `parameters` namespace that read packs (`get_parameter`,
  `choose_parameter`, `default_values`) are re-exported here.

  | parameter | meaning | used by |
  |-----------|---------|---------|
  | `number_of_neighbors(k)` | the number `k` of nearest data points of a local estimate (tangent plane, distances) | `Point_set_field_3` |
  | `refinement_rule(r)` | where the new vertices of a refinement go (`Refinement_rule`) | `refine_faces()`, `refine_by_fitting_error()` |
  | `refinement_mode(m)` | global, adaptive or automatic refinement levels (`Refinement_mode`) | `refine_by_fitting_error()` |
  | `variance_threshold(t)` | the fitting-error variance above which a face is refined | `refine_by_fitting_error()` |
  | `global_fraction(f)` | in automatic mode, the fraction of faces above the threshold from which a level is global | `refine_by_fitting_error()` |
  | `maximum_edge_length(l)`, `minimum_edge_length(l)` | edges longer are split, shorter collapsed | `relax_mesh_region()` |
  | `maximum_length_after_collapse(l)` | the longest edge that a collapse may make (the longer than `maximum_edge_length` are split after the collapses) | `relax_mesh_region()` |
  | `edge_split_visitor(v)` | called as `v(new_vertex, a, b)` for every edge `(a, b)` split, to interpolate vertex properties | the refinements of `subdivision.h` and `adaptive_refinement.h`, `relax_mesh_region()` |
  | `velocity(v)`, `time_step(dt)`, `speed_function(F)` | the speed of a growing front and its explicit time step | `Tangential_flow_reconstruction_3`, `Intelligent_flow_3` (`time_step`) |
  | `target_edge_length(l)`, `collision_distance(d)`, `visited_distance(d)` | the resolution of a reconstruction, how close fronts meet, how close a point is flowed over | `Tangential_flow_reconstruction_3`, `Intelligent_flow_3` (the first two) |
  | `maximum_gap_size(d)` | gaps of the sampling up to this wide are bridged; wider ones are holes and borders of an open surface | `Tangential_flow_reconstruction_3`, `Oriented_particle_system_3::triangulate()` (holes of that perimeter at most are filled) |
  | `number_of_seeds(n)`, `number_of_refinement_levels(n)` | seeds growing at once; levels of detail after the initial shape | `Tangential_flow_reconstruction_3`, `Intelligent_flow_3` (the second) |
  | `spatial_scheme(s)`, `narrow_band_width(w)` | the upwind scheme of a level set and the half width of its narrow band, in cells | `Level_set_2`, `Level_set_3` |
  | `cfl_number(c)`, `convergence_tolerance(t)` | the fraction of the stable time step taken; the front change (RMS, in cells per step) under which a level set is stationary | `Level_set_2`, `Level_set_3`, `Intelligent_flow_3` |
  | `topology_changes(b)`, `domain(box)` | whether colliding fronts merge and thin parts split; the box that a front cannot leave | `Intelligent_flow_3` |
  | `semi_implicit(b)` | whether the curvature term is integrated implicitly (backward Euler), which lifts its time-step bound | `Intelligent_flow_3` |
  | `fitting_distance(d)`, `fitting_tolerance(t)` | the signed distance to the data that the final refinement fits; the RMS distance of a face above which it is refined | `Intelligent_flow_3` |
  | `deformation_weight(a0)`, `boundary_weight(a1)`, `curvature_weight(a2)`, `angular_weight(a3)`, `transition_width(w)` | the weights of the four terms of the balloon's cost; the distance over which its inflation turns to deflation at the data | `make_image_balloon_cost()`, `make_point_set_balloon_cost()` |
  | `descent_step(s)`, `number_of_subdivision_levels(n)` | the gradient-descent step of the balloon, in target edge lengths; its levels of global subdivision | `Intelligent_balloon_3` |
  | `tension_weight(alpha)`, `rigidity_weight(beta)`, `viscosity(gamma)`, `mass(mu)` | the membrane and thin-plate weights of a snake's internal energy, its damping (the inverse step of its gradient descent) and its mass density | `Active_contour_2`, `Topology_adaptive_snake_2` |
  | `balloon_weight(k)`, `maximum_move(m)`, `oscillation_damping(b)`, `point_spacing(h)`, `contour_ends(e)` | a snake's pressure force along its normal, the longest move of a point per step, whether a point's longest move shrinks when it oscillates, the spacing its resampling keeps, closed or open with free or fixed ends (`Contour_ends`) | `Active_contour_2`, `Topology_adaptive_snake_2` (the first three) |
  | `line_weight(w)`, `edge_weight(w)`, `termination_weight(w)`, `smoothing_sigma(s)`, `edge_functional(f)` | the weights of the line, edge and termination functionals of a snake's image energy, the Gaussian smoothing of the image before them, and the form of the edge functional | `snake_image_potential()` |
  | `grid_spacing(h)`, `reparameterization_period(n)` | the cell size of a T-snake's simplicial grid; the steps between two reparameterizations on it | `Topology_adaptive_snake_2` |
  | `laplacian_weights(w)`, `time_integration(s)` | the Laplacian of a mesh's membrane and thin-plate stiffness (`Laplacian_weights`); the implicit scheme of its dynamics (`Time_integration`) | `Lagrangian_dynamics_3`, `Dynamic_subdivision_surface_3` (with `mass`, `viscosity`, `tension_weight`, `rigidity_weight`, `time_step`) |
  | `distance_metric(m)`, `vertex_region_map(r)` | topological (shortest edge path) or Euclidean distances (`Distance_metric`); the vertices that a distance may go through | `Rubber_sweeper_deformation_3` (the first), `topological_distances()` (the second) |
  | `index_factor(alpha)`, `sweeping_function(f)`, `moving_frame(f)` | how concentrated a sweep is around its handle, the form of the sweeping parameter (`Sweeping_function`), the frame that the trajectory carries (`Moving_frame`) | `deform_by_rubber_sweeper()` |
  | `boundary_constraint(b)`, `region_of_interest_distance(d)` | whether the border of an open surface stays; the distance from the handle beyond which nothing moves | `Rubber_sweeper_deformation_3`, `deform_by_rubber_sweeper()` |
  | `constraint_weight(w)`, `link_weight(w)` | the weights of the fixed and handle positions and rotations, and of the links between parts | `Assembly_deformation_3` |
  | `number_of_particles(n)`, `particle_output(out)` | about how many particles cover the data (it sets their spacing); where the fitted particles go | `fit_oriented_particles()` |
  | `keep_connectivity(b)` | whether the relaxation only smooths tangentially (no split, collapse or flip), so that the vertices keep their identity while the topology does not change | `Intelligent_flow_3`, `Surface_tracker_3` |
  | `motion_prediction(b)` | whether each frame starts from the previous surface moved by the motion of the frames before | `Surface_tracker_3` |
  | `colour_sigma(s)`, `number_of_resolution_levels(n)` | the colour deviation at which two views stop agreeing; the levels of a coarse-to-fine reconstruction | `Multi_view_reconstruction_3` |
  | `evolution_time(t)` | how long a flow runs (its time, not its steps) | `deform_by_scalar_field()` |
  | `thickness(t)` | how thick an inflated sketch is, relative to its width | `inflate_sketch()` |
  | `undo_depth(n)` | how many edits of an interactive session can be undone (a copy of the mesh is kept for each) | `Shape_design_3` |
*/
namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;
/// \cond SKIP_IN_MANUAL
using Default_named_parameters = CGAL::parameters::Default_named_parameters;

#define CGAL_DS_NAMED_PARAMETER(TAG, NAME)                                                        \
  template <typename T>                                                                           \
  CGAL::Named_function_parameters<T, internal_np::TAG> NAME(const T& t)                           \
  {                                                                                               \
    return CGAL::Named_function_parameters<T, internal_np::TAG>(t);                               \
  }                                                                                               \
  template <typename T, typename T2, typename Tag2, typename Base2>                               \
  CGAL::Named_function_parameters<T, internal_np::TAG,                                            \
                                  CGAL::Named_function_parameters<T2, Tag2, Base2> >              \
  NAME(const T& t, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base)                  \
  {                                                                                               \
    return CGAL::Named_function_parameters<T, internal_np::TAG,                                   \
                                           CGAL::Named_function_parameters<T2, Tag2, Base2> >(    \
      t, base);                                                                                   \
  }
/// \endcond

/// \cond SKIP_IN_MANUAL
CGAL_DS_NAMED_PARAMETER(number_of_neighbors_t, number_of_neighbors)
CGAL_DS_NAMED_PARAMETER(refinement_rule_t, refinement_rule)
CGAL_DS_NAMED_PARAMETER(refinement_mode_t, refinement_mode)
CGAL_DS_NAMED_PARAMETER(variance_threshold_t, variance_threshold)
CGAL_DS_NAMED_PARAMETER(global_fraction_t, global_fraction)
CGAL_DS_NAMED_PARAMETER(edge_split_visitor_t, edge_split_visitor)
CGAL_DS_NAMED_PARAMETER(maximum_edge_length_t, maximum_edge_length)
CGAL_DS_NAMED_PARAMETER(minimum_edge_length_t, minimum_edge_length)
CGAL_DS_NAMED_PARAMETER(velocity_t, velocity)
CGAL_DS_NAMED_PARAMETER(time_step_t, time_step)
CGAL_DS_NAMED_PARAMETER(target_edge_length_t, target_edge_length)
CGAL_DS_NAMED_PARAMETER(collision_distance_t, collision_distance)
CGAL_DS_NAMED_PARAMETER(visited_distance_t, visited_distance)
CGAL_DS_NAMED_PARAMETER(maximum_gap_size_t, maximum_gap_size)
CGAL_DS_NAMED_PARAMETER(number_of_seeds_t, number_of_seeds)
CGAL_DS_NAMED_PARAMETER(speed_function_t, speed_function)
CGAL_DS_NAMED_PARAMETER(number_of_refinement_levels_t, number_of_refinement_levels)
CGAL_DS_NAMED_PARAMETER(spatial_scheme_t, spatial_scheme)
CGAL_DS_NAMED_PARAMETER(narrow_band_width_t, narrow_band_width)
CGAL_DS_NAMED_PARAMETER(cfl_number_t, cfl_number)
CGAL_DS_NAMED_PARAMETER(convergence_tolerance_t, convergence_tolerance)
CGAL_DS_NAMED_PARAMETER(topology_changes_t, topology_changes)
CGAL_DS_NAMED_PARAMETER(domain_t, domain)
CGAL_DS_NAMED_PARAMETER(semi_implicit_t, semi_implicit)
CGAL_DS_NAMED_PARAMETER(maximum_length_after_collapse_t, maximum_length_after_collapse)
CGAL_DS_NAMED_PARAMETER(fitting_distance_t, fitting_distance)
CGAL_DS_NAMED_PARAMETER(fitting_tolerance_t, fitting_tolerance)
CGAL_DS_NAMED_PARAMETER(deformation_weight_t, deformation_weight)
CGAL_DS_NAMED_PARAMETER(boundary_weight_t, boundary_weight)
CGAL_DS_NAMED_PARAMETER(curvature_weight_t, curvature_weight)
CGAL_DS_NAMED_PARAMETER(angular_weight_t, angular_weight)
CGAL_DS_NAMED_PARAMETER(number_of_subdivision_levels_t, number_of_subdivision_levels)
CGAL_DS_NAMED_PARAMETER(descent_step_t, descent_step)
CGAL_DS_NAMED_PARAMETER(transition_width_t, transition_width)
CGAL_DS_NAMED_PARAMETER(tension_weight_t, tension_weight)
CGAL_DS_NAMED_PARAMETER(rigidity_weight_t, rigidity_weight)
CGAL_DS_NAMED_PARAMETER(viscosity_t, viscosity)
CGAL_DS_NAMED_PARAMETER(mass_t, mass)
CGAL_DS_NAMED_PARAMETER(balloon_weight_t, balloon_weight)
CGAL_DS_NAMED_PARAMETER(maximum_move_t, maximum_move)
CGAL_DS_NAMED_PARAMETER(point_spacing_t, point_spacing)
CGAL_DS_NAMED_PARAMETER(contour_ends_t, contour_ends)
CGAL_DS_NAMED_PARAMETER(oscillation_damping_t, oscillation_damping)
CGAL_DS_NAMED_PARAMETER(grid_spacing_t, grid_spacing)
CGAL_DS_NAMED_PARAMETER(reparameterization_period_t, reparameterization_period)
CGAL_DS_NAMED_PARAMETER(laplacian_weights_t, laplacian_weights)
CGAL_DS_NAMED_PARAMETER(time_integration_t, time_integration)
CGAL_DS_NAMED_PARAMETER(line_weight_t, line_weight)
CGAL_DS_NAMED_PARAMETER(edge_weight_t, edge_weight)
CGAL_DS_NAMED_PARAMETER(termination_weight_t, termination_weight)
CGAL_DS_NAMED_PARAMETER(smoothing_sigma_t, smoothing_sigma)
CGAL_DS_NAMED_PARAMETER(edge_functional_t, edge_functional)
CGAL_DS_NAMED_PARAMETER(distance_metric_t, distance_metric)
CGAL_DS_NAMED_PARAMETER(boundary_constraint_t, boundary_constraint)
CGAL_DS_NAMED_PARAMETER(sweeping_function_t, sweeping_function)
CGAL_DS_NAMED_PARAMETER(index_factor_t, index_factor)
CGAL_DS_NAMED_PARAMETER(moving_frame_t, moving_frame)
CGAL_DS_NAMED_PARAMETER(vertex_region_map_t, vertex_region_map)
CGAL_DS_NAMED_PARAMETER(region_of_interest_distance_t, region_of_interest_distance)
CGAL_DS_NAMED_PARAMETER(constraint_weight_t, constraint_weight)
CGAL_DS_NAMED_PARAMETER(link_weight_t, link_weight)
CGAL_DS_NAMED_PARAMETER(number_of_particles_t, number_of_particles)
CGAL_DS_NAMED_PARAMETER(particle_output_t, particle_output)
CGAL_DS_NAMED_PARAMETER(keep_connectivity_t, keep_connectivity)
CGAL_DS_NAMED_PARAMETER(motion_prediction_t, motion_prediction)
CGAL_DS_NAMED_PARAMETER(colour_sigma_t, colour_sigma)
CGAL_DS_NAMED_PARAMETER(number_of_resolution_levels_t, number_of_resolution_levels)
CGAL_DS_NAMED_PARAMETER(evolution_time_t, evolution_time)
CGAL_DS_NAMED_PARAMETER(thickness_t, thickness)
CGAL_DS_NAMED_PARAMETER(undo_depth_t, undo_depth)
/// \endcond

} // namespace parameters
} // namespace Deformable_surface
} // namespace CGAL

#endif
