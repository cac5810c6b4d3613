// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_LAGRANGIAN_DYNAMICS_H
#define CGAL_DEFORMABLE_SURFACE_LAGRANGIAN_DYNAMICS_H

/// \file lagrangian_dynamics.h
/// Lagrangian dynamics `M u_tt + D u_t + K u = f` on a triangle mesh: `Lagrangian_dynamics_3`.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/lagrangian_system.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceDynamics
  The Laplacian of the membrane and thin-plate stiffness of a mesh.
*/
enum class Laplacian_weights
{
  UNIFORM,  ///< `L_ij = -1` for every edge: `K = w1 L + w2 L L` (the mesh as a net of unit springs)
  COTANGENT ///< `L_ij = -(cot a_ij + cot b_ij) / 2`: `K = w1 L + w2 L A^-1 L` (`A` the lumped areas), the discretized membrane and thin-plate energies
};

/*!
  \ingroup PkgDeformableSurfaceDynamics
  The implicit time integration of `M u_tt + D u_t + K u = f`.
*/
enum class Time_integration
{
  BACKWARD_EULER, ///< first order and dissipative: `(M + dt D + dt^2 K) v' = M v + dt (f - K u)`, `u' = u + dt v'`
  NEWMARK         ///< Newmark's average acceleration (`beta = 1/4`, `gamma = 1/2`): second order, unconditionally stable, conserves the energy of an undamped system
};

/*!
  \ingroup PkgDeformableSurfaceDynamics
  What a run of a Lagrangian model did.
*/
struct Lagrangian_dynamics_status
{
  std::size_t steps = 0;         ///< time steps done
  double time = 0;               ///< the time reached
  double kinetic_energy = 0;     ///< `1/2 v^T M v` at the end
  double strain_energy = 0;      ///< `1/2 u^T K u` at the end
  double largest_speed = 0;      ///< the largest speed of a vertex (or control point) at the end
  double seconds = 0;            ///< wall-clock seconds of `run()`
  bool settled = false;          ///< the largest speed fell under the `convergence_tolerance`
  bool cancelled = false;        ///< the visitor stopped the run
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline internal::Sparse identity_scaled(const Eigen::VectorXd& d)
{
  internal::Sparse m(d.size(), d.size());
  m.reserve(Eigen::VectorXi::Constant(d.size(), 1));
  for(Eigen::Index i = 0; i < d.size(); ++i)
    m.insert(i, i) = d(i);
  return m;
}
// The vertices of a triangle mesh (their order and indices), their positions as rows of `x`, its
// triangles by vertex index, and the fixed vertices from a `vertex_is_constrained_map`; throws on
// an empty mesh, a non-finite coordinate or a face that is not a triangle.
template <class TriangleMesh, class VertexPointMap, class NamedParameters>
void read_triangle_mesh(const TriangleMesh& tm, const VertexPointMap& vpm, const NamedParameters& np,
                        std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& verts,
                        std::unordered_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t>& index,
                        Coords& x, std::vector<std::array<std::size_t, 3> >& triangles, std::vector<bool>& fixed,
                        const char* where)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  for(vertex_descriptor v : vertices(tm)) {
    index.emplace(v, verts.size());
    verts.push_back(v);
  }
  if(verts.empty() || faces(tm).empty())
    throw_invalid_argument(where, "the mesh is empty");
  x.resize(Eigen::Index(verts.size()), 3);
  for(std::size_t i = 0; i < verts.size(); ++i) {
    const auto p = get(vpm, verts[i]);
    if(!is_finite_point_3(p))
      throw_invalid_argument(where, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    x.row(Eigen::Index(i)) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
  }
  for(auto f : faces(tm)) {
    std::array<std::size_t, 3> tri{};
    std::size_t k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3)
        throw_invalid_argument(where, "a face is not a triangle");
      tri[k++] = index.at(v);
    }
    if(k != 3)
      throw_invalid_argument(where, "a face is not a triangle");
    triangles.push_back(tri);
  }
  const auto constrained = parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                                        CGAL::Static_boolean_property_map<vertex_descriptor, false>());
  fixed.assign(verts.size(), false);
  for(std::size_t i = 0; i < verts.size(); ++i)
    fixed[i] = get(constrained, verts[i]);
}

