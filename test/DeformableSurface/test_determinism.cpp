// Copyright (c) 2026 DeformableSurface contributors.
// Determinism and cancellation of every long-running model, one table entry per model (a new model
// is one entry of `models()`): two runs on the same input give byte-identical results (the mesh
// written as OFF at precision 17, the contours, level-set values and parameters printed at
// precision 17), the sequential and parallel runs of a model with a concurrency tag are
// byte-identical, and a visitor that returns false at its first (or third) call ends the run
// there: the model did exactly as many steps as it made visitor calls, says it was cancelled, and
// leaves a valid result. The last test cases document what the table cannot check.
#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/deformable_superquadric.h>
#include <DeformableSurface/dynamic_nurbs.h>
#include <DeformableSurface/dynamic_subdivision_surface.h>
#include <DeformableSurface/intelligent_balloon.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/multi_view_reconstruction.h>
#include <DeformableSurface/oriented_particles.h>
#include <DeformableSurface/probabilistic_fitting.h>
#include <DeformableSurface/rubber_sweeper.h>
#include <DeformableSurface/scalar_field_deformation.h>
#include <DeformableSurface/shape_tracking.h>
#include <DeformableSurface/sketch_inflation.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/subdivision.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>
#include <DeformableSurface/topology_adaptive_snake_2.h>

#include "test_helpers.h"
#include "test_images_2.h"
#include "test_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;
using VD = Mesh::Vertex_index;
using Image_3 = DS::Image_field_3<K>;
using Image_2 = DS::Image_field_2<K>;

