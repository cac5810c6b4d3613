// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: the dimension-independent narrow-band level-set engine behind Level_set_2 and
// Level_set_3 (storage, reinitialization by fast marching, upwind / WENO steps, convergence).
// Included by level_set.h after Level_set_scheme and Level_set_status, which it uses.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_LEVEL_SET_ENGINE_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_LEVEL_SET_ENGINE_H

#ifndef CGAL_DEFORMABLE_SURFACE_LEVEL_SET_H
#error "include <DeformableSurface/level_set.h>"
#endif

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class GeomTraits, int D>
struct Level_set_dimension;

template <class GeomTraits>
struct Level_set_dimension<GeomTraits, 2>
{
  using Point = typename GeomTraits::Point_2;
  using Vector = typename GeomTraits::Vector_2;
  using Front = Front_point_2<GeomTraits>;
  static Point point(const std::array<double, 2>& c) { return Point(c[0], c[1]); }
  static Vector vector(const std::array<double, 2>& c) { return Vector(c[0], c[1]); }
  static std::array<double, 2> coords(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }
};

template <class GeomTraits>
struct Level_set_dimension<GeomTraits, 3>
{
  using Point = typename GeomTraits::Point_3;
  using Vector = typename GeomTraits::Vector_3;
  using Front = Front_point<GeomTraits>;
  static Point point(const std::array<double, 3>& c) { return Point(c[0], c[1], c[2]); }
  static Vector vector(const std::array<double, 3>& c) { return Vector(c[0], c[1], c[2]); }
  static std::array<double, 3> coords(const Point& p)
  {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
};

// The `visitor` named parameter, or a default-constructed Visitor when none is given (so that a
// std::reference_wrapper visitor needs no default).
template <class Visitor, class NamedParameters>
Visitor visitor_parameter(const NamedParameters& np)
{
  if constexpr(parameters::is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value)
    return Visitor();
  else
    return Visitor(parameters::get_parameter(np, CGAL::internal_np::visitor));
}

// The one-sided HJ-WENO5 derivative from the five differences v1..v5 (Jiang-Peng).
inline double weno5(double v1, double v2, double v3, double v4, double v5)
{
  const double p1 = v1 / 3 - 7 * v2 / 6 + 11 * v3 / 6;
  const double p2 = -v2 / 6 + 5 * v3 / 6 + v4 / 3;
  const double p3 = v3 / 3 + 5 * v4 / 6 - v5 / 6;
  const double s1 = 13.0 / 12 * (v1 - 2 * v2 + v3) * (v1 - 2 * v2 + v3) + 0.25 * (v1 - 4 * v2 + 3 * v3) * (v1 - 4 * v2 + 3 * v3);
  const double s2 = 13.0 / 12 * (v2 - 2 * v3 + v4) * (v2 - 2 * v3 + v4) + 0.25 * (v2 - v4) * (v2 - v4);
  const double s3 = 13.0 / 12 * (v3 - 2 * v4 + v5) * (v3 - 2 * v4 + v5) + 0.25 * (3 * v3 - 4 * v4 + v5) * (3 * v3 - 4 * v4 + v5);
  const double eps = 1e-6 * (std::max)({v1 * v1, v2 * v2, v3 * v3, v4 * v4, v5 * v5}) + 1e-99;
  const double a1 = 0.1 / ((s1 + eps) * (s1 + eps));
  const double a2 = 0.6 / ((s2 + eps) * (s2 + eps));
  const double a3 = 0.3 / ((s3 + eps) * (s3 + eps));
  return (a1 * p1 + a2 * p2 + a3 * p3) / (a1 + a2 + a3);
}

template <int D, class GeomTraits, class Speed, class ConcurrencyTag>
class Level_set_engine
{
public:
  using Dim = Level_set_dimension<GeomTraits, D>;
  using Index = std::array<std::size_t, D>;
  using Coords = std::array<double, D>;
  using Front = typename Dim::Front;

  static constexpr std::size_t stationary_steps = 10;
  static constexpr std::size_t default_maximum_iterations = 10000;
  static constexpr std::size_t steps_between_rebuilds = 20;

