// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_PROBABILISTIC_FITTING_H
#define CGAL_DEFORMABLE_SURFACE_PROBABILISTIC_FITTING_H

/// \file probabilistic_fitting.h
/// Probabilistic deformable models: maximum a posteriori fitting of shape parameters under a Gibbs
/// prior and a Gaussian sensor model, with the posterior covariance (`map_fit()`); a Kalman filter
/// over shape parameters for tracking (`Kalman_filter`); and models of `ProbabilisticModel` for a
/// disc in an image, a closed or open contour with the snake's internal energy, and a D-NURBS patch.
///
/// The header needs Eigen's dense module only: the adapters of the package's models
/// (`Contour_model_2::from_snake()`, `Dynamic_nurbs_model_3`) are templates over the model's type
/// and use only what that type's own header provides.

#include <DeformableSurface/internal/checks.h>

#include <CGAL/double.h> // CGAL::to_double(double), which internal/checks.h uses, for users who include no kernel
#include <CGAL/number_utils.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_finite_vector(const Eigen::VectorXd& v, const char* where, const std::string& what)
{
  for(Eigen::Index i = 0; i < v.size(); ++i)
    if(!std::isfinite(v(i)))
      throw_invalid_argument(where, what + ": entry " + std::to_string(i) + " is not finite");
}