namespace {

enum class Concurrency { SEQUENTIAL, PARALLEL };

// counts its calls and returns false at call `stop_at` (never when 0)
struct Counting_visitor
{
  std::size_t stop_at = 0, calls = 0;
  bool operator()(const DS::Step_report&)
  {
    ++calls;
    return stop_at == 0 || calls < stop_at;
  }
};

// what one run gave
struct Outcome
{
  std::string result;    // the serialized result
  std::size_t steps = 0; // the steps done, as the model reports them
  int cancelled = -1;    // the model's cancelled flag (-1: the model has none)
  std::string problem;   // why the result is not valid (empty: valid)
};

// one model of the table
struct Model_entry
{
  std::string name;
  bool has_concurrency_tag;
  bool has_visitor;
  std::function<Outcome(Concurrency, Counting_visitor&)> run;
};

// ------------------------------------------------------------------ serialization and validity

// prints numbers at precision 17
struct Printer
{
  std::ostringstream os;
  Printer() { os.precision(17); }
  template <class T>
  Printer& operator<<(const T& x)
  {
    os << x;
    return *this;
  }
  Printer& point(const P2& p) { return *this << p.x() << ' ' << p.y() << '\n'; }
  Printer& point(const P3& p) { return *this << p.x() << ' ' << p.y() << ' ' << p.z() << '\n'; }
  Printer& vector(const V3& v) { return *this << v.x() << ' ' << v.y() << ' ' << v.z() << '\n'; }
  template <class Range>
  Printer& values(const Range& r)
  {
    for(const auto& x : r)
      os << x << ' ';
    os << '\n';
    return *this;
  }
  Printer& eigen(const Eigen::VectorXd& x)
  {
    for(Eigen::Index i = 0; i < x.size(); ++i)
      os << x(i) << ' ';
    os << '\n';
    return *this;
  }
  Printer& mesh(const Mesh& m)
  {
    CGAL::IO::write_OFF(os, m, CGAL::parameters::stream_precision(17));
    return *this;
  }
  std::string str() const { return os.str(); }
};

bool finite(const P2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }
bool finite(const P3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

// why `m` is not a valid result (empty when it is): valid, not empty, finite, closed if `closed`
std::string mesh_problem(const Mesh& m, bool closed)
{
  if(!CGAL::is_valid_polygon_mesh(m))
    return "the mesh is not valid";
  if(m.number_of_faces() == 0)
    return "the mesh is empty";
  for(VD v : m.vertices())
    if(!finite(m.point(v)))
      return "a vertex is not finite";
  if(closed && !CGAL::is_closed(m))
    return "the mesh is not closed";
  return std::string();
}

std::string contour_problem(const std::vector<std::vector<P2> >& contours)
{
  if(contours.empty())
    return "no contour";
  for(const auto& c : contours) {
    if(c.size() < 3)
      return "a contour has fewer than 3 points";
    for(const P2& p : c)
      if(!finite(p))
        return "a contour point is not finite";
  }
  return std::string();
}

std::string values_problem(const std::vector<double>& v)
{
  for(double x : v)
    if(!std::isfinite(x))
      return "a value is not finite";
  return v.empty() ? "no value" : std::string();
}

std::string vector_problem(const Eigen::VectorXd& v)
{
  return v.size() > 0 && v.allFinite() ? std::string() : "a parameter is not finite";
}

// ------------------------------------------------------------------ the inputs (small, built once)

const Image_3& ball_image()
{
  static const Image_3 image = ds_test::shape_image<K>(ds_test::ball_sdf(10.2, 10.1, 9.9, 7), 21);
  return image;
}

const Image_2& two_discs_image()
{
  static const Image_2 image = ds_test::discs_image_2<K>(64, {{P2(23, 32), 11}, {P2(41, 32), 11}});
  return image;
}

const std::vector<P3>& sphere_points()
{
  static const std::vector<P3> points = ds_test::fibonacci_sphere<K>(1500, 1.0, P3(0.1, -0.2, 0.3));
  return points;
}

// points on the surface of the box [-1, 1] x [-0.7, 0.7] x [-0.5, 0.5], from a seeded generator
const std::vector<P3>& box_points()
{
  static const std::vector<P3> points = [] {
    std::mt19937 g(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const double h[3] = {1, 0.7, 0.5};
    std::vector<P3> pts;
    for(int f = 0; f < 6; ++f)
      for(int i = 0; i < 60; ++i) {
        double x[3] = {u(g) * h[0], u(g) * h[1], u(g) * h[2]};
        x[f / 2] = (f % 2 ? 1 : -1) * h[f / 2];
        pts.emplace_back(x[0], x[1], x[2]);
      }
    return pts;
  }();
  return points;
}

// the unit square sheet of n x n vertices with its border fixed
std::pair<Mesh, Mesh::Property_map<VD, bool> > fixed_border_sheet(int n)
{
  Mesh m = ds_test::unit_square_sheet<Mesh>(n);
  auto fixed = m.add_property_map<VD, bool>("v:fixed", false).first;
  for(VD v : m.vertices()) {
    const P3& p = m.point(v);
    fixed[v] = p.x() == 0 || p.y() == 0 || p.x() == 1 || p.y() == 1;
  }
  return {std::move(m), fixed};
}

// a clamped bicubic patch over the unit square, 5 x 5 control points at the Greville abscissae
DS::Tensor_product_surface_3<K> flat_patch()
{
  const DS::B_spline_basis b = DS::B_spline_basis::uniform(3, 5, DS::Knot_vector_type::CLAMPED);
  const std::vector<double> g = b.greville_abscissae();
  std::vector<P3> control;
  for(std::size_t j = 0; j < 5; ++j)
    for(std::size_t i = 0; i < 5; ++i)
      control.emplace_back(g[i], g[j], 0);
  return DS::Tensor_product_surface_3<K>(b, b, control);
}

// points on a bump over the unit square
const std::vector<P3>& bump_points()
{
  static const std::vector<P3> points = [] {
    std::vector<P3> pts;
    for(int j = 0; j < 12; ++j)
      for(int i = 0; i < 12; ++i) {
        const double x = (i + 0.5) / 12, y = (j + 0.5) / 12;
        pts.emplace_back(x, y, 0.3 * std::sin(CGAL_PI * x) * std::sin(CGAL_PI * y) + 0.05 * x);
      }
    return pts;
  }();
  return points;
}

// ------------------------------------------------------------------ the models

template <class Tag>
Outcome run_tangential_flow(Counting_visitor& v)
{
  Mesh m;
  const DS::Tangential_flow_status s = DS::reconstruct_by_tangential_flow<Tag>(
    sphere_points(), m, DSP::number_of_seeds(std::size_t(2), CGAL::parameters::number_of_iterations(std::size_t(60)).visitor(std::ref(v))));
  Printer p;
  p << s.iterations << ' ' << s.components << ' ' << s.boundary_loops << ' ' << s.stitches << ' ' << s.time << '\n';
  p.mesh(m);
  return {p.str(), s.iterations, s.cancelled, mesh_problem(m, false)};
}

// two seeds in a ball image that merge on the way
void two_seeds_in_ball(Mesh& m)
{
  DS::add_seed_sphere(m, P3(7.6, 10.1, 9.9), 1.5, 1);
  DS::add_seed_sphere(m, P3(12.8, 10.1, 9.9), 1.5, 1);
}

auto ball_speed() { return DS::make_image_surface_speed(ball_image(), 0.5, 1, 1, 0.25, 0.05); }

Outcome flow_outcome(const Mesh& m, const DS::Intelligent_flow_status& s)
{
  Printer p;
  p << s.steps << ' ' << s.merges << ' ' << s.splits << ' ' << s.time << ' ' << s.front_change << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, true)};
}

template <class Tag>
Outcome run_intelligent_flow(Counting_visitor& v)
{
  Mesh m;
  two_seeds_in_ball(m);
  DS::Intelligent_flow_3<Mesh, decltype(ball_speed()), Tag> flow(
    m, ball_speed(), DSP::target_edge_length(1.0, DSP::domain(ball_image().bbox(), CGAL::parameters::number_of_iterations(30u))));
  return flow_outcome(m, flow.run(std::ref(v)));
}

template <class Tag>
Outcome run_evolve_surface(Counting_visitor& v)
{
  Mesh m;
  two_seeds_in_ball(m);
  const DS::Intelligent_flow_status s = DS::evolve_surface<Tag>(
    m, ball_speed(),
    DSP::target_edge_length(1.0, DSP::domain(ball_image().bbox(), CGAL::parameters::number_of_iterations(30u).visitor(std::ref(v)))));
  return flow_outcome(m, s);
}

template <class Tag>
Outcome run_intelligent_balloon(Counting_visitor& v)
{
  Mesh m;
  two_seeds_in_ball(m);
  const auto cost = DS::make_image_balloon_cost(ball_image(), 0.5);
  DS::Intelligent_balloon_3<Mesh, decltype(cost), Tag> balloon(
    m, cost,
    DSP::target_edge_length(1.0, DSP::domain(ball_image().bbox(), DSP::number_of_subdivision_levels(1u, CGAL::parameters::number_of_iterations(12u)))));
  const DS::Intelligent_balloon_status s = balloon.run(std::ref(v));
  Printer p;
  p << s.steps << ' ' << s.merges << ' ' << s.stressed_edges << ' ' << s.subdivision_levels << ' ' << s.mean_cost << ' '
    << s.front_change << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, true)};
}