  template <class NamedParameters>
  Level_set_engine(const Index& dims, const Coords& spacing, const Coords& origin, Speed speed,
                   const NamedParameters& np, const char* where)
    : where_(where), dims_(dims), spacing_(spacing), origin_(origin), speed_(std::move(speed))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    std::size_t n = 1;
    for(int a = 0; a < D; ++a) {
      if(dims_[a] == 0)
        throw_invalid_argument(where_, "the grid is empty (dimension " + std::to_string(a) + " is 0)");
      check_positive(spacing_[a], where_, "spacing");
      if(!std::isfinite(origin_[a]))
        throw_invalid_argument(where_, "the origin is not finite");
      if(n > (std::size_t(1) << 40) / dims_[a])
        throw_invalid_argument(where_, "the grid has too many samples");
      stride_[a] = n;
      n *= dims_[a];
    }
    for(int a = 0; a < D; ++a)
      inv_spacing_[a] = 1 / spacing_[a];
    hmin_ = *std::min_element(spacing_.begin(), spacing_.end());
    hmax_ = *std::max_element(spacing_.begin(), spacing_.end());
    scheme_ = choose_parameter(get_parameter(np, internal_np::spatial_scheme), Level_set_scheme::FIRST_ORDER_UPWIND);
    const double min_width = scheme_ == Level_set_scheme::WENO5 ? 4 : 2;
    width_ = double(choose_parameter(get_parameter(np, internal_np::narrow_band_width),
                                     scheme_ == Level_set_scheme::WENO5 ? 5.0 : 3.0));
    if(!(std::isfinite(width_) && width_ >= min_width))
      throw_invalid_argument(where_, "parameter 'narrow_band_width' must be at least " +
                                       std::to_string(int(min_width)) + " cells for this scheme");
    cfl_ = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.5));
    if(!(cfl_ > 0 && cfl_ <= 1))
      throw_invalid_argument(where_, "parameter 'cfl_number' must be in (0, 1]");
    fixed_dt_ = double(choose_parameter(get_parameter(np, internal_np::time_step), 0.0));
    check_non_negative(fixed_dt_, where_, "time_step");
    const std::size_t iterations =
      std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 0));
    max_iterations_ = iterations == 0 ? default_maximum_iterations : iterations;
    tolerance_ = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 1e-3));
    check_non_negative(tolerance_, where_, "convergence_tolerance");
    far_ = (width_ + 1) * hmax_;
    phi_.assign(n, far_);
    status_.assign(n, 0);
  }

  // --- grid -------------------------------------------------------------------------------------

  const Index& dims() const { return dims_; }
  const Coords& spacing() const { return spacing_; }
  const Coords& origin() const { return origin_; }
  std::size_t size() const { return phi_.size(); }
  const std::vector<double>& values() const { return phi_; }
  const std::vector<std::size_t>& band() const { return band_; }
  double far_value() const { return far_; }
  double band_half_width() const { return width_ * hmin_; }
  const Speed& speed() const { return speed_; }
  std::size_t maximum_iterations() const { return max_iterations_; }

  Index unravel(std::size_t l) const
  {
    Index i;
    for(int a = 0; a < D; ++a) {
      i[a] = l % dims_[a];
      l /= dims_[a];
    }
    return i;
  }
  std::size_t linear(const Index& i) const
  {
    std::size_t l = 0;
    for(int a = 0; a < D; ++a)
      l += i[a] * stride_[a];
    return l;
  }
  Coords position(const Index& i) const
  {
    Coords p;
    for(int a = 0; a < D; ++a)
      p[a] = origin_[a] + double(i[a]) * spacing_[a];
    return p;
  }
  // The continuous grid coordinates of p (not rounded); NaN-safe callers check the range.
  Coords grid_coordinates(const Coords& p) const
  {
    Coords t;
    for(int a = 0; a < D; ++a)
      t[a] = (p[a] - origin_[a]) / spacing_[a];
    return t;
  }
  bool contains(const Coords& p) const
  {
    const Coords t = grid_coordinates(p);
    for(int a = 0; a < D; ++a)
      if(!(t[a] >= 0 && t[a] <= double(dims_[a] - 1)))
        return false;
    return true;
  }

  // --- initialization ----------------------------------------------------------------------------

  // How a rebuild finds the distance of the samples next to the front.
  enum class Interface
  {
    KEEP,     // |phi| already is the distance (exact initial values)
    CROSSING, // from the crossings along the axes (a mask: phi is a step)
    NEWTON    // |phi| / |grad phi|, at most the crossing distance (a smooth phi)
  };

  // phi from signed values at every sample (negative inside), then a rebuild as a signed distance.
  template <class Values>
  void initialize(const Values& values, const char* what, Interface mode = Interface::NEWTON)
  {
    for(std::size_t l = 0; l < phi_.size(); ++l) {
      const double v = values(l);
      if(std::isnan(v))
        throw_invalid_argument(where_, std::string(what) + ": a value is NaN");
      phi_[l] = std::clamp(v, -far_, far_);
      status_[l] = 0;
    }
    band_.clear();
    front_.clear();
    rebuild(true, mode);
    // a second Newton pass: on a phi that already is nearly a distance, it is much more accurate
    if(mode == Interface::NEWTON && !band_.empty())
      rebuild(false, mode);
    if(band_.empty())
      throw_invalid_argument(where_, std::string(what) + ": the initial front is empty (no sample inside, or none outside)");
    time_ = 0;
    iterations_ = 0;
    reinitializations_ = 0;
    moved_ = 0;
    steps_since_rebuild_ = 0;
    calm_ = 0;
    converged_ = vanished_ = false;
    last_dt_ = front_change_ = 0;
  }

  // --- evolution ----------------------------------------------------------------------------------

  bool step()
  {
    if(band_.empty()) {
      vanished_ = true;
      return false;
    }
    const std::size_t n = band_.size();
    rate_.resize(n);
    bound_.resize(n);
    if constexpr(Terms_depend_on_position_only<Speed>::value)
      if(!terms_cached_)
        terms_cache_.resize(n);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { evaluate(i); }, 256);
    for(std::size_t i = 0; i < n; ++i)
      if(!std::isfinite(rate_[i])) {
        // phi is unchanged: the step is not taken
        const auto p = position(unravel(band_[i]));
        std::string at;
        for(int a = 0; a < D; ++a)
          at += (a ? ", " : "") + std::to_string(p[a]);
        throw std::runtime_error(std::string(where_) + ": the speed is not finite at the sample (" + at + ")");
      }
    terms_cached_ = true;
    double max_bound = 0;
    for(std::size_t i = 0; i < n; ++i)
      max_bound = (std::max)(max_bound, bound_[i]);
    const double dt = fixed_dt_ > 0 ? fixed_dt_ : (max_bound > 0 ? cfl_ / max_bound : 0);
    double max_change = 0;
    for(std::size_t i = 0; i < n; ++i) {
      double& p = phi_[band_[i]];
      const double d = -dt * rate_[i];
      if(std::abs(p) <= 0.5 * hmin_) // the motion of the front (not of the band) decides when to rebuild
        max_change = (std::max)(max_change, std::abs(d));
      p = std::clamp(p + d, -far_, far_);
    }
    time_ += dt;
    last_dt_ = dt;
    ++iterations_;
    moved_ += max_change;
    ++steps_since_rebuild_;
    if(moved_ >= hmin_ || steps_since_rebuild_ >= steps_between_rebuilds)
      reinitialize();
    if(band_.empty())
      vanished_ = true;
    converged_ = !vanished_ && calm_ >= stationary_steps;
    return !(converged_ || vanished_);
  }

  void reinitialize()
  {
    rebuild(false, Interface::NEWTON);
    moved_ = 0;
    steps_since_rebuild_ = 0;
  }

  template <class Visitor>
  Level_set_status run(Visitor& visitor)
  {
    const auto start = std::chrono::steady_clock::now();
    Level_set_status status;
    const std::size_t first = iterations_;
    while(iterations_ - first < max_iterations_) {
      const bool go_on = step();
      const Step_report report = step_report(first, "evolving");
      if(!visit_step(visitor, report)) {
        status.cancelled = true;
        break;
      }
      if(!go_on)
        break;
    }
    visit_finish(visitor, step_report(first, converged_ ? "converged" : (vanished_ ? "vanished" : "stopped")));
    fill(status);
    status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return status;
  }

  // What the visitor is told, in a run that started at step `first`.
  Step_report step_report(std::size_t first, const char* phase) const
  {
    Step_report r;
    r.iteration = iterations_;
    r.maximum_iterations = first + max_iterations_;
    r.active = band_.size();
    r.energy = front_change_;
    r.time = time_;
    r.phase = phase;
    return r;
  }

  void fill(Level_set_status& s) const
  {
    s.iterations = iterations_;
    s.reinitializations = reinitializations_;
    s.band_size = band_.size();
    s.time = time_;
    s.last_time_step = last_dt_;
    s.front_change = front_change_;
    s.converged = converged_;
    s.vanished = vanished_;
  }

  double time() const { return time_; }
  std::size_t iterations() const { return iterations_; }
  bool is_converged() const { return converged_; }
  bool has_vanished() const { return vanished_; }

