// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_TOPOLOGY_ADAPTIVE_SNAKE_2_H
#define CGAL_DEFORMABLE_SURFACE_TOPOLOGY_ADAPTIVE_SNAKE_2_H

/// \file topology_adaptive_snake_2.h
/// The T-snake (McInerney, Terzopoulos): `Topology_adaptive_snake_2`, `Image_threshold_inflation`.

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_2.h>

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
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSnakes
  The inflation sign of a T-snake (McInerney and Terzopoulos): `+1` where the image is in the
  object (`I >= threshold`, or `I <= threshold` for a dark object), `-1` elsewhere, so that the
  pressure `kappa q(x) n` pushes the contour out inside the object and in outside it, and the
  contour stops at the object's boundary from either side.
*/
template <class GeomTraits>
class Image_threshold_inflation
{
public:
  using Point_2 = typename GeomTraits::Point_2; ///< the point type
  /// The sign from `image` (kept by pointer) and `threshold`; a `dark_object` is below it.
  Image_threshold_inflation(const Image_field_2<GeomTraits>& image, double threshold, bool dark_object = false)
    : image_(&image), threshold_(threshold), dark_(dark_object)
  {
    if(!std::isfinite(threshold))
      internal::throw_invalid_argument("Image_threshold_inflation", "the threshold is not finite");
  }
  /// `+1` in the object, `-1` outside.
  double operator()(const Point_2& p) const
  {
    const double v = CGAL::to_double(image_->value(p));
    return (dark_ ? v <= threshold_ : v >= threshold_) ? 1. : -1.;
  }

private:
  const Image_field_2<GeomTraits>* image_;
  double threshold_;
  bool dark_;
};

/*!
  \ingroup PkgDeformableSurfaceSnakes
  What a T-snake run did.
*/
struct Topology_adaptive_snake_status
{
  std::size_t steps = 0;                ///< deformation steps done
  std::size_t reparameterizations = 0;  ///< reparameterizations on the grid
  std::size_t contours = 0;             ///< closed contours at the end
  std::size_t points = 0;               ///< their points
  std::size_t topology_changes = 0;     ///< reparameterizations after which the number of contours changed
  double seconds = 0;                   ///< wall-clock seconds of `run()`
  bool converged = false;               ///< the contours became stationary
  bool vanished = false;                ///< every contour vanished
  bool cancelled = false;               ///< the visitor stopped the run
};