template <class Tag>
Outcome run_level_set_2(Counting_visitor& v)
{
  using Speed = DS::Weighted_minimal_surface_speed<Image_2>;
  const Image_2& image = two_discs_image();
  DS::Level_set_2<K, Speed, std::reference_wrapper<Counting_visitor>, Tag> ls(
    image, Speed(1.0, image.edge_stopping(1.0, 0.05)), CGAL::parameters::number_of_iterations(30).visitor(std::ref(v)));
  ls.initialize_from_circles(std::vector<K::Circle_2>{K::Circle_2(P2(23, 32), 7 * 7), K::Circle_2(P2(41, 32), 7 * 7)});
  const DS::Level_set_status s = ls.run();
  std::vector<std::vector<P2> > contours;
  ls.extract_contours(contours);
  Printer p;
  p << s.iterations << ' ' << s.reinitializations << ' ' << s.time << ' ' << s.front_change << '\n';
  p.values(ls.values());
  for(const auto& c : contours)
    for(const P2& q : c)
      p.point(q);
  std::string problem = values_problem(ls.values());
  if(problem.empty())
    problem = contour_problem(contours);
  return {p.str(), s.iterations, s.cancelled, problem};
}

template <class Tag>
Outcome run_level_set_3(Counting_visitor& v)
{
  using Speed = DS::Weighted_minimal_surface_speed<Image_3>;
  const Image_3& image = ball_image();
  DS::Level_set_3<K, Speed, std::reference_wrapper<Counting_visitor>, Tag> ls(
    image, Speed(1.0, image.edge_stopping(1.0, 0.05)), CGAL::parameters::number_of_iterations(15).visitor(std::ref(v)));
  ls.initialize_from_spheres(std::vector<K::Sphere_3>{K::Sphere_3(P3(10.2, 10.1, 9.9), 3 * 3)});
  const DS::Level_set_status s = ls.run();
  Mesh m;
  ls.extract_surface(m);
  Printer p;
  p << s.iterations << ' ' << s.reinitializations << ' ' << s.time << ' ' << s.front_change << '\n';
  p.values(ls.values());
  p.mesh(m);
  std::string problem = values_problem(ls.values());
  if(problem.empty())
    problem = mesh_problem(m, true);
  return {p.str(), s.iterations, s.cancelled, problem};
}

template <class Tag>
Outcome run_oriented_particles(Counting_visitor& v)
{
  Mesh m;
  std::vector<std::pair<P3, V3> > particles;
  const DS::Oriented_particle_fit fit = DS::fit_oriented_particles<Tag>(
    sphere_points(), m,
    DSP::number_of_particles(std::size_t(150), DSP::particle_output(std::back_inserter(particles)))
      .number_of_iterations(std::size_t(30))
      .visitor(std::ref(v)));
  Printer p;
  p << fit.particles << ' ' << fit.run.steps << ' ' << fit.run.added << ' ' << fit.run.removed << ' '
    << fit.run.potential_energy << '\n';
  for(const auto& q : particles)
    p.point(q.first).vector(q.second);
  p.mesh(m);
  std::string problem = mesh_problem(m, false);
  for(const auto& q : particles)
    if(!finite(q.first))
      problem = "a particle is not finite";
  return {p.str(), fit.run.steps, fit.run.cancelled, problem};
}

