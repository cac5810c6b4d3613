// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_ORIENTED_PARTICLES_H
#define CGAL_DEFORMABLE_SURFACE_ORIENTED_PARTICLES_H

/// \file oriented_particles.h
/// Oriented particle systems: particle-based deformable surfaces (Szeliski and Tonnesen).

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/eigen_conversions.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/spatial_hash.h>
#include <DeformableSurface/internal/union_find.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParticles

  The Lennard-Jones type pair potential of a particle system,
  `phi_LJ(r) = B / r^n - A / r^m` with `n > m > 0`: a short-range repulsion and a long-range
  attraction whose minimum `-depth()` lies at `minimum_distance() = (n B / (m A))^(1 / (n - m))`,
  the rest spacing of the particles. The force between two particles is
  `f_ij = -grad phi_LJ(|r_ij|)`, `r_ij = p_j - p_i`.
*/
class Lennard_jones_potential
{
public:
  /*!
    The potential `B / r^n - A / r^m`.
    \throws std::invalid_argument unless `A > 0`, `B > 0`, `m > 0` and `n > m` (all finite).
  */
  Lennard_jones_potential(double A, double B, double n, double m) : A_(A), B_(B), n_(n), m_(m)
  {
    constexpr const char* where = "Lennard_jones_potential";
    internal::check_positive(A, where, "A");
    internal::check_positive(B, where, "B");
    check_exponents(n, m);
    r0_ = std::pow(n_ * B_ / (m_ * A_), 1.0 / (n_ - m_));
  }

  /// The classic 12-6 potential with its minimum `-1` at distance 1.
  Lennard_jones_potential() : Lennard_jones_potential(from_minimum(1, 1)) {}

  /*!
    The potential whose minimum `-depth` lies at distance `spacing`:
    `phi(r) = depth / (n - m) (m (spacing / r)^n - n (spacing / r)^m)`.
    \throws std::invalid_argument unless `spacing > 0`, `depth > 0` and `n > m > 0`.
  */
  static Lennard_jones_potential from_minimum(double spacing, double depth, double n = 12, double m = 6)
  {
    constexpr const char* where = "Lennard_jones_potential";
    internal::check_positive(spacing, where, "spacing");
    internal::check_positive(depth, where, "depth");
    check_exponents(n, m);
    const double B = depth * m * std::pow(spacing, n) / (n - m);
    const double A = depth * n * std::pow(spacing, m) / (n - m);
    return Lennard_jones_potential(A, B, n, m);
  }

  /// `phi_LJ(r)`.
  double operator()(double r) const { return B_ / std::pow(r, n_) - A_ / std::pow(r, m_); }
  /// `d phi_LJ / dr`: the force between two particles at distance `r` is `-derivative(r)` along `r_ij`
  /// (positive: repulsion).
  double derivative(double r) const { return -n_ * B_ / std::pow(r, n_ + 1) + m_ * A_ / std::pow(r, m_ + 1); }
  /// `d^2 phi_LJ / dr^2`.
  double second_derivative(double r) const
  {
    return n_ * (n_ + 1) * B_ / std::pow(r, n_ + 2) - m_ * (m_ + 1) * A_ / std::pow(r, m_ + 2);
  }
  /// The distance of the minimum, `(n B / (m A))^(1 / (n - m))`.
  double minimum_distance() const { return r0_; }
  /// The depth of the well, `-phi_LJ(minimum_distance())`.
  double depth() const { return -(*this)(r0_); }
  /// `A`, `B`, `n`, `m`.
  double A() const { return A_; }
  double B() const { return B_; }   ///< the repulsion coefficient
  double n() const { return n_; }   ///< the repulsion exponent
  double m() const { return m_; }   ///< the attraction exponent

private:
  static void check_exponents(double n, double m)
  {
    constexpr const char* where = "Lennard_jones_potential";
    internal::check_positive(m, where, "m");
    if(!(std::isfinite(n) && n > m))
      internal::throw_invalid_argument(where, "the repulsion exponent n must exceed the attraction exponent m (got n = " +
                                                std::to_string(n) + ", m = " + std::to_string(m) + ")");
  }

  double A_, B_, n_, m_, r0_ = 1;
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  The three orientation potentials of oriented particles (Szeliski and Tonnesen, 1992), each
  weighted by a function `psi(|r_ij|)` of the distance (in a system, a Gaussian tapered to 0 at
  the cutoff). `n_i`, `n_j` are the unit normals of particles `i` and `j`,
  `r_ij = p_j - p_i`, and `d_ij = R_i^T r_ij` is `r_ij` in the local frame of particle `i` (whose
  third axis is `n_i`), so `n_i . r_ij` is the third coordinate of `d_ij`.

  - co-planarity, `phi_P = (n_i . r_ij)^2 psi`: zero when `p_j` lies in the tangent plane of `i`;
  - co-normality, `phi_N = |n_i - n_j|^2 psi`: zero when the normals are equal;
  - co-circularity, `phi_C = ((n_i + n_j) . r_ij)^2 psi`: zero when both particles lie on a
    common sphere (or plane) that their normals are normal to.
*/
struct Oriented_particle_potentials
{
  /// `phi_P(n_i, r_ij) = (n_i . r_ij)^2 psi`.
  template <class Vector_3>
  static double coplanarity(const Vector_3& n_i, const Vector_3& r_ij, double psi = 1)
  {
    const double c = CGAL::to_double(n_i * r_ij);
    return c * c * psi;
  }
  /// `phi_N(n_i, n_j) = |n_i - n_j|^2 psi`.
  template <class Vector_3>
  static double conormality(const Vector_3& n_i, const Vector_3& n_j, double psi = 1)
  {
    return CGAL::to_double((n_i - n_j).squared_length()) * psi;
  }
  /// `phi_C(n_i, n_j, r_ij) = ((n_i + n_j) . r_ij)^2 psi`.
  template <class Vector_3>
  static double cocircularity(const Vector_3& n_i, const Vector_3& n_j, const Vector_3& r_ij, double psi = 1)
  {
    const double c = CGAL::to_double((n_i + n_j) * r_ij);
    return c * c * psi;
  }
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  The parameters of an `Oriented_particle_system_3`. Lengths are in world units unless said
  otherwise; energies are in units of the depth of the Lennard-Jones well.

  The energy of a pair at distance `r = |r_ij|` is
  `E_ij = S(r) phi_LJ(r) + depth w(r) (alpha_P (phi_P(n_i, r_ij) + phi_P(n_j, r_ji)) / (2 h^2) + alpha_N phi_N + alpha_C phi_C / h^2)`
  with the orientation potentials of `Oriented_particle_potentials` taken with `psi = 1`,
  `h = potential.minimum_distance()` the rest spacing, `w(r) = exp(-r^2 / (2 sigma^2)) S(r)`,
  `sigma = orientation_width h`, and `S` a smooth step from 1 at `taper_start h` to 0 at
  `cutoff h` (pairs farther apart do not interact). The division by `h^2` makes the weights
  dimensionless. Closer than `0.3 h`, `phi_LJ` goes on linearly (a finite repulsion); coincident
  particles are pushed apart with that repulsion along the first axis of the lower-indexed one's frame.
*/
struct Oriented_particle_parameters
{
  /// The pair potential; its minimum sets the rest spacing `h` of the particles.
  Lennard_jones_potential potential = Lennard_jones_potential::from_minimum(1, 1);
  /// The distance (in units of `h`) at which the interactions have faded to 0.
  double cutoff = 1.6;
  /// The distance (in units of `h`) at which the interactions start to fade; below `cutoff`,
  /// above 1 (the rest spacing keeps its full potential).
  double taper_start = 1.3;
  /// `alpha_P`, the weight of co-planarity (flat sheets; resists out-of-plane motion).
  double coplanarity_weight = 2;
  /// `alpha_N`, the weight of co-normality (resists bending; 0 lets the surface curve freely).
  double conormality_weight = 0;
  /// `alpha_C`, the weight of co-circularity (a sphere of any radius has zero energy).
  double cocircularity_weight = 2;
  /// The width `sigma` of the Gaussian weight of the orientation potentials, in units of `h`.
  double orientation_width = 1;
  /// The mass of a particle; its moment of inertia is `mass h^2`.
  double mass = 1;
  /// The damping of the translation, as a fraction of the critical damping of the stiffest mode
  /// (0: none, the energy is kept). The rotation is damped by the same fraction of its critical
  /// damping, but at least by half of it, so that the normals do not ring.
  double damping = 0.2;
  /// The time step; 0 picks the stable explicit step from the stiffness of the potentials.
  double time_step = 0;
  /// The longest move of a particle in one step, in units of `h` (and the largest rotation,
  /// in radians): a guard against a close encounter; a particle whose move is cut short stops.
  double maximum_move = 0.2;
  /// The stiffness of the data attraction (a spring towards the local data surface), in units
  /// of `depth / h^2`.
  double data_weight = 20;
  /// The weight of the alignment of a particle's normal with the data normal.
  double data_normal_weight = 4;
  /// Whether `run()` adds particles at the boundary of the surface (see `grow()`).
  bool growth = false;
  /// Whether `run()` removes crowded particles (see `shrink()`).
  bool shrinking = false;
  /// The steps of `run()` between two growth / shrinking passes.
  std::size_t growth_period = 10;
  /// The most particles that `grow()` makes.
  std::size_t maximum_number_of_particles = 1000000;
  /// `run()` has converged when no particle moved more than `convergence_tolerance h` in a step
  /// and the step's residual is below `convergence_tolerance h` (so the particles are at rest
  /// at an equilibrium, not at a turning point), and no particle was added or removed in the last pass.
  double convergence_tolerance = 1e-3;
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  What one `Oriented_particle_system_3::step()` did.
*/
struct Oriented_particle_step
{
  double potential_energy = 0; ///< the potential energy of the system before the step (pairs, data and user forces)
  double kinetic_energy = 0;   ///< the kinetic energy (translation and rotation) after the step
  double maximum_move = 0;     ///< the longest move of a particle in the step
  /// The largest force before the step divided by the stiffness of a pair at rest (a length:
  /// how far from its equilibrium the most strained particle is), or the like for the torques
  /// (an angle, in units of `h`) when that is larger.
  double residual = 0;
  double time_step = 0;        ///< the time step used
  std::size_t added = 0;       ///< particles added by the growth pass of this step (in `run()`)
  std::size_t removed = 0;     ///< particles removed by the shrinking pass of this step (in `run()`)
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  What `Oriented_particle_system_3::run()` did.
*/
struct Oriented_particle_run
{
  std::size_t steps = 0;          ///< steps taken
  bool converged = false;         ///< the last step moved no particle and left no residual above the tolerance, and the last growth pass changed nothing
  bool cancelled = false;         ///< the visitor stopped the run
  double potential_energy = 0;    ///< the potential energy before the last step
  std::size_t added = 0;          ///< particles added by all growth passes
  std::size_t removed = 0;        ///< particles removed by all shrinking passes
  double seconds = 0;             ///< wall-clock time
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  What `Oriented_particle_system_3::triangulate()` made.
*/
struct Particle_triangulation
{
  std::size_t unanimous_faces = 0; ///< faces of the tangent-plane Delaunay triangulations of all three of their particles
  std::size_t majority_faces = 0;  ///< faces of the triangulations of two of their particles
  std::size_t gap_faces = 0;       ///< faces of one particle's triangulation that close a gap
  std::size_t holes_filled = 0;    ///< holes of the surface triangulated afterwards
  Mesh_topology topology;          ///< the topology of the output mesh
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The Voronoi cell of the origin of a plane among other points of the plane, clipped to the
// regular 32-gon whose edges touch the circle of radius `reach`: the clip polygon's edges that
// remain are the directions in which the origin has no neighbour. Each vertex carries the label
// of the edge that leaves it (the neighbour whose bisector carries it, or none()).
class Tangent_voronoi_cell
{
public:
  struct Vertex
  {
    Eigen::Vector2d p;
    std::size_t label;
  };
  static constexpr std::size_t none() { return (std::numeric_limits<std::size_t>::max)(); }

