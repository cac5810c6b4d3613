// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_DYNAMIC_NURBS_H
#define CGAL_DEFORMABLE_SURFACE_DYNAMIC_NURBS_H

/// \file dynamic_nurbs.h
/// D-NURBS (Terzopoulos, Qin 1994): NURBS surfaces whose control points and weights follow
/// Lagrangian dynamics, with loads, springs, data forces and linear constraints; and the fit of a
/// D-NURBS patch to a point set.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/eigen_conversions.h>
#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/tensor_product_surface.h>
#include <DeformableSurface/visitor.h>

#include <boost/container/small_vector.hpp>

#include <Eigen/Dense>
#include <Eigen/QR>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// The `n`-point Gauss-Legendre rule on `[-1, 1]` (exact for polynomials of degree `2n - 1`).
inline void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w)
{
  x.assign(std::size_t(n), 0);
  w.assign(std::size_t(n), 0);
  for(int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(CGAL_PI * (i + 0.75) / (n + 0.5)), dp = 1;
    for(int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = 0; // P_n(z) by the three-term recursion, and its derivative
      for(int k = 1; k <= n; ++k) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2 * k - 1) * z * p1 - (k - 1) * p2) / k;
      }
      dp = n * (z * p0 - p1) / (z * z - 1);
      const double dz = p0 / dp;
      z -= dz;
      if(std::abs(dz) < 1e-16)
        break;
    }
    x[std::size_t(i)] = -z;
    x[std::size_t(n - 1 - i)] = z;
    w[std::size_t(i)] = w[std::size_t(n - 1 - i)] = 2 / ((1 - z * z) * dp * dp);
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceParametric

  The physical parameters of a D-NURBS (`Dynamic_nurbs_3`). The energy of the surface is
  `E = 1/2 int (alpha_u |s_u|^2 + alpha_v |s_v|^2 + beta_uu |s_uu|^2 + beta_uv |s_uv|^2 + beta_vv |s_vv|^2) du dv`
  over the parameter domain (stretching and bending), its kinetic energy `1/2 int mu |s_t|^2 du dv`,
  its dissipation `1/2 int gamma |s_t|^2 du dv`.
*/
struct Dynamic_nurbs_parameters
{
  double mass_density = 1;   ///< `mu > 0`
  double damping = 1;        ///< `gamma >= 0`
  double stretching_u = 1;   ///< `alpha_u >= 0`
  double stretching_v = 1;   ///< `alpha_v >= 0`
  double bending_uu = 0;     ///< `beta_uu >= 0`
  double bending_uv = 0;     ///< `beta_uv >= 0`
  double bending_vv = 0;     ///< `beta_vv >= 0`
  double time_step = 0.05;   ///< `dt > 0` of the implicit (backward Euler) integration
  /// Whether the weights are degrees of freedom (the rational D-NURBS); when `false` only the
  /// control points move, `J` is constant and `M`, `D`, `K` are assembled once.
  bool dynamic_weights = false;
  /// The weights never go below this (`> 0`); a weight that would is held there.
  double minimum_weight = 1e-3;
  /// The extra inertia of the weights (`>= 0`, used with dynamic weights): `weight_inertia mu L^2
  /// int N_a N_b / W^2` (`L` the diagonal of the control net's bounding box) joins the weights' block
  /// of `M`. Scaling every weight together does not move the surface (nor do some weight changes
  /// of a polynomial patch, compensated by the control points), so `int mu J^T J` alone is only
  /// semi-definite, and weights with little inertia move so fast that the linearized step overshoots.
  double weight_inertia = 1;
  /// Gauss-Legendre points per knot span and direction; 0 means `degree + 1` (exact for the
  /// polynomial mass and stiffness matrices).
  int quadrature_points = 0;
  /// `run()` stops when the largest speed of a generalized coordinate (a control point's coordinate
  /// or a weight) falls below this (`>= 0`).
  double convergence_tolerance = 1e-8;
  /// `run()` takes at most this many steps.
  std::size_t maximum_number_of_iterations = 10000;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  A side of the parameter domain of a patch.
*/
enum class Patch_side
{
  U_MIN, ///< `u = u_min`: the control points `(0, j)`
  U_MAX, ///< `u = u_max`: the control points `(n_u - 1, j)`
  V_MIN, ///< `v = v_min`: the control points `(i, 0)`
  V_MAX  ///< `v = v_max`: the control points `(i, n_v - 1)`
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  The continuity that `Dynamic_nurbs_3::join()` keeps across the common side of two patches.
*/
enum class Patch_continuity
{
  C0, ///< the sides coincide
  C1  ///< the sides coincide and the derivatives across them continue each other: the derivative leaving one patch is the one entering the other (each with respect to its own patch's parameter)
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  D-NURBS (Terzopoulos, Qin, "Dynamic NURBS with geometric constraints for interactive sculpting",
  1994): one or several NURBS patches whose control points `p_ij` (and, with
  `Dynamic_nurbs_parameters::dynamic_weights`, weights `w_ij`) are the generalized coordinates `p`
  of a Lagrangian system.