template <class Tag>
Outcome run_particle_system(Counting_visitor& v)
{
  static const DS::Point_set_field_3<K, Tag> field(sphere_points(), DSP::number_of_neighbors(std::size_t(10)));
  DS::Oriented_particle_parameters prm;
  prm.potential = DS::Lennard_jones_potential::from_minimum(0.2, 1);
  prm.growth = true;
  prm.shrinking = true;
  prm.growth_period = 5;
  DS::Oriented_particle_system_3<K, Tag> system(prm);
  system.add_particle(P3(1.1, -0.2, 0.3), V3(1, 0.1, 0));
  system.set_data(field);
  const DS::Oriented_particle_run run = system.run(30, std::ref(v));
  Printer p;
  p << system.number_of_particles() << ' ' << run.steps << ' ' << run.added << ' ' << run.removed << ' ' << run.potential_energy << '\n';
  std::string problem = system.number_of_particles() > 0 ? std::string() : "no particle";
  for(std::size_t i = 0; i < system.number_of_particles(); ++i) {
    p.point(system.position(i)).vector(system.normal(i));
    if(!finite(system.position(i)))
      problem = "a particle is not finite";
  }
  return {p.str(), run.steps, run.cancelled, problem};
}

const Image_2& snake_potential()
{
  static const Image_2 potential = DS::snake_image_potential(
    ds_test::discs_image_2<K>(64, {{P2(32.3, 31.8), 14}}), DSP::edge_weight(20., DSP::smoothing_sigma(2.)));
  return potential;
}

auto snake_parameters()
{
  return DSP::convergence_tolerance(0., DSP::maximum_move(1., DSP::viscosity(0.001, DSP::rigidity_weight(1., DSP::tension_weight(0.015)))))
    .number_of_iterations(40u);
}

Outcome contour_outcome(const std::vector<P2>& points, const DS::Active_contour_status& s)
{
  Printer p;
  p << s.steps << ' ' << s.points << ' ' << s.energy << ' ' << s.last_move << '\n';
  for(const P2& q : points)
    p.point(q);
  return {p.str(), s.steps, s.cancelled, contour_problem({points})};
}

Outcome run_active_contour(Counting_visitor& v)
{
  DS::Active_contour_2<K> snake(ds_test::circle_2(P2(32.3, 31.8), 20, 60), snake_potential(), snake_parameters());
  const DS::Active_contour_status s = snake.run(std::ref(v));
  return contour_outcome(snake.points(), s);
}

Outcome run_evolve_active_contour(Counting_visitor& v)
{
  std::vector<P2> contour = ds_test::circle_2(P2(32.3, 31.8), 20, 60);
  const DS::Active_contour_status s = DS::evolve_active_contour<K>(contour, snake_potential(), snake_parameters().visitor(std::ref(v)));
  return contour_outcome(contour, s);
}

Outcome run_topology_adaptive_snake(Counting_visitor& v)
{
  static const Image_2 potential = DS::snake_image_potential(two_discs_image(), DSP::smoothing_sigma(1.5));
  const std::vector<std::vector<P2> > seeds{ds_test::circle_2(P2(22, 32), 4, 20), ds_test::circle_2(P2(42, 32), 4, 20)};
  DS::Topology_adaptive_snake_2<K> snake(
    seeds, potential,
    DSP::domain(CGAL::Bbox_2(0, 0, 63, 63), DSP::balloon_weight(0.3, DSP::viscosity(1., DSP::rigidity_weight(0.05, DSP::tension_weight(0.05)))))
      .number_of_iterations(30u));
  snake.set_balloon_modulation(DS::Image_threshold_inflation<K>(two_discs_image(), 0.5));
  const DS::Topology_adaptive_snake_status s = snake.run(std::ref(v));
  Printer p;
  p << s.steps << ' ' << s.contours << ' ' << s.points << ' ' << s.topology_changes << '\n';
  const std::vector<std::vector<P2> > contours = snake.contours();
  for(const auto& c : contours)
    for(const P2& q : c)
      p.point(q);
  return {p.str(), s.steps, s.cancelled, contour_problem(contours)};
}

Outcome run_lagrangian_dynamics(Counting_visitor& v)
{
  auto sheet = fixed_border_sheet(9);
  Mesh& m = sheet.first;
  DS::Lagrangian_dynamics_3<Mesh> dynamics(
    m, DSP::time_step(0.05, DSP::viscosity(4.)).vertex_is_constrained_map(sheet.second).number_of_iterations(30u));
  dynamics.set_force_field([](const P3&, const V3&) { return V3(0, 0, -1); });
  const DS::Lagrangian_dynamics_status s = dynamics.run(std::ref(v));
  Printer p;
  p << s.steps << ' ' << s.time << ' ' << s.kinetic_energy << ' ' << s.strain_energy << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, false)};
}

Outcome run_dynamic_subdivision_surface(Counting_visitor& v)
{
  auto sheet = fixed_border_sheet(5);
  Mesh& control = sheet.first;
  DS::Dynamic_subdivision_surface_3<Mesh> surface(
    control, DSP::viscosity(2., DSP::number_of_subdivision_levels(2u)).vertex_is_constrained_map(sheet.second).number_of_iterations(30u));
  surface.set_limit_force(surface.nearest_limit_point(P3(0.5, 0.5, 0)), V3(0, 0, 0.05));
  const DS::Lagrangian_dynamics_status s = surface.run(std::ref(v));
  Mesh limit;
  surface.limit_mesh(limit);
  Printer p;
  p << s.steps << ' ' << s.time << ' ' << s.kinetic_energy << ' ' << s.strain_energy << '\n';
  p.mesh(control).mesh(limit);
  std::string problem = mesh_problem(control, false);
  if(problem.empty())
    problem = mesh_problem(limit, false);
  return {p.str(), s.steps, s.cancelled, problem};
}