/*!
  \ingroup PkgDeformableSurfaceSnakes

  The topology-adaptive snake (McInerney and Terzopoulos, "Topologically adaptable snakes", 1995):
  closed snakes (`Active_contour_2`, with their internal, image and constraint energies and a
  pressure `kappa q(x) n`) superimposed on a simplicial grid, the Coxeter-Freudenthal
  triangulation of the `domain` (square cells of side `grid_spacing`, each split by its diagonal
  from `(i, j)` to `(i + 1, j + 1)`). Every `reparameterization_period` steps the snakes are
  reparameterized on the grid:
  1. each grid vertex is inside when the winding number of the snakes about it is positive (so
     the overlap of two snakes is inside, and a region that a snake swept over twice, where its
     two sides crossed, is outside); as in McInerney and Terzopoulos' grid, the state of a vertex
     changes one way only, that of the pressure there: where `kappa q(x) > 0` an inside vertex stays
     inside, where `kappa q(x) < 0` an outside vertex stays outside (so a snake that jitters about
     an edge does not turn the vertices next to it on and off);
  2. the new snakes are the boundaries of the inside vertices in the triangulation (one segment
     per triangle with both kinds of vertices, linked into closed loops, the inside on the
     left), with a point where each grid edge between an inside and an outside vertex meets the
     old snakes (its middle if it does not).

  So a snake whose sides meet splits into several, snakes that meet merge, and every snake keeps
  about one point per grid edge it crosses. The grid vertices on the border of the domain are
  outside: the snakes stay in it.

  The run stops after `number_of_iterations` steps, when every snake vanished, or when the
  contours are stationary: no grid vertex changed its state over the reparameterizations of the
  last `grid_spacing / convergence_tolerance` steps (the time a point moving by the
  `convergence_tolerance` per step takes to cross a cell).

  \tparam GeomTraits a model of `Kernel`.
  \tparam ScalarField a model of `ScalarField_2`, kept by pointer.
*/
template <class GeomTraits, class ScalarField = Image_field_2<GeomTraits> >
class Topology_adaptive_snake_2
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;              ///< the geometric traits
  using Point_2 = typename GeomTraits::Point_2; ///< the point type
  using Snake = Active_contour_2<GeomTraits, ScalarField>; ///< one closed contour
  using Contour = std::vector<Point_2>;         ///< a closed polyline
  /// @}

  /*!
    T-snakes from the closed `contours` (a range of ranges of `Point_2`) on `potential`.

    \cgalNamedParamsBegin
      \cgalParamNBegin{grid_spacing}
        \cgalParamDescription{the cell size of the simplicial grid}
        \cgalParamType{`double`}
        \cgalParamDefault{2 (for an image: 2 pixels)}
      \cgalParamNEnd
      \cgalParamNBegin{domain}
        \cgalParamDescription{the box of the grid}
        \cgalParamType{`CGAL::Bbox_2`}
        \cgalParamDefault{the box of the contours enlarged by 10 cells on every side}
      \cgalParamNEnd
      \cgalParamNBegin{reparameterization_period}
        \cgalParamDescription{the steps between two reparameterizations}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{5}
      \cgalParamNEnd
      \cgalParamNBegin{maximum_move}
        \cgalParamDescription{the longest move of a point per step}
        \cgalParamType{`double`}
        \cgalParamDefault{half the `grid_spacing`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of `run()`}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{5000}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the speed (per step) under which the contours are stationary (0: never)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.02 `grid_spacing`}
      \cgalParamNEnd
      \cgalParamExtra{`tension_weight`, `rigidity_weight`, `viscosity`, `balloon_weight`, `oscillation_damping`: as for `Active_contour_2` (there the defaults are 0.01, 0.1, 0.01, 0, `true`)}
    \cgalNamedParamsEnd

    \throws std::invalid_argument when a contour has fewer than 3 points or a point is not
    finite, there is no contour, a contour leaves the `domain`, the grid of the `domain` would have
    more than 2^26 cells, or a parameter is out of range.
  */
  template <class ContourRange, class NamedParameters = parameters::Default_named_parameters>
  Topology_adaptive_snake_2(const ContourRange& contours, const ScalarField& potential,
                            const NamedParameters& np = parameters::default_values())
    : potential_(&potential)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    h_ = choose_parameter(get_parameter(np, internal_np::grid_spacing), 2.);
    internal::check_positive(h_, where_, "grid_spacing");
    period_ = std::size_t(choose_parameter(get_parameter(np, internal_np::reparameterization_period), 5u));
    if(period_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'reparameterization_period' must be positive");
    alpha_ = choose_parameter(get_parameter(np, internal_np::tension_weight), 0.01);
    beta_ = choose_parameter(get_parameter(np, internal_np::rigidity_weight), 0.1);
    gamma_ = choose_parameter(get_parameter(np, internal_np::viscosity), 0.01);
    kappa_ = choose_parameter(get_parameter(np, internal_np::balloon_weight), 0.);
    damping_ = choose_parameter(get_parameter(np, internal_np::oscillation_damping), true);
    max_move_ = choose_parameter(get_parameter(np, internal_np::maximum_move), 0.5 * h_);
    max_iterations_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5000u));
    if(max_iterations_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'number_of_iterations' must be positive");
    tolerance_ = choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 0.02 * h_);
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");

    std::vector<Contour> input;
    CGAL::Bbox_2 box;
    for(const auto& c : contours) {
      input.emplace_back(std::begin(c), std::end(c));
      for(const Point_2& p : input.back())
        box += CGAL::Bbox_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    }
    if(input.empty())
      internal::throw_invalid_argument(where_, "there is no contour");
    const double margin = 10 * h_;
    const CGAL::Bbox_2 enlarged(box.xmin() - margin, box.ymin() - margin, box.xmax() + margin, box.ymax() + margin);
    domain_ = choose_parameter(get_parameter(np, internal_np::domain), enlarged);
    if(!(domain_.xmax() - domain_.xmin() >= 3 * h_ && domain_.ymax() - domain_.ymin() >= 3 * h_) ||
       !std::isfinite(domain_.xmin() + domain_.xmax() + domain_.ymin() + domain_.ymax()))
      internal::throw_invalid_argument(where_, "the domain must be finite and at least 3 grid cells wide");
    const double cells = ((domain_.xmax() - domain_.xmin()) / h_ + 1) * ((domain_.ymax() - domain_.ymin()) / h_ + 1);
    if(!(cells <= double(std::size_t(1) << 26)))
      internal::throw_invalid_argument(where_, "the grid would have more than 2^26 cells: increase 'grid_spacing' (or give a smaller 'domain')");
    nx_ = std::size_t((domain_.xmax() - domain_.xmin()) / h_) + 1;
    ny_ = std::size_t((domain_.ymax() - domain_.ymin()) / h_) + 1;
    for(std::size_t c = 0; c < input.size(); ++c)
      for(const Point_2& p : input[c]) {
        const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
        if(std::isfinite(x) && std::isfinite(y) && !(x > domain_.xmin() && x < domain_.xmax() && y > domain_.ymin() && y < domain_.ymax()))
          internal::throw_invalid_argument(where_, "contour " + std::to_string(c) + " leaves the domain");
      }
    for(std::size_t c = 0; c < input.size(); ++c) {
      try {
        snakes_.push_back(make_snake(input[c])); // (checks the points and the weights)
      } catch(const std::invalid_argument& e) {
        internal::throw_invalid_argument(where_, "contour " + std::to_string(c) + ": " + e.what());
      }
    }
  }

  /// \name Access
  /// @{

  /// The closed contours.
  std::vector<Contour> contours() const
  {
    std::vector<Contour> r;
    for(const Snake& s : snakes_)
      r.push_back(s.points());
    return r;
  }
  /// The number of contours.
  std::size_t number_of_contours() const { return snakes_.size(); }
  /// The snakes (their points, weights, status).
  const std::vector<Snake>& snakes() const { return snakes_; }
  /// The box of the grid.
  const CGAL::Bbox_2& domain() const { return domain_; }
  /// The status so far.
  Topology_adaptive_snake_status status() const
  {
    Topology_adaptive_snake_status s = status_;
    s.contours = snakes_.size();
    s.points = 0;
    for(const Snake& k : snakes_)
      s.points += k.number_of_points();
    s.vanished = snakes_.empty();
    return s;
  }
  /// @}

  /// \name Evolution
  /// @{

  /// Multiplies the pressure at `p` by `q(p)` on every snake, now and after each reparameterization.
  void set_balloon_modulation(std::function<double(const Point_2&)> q)
  {
    q_ = std::move(q);
    for(Snake& s : snakes_)
      s.set_balloon_modulation(q_);
  }

  /*!
    One deformation step of every snake, followed by a reparameterization every
    `reparameterization_period` steps; returns `false` when the contours are stationary or vanished.
    \throws std::runtime_error as `Active_contour_2::step()` (the message names this class; the snakes
    before the one that failed have moved).
  */
  bool step()
  {
    for(Snake& s : snakes_) {
      try {
        s.step();
      } catch(const std::runtime_error& e) {
        throw std::runtime_error(std::string(where_) + "::step: " + e.what());
      }
    }
    ++status_.steps;
    if(status_.steps % period_ == 0) {
      reparameterize();
      status_.converged = !snakes_.empty() && tolerance_ > 0 && double(stable_ * period_) * tolerance_ >= h_;
    }
    return !snakes_.empty() && !status_.converged;
  }

  /// Runs `step()` until the contours are stationary or vanish, or `number_of_iterations` steps;
  /// the `visitor` sees a `Step_report` (`active`: the number of contours) after each step.
  template <class Visitor = Default_visitor>
  Topology_adaptive_snake_status run(Visitor&& visitor = Visitor())
  {
    std::size_t before = 0;
    const auto outcome = internal::run_steps(
      visitor, max_iterations_, "t-snake",
      [&] {
        before = snakes_.size();
        return step();
      },
      [&](Step_report& r) {
        r.active = snakes_.size();
        if(snakes_.size() != before)
          internal::visit_topology_change(visitor, r);
      });
    status_.cancelled = outcome.cancelled;
    status_.seconds = outcome.seconds;
    return status();
  }

  /// Reparameterizes the snakes on the grid now (steps 1 and 2 of the class description).
  void reparameterize()
  {
    std::vector<Contour> old = contours();
    std::vector<std::uint8_t> inside = classify(old);
    if(inside_.size() == inside.size())
      for(std::size_t j = 1; j + 1 < ny_; ++j)
        for(std::size_t i = 1; i + 1 < nx_; ++i) {
          const std::size_t v = i + nx_ * j;
          const double push = kappa_ * (q_ ? q_(Point_2(gx(i), gy(j))) : 1.);
          if(push > 0)
            inside[v] = inside[v] | inside_[v]; // the contour grows here: a vertex stays inside
          else if(push < 0)
            inside[v] = inside[v] & inside_[v]; // it shrinks here: a vertex stays outside
        }
    std::vector<Contour> fresh = extract(inside, old);
    const bool same = inside == inside_;
    stable_ = same ? stable_ + 1 : 0;
    inside_ = std::move(inside);
    if(fresh.size() != snakes_.size())
      ++status_.topology_changes;
    snakes_.clear();
    for(const Contour& c : fresh)
      snakes_.push_back(make_snake(c));
    ++status_.reparameterizations;
  }
  /// @}