  - **Jacobian.** A surface point is `s(u, v) = J(u, v) p`: the columns of `J` for `p_ij` are
    `R_ij I` (`R_ij = w_ij N_i M_j / W` the rational basis) and for `w_ij` the vector
    `(p_ij - s) N_i M_j / W`. The identity holds for the weights too because `s` is homogeneous of
    degree 0 in them (Euler's relation), and it carries over to the derivatives: `s_u = J_u p`, ...
  - **Motion.** `M p_tt + D p_t + K p = f_p` with `M = int mu J^T J`, `D = (gamma / mu) M` (`int gamma J^T J` with the weights' extra inertia scaled alike),
    `K = int (alpha_u J_u^T J_u + alpha_v J_v^T J_v + beta_uu J_uu^T J_uu + beta_uv J_uv^T J_uv +
    beta_vv J_vv^T J_vv)` integrated by Gauss-Legendre quadrature over every knot span, and the
    generalized forces `f_p = int J^T f(u, v) du dv` (a force field), `J(u_k, v_k)^T f_k` (point
    loads) and springs `k (a - s(u_k, v_k))` from anchors `a` to material points, taken implicitly
    (their stiffness `k J^T J` joins `K`), among them springs from data points to their closest
    surface points.
  - **Constraints.** Linear constraints `C p = c` (fixed control points, fixed surface points, C0 or
    C1 joins of patches) by Lagrange multipliers: each step solves
    `[S C^T; C 0] [p_t'; lambda] = [M p_t + dt (f_p - K p); (c - C p) / dt]` with
    `S = M + dt D + dt^2 K` (backward Euler), so with fixed weights the constraints hold exactly after every step
    (those that the start violates are enforced by the first step); with dynamic weights the rows
    are those of the current weights, so a fixed surface point holds to first order. Dependent rows
    (a point fixed twice, the corner that joined patches share) are dropped; contradictory ones are
    an error.
  - **Weights.** With dynamic weights `J` depends on them: `M`, `D`, `K` and the constraint rows are
    rebuilt at every step from the current weights (the velocity-dependent inertia term of the paper
    is left out: it vanishes at rest and for fixed weights), and weights are kept at least
    `minimum_weight`.

  The patches' control points are stored with `i` (along `u`) fastest; the generalized coordinates
  are, patch after patch, `x, y, z` (and `w`) of each control point.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Dynamic_nurbs_3
{
public:
  using Point_3 = typename GeomTraits::Point_3;      ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3;    ///< the vector type
  using Surface = Tensor_product_surface_3<GeomTraits>; ///< a patch
  using Sparse = Eigen::SparseMatrix<double>;         ///< the sparse matrix type
  /// A force per unit parameter area at a surface point with its unit normal.
  using Force_field = std::function<Vector_3(const Point_3&, const Vector_3&)>;

  /*!
    A D-NURBS with one patch, starting at rest in the shape `patch`.
    \throws std::invalid_argument if a parameter is out of range.
  */
  explicit Dynamic_nurbs_3(const Surface& patch, const Dynamic_nurbs_parameters& parameters = Dynamic_nurbs_parameters())
    : Dynamic_nurbs_3(std::vector<Surface>(1, patch), parameters)
  {}

  /*!
    A D-NURBS with several patches (independent until `join()`), starting at rest.
    \throws std::invalid_argument if there is no patch or a parameter is out of range.
  */
  explicit Dynamic_nurbs_3(const std::vector<Surface>& patches,
                           const Dynamic_nurbs_parameters& parameters = Dynamic_nurbs_parameters())
    : prm_(parameters)
  {
    constexpr const char* where = "Dynamic_nurbs_3";
    if(patches.empty())
      internal::throw_invalid_argument(where, "there must be at least one patch");
    internal::check_positive(prm_.mass_density, where, "mass_density");
    internal::check_non_negative(prm_.damping, where, "damping");
    internal::check_non_negative(prm_.stretching_u, where, "stretching_u");
    internal::check_non_negative(prm_.stretching_v, where, "stretching_v");
    internal::check_non_negative(prm_.bending_uu, where, "bending_uu");
    internal::check_non_negative(prm_.bending_uv, where, "bending_uv");
    internal::check_non_negative(prm_.bending_vv, where, "bending_vv");
    internal::check_positive(prm_.time_step, where, "time_step");
    internal::check_positive(prm_.minimum_weight, where, "minimum_weight");
    internal::check_non_negative(prm_.weight_inertia, where, "weight_inertia");
    internal::check_non_negative(prm_.convergence_tolerance, where, "convergence_tolerance");
    if(prm_.quadrature_points < 0 || prm_.quadrature_points > 20)
      internal::throw_invalid_argument(where, "parameter 'quadrature_points' must be in [0, 20] (got " +
                                                std::to_string(prm_.quadrature_points) + ")");
    m_ = prm_.dynamic_weights ? 4 : 3;
    Eigen::Index offset = 0;
    for(const Surface& s : patches) {
      Patch p{s.basis_u(), s.basis_v(), offset, {}};
      const std::size_t nu = p.bu.number_of_functions(), nv = p.bv.number_of_functions();
      for(std::size_t j = 0; j < nv; ++j)
        for(std::size_t i = 0; i < nu; ++i)
          p.rest_weights.push_back(s.weight(i, j));
      offset += Eigen::Index(m_ * nu * nv);
      patches_.push_back(std::move(p));
    }
    if(m_ == 4)
      for(std::size_t k = 0; k < patches_.size(); ++k)
        for(std::size_t c = 0; c < patches_[k].rest_weights.size(); ++c)
          if(patches_[k].rest_weights[c] < prm_.minimum_weight)
            internal::throw_invalid_argument(where, "weight " + std::to_string(c) + " of patch " + std::to_string(k) +
                                                      " is below the minimum weight");
    q_ = Eigen::VectorXd::Zero(offset);
    v_ = Eigen::VectorXd::Zero(offset);
    for(std::size_t k = 0; k < patches.size(); ++k) {
      const Surface& s = patches[k];
      const Patch& p = patches_[k];
      const std::size_t nu = p.bu.number_of_functions(), nv = p.bv.number_of_functions();
      for(std::size_t j = 0; j < nv; ++j)
        for(std::size_t i = 0; i < nu; ++i) {
          const Point_3& c = s.control_point(i, j);
          const Eigen::Index d = dof(k, i + nu * j);
          q_(d) = CGAL::to_double(c.x());
          q_(d + 1) = CGAL::to_double(c.y());
          q_(d + 2) = CGAL::to_double(c.z());
          if(m_ == 4)
            q_(d + 3) = s.weight(i, j);
        }
    }
  }

  /// Where a data point's spring holds the surface: the patch and the parameters of its closest point.
  struct Data_location
  {
    std::size_t patch = 0; ///< the patch
    double u = 0;          ///< the parameter along `u`
    double v = 0;          ///< the parameter along `v`
  };

  /// \name State
  /// @{

  /// The number of patches.
  std::size_t number_of_patches() const { return patches_.size(); }
  /// The number of generalized coordinates (3 or 4 per control point).
  std::size_t number_of_degrees_of_freedom() const { return std::size_t(q_.size()); }
  /// The generalized coordinates `p`.
  const Eigen::VectorXd& generalized_coordinates() const { return q_; }
  /// Their velocities `p_t`.
  const Eigen::VectorXd& generalized_velocities() const { return v_; }
  /// The parameters.
  const Dynamic_nurbs_parameters& parameters() const { return prm_; }

  /*!
    Sets the generalized coordinates (and stops the motion).
    \throws std::invalid_argument on a wrong size, a coordinate that is not finite or a weight below
    `minimum_weight`.
  */
  void set_generalized_coordinates(const Eigen::VectorXd& p)
  {
    constexpr const char* where = "Dynamic_nurbs_3::set_generalized_coordinates";
    if(p.size() != q_.size())
      internal::throw_invalid_argument(where, "expected " + std::to_string(q_.size()) + " coordinates (got " +
                                                std::to_string(p.size()) + ")");
    if(!p.allFinite())
      internal::throw_invalid_argument(where, "a coordinate is not finite");
    if(m_ == 4)
      for(Eigen::Index d = 3; d < p.size(); d += 4)
        if(!(p(d) >= prm_.minimum_weight))
          internal::throw_invalid_argument(where, "weight " + std::to_string(d / 4) + " is below the minimum weight");
    q_ = p;
    v_.setZero();
    if(m_ == 4) // M, K and the constraint rows depend on the weights only
      invalidate();
    else
      factorized_ = false;
  }

  /// The current shape of patch `k`.
  Surface surface(std::size_t k = 0) const
  {
    check_patch(k, "Dynamic_nurbs_3::surface");
    const Patch& p = patches_[k];
    const std::size_t n = p.bu.number_of_functions() * p.bv.number_of_functions();
    std::vector<Point_3> control(n);
    std::vector<double> weights(n);
    for(std::size_t c = 0; c < n; ++c) {
      const Eigen::Index d = dof(k, c);
      control[c] = Point_3(q_(d), q_(d + 1), q_(d + 2));
      weights[c] = weight(k, c);
    }
    return Surface(p.bu, p.bv, std::move(control), std::move(weights));
  }

  /// The point `s(u, v)` of patch `k`.
  Point_3 point(std::size_t k, double u, double v) const
  {
    check_patch(k, "Dynamic_nurbs_3::point");
    const Local l = local(k, u, v, 0);
    return Point_3(l.s[0].x(), l.s[0].y(), l.s[0].z());
  }

  /*!
    The Jacobian `J(u, v)` of patch `k` (3 rows, one column per generalized coordinate): `s(u, v) =
    J p` (the test checks it).
    \throws std::invalid_argument on a bad patch or parameters outside its domain.
  */
  Sparse jacobian(std::size_t k, double u, double v) const
  {
    check_parameters(k, u, v, "Dynamic_nurbs_3::jacobian");
    const Local l = local(k, u, v, 0);
    std::vector<Eigen::Triplet<double> > t;
    for(std::size_t a = 0; a < l.index.size(); ++a) {
      const Eigen::Index d = dof(k, l.index[a]);
      for(int c = 0; c < 3; ++c)
        t.emplace_back(c, d + c, l.R[0][a]);
      if(m_ == 4)
        for(int c = 0; c < 3; ++c)
          t.emplace_back(c, d + 3, l.Jw[0][a](c));
    }
    Sparse j(3, q_.size());
    j.setFromTriplets(t.begin(), t.end());
    return j;
  }

  /// The mass matrix `M = int mu J^T J` at the current weights (with the weights' extra inertia).
  const Sparse& mass_matrix() { assemble(); return mass_; }
  /// The stiffness matrix `K` of the stretching and bending energy at the current weights (without the springs).
  const Sparse& stiffness_matrix() { assemble(); return stiffness_; }
  /// The damping matrix `D = (gamma / mu) M`.
  Sparse damping_matrix() { assemble(); return (prm_.damping / prm_.mass_density) * mass_; }

  /// The kinetic energy `1/2 p_t^T M p_t`.
  double kinetic_energy() { assemble(); return 0.5 * v_.dot(mass_ * v_); }
  /// The deformation energy `1/2 p^T K p` (stretching and bending; `K p` is exact because `s_u = J_u p`, ...).
  double deformation_energy() { assemble(); return 0.5 * q_.dot(stiffness_ * q_); }
  /// The largest speed of a generalized coordinate.
  double largest_speed() const { return v_.size() ? v_.cwiseAbs().maxCoeff() : 0.; }

  /// @}

  /// \name Forces
  /// @{

  /// A force field `f(s, n)` per unit parameter area (for example gravity `mu g`, or `-grad P` of an
  /// image potential `P`), integrated by the same quadrature as the matrices. An empty function removes it.
  void set_force_field(Force_field f) { field_ = std::move(f); }

  /*!
    An image (or any scalar) potential `P` as the force field: `f = -weight grad P(s)` per unit
    parameter area, so the surface slides down `P` (for an image, `P` a negated edge strength, such as
    `-|grad I|`, pulls it onto the edges). The field is copied.
    \tparam ScalarField a model of `ScalarField_3`
    \throws std::invalid_argument if `weight` is not finite.
  */
  template <class ScalarField>
  void set_potential_field(const ScalarField& potential, double weight)
  {
    if(!std::isfinite(weight))
      internal::throw_invalid_argument("Dynamic_nurbs_3::set_potential_field", "the weight is not finite");
    field_ = [potential, weight](const Point_3& p, const Vector_3&) {
      const auto g = potential.gradient(typename ScalarField::Point_3(p.x(), p.y(), p.z()));
      return Vector_3(-weight * CGAL::to_double(g.x()), -weight * CGAL::to_double(g.y()), -weight * CGAL::to_double(g.z()));
    };
  }

  /*!
    A constant force `f` at the material point `(u, v)` of patch `k`. Returns its index.
    \throws std::invalid_argument on a bad patch or a force that is not finite.
  */
  std::size_t add_point_load(std::size_t k, double u, double v, const Vector_3& f)
  {
    check_parameters(k, u, v, "Dynamic_nurbs_3::add_point_load");
    if(!(internal::is_finite_number(f.x()) && internal::is_finite_number(f.y()) && internal::is_finite_number(f.z())))
      internal::throw_invalid_argument("Dynamic_nurbs_3::add_point_load", "the force is not finite");
    loads_.push_back(Load{k, u, v, internal::to_eigen(f)});
    return loads_.size() - 1;
  }

  /*!
    A spring of stiffness `stiffness` from the fixed point `anchor` to the material point `(u, v)` of
    patch `k`. Returns its index.
    \throws std::invalid_argument on a bad patch, a stiffness that is not positive or an anchor that is not finite.
  */
  std::size_t add_spring(std::size_t k, double u, double v, const Point_3& anchor, double stiffness)
  {
    constexpr const char* where = "Dynamic_nurbs_3::add_spring";
    check_parameters(k, u, v, where);
    internal::check_positive(stiffness, where, "stiffness");
    if(!internal::is_finite_point_3(anchor))
      internal::throw_invalid_argument(where, "the anchor is not finite");
    springs_.push_back(Spring{k, u, v, internal::to_eigen(anchor), stiffness});
    springs_changed_ = true;
    return springs_.size() - 1;
  }

  /// Moves the anchor of spring `s`.
  void move_spring(std::size_t s, const Point_3& anchor)
  {
    if(s >= springs_.size())
      internal::throw_invalid_argument("Dynamic_nurbs_3::move_spring", "no spring " + std::to_string(s));
    if(!internal::is_finite_point_3(anchor))
      internal::throw_invalid_argument("Dynamic_nurbs_3::move_spring", "the anchor is not finite");
    springs_[s].anchor = internal::to_eigen(anchor);
  }

  /*!
    Data forces: a spring from each point to its closest point on the surface (over every patch),
    found again at every step, so the surface settles to a least-squares fit of the points
    (regularized by its energy). The spring has the stiffness `stiffness` along the surface normal
    at the closest point and `tangential_ratio * stiffness` across it: 1 gives the plain springs of
    the paper (the point-to-point distance); a small ratio lets the closest points slide, which is
    the point-to-plane distance of the fitting literature and converges much faster (the tangential
    part keeps the control points determined). Replaces the previous data.
    \throws std::invalid_argument if the stiffness is not positive, the ratio not in `(0, 1]`, or a
    point is not finite.
  */
  template <class PointRange>
  void set_data_points(const PointRange& points, double stiffness, double tangential_ratio = 1)
  {
    constexpr const char* where = "Dynamic_nurbs_3::set_data_points";
    internal::check_positive(stiffness, where, "stiffness");
    if(!(tangential_ratio > 0 && tangential_ratio <= 1))
      internal::throw_invalid_argument(where, "parameter 'tangential_ratio' must be in (0, 1] (got " +
                                                std::to_string(tangential_ratio) + ")");
    data_ratio_ = tangential_ratio;
    std::vector<Eigen::Vector3d> data;
    for(const auto& p : points) {
      if(!internal::is_finite_point_3(p))
        internal::throw_invalid_argument(where, "data point " + std::to_string(data.size()) + " is not finite");
      data.push_back(internal::to_eigen(p));
    }
    data_ = std::move(data);
    data_stiffness_ = stiffness;
    data_at_.assign(data_.size(), Data_location{});
    data_located_ = false;
    springs_changed_ = true;
  }

  /*!
    Finds again the closest surface point of each data point (`step()` does it before each step;
    `static_solution()` uses the points found last).
  */
  void update_closest_points()
  {
    if(!data_.empty()) {
      locate_data();
      springs_changed_ = true;
    }
  }

  /*!
    Changes the tangential stiffness ratio of the data springs (see `set_data_points()`).
    \throws std::invalid_argument if it is not in `(0, 1]`.
  */
  void set_data_tangential_ratio(double tangential_ratio)
  {
    if(!(tangential_ratio > 0 && tangential_ratio <= 1))
      internal::throw_invalid_argument("Dynamic_nurbs_3::set_data_tangential_ratio",
                                       "parameter 'tangential_ratio' must be in (0, 1] (got " + std::to_string(tangential_ratio) + ")");
    data_ratio_ = tangential_ratio;
    springs_changed_ = true;
  }

  /// The closest points of the data points found last.
  const std::vector<Data_location>& data_locations() const { return data_at_; }

  /*!
    Sets the closest points of the data points (for example to go back to an earlier state; the
    next `step()` or `update_closest_points()` starts its search from them).
    \throws std::invalid_argument on a wrong number of locations or a location outside its patch's domain.
  */
  void set_data_locations(const std::vector<Data_location>& locations)
  {
    constexpr const char* where = "Dynamic_nurbs_3::set_data_locations";
    if(locations.size() != data_.size())
      internal::throw_invalid_argument(where, "expected " + std::to_string(data_.size()) + " locations (got " +
                                                std::to_string(locations.size()) + ")");
    for(const Data_location& l : locations)
      check_parameters(l.patch, l.u, l.v, where);
    data_at_ = locations;
    data_located_ = true;
    springs_changed_ = true;
  }

  /// The squared distances of the data points to their closest surface points found last.
  std::vector<double> data_squared_distances() const
  {
    std::vector<double> d(data_.size());
    for(std::size_t i = 0; i < data_.size(); ++i)
      d[i] = (local(data_at_[i].patch, data_at_[i].u, data_at_[i].v, 0).s[0] - data_[i]).squaredNorm();
    return d;
  }

  /// Removes the force field, the loads, the springs and the data.
  void clear_forces()
  {
    field_ = Force_field();
    loads_.clear();
    springs_.clear();
    data_.clear();
    data_at_.clear();
    springs_changed_ = true;
  }

  /// @}

  /// \name Constraints
  /// @{

  /*!
    Holds the control point `(i, j)` of patch `k` where it is now (and its weight, with dynamic weights).
    \throws std::invalid_argument on a bad patch or index.
  */
  void fix_control_point(std::size_t k, std::size_t i, std::size_t j)
  {
    constexpr const char* where = "Dynamic_nurbs_3::fix_control_point";
    check_patch(k, where);
    const Patch& p = patches_[k];
    if(i >= p.bu.number_of_functions() || j >= p.bv.number_of_functions())
      internal::throw_invalid_argument(where, "no control point (" + std::to_string(i) + ", " + std::to_string(j) + ")");
    Constraint c;
    c.type = Constraint::CONTROL_POINT;
    c.a = k;
    c.ia = i + p.bu.number_of_functions() * j;
    const Eigen::Index d = dof(k, c.ia);
    c.target = q_.segment<3>(d);
    c.weight = weight(k, c.ia);
    constraints_.push_back(c);
    invalidate_constraints();
  }

  /*!
    Holds the surface point `(u, v)` of patch `k` at `target` (linearized at the current weights
    with dynamic weights: `J(u, v) p = target`).
    \throws std::invalid_argument on a bad patch or a target that is not finite.
  */
  void fix_surface_point(std::size_t k, double u, double v, const Point_3& target)
  {
    constexpr const char* where = "Dynamic_nurbs_3::fix_surface_point";
    check_parameters(k, u, v, where);
    if(!internal::is_finite_point_3(target))
      internal::throw_invalid_argument(where, "the target is not finite");
    Constraint c;
    c.type = Constraint::SURFACE_POINT;
    c.a = k;
    c.u = u;
    c.v = v;
    c.target = internal::to_eigen(target);
    constraints_.push_back(c);
    invalidate_constraints();
  }

  /// Holds the surface point `(u, v)` of patch `k` where it is now.
  void fix_surface_point(std::size_t k, double u, double v)
  {
    check_parameters(k, u, v, "Dynamic_nurbs_3::fix_surface_point");
    fix_surface_point(k, u, v, point(k, u, v));
  }

  /*!
    Joins side `side_a` of patch `a` to side `side_b` of patch `b`: the rows of control points along
    the two sides are held equal (point `r` of one to point `r`, or with `reversed` point `n - 1 - r`,
    of the other; and the weights with dynamic weights), so the sides coincide; with `C1` also the
    derivatives across them: `(d_a / h_a) (p_a,side - p_a,inner) = (d_b / h_b) (p_b,inner - p_b,side)`
    (`d` the degree across, `h` the knot span at the side). The start may violate the constraints:
    the first step enforces them.
    \throws std::invalid_argument unless both patches are clamped across the sides (so a side is
    its row of control points), the two rows have the same length and the same (normalized) knots,
    and, for `C1`, the weights are fixed and 1 on the two rows next to each side.
  */
  void join(std::size_t a, Patch_side side_a, std::size_t b, Patch_side side_b,
            Patch_continuity continuity = Patch_continuity::C0, bool reversed = false)
  {
    constexpr const char* where = "Dynamic_nurbs_3::join";
    check_patch(a, where);
    check_patch(b, where);
    const Side sa = side(a, side_a, where), sb = side(b, side_b, where);
    if(a == b && side_a == side_b)
      internal::throw_invalid_argument(where, "a side cannot be joined to itself");
    if(sa.row.size() != sb.row.size())
      internal::throw_invalid_argument(where, "the sides have " + std::to_string(sa.row.size()) + " and " +
                                                std::to_string(sb.row.size()) + " control points");
    std::vector<double> ka = sa.along->knots(), kb = sb.along->knots();
    if(sa.along->degree() != sb.along->degree() || ka.size() != kb.size())
      internal::throw_invalid_argument(where, "the sides have different degrees or knot vectors");
    normalize(ka);
    normalize(kb);
    if(reversed) {
      for(double& t : kb)
        t = 1 - t;
      std::reverse(kb.begin(), kb.end());
    }
    for(std::size_t r = 0; r < ka.size(); ++r)
      if(std::abs(ka[r] - kb[r]) > 1e-12)
        internal::throw_invalid_argument(where, "the sides have different knot vectors");
    if(continuity == Patch_continuity::C1) {
      if(m_ == 4)
        internal::throw_invalid_argument(where, "C1 joins need fixed weights (dynamic_weights = false)");
      for(const Side* s : {&sa, &sb})
        for(std::size_t r = 0; r < s->row.size(); ++r)
          if(std::abs(patches_[s->patch].rest_weights[s->row[r]] - 1) > 1e-12 ||
             std::abs(patches_[s->patch].rest_weights[s->inner[r]] - 1) > 1e-12)
            internal::throw_invalid_argument(where, "C1 joins need weights 1 on the two rows next to each side");
    }
    Constraint c;
    c.type = Constraint::JOIN;
    c.a = a;
    c.b = b;
    c.side_a = side_a;
    c.side_b = side_b;
    c.c1 = continuity == Patch_continuity::C1;
    c.reversed = reversed;
    constraints_.push_back(c);
    invalidate_constraints();
  }

  /// Removes every constraint.
  void clear_constraints()
  {
    constraints_.clear();
    invalidate_constraints();
  }

  /// The number of scalar constraint rows.
  std::size_t number_of_constraint_rows()
  {
    assemble();
    return std::size_t(constraint_matrix_.rows());
  }

  /// @}

  /// \name Motion
  /// @{

  /*!
    One backward Euler step.
    \throws std::runtime_error if the system cannot be solved (redundant or contradictory constraints)
    or the step diverges.
  */
  void step()
  {
    constexpr const char* where = "Dynamic_nurbs_3::step";
    if(!data_.empty())
      locate_data();
    assemble();
    const double dt = prm_.time_step;
    Eigen::VectorXd f;
    Sparse ks;
    external_forces(f, ks);
    const Sparse k = stiffness_ + ks;
    if(!factorized_ || prm_.dynamic_weights || springs_changed_ || !data_.empty()) {
      const double g = prm_.damping / prm_.mass_density;
      const Sparse s = Sparse((1 + dt * g) * mass_) + Sparse(dt * dt * k);
      factorize(s, where);
      springs_changed_ = false;
    }
    const Eigen::Index n = q_.size(), r = constraint_matrix_.rows();
    Eigen::VectorXd rhs(n + r);
    rhs.head(n) = mass_ * v_ + dt * (f - k * q_);
    if(r > 0)
      rhs.tail(r) = (constraint_values_ - constraint_matrix_ * q_) / dt;
    const Eigen::VectorXd x = lu_ ? Eigen::VectorXd(lu_->solve(rhs)) : Eigen::VectorXd(ldlt_->solve(rhs));
    if(!x.allFinite())
      throw std::runtime_error(std::string(where) + ": the step diverged (a coordinate is not finite)");
    v_ = x.head(n);
    q_ += dt * v_;
    if(m_ == 4) {
      for(Eigen::Index d = 3; d < n; d += 4)
        if(q_(d) < prm_.minimum_weight) {
          q_(d) = prm_.minimum_weight;
          v_(d) = 0;
        }
      invalidate();
    }
    ++status_.steps;
    status_.time += dt;
  }

  /*!
    Steps until the largest speed falls below `convergence_tolerance` (after at least one step),
    `maximum_number_of_iterations` steps are done, or the visitor (a model of `Visitor`) stops the
    run. The status's `strain_energy` is the deformation energy.
  */
  template <class Visitor = Default_visitor>
  Lagrangian_dynamics_status run(Visitor&& visitor = Visitor())
  {
    status_.settled = false;
    const auto outcome = internal::run_steps(
      visitor, prm_.maximum_number_of_iterations, "dynamics",
      [&] {
        step();
        status_.settled = largest_speed() <= prm_.convergence_tolerance;
        return !status_.settled;
      },
      [&](Step_report& rep) {
        rep.time = status_.time;
        rep.active = std::size_t(q_.size());
        rep.energy = kinetic_energy() + deformation_energy();
      });
    status_.cancelled = outcome.cancelled;
    status_.seconds = outcome.seconds;
    return status();
  }

  /// The status so far.
  Lagrangian_dynamics_status status()
  {
    Lagrangian_dynamics_status s = status_;
    s.kinetic_energy = kinetic_energy();
    s.strain_energy = deformation_energy();
    s.largest_speed = largest_speed();
    return s;
  }

  /// Stops the motion (the velocities become 0).
  void stop() { v_.setZero(); }

  /*!
    The static solution `K p = f_p` under the constraints: the shape the damped motion settles to
    under the current forces (springs included; the data stay at their current closest points; with
    dynamic weights, `K` and the constraints linearized at the current weights and the weights held).
    \throws std::runtime_error if `K` is singular on the free coordinates (fix points or add springs).
  */
  Eigen::VectorXd static_solution()
  {
    constexpr const char* where = "Dynamic_nurbs_3::static_solution";
    if(!data_.empty() && !data_located_)
      locate_data();
    assemble();
    Eigen::VectorXd f;
    Sparse ks;
    external_forces(f, ks);
    const Sparse k = stiffness_ + ks;
    Eigen::VectorXd c = constraint_values_;
    Sparse cm = constraint_matrix_;
    if(m_ == 4) { // the weights are held (the rows that this makes redundant are dropped)
      std::vector<Eigen::Triplet<double> > t;
      const Eigen::Index rows = cm.rows(), nw = q_.size() / 4;
      Sparse held(rows + nw, q_.size());
      for(Eigen::Index col = 0; col < cm.outerSize(); ++col)
        for(Sparse::InnerIterator it(cm, col); it; ++it)
          t.emplace_back(it.row(), it.col(), it.value());
      for(Eigen::Index w = 0; w < nw; ++w)
        t.emplace_back(rows + w, 4 * w + 3, 1.0);
      held.setFromTriplets(t.begin(), t.end());
      c.conservativeResize(rows + nw);
      for(Eigen::Index w = 0; w < nw; ++w)
        c(rows + w) = q_(4 * w + 3);
      independent_rows(held, c, where);
      cm = held;
    }
    const char* singular = ": the stiffness is singular on the free coordinates or the constraints are redundant"
                           " (fix points or add springs)";
    if(cm.rows() == 0) { // K alone: symmetric, so a Cholesky factorization
      Eigen::SimplicialLDLT<Sparse> ldlt(k);
      const Eigen::VectorXd pivots = ldlt.vectorD();
      if(ldlt.info() != Eigen::Success || pivots.size() == 0 || !(pivots.minCoeff() > 1e-14 * pivots.cwiseAbs().maxCoeff()))
        throw std::runtime_error(std::string(where) + singular);
      const Eigen::VectorXd x = ldlt.solve(f);
      if(!x.allFinite())
        throw std::runtime_error(std::string(where) + singular);
      return x;
    }
    Eigen::SparseLU<Sparse> lu;
    const Sparse kkt = saddle(k, cm);
    lu.compute(kkt);
    Eigen::VectorXd rhs(kkt.rows());
    rhs.head(q_.size()) = f;
    rhs.tail(cm.rows()) = c;
    const Eigen::VectorXd x = lu.info() == Eigen::Success ? Eigen::VectorXd(lu.solve(rhs)) : Eigen::VectorXd();
    if(lu.info() != Eigen::Success || !x.allFinite() || !((kkt * x - rhs).norm() <= 1e-6 * (1 + rhs.norm())))
      throw std::runtime_error(std::string(where) + singular);
    return x.head(q_.size());
  }

  /// @}

private:
  struct Patch
  {
    B_spline_basis bu, bv;
    Eigen::Index offset;
    std::vector<double> rest_weights;
  };
  struct Load
  {
    std::size_t patch;
    double u, v;
    Eigen::Vector3d f;
  };
  struct Spring
  {
    std::size_t patch;
    double u, v;
    Eigen::Vector3d anchor;
    double k;
  };
  struct Constraint
  {
    enum Type { CONTROL_POINT, SURFACE_POINT, JOIN } type = CONTROL_POINT;
    std::size_t a = 0, b = 0, ia = 0;
    double u = 0, v = 0;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double weight = 1;
    Patch_side side_a = Patch_side::U_MIN, side_b = Patch_side::U_MIN;
    bool c1 = false, reversed = false;
  };
  struct Side
  {
    std::size_t patch;
    std::vector<std::size_t> row, inner; // the control points on the side and the next row in
    const B_spline_basis* along;
    double factor; // degree across / knot span at the side
  };
  // The local functions at (u, v): the rational basis R and its derivatives (0: value, 1: u, 2: v,
  // 3: uu, 4: uv, 5: vv), with dynamic weights also the weight columns of J and their derivatives,
  // and s with its derivatives.
  // small buffers: (p + 1) (q + 1) functions fit in place up to bicubic (no allocation per call)
  template <class T>
  using Buffer = boost::container::small_vector<T, 16>;
  struct Local
  {
    Buffer<std::size_t> index;
    std::array<Buffer<double>, 6> R;
    std::array<Buffer<Eigen::Vector3d>, 6> Jw;
    std::array<Eigen::Vector3d, 6> s;
  };

  static void normalize(std::vector<double>& t)
  {
    const double a = t.front(), b = t.back();
    for(double& x : t)
      x = (x - a) / (b - a);
  }
  void check_patch(std::size_t k, const char* where) const
  {
    if(k >= patches_.size())
      internal::throw_invalid_argument(where, "no patch " + std::to_string(k) + " (there are " +
                                                std::to_string(patches_.size()) + ")");
  }
  // a material point (u, v) of patch k: finite and in the domain (to rounding)
  void check_parameters(std::size_t k, double u, double v, const char* where) const
  {
    check_patch(k, where);
    const auto du = patches_[k].bu.domain(), dv = patches_[k].bv.domain();
    const double tu = 1e-12 * (du.second - du.first), tv = 1e-12 * (dv.second - dv.first);
    if(!(u >= du.first - tu && u <= du.second + tu && v >= dv.first - tv && v <= dv.second + tv))
      internal::throw_invalid_argument(where, "the parameters (" + std::to_string(u) + ", " + std::to_string(v) +
                                                ") are not in the domain of patch " + std::to_string(k));
  }
  Eigen::Index dof(std::size_t k, std::size_t c) const { return patches_[k].offset + Eigen::Index(m_ * c); }
  double weight(std::size_t k, std::size_t c) const { return m_ == 4 ? q_(dof(k, c) + 3) : patches_[k].rest_weights[c]; }
  void invalidate()
  {
    assembled_ = false;
    factorized_ = false;
  }
  void invalidate_constraints()
  {
    constraints_built_ = false;
    factorized_ = false;
  }

  Side side(std::size_t k, Patch_side s, const char* where) const
  {
    const Patch& p = patches_[k];
    const std::size_t nu = p.bu.number_of_functions(), nv = p.bv.number_of_functions();
    const bool across_u = s == Patch_side::U_MIN || s == Patch_side::U_MAX, at_min = s == Patch_side::U_MIN || s == Patch_side::V_MIN;
    const B_spline_basis& across = across_u ? p.bu : p.bv;
    const std::vector<double>& t = across.knots();
    const std::size_t deg = std::size_t(across.degree()), n = across.number_of_functions();
    if(across.is_periodic() || n < 2 || deg < 1)
      internal::throw_invalid_argument(where, "a joined side must be a clamped end of degree at least 1");
    bool clamped = true;
    for(std::size_t r = 1; r <= deg; ++r)
      clamped = clamped && (at_min ? t[r] == t[0] : t[t.size() - 1 - r] == t.back());
    if(!clamped)
      internal::throw_invalid_argument(where, "a joined side must be a clamped end (knot multiplicity degree + 1)");
    Side out;
    out.patch = k;
    out.along = across_u ? &p.bv : &p.bu;
    const double h = at_min ? t[deg + 1] - t[deg] : t[n] - t[n - 1];
    out.factor = double(deg) / h;
    const std::size_t m = across_u ? nv : nu;
    for(std::size_t r = 0; r < m; ++r) {
      const std::size_t side_index = at_min ? 0 : n - 1, inner_index = at_min ? 1 : n - 2;
      out.row.push_back(across_u ? side_index + nu * r : r + nu * side_index);
      out.inner.push_back(across_u ? inner_index + nu * r : r + nu * inner_index);
    }
    return out;
  }

  // the local rational basis at (u, v) of patch k with derivatives up to `order` (0, 1 or 2)
  Local local(std::size_t k, double u, double v, int order) const
  {
    const Patch& p = patches_[k];
    thread_local Eigen::MatrixXd Nu, Nv; // kept per thread: no allocation per call
    const std::size_t fu = p.bu.evaluate(u, order, Nu), fv = p.bv.evaluate(v, order, Nv);
    const std::size_t nu = p.bu.number_of_functions(), nv = p.bv.number_of_functions();
    const int terms = order == 0 ? 1 : (order == 1 ? 3 : 6);
    static constexpr int du[6] = {0, 1, 0, 2, 1, 0}, dv[6] = {0, 0, 1, 0, 1, 2};
    const std::size_t L = std::size_t(Nu.cols() * Nv.cols());
    Local l;
    l.index.resize(L);
    std::array<Buffer<double>, 6> N; // the tensor-product B-splines and derivatives
    for(int t = 0; t < terms; ++t) {
      N[std::size_t(t)].resize(L);
      l.R[std::size_t(t)].resize(L);
    }
    std::array<double, 6> W{};
    Buffer<Eigen::Vector3d> P(L);
    Buffer<double> w(L);
    for(Eigen::Index b = 0; b < Nv.cols(); ++b)
      for(Eigen::Index a = 0; a < Nu.cols(); ++a) {
        const std::size_t x = std::size_t(a + Nu.cols() * b);
        const std::size_t i = (fu + std::size_t(a)) % nu, j = (fv + std::size_t(b)) % nv;
        const std::size_t c = i + nu * j;
        l.index[x] = c;
        const Eigen::Index d = dof(k, c);
        P[x] = q_.segment<3>(d);
        w[x] = weight(k, c);
        for(int t = 0; t < terms; ++t) {
          const double n = Nu(du[t], a) * Nv(dv[t], b);
          N[std::size_t(t)][x] = n;
          W[std::size_t(t)] += w[x] * n;
        }
      }
    // phi = N / W and its derivatives by the quotient rule; R = w phi
    std::array<Buffer<double>, 6> phi;
    for(int t = 0; t < terms; ++t)
      phi[std::size_t(t)].resize(L);
    const double W0 = W[0];
    for(std::size_t x = 0; x < L; ++x) {
      const double f = N[0][x] / W0;
      phi[0][x] = f;
      if(terms > 1) {
        phi[1][x] = (N[1][x] - f * W[1]) / W0;
        phi[2][x] = (N[2][x] - f * W[2]) / W0;
      }
      if(terms > 3) {
        phi[3][x] = (N[3][x] - 2 * phi[1][x] * W[1] - f * W[3]) / W0;
        phi[4][x] = (N[4][x] - phi[1][x] * W[2] - phi[2][x] * W[1] - f * W[4]) / W0;
        phi[5][x] = (N[5][x] - 2 * phi[2][x] * W[2] - f * W[5]) / W0;
      }
      for(int t = 0; t < terms; ++t)
        l.R[std::size_t(t)][x] = w[x] * phi[std::size_t(t)][x];
    }
    // s and its derivatives: s = sum R p
    for(int t = 0; t < terms; ++t) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for(std::size_t x = 0; x < L; ++x)
        s += l.R[std::size_t(t)][x] * P[x];
      l.s[std::size_t(t)] = s;
    }
    for(int t = terms; t < 6; ++t)
      l.s[std::size_t(t)].setZero();
    if(m_ == 4) {
      // the weight columns (p - s) phi and their derivatives
      for(int t = 0; t < terms; ++t)
        l.Jw[std::size_t(t)].resize(L);
      const auto& s = l.s;
      for(std::size_t x = 0; x < L; ++x) {
        const Eigen::Vector3d r = P[x] - s[0];
        l.Jw[0][x] = r * phi[0][x];
        if(terms > 1) {
          l.Jw[1][x] = r * phi[1][x] - s[1] * phi[0][x];
          l.Jw[2][x] = r * phi[2][x] - s[2] * phi[0][x];
        }
        if(terms > 3) {
          l.Jw[3][x] = r * phi[3][x] - 2 * s[1] * phi[1][x] - s[3] * phi[0][x];
          l.Jw[4][x] = r * phi[4][x] - s[1] * phi[2][x] - s[2] * phi[1][x] - s[4] * phi[0][x];
          l.Jw[5][x] = r * phi[5][x] - 2 * s[2] * phi[2][x] - s[5] * phi[0][x];
        }
      }
    }
    return l;
  }

  // adds c * J_t^T T J_t (the derivative t of J at l; T the identity or a symmetric tensor) to the
  // element matrix e over l's functions
  void add_jtj(const Local& l, int t, double c, Eigen::MatrixXd& e, const Eigen::Matrix3d* T = nullptr) const
  {
    const std::size_t L = l.index.size();
    const auto& R = l.R[std::size_t(t)];
    for(std::size_t a = 0; a < L; ++a)
      for(std::size_t b = 0; b < L; ++b) {
        const double rr = c * R[a] * R[b];
        if(T)
          e.block<3, 3>(Eigen::Index(m_ * a), Eigen::Index(m_ * b)) += rr * *T;
        else
          for(int x = 0; x < 3; ++x)
            e(Eigen::Index(m_ * a) + x, Eigen::Index(m_ * b) + x) += rr;
      }
    if(m_ == 4) {
      const auto& Jw = l.Jw[std::size_t(t)];
      for(std::size_t a = 0; a < L; ++a)
        for(std::size_t b = 0; b < L; ++b) {
          const Eigen::Vector3d tw = T ? Eigen::Vector3d(*T * Jw[b]) : Jw[b];
          const Eigen::Vector3d pw = c * R[a] * tw;
          for(int x = 0; x < 3; ++x) {
            e(Eigen::Index(4 * a) + x, Eigen::Index(4 * b) + 3) += pw(x);
            e(Eigen::Index(4 * b) + 3, Eigen::Index(4 * a) + x) += pw(x);
          }
          e(Eigen::Index(4 * a) + 3, Eigen::Index(4 * b) + 3) += c * Jw[a].dot(tw);
        }
    }
  }
  template <class Index>
  void scatter(std::size_t k, const Index& index, const Eigen::MatrixXd& e,
               std::vector<Eigen::Triplet<double> >& t) const
  {
    const std::size_t L = index.size();
    for(std::size_t a = 0; a < L; ++a)
      for(std::size_t b = 0; b < L; ++b) {
        const Eigen::Index da = dof(k, index[a]), db = dof(k, index[b]);
        for(int x = 0; x < int(m_); ++x)
          for(int y = 0; y < int(m_); ++y) {
            const double val = e(Eigen::Index(m_ * a) + x, Eigen::Index(m_ * b) + y);
            if(val != 0)
              t.emplace_back(da + x, db + y, val);
          }
      }
  }

  // the quadrature points of patch k: (u, v, weight times the span's area)
  template <class F>
  void for_each_quadrature_point(std::size_t k, const F& f) const
  {
    const Patch& p = patches_[k];
    std::vector<double> xu, wu, xv, wv;
    internal::gauss_legendre(prm_.quadrature_points > 0 ? prm_.quadrature_points : p.bu.degree() + 1, xu, wu);
    internal::gauss_legendre(prm_.quadrature_points > 0 ? prm_.quadrature_points : p.bv.degree() + 1, xv, wv);
    const auto spans = [](const B_spline_basis& b) {
      std::vector<std::pair<double, double> > s;
      const auto d = b.domain();
      const auto& t = b.knots();
      for(std::size_t i = 0; i + 1 < t.size(); ++i)
        if(t[i + 1] > t[i] && t[i] >= d.first && t[i + 1] <= d.second)
          s.emplace_back(t[i], t[i + 1]);
      return s;
    };
    for(const auto& sv : spans(p.bv))
      for(const auto& su : spans(p.bu)) {
        const double hu = 0.5 * (su.second - su.first), hv = 0.5 * (sv.second - sv.first);
        for(std::size_t b = 0; b < xv.size(); ++b)
          for(std::size_t a = 0; a < xu.size(); ++a)
            f(su.first + hu * (xu[a] + 1), sv.first + hv * (xv[b] + 1), wu[a] * wv[b] * hu * hv);
      }
  }

  void assemble()
  {
    if(!assembled_) {
      const Eigen::Index n = q_.size();
      std::vector<Eigen::Triplet<double> > tm, tk;
      const double cs[6] = {0, prm_.stretching_u, prm_.stretching_v, prm_.bending_uu, prm_.bending_uv, prm_.bending_vv};
      const bool bending = cs[3] > 0 || cs[4] > 0 || cs[5] > 0;
      const double inertia = m_ == 4 ? prm_.weight_inertia * prm_.mass_density * scale2() : 0.;
      for(std::size_t k = 0; k < patches_.size(); ++k) {
        Eigen::MatrixXd em, ek;
        bool open = false; // an element is being summed
        Local last;
        // one element matrix per knot span (its quadrature points share their local functions)
        auto flush = [&] {
          if(open) {
            scatter(k, last.index, em, tm);
            scatter(k, last.index, ek, tk);
          }
        };
        for_each_quadrature_point(k, [&](double u, double v, double jw) {
          Local l = local(k, u, v, bending ? 2 : 1);
          if(!open || l.index != last.index) {
            flush();
            const Eigen::Index size = Eigen::Index(m_ * l.index.size());
            em = Eigen::MatrixXd::Zero(size, size);
            ek = Eigen::MatrixXd::Zero(size, size);
            open = true;
          }
          add_jtj(l, 0, prm_.mass_density * jw, em);
          if(m_ == 4) // the weights' extra inertia: weight_inertia mu size^2 int phi_a phi_b (phi = N / W = R / w)
            for(std::size_t a = 0; a < l.index.size(); ++a)
              for(std::size_t b = 0; b < l.index.size(); ++b)
                em(Eigen::Index(4 * a + 3), Eigen::Index(4 * b + 3)) += inertia * jw * l.R[0][a] * l.R[0][b] /
                                                                        (weight(k, l.index[a]) * weight(k, l.index[b]));
          for(int t = 1; t < (bending ? 6 : 3); ++t)
            if(cs[t] > 0)
              add_jtj(l, t, cs[t] * jw, ek);
          last = std::move(l);
        });
        flush();
      }
      mass_.resize(n, n);
      mass_.setFromTriplets(tm.begin(), tm.end());
      stiffness_.resize(n, n);
      stiffness_.setFromTriplets(tk.begin(), tk.end());
      assembled_ = true;
      factorized_ = false;
      if(m_ == 4)
        constraints_built_ = false;
    }
    if(!constraints_built_)
      build_constraints();
  }

  // the squared size of the control net (the unit of the weights' extra inertia)
  double scale2() const
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for(Eigen::Index d = 0; d < q_.size(); d += Eigen::Index(m_)) {
      lo = lo.cwiseMin(q_.segment<3>(d));
      hi = hi.cwiseMax(q_.segment<3>(d));
    }
    return (std::max)((hi - lo).squaredNorm(), 1e-300);
  }

  void build_constraints()
  {
    std::vector<Eigen::Triplet<double> > t;
    std::vector<double> values;
    auto row = [&]() { return Eigen::Index(values.size()); };
    for(const Constraint& c : constraints_) {
      if(c.type == Constraint::CONTROL_POINT) {
        const Eigen::Index d = dof(c.a, c.ia);
        for(int x = 0; x < 3; ++x) {
          t.emplace_back(row(), d + x, 1.0);
          values.push_back(c.target(x));
        }
        if(m_ == 4) {
          t.emplace_back(row(), d + 3, 1.0);
          values.push_back(c.weight);
        }
      } else if(c.type == Constraint::SURFACE_POINT) {
        const Local l = local(c.a, c.u, c.v, 0);
        for(int x = 0; x < 3; ++x) {
          const Eigen::Index r = row();
          for(std::size_t a = 0; a < l.index.size(); ++a) {
            const Eigen::Index d = dof(c.a, l.index[a]);
            t.emplace_back(r, d + x, l.R[0][a]);
            if(m_ == 4)
              t.emplace_back(r, d + 3, l.Jw[0][a](x));
          }
          values.push_back(c.target(x));
        }
      } else {
        const Side sa = side(c.a, c.side_a, "Dynamic_nurbs_3::join"), sb = side(c.b, c.side_b, "Dynamic_nurbs_3::join");
        const std::size_t n = sa.row.size();
        for(std::size_t r = 0; r < n; ++r) {
          const std::size_t rb = c.reversed ? n - 1 - r : r;
          const Eigen::Index da = dof(c.a, sa.row[r]), db = dof(c.b, sb.row[rb]);
          for(int x = 0; x < int(m_); ++x) {
            t.emplace_back(row(), da + x, 1.0);
            t.emplace_back(row(), db + x, -1.0);
            values.push_back(0);
          }
          if(c.c1) {
            const Eigen::Index ia = dof(c.a, sa.inner[r]), ib = dof(c.b, sb.inner[rb]);
            for(int x = 0; x < 3; ++x) {
              // fa (a_side - a_inner) - fb (b_inner - b_side) = 0
              t.emplace_back(row(), da + x, sa.factor);
              t.emplace_back(row(), ia + x, -sa.factor);
              t.emplace_back(row(), ib + x, -sb.factor);
              t.emplace_back(row(), db + x, sb.factor);
              values.push_back(0);
            }
          }
        }
      }
    }
    constraint_matrix_.resize(Eigen::Index(values.size()), q_.size());
    constraint_matrix_.setFromTriplets(t.begin(), t.end());
    constraint_values_ = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
    independent_rows(constraint_matrix_, constraint_values_, "Dynamic_nurbs_3");
    constraints_built_ = true;
    factorized_ = false;
  }

  // Keeps a set of linearly independent rows of C p = c (a point fixed twice, the corner that
  // three joined patches share, ... give dependent rows, which would make the saddle-point system
  // singular); throws if a dropped row contradicts the kept ones.
  static void independent_rows(Sparse& C, Eigen::VectorXd& c, const char* where)
  {
    if(C.rows() == 0)
      return;
    // only the columns that the constraints touch
    std::vector<Eigen::Index> cols;
    std::vector<Eigen::Index> map(std::size_t(C.cols()), -1);
    for(Eigen::Index col = 0; col < C.outerSize(); ++col)
      for(Sparse::InnerIterator it(C, col); it; ++it)
        if(map[std::size_t(it.col())] < 0) {
          map[std::size_t(it.col())] = Eigen::Index(cols.size());
          cols.push_back(it.col());
        }
    Eigen::MatrixXd ct = Eigen::MatrixXd::Zero(Eigen::Index(cols.size()), C.rows()); // C^T on those columns
    for(Eigen::Index col = 0; col < C.outerSize(); ++col)
      for(Sparse::InnerIterator it(C, col); it; ++it)
        ct(map[std::size_t(it.col())], it.row()) = it.value();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(ct);
    qr.setThreshold(1e-10);
    const Eigen::Index rank = qr.rank();
    if(rank == C.rows())
      return;
    std::vector<Eigen::Index> kept(qr.colsPermutation().indices().data(), qr.colsPermutation().indices().data() + rank);
    std::sort(kept.begin(), kept.end());
    // the dropped rows must follow from the kept ones: a least-squares solution of all rows fits them all
    const Eigen::VectorXd x = Eigen::MatrixXd(ct.transpose()).completeOrthogonalDecomposition().solve(c);
    const Eigen::VectorXd residual = ct.transpose() * x - c;
    if(!(residual.cwiseAbs().maxCoeff() <= 1e-9 * (1 + c.cwiseAbs().maxCoeff() + x.cwiseAbs().maxCoeff())))
      throw std::runtime_error(std::string(where) + ": the constraints contradict each other");
    std::vector<Eigen::Index> row_of(std::size_t(C.rows()), -1);
    for(std::size_t r = 0; r < kept.size(); ++r)
      row_of[std::size_t(kept[r])] = Eigen::Index(r);
    std::vector<Eigen::Triplet<double> > t;
    for(Eigen::Index col = 0; col < C.outerSize(); ++col)
      for(Sparse::InnerIterator it(C, col); it; ++it)
        if(row_of[std::size_t(it.row())] >= 0)
          t.emplace_back(row_of[std::size_t(it.row())], it.col(), it.value());
    Sparse reduced(rank, C.cols());
    reduced.setFromTriplets(t.begin(), t.end());
    Eigen::VectorXd values(rank);
    for(std::size_t r = 0; r < kept.size(); ++r)
      values(Eigen::Index(r)) = c(kept[r]);
    C = std::move(reduced);
    c = std::move(values);
  }

  static Sparse saddle(const Sparse& s, const Sparse& c)
  {
    const Eigen::Index n = s.rows(), r = c.rows();
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(std::size_t(s.nonZeros() + 2 * c.nonZeros()));
    for(Eigen::Index col = 0; col < s.outerSize(); ++col)
      for(Sparse::InnerIterator it(s, col); it; ++it)
        t.emplace_back(it.row(), it.col(), it.value());
    for(Eigen::Index col = 0; col < c.outerSize(); ++col)
      for(Sparse::InnerIterator it(c, col); it; ++it) {
        t.emplace_back(n + it.row(), it.col(), it.value());
        t.emplace_back(it.col(), n + it.row(), it.value());
      }
    Sparse kkt(n + r, n + r);
    kkt.setFromTriplets(t.begin(), t.end());
    return kkt;
  }

  void factorize(const Sparse& s, const char* where)
  {
    if(constraint_matrix_.rows() == 0) { // S alone is symmetric positive definite
      auto ldlt = std::make_shared<Eigen::SimplicialLDLT<Sparse> >(s);
      if(ldlt->info() != Eigen::Success)
        throw std::runtime_error(std::string(where) + ": the system could not be factorized");
      ldlt_ = std::move(ldlt);
      lu_.reset();
      factorized_ = true;
      return;
    }
    const Sparse kkt = saddle(s, constraint_matrix_);
    auto lu = std::make_shared<Eigen::SparseLU<Sparse> >();
    lu->analyzePattern(kkt);
    lu->factorize(kkt);
    if(lu->info() != Eigen::Success)
      throw std::runtime_error(std::string(where) +
                               ": the system could not be factorized (redundant or contradictory constraints?)");
    lu_ = std::move(lu);
    ldlt_.reset();
    factorized_ = true;
  }

  // the generalized external forces and the springs' stiffness
  void external_forces(Eigen::VectorXd& f, Sparse& ks) const
  {
    const Eigen::Index n = q_.size();
    f = Eigen::VectorXd::Zero(n);
    auto add_force = [&](std::size_t k, const Local& l, const Eigen::Vector3d& force) {
      for(std::size_t a = 0; a < l.index.size(); ++a) {
        const Eigen::Index d = dof(k, l.index[a]);
        f.segment<3>(d) += l.R[0][a] * force;
        if(m_ == 4)
          f(d + 3) += l.Jw[0][a].dot(force);
      }
    };
    if(field_) {
      for(std::size_t k = 0; k < patches_.size(); ++k)
        for_each_quadrature_point(k, [&](double u, double v, double jw) {
          const Local l = local(k, u, v, 1);
          Eigen::Vector3d nrm = l.s[1].cross(l.s[2]);
          if(nrm.norm() > 0)
            nrm.normalize();
          const Vector_3 fv = field_(Point_3(l.s[0].x(), l.s[0].y(), l.s[0].z()), Vector_3(nrm.x(), nrm.y(), nrm.z()));
          add_force(k, l, jw * internal::to_eigen(fv));
        });
    }
    for(const Load& load : loads_)
      add_force(load.patch, local(load.patch, load.u, load.v, 0), load.f);
    // the springs' stiffness is summed per knot span (the springs in a span share their functions)
    // before it goes to the sparse matrix
    struct Element
    {
      std::size_t patch;
      Buffer<std::size_t> index;
      Eigen::MatrixXd e;
    };
    std::map<std::pair<std::size_t, std::size_t>, Element> elements;
    // a spring T (anchor - s): the force J^T T anchor, the stiffness J^T T J
    auto add_spring_at = [&](std::size_t k, double u, double v, const Eigen::Vector3d& anchor, double stiffness, double ratio) {
      const Local l = local(k, u, v, ratio < 1 ? 1 : 0);
      auto found = elements.find({k, l.index[0]});
      if(found == elements.end()) {
        const Eigen::Index size = Eigen::Index(m_ * l.index.size());
        found = elements.emplace(std::make_pair(k, l.index[0]), Element{k, l.index, Eigen::MatrixXd::Zero(size, size)}).first;
      }
      Eigen::MatrixXd& e = found->second.e;
      Eigen::Vector3d nrm = l.s[1].cross(l.s[2]);
      if(ratio < 1 && nrm.norm() > 0) {
        nrm.normalize();
        const Eigen::Matrix3d T = stiffness * (ratio * Eigen::Matrix3d::Identity() + (1 - ratio) * nrm * nrm.transpose());
        add_force(k, l, T * anchor);
        add_jtj(l, 0, 1.0, e, &T);
      } else {
        add_force(k, l, stiffness * anchor);
        add_jtj(l, 0, stiffness, e);
      }
    };
    for(const Spring& s : springs_)
      add_spring_at(s.patch, s.u, s.v, s.anchor, s.k, 1.0);
    // a closest point on the border of the domain is not a foot point (the data point lies beyond the
    // border): there the whole distance counts, so the spring is isotropic
    for(std::size_t i = 0; i < data_.size(); ++i) {
      const Data_location& at = data_at_[i];
      const Patch& p = patches_[at.patch];
      const auto du = p.bu.domain(), dv = p.bv.domain();
      const bool border = (!p.bu.is_periodic() && (at.u <= du.first || at.u >= du.second)) ||
                          (!p.bv.is_periodic() && (at.v <= dv.first || at.v >= dv.second));
      add_spring_at(at.patch, at.u, at.v, data_[i], data_stiffness_, border ? 1. : data_ratio_);
    }
    std::vector<Eigen::Triplet<double> > t;
    for(const auto& element : elements)
      scatter(element.second.patch, element.second.index, element.second.e, t);
    ks.resize(n, n);
    ks.setFromTriplets(t.begin(), t.end());
  }

  // the closest point of patch k to x by Newton's method from (u, v); returns the squared distance
  double project(std::size_t k, const Eigen::Vector3d& x, double& u, double& v) const
  {
    const Patch& p = patches_[k];
    const auto du = p.bu.domain(), dv = p.bv.domain();
    auto wrap = [](double t, const std::pair<double, double>& d, bool periodic) {
      if(!periodic)
        return std::clamp(t, d.first, d.second);
      const double len = d.second - d.first;
      t = std::fmod(t - d.first, len);
      return d.first + (t < 0 ? t + len : t);
    };
    double best = HUGE_VAL;
    for(int it = 0; it < 20; ++it) {
      const Local l = local(k, u, v, 2);
      const Eigen::Vector3d r = l.s[0] - x;
      best = r.squaredNorm();
      const double g0 = l.s[1].dot(r), g1 = l.s[2].dot(r);
      // at a foot point the residual is normal to the surface (to rounding)
      const double rn = std::sqrt(best);
      if(std::abs(g0) <= 1e-13 * l.s[1].norm() * rn && std::abs(g1) <= 1e-13 * l.s[2].norm() * rn)
        break;
      double h00 = l.s[1].squaredNorm() + l.s[3].dot(r), h01 = l.s[1].dot(l.s[2]) + l.s[4].dot(r),
             h11 = l.s[2].squaredNorm() + l.s[5].dot(r);
      double det = h00 * h11 - h01 * h01;
      if(!(h00 > 0 && det > 0)) { // Gauss-Newton where the Hessian is not definite
        h00 = l.s[1].squaredNorm();
        h01 = l.s[1].dot(l.s[2]);
        h11 = l.s[2].squaredNorm();
        det = h00 * h11 - h01 * h01;
        if(!(det > 0))
          break;
      }
      const double su = -(h11 * g0 - h01 * g1) / det, sv = -(h00 * g1 - h01 * g0) / det;
      // a step that does not decrease the distance is halved
      double step = 1;
      bool moved = false;
      for(int h = 0; h < 8; ++h) {
        const double nu = wrap(u + step * su, du, p.bu.is_periodic()), nv = wrap(v + step * sv, dv, p.bv.is_periodic());
        const Local m = local(k, nu, nv, 0);
        const double d2 = (m.s[0] - x).squaredNorm();
        if(d2 <= best) {
          moved = std::abs(nu - u) + std::abs(nv - v) > 1e-15 * (1 + std::abs(u) + std::abs(v));
          u = nu;
          v = nv;
          best = d2;
          break;
        }
        step *= 0.5;
      }
      if(!moved)
        break;
    }
    return best;
  }

  void locate_data()
  {
    // a grid of samples per patch starts the first search; later searches start where the last ended
    if(!data_located_) {
      for(std::size_t i = 0; i < data_.size(); ++i)
        data_at_[i].patch = std::size_t(-1);
      std::vector<double> best(data_.size(), HUGE_VAL);
      for(std::size_t k = 0; k < patches_.size(); ++k) {
        const Patch& p = patches_[k];
        const std::size_t ru = 4 * p.bu.number_of_functions(), rv = 4 * p.bv.number_of_functions();
        const auto du = p.bu.domain(), dv = p.bv.domain();
        std::vector<std::array<double, 5> > samples;
        for(std::size_t j = 0; j <= rv; ++j)
          for(std::size_t i = 0; i <= ru; ++i) {
            const double u = du.first + (du.second - du.first) * double(i) / double(ru);
            const double v = dv.first + (dv.second - dv.first) * double(j) / double(rv);
            const Local l = local(k, u, v, 0);
            samples.push_back({l.s[0].x(), l.s[0].y(), l.s[0].z(), u, v});
          }
        for(std::size_t i = 0; i < data_.size(); ++i)
          for(const auto& s : samples) {
            const double d2 = (Eigen::Vector3d(s[0], s[1], s[2]) - data_[i]).squaredNorm();
            if(d2 < best[i]) {
              best[i] = d2;
              data_at_[i] = Data_location{k, s[3], s[4]};
            }
          }
      }
      data_located_ = true;
    }
    for(std::size_t i = 0; i < data_.size(); ++i) {
      Data_location& at = data_at_[i];
      double u = at.u, v = at.v;
      project(at.patch, data_[i], u, v);
      at.u = u;
      at.v = v;
    }
  }

  Dynamic_nurbs_parameters prm_;
  std::size_t m_ = 3;
  std::vector<Patch> patches_;
  Eigen::VectorXd q_, v_;
  Sparse mass_, stiffness_, constraint_matrix_;
  Eigen::VectorXd constraint_values_;
  // the factorization of the step's system, shared by copies until one factorizes again
  std::shared_ptr<Eigen::SparseLU<Sparse> > lu_;
  std::shared_ptr<Eigen::SimplicialLDLT<Sparse> > ldlt_;
  bool assembled_ = false, factorized_ = false, constraints_built_ = false, springs_changed_ = true;
  Force_field field_;
  std::vector<Load> loads_;
  std::vector<Spring> springs_;
  std::vector<Constraint> constraints_;
  std::vector<Eigen::Vector3d> data_;
  std::vector<Data_location> data_at_;
  double data_stiffness_ = 0, data_ratio_ = 1;
  bool data_located_ = false;
  Lagrangian_dynamics_status status_;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  The options of `fit_dynamic_nurbs()`.
*/
struct Dynamic_nurbs_fitting_parameters
{
  /// The weight of the patch's stretching energy against the data springs, per data point (`>= 0`):
  /// `alpha_u = alpha_v = smoothing * number of points` with springs of stiffness 1. A small value
  /// only regularizes where the data leave control points undetermined.
  double smoothing = 1e-9;
  /// The weight of the bending energy, likewise (`>= 0`).
  double bending = 0;
  /// The tangential stiffness of the data springs relative to their normal stiffness, in `(0, 1]`
  /// (see `Dynamic_nurbs_3::set_data_points()`): 1 is the plain point-to-point springs, small values
  /// converge faster.
  double tangential_ratio = 0.01;
  /// The most iterations (closest points, then the rest state).
  std::size_t maximum_number_of_iterations = 200;
  /// The fit stops when no control point moves by more than this times the size of the data (`>= 0`).
  double tolerance = 1e-9;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  What `fit_dynamic_nurbs()` returns.
*/
template <class GeomTraits>
struct Dynamic_nurbs_fit_result
{
  Tensor_product_surface_3<GeomTraits> surface; ///< the fitted patch
  std::size_t iterations = 0;                    ///< iterations done
  double rms_distance = 0;                       ///< the root mean square distance of the points to the patch
  double max_distance = 0;                       ///< the largest distance of a point to the patch
  bool converged = false;                        ///< the control points stopped moving within the tolerance
  bool cancelled = false;                        ///< the visitor stopped the fit
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  Fits the D-NURBS patch `initial` (its bases and weights are kept, its control points move) to
  `points`: every point pulls on its closest point of the patch with a spring (the data forces of
  `Dynamic_nurbs_3::set_data_points()`); each iteration finds the closest points again, then takes
  the rest state of the dynamics under those springs (`Dynamic_nurbs_3::static_solution()`: the
  damped motion would settle there). With plain springs (`tangential_ratio` 1) the rest state for
  fixed closest points is the linear least-squares fit `min sum |s(u_k, v_k) - x_k|^2 + E(s)` (`E`
  the small `smoothing` energy): a least-squares fit with parameter correction. The springs are
  softer across the normal (the point-to-plane distance, which converges much faster), their
  tangential ratio set as in Levenberg-Marquardt: divided by 10 after an iteration that lowers the
  mean squared distance, multiplied by 10 (and the iteration undone) after one that does not; the
  fit stops when the control points stop moving or even plain springs do not lower the distance.
  On points of a NURBS with the same bases and weights it finds the surface (the distances vanish);
  the control points themselves are determined only as far as the points determine them (sliding a
  surface within itself is cheap).

  After each iteration the visitor (a model of `Visitor`) sees a `Step_report` (phase `"fitting"`,
  `energy` the mean squared distance of the points to the patch, `active` the number of points);
  returning `false` stops the fit there.

  \tparam PointRange a range of `GeomTraits::Point_3`
  \throws std::invalid_argument if there are fewer points than control points, a point is not
  finite, or an option is out of range.
  \throws std::runtime_error if the data leave the control points undetermined and `smoothing` is 0.
*/
template <class PointRange, class GeomTraits, class Visitor = Default_visitor>
Dynamic_nurbs_fit_result<GeomTraits> fit_dynamic_nurbs(const PointRange& points, const Tensor_product_surface_3<GeomTraits>& initial,
                                                       const Dynamic_nurbs_fitting_parameters& options = Dynamic_nurbs_fitting_parameters(),
                                                       Visitor&& visitor = Visitor())
{
  constexpr const char* where = "fit_dynamic_nurbs";
  internal::check_non_negative(options.smoothing, where, "smoothing");
  internal::check_non_negative(options.bending, where, "bending");
  internal::check_non_negative(options.tolerance, where, "tolerance");
  std::size_t n = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for(const auto& p : points) {
    if(!internal::is_finite_point_3(p))
      internal::throw_invalid_argument(where, "point " + std::to_string(n) + " is not finite");
    const Eigen::Vector3d x(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    ++n;
  }
  const std::size_t controls = initial.basis_u().number_of_functions() * initial.basis_v().number_of_functions();
  if(n < controls)
    internal::throw_invalid_argument(where, "the patch has " + std::to_string(controls) + " control points but there are only " +
                                              std::to_string(n) + " points");
  Dynamic_nurbs_parameters prm;
  prm.stretching_u = prm.stretching_v = options.smoothing * double(n);
  prm.bending_uu = prm.bending_vv = options.bending * double(n);
  prm.bending_uv = 2 * options.bending * double(n);
  Dynamic_nurbs_3<GeomTraits> model(initial, prm);
  model.set_data_points(points, 1.0, options.tangential_ratio);
  const double size = (hi - lo).norm();
  Dynamic_nurbs_fit_result<GeomTraits> result{initial, 0, 0, 0, false, false};
  auto mean_square = [&] {
    double sum = 0;
    for(double d : model.data_squared_distances())
      sum += d;
    return sum / double(n);
  };
  // Levenberg-Marquardt on the tangential ratio: an iteration that lowers the distances is kept and
  // lets the closest points slide more freely next time (towards the Gauss-Newton step of the
  // point-to-plane distance); one that does not is undone and the ratio raised
  double ratio = options.tangential_ratio;
  model.update_closest_points();
  double error = mean_square();
  Step_report report;
  report.maximum_iterations = options.maximum_number_of_iterations;
  report.active = n;
  report.phase = "fitting";
  const auto visit = [&] { // after each iteration; false when the visitor stops the fit
    report.iteration = result.iterations;
    report.energy = error;
    result.cancelled = !internal::visit_step(visitor, report);
    return !result.cancelled;
  };
  for(std::size_t it = 0; it < options.maximum_number_of_iterations && !result.converged; ++it) {
    result.iterations = it + 1;
    model.set_data_tangential_ratio(ratio);
    const Eigen::VectorXd before = model.generalized_coordinates();
    const auto located = model.data_locations();
    Eigen::VectorXd p;
    try {
      p = model.static_solution();
    } catch(const std::runtime_error&) {
      if(ratio >= 1)
        throw;
      ratio = (std::min)(1., 10 * ratio);
      if(!visit())
        break;
      continue;
    }
    model.set_generalized_coordinates(p);
    model.update_closest_points();
    const double e = mean_square();
    const double change = (p - before).cwiseAbs().maxCoeff();
    if(e <= error) {
      error = e;
      ratio = (std::max)(1e-8, 0.1 * ratio);
      result.converged = change <= options.tolerance * size || std::sqrt(e) <= 1e-15 * size;
    } else {
      model.set_generalized_coordinates(before);
      model.set_data_locations(located);
      if(ratio >= 1) { // even the plain springs do not lower the distances: a (local) minimum
        visit();
        break;
      }
      ratio = (std::min)(1., 10 * ratio);
    }
    if(!visit())
      break;
  }
  internal::visit_finish(visitor, report);
  const std::vector<double> d2 = model.data_squared_distances();
  double sum = 0, worst = 0;
  for(double d : d2) {
    sum += d;
    worst = (std::max)(worst, d);
  }
  result.surface = model.surface();
  result.rms_distance = std::sqrt(sum / double(d2.size()));
  result.max_distance = std::sqrt(worst);
  return result;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