Outcome run_dynamic_nurbs(Counting_visitor& v)
{
  DS::Dynamic_nurbs_parameters prm;
  prm.convergence_tolerance = 0;
  prm.maximum_number_of_iterations = 25;
  DS::Dynamic_nurbs_3<K> model(flat_patch(), prm);
  model.set_data_points(bump_points(), 1.0, 0.1);
  const DS::Lagrangian_dynamics_status s = model.run(std::ref(v));
  Printer p;
  p << s.steps << ' ' << s.time << ' ' << s.kinetic_energy << ' ' << s.strain_energy << '\n';
  p.eigen(model.generalized_coordinates());
  return {p.str(), s.steps, s.cancelled, vector_problem(model.generalized_coordinates())};
}

Outcome run_fit_dynamic_nurbs(Counting_visitor& v)
{
  DS::Dynamic_nurbs_fitting_parameters options;
  options.maximum_number_of_iterations = 8;
  options.tolerance = 0;
  const DS::Dynamic_nurbs_fit_result<K> fit = DS::fit_dynamic_nurbs(bump_points(), flat_patch(), options, std::ref(v));
  Printer p;
  p << fit.iterations << ' ' << fit.rms_distance << ' ' << fit.max_distance << '\n';
  Eigen::VectorXd control(75);
  for(std::size_t j = 0; j < 5; ++j)
    for(std::size_t i = 0; i < 5; ++i) {
      const P3 c = fit.surface.control_point(i, j);
      p.point(c);
      for(int d = 0; d < 3; ++d)
        control(Eigen::Index(3 * (i + 5 * j) + std::size_t(d))) = c[d];
    }
  return {p.str(), fit.iterations, fit.cancelled, vector_problem(control)};
}

Outcome superquadric_outcome(const DS::Deformable_superquadric_3<K>& model, std::size_t steps, int cancelled)
{
  const DS::Superquadric_parameters& q = model.global_parameters();
  Printer p;
  p << steps << ' ' << model.energy() << ' ' << model.rms_distance() << '\n';
  p.values(std::vector<double>{q.a, q.a1, q.a2, q.a3, q.e1, q.e2, q.t1, q.t2, q.b, q.center[0], q.center[1], q.center[2],
                               q.rotation[0], q.rotation[1], q.rotation[2], q.rotation[3]});
  Mesh m;
  model.mesh(m);
  p.mesh(m);
  return {p.str(), steps, cancelled, mesh_problem(m, true)};
}

Outcome run_deformable_superquadric(Counting_visitor& v)
{
  DS::Deformable_superquadric_parameters prm;
  prm.resolution_u = 12;
  prm.resolution_v = 6;
  DS::Superquadric_parameters start;
  start.a = 0.8;
  DS::Deformable_superquadric_3<K> model{DS::Superquadric_3<K>(start), prm};
  model.set_data(box_points());
  const DS::Deformable_superquadric_run run = model.run(20, std::ref(v));
  return superquadric_outcome(model, run.steps, run.cancelled);
}

Outcome run_fit_deformable_superquadric(Counting_visitor& v)
{
  DS::Superquadric_fit_parameters prm;
  prm.resolution_u = 12;
  prm.resolution_v = 6;
  prm.number_of_iterations = 15;
  const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(box_points(), prm, std::ref(v));
  return superquadric_outcome(fit.model, fit.steps, fit.cancelled);
}

template <class Tag>
Outcome run_rubber_sweeper(Counting_visitor&)
{
  Mesh m = ds_test::icosphere<K>(2);
  VD handle = *m.vertices().begin();
  for(VD w : m.vertices())
    if(m.point(w).z() > m.point(handle).z())
      handle = w;
  DS::Rubber_sweeper_deformation_3<Mesh, Mesh::Property_map<VD, P3>, Tag> sweeper(m);
  sweeper.add_handle(handle, DS::Cubic_spline_trajectory_3<K>(std::vector<P3>{m.point(handle), P3(0.2, 0, 1.8), P3(0.8, 0.1, 2.5)}),
                     DSP::index_factor(3.0));
  sweeper.deform();
  const DS::Rubber_sweep_refinement_report r = sweeper.refine(0.3);
  sweeper.deform();
  Printer p;
  p << r.levels << ' ' << r.new_vertices << ' ' << r.longest_edge << '\n';
  p.mesh(m);
  return {p.str(), r.levels, -1, mesh_problem(m, true)};
}

