// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_ACTIVE_CONTOUR_2_H
#define CGAL_DEFORMABLE_SURFACE_ACTIVE_CONTOUR_2_H

/// \file active_contour_2.h
/// The snake (Kass, Witkin, Terzopoulos): `Active_contour_2`, `evolve_active_contour()`,
/// `track_active_contour()` and the image energy `snake_image_potential()`.

#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_2.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSnakes
  The ends of a snake: closed, or open with each end free (natural boundary conditions: no
  internal force across the end) or fixed (the end point does not move). The names follow
  scikit-image's `boundary_condition`: the first word is the first point's, the second the last's.
*/
enum class Contour_ends
{
  CLOSED,      ///< a closed contour (periodic)
  FREE_FREE,   ///< open, both ends free
  FIXED_FIXED, ///< open, both ends fixed
  FREE_FIXED,  ///< open, the first end free and the last fixed
  FIXED_FREE   ///< open, the first end fixed and the last free
};

/*!
  \ingroup PkgDeformableSurfaceSnakes
  The edge functional of a snake's image energy.
*/
enum class Edge_functional
{
  SQUARED_GRADIENT,  ///< `E_edge = -|grad C|^2`, as in Kass, Witkin and Terzopoulos
  GRADIENT_MAGNITUDE ///< `E_edge = -|grad C|`, as scikit-image's `active_contour` (its Sobel magnitude)
};


/*!
  \ingroup PkgDeformableSurfaceSnakes

  The image energy of a snake (Kass, Witkin and Terzopoulos, "Snakes: active contour models",
  1987) sampled on the pixels of `image`:
  `P = w_line E_line + w_edge E_edge + w_term E_term` on the smoothed image `C = G_sigma * I`, with
  - `E_line = C` (with `w_line > 0` the snake is drawn to dark lines, with `w_line < 0` to light
    ones; scikit-image's `w_line` is the opposite of this one),
  - `E_edge = -|grad C|^2` (or `-|grad C|`, `Edge_functional`),
  - `E_term = (C_yy C_x^2 - 2 C_xy C_x C_y + C_xx C_y^2) / (C_x^2 + C_y^2)^(3/2)`, the curvature
    of the level lines of `C` (0 where `grad C` vanishes),

  derivatives by central differences in world units. The snake descends `P`: its image force is
  `-grad P`.

  \tparam GeomTraits a model of `Kernel`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{line_weight}
      \cgalParamDescription{`w_line`}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{edge_weight}
      \cgalParamDescription{`w_edge`}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{termination_weight}
      \cgalParamDescription{`w_term`}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{smoothing_sigma}
      \cgalParamDescription{the standard deviation of `G_sigma`, world units (0: no smoothing)}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{edge_functional}
      \cgalParamDescription{the form of `E_edge`}
      \cgalParamType{`Edge_functional`}
      \cgalParamDefault{`Edge_functional::SQUARED_GRADIENT`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if a weight or `smoothing_sigma` is not finite or `smoothing_sigma` is negative.
*/
template <class GeomTraits, class NamedParameters = parameters::Default_named_parameters>
Image_field_2<GeomTraits> snake_image_potential(const Image_field_2<GeomTraits>& image,
                                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const char* where = "snake_image_potential";
  const double w_line = choose_parameter(get_parameter(np, internal_np::line_weight), 0.);
  const double w_edge = choose_parameter(get_parameter(np, internal_np::edge_weight), 1.);
  const double w_term = choose_parameter(get_parameter(np, internal_np::termination_weight), 0.);
  const double sigma = choose_parameter(get_parameter(np, internal_np::smoothing_sigma), 0.);
  const Edge_functional form =
    choose_parameter(get_parameter(np, internal_np::edge_functional), Edge_functional::SQUARED_GRADIENT);
  if(!std::isfinite(w_line) || !std::isfinite(w_edge) || !std::isfinite(w_term))
    internal::throw_invalid_argument(where, "the weights 'line_weight', 'edge_weight', 'termination_weight' must be finite");
  internal::check_non_negative(sigma, where, "smoothing_sigma");

  const Image_field_2<GeomTraits> c = sigma > 0 ? image.gaussian_smoothed(sigma) : image;
  const std::size_t nx = c.dimensions()[0], ny = c.dimensions()[1];
  const double hx = c.spacing()[0], hy = c.spacing()[1];
  const std::vector<double>& v = c.pixels();
  // one-sided differences at the border, central inside (as Image_field_2's gradient)
  auto diff = [](const std::vector<double>& f, std::size_t l, std::size_t i, std::size_t n, std::size_t stride,
                 double h) {
    if(n < 2)
      return 0.;
    if(i == 0)
      return (f[l + stride] - f[l]) / h;
    if(i + 1 == n)
      return (f[l] - f[l - stride]) / h;
    return (f[l + stride] - f[l - stride]) / (2 * h);
  };
  std::vector<double> cx(v.size()), cy(v.size());
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      const std::size_t l = i + nx * j;
      cx[l] = diff(v, l, i, nx, 1, hx);
      cy[l] = diff(v, l, j, ny, nx, hy);
    }
  std::vector<double> p(v.size());
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      const std::size_t l = i + nx * j;
      const double g2 = cx[l] * cx[l] + cy[l] * cy[l];
      double e = w_line * v[l];
      if(w_edge != 0)
        e -= w_edge * (form == Edge_functional::SQUARED_GRADIENT ? g2 : std::sqrt(g2));
      if(w_term != 0 && g2 > 1e-24) {
        const double cxx = diff(cx, l, i, nx, 1, hx), cyy = diff(cy, l, j, ny, nx, hy);
        const double cxy = 0.5 * (diff(cx, l, j, ny, nx, hy) + diff(cy, l, i, nx, 1, hx));
        e += w_term * (cyy * cx[l] * cx[l] - 2 * cxy * cx[l] * cy[l] + cxx * cy[l] * cy[l]) / std::pow(g2, 1.5);
      }
      p[l] = e;
    }
  return Image_field_2<GeomTraits>(c.dimensions(), c.spacing(), c.origin(), std::move(p));
}