  explicit Tangent_voronoi_cell(double reach)
  {
    constexpr int sides = 32;
    const double pi = 3.14159265358979323846;
    const double rb = reach / std::cos(pi / sides);
    for(int k = 0; k < sides; ++k) {
      const double a = 2 * pi * (k + 0.5) / sides;
      cell_.push_back(Vertex{Eigen::Vector2d(rb * std::cos(a), rb * std::sin(a)), none()});
    }
  }

  // keeps the half-plane of the points closer to the origin than to `q` (q != 0)
  void clip(const Eigen::Vector2d& q, std::size_t label)
  {
    const double c = 0.5 * q.squaredNorm();
    next_.clear();
    const std::size_t m = cell_.size();
    for(std::size_t k = 0; k < m; ++k) {
      const Vertex& P = cell_[k];
      const Vertex& Q = cell_[(k + 1) % m];
      const double sp = P.p.dot(q) - c, sq = Q.p.dot(q) - c;
      const bool in_p = sp <= 0, in_q = sq <= 0;
      if(in_p)
        next_.push_back(P);
      if(in_p != in_q)
        next_.push_back(Vertex{P.p + (sp / (sp - sq)) * (Q.p - P.p), in_p ? label : P.label});
    }
    // the origin is inside every half-plane, so the cell keeps at least 3 vertices
    if(next_.size() >= 3)
      cell_.swap(next_);
  }

  const std::vector<Vertex>& vertices() const { return cell_; }