// a ball of radius 5 moving along x by 1.5 voxels a frame, in 26 x 18 x 18 images
const std::vector<Image_3>& moving_ball_frames()
{
  static const std::vector<Image_3> frames = [] {
    std::vector<Image_3> out;
    for(int f = 0; f < 3; ++f) {
      const auto sdf = ds_test::ball_sdf(9 + 1.5 * f, 9, 9, 5);
      const std::size_t nx = 26, n = 18;
      std::vector<double> voxels(nx * n * n);
      for(std::size_t k = 0; k < n; ++k)
        for(std::size_t j = 0; j < n; ++j)
          for(std::size_t i = 0; i < nx; ++i)
            voxels[i + nx * (j + n * k)] = std::clamp(0.5 - sdf(double(i), double(j), double(k)), 0.0, 1.0);
      out.emplace_back(std::array<std::size_t, 3>{{nx, n, n}}, std::array<double, 3>{{1, 1, 1}}, P3(0, 0, 0), voxels);
    }
    return out;
  }();
  return frames;
}

template <class Tag>
Outcome run_surface_tracker(Counting_visitor& v)
{
  Mesh m;
  DS::add_seed_sphere(m, P3(9, 9, 9), 4.5, 1.2);
  DS::Surface_tracker_3<Mesh, Tag> tracker(m, CGAL::parameters::number_of_iterations(12u));
  Printer p;
  std::size_t steps = 0;
  int cancelled = 0;
  for(std::size_t f = 1; f < moving_ball_frames().size() && cancelled == 0; ++f) {
    const DS::Tracked_frame t = tracker.track(moving_ball_frames()[f], 0.5, std::ref(v));
    steps += t.steps;
    cancelled = t.cancelled ? 1 : 0;
    p << t.steps << ' ' << t.correspondence << ' ' << t.prediction[0] << ' ' << t.motion[0] << '\n';
  }
  p.mesh(m);
  return {p.str(), steps, cancelled, mesh_problem(m, true)};
}

template <class Tag>
Outcome run_track_surface(Counting_visitor& v)
{
  Mesh m;
  DS::add_seed_sphere(m, P3(9, 9, 9), 4.5, 1.2);
  std::vector<Mesh> surfaces;
  const DS::Shape_tracking_status s = DS::track_surface<Tag>(moving_ball_frames(), 0.5, m, std::back_inserter(surfaces),
                                                        CGAL::parameters::number_of_iterations(12u).visitor(std::ref(v)));
  Printer p;
  std::size_t steps = 0;
  for(const DS::Tracked_frame& t : s.frames) {
    steps += t.steps;
    p << t.steps << ' ' << t.correspondence << ' ' << t.prediction[0] << ' ' << t.motion[0] << '\n';
  }
  for(const Mesh& surface : surfaces)
    p.mesh(surface);
  return {p.str(), steps, s.cancelled, mesh_problem(m, true)};
}

// six views of a sphere of radius 1 painted with smooth colours
const std::vector<DS::Calibrated_view_3<K> >& sphere_views()
{
  static const std::vector<DS::Calibrated_view_3<K> > views = [] {
    const Mesh object = ds_test::icosphere<K>(3);
    auto colour = [](const P3& q) {
      return DS::Rgb_image::Colour{{0.5 + 0.4 * std::sin(3 * q.x()), 0.5 + 0.4 * std::sin(3 * q.y() + 1), 0.5 + 0.4 * std::cos(2 * q.z())}};
    };
    std::vector<DS::Calibrated_view_3<K> > out;
    for(int k = 0; k < 6; ++k) {
      const double a = 2 * CGAL_PI * k / 6;
      const auto camera = DS::Pinhole_camera_3<K>::look_at(P3(4 * std::cos(a), 4 * std::sin(a), 1.5 * (k % 2 ? 1 : -1)), P3(0, 0, 0),
                                                           V3(0, 0, 1), 40, 48, 48);
      out.emplace_back(camera, DS::render_view(object, colour, camera).image);
    }
    return out;
  }();
  return views;
}

template <class Tag>
Outcome run_multi_view(Counting_visitor& v)
{
  Mesh m;
  DS::add_seed_box(m, CGAL::Bbox_3(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.5);
  DS::Multi_view_reconstruction_3<Mesh, Tag> reconstruction(
    m, sphere_views(), DSP::number_of_resolution_levels(1u, CGAL::parameters::number_of_iterations(12u).visitor(std::ref(v))));
  const DS::Multi_view_reconstruction_status s = reconstruction.run();
  Printer p;
  p << s.steps << ' ' << s.visibility_updates << ' ' << s.re_extractions << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, true)};
}

template <class Tag>
Outcome run_scalar_field_deformation(Counting_visitor& v)
{
  Mesh m;
  DS::add_seed_sphere(m, P3(0, 0, 0), 1, 0.15);
  DS::Gaussian_blobs_3<K> blobs;
  blobs.add_blob(P3(0.2, 0.1, 1), 1.0, 0.3);
  blobs.add_blob(P3(-1, 0, 0), -0.5, 0.35);
  const DS::Scalar_field_deformation_status s = DS::deform_by_scalar_field<Tag>(
    m, blobs, DSP::evolution_time(0.4, DSP::curvature_weight(0.01, CGAL::parameters::visitor(std::ref(v)))));
  Printer p;
  p << s.steps << ' ' << s.time << ' ' << s.replans << ' ' << s.re_extractions << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, true)};
}