// the regularized lower incomplete gamma function P(a, x) (series below a + 1, Lentz's continued
// fraction above)
inline double regularized_gamma_p(double a, double x)
{
  if(x <= 0)
    return 0;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if(x < a + 1) {
    double term = 1 / a, sum = term;
    for(int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if(std::abs(term) < 1e-17 * std::abs(sum))
        break;
    }
    return sum * std::exp(log_prefix);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for(int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2;
    d = an * d + b;
    if(std::abs(d) < tiny)
      d = tiny;
    c = b + an / c;
    if(std::abs(c) < tiny)
      c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if(std::abs(delta - 1) < 1e-16)
      break;
  }
  return 1 - std::exp(log_prefix) * h;
}

// solves the symmetric positive semi-definite system h x = b by its eigen-decomposition; throws
// std::runtime_error naming the parameter of a null direction when h is singular
inline void check_hessian(const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eigen, const char* where)
{
  if(eigen.info() != Eigen::Success)
    throw std::runtime_error(std::string(where) + ": the eigen-decomposition of the Gauss-Newton Hessian failed");
  const Eigen::VectorXd& l = eigen.eigenvalues();
  const double largest = l.size() ? l.cwiseAbs().maxCoeff() : 0.;
  if(l.size() && !(l(0) > 1e-12 * largest && largest > 0)) {
    Eigen::Index k = 0;
    eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&k);
    std::ostringstream os;
    os << where << ": the Gauss-Newton Hessian is singular (smallest eigenvalue " << l(0) << ", largest " << largest
       << "): parameter " << k << " is determined by neither the data nor the prior";
    throw std::runtime_error(os.str());
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A Gaussian (Gibbs) prior on shape parameters: `S0(u) = 1/2 (u - u0)^T A (u - u0)`, `p(u) ~ exp(-lambda S0(u))`
  with the prior weight `lambda` of `map_fit()`. The precision `A` is symmetric positive
  semi-definite: directions in its null space (a snake's translations, a D-NURBS's rigid motions)
  are left to the data. The default prior has no parameters and no energy: it stands for "no prior"
  whatever the number of parameters.
*/
class Gaussian_prior
{
public:
  /// No prior: `S0 = 0`.
  Gaussian_prior() = default;

  /*!
    The prior of mean `mean` and precision `precision`.
    \throws std::invalid_argument on a size mismatch, a non-finite entry, an asymmetric precision or
    one with a negative eigenvalue.
  */
  Gaussian_prior(const Eigen::VectorXd& mean, const Eigen::MatrixXd& precision) : mean_(mean), precision_(precision)
  {
    constexpr const char* where = "Gaussian_prior";
    if(precision.rows() != mean.size() || precision.cols() != mean.size())
      internal::throw_invalid_argument(where, "the precision must be " + std::to_string(mean.size()) + " x " +
                                                std::to_string(mean.size()) + " (got " + std::to_string(precision.rows()) +
                                                " x " + std::to_string(precision.cols()) + ")");
    internal::check_finite_vector(mean, where, "the mean");
    if(!precision.allFinite())
      internal::throw_invalid_argument(where, "an entry of the precision is not finite");
    const double scale = precision.size() ? precision.cwiseAbs().maxCoeff() : 0.;
    if((precision - precision.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + scale))
      internal::throw_invalid_argument(where, "the precision is not symmetric");
    if(mean.size()) {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(precision, Eigen::EigenvaluesOnly);
      if(eigen.eigenvalues()(0) < -1e-10 * (1 + scale))
        internal::throw_invalid_argument(where, "the precision is not positive semi-definite");
    }
  }

  /// The prior `1/2 a |u - mean|^2` (`a >= 0`).
  static Gaussian_prior isotropic(const Eigen::VectorXd& mean, double a)
  {
    internal::check_non_negative(a, "Gaussian_prior::isotropic", "a");
    return Gaussian_prior(mean, a * Eigen::MatrixXd::Identity(mean.size(), mean.size()));
  }

  /// Whether this is "no prior".
  bool is_empty() const { return mean_.size() == 0; }
  /// The mean `u0`.
  const Eigen::VectorXd& mean() const { return mean_; }
  /// The precision `A`.
  const Eigen::MatrixXd& precision() const { return precision_; }

  /// Moves the mean (the rest shape). \throws std::invalid_argument on a size mismatch or a non-finite entry.
  void set_mean(const Eigen::VectorXd& mean)
  {
    if(mean.size() != mean_.size())
      internal::throw_invalid_argument("Gaussian_prior::set_mean", "expected " + std::to_string(mean_.size()) +
                                                                       " entries (got " + std::to_string(mean.size()) + ")");
    internal::check_finite_vector(mean, "Gaussian_prior::set_mean", "the mean");
    mean_ = mean;
  }

  /// `S0(u)`, and its gradient `A (u - u0)` and Hessian `A` (zero for no prior).
  double operator()(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    if(is_empty()) {
      gradient = Eigen::VectorXd::Zero(u.size());
      hessian = Eigen::MatrixXd::Zero(u.size(), u.size());
      return 0;
    }
    if(u.size() != mean_.size())
      internal::throw_invalid_argument("Gaussian_prior", "expected " + std::to_string(mean_.size()) + " parameters (got " +
                                                           std::to_string(u.size()) + ")");
    const Eigen::VectorXd d = u - mean_;
    gradient = precision_ * d;
    hessian = precision_;
    return 0.5 * d.dot(gradient);
  }

private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd precision_;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  The options of `map_fit()`.
*/
struct Map_fit_parameters
{
  /// The variance `sigma^2 > 0` of the sensor model: `P(u) = |r(u)|^2 / (2 sigma^2)`.
  double sensor_noise_variance = 1;
  /// The weight `lambda >= 0` of the prior: `S(u) = lambda S0(u)` (0: maximum likelihood).
  double prior_weight = 1;
  /// The most Levenberg-Marquardt trials (accepted or rejected steps).
  std::size_t maximum_number_of_iterations = 100;
  /// The fit has converged when a step changes no parameter by more than `tolerance (1 + |u|_inf)` (`>= 0`).
  double tolerance = 1e-12;
  /// The first Levenberg-Marquardt damping `mu >= 0` (0: plain Gauss-Newton while the energy decreases).
  double initial_damping = 1e-3;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  What `map_fit()` returns.
*/
struct Map_fit_result
{
  Eigen::VectorXd estimate;            ///< the MAP estimate `u*`
  Eigen::MatrixXd covariance;          ///< the posterior covariance: the inverse of the Gauss-Newton Hessian `J^T J / sigma^2 + lambda H_S` at `u*`
  Eigen::VectorXd standard_deviations; ///< the square roots of the diagonal of `covariance`
  double data_energy = 0;              ///< `P(u*) = |r|^2 / (2 sigma^2)`
  double prior_energy = 0;             ///< `S(u*) = lambda S0(u*)`
  double energy = 0;                   ///< `P + S`, the negative log-posterior up to a constant
  double residual_variance = 0;        ///< `|r|^2 / (m - n)` (`m` residuals, `n` parameters; 0 when `m <= n`): an estimate of `sigma^2` when the prior is weak
  std::size_t number_of_residuals = 0; ///< `m`
  std::size_t iterations = 0;          ///< Levenberg-Marquardt trials done
  bool converged = false;              ///< the last step was below the tolerance
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  Maximum a posteriori fitting of a probabilistic deformable model (Terzopoulos, Metaxas; the survey
  of deformable models' "probabilistic deformable models"): with the Gibbs prior
  `p(u) = exp(-S(u)) / Z_s` and the sensor model `p(I | u) = exp(-P(u)) / Z_I`, the posterior
  `p(u | I) = p(I | u) p(u) / p(I)` is largest where `E(u) = P(u) + S(u)` is smallest, with
  `P(u) = |r(u)|^2 / (2 sigma^2)` (the model's weighted residuals, Gaussian sensor noise of variance
  `sigma^2`) and `S(u) = lambda S0(u)` (the model's prior energy, its internal energy). `E` is
  minimized by Levenberg-Marquardt on the Gauss-Newton Hessian `H = J^T J / sigma^2 + lambda H_S`:
  the step solves `(H + mu diag(H)) d = -grad E`, is kept if it lowers `E` (then `mu` is divided by
  3) and otherwise undone (`mu` multiplied by 10). At the optimum the posterior is approximated by
  the Gaussian of covariance `H^{-1}` (exact for a linear model with a Gaussian prior): the
  uncertainty of the fitted parameters.

  \tparam ProbabilisticModel a model of `ProbabilisticModel`
  \param model the model
  \param start the first estimate (`model.initial_parameters()` in the other overload)
  \param parameters the options

  \throws std::invalid_argument if `sensor_noise_variance` is not positive, `prior_weight` or
  `tolerance` or `initial_damping` is negative or not finite, `start` has the wrong size or a
  non-finite entry.
  \throws std::runtime_error if the model returns a non-finite residual, Jacobian or prior term, or
  the Gauss-Newton Hessian is singular at the estimate (a parameter that neither the data nor the
  prior determine; the message names it).
*/
template <class ProbabilisticModel>
Map_fit_result map_fit(const ProbabilisticModel& model, const Eigen::VectorXd& start,
                       const Map_fit_parameters& parameters = Map_fit_parameters())
{
  constexpr const char* where = "map_fit";
  internal::check_positive(parameters.sensor_noise_variance, where, "sensor_noise_variance");
  internal::check_non_negative(parameters.prior_weight, where, "prior_weight");
  internal::check_non_negative(parameters.tolerance, where, "tolerance");
  internal::check_non_negative(parameters.initial_damping, where, "initial_damping");
  const Eigen::Index n = Eigen::Index(model.number_of_parameters());
  if(start.size() != n)
    internal::throw_invalid_argument(where, "the start has " + std::to_string(start.size()) + " parameters, the model " +
                                              std::to_string(n));
  if(n == 0)
    internal::throw_invalid_argument(where, "the model has no parameters");
  internal::check_finite_vector(start, where, "the start");
  const double s2 = parameters.sensor_noise_variance, lambda = parameters.prior_weight;

  struct State
  {
    Eigen::VectorXd u, r, g;
    Eigen::MatrixXd h;
    double data = 0, prior = 0, energy = 0;
  };
  // a trial point where the model is not finite is rejected like one of higher energy; at the start it is an error
  auto evaluate = [&](const Eigen::VectorXd& u, State& s, bool trial) {
    Eigen::MatrixXd j, hs;
    Eigen::VectorXd gs;
    model.residuals(u, s.r, j);
    if(j.rows() != s.r.size() || j.cols() != n)
      throw std::runtime_error(std::string(where) + ": the model's Jacobian is " + std::to_string(j.rows()) + " x " +
                               std::to_string(j.cols()) + ", expected " + std::to_string(s.r.size()) + " x " + std::to_string(n));
    const double s0 = lambda > 0 ? double(model.prior(u, gs, hs)) : 0.;
    if(lambda == 0) {
      gs = Eigen::VectorXd::Zero(n);
      hs = Eigen::MatrixXd::Zero(n, n);
    }
    if(!s.r.allFinite() || !j.allFinite() || !std::isfinite(s0) || !gs.allFinite() || !hs.allFinite()) {
      if(trial) {
        s.energy = std::numeric_limits<double>::infinity();
        return;
      }
      throw std::runtime_error(std::string(where) + ": the model returned a residual, Jacobian or prior term that is not finite");
    }
    s.u = u;
    s.data = 0.5 * s.r.squaredNorm() / s2;
    s.prior = lambda * s0;
    s.energy = s.data + s.prior;
    s.g = j.transpose() * s.r / s2 + lambda * gs;
    s.h = j.transpose() * j / s2 + lambda * hs;
  };

  Map_fit_result result;
  State cur, trial;
  evaluate(start, cur, false);
  double mu = parameters.initial_damping;
  for(std::size_t it = 0; it < parameters.maximum_number_of_iterations; ++it) {
    result.iterations = it + 1;
    Eigen::VectorXd d = cur.h.diagonal().cwiseAbs();
    const double floor = 1e-12 * (std::max)(1., d.size() ? d.maxCoeff() : 0.);
    d = d.cwiseMax(floor);
    Eigen::MatrixXd a = cur.h;
    a.diagonal() += mu * d;
    Eigen::VectorXd step = a.ldlt().solve(-cur.g);
    if(!step.allFinite() || (a * step + cur.g).norm() > 1e-6 * (1 + cur.g.norm())) {
      // the damped system is (numerically) singular: a parameter without data and prior does not move
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(a);
      const Eigen::VectorXd& l = eigen.eigenvalues();
      const double cut = 1e-12 * (std::max)(1e-300, l.cwiseAbs().maxCoeff());
      Eigen::VectorXd c = eigen.eigenvectors().transpose() * (-cur.g);
      for(Eigen::Index k = 0; k < c.size(); ++k)
        c(k) = l(k) > cut ? c(k) / l(k) : 0.;
      step = eigen.eigenvectors() * c;
    }
    const double small = parameters.tolerance * (1 + cur.u.cwiseAbs().maxCoeff());
    const bool tiny_step = step.cwiseAbs().maxCoeff() <= small;
    evaluate(cur.u + step, trial, true);
    if(trial.energy <= cur.energy) {
      std::swap(cur, trial);
      mu /= 3;
      if(tiny_step) {
        result.converged = true;
        break;
      }
    } else {
      if(tiny_step) { // no smaller step lowers the energy: a minimum to rounding
        result.converged = true;
        break;
      }
      mu = mu > 0 ? 10 * mu : 1e-6;
      if(mu > 1e20)
        break;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(cur.h);
  internal::check_hessian(eigen, where);
  const Eigen::MatrixXd& v = eigen.eigenvectors();
  result.covariance = v * eigen.eigenvalues().cwiseInverse().asDiagonal() * v.transpose();
  result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
  result.standard_deviations = result.covariance.diagonal().cwiseMax(0.).cwiseSqrt();
  result.estimate = cur.u;
  result.data_energy = cur.data;
  result.prior_energy = cur.prior;
  result.energy = cur.energy;
  result.number_of_residuals = std::size_t(cur.r.size());
  result.residual_variance = cur.r.size() > n ? cur.r.squaredNorm() / double(cur.r.size() - n) : 0.;
  return result;
}

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  `map_fit(model, model.initial_parameters(), parameters)`.
*/
template <class ProbabilisticModel>
Map_fit_result map_fit(const ProbabilisticModel& model, const Map_fit_parameters& parameters = Map_fit_parameters())
{
  return map_fit(model, Eigen::VectorXd(model.initial_parameters()), parameters);
}

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  The quantile `x` of the chi-square distribution with `dof` degrees of freedom: `P(X <= x) =
  probability` (the consistency bounds of a Kalman filter's normalized innovation squared:
  `[chi_square_quantile(0.025, m), chi_square_quantile(0.975, m)]` hold 95% of the values).
  \throws std::invalid_argument unless `0 < probability < 1` and `dof >= 1`.
*/
inline double chi_square_quantile(double probability, int dof)
{
  constexpr const char* where = "chi_square_quantile";
  if(!(probability > 0 && probability < 1))
    internal::throw_invalid_argument(where, "parameter 'probability' must be in (0, 1)");
  if(dof < 1)
    internal::throw_invalid_argument(where, "parameter 'dof' must be at least 1 (got " + std::to_string(dof) + ")");
  const double a = 0.5 * dof;
  double lo = 0, hi = (std::max)(1., 4. * dof);
  while(internal::regularized_gamma_p(a, 0.5 * hi) < probability)
    hi *= 2;
  for(int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (internal::regularized_gamma_p(a, 0.5 * mid) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  The dynamic model of a `Kalman_filter`.
*/
enum class Kalman_dynamics
{
  CONSTANT_POSITION, ///< `u' = u + w` (a random walk): the state is the shape parameters
  CONSTANT_VELOCITY  ///< `u' = u + dt v`, `v' = v + w`: the state is the parameters and their velocities
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic
  The options of a `Kalman_filter`.
*/
struct Kalman_filter_parameters
{
  Kalman_dynamics dynamics = Kalman_dynamics::CONSTANT_VELOCITY; ///< the dynamic model
  /// The spectral density `q >= 0` of the process noise, per parameter: white noise on the velocity
  /// (constant position: `Q = q dt I`) or on the acceleration (constant velocity:
  /// `Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I]`).
  double process_noise = 1e-2;
  /// The variance of the initial velocities (`> 0`, constant velocity only; their mean is 0).
  double initial_velocity_variance = 100;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A Kalman filter over the shape parameters `u` of a deformable model: the time-varying prior of
  the probabilistic framework (Terzopoulos, Szeliski, "Tracking with Kalman snakes", 1992). The
  state is `u` (constant position) or `(u, v)` (constant velocity); `predict(dt)` propagates it by
  the dynamic model, `update(z, R)` takes a measurement `z` of `u` with covariance `R` — typically
  the MAP fit of the frame (`Map_fit_result::estimate`, `Map_fit_result::covariance`). The update
  uses Joseph's form, so the covariance stays symmetric positive definite. After an update, the
  innovation `y = z - u_pred`, its covariance `S = P_uu + R` and the normalized innovation squared
  `y^T S^{-1} y` (chi-square with `n` degrees of freedom when the filter is consistent) are kept.
*/
class Kalman_filter
{
public:
  /*!
    A filter starting at the shape `shape` with covariance `covariance` (velocities 0 with the
    variance of `parameters`).
    \throws std::invalid_argument on a size mismatch, a non-finite entry, a covariance that is not
    symmetric positive definite, or an option out of range.
  */
  Kalman_filter(const Eigen::VectorXd& shape, const Eigen::MatrixXd& covariance,
                const Kalman_filter_parameters& parameters = Kalman_filter_parameters())
    : prm_(parameters), n_(shape.size())
  {
    constexpr const char* where = "Kalman_filter";
    internal::check_non_negative(prm_.process_noise, where, "process_noise");
    if(prm_.dynamics == Kalman_dynamics::CONSTANT_VELOCITY)
      internal::check_positive(prm_.initial_velocity_variance, where, "initial_velocity_variance");
    if(n_ == 0)
      internal::throw_invalid_argument(where, "the shape has no parameters");
    internal::check_finite_vector(shape, where, "the shape");
    check_covariance(covariance, where, "the initial covariance");
    const Eigen::Index m = dimension();
    x_ = Eigen::VectorXd::Zero(m);
    x_.head(n_) = shape;
    p_ = Eigen::MatrixXd::Zero(m, m);
    p_.topLeftCorner(n_, n_) = covariance;
    if(m > n_)
      p_.bottomRightCorner(n_, n_) = prm_.initial_velocity_variance * Eigen::MatrixXd::Identity(n_, n_);
    q_ = Eigen::VectorXd::Constant(n_, prm_.process_noise);
  }

  /// \name Access
  /// @{

  /// The number of shape parameters `n`.
  Eigen::Index number_of_parameters() const { return n_; }
  /// The size of the state (`n` or `2 n`).
  Eigen::Index dimension() const { return prm_.dynamics == Kalman_dynamics::CONSTANT_VELOCITY ? 2 * n_ : n_; }
  /// The options.
  const Kalman_filter_parameters& parameters() const { return prm_; }
  /// The state (`u`, then `v` with constant velocity).
  const Eigen::VectorXd& state() const { return x_; }
  /// The covariance of the state.
  const Eigen::MatrixXd& covariance() const { return p_; }
  /// The shape parameters `u`.
  Eigen::VectorXd shape() const { return x_.head(n_); }
  /// Their covariance.
  Eigen::MatrixXd shape_covariance() const { return p_.topLeftCorner(n_, n_); }
  /// The standard deviations of the shape parameters.
  Eigen::VectorXd shape_standard_deviations() const { return p_.diagonal().head(n_).cwiseMax(0.).cwiseSqrt(); }
  /// The velocities (zero with constant position).
  Eigen::VectorXd velocity() const { return dimension() > n_ ? Eigen::VectorXd(x_.tail(n_)) : Eigen::VectorXd::Zero(n_); }
  /// The innovation `y` of the last update.
  const Eigen::VectorXd& innovation() const { return y_; }
  /// Its covariance `S`.
  const Eigen::MatrixXd& innovation_covariance() const { return s_; }
  /// The normalized innovation squared `y^T S^{-1} y` of the last update (0 before the first).
  double normalized_innovation_squared() const { return nis_; }
  /// The updates done.
  std::size_t number_of_updates() const { return updates_; }

  /// @}

  /// Sets the process noise per parameter (`n` values `>= 0`). \throws std::invalid_argument on a size mismatch or a bad value.
  void set_process_noise(const Eigen::VectorXd& q)
  {
    if(q.size() != n_)
      internal::throw_invalid_argument("Kalman_filter::set_process_noise", "expected " + std::to_string(n_) + " values");
    for(Eigen::Index i = 0; i < q.size(); ++i)
      internal::check_non_negative(q(i), "Kalman_filter::set_process_noise", "process_noise");
    q_ = q;
  }

  /*!
    Propagates the state by `dt >= 0` (the time between two frames).
    \throws std::invalid_argument if `dt` is negative or not finite.
  */
  void predict(double dt = 1)
  {
    internal::check_non_negative(dt, "Kalman_filter::predict", "dt");
    if(prm_.dynamics == Kalman_dynamics::CONSTANT_POSITION) {
      p_.diagonal() += dt * q_;
      check_state("Kalman_filter::predict");
      return;
    }
    const Eigen::Index m = dimension();
    Eigen::MatrixXd f = Eigen::MatrixXd::Identity(m, m);
    f.topRightCorner(n_, n_) = dt * Eigen::MatrixXd::Identity(n_, n_);
    x_ = f * x_;
    p_ = f * p_ * f.transpose();
    for(Eigen::Index i = 0; i < n_; ++i) {
      p_(i, i) += q_(i) * dt * dt * dt / 3;
      p_(i, i + n_) += q_(i) * dt * dt / 2;
      p_(i + n_, i) += q_(i) * dt * dt / 2;
      p_(i + n_, i + n_) += q_(i) * dt;
    }
    check_state("Kalman_filter::predict");
  }

  /*!
    Corrects the state with the measurement `z` of the shape parameters, of covariance `r`. Returns
    the normalized innovation squared.
    \throws std::invalid_argument on a size mismatch, a non-finite entry, or a covariance that is
    not symmetric positive definite.
    \throws std::runtime_error if the innovation covariance cannot be factorized.
  */
  double update(const Eigen::VectorXd& z, const Eigen::MatrixXd& r)
  {
    constexpr const char* where = "Kalman_filter::update";
    if(z.size() != n_)
      internal::throw_invalid_argument(where, "the measurement has " + std::to_string(z.size()) + " entries, expected " +
                                                std::to_string(n_));
    internal::check_finite_vector(z, where, "the measurement");
    check_covariance(r, where, "the measurement covariance");
    const Eigen::Index m = dimension();
    const Eigen::VectorXd y = z - x_.head(n_);
    const Eigen::MatrixXd s = p_.topLeftCorner(n_, n_) + r;
    const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (s + s.transpose()));
    if(llt.info() != Eigen::Success)
      throw std::runtime_error(std::string(where) + ": the innovation covariance is not positive definite");
    const Eigen::MatrixXd k = llt.solve(p_.leftCols(n_).transpose()).transpose(); // P H^T S^-1
    x_ += k * y;
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(m, m);
    a.leftCols(n_) -= k;
    p_ = a * p_ * a.transpose() + k * r * k.transpose();
    p_ = 0.5 * (p_ + p_.transpose()).eval();
    y_ = y;
    s_ = s;
    nis_ = y.dot(llt.solve(y));
    ++updates_;
    check_state(where);
    return nis_;
  }

private:
  // the state and covariance stay finite (an enormous dt or measurement would overflow them)
  void check_state(const char* where) const
  {
    if(!x_.allFinite() || !p_.allFinite())
      throw std::runtime_error(std::string(where) + ": the state or its covariance overflowed (is dt or the noise too large?)");
  }

  void check_covariance(const Eigen::MatrixXd& c, const char* where, const char* what) const
  {
    if(c.rows() != n_ || c.cols() != n_)
      internal::throw_invalid_argument(where, std::string(what) + " must be " + std::to_string(n_) + " x " + std::to_string(n_));
    if(!c.allFinite())
      internal::throw_invalid_argument(where, std::string(what) + " has an entry that is not finite");
    const double scale = c.cwiseAbs().maxCoeff();
    if((c - c.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (scale > 0 ? scale : 1.) ||
       Eigen::LLT<Eigen::MatrixXd>(c).info() != Eigen::Success)
      internal::throw_invalid_argument(where, std::string(what) + " is not symmetric positive definite");
  }

  Kalman_filter_parameters prm_;
  Eigen::Index n_ = 0;
  Eigen::VectorXd x_, q_, y_;
  Eigen::MatrixXd p_, s_;
  double nis_ = 0;
  std::size_t updates_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Models of ProbabilisticModel
// ---------------------------------------------------------------------------------------------

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  The linear-Gaussian model `r(u) = W^(1/2) (G u - y)` (`W` a diagonal of weights) with a
  `Gaussian_prior`: its MAP estimate and posterior covariance have the closed form
  `H = G^T W G / sigma^2 + lambda A`, `u* = H^{-1} (G^T W y / sigma^2 + lambda A u0)`, `H^{-1}`.
  A model of `ProbabilisticModel`, and the linearization of any other model.
*/
class Linear_gaussian_model
{
public:
  /*!
    The model of design matrix `g` (`m x n`), data `y` (`m`), weights `weights` (`m` values `> 0`;
    empty: all 1) and prior `prior` (empty or of `n` parameters).
    \throws std::invalid_argument on a size mismatch, a non-finite entry or a non-positive weight.
  */
  Linear_gaussian_model(const Eigen::MatrixXd& g, const Eigen::VectorXd& y, const Eigen::VectorXd& weights = Eigen::VectorXd(),
                        const Gaussian_prior& prior = Gaussian_prior())
    : g_(g), y_(y), sqrt_w_(Eigen::VectorXd::Ones(y.size())), prior_(prior)
  {
    constexpr const char* where = "Linear_gaussian_model";
    if(g.rows() != y.size())
      internal::throw_invalid_argument(where, "the design matrix has " + std::to_string(g.rows()) + " rows and the data " +
                                                std::to_string(y.size()) + " values");
    if(!g.allFinite())
      internal::throw_invalid_argument(where, "an entry of the design matrix is not finite");
    internal::check_finite_vector(y, where, "the data");
    if(weights.size() != 0) {
      if(weights.size() != y.size())
        internal::throw_invalid_argument(where, "expected one weight per datum");
      for(Eigen::Index i = 0; i < weights.size(); ++i)
        internal::check_positive(weights(i), where, "weight");
      sqrt_w_ = weights.cwiseSqrt();
    }
    if(!prior.is_empty() && prior.mean().size() != g.cols())
      internal::throw_invalid_argument(where, "the prior has " + std::to_string(prior.mean().size()) + " parameters, the model " +
                                                std::to_string(g.cols()));
  }

  /// `n`.
  std::size_t number_of_parameters() const { return std::size_t(g_.cols()); }
  /// The prior's mean (zeros without a prior).
  Eigen::VectorXd initial_parameters() const { return prior_.is_empty() ? Eigen::VectorXd::Zero(g_.cols()) : prior_.mean(); }
  /// `r(u) = W^(1/2) (G u - y)` and `J = W^(1/2) G`.
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const
  {
    jacobian = sqrt_w_.asDiagonal() * g_;
    r = jacobian * u - sqrt_w_.cwiseProduct(y_);
  }
  /// The Gaussian prior.
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    return prior_(u, gradient, hessian);
  }
  /// The prior.
  const Gaussian_prior& gaussian_prior() const { return prior_; }

private:
  Eigen::MatrixXd g_;
  Eigen::VectorXd y_, sqrt_w_;
  Gaussian_prior prior_;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A disc (or circle) in a 2D image, `u = (c_x, c_y, rho)`: the sensor model is that each edge point
  `p_k` lies on the circle up to Gaussian noise along the radius, `r_k(u) = |p_k - c| - rho`; the
  prior is a `Gaussian_prior` (none by default). Edge points come from any source, for example
  `disc_edge_points()` on the image's gradients. A model of `ProbabilisticModel`.

  \tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
class Disc_model_2
{
public:
  using Point_2 = typename GeomTraits::Point_2; ///< the point type

  /*!
    The disc through the edge points `points` (a range of `Point_2`); the fit starts at `initial`
    (centre x, centre y, radius), or by default at the algebraic (Kasa) circle of the points.
    \throws std::invalid_argument with fewer than 3 points, a non-finite point, or points on a line
    (no default start).
  */
  template <class PointRange>
  explicit Disc_model_2(const PointRange& points, const Eigen::VectorXd& initial = Eigen::VectorXd(),
                        const Gaussian_prior& prior = Gaussian_prior())
    : prior_(prior)
  {
    constexpr const char* where = "Disc_model_2";
    for(const auto& p : points) {
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
      if(!std::isfinite(x) || !std::isfinite(y))
        internal::throw_invalid_argument(where, "edge point " + std::to_string(p_.size()) + " is not finite");
      p_.push_back(Eigen::Vector2d(x, y));
    }
    if(p_.size() < 3)
      internal::throw_invalid_argument(where, "a disc needs at least 3 edge points (got " + std::to_string(p_.size()) + ")");
    if(!prior.is_empty() && prior.mean().size() != 3)
      internal::throw_invalid_argument(where, "the prior must have 3 parameters");
    if(initial.size() == 0) {
      // Kasa: x^2 + y^2 + a x + b y + c = 0 in the least-squares sense, centred for conditioning
      Eigen::Vector2d m = Eigen::Vector2d::Zero();
      for(const auto& q : p_)
        m += q;
      m /= double(p_.size());
      Eigen::MatrixXd a(p_.size(), 3);
      Eigen::VectorXd b(p_.size());
      for(std::size_t k = 0; k < p_.size(); ++k) {
        const Eigen::Vector2d d = p_[k] - m;
        a.row(Eigen::Index(k)) << d.x(), d.y(), 1;
        b(Eigen::Index(k)) = -d.squaredNorm();
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
      // the points' spread decides: collinear points leave the 3 x 3 system singular
      double spread = 0;
      for(const auto& q : p_)
        spread = (std::max)(spread, (q - m).norm());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for(const auto& q : p_)
        cov += (q - m) * (q - m).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pca(cov);
      if(!(pca.eigenvalues()(0) > 1e-18 * (std::max)(1e-300, pca.eigenvalues()(1))) || !(spread > 0))
        internal::throw_invalid_argument(where, "the edge points do not determine a circle (collinear?)");
      const Eigen::Vector3d s = qr.solve(b);
      const Eigen::Vector2d c = m - 0.5 * s.head<2>();
      const double rho2 = 0.25 * s.head<2>().squaredNorm() - s(2);
      if(!(rho2 > 0) || !std::isfinite(rho2) || !c.allFinite())
        internal::throw_invalid_argument(where, "the edge points do not determine a circle (collinear?)");
      start_ = Eigen::Vector3d(c.x(), c.y(), std::sqrt(rho2));
    } else {
      if(initial.size() != 3)
        internal::throw_invalid_argument(where, "the initial disc needs 3 parameters (centre x, centre y, radius)");
      internal::check_finite_vector(initial, where, "the initial disc");
      start_ = initial;
    }
  }

  /// 3.
  std::size_t number_of_parameters() const { return 3; }
  /// The start of the fit.
  Eigen::VectorXd initial_parameters() const { return start_; }
  /// The number of edge points.
  std::size_t number_of_points() const { return p_.size(); }
  /// `r_k = |p_k - c| - rho` and its Jacobian `(-(p_k - c)^T / |p_k - c|, -1)`.
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const
  {
    const Eigen::Vector2d c(u(0), u(1));
    r.resize(Eigen::Index(p_.size()));
    jacobian.resize(Eigen::Index(p_.size()), 3);
    for(std::size_t k = 0; k < p_.size(); ++k) {
      const Eigen::Vector2d d = p_[k] - c;
      const double len = d.norm();
      const Eigen::Vector2d e = len > 0 ? Eigen::Vector2d(d / len) : Eigen::Vector2d(1, 0);
      r(Eigen::Index(k)) = len - u(2);
      jacobian.row(Eigen::Index(k)) << -e.x(), -e.y(), -1;
    }
  }
  /// The prior.
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    return prior_(u, gradient, hessian);
  }
  /// Replaces the prior (3 parameters, or empty).
  void set_prior(const Gaussian_prior& prior)
  {
    if(!prior.is_empty() && prior.mean().size() != 3)
      internal::throw_invalid_argument("Disc_model_2::set_prior", "the prior must have 3 parameters");
    prior_ = prior;
  }

private:
  std::vector<Eigen::Vector2d> p_;
  Eigen::VectorXd start_;
  Gaussian_prior prior_;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  The edge points of a disc in an image near a predicted circle: along each of `rays` rays from
  `centre` (evenly spaced angles), the image is sampled every `step` from `radius - band` to
  `radius + band`; the edge is where the derivative along the ray (central differences of
  `image.value()`) is largest in magnitude, refined to a fraction of a step by a parabola. Rays whose
  largest derivative is below `minimum_contrast` (intensity per world unit) find no edge.

  \tparam ScalarField a model of `ScalarField_2` (for example `Image_field_2`)
  \returns the edge points, as `ScalarField::Point_2`.
  \throws std::invalid_argument if a parameter is out of range (`radius > 0`, `band > 0`,
  `rays >= 3`, `step > 0`, `minimum_contrast >= 0`, all finite).
*/
template <class ScalarField>
std::vector<typename ScalarField::Point_2> disc_edge_points(const ScalarField& image, const typename ScalarField::Point_2& centre,
                                                            double radius, double band, std::size_t rays = 64, double step = 0.25,
                                                            double minimum_contrast = 0)
{
  using Point_2 = typename ScalarField::Point_2;
  constexpr const char* where = "disc_edge_points";
  internal::check_positive(radius, where, "radius");
  internal::check_positive(band, where, "band");
  internal::check_positive(step, where, "step");
  internal::check_non_negative(minimum_contrast, where, "minimum_contrast");
  if(rays < 3)
    internal::throw_invalid_argument(where, "parameter 'rays' must be at least 3");
  const double cx = CGAL::to_double(centre.x()), cy = CGAL::to_double(centre.y());
  if(!std::isfinite(cx) || !std::isfinite(cy))
    internal::throw_invalid_argument(where, "the centre is not finite");
  std::vector<Point_2> out;
  const double lo = (std::max)(step, radius - band), hi = radius + band;
  if(!((hi - lo) / step <= 1e6))
    internal::throw_invalid_argument(where, "the band is more than a million steps wide");
  const std::size_t samples = std::size_t(std::ceil((hi - lo) / step)) + 1;
  std::vector<double> v(samples + 2), d(samples);
  for(std::size_t k = 0; k < rays; ++k) {
    const double a = 2 * CGAL_PI * double(k) / double(rays), ex = std::cos(a), ey = std::sin(a);
    for(std::size_t s = 0; s < samples + 2; ++s) {
      const double t = lo + (double(s) - 1) * step;
      v[s] = CGAL::to_double(image.value(Point_2(cx + t * ex, cy + t * ey)));
    }
    std::size_t best = 0;
    for(std::size_t s = 0; s < samples; ++s) {
      d[s] = std::abs(v[s + 2] - v[s]) / (2 * step);
      if(d[s] > d[best])
        best = s;
    }
    if(!(d[best] > minimum_contrast) || (minimum_contrast == 0 && !(d[best] > 0)))
      continue;
    double offset = 0;
    if(best > 0 && best + 1 < samples) {
      const double den = d[best - 1] - 2 * d[best] + d[best + 1];
      if(den < 0)
        offset = std::clamp(0.5 * (d[best - 1] - d[best + 1]) / den, -0.5, 0.5);
    }
    const double t = lo + (double(best) + offset) * step;
    out.emplace_back(cx + t * ex, cy + t * ey);
  }
  return out;
}

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A contour of `N` points `x_i` in the plane, `u = (x_0, y_0, x_1, y_1, ...)`, with the snake's
  internal energy as its Gibbs prior and edge points as its data:
  - **Prior.** `S0(u) = 1/2 sum_i alpha |x_{i+1} - x_i|^2 + 1/2 sum_i beta |x_{i-1} - 2 x_i + x_{i+1}|^2 = 1/2 (u - u0)^T K (u - u0)`,
    the internal energy of `Active_contour_2` (constant `alpha`, `beta`; the same finite differences over
    the point index, closed or open), with the rest shape `u0` 0 by default (Kass' snake, which
    shrinks) or any shape (`set_rest_shape()`: a deformation energy; `K` ignores translations).
  - **Data.** Each point is matched to its closest edge point `q_i` and `r_i = n_i . (x_i - q_i)`, the
    distance along the contour's normal `n_i` (perpendicular to `x_{i+1} - x_{i-1}`), so points may
    slide along the edge; the matches and normals are found again at every evaluation and held fixed
    in the Jacobian (Gauss-Newton on the point-to-line distance). Points farther than
    `maximum_distance` from every edge point have no data.

  A model of `ProbabilisticModel`.
  \tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
class Contour_model_2
{
public:
  using Point_2 = typename GeomTraits::Point_2; ///< the point type

  /*!
    The contour `contour` (a range of `Point_2`, the start of the fit) with the edge points
    `edge_points` (a range of `Point_2`).
    \throws std::invalid_argument with fewer than 3 contour points, no edge point, a non-finite
    point, or a weight that is negative or not finite.
  */
  template <class PointRange1, class PointRange2>
  Contour_model_2(const PointRange1& contour, const PointRange2& edge_points, double alpha, double beta, bool closed = true,
                  double maximum_distance = std::numeric_limits<double>::infinity())
    : closed_(closed), max_distance_(maximum_distance)
  {
    constexpr const char* where = "Contour_model_2";
    internal::check_non_negative(alpha, where, "alpha");
    internal::check_non_negative(beta, where, "beta");
    if(!(maximum_distance > 0))
      internal::throw_invalid_argument(where, "parameter 'maximum_distance' must be positive");
    std::vector<Eigen::Vector2d> x;
    read(contour, x, "contour point");
    read(edge_points, q_, "edge point");
    if(x.size() < 3)
      internal::throw_invalid_argument(where, "the contour needs at least 3 points (got " + std::to_string(x.size()) + ")");
    if(q_.empty())
      internal::throw_invalid_argument(where, "there is no edge point");
    const Eigen::Index n = Eigen::Index(x.size());
    start_.resize(2 * n);
    for(Eigen::Index i = 0; i < n; ++i)
      start_.segment<2>(2 * i) = x[std::size_t(i)];
    // K = alpha D1^T D1 + beta D2^T D2 on each coordinate
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    auto add = [&](const std::vector<std::pair<Eigen::Index, double> >& row, double w) {
      for(const auto& a : row)
        for(const auto& b : row)
          for(int c = 0; c < 2; ++c)
            k(2 * a.first + c, 2 * b.first + c) += w * a.second * b.second;
    };
    const Eigen::Index segments = closed ? n : n - 1;
    for(Eigen::Index s = 0; s < segments; ++s)
      add({{s, -1.}, {(s + 1) % n, 1.}}, alpha);
    for(Eigen::Index i = 0; i < n; ++i) {
      if(!closed && (i == 0 || i + 1 == n))
        continue;
      add({{(i + n - 1) % n, 1.}, {i, -2.}, {(i + 1) % n, 1.}}, beta);
    }
    prior_ = Gaussian_prior(Eigen::VectorXd::Zero(2 * n), k);
  }

  /*!
    The contour of a snake (`Active_contour_2`, or anything with `points()` and `is_closed()`): its
    points and ends. `alpha` and `beta` should be the snake's `tension_weight` and
    `rigidity_weight` (the snake does not expose them).
  */
  template <class Snake, class PointRange>
  static Contour_model_2 from_snake(const Snake& snake, const PointRange& edge_points, double alpha, double beta,
                                    double maximum_distance = std::numeric_limits<double>::infinity())
  {
    return Contour_model_2(snake.points(), edge_points, alpha, beta, snake.is_closed(), maximum_distance);
  }

  /// `2 N`.
  std::size_t number_of_parameters() const { return std::size_t(start_.size()); }
  /// The contour given at construction (or by `set_initial_contour()`).
  Eigen::VectorXd initial_parameters() const { return start_; }
  /// The number of contour points `N`.
  std::size_t number_of_points() const { return std::size_t(start_.size() / 2); }
  /// Whether the contour is closed.
  bool is_closed() const { return closed_; }

  /// Sets the start of the fit (`2 N` coordinates). \throws std::invalid_argument on a size mismatch or a non-finite entry.
  void set_initial_contour(const Eigen::VectorXd& u)
  {
    check_size(u, "Contour_model_2::set_initial_contour");
    start_ = u;
  }
  /// Sets the rest shape `u0` of the prior. \throws std::invalid_argument on a size mismatch or a non-finite entry.
  void set_rest_shape(const Eigen::VectorXd& u0)
  {
    check_size(u0, "Contour_model_2::set_rest_shape");
    prior_.set_mean(u0);
  }
  /// The prior.
  const Gaussian_prior& gaussian_prior() const { return prior_; }

  /// The points of the parameter vector `u`.
  std::vector<Point_2> points(const Eigen::VectorXd& u) const
  {
    std::vector<Point_2> r;
    for(Eigen::Index i = 0; i + 1 < u.size(); i += 2)
      r.emplace_back(u(i), u(i + 1));
    return r;
  }

  /// The point-to-line residuals (class description).
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const
  {
    const Eigen::Index n = u.size() / 2;
    r = Eigen::VectorXd::Zero(n);
    jacobian = Eigen::MatrixXd::Zero(n, u.size());
    for(Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d x = u.segment<2>(2 * i);
      const Eigen::Index a = closed_ ? (i + n - 1) % n : (std::max)(Eigen::Index(0), i - 1);
      const Eigen::Index b = closed_ ? (i + 1) % n : (std::min)(n - 1, i + 1);
      const Eigen::Vector2d t = u.segment<2>(2 * b) - u.segment<2>(2 * a);
      double best = HUGE_VAL;
      std::size_t at = 0;
      for(std::size_t k = 0; k < q_.size(); ++k) {
        const double d2 = (q_[k] - x).squaredNorm();
        if(d2 < best) {
          best = d2;
          at = k;
        }
      }
      if(!(std::sqrt(best) <= max_distance_))
        continue;
      const double len = t.norm();
      // without a tangent (coincident neighbours) the point-to-point direction stands for the normal
      const Eigen::Vector2d nrm = len > 0 ? Eigen::Vector2d(t.y() / len, -t.x() / len)
                                          : (best > 0 ? Eigen::Vector2d((x - q_[at]) / std::sqrt(best)) : Eigen::Vector2d(1, 0));
      r(i) = nrm.dot(x - q_[at]);
      jacobian(i, 2 * i) = nrm.x();
      jacobian(i, 2 * i + 1) = nrm.y();
    }
  }
  /// The internal energy (class description) at unit weight.
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    return prior_(u, gradient, hessian);
  }

private:
  template <class Range>
  static void read(const Range& range, std::vector<Eigen::Vector2d>& out, const char* what)
  {
    for(const auto& p : range) {
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
      if(!std::isfinite(x) || !std::isfinite(y))
        internal::throw_invalid_argument("Contour_model_2", std::string(what) + " " + std::to_string(out.size()) + " is not finite");
      out.emplace_back(x, y);
    }
  }
  void check_size(const Eigen::VectorXd& u, const char* where) const
  {
    if(u.size() != start_.size())
      internal::throw_invalid_argument(where, "expected " + std::to_string(start_.size()) + " coordinates (got " +
                                                std::to_string(u.size()) + ")");
    internal::check_finite_vector(u, where, "the contour");
  }

  bool closed_ = true;
  double max_distance_ = 0;
  std::vector<Eigen::Vector2d> q_;
  Eigen::VectorXd start_;
  Gaussian_prior prior_;
};

/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A D-NURBS patch (`Dynamic_nurbs_3`) as a probabilistic model: its generalized coordinates `p`
  (control points, and weights with dynamic weights) are the parameters; the data are points
  `x_k` observed at known material points `(patch_k, u_k, v_k)`, `r_k(p) = s(u_k, v_k) - x_k = J_k p - x_k`
  (3 residuals each, with `J_k` the D-NURBS Jacobian, so the model is linear for fixed weights);
  the prior is the deformation energy `1/2 (p - p0)^T K (p - p0)` with `K` the stiffness matrix
  (stretching and bending; its null space, the rigid translations, is left to the data), `p0 = 0`
  by default (the energy of the surface itself) or a rest shape (`set_rest_shape()`). With dynamic
  weights the Jacobian is evaluated at the current weights and `K` stays the one of the start
  (Gauss-Newton).

  A model of `ProbabilisticModel`.
  \tparam DynamicNurbs `Dynamic_nurbs_3<GeomTraits>` (the adapter uses its `Point_3`,
          `generalized_coordinates()`, `set_generalized_coordinates()`, `stiffness_matrix()`,
          `point()`, `jacobian()`, `parameters()`)
*/
template <class DynamicNurbs>
class Dynamic_nurbs_model_3
{
public:
  using Point_3 = typename DynamicNurbs::Point_3; ///< the point type
  /// An observed point at a known material point.
  struct Observation
  {
    std::size_t patch = 0; ///< the patch
    double u = 0;          ///< the parameter along `u`
    double v = 0;          ///< the parameter along `v`
    Point_3 point;         ///< the observed point `x_k`
  };

  /*!
    The model of the D-NURBS `nurbs` (copied: its current coordinates start the fit) and the
    observations `data`.
    \throws std::invalid_argument if there is no observation, or one is outside its patch's domain or not finite.
  */
  Dynamic_nurbs_model_3(const DynamicNurbs& nurbs, const std::vector<Observation>& data) : nurbs_(nurbs)
  {
    constexpr const char* where = "Dynamic_nurbs_model_3";
    if(data.empty())
      internal::throw_invalid_argument(where, "there is no observation");
    const Eigen::Index n = Eigen::Index(nurbs_.number_of_degrees_of_freedom());
    dynamic_ = nurbs_.parameters().dynamic_weights;
    x_.resize(Eigen::Index(3 * data.size()));
    j_.resize(Eigen::Index(3 * data.size()), n);
    for(std::size_t k = 0; k < data.size(); ++k) {
      const Observation& o = data[k];
      if(!internal::is_finite_point_3(o.point))
        internal::throw_invalid_argument(where, "observation " + std::to_string(k) + " is not finite");
      x_.segment<3>(Eigen::Index(3 * k)) << CGAL::to_double(o.point.x()), CGAL::to_double(o.point.y()),
        CGAL::to_double(o.point.z());
      try {
        j_.middleRows(Eigen::Index(3 * k), 3) = Eigen::MatrixXd(nurbs_.jacobian(o.patch, o.u, o.v)); // checks the location
      } catch(const std::invalid_argument& e) {
        internal::throw_invalid_argument(where, "observation " + std::to_string(k) + ": " + e.what());
      }
    }
    data_ = data;
    prior_ = Gaussian_prior(Eigen::VectorXd::Zero(n), symmetric(Eigen::MatrixXd(nurbs_.stiffness_matrix())));
    start_ = nurbs_.generalized_coordinates();
  }

  /// The number of generalized coordinates.
  std::size_t number_of_parameters() const { return std::size_t(start_.size()); }
  /// The coordinates of the D-NURBS given at construction.
  Eigen::VectorXd initial_parameters() const { return start_; }
  /// Sets the rest shape `p0` of the prior. \throws std::invalid_argument on a size mismatch or a non-finite entry.
  void set_rest_shape(const Eigen::VectorXd& p0) { prior_.set_mean(p0); }
  /// The prior.
  const Gaussian_prior& gaussian_prior() const { return prior_; }

  /// `r_k = J_k p - x_k` and the stacked Jacobians.
  void residuals(const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const
  {
    if(dynamic_) {
      nurbs_.set_generalized_coordinates(p);
      for(std::size_t k = 0; k < data_.size(); ++k)
        j_.middleRows(Eigen::Index(3 * k), 3) = Eigen::MatrixXd(nurbs_.jacobian(data_[k].patch, data_[k].u, data_[k].v));
    }
    jacobian = j_;
    r = j_ * p - x_;
  }
  /// The deformation energy at unit weight.
  double prior(const Eigen::VectorXd& p, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    return prior_(p, gradient, hessian);
  }

  /// The D-NURBS with the coordinates `p` (for example the MAP estimate).
  DynamicNurbs nurbs(const Eigen::VectorXd& p) const
  {
    DynamicNurbs m = nurbs_;
    m.set_generalized_coordinates(p);
    return m;
  }

private:
  static Eigen::MatrixXd symmetric(const Eigen::MatrixXd& k) { return 0.5 * (k + k.transpose()); }

  mutable DynamicNurbs nurbs_;
  mutable Eigen::MatrixXd j_;
  Eigen::VectorXd x_, start_;
  std::vector<Observation> data_;
  Gaussian_prior prior_;
  bool dynamic_ = false;
};


/*!
  \ingroup PkgDeformableSurfaceProbabilistic

  A superquadric (`Superquadric_3`, the global part of a deformable superquadric) as a
  probabilistic model. The 14 parameters are the centre `c` (3), a rotation vector `omega` (3: the
  rotation is `exp([omega]) R0`, `R0` the start's), the semi-axes `A1 = a a1, A2 = a a2, A3 = a a3`,
  the squareness `e1, e2`, the tapering `t1, t2` and the bending `b`. A data point `x_k` gives the
  radial distance residual `r_k = |x_k - c| (1 - F(x_k)^(-e1 / 2))` (Jaklic, Leonardis, Solina), `F` the
  inside-outside function: about the distance from `x_k` to the surface along the ray from the
  centre, 0 on it. The Jacobian is taken by central differences. The prior is a `Gaussian_prior`
  (none by default; for example around the start, or a known shape); parameters that leave the
  superquadric's valid range (sizes `> 0`, squareness in `[0.05, 4]`, tapering in `(-1, 1)`) are
  clamped to it when the residuals are evaluated.

  A model of `ProbabilisticModel`.
  \tparam Superquadric `Superquadric_3<GeomTraits>` (the adapter uses its `Point_3`, `Parameters`,
          `parameters()` and `inside_outside_function()`)
*/
template <class Superquadric>
class Superquadric_model_3
{
public:
  using Point_3 = typename Superquadric::Point_3; ///< the point type

  /*!
    The model of the superquadric `start` (the fit starts there) and the points `data`.
    \throws std::invalid_argument if there are fewer than 14 points or one is not finite.
  */
  template <class PointRange>
  Superquadric_model_3(const Superquadric& start, const PointRange& data) : start_(start)
  {
    constexpr const char* where = "Superquadric_model_3";
    for(const auto& p : data) {
      if(!internal::is_finite_point_3(p))
        internal::throw_invalid_argument(where, "point " + std::to_string(points_.size()) + " is not finite");
      points_.push_back(Point_3(p.x(), p.y(), p.z()));
    }
    if(points_.size() < 14)
      internal::throw_invalid_argument(where, "at least 14 points are needed (got " + std::to_string(points_.size()) + ")");
    const auto& q = start.parameters();
    u0_.resize(14);
    u0_ << q.center[0], q.center[1], q.center[2], 0, 0, 0, q.a * q.a1, q.a * q.a2, q.a * q.a3, q.e1, q.e2, q.t1, q.t2, q.b;
    const Eigen::Quaterniond r0(q.rotation[0], q.rotation[1], q.rotation[2], q.rotation[3]);
    r0_ = r0.normalized().toRotationMatrix();
    scale_ = (std::max)({u0_(6), u0_(7), u0_(8)});
    prior_ = Gaussian_prior(u0_, Eigen::MatrixXd::Zero(14, 14));
  }

  /// 14.
  std::size_t number_of_parameters() const { return 14; }
  /// The start's parameters (its rotation vector is 0).
  Eigen::VectorXd initial_parameters() const { return u0_; }
  /// Sets the prior. \throws std::invalid_argument unless it has 14 parameters.
  void set_prior(const Gaussian_prior& prior)
  {
    if(prior.mean().size() != 14)
      internal::throw_invalid_argument("Superquadric_model_3::set_prior", "the prior must have 14 parameters");
    prior_ = prior;
  }
  /// The prior.
  const Gaussian_prior& gaussian_prior() const { return prior_; }

  /// The superquadric of the parameters `u` (clamped to the valid range).
  Superquadric superquadric(const Eigen::VectorXd& u) const
  {
    typename Superquadric::Parameters q = start_.parameters();
    q.center = {{u(0), u(1), u(2)}};
    const Eigen::Vector3d omega = u.segment<3>(3);
    const double angle = omega.norm();
    const Eigen::Matrix3d r = (angle > 0 ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() : Eigen::Matrix3d::Identity()) * r0_;
    const Eigen::Quaterniond quaternion(r);
    q.rotation = {{quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z()}};
    q.a = 1;
    q.a1 = (std::max)(u(6), 1e-9 * scale_);
    q.a2 = (std::max)(u(7), 1e-9 * scale_);
    q.a3 = (std::max)(u(8), 1e-9 * scale_);
    q.e1 = std::clamp(u(9), 0.05, 4.0);
    q.e2 = std::clamp(u(10), 0.05, 4.0);
    q.t1 = std::clamp(u(11), -0.999, 0.999);
    q.t2 = std::clamp(u(12), -0.999, 0.999);
    q.b = u(13);
    return Superquadric(q);
  }

  /// The radial distances and their Jacobian (central differences).
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const
  {
    r = distances(u);
    jacobian.resize(r.size(), 14);
    for(Eigen::Index c = 0; c < 14; ++c) {
      // steps in the parameter's own unit: lengths scale with the shape, angles and shape factors do not
      const double h = 1e-6 * ((c < 3 || (c >= 6 && c < 9)) ? scale_ : 1.0);
      Eigen::VectorXd a = u, b = u;
      a(c) += h;
      b(c) -= h;
      jacobian.col(c) = (distances(a) - distances(b)) / (2 * h);
    }
  }
  /// The prior's energy at unit weight.
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const
  {
    return prior_(u, gradient, hessian);
  }

private:
  Eigen::VectorXd distances(const Eigen::VectorXd& u) const
  {
    const Superquadric sq = superquadric(u);
    const double e1 = sq.parameters().e1;
    Eigen::VectorXd r(Eigen::Index(points_.size()));
    for(std::size_t k = 0; k < points_.size(); ++k) {
      const Point_3& x = points_[k];
      const double dx = CGAL::to_double(x.x()) - u(0), dy = CGAL::to_double(x.y()) - u(1), dz = CGAL::to_double(x.z()) - u(2);
      const double f = sq.inside_outside_function(x);
      r(Eigen::Index(k)) = std::sqrt(dx * dx + dy * dy + dz * dz) * (f > 0 ? 1 - std::pow(f, -e1 / 2) : -1.0);
    }
    return r;
  }

  Superquadric start_;
  std::vector<Point_3> points_;
  Eigen::VectorXd u0_;
  Eigen::Matrix3d r0_;
  double scale_ = 1;
  Gaussian_prior prior_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