private:
  // phi at sample idx + o e_a, the index clamped to the grid (the field is extended by replication);
  // `interior` samples are at least 3 samples from the grid's border and need no clamping
  template <bool interior>
  double shifted(std::size_t l, const Index& idx, int a, long o) const
  {
    if constexpr(interior)
      return phi_[std::size_t(long(l) + o * long(stride_[a]))];
    const long t = std::clamp(long(idx[a]) + o, 0L, long(dims_[a]) - 1);
    return phi_[std::size_t(long(l) + (t - long(idx[a])) * long(stride_[a]))];
  }
  template <bool interior>
  double shifted2(std::size_t l, const Index& idx, int a, long oa, int b, long ob) const
  {
    if constexpr(interior)
      return phi_[std::size_t(long(l) + oa * long(stride_[a]) + ob * long(stride_[b]))];
    const long ta = std::clamp(long(idx[a]) + oa, 0L, long(dims_[a]) - 1);
    const long tb = std::clamp(long(idx[b]) + ob, 0L, long(dims_[b]) - 1);
    return phi_[std::size_t(long(l) + (ta - long(idx[a])) * long(stride_[a]) + (tb - long(idx[b])) * long(stride_[b]))];
  }

  void evaluate(std::size_t i)
  {
    const std::size_t l = band_[i];
    const Index idx = unravel(l);
    bool interior = true;
    for(int a = 0; a < D; ++a)
      interior = interior && idx[a] >= 3 && idx[a] + 3 < dims_[a];
    if(interior)
      evaluate<true>(i, l, idx);
    else
      evaluate<false>(i, l, idx);
  }

  // The rate d(phi)/dt = -rate_[i] of band sample i and the bound of its stable time step.
  template <bool interior>
  void evaluate(std::size_t i, std::size_t l, const Index& idx)
  {
    const double p0 = phi_[l];
    Coords dm, dp, c, cc;
    for(int a = 0; a < D; ++a) {
      const double ih = inv_spacing_[a];
      const double m1 = shifted<interior>(l, idx, a, -1), p1 = shifted<interior>(l, idx, a, 1);
      if(scheme_ == Level_set_scheme::WENO5) {
        const double m3 = shifted<interior>(l, idx, a, -3), m2 = shifted<interior>(l, idx, a, -2);
        const double p2 = shifted<interior>(l, idx, a, 2), p3 = shifted<interior>(l, idx, a, 3);
        const double d1 = (m2 - m3) * ih, d2 = (m1 - m2) * ih, d3 = (p0 - m1) * ih, d4 = (p1 - p0) * ih,
                     d5 = (p2 - p1) * ih, d6 = (p3 - p2) * ih;
        dm[a] = weno5(d1, d2, d3, d4, d5);
        dp[a] = weno5(d6, d5, d4, d3, d2);
      } else {
        dm[a] = (p0 - m1) * ih;
        dp[a] = (p1 - p0) * ih;
      }
      c[a] = 0.5 * (p1 - m1) * ih;
      cc[a] = (p1 - 2 * p0 + m1) * ih * ih;
    }
    double g2 = 0;
    for(int a = 0; a < D; ++a)
      g2 += c[a] * c[a];
    const double gn = std::sqrt(g2);
    // the curvature, limited to what the grid resolves, and kg = curvature |grad phi|
    const double max_div = double(D - 1) / hmin_;
    const double factor = D == 3 ? 0.5 : 1.0; // H = -div(n) / 2 in 3D, k = -div(n) in 2D
    double curvature = 0, kg = 0;
    Coords normal;
    normal.fill(0);
    double laplacian = 0;
    for(int a = 0; a < D; ++a)
      laplacian += cc[a];
    if(gn > 1e-2 * std::abs(laplacian) * hmin_ && gn > 0) {
      double num = 0;
      for(int a = 0; a < D; ++a)
        num += cc[a] * (g2 - c[a] * c[a]);
      for(int a = 0; a < D; ++a)
        for(int b = a + 1; b < D; ++b) {
          const double cab = (shifted2<interior>(l, idx, a, 1, b, 1) - shifted2<interior>(l, idx, a, 1, b, -1) -
                              shifted2<interior>(l, idx, a, -1, b, 1) + shifted2<interior>(l, idx, a, -1, b, -1)) *
                             (0.25 * inv_spacing_[a] * inv_spacing_[b]);
          num -= 2 * c[a] * c[b] * cab;
        }
      const double div = std::clamp(num / (g2 * gn), -max_div, max_div);
      curvature = -factor * div;
      kg = curvature * gn;
      for(int a = 0; a < D; ++a)
        normal[a] = c[a] / gn;
    } else {
      // a (near) critical point of phi, such as the last sample of a vanishing region: the
      // tangential Laplacian averaged over the directions, (D - 1) / D of the Laplacian
      curvature = -factor * std::clamp(laplacian, -max_div / hmin_, max_div / hmin_) * hmin_;
      curvature = std::clamp(curvature, -factor * max_div, factor * max_div);
      kg = -factor * double(D - 1) / double(D) * laplacian;
    }
    Front q;
    q.position = Dim::point(position(idx));
    q.normal = Dim::vector(normal);
    q.curvature = curvature;
    q.time = time_;
    double propagation, b;
    Coords advection;
    advection.fill(0);
    if constexpr(Has_speed_terms<Speed, Front>::value) {
      // terms that read the position only are kept per band sample until the band is rebuilt
      constexpr bool cached = Terms_depend_on_position_only<Speed>::value;
      if(!cached || !terms_cached_) {
        const auto t = speed_.terms(q);
        propagation = t.propagation;
        b = t.curvature_weight;
        for(int a = 0; a < D; ++a)
          advection[a] = CGAL::to_double(t.advection[a]);
        if constexpr(cached)
          terms_cache_[i] = {propagation, b, advection};
      } else {
        propagation = terms_cache_[i].propagation;
        b = terms_cache_[i].curvature_weight;
        advection = terms_cache_[i].advection;
      }
    } else {
      // a speed without terms(): linearized in the curvature, F = F0 + b H, F0 upwinded
      const double f = double(speed_(q));
      q.curvature = curvature + 1;
      b = double(speed_(q)) - f;
      propagation = f - b * curvature;
    }
    // propagation |grad phi| upwinded (Osher-Sethian)
    double up2 = 0;
    for(int a = 0; a < D; ++a) {
      if(propagation > 0) {
        const double x = (std::max)(dm[a], 0.0), y = (std::min)(dp[a], 0.0);
        up2 += x * x + y * y;
      } else {
        const double x = (std::min)(dm[a], 0.0), y = (std::max)(dp[a], 0.0);
        up2 += x * x + y * y;
      }
    }
    double rate = propagation * std::sqrt(up2) + b * kg;
    double speed_bound = std::abs(propagation);
    for(int a = 0; a < D; ++a) {
      rate += advection[a] * (advection[a] > 0 ? dm[a] : dp[a]);
      speed_bound += std::abs(advection[a]);
    }
    // the curvature term is a diffusion with coefficient |b| (2D) or |b| / 2 (3D)
    const double diffusion = std::abs(b) * (D == 3 ? 0.5 : 1.0);
    bool finite_speed = std::isfinite(propagation) && std::isfinite(b);
    for(int a = 0; a < D; ++a)
      finite_speed = finite_speed && std::isfinite(advection[a]);
    // a speed that is not finite is reported by step() (NaN here); a finite speed whose rate
    // overflows does not move the sample
    rate_[i] = !finite_speed ? std::numeric_limits<double>::quiet_NaN() : (std::isfinite(rate) ? rate : 0);
    const double bound = speed_bound / hmin_ + 2 * D * diffusion / (hmin_ * hmin_);
    bound_[i] = std::isfinite(bound) ? bound : 0;
  }

  // The distance from sample l to the front along the axes where a neighbour has the other sign, or
  // -1 when no neighbour has. Along an axis, the crossing is the root of the quadratic through the two
  // samples whose second difference is the smaller of the two one-sided ones (the sub-cell fix of
  // Russo-Smereka and Min-Gibou; linear when the field is straight), and the distances along the
  // axes combine as for a plane.
  double crossing_distance(std::size_t l, Interface mode) const
  {
    const double p = phi_[l];
    const bool inside = p < 0;
    const Index idx = unravel(l);
    double inv2 = 0;
    bool any = false;
    for(int a = 0; a < D; ++a) {
      double best = std::numeric_limits<double>::infinity();
      const double h = spacing_[a];
      for(long o : {-1L, 1L}) {
        const long t = long(idx[a]) + o;
        if(t < 0 || t >= long(dims_[a]))
          continue;
        const long step = o * long(stride_[a]);
        const double q = phi_[std::size_t(long(l) + step)];
        if((q < 0) == inside)
          continue;
        const double den = std::abs(p) + std::abs(q);
        double x = den > 0 ? std::abs(p) / den : 0.0; // in cells, linear
        // one-sided second differences at l and at the neighbour
        double d2 = std::numeric_limits<double>::infinity();
        const long tb = long(idx[a]) - o, tf = t + o;
        if(tb >= 0 && tb < long(dims_[a]))
          d2 = phi_[std::size_t(long(l) - step)] - 2 * p + q;
        if(tf >= 0 && tf < long(dims_[a])) {
          const double d2f = p - 2 * q + phi_[std::size_t(long(l) + 2 * step)];
          if(std::abs(d2f) < std::abs(d2))
            d2 = d2f;
        }
        if(std::isfinite(d2) && std::abs(d2) > 1e-12 * den) {
          // p + (q - p - d2 / 2) x + d2 / 2 x^2 = 0 on [0, 1]
          const double c2 = d2 / 2, c1 = q - p - c2, c0 = p;
          const double disc = c1 * c1 - 4 * c2 * c0;
          if(disc >= 0) {
            const double sq = std::sqrt(disc);
            const double r1 = (-c1 - sq) / (2 * c2), r2 = (-c1 + sq) / (2 * c2);
            const double r = std::abs(r1 - x) < std::abs(r2 - x) ? r1 : r2;
            if(r >= 0 && r <= 1)
              x = r;
          }
        }
        best = (std::min)(best, h * x);
      }
      if(best == std::numeric_limits<double>::infinity())
        continue;
      if(best == 0)
        return 0;
      any = true;
      inv2 += 1 / (best * best);
    }
    if(!any)
      return -1;
    const double crossing = 1 / std::sqrt(inv2);
    if(mode == Interface::KEEP)
      return (std::min)(std::abs(p), crossing);
    if(mode == Interface::CROSSING)
      return crossing;
    // Newton: |phi| / |grad phi| with central differences, which keeps a front that already is at
    // a distance where it is (the crossings alone bias a curved front towards its inside by the
    // sagitta of a cell's chord at every rebuild)
    double g2 = 0;
    for(int a = 0; a < D; ++a) {
      const double lo = idx[a] > 0 ? phi_[l - stride_[a]] : p;
      const double hi = idx[a] + 1 < dims_[a] ? phi_[l + stride_[a]] : p;
      const double span = double((idx[a] > 0) + (idx[a] + 1 < dims_[a])) * spacing_[a];
      const double g = span > 0 ? (hi - lo) / span : 0;
      g2 += g * g;
    }
    const double newton = g2 > 0 ? std::abs(p) / std::sqrt(g2) : crossing;
    return (std::min)(newton, crossing);
  }

  // The upwind solution of |grad T| = 1 at m from its accepted neighbours, second order along an
  // axis where the next sample is accepted and closer (Sethian's second-order fast marching: the
  // difference (3 T - 4 T1 + T2) / 2h is the first-order one from (4 T1 - T2) / 3 at 2h / 3).
  double eikonal(std::size_t m, const Index& idx) const
  {
    std::array<std::pair<double, double>, D> t;
    int k = 0;
    for(int a = 0; a < D; ++a) {
      double best = std::numeric_limits<double>::infinity(), h = spacing_[a];
      for(long o : {-1L, 1L}) {
        const long s = long(idx[a]) + o;
        if(s < 0 || s >= long(dims_[a]))
          continue;
        const std::size_t nb = std::size_t(long(m) + o * long(stride_[a]));
        if(status_[nb] != 1)
          continue;
        const double t1 = std::abs(phi_[nb]);
        double value = t1, step = spacing_[a];
        const long s2 = s + o;
        if(s2 >= 0 && s2 < long(dims_[a])) {
          const std::size_t nb2 = std::size_t(long(nb) + o * long(stride_[a]));
          const double t2 = std::abs(phi_[nb2]);
          if(status_[nb2] == 1 && t2 <= t1 && (phi_[nb2] < 0) == (phi_[nb] < 0)) {
            value = (4 * t1 - t2) / 3;
            step = 2 * spacing_[a] / 3;
          }
        }
        if(value < best) {
          best = value;
          h = step;
        }
      }
      if(best < std::numeric_limits<double>::infinity())
        t[std::size_t(k++)] = {best, h};
    }
    for(int j = 1; j < k; ++j) // at most three entries: insertion sort
      for(int q = j; q > 0 && t[std::size_t(q)] < t[std::size_t(q - 1)]; --q)
        std::swap(t[std::size_t(q)], t[std::size_t(q - 1)]);
    double T = std::numeric_limits<double>::infinity(), A = 0, B = 0, C = 0;
    for(int j = 0; j < k; ++j) {
      const double tj = t[std::size_t(j)].first, hj = t[std::size_t(j)].second;
      if(j > 0 && T <= tj)
        break;
      const double w = 1 / (hj * hj);
      A += w;
      B -= 2 * tj * w;
      C += tj * tj * w;
      const double disc = B * B - 4 * A * (C - 1);
      T = (-B + std::sqrt((std::max)(disc, 0.0))) / (2 * A);
    }
    return T;
  }

  void relax(std::size_t m, const Index& idx)
  {
    const double T = eikonal(m, idx);
    if(!(T <= width_ * hmin_) || !(T < std::abs(phi_[m])))
      return;
    phi_[m] = phi_[m] < 0 ? -T : T;
    status_[m] = 2;
    heap_.emplace_back(T, m);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }

  // relax() every neighbour of sample m (at idx) that is not in the band yet
  void relax_neighbors(std::size_t m, const Index& idx)
  {
    for(int a = 0; a < D; ++a) {
      Index k = idx;
      if(idx[a] > 0 && status_[m - stride_[a]] != 1) {
        k[a] = idx[a] - 1;
        relax(m - stride_[a], k);
      }
      if(idx[a] + 1 < dims_[a] && status_[m + stride_[a]] != 1) {
        k[a] = idx[a] + 1;
        relax(m + stride_[a], k);
      }
    }
  }

  // How far the front moved since the previous rebuild, per step: the RMS change of the distances
  // of the samples next to it (a sample that is next to the front at one rebuild only counts its
  // distance). Measured from rebuild to rebuild, because between rebuilds the samples near a
  // stationary front drift (each moves at the speed of its own position) and the rebuild resets them.
  void measure_front_change()
  {
    std::swap(front_, previous_front_);
    front_.clear();
    for(std::size_t l : band_)
      front_.emplace_back(l, phi_[l]);
    std::sort(front_.begin(), front_.end());
    if(previous_front_.empty() || steps_since_rebuild_ == 0)
      return;
    double sum2 = 0;
    std::size_t count = 0;
    auto a = previous_front_.begin(), b = front_.begin();
    while(a != previous_front_.end() || b != front_.end()) {
      double d;
      if(b == front_.end() || (a != previous_front_.end() && a->first < b->first))
        d = (a++)->second;
      else if(a == previous_front_.end() || b->first < a->first)
        d = (b++)->second;
      else
        d = (b++)->second - (a++)->second;
      sum2 += d * d;
      ++count;
    }
    front_change_ = std::sqrt(sum2 / double(count)) / hmin_ / double(steps_since_rebuild_);
    calm_ = front_change_ <= tolerance_ ? calm_ + steps_since_rebuild_ : 0;
  }

  // Rebuilds the band as the signed distance to the front up to the band's half width (fast
  // marching from the samples next to the front). `full` scans the whole grid for the front, else
  // the current band only.
  void rebuild(bool full, Interface mode)
  {
    const std::size_t n = full ? phi_.size() : band_.size();
    crossing_.resize(n);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { crossing_[i] = crossing_distance(full ? i : band_[i], mode); }, 1024);
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t l = full ? i : band_[i];
      status_[l] = 0;
      const bool inside = phi_[l] < 0;
      phi_[l] = inside ? -far_ : far_;
      if(crossing_[i] >= 0)
        phi_[l] = inside ? -crossing_[i] : crossing_[i];
    }
    next_band_.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(crossing_[i] >= 0) {
        const std::size_t l = full ? i : band_[i];
        status_[l] = 1;
        next_band_.push_back(l);
      }
    band_.swap(next_band_); // (both keep their capacity: no allocation per rebuild)
    terms_cached_ = false;
    measure_front_change();
    heap_.clear();
    const std::size_t seeds = band_.size();
    for(std::size_t i = 0; i < seeds; ++i)
      relax_neighbors(band_[i], unravel(band_[i]));
    while(!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const auto [T, m] = heap_.back();
      heap_.pop_back();
      if(status_[m] == 1 || T != std::abs(phi_[m]))
        continue;
      status_[m] = 1;
      band_.push_back(m);
      relax_neighbors(m, unravel(m));
    }
    // in memory order, so that a step streams through phi and the image instead of jumping
    std::sort(band_.begin(), band_.end());
    ++reinitializations_;
  }

  const char* where_;
  Index dims_{};
  Coords spacing_{}, origin_{}, inv_spacing_{};
  Index stride_{};
  double hmin_ = 1, hmax_ = 1;
  Speed speed_;
  Level_set_scheme scheme_ = Level_set_scheme::FIRST_ORDER_UPWIND;
  double width_ = 3, cfl_ = 0.5, fixed_dt_ = 0, tolerance_ = 1e-3, far_ = 4;
  std::size_t max_iterations_ = default_maximum_iterations;

  std::vector<double> phi_;
  std::vector<unsigned char> status_; // 0 far, 1 in the band (accepted), 2 tentative
  std::vector<std::size_t> band_, next_band_;
  std::vector<double> rate_, bound_, crossing_;
  struct Cached_terms
  {
    double propagation, curvature_weight;
    Coords advection;
  };
  std::vector<Cached_terms> terms_cache_; // per band sample, when the speed's terms read the position only
  bool terms_cached_ = false;
  std::vector<std::pair<std::size_t, double> > front_, previous_front_; // the samples next to the front, sorted
  std::vector<std::pair<double, std::size_t> > heap_;

  double time_ = 0, last_dt_ = 0, front_change_ = 0, moved_ = 0;
  std::size_t iterations_ = 0, reinitializations_ = 0, steps_since_rebuild_ = 0, calm_ = 0;
  bool converged_ = false, vanished_ = false;
};

} // namespace internal
/// \endcond

} // namespace Deformable_surface
} // namespace CGAL

#endif