/*!
  \ingroup PkgDeformableSurfaceSnakes
  What a snake run did.
*/
struct Active_contour_status
{
  std::size_t steps = 0;       ///< steps done
  std::size_t points = 0;      ///< points of the contour at the end
  std::size_t resamplings = 0; ///< times the contour was resampled to its `point_spacing`
  double last_move = 0;        ///< the longest move of a point in the last step
  double energy = 0;           ///< the energy at the end (`Active_contour_2::energy()`)
  double seconds = 0;          ///< wall-clock seconds of `run()`
  bool converged = false;      ///< the contour became stationary (see `convergence_tolerance`)
  bool cancelled = false;      ///< the visitor stopped the run
};

/*!
  \ingroup PkgDeformableSurfaceSnakes

  A snake (Kass, Witkin and Terzopoulos, "Snakes: active contour models", 1987): a polyline
  `x_0..x_{n-1}` (closed or open, `Contour_ends`) that descends the energy
  `E = sum_i 1/2 (alpha_i |x_{i+1} - x_i|^2 + beta_i |x_{i-1} - 2 x_i + x_{i+1}|^2) + sum_i P(x_i) + E_con`
  (the internal energy `1/2 (alpha |v_s|^2 + beta |v_ss|^2)` by finite differences over the point
  index, as scikit-image does; the membrane weight of a segment is the mean of its points'
  `alpha`), `P` any `ScalarField_2` (for an image, `snake_image_potential()`), and the constraint
  energy `E_con` of the springs `k |x_i - a|^2` to anchors (`add_anchor_spring()`) or
  `k |x_i - x_j|^2` between two points (`add_spring()`) and of the repulsions `c / r^2` from a point
  (`add_repulsion()`). An optional balloon force `kappa q(x) n` (Cohen's pressure) pushes the
  points along the outward normal `n` (for an open contour: the left of its direction in a y-up
  frame), `q` 1 or `set_balloon_modulation()`.

  Each step is semi-implicit, with the internal energy and the springs implicit and the image,
  repulsion and balloon forces explicit. The snake's dynamics is Lagrangian,
  `mu x_tt + gamma x_t + K x = f` (`K` the stiffness of the internal energy and the springs, `f`
  the explicit forces), by backward Euler with time step `dt`:
  `(K + (gamma/dt + mu/dt^2) I) x' = (gamma/dt) x + (mu/dt^2) (x + dt v) + f(x)`. With the default
  `mu = 0` and `dt = 1` this is Kass' gradient-descent step `(K + gamma I) x' = gamma x + f(x)`
  with step size `1 / gamma`; with `mu > 0` the snake has inertia. The matrix (pentadiagonal,
  cyclic for a closed snake) is factorized once (`Eigen::SimplicialLDLT`) and again only when the points,
  the weights or the springs change. A move longer than `maximum_move` `m` is shortened to
  `m tanh(|d| / m)` (scikit-image caps each coordinate so), and a fixed end does not move.
  The explicit image force makes the step unstable where the force changes faster than `gamma`
  per unit length (at a sharp edge with a small `gamma`): the points then jump to and fro across the
  edge by up to `m`. With `oscillation_damping` (the default), a point whose move reverses its
  previous one has its own longest move halved, and regains it by a fifth per step while it moves
  on in one direction (a step-size control as in Rprop), so it settles on the edge;
  scikit-image's snake does not do this (`oscillation_damping(false)` behaves as it does).

  With a `point_spacing` `h`, the contour is resampled uniformly by arc length to about one point
  per `h` whenever one of its segments is longer than `2 h` or shorter than `h / 2`, so that a
  growing snake gains points (the weights are interpolated along the contour, a spring moves to
  the point nearest to its old one).

  The run stops after `number_of_iterations` steps, or when the contour is stationary: as
  scikit-image tests it, every 11th step compares the points with those of the 10 steps before, and
  the contour is stationary when for one of them no point moved by more than the
  `convergence_tolerance` (in `|dx| + |dy|`; 0: never).

  \tparam GeomTraits a model of `Kernel`.
  \tparam ScalarField a model of `ScalarField_2` (`value(p)`, `gradient(p)`), kept by pointer:
          it must outlive the snake or be replaced by `set_potential()`.
*/
template <class GeomTraits, class ScalarField = Image_field_2<GeomTraits> >
class Active_contour_2
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                ///< the geometric traits
  using Scalar_field = ScalarField;              ///< the potential
  using FT = typename GeomTraits::FT;            ///< the number type
  using Point_2 = typename GeomTraits::Point_2;   ///< the point type
  using Vector_2 = typename GeomTraits::Vector_2; ///< the vector type
  /// @}

  /// \name Creation
  /// @{

  /*!
    A snake through `points` (a range of `Point_2`, in order) on the potential `potential`.

    \cgalNamedParamsBegin
      \cgalParamNBegin{contour_ends}
        \cgalParamDescription{closed, or open with free or fixed ends}
        \cgalParamType{`Contour_ends`}
        \cgalParamDefault{`Contour_ends::CLOSED`}
      \cgalParamNEnd
      \cgalParamNBegin{tension_weight}
        \cgalParamDescription{`alpha`, the membrane weight of every point (change it per point with `set_weights()`)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.01}
      \cgalParamNEnd
      \cgalParamNBegin{rigidity_weight}
        \cgalParamDescription{`beta`, the thin-plate weight of every point}
        \cgalParamType{`double`}
        \cgalParamDefault{0.1}
      \cgalParamNEnd
      \cgalParamNBegin{viscosity}
        \cgalParamDescription{`gamma`, the damping (the inverse of the step size of the gradient descent)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.01}
      \cgalParamNEnd
      \cgalParamNBegin{mass}
        \cgalParamDescription{`mu`, the mass density (0: first-order dynamics)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{`dt`}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{balloon_weight}
        \cgalParamDescription{`kappa`, the pressure along the outward normal (negative: deflation)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{maximum_move}
        \cgalParamDescription{`m`, the longest move of a point per step, world units}
        \cgalParamType{`double`}
        \cgalParamDefault{infinity (no cap)}
      \cgalParamNEnd
      \cgalParamNBegin{oscillation_damping}
        \cgalParamDescription{whether the longest move of a point that oscillates shrinks}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{point_spacing}
        \cgalParamDescription{`h`, the spacing kept by resampling (0: the points stay as they are)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{domain}
        \cgalParamDescription{a box the points cannot leave (a move is clamped to it)}
        \cgalParamType{`CGAL::Bbox_2`}
        \cgalParamDefault{unbounded}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of `run()`}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{2500}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the move under which the contour is stationary (0: run all the iterations)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.1}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument when the contour has fewer than 3 points (2 for an open snake
    without rigidity), a point is not finite, a weight is negative or not finite, `gamma/dt +
    mu/dt^2` is not positive, or `number_of_iterations` is 0.
  */
  template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
  Active_contour_2(const PointRange& points, const ScalarField& potential,
                   const NamedParameters& np = parameters::default_values())
    : potential_(&potential)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    ends_ = choose_parameter(get_parameter(np, internal_np::contour_ends), Contour_ends::CLOSED);
    const double alpha = choose_parameter(get_parameter(np, internal_np::tension_weight), 0.01);
    const double beta = choose_parameter(get_parameter(np, internal_np::rigidity_weight), 0.1);
    internal::check_non_negative(alpha, where_, "tension_weight");
    internal::check_non_negative(beta, where_, "rigidity_weight");
    gamma_ = choose_parameter(get_parameter(np, internal_np::viscosity), 0.01);
    mu_ = choose_parameter(get_parameter(np, internal_np::mass), 0.);
    dt_ = choose_parameter(get_parameter(np, internal_np::time_step), 1.);
    internal::check_non_negative(gamma_, where_, "viscosity");
    internal::check_non_negative(mu_, where_, "mass");
    internal::check_positive(dt_, where_, "time_step");
    if(!(gamma_ / dt_ + mu_ / (dt_ * dt_) > 0))
      internal::throw_invalid_argument(where_, "'viscosity' or 'mass' must be positive");
    kappa_ = choose_parameter(get_parameter(np, internal_np::balloon_weight), 0.);
    if(!std::isfinite(kappa_))
      internal::throw_invalid_argument(where_, "parameter 'balloon_weight' must be finite");
    max_move_ = choose_parameter(get_parameter(np, internal_np::maximum_move), std::numeric_limits<double>::infinity());
    if(!(max_move_ > 0))
      internal::throw_invalid_argument(where_, "parameter 'maximum_move' must be positive");
    damping_ = choose_parameter(get_parameter(np, internal_np::oscillation_damping), true);
    spacing_ = choose_parameter(get_parameter(np, internal_np::point_spacing), 0.);
    internal::check_non_negative(spacing_, where_, "point_spacing");
    const double inf = std::numeric_limits<double>::infinity();
    domain_ = choose_parameter(get_parameter(np, internal_np::domain), CGAL::Bbox_2(-inf, -inf, inf, inf));
    max_iterations_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 2500u));
    if(max_iterations_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'number_of_iterations' must be positive");
    tolerance_ = choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 0.1);
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");

    for(const auto& p : points) {
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
      if(!std::isfinite(x) || !std::isfinite(y))
        internal::throw_invalid_argument(where_, "point " + std::to_string(x_.size()) + " is not finite");
      x_.push_back({x, y});
    }
    if(x_.size() < minimum_points(beta))
      internal::throw_invalid_argument(where_, "the contour has " + std::to_string(x_.size()) + " points; at least " +
                                                 std::to_string(minimum_points(beta)) + " are needed");
    alpha_.assign(x_.size(), alpha);
    beta_.assign(x_.size(), beta);
    v_.assign(x_.size(), {0., 0.});
  }
  /// @}

  /// \name Access
  /// @{

  /// The contour's points.
  std::vector<Point_2> points() const
  {
    std::vector<Point_2> r;
    r.reserve(x_.size());
    for(const auto& p : x_)
      r.emplace_back(p[0], p[1]);
    return r;
  }
  /// The number of points.
  std::size_t number_of_points() const { return x_.size(); }
  /// Whether the contour is closed.
  bool is_closed() const { return ends_ == Contour_ends::CLOSED; }
  /// The ends of the contour.
  Contour_ends ends() const { return ends_; }
  /// The velocities of the points (0 for first-order dynamics but after a step: the move over `dt`).
  std::vector<Vector_2> velocities() const
  {
    std::vector<Vector_2> r;
    for(const auto& v : v_)
      r.emplace_back(v[0], v[1]);
    return r;
  }
  /// The longest move of a point in the last step.
  double last_move() const { return status_.last_move; }
  /// The potential.
  const ScalarField& potential() const { return *potential_; }
  /// The current status (steps, points, last move, energy, convergence).
  Active_contour_status status() const
  {
    Active_contour_status s = status_;
    s.points = x_.size();
    s.energy = energy();
    return s;
  }
  /// @}

  /// \name Changes
  /// @{


  /// Replaces the potential (tracking: the next frame's image energy); the points stay.
  void set_potential(const ScalarField& potential)
  {
    potential_ = &potential;
    restart();
  }
  /// Replaces the points (the weights become the first point's, the velocities 0, the springs are removed).
  /// \throws std::invalid_argument on too few or non-finite points (the snake is unchanged).
  template <class PointRange>
  void set_points(const PointRange& points)
  {
    std::vector<std::array<double, 2> > x;
    for(const auto& p : points) {
      const double a = CGAL::to_double(p.x()), b = CGAL::to_double(p.y());
      if(!std::isfinite(a) || !std::isfinite(b))
        internal::throw_invalid_argument(where_, "point " + std::to_string(x.size()) + " is not finite");
      x.push_back({a, b});
    }
    if(x.size() < minimum_points(beta_[0]))
      internal::throw_invalid_argument(where_, "the contour has " + std::to_string(x.size()) + " points; at least " +
                                                 std::to_string(minimum_points(beta_[0])) + " are needed");
    alpha_.assign(x.size(), alpha_[0]);
    beta_.assign(x.size(), beta_[0]);
    v_.assign(x.size(), {0., 0.});
    x_ = std::move(x);
    anchors_.clear();
    links_.clear();
    invalidate();
  }
  /// Sets `alpha(s)` and `beta(s)` per point (two ranges of `number_of_points()` values).
  /// \throws std::invalid_argument on a size mismatch or a negative or non-finite weight (nothing changes).
  template <class Range1, class Range2>
  void set_weights(const Range1& alpha, const Range2& beta)
  {
    std::vector<double> a(std::begin(alpha), std::end(alpha)), b(std::begin(beta), std::end(beta));
    if(a.size() != x_.size() || b.size() != x_.size())
      internal::throw_invalid_argument(where_, "set_weights needs one alpha and one beta per point");
    for(std::size_t i = 0; i < a.size(); ++i) {
      internal::check_non_negative(a[i], where_, "alpha");
      internal::check_non_negative(b[i], where_, "beta");
    }
    alpha_ = std::move(a);
    beta_ = std::move(b);
    invalidate();
  }
  /// Multiplies the balloon force at `p` by `q(p)` (for example +1 inside an intensity range and -1
  /// outside, as a T-snake's inflation); an empty function restores 1.
  void set_balloon_modulation(std::function<double(const Point_2&)> q) { q_ = std::move(q); }

  /// Adds the spring `k |x_i - a|^2` from point `i` to the anchor `a`; returns its index.
  /// \throws std::invalid_argument if `i` is not a point, `a` is not finite or `k` is negative.
  std::size_t add_anchor_spring(std::size_t i, const Point_2& a, double k)
  {
    check_index(i);
    check_point(a, "anchor");
    internal::check_non_negative(k, where_, "k");
    anchors_.push_back({i, {CGAL::to_double(a.x()), CGAL::to_double(a.y())}, k});
    invalidate();
    return anchors_.size() - 1;
  }
  /// Moves the anchor of spring `s` (a mouse drag).
  void move_anchor(std::size_t s, const Point_2& a)
  {
    if(s >= anchors_.size())
      internal::throw_invalid_argument(where_, "no anchor spring " + std::to_string(s));
    check_point(a, "anchor");
    anchors_[s].a = {CGAL::to_double(a.x()), CGAL::to_double(a.y())};
    restart();
  }
  /// Adds the spring `k |x_i - x_j|^2` between points `i` and `j`.
  void add_spring(std::size_t i, std::size_t j, double k)
  {
    check_index(i);
    check_index(j);
    internal::check_non_negative(k, where_, "k");
    links_.push_back({i, j, k});
    invalidate();
  }
  /// Adds the repulsion `c / r^2` from `p` (`c > 0`), returns its index.
  std::size_t add_repulsion(const Point_2& p, double c)
  {
    check_point(p, "repulsion centre");
    internal::check_non_negative(c, where_, "c");
    repulsions_.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y())}, c});
    restart();
    return repulsions_.size() - 1;
  }
  /// Moves repulsion `r` to `p`.
  void move_repulsion(std::size_t r, const Point_2& p)
  {
    if(r >= repulsions_.size())
      internal::throw_invalid_argument(where_, "no repulsion " + std::to_string(r));
    check_point(p, "repulsion centre");
    repulsions_[r].p = {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
    restart();
  }
  /// Removes every spring and repulsion.
  void clear_constraints()
  {
    anchors_.clear();
    links_.clear();
    repulsions_.clear();
    invalidate();
  }
  /// @}

  /// \name Evolution
  /// @{

  /*!
    The energy `E` of the class description (the balloon force has no energy and is not counted).
  */
  double energy() const
  {
    const std::size_t n = x_.size();
    double e = 0;
    for(std::size_t s = 0; s < segments(); ++s) {
      const std::size_t a = s, b = (s + 1) % n;
      e += 0.25 * (alpha_[a] + alpha_[b]) * squared_distance(x_[a], x_[b]);
    }
    for(std::size_t i = 0; i < n; ++i) {
      if(!is_closed() && (i == 0 || i + 1 == n))
        continue;
      const auto& p = x_[(i + n - 1) % n];
      const auto& q = x_[(i + 1) % n];
      const double dx = p[0] - 2 * x_[i][0] + q[0], dy = p[1] - 2 * x_[i][1] + q[1];
      e += 0.5 * beta_[i] * (dx * dx + dy * dy);
    }
    for(const auto& p : x_)
      e += CGAL::to_double(potential_->value(Point_2(p[0], p[1])));
    for(const auto& s : anchors_)
      e += s.k * squared_distance(x_[s.i], s.a);
    for(const auto& s : links_)
      e += s.k * squared_distance(x_[s.i], x_[s.j]);
    for(const auto& r : repulsions_)
      for(const auto& p : x_)
        e += r.c / (std::max)(squared_distance(p, r.p), 1e-300);
    return e;
  }

  /*!
    One semi-implicit step (class description); returns `false` when the contour is stationary.
    \throws std::runtime_error when the potential's gradient is not finite at a point (the
    contour is left as it was before the step).
  */
  bool step()
  {
    const std::size_t n = x_.size();
    if(!factorized_ || !solver_.lu)
      factorize();
    const double c_damp = gamma_ / dt_, c_mass = mu_ / (dt_ * dt_);
    const double orientation = is_closed() && signed_area() < 0 ? -1 : 1;
    for(std::size_t i = 0; i < n; ++i) {
      const Point_2 p(x_[i][0], x_[i][1]);
      const Vector_2 g = potential_->gradient(p);
      double fx = -CGAL::to_double(g.x()), fy = -CGAL::to_double(g.y());
      if(!std::isfinite(fx) || !std::isfinite(fy))
        throw std::runtime_error(std::string(where_) + ": the potential's gradient is not finite at point " +
                                 std::to_string(i));
      for(const auto& r : repulsions_) {
        const double dx = x_[i][0] - r.p[0], dy = x_[i][1] - r.p[1];
        const double r2 = (std::max)(dx * dx + dy * dy, 1e-12);
        fx += 2 * r.c * dx / (r2 * r2);
        fy += 2 * r.c * dy / (r2 * r2);
      }
      if(kappa_ != 0) {
        const auto t = tangent(i);
        const double len = std::hypot(t[0], t[1]);
        if(len > 0) {
          const double k = orientation * kappa_ * (q_ ? q_(p) : 1.) / len;
          fx += k * t[1];
          fy -= k * t[0];
        }
      }
      if(!fixed(i)) {
        rhs_(Eigen::Index(i), 0) = (c_damp + c_mass) * x_[i][0] + c_mass * dt_ * v_[i][0] + fx;
        rhs_(Eigen::Index(i), 1) = (c_damp + c_mass) * x_[i][1] + c_mass * dt_ * v_[i][1] + fy;
      } else {
        rhs_(Eigen::Index(i), 0) = x_[i][0];
        rhs_(Eigen::Index(i), 1) = x_[i][1];
      }
    }
    for(const auto& s : anchors_)
      if(!fixed(s.i)) {
        rhs_(Eigen::Index(s.i), 0) += 2 * s.k * s.a[0];
        rhs_(Eigen::Index(s.i), 1) += 2 * s.k * s.a[1];
      }
    for(const Coupling& c : coupling_) {
      rhs_(Eigen::Index(c.row), 0) -= c.w * x_[c.fixed][0];
      rhs_(Eigen::Index(c.row), 1) -= c.w * x_[c.fixed][1];
    }
    solution_ = solver_.lu->solve(rhs_);
    double longest = 0;
    for(std::size_t i = 0; i < n; ++i) {
      double dx = solution_(Eigen::Index(i), 0) - x_[i][0], dy = solution_(Eigen::Index(i), 1) - x_[i][1];
      const double d = std::sqrt(dx * dx + dy * dy);
      if(!std::isfinite(d))
        throw std::runtime_error(std::string(where_) + ": the step diverged (a point is not finite)");
      const double cap = damping_ ? cap_[i] : max_move_;
      if(d > 0 && std::isfinite(cap)) {
        const double s = cap * std::tanh(d / cap) / d;
        dx *= s;
        dy *= s;
      }
      if(damping_) {
        const double turn = dx * move_[i][0] + dy * move_[i][1];
        if(turn < 0)
          cap_[i] = 0.5 * std::sqrt(dx * dx + dy * dy);
        else if(cap_[i] < max_move_)
          cap_[i] = (std::min)(max_move_, 1.2 * cap_[i]);
      }
      move_[i] = {dx, dy};
      longest = (std::max)(longest, dx * dx + dy * dy);
    }
    for(std::size_t i = 0; i < n; ++i) {
      const std::array<double, 2> from = x_[i];
      x_[i][0] = std::clamp(x_[i][0] + move_[i][0], domain_.xmin(), domain_.xmax());
      x_[i][1] = std::clamp(x_[i][1] + move_[i][1], domain_.ymin(), domain_.ymax());
      move_[i] = {x_[i][0] - from[0], x_[i][1] - from[1]};
      v_[i] = {move_[i][0] / dt_, move_[i][1] / dt_};
    }
    ++status_.steps;
    status_.last_move = std::sqrt(longest);
    if(spacing_ > 0 && needs_resampling()) {
      resample();
      ++status_.resamplings;
    }
    status_.converged = stationary();
    return !status_.converged;
  }

  /*!
    Runs `step()` until the contour is stationary or `number_of_iterations` steps are done;
    `visitor` (a `Visitor`) sees a `Step_report` after each step (its `energy` is filled unless
    the visitor is `Default_visitor`) and may stop the run.
  */
  template <class Visitor = Default_visitor>
  Active_contour_status run(Visitor&& visitor = Visitor())
  {
    const auto outcome = internal::run_steps(visitor, max_iterations_, "snake", [this] { return step(); },
                                             [this](Step_report& r) {
                                               r.active = x_.size();
                                               r.time = double(status_.steps) * dt_;
                                               if constexpr(!std::is_same<std::decay_t<Visitor>, Default_visitor>::value)
                                                 r.energy = energy();
                                             });
    status_.cancelled = outcome.cancelled;
    status_.seconds = outcome.seconds;
    return status();
  }
  /// @}

private:
  using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >;
  struct Coupling { std::size_t row, fixed; double w; };
  // the factorization, which a copy of the snake does not share (it factorizes again)
  struct Factorization
  {
    std::unique_ptr<Solver> lu;
    Factorization() = default;
    Factorization(const Factorization&) {}
    Factorization(Factorization&&) = default;
    Factorization& operator=(const Factorization&)
    {
      lu.reset();
      return *this;
    }
    Factorization& operator=(Factorization&&) = default;
  };
  struct Anchor { std::size_t i; std::array<double, 2> a; double k; };
  struct Link { std::size_t i, j; double k; };
  struct Repulsion { std::array<double, 2> p; double c; };
  static constexpr const char* where_ = "Active_contour_2";
  static constexpr std::size_t convergence_order = 10;

  static double squared_distance(const std::array<double, 2>& a, const std::array<double, 2>& b)
  {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
  }
  std::size_t minimum_points(double beta) const { return is_closed() || beta > 0 ? 3 : 2; }
  std::size_t segments() const { return is_closed() ? x_.size() : x_.size() - 1; }
  bool fixed(std::size_t i) const
  {
    return (i == 0 && (ends_ == Contour_ends::FIXED_FIXED || ends_ == Contour_ends::FIXED_FREE)) ||
           (i + 1 == x_.size() && (ends_ == Contour_ends::FIXED_FIXED || ends_ == Contour_ends::FREE_FIXED));
  }
  void check_index(std::size_t i) const
  {
    if(i >= x_.size())
      internal::throw_invalid_argument(where_, "point index " + std::to_string(i) + " out of range (the contour has " +
                                                 std::to_string(x_.size()) + " points)");
  }
  void check_point(const Point_2& p, const char* what) const
  {
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
      internal::throw_invalid_argument(where_, std::string("the ") + what + " is not finite");
  }
  // the data changed: the convergence test starts again, every point may move by the full maximum_move
  void restart()
  {
    history_.clear();
    cap_.assign(x_.size(), max_move_);
    status_.converged = false;
  }
  void invalidate()
  {
    factorized_ = false;
    history_.clear();
    status_.converged = false;
  }
  std::array<double, 2> tangent(std::size_t i) const
  {
    const std::size_t n = x_.size();
    const std::size_t a = is_closed() ? (i + n - 1) % n : (i == 0 ? 0 : i - 1);
    const std::size_t b = is_closed() ? (i + 1) % n : (std::min)(i + 1, n - 1);
    return {x_[b][0] - x_[a][0], x_[b][1] - x_[a][1]};
  }
  double signed_area() const
  {
    double a = 0;
    for(std::size_t i = 0, n = x_.size(); i < n; ++i) {
      const auto& p = x_[i];
      const auto& q = x_[(i + 1) % n];
      a += p[0] * q[1] - q[0] * p[1];
    }
    return 0.5 * a;
  }

  // K (internal energy and springs) + (gamma/dt + mu/dt^2) I, symmetric positive definite: the
  // rows and columns of the fixed ends are the identity, their columns' entries move to the
  // right-hand side (coupling_)
  void factorize()
  {
    const std::size_t n = x_.size();
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(9 * n + 4 * links_.size() + anchors_.size());
    coupling_.clear();
    auto add = [&](std::size_t r, std::size_t c, double w) {
      if(fixed(r))
        return;
      if(fixed(c))
        coupling_.push_back({r, c, w});
      else
        t.emplace_back(Eigen::Index(r), Eigen::Index(c), w);
    };
    for(std::size_t s = 0; s < segments(); ++s) {
      const std::size_t a = s, b = (s + 1) % n;
      const double w = 0.5 * (alpha_[a] + alpha_[b]);
      add(a, a, w), add(b, b, w), add(a, b, -w), add(b, a, -w);
    }
    for(std::size_t i = 0; i < n; ++i) {
      if(!is_closed() && (i == 0 || i + 1 == n))
        continue;
      const std::size_t idx[3] = {(i + n - 1) % n, i, (i + 1) % n};
      const double c[3] = {1, -2, 1};
      for(int p = 0; p < 3; ++p)
        for(int q = 0; q < 3; ++q)
          add(idx[p], idx[q], beta_[i] * c[p] * c[q]);
    }
    for(const auto& s : anchors_)
      add(s.i, s.i, 2 * s.k);
    for(const auto& s : links_)
      add(s.i, s.i, 2 * s.k), add(s.j, s.j, 2 * s.k), add(s.i, s.j, -2 * s.k), add(s.j, s.i, -2 * s.k);
    const double diagonal = gamma_ / dt_ + mu_ / (dt_ * dt_);
    for(std::size_t i = 0; i < n; ++i)
      t.emplace_back(Eigen::Index(i), Eigen::Index(i), fixed(i) ? 1. : diagonal);
    Eigen::SparseMatrix<double> a{Eigen::Index(n), Eigen::Index(n)};
    a.setFromTriplets(t.begin(), t.end());
    a.makeCompressed();
    solver_.lu = std::make_unique<Solver>();
    solver_.lu->compute(a);
    if(solver_.lu->info() != Eigen::Success)
      throw std::runtime_error(std::string(where_) + ": the snake's matrix could not be factorized");
    rhs_.resize(Eigen::Index(n), 2);
    move_.assign(n, {0., 0.});
    cap_.assign(n, max_move_);
    factorized_ = true;
  }

  bool needs_resampling() const
  {
    for(std::size_t s = 0; s < segments(); ++s) {
      const double d2 = squared_distance(x_[s], x_[(s + 1) % x_.size()]);
      if(d2 > 4 * spacing_ * spacing_ || d2 < 0.25 * spacing_ * spacing_)
        return true;
    }
    return false;
  }

  // uniform by arc length; weights and velocities interpolated, springs to the nearest new point
  void resample()
  {
    const std::size_t n = x_.size(), m = segments();
    std::vector<double> s(m + 1, 0.);
    for(std::size_t e = 0; e < m; ++e)
      s[e + 1] = s[e] + std::sqrt(squared_distance(x_[e], x_[(e + 1) % n]));
    const double length = s[m];
    if(!(length > 0))
      return;
    const std::size_t lo = minimum_points(*std::max_element(beta_.begin(), beta_.end()));
    const std::size_t count = (std::max)(lo, std::size_t(std::lround(length / spacing_)) + (is_closed() ? 0 : 1));
    const double h = length / double(is_closed() ? count : count - 1);
    std::vector<std::array<double, 2> > x(count), v(count);
    std::vector<double> alpha(count), beta(count);
    std::size_t e = 0;
    for(std::size_t k = 0; k < count; ++k) {
      const double t = (std::min)(double(k) * h, length);
      while(e + 1 < m && s[e + 1] < t)
        ++e;
      const double w = s[e + 1] > s[e] ? (t - s[e]) / (s[e + 1] - s[e]) : 0;
      const std::size_t a = e, b = (e + 1) % n;
      for(int c = 0; c < 2; ++c) {
        x[k][std::size_t(c)] = (1 - w) * x_[a][std::size_t(c)] + w * x_[b][std::size_t(c)];
        v[k][std::size_t(c)] = (1 - w) * v_[a][std::size_t(c)] + w * v_[b][std::size_t(c)];
      }
      alpha[k] = (1 - w) * alpha_[a] + w * alpha_[b];
      beta[k] = (1 - w) * beta_[a] + w * beta_[b];
    }
    if(!is_closed())
      x.back() = x_.back(); // the ends stay where they were
    auto new_index = [&](std::size_t i) {
      const std::size_t k = std::size_t(std::lround(s[i] / h));
      return is_closed() ? k % count : (std::min)(k, count - 1);
    };
    for(auto& a : anchors_)
      a.i = new_index(a.i);
    for(auto& l : links_)
      l.i = new_index(l.i), l.j = new_index(l.j);
    x_ = std::move(x);
    v_ = std::move(v);
    alpha_ = std::move(alpha);
    beta_ = std::move(beta);
    invalidate();
  }

  // scikit-image's test: every 11th step, the smallest over the 10 saved configurations of the
  // largest |dx| + |dy| of a point
  bool stationary()
  {
    if(tolerance_ <= 0)
      return false;
    const std::size_t j = phase_++ % (convergence_order + 1);
    if(j < convergence_order) {
      history_.resize(convergence_order);
      history_[j] = x_;
      return false;
    }
    double best = std::numeric_limits<double>::infinity();
    for(const auto& h : history_) {
      if(h.size() != x_.size())
        return false; // resampled in between
      double worst = 0;
      for(std::size_t i = 0; i < x_.size(); ++i)
        worst = (std::max)(worst, std::abs(h[i][0] - x_[i][0]) + std::abs(h[i][1] - x_[i][1]));
      best = (std::min)(best, worst);
    }
    return best < tolerance_;
  }

  const ScalarField* potential_;
  Contour_ends ends_ = Contour_ends::CLOSED;
  std::vector<std::array<double, 2> > x_, v_, move_;
  std::vector<double> alpha_, beta_, cap_;
  std::vector<Anchor> anchors_;
  std::vector<Link> links_;
  std::vector<Repulsion> repulsions_;
  std::function<double(const Point_2&)> q_;
  CGAL::Bbox_2 domain_;
  bool damping_ = true;
  double gamma_ = 0.01, mu_ = 0, dt_ = 1, kappa_ = 0, max_move_ = 0, spacing_ = 0, tolerance_ = 0.1;
  std::size_t max_iterations_ = 2500, phase_ = 0;
  std::vector<std::vector<std::array<double, 2> > > history_;
  bool factorized_ = false;
  Factorization solver_;
  std::vector<Coupling> coupling_;
  Eigen::Matrix<double, Eigen::Dynamic, 2> rhs_, solution_;
  Active_contour_status status_;
};