  double area() const
  {
    double a = 0;
    for(std::size_t k = 0; k < cell_.size(); ++k) {
      const Eigen::Vector2d& p = cell_[k].p;
      const Eigen::Vector2d& q = cell_[(k + 1) % cell_.size()].p;
      a += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * a;
  }

private:
  std::vector<Vertex> cell_, next_;
};

// A uniform grid that takes points one at a time and answers "is a point within r?" at once (the
// growth and the Poisson-disc sampling insert as they query; Spatial_hash_3 would sort again).
class Incremental_grid_3
{
public:
  explicit Incremental_grid_3(double cell) : cell_(cell) {}
  void insert(const Eigen::Vector3d& p)
  {
    cells_[key(cell_of(p.x()), cell_of(p.y()), cell_of(p.z()))].push_back(p);
  }
  bool any_within(const Eigen::Vector3d& q, double r) const
  {
    const double r2 = r * r;
    for(std::int64_t i = cell_of(q.x() - r); i <= cell_of(q.x() + r); ++i)
      for(std::int64_t j = cell_of(q.y() - r); j <= cell_of(q.y() + r); ++j)
        for(std::int64_t k = cell_of(q.z() - r); k <= cell_of(q.z() + r); ++k) {
          const auto it = cells_.find(key(i, j, k));
          if(it == cells_.end())
            continue;
          for(const Eigen::Vector3d& p : it->second)
            if((p - q).squaredNorm() <= r2)
              return true;
        }
    return false;
  }

private:
  std::int64_t cell_of(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return ((std::uint64_t(i) & m) << 42) | ((std::uint64_t(j) & m) << 21) | (std::uint64_t(k) & m);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3d> > cells_;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceParticles

  An oriented particle system (Szeliski and Tonnesen, "Surface modeling with oriented particle
  systems", SIGGRAPH 1992): particles with a position `p_i` and an orientation `R_i` (a rotation
  whose third column is the normal `n_i`) that interact through the Lennard-Jones potential and
  the co-planarity, co-normality and co-circularity potentials (`Oriented_particle_parameters`
  gives the energy), so that they spread over a surface with a uniform spacing and agree on its
  normals.

  \b Forces. Besides the pair forces, a particle feels
  - the data, either a point set (`set_data()` with a `Point_set_field_3`): a spring of stiffness
    `data_weight depth / h^2` to the orthogonal projection of `p_i` onto the local tangent plane of
    the data, a spring to the nearest data point when it is farther than `h / 2` (so particles do
    not drift past the border of an open sampled surface), and the alignment energy
    `data_normal_weight depth (1 - (n_i . m)^2) / 2` with the data normal `m`; or a scalar field
    (`set_data()` with a `ScalarField_3` and an iso-value): the spring to the surface with the
    distance estimate `s = (f(p) - iso) / |grad f|` and the alignment with `m = grad f / |grad f|`
    (no nearest-point spring). The data forces take the data normal and `|grad f|` as constant over
    a step: they are the exact derivatives of the data energy for a point set (whose planes change
    only when the nearest points do) and for a distance field, an approximation otherwise;
  - springs `k |p_i - a|^2 / 2` to anchors that the user moves (`add_spring()`);
  - tools, capsules (a segment and a radius) that push the particles out
    (`k (radius - d)^2 / 2` inside at distance `d` from the segment, `add_tool()`);
  - any other force (`set_external_force()`).

  \b Dynamics. Newtonian with damping, `m a = f - gamma v` for the positions and
  `I dw/dt = tau - gamma_r w` for the orientations (`tau = n_i x (-dE/dn_i)`), integrated by
  semi-implicit (symplectic) Euler with the damping implicit, at the stable explicit step of the
  stiffest pair mode unless a `time_step` is given. The forces of all particles are computed in
  parallel under `ConcurrencyTag`; every particle sums over its own neighbours in a fixed order,
  so the results do not depend on the tag. The neighbours come from the package's uniform grid,
  rebuilt in linear time every step (the data queries use the kd-tree of `Point_set_field_3`).

  \b Growth \b and \b shrinking. `grow()` adds a particle at distance `h` in the largest
  uncovered direction of every boundary particle (one with a gap in its tangent-plane
  neighbourhood, see `is_boundary()`) when the spot is free and, with data, on the data;
  `shrink()` removes crowded particles. `run()` does both every `growth_period` steps when
  `growth` / `shrinking` are set.

  \b Output. `triangulate()` builds a triangle mesh over the particles from the Delaunay
  triangulation of each particle's neighbourhood in its tangent plane.

  Particles are numbered `0 .. number_of_particles() - 1`; removing particles renumbers the later
  ones (keeping their order), and springs follow their particles. A member function taking a
  particle, spring or tool index requires it to be valid (the setters and `force()`, `torque()`,
  `is_boundary()` check it and throw `std::out_of_range`). The scalar field of `set_data()` and
  the external force are called from several threads at once under a parallel tag. The const
  queries (`potential_energy()`, `force()`, `is_boundary()`, `connected_components()`,
  `triangulate()`) rebuild the neighbourhoods, each in linear time: do not call them on one
  system from several threads at once.

  \tparam GeomTraits a model of `Kernel`.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`.
*/
template <class GeomTraits, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Oriented_particle_system_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  using Parameters = Oriented_particle_parameters; ///< the parameters
  using size_type = std::size_t;                   ///< a particle index
  /// The point-set data a system can be attracted to.
  using Point_set_field = Point_set_field_3<GeomTraits, ConcurrencyTag>;
  /// An external force: `f(i, p_i, n_i)` is added to the force of particle `i`.
  using External_force = std::function<Vector_3(size_type, const Point_3&, const Vector_3&)>;
  /// @}

  /// \name Construction
  /// @{

  /*!
    An empty system.
    \throws std::invalid_argument if a parameter is out of range (it names the parameter).
  */
  explicit Oriented_particle_system_3(const Parameters& parameters = Parameters()) : prm_(parameters)
  {
    constexpr const char* where = "Oriented_particle_system_3";
    if(!(std::isfinite(prm_.cutoff) && std::isfinite(prm_.taper_start) && prm_.taper_start > 1 &&
         prm_.cutoff > prm_.taper_start))
      internal::throw_invalid_argument(where, "parameters 'taper_start' and 'cutoff' must satisfy 1 < taper_start < cutoff");
    internal::check_non_negative(prm_.coplanarity_weight, where, "coplanarity_weight");
    internal::check_non_negative(prm_.conormality_weight, where, "conormality_weight");
    internal::check_non_negative(prm_.cocircularity_weight, where, "cocircularity_weight");
    internal::check_positive(prm_.orientation_width, where, "orientation_width");
    internal::check_positive(prm_.mass, where, "mass");
    internal::check_non_negative(prm_.damping, where, "damping");
    internal::check_non_negative(prm_.time_step, where, "time_step");
    internal::check_positive(prm_.maximum_move, where, "maximum_move");
    internal::check_non_negative(prm_.data_weight, where, "data_weight");
    internal::check_non_negative(prm_.data_normal_weight, where, "data_normal_weight");
    internal::check_positive(prm_.convergence_tolerance, where, "convergence_tolerance");
    if(prm_.growth_period == 0)
      internal::throw_invalid_argument(where, "parameter 'growth_period' must be at least 1");
    h_ = prm_.potential.minimum_distance();
    depth_ = prm_.potential.depth();
    update_time_step();
  }
  /// @}

  /// \name Particles
  /// @{

  /// The number of particles.
  size_type number_of_particles() const { return x_.size(); }
  /// The rest spacing `h` (the minimum of the Lennard-Jones potential).
  double spacing() const { return h_; }
  /// The parameters.
  const Parameters& parameters() const { return prm_; }

  /*!
    Adds a particle at `p` with normal `n` (normalized), at rest, and returns its index.
    Its local frame is the rotation of least angle that takes the z axis to `n`.
    \throws std::invalid_argument if a coordinate is not finite or `n` is null.
  */
  size_type add_particle(const Point_3& p, const Vector_3& n)
  {
    const Eigen::Vector3d x = internal::to_eigen(p), m = internal::to_eigen(n);
    check_particle(x, m, "add_particle");
    x_.push_back(x);
    v_.push_back(Eigen::Vector3d::Zero());
    w_.push_back(Eigen::Vector3d::Zero());
    q_.push_back(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), m.normalized()));
    return x_.size() - 1;
  }

  /*!
    Adds a particle for every element of `points`, all checked before any is added.

    \cgalNamedParamsBegin
      \cgalParamNBegin{point_map}
        \cgalParamDescription{the positions of the elements of `points`}
        \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Point_3`}
        \cgalParamDefault{`CGAL::Identity_property_map<Point_3>`}
      \cgalParamNEnd
      \cgalParamNBegin{normal_map}
        \cgalParamDescription{the normals of the elements of `points`}
        \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Vector_3`}
        \cgalParamDefault{none: every normal is `(0, 0, 1)`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if a coordinate is not finite or a normal is null (nothing is added then).
  */
  template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
  void add_particles(const PointRange& points, const NamedParameters& np = parameters::default_values())
  {
    using CGAL_NP = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
    const auto point_map = CGAL_NP::get_const_point_map(points, np);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d> > in;
    for(const auto& item : points) {
      Eigen::Vector3d m(0, 0, 1);
      if constexpr(CGAL_NP::has_normal_map())
        m = internal::to_eigen(get(CGAL_NP::get_normal_map(points, np), item));
      in.emplace_back(internal::to_eigen(get(point_map, item)), m);
      check_particle(in.back().first, in.back().second, "add_particles");
    }
    for(const auto& pn : in)
      add_particle(to_point(pn.first), to_vector(pn.second));
  }

  /// The position of particle `i`.
  Point_3 position(size_type i) const { return to_point(x_[i]); }
  /// The unit normal of particle `i` (the third axis of its frame).
  Vector_3 normal(size_type i) const { return to_vector(normal_of(i)); }
  /// The velocity of particle `i`.
  Vector_3 velocity(size_type i) const { return to_vector(v_[i]); }
  /// The axes of the local frame of particle `i` (the columns of `R_i`; the third is the normal).
  std::array<Vector_3, 3> frame(size_type i) const
  {
    const Eigen::Matrix3d R = q_[i].toRotationMatrix();
    return {to_vector(R.col(0)), to_vector(R.col(1)), to_vector(R.col(2))};
  }
  /// `d = R_i^T (q - p_i)`: `q` in the local frame of particle `i`.
  Vector_3 local_coordinates(size_type i, const Point_3& q) const
  {
    return to_vector(q_[i].conjugate() * (internal::to_eigen(q) - x_[i]));
  }
  /// Moves particle `i` to `p` (its velocity is kept). \throws std::invalid_argument if `p` is not finite.
  void set_position(size_type i, const Point_3& p)
  {
    check_index(i, x_.size(), "set_position", "particle");
    const Eigen::Vector3d x = internal::to_eigen(p);
    check_particle(x, Eigen::Vector3d::UnitZ(), "set_position");
    x_[i] = x;
  }
  /// Turns particle `i` so that its normal is `n`. \throws std::invalid_argument if `n` is null or not finite.
  void set_normal(size_type i, const Vector_3& n)
  {
    check_index(i, x_.size(), "set_normal", "particle");
    const Eigen::Vector3d m = internal::to_eigen(n);
    check_particle(x_[i], m, "set_normal");
    q_[i] = Eigen::Quaterniond::FromTwoVectors(normal_of(i), m.normalized()) * q_[i];
    q_[i].normalize();
  }

  /// Removes the particles `i` for which `remove(i)` is true; the others keep their order. Returns
  /// how many went. `remove` is called once per particle in index order, while the particles are
  /// being compacted: it must decide from `i` alone (or from data of its own), not from the system.
  template <class Predicate>
  std::size_t remove_particles(const Predicate& remove)
  {
    std::vector<size_type> new_index(x_.size(), none());
    size_type k = 0;
    for(size_type i = 0; i < x_.size(); ++i) {
      if(remove(i))
        continue;
      new_index[i] = k;
      x_[k] = x_[i];
      v_[k] = v_[i];
      w_[k] = w_[i];
      q_[k] = q_[i];
      ++k;
    }
    const std::size_t removed = x_.size() - k;
    x_.resize(k);
    v_.resize(k);
    w_.resize(k);
    q_.resize(k);
    for(Spring& s : springs_)
      s.particle = s.particle == none() ? none() : new_index[s.particle];
    return removed;
  }
  /// @}

  /// \name Data and user forces
  /// @{

  /// Attracts the particles to the point set of `field` (which must outlive its use here).
  void set_data(const Point_set_field& field)
  {
    points_ = &field;
    scalar_value_ = nullptr;
    scalar_gradient_ = nullptr;
  }

  /*!
    Attracts the particles to the iso-surface `f = iso` of a scalar field (a model of
    `ScalarField_3`, copied).
    \throws std::invalid_argument if `iso` is not finite.
  */
  template <class ScalarField>
  void set_data(const ScalarField& field, FT iso)
  {
    if(!internal::is_finite_number(iso))
      internal::throw_invalid_argument("Oriented_particle_system_3::set_data", "the iso-value is not finite");
    points_ = nullptr;
    scalar_value_ = [field](const Point_3& p) { return CGAL::to_double(field.value(p)); };
    scalar_gradient_ = [field](const Point_3& p) { return internal::to_eigen(field.gradient(p)); };
    iso_ = CGAL::to_double(iso);
  }

  /// Removes the data: the particles move under their own and the user's forces only.
  void clear_data()
  {
    points_ = nullptr;
    scalar_value_ = nullptr;
    scalar_gradient_ = nullptr;
  }
  /// Whether data attracts the particles.
  bool has_data() const { return points_ != nullptr || static_cast<bool>(scalar_value_); }

  /*!
    Ties particle `i` to `anchor` by a spring of stiffness `stiffness` and returns the spring's index.
    \throws std::invalid_argument if `i` is not a particle, `anchor` is not finite or the stiffness is not positive.
  */
  size_type add_spring(size_type i, const Point_3& anchor, FT stiffness)
  {
    constexpr const char* where = "Oriented_particle_system_3::add_spring";
    if(i >= x_.size())
      internal::throw_invalid_argument(where, "particle " + std::to_string(i) + " does not exist");
    if(!internal::is_finite_point_3(anchor))
      internal::throw_invalid_argument(where, "the anchor is not finite");
    internal::check_positive(stiffness, where, "stiffness");
    springs_.push_back(Spring{i, internal::to_eigen(anchor), CGAL::to_double(stiffness)});
    return springs_.size() - 1;
  }
  /// Moves the anchor of spring `s`. \throws std::invalid_argument if `anchor` is not finite.
  void set_spring_anchor(size_type s, const Point_3& anchor)
  {
    check_index(s, springs_.size(), "set_spring_anchor", "spring");
    if(!internal::is_finite_point_3(anchor))
      internal::throw_invalid_argument("Oriented_particle_system_3::set_spring_anchor", "the anchor is not finite");
    springs_[s].anchor = internal::to_eigen(anchor);
  }
  /// The particle of spring `s` (`number_of_particles()` or more when it was removed).
  size_type spring_particle(size_type s) const { return springs_[s].particle; }
  /// Removes every spring.
  void clear_springs() { springs_.clear(); }

  /*!
    Adds a tool: the capsule of the points within `radius` of the segment `[a, b]` (a ball when
    `a == b`), which pushes the particles out with stiffness `stiffness`. Returns its index.
    \throws std::invalid_argument if a point is not finite or `radius` or `stiffness` is not positive.
  */
  size_type add_tool(const Point_3& a, const Point_3& b, FT radius, FT stiffness)
  {
    constexpr const char* where = "Oriented_particle_system_3::add_tool";
    if(!internal::is_finite_point_3(a) || !internal::is_finite_point_3(b))
      internal::throw_invalid_argument(where, "an end of the tool is not finite");
    internal::check_positive(radius, where, "radius");
    internal::check_positive(stiffness, where, "stiffness");
    tools_.push_back(Tool{internal::to_eigen(a), internal::to_eigen(b), CGAL::to_double(radius), CGAL::to_double(stiffness)});
    return tools_.size() - 1;
  }
  /// Moves tool `t` to the segment `[a, b]`. \throws std::invalid_argument if a point is not finite.
  void move_tool(size_type t, const Point_3& a, const Point_3& b)
  {
    check_index(t, tools_.size(), "move_tool", "tool");
    if(!internal::is_finite_point_3(a) || !internal::is_finite_point_3(b))
      internal::throw_invalid_argument("Oriented_particle_system_3::move_tool", "an end of the tool is not finite");
    tools_[t].a = internal::to_eigen(a);
    tools_[t].b = internal::to_eigen(b);
  }
  /// Removes every tool.
  void clear_tools() { tools_.clear(); }

  /// Adds `f(i, p_i, n_i)` to the force of every particle (an empty function removes it); `f`
  /// is called from several threads at once under a parallel tag.
  void set_external_force(External_force f) { external_ = std::move(f); }
  /// @}

  /// \name Dynamics
  /// @{

  /// The time step that `step()` takes.
  double time_step() const { return dt_; }

  /// The potential energy of the current state (pairs, data, springs and tools).
  double potential_energy() const
  {
    evaluate_current();
    return sum(energy_);
  }

  /// The force `-dE/dp_i` on particle `i` in the current state (this evaluates the whole system:
  /// for inspection, not for a loop over the particles).
  Vector_3 force(size_type i) const
  {
    check_index(i, x_.size(), "force", "particle");
    evaluate_current();
    return to_vector(force_[i]);
  }

  /// The torque `n_i x (-dE/dn_i)` on particle `i` in the current state: a rotation of the
  /// particle by a small angle `a` about a unit axis `u` changes the energy by `-a u . torque(i)`
  /// (this evaluates the whole system).
  Vector_3 torque(size_type i) const
  {
    check_index(i, x_.size(), "torque", "particle");
    evaluate_current();
    return to_vector(-normal_of(i).cross(normal_gradient_[i]));
  }

  /*!
    One time step of the damped dynamics (no growth or shrinking: `run()` does those).
    Returns the energy before the step, the longest move and the kinetic energy after it.
  */
  Oriented_particle_step step()
  {
    Oriented_particle_step out;
    out.time_step = dt_;
    if(x_.empty())
      return out;
    evaluate_current();
    const std::vector<Eigen::Vector3d>& f = force_;
    const std::vector<Eigen::Vector3d>& g = normal_gradient_;
    out.potential_energy = sum(energy_);
    for(std::size_t i = 0; i < x_.size(); ++i)
      if(!f[i].allFinite() || !g[i].allFinite())
        throw std::runtime_error("Oriented_particle_system_3::step: the force on particle " + std::to_string(i) +
                                 " is not finite (an external force or a data field returned NaN or infinity); nothing moved");
    const double m = prm_.mass, I = prm_.mass * h_ * h_;
    const double max_move = prm_.maximum_move * h_;
    // per-particle results of the parallel loop, summed after it in index order (buffers kept across steps)
    std::vector<double>& moved = moved_;
    std::vector<double>& kinetic = kinetic_;
    std::vector<double>& residual_torque = residual_torque_;
    moved.assign(x_.size(), 0.0);
    kinetic.assign(x_.size(), 0.0);
    residual_torque.assign(x_.size(), 0.0);
    internal::parallel_for<ConcurrencyTag>(x_.size(), [&](std::size_t i) {
      v_[i] = (v_[i] + dt_ / m * f[i]) / (1 + dt_ * gamma_ / m);
      Eigen::Vector3d dx = dt_ * v_[i];
      const double len = dx.norm();
      if(len > max_move) {
        dx *= max_move / len;
        v_[i] = Eigen::Vector3d::Zero(); // a close encounter: its energy is taken out
      }
      x_[i] += dx;
      moved[i] = dx.norm();
      const Eigen::Vector3d n = normal_of(i);
      const Eigen::Vector3d torque = -n.cross(g[i]);
      residual_torque[i] = torque.norm();
      w_[i] = (w_[i] + dt_ / I * torque) / (1 + dt_ * gamma_rotation_ / I);
      // no spin about the normal: the potentials do not depend on it
      w_[i] -= w_[i].dot(n) * n;
      double angle = dt_ * w_[i].norm();
      if(angle > prm_.maximum_move) {
        w_[i] *= prm_.maximum_move / angle;
        angle = prm_.maximum_move;
      }
      if(angle > 0) {
        q_[i] = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_[i].normalized())) * q_[i];
        q_[i].normalize();
      }
      kinetic[i] = 0.5 * m * v_[i].squaredNorm() + 0.5 * I * w_[i].squaredNorm();
    });
    const double k_pair = prm_.potential.second_derivative(h_), k_rot = depth_ * (1 + prm_.data_normal_weight);
    for(std::size_t i = 0; i < x_.size(); ++i) {
      out.maximum_move = (std::max)(out.maximum_move, moved[i]);
      out.kinetic_energy += kinetic[i];
      out.residual = (std::max)({out.residual, f[i].norm() / k_pair, h_ * residual_torque[i] / k_rot});
    }
    return out;
  }

  /*!
    Runs `step()` at most `maximum_steps` times, with a growth and a shrinking pass every
    `growth_period` steps when the parameters ask for them, until the system has converged (see
    `Oriented_particle_parameters::convergence_tolerance`) or the visitor (a model of `Visitor`;
    its report's `energy` is the potential energy and `active` the number of particles) stops it.
  */
  template <class Visitor = Default_visitor>
  Oriented_particle_run run(std::size_t maximum_steps, Visitor visitor = Visitor())
  {
    Oriented_particle_run out;
    std::size_t changed_in_pass = 0;
    Oriented_particle_step last;
    const auto outcome = internal::run_steps(
      visitor, maximum_steps, "relaxing",
      [&]() {
        last = step();
        ++out.steps;
        bool pass = false;
        if(out.steps % prm_.growth_period == 0) {
          pass = true;
          changed_in_pass = 0;
          if(prm_.growth) {
            last.added = grow();
            out.added += last.added;
            changed_in_pass += last.added;
          }
          if(prm_.shrinking) {
            last.removed = shrink();
            out.removed += last.removed;
            changed_in_pass += last.removed;
          }
        }
        out.potential_energy = last.potential_energy;
        const bool still = last.maximum_move < prm_.convergence_tolerance * h_ && last.residual < prm_.convergence_tolerance * h_;
        const bool no_pass_pending = !(prm_.growth || prm_.shrinking) || (pass && changed_in_pass == 0);
        out.converged = x_.empty() || (still && no_pass_pending);
        return !out.converged;
      },
      [&](Step_report& r) {
        r.active = x_.size();
        r.energy = last.potential_energy;
        r.time = double(out.steps) * dt_;
      });
    out.cancelled = outcome.cancelled;
    out.seconds = outcome.seconds;
    return out;
  }
  /// @}

  /// \name Growth and shrinking
  /// @{

  /*!
    Whether particle `i` is on the boundary of the surface: the Voronoi cell of `p_i` among the
    projections of its neighbours (within `2 h`, roughly co-planar and with normals within 60
    degrees) onto its tangent plane reaches farther than `0.9 h` from `p_i`.
  */
  bool is_boundary(size_type i) const
  {
    check_index(i, x_.size(), "is_boundary", "particle");
    rebuild_neighbors();
    const Umbrella u = umbrella(i, 0.9 * h_);
    return u.has_gap;
  }

  /*!
    Adds particles at the boundary: for every boundary particle (in index order) a new one at
    distance `h` in the middle of the widest uncovered direction of its tangent plane, with its
    normal and at rest, when no particle lies within `0.8 h` of the spot and, with data, after the
    spot is moved onto the data and when a data point lies within `h / 2` of it (so a surface stops
    at the border of an open data set). Returns how many were added (at most
    `maximum_number_of_particles` in all).
  */
  std::size_t grow()
  {
    if(x_.empty())
      return 0;
    rebuild_neighbors();
    const std::size_t n = x_.size();
    std::vector<Umbrella> cells(n);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { cells[i] = umbrella(i, 0.9 * h_); });
    internal::Incremental_grid_3 added(h_);
    std::size_t added_count = 0;
    for(size_type i = 0; i < n; ++i) {
      if(!cells[i].has_gap)
        continue;
      if(x_.size() >= prm_.maximum_number_of_particles)
        break;
      const Eigen::Matrix3d R = q_[i].toRotationMatrix();
      Eigen::Vector3d c = x_[i] + h_ * (std::cos(cells[i].gap_angle) * R.col(0) + std::sin(cells[i].gap_angle) * R.col(1));
      Eigen::Vector3d m = normal_of(i);
      if(has_data() && !move_onto_data(c, m))
        continue;
      const double free = 0.8 * h_;
      bool occupied = false;
      hash_.for_each_near(to_point(c), free, [&](size_type, double) { occupied = true; });
      if(!occupied)
        occupied = added.any_within(c, free);
      if(occupied)
        continue;
      added.insert(c);
      add_particle(to_point(c), to_vector(m.dot(normal_of(i)) < 0 ? Eigen::Vector3d(-m) : m));
      ++added_count;
    }
    return added_count;
  }

  /*!
    Removes crowded particles: in index order, a particle closer than `0.6 h` to a kept particle
    of smaller index, or with more than 8 kept neighbours within `1.2 h` (a hexagonal packing has 6).
    Returns how many were removed.
  */
  std::size_t shrink()
  {
    if(x_.empty())
      return 0;
    rebuild_neighbors();
    std::vector<char> gone(x_.size(), 0);
    for(size_type i = 0; i < x_.size(); ++i) {
      std::size_t crowd = 0;
      bool too_close = false;
      for(const Neighbor& nb : neighbors_[i]) {
        if(gone[nb.j])
          continue;
        if(nb.distance < 1.2 * h_)
          ++crowd;
        if(nb.j < i && nb.distance < 0.6 * h_)
          too_close = true;
      }
      if(too_close || crowd > 8)
        gone[i] = 1;
    }
    return remove_particles([&](size_type i) { return gone[i] != 0; });
  }

  /// The connected components of the particles, two particles being connected when they are
  /// closer than `taper_start h`; `component[i]` is the component of particle `i`, numbered by
  /// their smallest particle. Returns the number of components.
  std::size_t connected_components(std::vector<std::size_t>& component) const
  {
    rebuild_neighbors();
    internal::Union_find uf(x_.size());
    for(size_type i = 0; i < x_.size(); ++i)
      for(const Neighbor& nb : neighbors_[i])
        if(nb.distance < prm_.taper_start * h_)
          uf.unite(i, nb.j);
    component.assign(x_.size(), 0);
    std::vector<std::size_t> label(x_.size(), none());
    std::size_t count = 0;
    for(size_type i = 0; i < x_.size(); ++i) {
      const std::size_t r = uf.find(i);
      if(label[r] == none())
        label[r] = count++;
      component[i] = label[r];
    }
    return count;
  }
  /// The number of connected components (see `connected_components()`).
  std::size_t number_of_components() const
  {
    std::vector<std::size_t> c;
    return connected_components(c);
  }
  /// @}

  /// \name Output
  /// @{

  /*!
    Triangulates the particle surface into `tm` (cleared first).

    Every particle computes the Delaunay triangles around itself among the projections of its
    neighbours onto its tangent plane (within `2 h`, roughly co-planar, normals within 60 degrees;
    triangles whose circumradius exceeds `1.2 h` are left out, so the surface has borders where
    the particles do). A triangle that all three of its particles make is kept first, then one
    that two make, then one that a single particle makes if it closes a gap; a triangle is kept
    only when the surface stays edge-manifold and consistently oriented (along the particle
    normals). Holes whose perimeter is at most `maximum_gap_size` are then triangulated
    (`Polygon_mesh_processing::triangulate_hole()`). The vertices are the particles that faces use,
    in particle order (a vertex where two fans touch is duplicated). `tm` is cleared with
    `CGAL::clear()`, which on a `Surface_mesh` also removes its added property maps: pass the
    default `vertex_point_map` or one that survives that.

    \tparam TriangleMesh a model of `MutableFaceGraph`.

    \cgalNamedParamsBegin
      \cgalParamNBegin{maximum_gap_size}
        \cgalParamDescription{the longest perimeter of a hole that is filled}
        \cgalParamType{`double`}
        \cgalParamDefault{`12 h`}
      \cgalParamNEnd
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{the points of the vertices of `tm`}
        \cgalParamType{a model of `ReadWritePropertyMap` with value type `Point_3`}
        \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
      \cgalParamNEnd
    \cgalNamedParamsEnd
  */
  template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
  Particle_triangulation triangulate(TriangleMesh& tm, const NamedParameters& np = parameters::default_values()) const
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double max_hole = choose_parameter(get_parameter(np, internal_np::maximum_gap_size), 12 * h_);
    internal::check_non_negative(max_hole, "Oriented_particle_system_3::triangulate", "maximum_gap_size");
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
    Particle_triangulation out;
    clear(tm);
    if(x_.size() < 3) {
      out.topology = mesh_topology(tm);
      return out;
    }
    rebuild_neighbors();
    const std::size_t n = x_.size();
    std::vector<Umbrella> cells(n);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { cells[i] = umbrella(i, 1.2 * h_); });

    // votes of the triangles, keyed by their sorted particles; each keeps the orientation of its first vote
    struct Candidate
    {
      std::array<size_type, 3> oriented;
      int votes = 0;
    };
    std::map<std::array<size_type, 3>, Candidate> votes;
    for(size_type i = 0; i < n; ++i)
      for(const auto& t : cells[i].triangles) {
        std::array<size_type, 3> key{i, t.first, t.second};
        std::sort(key.begin(), key.end());
        Candidate& c = votes[key];
        if(c.votes == 0)
          c.oriented = {i, t.first, t.second};
        ++c.votes;
      }

    std::map<std::pair<size_type, size_type>, int> directed; // directed edge -> face count (0 or 1)
    std::vector<std::array<size_type, 3> > faces;
    auto edges_of = [](const std::array<size_type, 3>& t) {
      return std::array<std::pair<size_type, size_type>, 3>{std::make_pair(t[0], t[1]), std::make_pair(t[1], t[2]),
                                                            std::make_pair(t[2], t[0])};
    };
    auto try_add = [&](const std::array<size_type, 3>& t, bool must_close_gap) {
      int shared = 0;
      for(const auto& e : edges_of(t)) {
        if(directed.count(e) != 0)
          return false;
        if(directed.count(std::make_pair(e.second, e.first)) != 0)
          ++shared;
      }
      if(must_close_gap && shared < 2)
        return false;
      for(const auto& e : edges_of(t))
        directed[e] = 1;
      faces.push_back(t);
      return true;
    };
    for(int pass = 3; pass >= 1; --pass)
      for(const auto& kv : votes) {
        if(kv.second.votes != pass)
          continue;
        if(try_add(kv.second.oriented, pass == 1))
          ++(pass == 3 ? out.unanimous_faces : pass == 2 ? out.majority_faces : out.gap_faces);
      }
    // a third-vote triangle that closed one gap may open the way for another: repeat until none
    for(bool again = true; again;) {
      again = false;
      for(const auto& kv : votes)
        if(kv.second.votes == 1 && try_add(kv.second.oriented, true)) {
          ++out.gap_faces;
          again = true;
        }
    }

    // the polygon soup over the particles that faces use
    std::vector<size_type> vertex_of(n, none());
    std::vector<Point_3> soup_points;
    std::vector<char> used(n, 0);
    for(const auto& f : faces)
      for(size_type v : f)
        used[v] = 1;
    for(size_type i = 0; i < n; ++i)
      if(used[i]) {
        vertex_of[i] = soup_points.size();
        soup_points.push_back(to_point(x_[i]));
      }
    std::vector<std::vector<std::size_t> > soup;
    soup.reserve(faces.size());
    for(const auto& f : faces)
      soup.push_back({vertex_of[f[0]], vertex_of[f[1]], vertex_of[f[2]]});
    namespace PMP = CGAL::Polygon_mesh_processing;
    PMP::orient_polygon_soup(soup_points, soup);
    PMP::polygon_soup_to_polygon_mesh(soup_points, soup, tm, CGAL::parameters::default_values(),
                                      CGAL::parameters::vertex_point_map(vpm));

    // fill the small holes
    using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
    using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
    std::vector<halfedge_descriptor> loops;
    {
      auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
      for(halfedge_descriptor h : halfedges(tm))
        put(seen, h, false);
      for(halfedge_descriptor h : halfedges(tm)) {
        if(!is_border(h, tm) || get(seen, h))
          continue;
        double perimeter = 0;
        halfedge_descriptor g = h;
        do {
          put(seen, g, true);
          perimeter += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(g, tm)), get(vpm, target(g, tm)))));
          g = next(g, tm);
        } while(g != h);
        if(perimeter <= max_hole)
          loops.push_back(h);
      }
    }
    for(halfedge_descriptor h : loops) {
      std::vector<face_descriptor> patch;
      PMP::triangulate_hole(tm, h, std::back_inserter(patch), CGAL::parameters::vertex_point_map(vpm));
      if(!patch.empty())
        ++out.holes_filled;
    }
    out.topology = mesh_topology(tm);
    return out;
  }
  /// @}

private:
  struct Neighbor
  {
    size_type j;
    double distance;
  };
  struct Spring
  {
    size_type particle;
    Eigen::Vector3d anchor;
    double stiffness;
  };
  struct Tool
  {
    Eigen::Vector3d a, b;
    double radius, stiffness;
  };
  // the tangent-plane Voronoi cell of a particle: its Delaunay triangles and its widest gap
  struct Umbrella
  {
    std::vector<std::pair<size_type, size_type> > triangles; // (a, b): the triangle (i, a, b), counterclockwise about n_i
    bool has_gap = false;
    double gap_angle = 0; // the direction of the widest gap in the local frame (x axis = 0)
  };

  static constexpr size_type none() { return (std::numeric_limits<size_type>::max)(); }
  static Point_3 to_point(const Eigen::Vector3d& x) { return Point_3(x.x(), x.y(), x.z()); }
  static Vector_3 to_vector(const Eigen::Vector3d& x) { return Vector_3(x.x(), x.y(), x.z()); }
  Eigen::Vector3d normal_of(size_type i) const { return q_[i] * Eigen::Vector3d::UnitZ(); }
  static double sum(const std::vector<double>& e)
  {
    double s = 0;
    for(double x : e)
      s += x;
    return s;
  }

  static void check_index(std::size_t i, std::size_t n, const char* what, const char* kind)
  {
    if(i >= n)
      throw std::out_of_range(std::string("Oriented_particle_system_3::") + what + ": " + kind + " " + std::to_string(i) +
                              " does not exist (there are " + std::to_string(n) + ")");
  }

  static void check_particle(const Eigen::Vector3d& x, const Eigen::Vector3d& n, const char* what)
  {
    const std::string where = std::string("Oriented_particle_system_3::") + what;
    if(!x.allFinite())
      internal::throw_invalid_argument(where, "a particle position has a coordinate that is not finite");
    if(!n.allFinite() || !(n.norm() > 0))
      internal::throw_invalid_argument(where, "a particle normal is null or not finite");
  }

  void update_time_step()
  {
    const double m = prm_.mass, hh = h_ * h_;
    // the stiffest mode: six neighbours at the rest spacing, the data spring and the orientation terms
    const double k_pair = prm_.potential.second_derivative(h_);
    const double k = 6 * k_pair + prm_.data_weight * depth_ / hh +
                     6 * depth_ / hh * (prm_.coplanarity_weight + 4 * prm_.cocircularity_weight);
    const double omega = std::sqrt(k / m);
    dt_ = prm_.time_step > 0 ? prm_.time_step : 0.5 / omega;
    gamma_ = 2 * prm_.damping * m * omega;
    const double I = m * hh;
    const double k_rot = 6 * depth_ * (2 * prm_.coplanarity_weight + 8 * prm_.cocircularity_weight + 2 * prm_.conormality_weight) +
                         prm_.data_normal_weight * depth_;
    gamma_rotation_ = 2 * (std::max)(prm_.damping, 0.5) * std::sqrt(k_rot * I);
  }

  // the neighbours within the cutoff of every particle, from a uniform grid rebuilt every step
  void rebuild_neighbors() const
  {
    const double rc = (std::max)(prm_.cutoff, 2.0) * h_;
    hash_.clear(rc);
    for(size_type i = 0; i < x_.size(); ++i)
      hash_.insert(to_point(x_[i]), i);
    if(!x_.empty())
      hash_.for_each_near(to_point(x_[0]), 0.0, [](size_type, double) {}); // sorts the grid before the parallel queries
    neighbors_.resize(x_.size());
    internal::parallel_for<ConcurrencyTag>(x_.size(), [&](std::size_t i) {
      auto& list = neighbors_[i];
      list.clear();
      hash_.for_each_near(to_point(x_[i]), rc, [&](size_type j, double d2) {
        if(j != i)
          list.push_back(Neighbor{j, std::sqrt(d2)});
      });
      // a fixed order, whatever the grid's: the sums are the same for every tag and every run
      std::sort(list.begin(), list.end(), [](const Neighbor& a, const Neighbor& b) { return a.j < b.j; });
    });
  }

  // the smooth step S: 1 below taper_start h, 0 above cutoff h; and its derivative
  std::pair<double, double> taper(double r) const
  {
    const double ra = prm_.taper_start * h_, rc = prm_.cutoff * h_;
    if(r <= ra)
      return {1.0, 0.0};
    if(r >= rc)
      return {0.0, 0.0};
    const double s = (r - ra) / (rc - ra);
    return {1 - s * s * (3 - 2 * s), -6 * s * (1 - s) / (rc - ra)};
  }

  // forces f (-dE/dp), normal gradients g (dE/dn) and energies e (each pair counted half at each end)
  // the neighbourhoods and the forces, normal gradients and energies of the current state, into
  // the buffers kept across steps
  void evaluate_current() const
  {
    rebuild_neighbors();
    evaluate(force_, normal_gradient_, energy_);
  }

  void evaluate(std::vector<Eigen::Vector3d>& f, std::vector<Eigen::Vector3d>& g, std::vector<double>& e) const
  {
    const std::size_t n = x_.size();
    f.assign(n, Eigen::Vector3d::Zero());
    g.assign(n, Eigen::Vector3d::Zero());
    e.assign(n, 0.0);
    const double hh = h_ * h_, sigma = prm_.orientation_width * h_;
    const double aP = prm_.coplanarity_weight, aN = prm_.conormality_weight, aC = prm_.cocircularity_weight;
    const double r_min = 0.3 * h_; // closer pairs feel the repulsion of this distance
    const double kD = prm_.data_weight * depth_ / hh, kDn = prm_.data_normal_weight * depth_;
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      const Eigen::Vector3d ni = normal_of(i);
      Eigen::Vector3d fi = Eigen::Vector3d::Zero(), gi = Eigen::Vector3d::Zero();
      double ei = 0;
      for(const Neighbor& nb : neighbors_[i]) {
        const double d = nb.distance;
        if(!(d < prm_.cutoff * h_))
          continue;
        if(!(d > 1e-12 * h_)) {
          // coincident: the repulsion at r_min along the first axis of the lower-indexed particle
          const size_type lo = (std::min)(size_type(i), nb.j);
          const Eigen::Vector3d u = (q_[lo] * Eigen::Vector3d::UnitX()) * (nb.j > i ? 1.0 : -1.0);
          const double dphi = prm_.potential.derivative(r_min);
          ei += 0.5 * (prm_.potential(r_min) - dphi * r_min);
          fi += dphi * u;
          continue;
        }
        const Eigen::Vector3d r = x_[nb.j] - x_[i];
        const Eigen::Vector3d u = r / d;
        const Eigen::Vector3d nj = normal_of(nb.j);
        const auto [S, dS] = taper(d);
        // closer than r_min, the potential goes on linearly (a finite repulsion)
        const double dphi = prm_.potential.derivative((std::max)(d, r_min));
        const double phi = d < r_min ? prm_.potential(r_min) + dphi * (d - r_min) : prm_.potential(d);
        const double psi = std::exp(-d * d / (2 * sigma * sigma));
        const double w = psi * S, dw = psi * dS - d / (sigma * sigma) * psi * S;
        const double ci = ni.dot(r), cj = nj.dot(r);
        const Eigen::Vector3d nsum = ni + nj;
        const double cc = nsum.dot(r);
        const double N = (ni - nj).squaredNorm();
        const double orient = aP * 0.5 * (ci * ci + cj * cj) / hh + aN * N + aC * cc * cc / hh;
        ei += 0.5 * (S * phi + depth_ * w * orient);
        // dE/dr, and the force on i is +dE/dr (r = p_j - p_i)
        Eigen::Vector3d dEdr = (dS * phi + S * dphi) * u + depth_ * dw * orient * u;
        dEdr += depth_ * w * (aP * (ci * ni + cj * nj) / hh + 2 * aC * cc * nsum / hh);
        fi += dEdr;
        gi += depth_ * w * (aP * ci * r / hh + 2 * aN * (ni - nj) + 2 * aC * cc * r / hh);
      }
      // the data
      const Eigen::Vector3d& p = x_[i];
      if(points_ != nullptr && (kD > 0 || kDn > 0)) {
        const Point_3 pp = to_point(p);
        const auto plane = points_->tangent_plane(pp);
        const Eigen::Vector3d c = internal::to_eigen(plane.centroid), m = internal::to_eigen(plane.normal);
        if(m.squaredNorm() > 0) {
          const double s = (p - c).dot(m);
          ei += 0.5 * kD * s * s;
          fi -= kD * s * m;
          const double nm = ni.dot(m);
          ei += 0.5 * kDn * (1 - nm * nm);
          gi -= kDn * nm * m;
        }
        const Eigen::Vector3d a = internal::to_eigen(points_->point(points_->nearest_point(pp)));
        const double da = (a - p).norm(), tol = 0.5 * h_;
        if(da > tol) {
          ei += 0.5 * kD * (da - tol) * (da - tol);
          fi += kD * (da - tol) * (a - p) / da;
        }
      } else if(scalar_value_ && (kD > 0 || kDn > 0)) {
        const Point_3 pp = to_point(p);
        const Eigen::Vector3d grad = scalar_gradient_(pp);
        const double gn = grad.norm();
        if(gn > 0 && std::isfinite(gn)) {
          const Eigen::Vector3d m = grad / gn;
          const double s = (scalar_value_(pp) - iso_) / gn;
          if(std::isfinite(s)) {
            ei += 0.5 * kD * s * s;
            fi -= kD * s * m;
            const double nm = ni.dot(m);
            ei += 0.5 * kDn * (1 - nm * nm);
            gi -= kDn * nm * m;
          }
        }
      }
      // the tools
      for(const Tool& t : tools_) {
        const Eigen::Vector3d ab = t.b - t.a;
        const double len2 = ab.squaredNorm();
        const double s = len2 > 0 ? std::clamp((p - t.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d c = t.a + s * ab;
        const double d = (p - c).norm();
        if(d < t.radius && d > 0) {
          ei += 0.5 * t.stiffness * (t.radius - d) * (t.radius - d);
          fi += t.stiffness * (t.radius - d) * (p - c) / d;
        }
      }
      if(external_)
        fi += internal::to_eigen(external_(i, to_point(p), to_vector(ni)));
      f[i] = fi;
      g[i] = gi;
      e[i] = ei;
    });
    // the springs (few): sequential, in their order
    for(const Spring& s : springs_) {
      if(s.particle >= n)
        continue;
      const Eigen::Vector3d d = s.anchor - x_[s.particle];
      e[s.particle] += 0.5 * s.stiffness * d.squaredNorm();
      f[s.particle] += s.stiffness * d;
    }
  }

  // moves `c` onto the data (the projection onto the local surface) and sets `m` to the data
  // normal; false when the spot is off the data (past the border of an open point set)
  bool move_onto_data(Eigen::Vector3d& c, Eigen::Vector3d& m) const
  {
    if(points_ != nullptr) {
      const auto plane = points_->tangent_plane(to_point(c));
      const Eigen::Vector3d o = internal::to_eigen(plane.centroid), nm = internal::to_eigen(plane.normal);
      if(nm.squaredNorm() > 0) {
        c -= (c - o).dot(nm) * nm;
        m = nm;
      }
      const Eigen::Vector3d a = internal::to_eigen(points_->point(points_->nearest_point(to_point(c))));
      return (a - c).norm() <= 0.5 * h_;
    }
    for(int it = 0; it < 3; ++it) {
      const Eigen::Vector3d grad = scalar_gradient_(to_point(c));
      const double gn = grad.norm();
      if(!(gn > 0) || !std::isfinite(gn))
        return false;
      const double s = (scalar_value_(to_point(c)) - iso_) / gn;
      if(!std::isfinite(s))
        return false;
      c -= s * grad / gn;
      m = grad / gn;
    }
    const double gn = scalar_gradient_(to_point(c)).norm();
    return gn > 0 && std::abs((scalar_value_(to_point(c)) - iso_) / gn) <= 0.5 * h_;
  }

  // the Voronoi cell of particle i among its tangent-plane neighbours, clipped to the regular
  // 32-gon whose edges touch the circle of radius `reach` (the edges of the clip polygon are the gaps)
  Umbrella umbrella(size_type i, double reach) const
  {
    Umbrella out;
    const Eigen::Matrix3d R = q_[i].toRotationMatrix();
    const Eigen::Vector3d ni = R.col(2);
    internal::Tangent_voronoi_cell cell(reach);
    for(const Neighbor& nb : neighbors_[i]) {
      if(!(nb.distance < 2 * h_) || !(nb.distance > 1e-9 * h_))
        continue;
      const Eigen::Vector3d d = R.transpose() * (x_[nb.j] - x_[i]);
      const Eigen::Vector2d dxy(d.x(), d.y());
      if(std::abs(d.z()) > 0.7 * dxy.norm() || normal_of(nb.j).dot(ni) < 0.5)
        continue;
      cell.clip(dxy, nb.j);
    }
    const auto& vertices = cell.vertices();
    const std::size_t m = vertices.size();
    using Cell = internal::Tangent_voronoi_cell;
    double widest = 0;
    for(std::size_t k = 0; k < m; ++k) {
      const size_type in = vertices[(k + m - 1) % m].label, outl = vertices[k].label;
      if(in != Cell::none() && outl != Cell::none() && in != outl)
        out.triangles.emplace_back(in, outl);
    }
    const double pi = 3.14159265358979323846;
    // the runs of clip edges: the gaps, measured by the angle they span
    for(std::size_t k = 0; k < m; ++k) {
      if(vertices[k].label != Cell::none() || vertices[(k + m - 1) % m].label == Cell::none())
        continue; // not the start of a run
      std::size_t e = k;
      while(vertices[e % m].label == Cell::none() && e < k + m)
        ++e;
      const Eigen::Vector2d a = vertices[k].p, b = vertices[e % m].p;
      double span = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
      if(span < 0)
        span += 2 * pi;
      if(span > widest) {
        widest = span;
        const double a0 = std::atan2(a.y(), a.x());
        out.gap_angle = a0 + 0.5 * span;
      }
      out.has_gap = true;
    }
    if(!out.has_gap && vertices[0].label == Cell::none()) { // no neighbour clipped the polygon: a lone particle
      out.has_gap = true;
      out.gap_angle = 0;
    }
    return out;
  }

  Parameters prm_;
  double h_ = 1, depth_ = 1, dt_ = 0, gamma_ = 0, gamma_rotation_ = 0;
  std::vector<Eigen::Vector3d> x_, v_, w_;
  std::vector<Eigen::Quaterniond> q_;
  std::vector<Spring> springs_;
  std::vector<Tool> tools_;
  External_force external_;
  const Point_set_field* points_ = nullptr;
  std::function<double(const Point_3&)> scalar_value_;
  std::function<Eigen::Vector3d(const Point_3&)> scalar_gradient_;
  double iso_ = 0;
  mutable internal::Spatial_hash_3<size_type> hash_;
  mutable std::vector<std::vector<Neighbor> > neighbors_;
  mutable std::vector<Eigen::Vector3d> force_, normal_gradient_; // the last evaluation
  mutable std::vector<double> energy_;
  std::vector<double> moved_, kinetic_, residual_torque_;
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  What `fit_oriented_particles()` did.
*/
struct Oriented_particle_fit
{
  std::size_t particles = 0;          ///< the particles at the end
  double spacing = 0;                 ///< their rest spacing `h`
  Oriented_particle_run run;          ///< the dynamics
  std::size_t components = 0;         ///< connected components of the particles
  Particle_triangulation triangulation; ///< the output mesh
};

/*!
  \ingroup PkgDeformableSurfaceParticles

  Fits an oriented particle system to an unorganized point set and triangulates it into `mesh`
  (cleared first): the particles start on a Poisson-disc subset of the points (spacing `h`), with
  the input normals or, without them, the normals of the local tangent planes oriented
  consistently over the particles (a minimum spanning tree of the normal deviations, as in
  Hoppe et al.) and outward; then they relax under the pair potentials and the data attraction,
  growing into the uncovered parts of the data and thinning where they are crowded, for
  `number_of_iterations` steps or until they settle; then `Oriented_particle_system_3::triangulate()`.

  \tparam ConcurrencyTag how the forces are computed (results do not depend on it).
  \tparam PointRange a model of `ConstRange` whose value type is the key type of the point map.
  \tparam TriangleMesh a model of `MutableFaceGraph`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{the points of the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Point_3`}
      \cgalParamDefault{`CGAL::Identity_property_map<Point_3>`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{the normals of the elements of `points` (the start orientations; their sign is kept)}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Vector_3`}
      \cgalParamDefault{none: oriented tangent planes}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_particles}
      \cgalParamDescription{about how many particles cover the data: `h = sqrt(2 A / (sqrt(3) N))`
        with `A` the area of the data estimated from its sampling density}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{2000}
    \cgalParamNEnd
    \cgalParamNBegin{point_spacing}
      \cgalParamDescription{the rest spacing `h` itself (then `number_of_particles` is ignored)}
      \cgalParamType{`double`}
      \cgalParamDefault{from `number_of_particles`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the most steps of the dynamics}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{400}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_gap_size}
      \cgalParamDescription{the longest perimeter of a hole of the triangulation that is filled}
      \cgalParamType{`double`}
      \cgalParamDefault{`12 h`}
    \cgalParamNEnd
    \cgalParamNBegin{particle_output}
      \cgalParamDescription{receives every particle at the end as a `std::pair<Point_3, Vector_3>` (position, unit normal)}
      \cgalParamType{a model of `OutputIterator`}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{a model of `Visitor` that sees every step}
      \cgalParamType{a `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `points` has fewer than 3 points, a coordinate is not finite,
  the points are all on a line, or a parameter is out of range.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
Oriented_particle_fit fit_oriented_particles(const PointRange& points, TriangleMesh& mesh,
                                             const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using CGAL_NP = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using GT = typename CGAL_NP::Geom_traits;
  using System = Oriented_particle_system_3<GT, ConcurrencyTag>;
  using Point_3 = typename GT::Point_3;
  using Vector_3 = typename GT::Vector_3;
  constexpr const char* where = "fit_oriented_particles";

  const auto point_map = CGAL_NP::get_const_point_map(points, np);
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::number_of_particles), std::size_t(2000));
  const std::size_t iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), std::size_t(400));
  if(target < 1)
    internal::throw_invalid_argument(where, "parameter 'number_of_particles' must be at least 1");
  if(iterations < 1)
    internal::throw_invalid_argument(where, "parameter 'number_of_iterations' must be at least 1");
  const double max_hole_given = choose_parameter(get_parameter(np, internal_np::maximum_gap_size), -1.0);
  if(!parameters::is_default_parameter<NamedParameters, internal_np::maximum_gap_size_t>::value)
    internal::check_non_negative(max_hole_given, where, "maximum_gap_size");