template <class Tag>
Outcome run_sketch_inflation(Counting_visitor& v)
{
  std::vector<std::vector<P2> > strokes{ds_test::circle_2(P2(0, 0), 1, 60)};
  Mesh m;
  const DS::Sketch_inflation_status s = DS::inflate_sketch<Tag>(
    strokes, DS::Sketch_plane_3<K>(), m, DSP::target_edge_length(0.15, CGAL::parameters::number_of_iterations(25u).visitor(std::ref(v))));
  Printer p;
  p << s.steps << ' ' << s.time << ' ' << s.components << ' ' << s.genus << '\n';
  p.mesh(m);
  return {p.str(), s.steps, s.cancelled, mesh_problem(m, true)};
}

Outcome run_subdivision(Counting_visitor& v)
{
  Mesh m;
  CGAL::make_icosahedron(m, P3(0, 0, 0), 1.0);
  DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(4u).visitor(std::ref(v)));
  std::size_t levels = 0;
  for(std::size_t f = 20; f < m.number_of_faces(); f *= 4)
    ++levels;
  Printer p;
  p.mesh(m);
  return {p.str(), levels, -1, mesh_problem(m, true)};
}

Outcome run_map_fit(Counting_visitor&)
{
  std::vector<P2> edge;
  std::mt19937 g(5);
  std::normal_distribution<double> noise(0, 0.05);
  for(int k = 0; k < 60; ++k) {
    const double a = 2 * CGAL_PI * k / 60;
    edge.emplace_back(3 + 5 * std::cos(a) + noise(g), -1 + 5 * std::sin(a) + noise(g));
  }
  Eigen::VectorXd start(3);
  start << 2, 0, 3;
  const DS::Disc_model_2<K> model(edge, start);
  const DS::Map_fit_result fit = DS::map_fit(model, start);
  Printer p;
  p << fit.iterations << ' ' << fit.energy << '\n';
  p.eigen(fit.estimate);
  return {p.str(), fit.iterations, -1, vector_problem(fit.estimate)};
}

// ------------------------------------------------------------------ the table

template <Outcome (*Sequential)(Counting_visitor&), Outcome (*Parallel)(Counting_visitor&)>
Outcome by_tag(Concurrency c, Counting_visitor& v)
{
  return c == Concurrency::SEQUENTIAL ? Sequential(v) : Parallel(v);
}

template <Outcome (*Run)(Counting_visitor&)>
Outcome untagged(Concurrency, Counting_visitor& v)
{
  return Run(v);
}

#define DS_TAGGED(f) by_tag<f<CGAL::Sequential_tag>, f<CGAL::Parallel_tag> >

const std::vector<Model_entry>& models()
{
  static const std::vector<Model_entry> table{
    // name, concurrency tag, visitor, run
    {"reconstruct_by_tangential_flow", true, true, DS_TAGGED(run_tangential_flow)},
    {"Intelligent_flow_3", true, true, DS_TAGGED(run_intelligent_flow)},
    {"evolve_surface", true, true, DS_TAGGED(run_evolve_surface)},
    {"Intelligent_balloon_3", true, true, DS_TAGGED(run_intelligent_balloon)},
    {"Level_set_2", true, true, DS_TAGGED(run_level_set_2)},
    {"Level_set_3", true, true, DS_TAGGED(run_level_set_3)},
    {"Oriented_particle_system_3", true, true, DS_TAGGED(run_particle_system)},
    {"fit_oriented_particles", true, true, DS_TAGGED(run_oriented_particles)},
    {"Active_contour_2", false, true, untagged<run_active_contour>},
    {"evolve_active_contour", false, true, untagged<run_evolve_active_contour>},
    {"Topology_adaptive_snake_2", false, true, untagged<run_topology_adaptive_snake>},
    {"Lagrangian_dynamics_3", false, true, untagged<run_lagrangian_dynamics>},
    {"Dynamic_subdivision_surface_3", false, true, untagged<run_dynamic_subdivision_surface>},
    {"Dynamic_nurbs_3", false, true, untagged<run_dynamic_nurbs>},
    {"fit_dynamic_nurbs", false, true, untagged<run_fit_dynamic_nurbs>},
    {"Deformable_superquadric_3", false, true, untagged<run_deformable_superquadric>},
    {"fit_deformable_superquadric", false, true, untagged<run_fit_deformable_superquadric>},
    {"Rubber_sweeper_deformation_3", true, false, DS_TAGGED(run_rubber_sweeper)},
    {"Surface_tracker_3", true, true, DS_TAGGED(run_surface_tracker)},
    {"track_surface", true, true, DS_TAGGED(run_track_surface)},
    {"Multi_view_reconstruction_3", true, true, DS_TAGGED(run_multi_view)},
    {"deform_by_scalar_field", true, true, DS_TAGGED(run_scalar_field_deformation)},
    {"inflate_sketch", true, true, DS_TAGGED(run_sketch_inflation)},
    {"piecewise_smooth_loop_subdivision", false, true, untagged<run_subdivision>},
    {"map_fit", false, false, untagged<run_map_fit>},
  };
  return table;
}