private:
  static constexpr const char* where_ = "Topology_adaptive_snake_2";

  Snake make_snake(const Contour& c) const
  {
    Snake s(c, *potential_,
            parameters::domain(
              inner_domain(),
              parameters::oscillation_damping(
              damping_,
              parameters::maximum_move(
                max_move_,
                parameters::balloon_weight(
                  kappa_, parameters::convergence_tolerance(
                            0., parameters::viscosity(gamma_, parameters::rigidity_weight(beta_, parameters::tension_weight(alpha_)))))))));
    if(q_)
      s.set_balloon_modulation(q_);
    return s;
  }

  // the box half a cell inside the grid's border vertices (which are outside)
  CGAL::Bbox_2 inner_domain() const
  {
    return CGAL::Bbox_2(domain_.xmin() + 0.5 * h_, domain_.ymin() + 0.5 * h_, domain_.xmin() + (double(nx_) - 1.5) * h_,
                        domain_.ymin() + (double(ny_) - 1.5) * h_);
  }

  double gx(std::size_t i) const { return domain_.xmin() + double(i) * h_; }
  double gy(std::size_t j) const { return domain_.ymin() + double(j) * h_; }

  // 1 where the winding number of the contours is positive (row sweeps; border vertices outside)
  std::vector<std::uint8_t> classify(const std::vector<Contour>& contours) const
  {
    // per row: (x of the crossing, +1 upwards / -1 downwards)
    std::vector<std::vector<std::pair<double, int> > > rows(ny_);
    for(const Contour& c : contours)
      for(std::size_t k = 0, n = c.size(); k < n; ++k) {
        const double x0 = CGAL::to_double(c[k].x()), y0 = CGAL::to_double(c[k].y());
        const double x1 = CGAL::to_double(c[(k + 1) % n].x()), y1 = CGAL::to_double(c[(k + 1) % n].y());
        if(y0 == y1)
          continue;
        const int dir = y1 > y0 ? 1 : -1;
        const double lo = (std::min)(y0, y1), hi = (std::max)(y0, y1);
        // rows with lo <= y < hi (half-open: a vertex on a row is counted once)
        const double first = std::ceil((lo - domain_.ymin()) / h_);
        for(double jj = (std::max)(first, 0.); jj < double(ny_); ++jj) {
          const double y = gy(std::size_t(jj));
          if(y >= hi)
            break;
          if(y < lo)
            continue;
          rows[std::size_t(jj)].emplace_back(x0 + (y - y0) * (x1 - x0) / (y1 - y0), dir);
        }
      }
    std::vector<std::uint8_t> inside(nx_ * ny_, 0);
    for(std::size_t j = 1; j + 1 < ny_; ++j) {
      auto& r = rows[j];
      std::sort(r.begin(), r.end());
      int winding = 0;
      std::size_t k = 0;
      for(std::size_t i = 0; i < nx_; ++i) {
        const double x = gx(i);
        while(k < r.size() && r[k].first < x)
          winding += r[k++].second;
        inside[i + nx_ * j] = (i > 0 && i + 1 < nx_ && sign_inside(winding)) ? 1 : 0;
      }
    }
    return inside;
  }
  // a left-to-right sweep first crosses the left side of a counterclockwise contour, which goes
  // down: the sum of the directions crossed is minus the winding number
  static bool sign_inside(int sweep_winding) { return -sweep_winding > 0; }

  // the boundaries of the inside vertices on the Freudenthal triangulation, inside on the left
  std::vector<Contour> extract(const std::vector<std::uint8_t>& inside, const std::vector<Contour>& old) const
  {
    // buckets of the old segments by grid cell, for the crossing points
    std::unordered_map<std::size_t, std::vector<std::array<double, 4> > > buckets;
    for(const Contour& c : old)
      for(std::size_t k = 0, n = c.size(); k < n; ++k) {
        const std::array<double, 4> s{CGAL::to_double(c[k].x()), CGAL::to_double(c[k].y()),
                                      CGAL::to_double(c[(k + 1) % n].x()), CGAL::to_double(c[(k + 1) % n].y())};
        const long i0 = cell_index(std::min(s[0], s[2]) - domain_.xmin()), i1 = cell_index(std::max(s[0], s[2]) - domain_.xmin());
        const long j0 = cell_index(std::min(s[1], s[3]) - domain_.ymin()), j1 = cell_index(std::max(s[1], s[3]) - domain_.ymin());
        for(long j = std::max(j0, 0L); j <= std::min(j1, long(ny_) - 1); ++j)
          for(long i = std::max(i0, 0L); i <= std::min(i1, long(nx_) - 1); ++i)
            buckets[std::size_t(i) + nx_ * std::size_t(j)].push_back(s);
      }
    // the crossing point on the grid edge (a, b): where it meets the old contours, nearest to its middle
    auto crossing = [&](std::size_t a, std::size_t b) {
      const double ax = gx(a % nx_), ay = gy(a / nx_), bx = gx(b % nx_), by = gy(b / nx_);
      const std::size_t ci = (std::min)(a % nx_, b % nx_), cj = (std::min)(a / nx_, b / nx_);
      double best_t = 0.5, best = 2;
      const auto it = buckets.find(ci + nx_ * cj);
      if(it != buckets.end())
        for(const auto& s : it->second) {
          const double ex = bx - ax, ey = by - ay, fx = s[2] - s[0], fy = s[3] - s[1];
          const double den = ex * fy - ey * fx;
          if(den == 0)
            continue;
          const double t = ((s[0] - ax) * fy - (s[1] - ay) * fx) / den;
          const double u = ((s[0] - ax) * ey - (s[1] - ay) * ex) / den;
          if(t >= 0 && t <= 1 && u >= 0 && u <= 1 && std::abs(t - 0.5) < best) {
            best = std::abs(t - 0.5);
            best_t = t;
          }
        }
      // keep the point strictly inside the edge, so that two crossings never coincide
      best_t = std::clamp(best_t, 0.05, 0.95);
      return Point_2(ax + best_t * (bx - ax), ay + best_t * (by - ay));
    };
    auto key = [](std::size_t a, std::size_t b) { return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a; };
    std::unordered_map<std::uint64_t, std::uint64_t> next; // segment from one crossing edge to the next
    auto triangle = [&](std::size_t v0, std::size_t v1, std::size_t v2) {
      const std::size_t v[3] = {v0, v1, v2};
      const int count = inside[v0] + inside[v1] + inside[v2];
      if(count == 0 || count == 3)
        return;
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
        if(count == 1 && inside[a])
          next[key(a, b)] = key(c, a); // around the inside vertex a, counterclockwise
        if(count == 2 && !inside[a])
          next[key(c, a)] = key(a, b); // around the outside vertex a, clockwise
      }
    };
    for(std::size_t j = 0; j + 1 < ny_; ++j)
      for(std::size_t i = 0; i + 1 < nx_; ++i) {
        const std::size_t p = i + nx_ * j;
        triangle(p, p + 1, p + 1 + nx_);
        triangle(p, p + 1 + nx_, p + nx_);
      }
    std::vector<Contour> loops;
    std::unordered_map<std::uint64_t, bool> used;
    std::vector<std::uint64_t> starts;
    starts.reserve(next.size());
    for(const auto& kv : next)
      starts.push_back(kv.first);
    std::sort(starts.begin(), starts.end()); // deterministic order
    for(std::uint64_t s : starts) {
      if(used[s])
        continue;
      Contour loop;
      std::uint64_t e = s;
      while(!used[e]) {
        used[e] = true;
        loop.push_back(crossing(std::size_t(e >> 32), std::size_t(e & 0xffffffffu)));
        const auto it = next.find(e);
        if(it == next.end())
          break;
        e = it->second;
      }
      if(loop.size() >= 3)
        loops.push_back(std::move(loop));
    }
    return loops;
  }
  long cell_index(double offset) const { return long(std::floor(offset / h_)); }

  const ScalarField* potential_;
  std::vector<Snake> snakes_;
  std::function<double(const Point_2&)> q_;
  CGAL::Bbox_2 domain_;
  double h_ = 2, alpha_ = 0.01, beta_ = 0.1, gamma_ = 0.01, kappa_ = 0, max_move_ = 1, tolerance_ = 0.04;
  bool damping_ = true;
  std::size_t nx_ = 0, ny_ = 0, period_ = 5, max_iterations_ = 5000, stable_ = 0;
  std::vector<std::uint8_t> inside_;
  Topology_adaptive_snake_status status_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