  std::vector<Point_3> pts;
  std::vector<Vector_3> nrm;
  for(const auto& item : points) {
    pts.push_back(get(point_map, item));
    if(!internal::is_finite_point_3(pts.back()))
      internal::throw_invalid_argument(where, "point " + std::to_string(pts.size() - 1) + " has a coordinate that is not finite");
    if constexpr(CGAL_NP::has_normal_map()) {
      nrm.push_back(get(CGAL_NP::get_normal_map(points, np), item));
      if(!internal::is_finite_number(nrm.back().squared_length()) || !(CGAL::to_double(nrm.back().squared_length()) > 0))
        internal::throw_invalid_argument(where, "the normal of point " + std::to_string(pts.size() - 1) + " is null or not finite");
    }
  }
  if(pts.size() < 3)
    internal::throw_invalid_argument(where, "at least 3 points are needed (got " + std::to_string(pts.size()) + ")");
  Point_set_field_3<GT, ConcurrencyTag> field(pts, parameters::number_of_neighbors(std::size_t(10)));

  // the area of the data: the sum of the Voronoi cells of the points in their tangent planes
  // (among their 12 nearest neighbours, each cell within twice the median spacing, so the
  // border of an open surface adds little)
  std::vector<double> nearest(pts.size());
  internal::parallel_for<ConcurrencyTag>(pts.size(), [&](std::size_t i) {
    std::vector<std::size_t> nn;
    field.nearest_neighbors(pts[i], 2, std::back_inserter(nn));
    nearest[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(pts[i], pts[nn.back()])));
  });
  std::vector<double> sorted = nearest;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median_spacing = sorted[sorted.size() / 2];
  std::vector<double> cell_area(pts.size(), 0.0);
  internal::parallel_for<ConcurrencyTag>(pts.size(), [&](std::size_t i) {
    const auto plane = field.tangent_plane(pts[i]);
    if(plane.normal == CGAL::NULL_VECTOR || !(median_spacing > 0))
      return;
    const Eigen::Vector3d m(CGAL::to_double(plane.normal.x()), CGAL::to_double(plane.normal.y()),
                            CGAL::to_double(plane.normal.z()));
    const Eigen::Vector3d u = (std::abs(m.x()) < 0.9 ? m.cross(Eigen::Vector3d::UnitX()) : m.cross(Eigen::Vector3d::UnitY())).normalized();
    const Eigen::Vector3d v = m.cross(u);
    internal::Tangent_voronoi_cell cell(2 * median_spacing);
    std::vector<std::size_t> nn;
    field.nearest_neighbors(pts[i], 13, std::back_inserter(nn));
    for(std::size_t j : nn) {
      const Vector_3 d = pts[j] - pts[i];
      const Eigen::Vector3d e(CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z()));
      const Eigen::Vector2d q(e.dot(u), e.dot(v));
      if(q.squaredNorm() > 1e-24 * median_spacing * median_spacing)
        cell.clip(q, j);
    }
    cell_area[i] = cell.area();
  });
  double area = 0;
  for(double a : cell_area)
    area += a;
  {
    const auto plane = field.tangent_plane(pts[0], pts.size());
    if(!(area > 0) || plane.eigenvalues[1] <= 1e-12 * plane.eigenvalues[2])
      internal::throw_invalid_argument(where, "the points span no surface (all equal or on a line)");
  }
  double h = std::sqrt(2 * area / (std::sqrt(3.0) * double(target)));
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::point_spacing_t>::value) {
    h = get_parameter(np, internal_np::point_spacing);
    internal::check_positive(h, where, "point_spacing");
  }