/*!
  \ingroup PkgDeformableSurfaceSnakes
  Moves the snake `contour` (changed in place; it may gain or lose points with a `point_spacing`)
  on `potential` until it is stationary or `np`'s `number_of_iterations` are done: the one-call
  form of `Active_contour_2` (the same named parameters), and:
  \cgalNamedParamsBegin
    \cgalParamNBegin{visitor}
      \cgalParamDescription{sees a `Step_report` after each step and may stop the run (see `Active_contour_2::run()`)}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \throws std::invalid_argument as the constructor of `Active_contour_2` (`contour` is unchanged).
*/
template <class GeomTraits, class ScalarField, class NamedParameters = parameters::Default_named_parameters>
Active_contour_status evolve_active_contour(std::vector<typename GeomTraits::Point_2>& contour, const ScalarField& potential,
                                            const NamedParameters& np = parameters::default_values())
{
  Active_contour_2<GeomTraits, ScalarField> snake(contour, potential, np);
  auto visitor = parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  const Active_contour_status status = snake.run(visitor);
  contour = snake.points();
  return status;
}

/*!
  \ingroup PkgDeformableSurfaceSnakes
  Tracks a contour over a sequence of potentials (one per frame of an image sequence): the snake
  starts at `contour` on the first frame, and each next frame starts from the previous result, so
  the snake follows a moving object. Writes one contour (`std::vector<Point_2>`) per frame to `out`
  and returns the status of each frame's run.
  \tparam ScalarFieldRange a range of `ScalarField_2` models (for example `Image_field_2` from
          `snake_image_potential()`).
  \throws std::invalid_argument on an empty range or as the constructor of `Active_contour_2`.
*/
template <class GeomTraits, class ScalarFieldRange, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
std::vector<Active_contour_status> track_active_contour(const std::vector<typename GeomTraits::Point_2>& contour,
                                                        const ScalarFieldRange& frames, OutputIterator out,
                                                        const NamedParameters& np = parameters::default_values())
{
  using Field = std::decay_t<decltype(*std::begin(frames))>;
  auto it = std::begin(frames);
  if(it == std::end(frames))
    internal::throw_invalid_argument("track_active_contour", "the sequence of frames is empty");
  Active_contour_2<GeomTraits, Field> snake(contour, *it, np);
  std::vector<Active_contour_status> statuses;
  for(; it != std::end(frames); ++it) {
    snake.set_potential(*it);
    statuses.push_back(snake.run());
    *out++ = snake.points();
  }
  return statuses;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