// the mean length of the edges of the triangles (each interior edge counted twice)
inline double mean_edge_length(const Coords& x, const std::vector<std::array<std::size_t, 3> >& triangles)
{
  double length = 0;
  for(const auto& f : triangles)
    for(int e = 0; e < 3; ++e)
      length += (x.row(Eigen::Index(f[std::size_t(e)])) - x.row(Eigen::Index(f[std::size_t((e + 1) % 3)]))).norm();
  return length / double(3 * triangles.size());
}

// What the Lagrangian models share: their parameters, their system and their run loop.
class Lagrangian_model
{
protected:
  template <class NamedParameters>
  void read_parameters(const NamedParameters& np, const char* where)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    mu_ = choose_parameter(get_parameter(np, internal_np::mass), 1.);
    gamma_ = choose_parameter(get_parameter(np, internal_np::viscosity), 0.5);
    w1_ = choose_parameter(get_parameter(np, internal_np::tension_weight), 1.);
    w2_ = choose_parameter(get_parameter(np, internal_np::rigidity_weight), 0.);
    cotangent_ = choose_parameter(get_parameter(np, internal_np::laplacian_weights), Laplacian_weights::COTANGENT) ==
                 Laplacian_weights::COTANGENT;
    const bool newmark = choose_parameter(get_parameter(np, internal_np::time_integration), Time_integration::BACKWARD_EULER) ==
                         Time_integration::NEWMARK;
    dt_ = choose_parameter(get_parameter(np, internal_np::time_step), 0.1);
    check_positive(mu_, where, "mass");
    check_non_negative(gamma_, where, "viscosity");
    check_non_negative(w1_, where, "tension_weight");
    check_non_negative(w2_, where, "rigidity_weight");
    check_positive(dt_, where, "time_step");
    max_iterations_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1000u));
    if(max_iterations_ == 0)
      throw_invalid_argument(where, "parameter 'number_of_iterations' must be positive");
    system_.set_scheme(newmark, dt_);
  }
  // the convergence tolerance, by default 1e-6 mean edge lengths per unit time
  template <class NamedParameters>
  void read_tolerance(const NamedParameters& np, double mean_edge_length, const char* where)
  {
    tolerance_ = parameters::choose_parameter(parameters::get_parameter(np, internal_np::convergence_tolerance), 1e-6 * mean_edge_length);
    check_non_negative(tolerance_, where, "convergence_tolerance");
  }
  void advance(const Coords& forces, const char* where)
  {
    system_.step(forces, where);
    ++status_.steps;
    status_.time += dt_;
  }
  template <class Visitor, class Step>
  Lagrangian_dynamics_status run_model(Visitor& visitor, const Step& step, const char* phase, std::size_t active)
  {
    status_.settled = false;
    const auto outcome = run_steps(
      visitor, max_iterations_, phase,
      [&] {
        step();
        status_.settled = largest_speed() <= tolerance_;
        return !status_.settled;
      },
      [&](Step_report& r) {
        r.time = status_.time;
        r.active = active;
        r.energy = system_.kinetic_energy() + system_.strain_energy();
      });
    status_.cancelled = outcome.cancelled;
    status_.seconds = outcome.seconds;
    return current_status();
  }
  Lagrangian_dynamics_status current_status() const
  {
    Lagrangian_dynamics_status s = status_;
    s.kinetic_energy = system_.kinetic_energy();
    s.strain_energy = system_.strain_energy();
    s.largest_speed = largest_speed();
    return s;
  }
  double largest_speed() const { return system_.velocity().rows() ? system_.velocity().rowwise().norm().maxCoeff() : 0.; }

  Second_order_system system_;
  Lagrangian_dynamics_status status_;
  double mu_ = 1, gamma_ = 0.5, w1_ = 1, w2_ = 0, dt_ = 0.1, tolerance_ = 0;
  bool cotangent_ = true;
  std::size_t max_iterations_ = 1000;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceDynamics

  Lagrangian dynamics on a triangle mesh (Terzopoulos' deformable models): the displacements `u`
  of the vertices from their rest positions (those of the mesh at construction) follow
  `M u_tt + D u_t + K u = f` with
  - the lumped mass `M = mu A` (`A_ii` a third of the area of the faces around vertex `i`),
  - the damping `D = gamma M`,
  - the stiffness `K = w1 L + w2 L A^-1 L` (membrane and thin plate) from the cotangent Laplacian
    `L`, or `K = w1 L + w2 L L` from the uniform one (`Laplacian_weights`),
  - the forces `f`: point loads (`set_vertex_force()`), a force field integrated over the lumped
    areas (`set_force_field()`: `f_i = A_i F(x_i, v_i)`, evaluated at the start of each step), and
    the springs `k |x_i - a|^2` to anchors (`add_anchor_spring()`, implicit: they add `2k` to `K`).

  `step()` integrates one time step implicitly (`Time_integration`: backward Euler or Newmark),
  with the matrix factorized once (again only when the springs or the fixed vertices change), and
  writes the positions into the mesh. `static_solution()` solves `K u = f` directly: the state a
  damped motion settles to. Fixed vertices (`vertex_is_constrained_map`, `set_fixed()`) do not
  move; `K` must be definite on the other ones (fix vertices or add springs), else the static
  solution throws.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces.
  \tparam VertexPointMap a model of `ReadWritePropertyMap` from vertices to `Point_3` (default:
          the mesh's internal one).
*/
template <class TriangleMesh,
          class VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>
class Lagrangian_dynamics_3 : private internal::Lagrangian_model
{
public:
  /// \name Types
  /// @{
  using Triangle_mesh = TriangleMesh;  ///< the mesh type
  using Vertex_point_map = VertexPointMap; ///< the point map
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor; ///< a vertex
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type; ///< the point type
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel; ///< the kernel
  using Vector_3 = typename Geom_traits::Vector_3; ///< the vector type
  /// A force field `F(x, v)` (force per unit area at position `x` with velocity `v`).
  using Force_field = std::function<Vector_3(const Point_3&, const Vector_3&)>;
  /// @}

  /*!
    The dynamics of `tm` (kept by reference; `step()` moves its vertices), at rest as it is.

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{the positions of the vertices}
        \cgalParamType{`VertexPointMap`}
        \cgalParamDefault{`get(CGAL::vertex_point, tm)`}
      \cgalParamNEnd
      \cgalParamNBegin{vertex_is_constrained_map}
        \cgalParamDescription{the fixed vertices}
        \cgalParamType{a property map from vertices to `bool`}
        \cgalParamDefault{no vertex is fixed}
      \cgalParamNEnd
      \cgalParamNBegin{mass}
        \cgalParamDescription{`mu`, the mass per unit area}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{viscosity}
        \cgalParamDescription{`gamma`, the damping per unit mass}
        \cgalParamType{`double`}
        \cgalParamDefault{0.5}
      \cgalParamNEnd
      \cgalParamNBegin{tension_weight}
        \cgalParamDescription{`w1`, the membrane stiffness}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{rigidity_weight}
        \cgalParamDescription{`w2`, the thin-plate stiffness}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{laplacian_weights}
        \cgalParamDescription{the Laplacian of `K`}
        \cgalParamType{`Laplacian_weights`}
        \cgalParamDefault{`Laplacian_weights::COTANGENT`}
      \cgalParamNEnd
      \cgalParamNBegin{time_integration}
        \cgalParamDescription{the implicit scheme}
        \cgalParamType{`Time_integration`}
        \cgalParamDefault{`Time_integration::BACKWARD_EULER`}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{`dt`}
        \cgalParamType{`double`}
        \cgalParamDefault{0.1}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of `run()`}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1000}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the largest vertex speed under which `run()` says the mesh settled (0: never)}
        \cgalParamType{`double`}
        \cgalParamDefault{`1e-6` times the mean edge length per unit time}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument when `tm` is empty, has a face that is not a triangle or is
    degenerate, a non-finite coordinate, or a parameter is out of range (`tm` is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Lagrangian_dynamics_3(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : vpm_(parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                 get_property_map(CGAL::vertex_point, tm)))
  {
    read_parameters(np, where_);
    internal::read_triangle_mesh(tm, vpm_, np, verts_, index_, rest_, faces_, fixed_, where_);
    read_tolerance(np, internal::mean_edge_length(rest_, faces_), where_);
    auto laplacian = internal::mesh_laplacian(rest_, faces_, cotangent_, where_);
    area_ = std::move(laplacian.first);
    laplacian_ = std::move(laplacian.second);
    loads_ = internal::Coords::Zero(Eigen::Index(verts_.size()), 3);
    assemble();
  }

  /// \name Constraints and forces
  /// @{

  /// Fixes `v` (it stays where it is now) or frees it.
  void set_fixed(vertex_descriptor v, bool fixed = true)
  {
    fixed_[index_of(v)] = fixed;
    system_.set_fixed(fixed_);
  }
  /// Adds the spring `k |x_v - a|^2` from `v` to the anchor `a` (refactorizes at the next step); returns its index.
  std::size_t add_anchor_spring(vertex_descriptor v, const Point_3& a, double k)
  {
    const std::size_t i = index_of(v);
    check_anchor(a);
    internal::check_positive(k, where_, "k");
    springs_.push_back({i, to_row(a), k});
    assemble();
    return springs_.size() - 1;
  }
  /// Moves the anchor of spring `s` (no refactorization).
  void move_anchor(std::size_t s, const Point_3& a)
  {
    if(s >= springs_.size())
      internal::throw_invalid_argument(where_, "no anchor spring " + std::to_string(s));
    check_anchor(a);
    springs_[s].a = to_row(a);
  }
  /// Removes every spring.
  void clear_springs()
  {
    springs_.clear();
    assemble();
  }
  /// Sets the point load on `v` (a force, not per unit area).
  void set_vertex_force(vertex_descriptor v, const Vector_3& f)
  {
    const double x = CGAL::to_double(f.x()), y = CGAL::to_double(f.y()), z = CGAL::to_double(f.z());
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      internal::throw_invalid_argument(where_, "the force is not finite");
    loads_.row(Eigen::Index(index_of(v))) << x, y, z;
  }
  /// Sets the force field `F(x, v)` per unit area (an empty function removes it).
  void set_force_field(Force_field field) { field_ = std::move(field); }
  /// @}

  /// \name Evolution
  /// @{

  /// One time step; the mesh's vertices move. \throws std::runtime_error when the step diverges or a force is not finite.
  void step()
  {
    advance(forces(), where_);
    write_positions(system_.displacement());
  }
  /*!
    Runs `step()` until the largest speed falls under the `convergence_tolerance` (the mesh
    settled) or `number_of_iterations` steps are done; the `visitor` sees a `Step_report` after
    each step (`energy`: the kinetic plus strain energy).
  */
  template <class Visitor = Default_visitor>
  Lagrangian_dynamics_status run(Visitor&& visitor = Visitor())
  {
    return run_model(visitor, [this] { step(); }, "dynamics", verts_.size());
  }
  /// The positions of the static solution `K u = f` (forces at the current state), without moving the mesh.
  /// \throws std::runtime_error when `K` is singular on the free vertices.
  std::vector<Point_3> static_solution() const
  {
    const internal::Coords u = system_.static_solution(forces(), where_);
    std::vector<Point_3> r;
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      const auto x = rest_.row(Eigen::Index(i)) + u.row(Eigen::Index(i));
      r.emplace_back(x(0), x(1), x(2));
    }
    return r;
  }
  /// Stops the motion (velocities and accelerations 0), keeping the positions.
  void stop() { system_.reset_motion(); }
  /// @}

  /// \name Access
  /// @{

  /// The status so far.
  Lagrangian_dynamics_status status() const { return current_status(); }
  /// The kinetic energy `1/2 v^T M v`.
  double kinetic_energy() const { return system_.kinetic_energy(); }
  /// The strain energy `1/2 u^T K u` (with the springs' stiffness).
  double strain_energy() const { return system_.strain_energy(); }
  /// The rest position of `v`.
  Point_3 rest_position(vertex_descriptor v) const
  {
    const auto x = rest_.row(Eigen::Index(index_of(v)));
    return Point_3(x(0), x(1), x(2));
  }
  /// The velocity of `v`.
  Vector_3 velocity(vertex_descriptor v) const
  {
    const auto x = system_.velocity().row(Eigen::Index(index_of(v)));
    return Vector_3(x(0), x(1), x(2));
  }
  /// The lumped area of `v`.
  double lumped_area(vertex_descriptor v) const { return area_(Eigen::Index(index_of(v))); }
  /// @}

private:
  struct Spring { std::size_t i; Eigen::RowVector3d a; double k; };
  static constexpr const char* where_ = "Lagrangian_dynamics_3";

  std::size_t index_of(vertex_descriptor v) const
  {
    const auto it = index_.find(v);
    if(it == index_.end())
      internal::throw_invalid_argument(where_, "the vertex is not one of the mesh's");
    return it->second;
  }
  static Eigen::RowVector3d to_row(const Point_3& p)
  {
    return Eigen::RowVector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  void check_anchor(const Point_3& a) const
  {
    if(!internal::is_finite_point_3(a))
      internal::throw_invalid_argument(where_, "the anchor is not finite");
  }
  void assemble()
  {
    const internal::Sparse m = internal::identity_scaled(mu_ * area_);
    internal::Sparse k = internal::mesh_stiffness(area_, laplacian_, cotangent_, w1_, w2_);
    for(const Spring& s : springs_)
      k.coeffRef(Eigen::Index(s.i), Eigen::Index(s.i)) += 2 * s.k;
    system_.set_matrices(m, gamma_ * m, k);
    system_.set_fixed(fixed_);
  }
  internal::Coords forces() const
  {
    internal::Coords f = loads_;
    const internal::Coords& u = system_.displacement();
    for(const Spring& s : springs_)
      f.row(Eigen::Index(s.i)) += 2 * s.k * (s.a - rest_.row(Eigen::Index(s.i)));
    if(field_)
      for(std::size_t i = 0; i < verts_.size(); ++i) {
        const auto x = rest_.row(Eigen::Index(i)) + u.row(Eigen::Index(i));
        const auto v = system_.velocity().row(Eigen::Index(i));
        const Vector_3 g = field_(Point_3(x(0), x(1), x(2)), Vector_3(v(0), v(1), v(2)));
        const Eigen::RowVector3d gi(CGAL::to_double(g.x()), CGAL::to_double(g.y()), CGAL::to_double(g.z()));
        if(!gi.allFinite())
          throw std::runtime_error(std::string(where_) + ": the force field is not finite at vertex " + std::to_string(i));
        f.row(Eigen::Index(i)) += area_(Eigen::Index(i)) * gi;
      }
    return f;
  }
  void write_positions(const internal::Coords& u)
  {
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      const auto x = rest_.row(Eigen::Index(i)) + u.row(Eigen::Index(i));
      put(vpm_, verts_[i], Point_3(x(0), x(1), x(2)));
    }
  }
  VertexPointMap vpm_;
  std::vector<vertex_descriptor> verts_;
  std::unordered_map<vertex_descriptor, std::size_t> index_;
  std::vector<std::array<std::size_t, 3> > faces_;
  internal::Coords rest_, loads_;
  Eigen::VectorXd area_;
  internal::Sparse laplacian_;
  std::vector<bool> fixed_;
  std::vector<Spring> springs_;
  Force_field field_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