  Oriented_particle_parameters prm;
  prm.potential = Lennard_jones_potential::from_minimum(h, 1);
  prm.growth = true;
  prm.shrinking = true;
  System system(prm);

  // a Poisson-disc subset of the points, in input order
  internal::Incremental_grid_3 sampled(h);
  std::vector<std::size_t> seeds;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d p(CGAL::to_double(pts[i].x()), CGAL::to_double(pts[i].y()), CGAL::to_double(pts[i].z()));
    if(sampled.any_within(p, h))
      continue;
    sampled.insert(p);
    seeds.push_back(i);
  }
  std::vector<Eigen::Vector3d> start_normals(seeds.size());
  internal::parallel_for<ConcurrencyTag>(seeds.size(), [&](std::size_t s) {
    const std::size_t i = seeds[s];
    Vector_3 n = nrm.empty() ? field.tangent_plane(pts[i]).normal : nrm[i];
    if(n == CGAL::NULL_VECTOR)
      n = Vector_3(0, 0, 1);
    start_normals[s] = Eigen::Vector3d(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())).normalized();
  });
  if(nrm.empty()) {
    // orient the normals consistently: a maximum spanning tree of |n_a . n_b| over the neighbours
    // within 2 h, from the particle of largest x, whose normal points to +x
    const std::size_t n = seeds.size();
    internal::Spatial_hash_3<std::size_t> taken;
    taken.clear(2.0 * h);
    for(std::size_t s = 0; s < n; ++s)
      taken.insert(pts[seeds[s]], s);
    taken.for_each_near(pts[seeds[0]], 0.0, [](std::size_t, double) {}); // sorts the grid before the parallel queries
    std::vector<std::vector<std::size_t> > adjacent(n);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t s) {
      taken.for_each_near(pts[seeds[s]], 2.0 * h, [&](std::size_t t, double) {
        if(t != s)
          adjacent[s].push_back(t);
      });
      std::sort(adjacent[s].begin(), adjacent[s].end());
    });
    std::vector<char> done(n, 0);
    for(std::size_t root_search = 0; root_search < n; ++root_search) {
      // one tree per component, from its particle of largest x
      std::size_t root = n;
      for(std::size_t s = 0; s < n; ++s)
        if(!done[s] && (root == n || CGAL::to_double(pts[seeds[s]].x()) > CGAL::to_double(pts[seeds[root]].x())))
          root = s;
      if(root == n)
        break;
      if(start_normals[root].x() < 0)
        start_normals[root] = -start_normals[root];
      using Item = std::pair<double, std::pair<std::size_t, std::size_t> >; // (weight, (from, to))
      std::priority_queue<Item> queue;
      done[root] = 1;
      for(std::size_t t : adjacent[root])
        queue.push({std::abs(start_normals[root].dot(start_normals[t])), {root, t}});
      while(!queue.empty()) {
        const auto [wgt, edge] = queue.top();
        (void)wgt;
        queue.pop();
        const std::size_t t = edge.second;
        if(done[t])
          continue;
        done[t] = 1;
        if(start_normals[t].dot(start_normals[edge.first]) < 0)
          start_normals[t] = -start_normals[t];
        for(std::size_t u : adjacent[t])
          if(!done[u])
            queue.push({std::abs(start_normals[t].dot(start_normals[u])), {t, u}});
      }
    }
  }
  for(std::size_t s = 0; s < seeds.size(); ++s) {
    const Eigen::Vector3d& m = start_normals[s];
    system.add_particle(pts[seeds[s]], Vector_3(m.x(), m.y(), m.z()));
  }
  system.set_data(field);

  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  Oriented_particle_fit out;
  out.spacing = h;
  out.run = system.run(iterations, visitor); // (a std::ref of the caller's visitor stays one)
  out.particles = system.number_of_particles();
  out.components = system.number_of_components();
  const double max_hole = max_hole_given >= 0 ? max_hole_given : 12 * h;
  out.triangulation = system.triangulate(mesh, parameters::maximum_gap_size(max_hole));
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::particle_output_t>::value) {
    auto output = get_parameter(np, internal_np::particle_output);
    for(std::size_t i = 0; i < system.number_of_particles(); ++i)
      *output++ = std::make_pair(system.position(i), system.normal(i));
  }
  return out;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