#undef DS_TAGGED

Outcome run(const Model_entry& model, Concurrency c, std::size_t stop_at = 0, std::size_t* calls = nullptr)
{
  Counting_visitor v;
  v.stop_at = stop_at;
  Outcome o = model.run(c, v);
  if(calls != nullptr)
    *calls = v.calls;
  return o;
}

} // namespace

TEST_CASE("two runs of every model give byte-identical results, and so do its sequential and parallel runs", "[determinism]")
{
  for(const Model_entry& model : models()) {
    INFO("model " << model.name);
    std::size_t calls = 0;
    const Outcome first = run(model, Concurrency::SEQUENTIAL, 0, &calls);
    CHECK(first.problem == "");
    if(model.has_visitor) {
      CHECK(first.steps > 3);      // enough steps for the cancellation at the third call to mean something
      CHECK(calls == first.steps); // the visitor sees every step
      CHECK(first.cancelled != 1);
    }
    const Outcome second = run(model, Concurrency::SEQUENTIAL);
    CHECK(second.result == first.result);
    if(model.has_concurrency_tag) {
      const Outcome parallel = run(model, Concurrency::PARALLEL);
      CHECK(parallel.result == first.result);
      const Outcome again = run(model, Concurrency::PARALLEL);
      CHECK(again.result == parallel.result);
    }
  }
}

TEST_CASE("a visitor that returns false at its first or third call ends every model's run there, with a valid result", "[determinism]")
{
  for(const Model_entry& model : models()) {
    if(!model.has_visitor)
      continue; // the models without a visitor are listed by the next test case
    for(const Concurrency c : {Concurrency::SEQUENTIAL, Concurrency::PARALLEL}) {
      if(c == Concurrency::PARALLEL && !model.has_concurrency_tag)
        continue;
      for(const std::size_t k : {std::size_t(1), std::size_t(3)}) {
        INFO("model " << model.name << (c == Concurrency::PARALLEL ? " (parallel)" : "") << ", stopped at call " << k);
        std::size_t calls = 0;
        const Outcome o = run(model, c, k, &calls);
        CHECK(calls == k);
        CHECK(o.steps == k); // no step after the visitor said stop
        if(o.cancelled != -1)
          CHECK(o.cancelled == 1);
        CHECK(o.problem == "");
      }
    }
  }
}

TEST_CASE("what the table leaves out: the models without a visitor", "[determinism]")
{
  std::vector<std::string> without_visitor;
  for(const Model_entry& model : models())
    if(!model.has_visitor)
      without_visitor.push_back(model.name);
  // these run without a visitor: the rubber sweeper is a direct (non-iterative) deformation, one
  // sparse solve per pass, and map_fit a small Levenberg-Marquardt loop on a few parameters
  CHECK(without_visitor == std::vector<std::string>{"Rubber_sweeper_deformation_3", "map_fit"});
}

TEST_CASE("track_surface() shows the segmentation of the first frame to the visitor, which can stop it", "[determinism]")
{
  // with an empty mesh, track_surface() first segments the first frame (a ball of radius 5 around
  // (9, 9, 9)) from a small seed: a visitor that stops at its first call stops that segmentation
  // after one step, with no frame tracked and the surface grown so far, valid and closed
  Mesh m;
  std::vector<Mesh> surfaces;
  Counting_visitor v;
  v.stop_at = 1;
  const DS::Shape_tracking_status s =
    DS::track_surface(moving_ball_frames(), 0.5, m, std::back_inserter(surfaces), CGAL::parameters::visitor(std::ref(v)));
  CHECK(v.calls == 1);
  CHECK(s.cancelled);
  CHECK(s.frames.empty());
  CHECK(surfaces.empty());
  REQUIRE(m.number_of_vertices() > 0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_closed(m));
  double mean = 0;
  for(VD w : m.vertices())
    mean += std::sqrt(CGAL::squared_distance(m.point(w), P3(9, 9, 9))) / double(m.number_of_vertices());
  CHECK(mean < 4); // still near the seed: the segmentation stopped early

  // without a stop, the same call segments, then tracks every frame
  Mesh full;
  std::vector<Mesh> all;
  Counting_visitor w;
  const DS::Shape_tracking_status t = DS::track_surface(moving_ball_frames(), 0.5, full, std::back_inserter(all),
                                                        CGAL::parameters::visitor(std::ref(w)));
  CHECK_FALSE(t.cancelled);
  CHECK(t.frames.size() == moving_ball_frames().size());
  std::size_t tracked = 0;
  for(const DS::Tracked_frame& f : t.frames)
    tracked += f.steps;
  CHECK(w.calls > tracked); // the segmentation's steps too
}
