// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_VISITOR_H
#define CGAL_DEFORMABLE_SURFACE_VISITOR_H

/// \file visitor.h
/// The observers of every engine: `Step_report`, `Default_visitor`, `Progress_bar_visitor`.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceObservers

  What an engine tells its visitor after each step: a short state that is cheap to fill.
  Fields that a model does not track keep their default (`0` or NaN).
*/
struct Step_report
{
  /// The number of steps done so far (1 after the first step).
  std::size_t iteration = 0;
  /// The most steps the run will take, or 0 when the run stops by convergence alone.
  std::size_t maximum_iterations = 0;
  /// The number of active elements (active vertices of a front, band voxels, ...).
  std::size_t active = 0;
  /// The model's energy or residual after the step, NaN when the model has none.
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// The evolution time reached (the sum of the time steps), NaN when not meaningful.
  double time = std::numeric_limits<double>::quiet_NaN();
  /// A short name of the phase the engine is in (`"growing"`, `"stitching"`, ...), may be empty.
  const char* phase = "";
};

/*!
  \ingroup PkgDeformableSurfaceObservers
  \cgalModels `Visitor`

  The visitor that does nothing and never stops a run; the default of every engine.
*/
struct Default_visitor
{
  /// Returns `true`: never stops.
  bool operator()(const Step_report&) const { return true; }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class V, class = void>
struct Has_on_finish : std::false_type {};
template <class V>
struct Has_on_finish<V, std::void_t<decltype(std::declval<V&>().on_finish(std::declval<const Step_report&>()))> >
  : std::true_type {};

template <class V, class = void>
struct Has_on_topology_change : std::false_type {};
template <class V>
struct Has_on_topology_change<
  V, std::void_t<decltype(std::declval<V&>().on_topology_change(std::declval<const Step_report&>()))> >
  : std::true_type {};

// A visitor passed as std::ref(v) (to keep its state with the caller) is used as v.
template <class V>
V& unwrap_visitor(V& v) { return v; }
template <class V>
V& unwrap_visitor(std::reference_wrapper<V>& v) { return v.get(); }
template <class V>
V& unwrap_visitor(const std::reference_wrapper<V>& v) { return v.get(); }

/// Calls `visitor(report)`; `true` means go on.
template <class Visitor>
bool visit_step(Visitor& visitor, const Step_report& report)
{
  return static_cast<bool>(unwrap_visitor(visitor)(report));
}

/// Calls `visitor.on_finish(report)` when the visitor has that hook.
template <class Visitor>
void visit_finish(Visitor& visitor, const Step_report& report)
{
  auto& v = unwrap_visitor(visitor);
  if constexpr(Has_on_finish<std::remove_reference_t<decltype(v)> >::value)
    v.on_finish(report);
  else
    (void)report, (void)v;
}

/// Calls `visitor.on_topology_change(report)` when the visitor has that hook.
template <class Visitor>
void visit_topology_change(Visitor& visitor, const Step_report& report)
{
  auto& v = unwrap_visitor(visitor);
  if constexpr(Has_on_topology_change<std::remove_reference_t<decltype(v)> >::value)
    v.on_topology_change(report);
  else
    (void)report, (void)v;
}

/// What `run_steps()` did.
struct Run_outcome
{
  std::size_t steps = 0;  // steps done
  bool cancelled = false; // the visitor stopped the run
  double seconds = 0;     // wall-clock seconds
};

/// The run loop of an engine: `step()` (returns `false` when the model is done) at most
/// `maximum_iterations` times; after each step `fill(report)` completes the `Step_report` (its
/// `iteration` is set) and the visitor sees it; `on_finish` at the end.
template <class Visitor, class Step, class Fill>
Run_outcome run_steps(Visitor& visitor, std::size_t maximum_iterations, const char* phase, const Step& step, const Fill& fill)
{
  const auto start = std::chrono::steady_clock::now();
  Run_outcome out;
  Step_report report;
  report.maximum_iterations = maximum_iterations;
  report.phase = phase;
  while(out.steps < maximum_iterations) {
    const bool go_on = step();
    ++out.steps;
    report.iteration = out.steps;
    fill(report);
    if(!visit_step(visitor, report)) {
      out.cancelled = true;
      break;
    }
    if(!go_on)
      break;
  }
  visit_finish(visitor, report);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceObservers
  \cgalModels `Visitor`

  Prints a one-line progress bar to a stream (by default at most every 0.1 s, and on the last
  step), for example
  `[##########          ]  50% step 50/100 active=312 energy=0.0123`.
  When the run has no maximum number of steps, the line shows the step count alone.
  `on_finish()` ends the line. The examples pass `std::cerr`.
*/
class Progress_bar_visitor
{
public:
  /// Prints to `os`, prefixed by `label`, at most every `min_interval_seconds`.
  explicit Progress_bar_visitor(std::ostream& os, std::string label = std::string(),
                                double min_interval_seconds = 0.1)
    : os_(&os), label_(std::move(label)), interval_(min_interval_seconds)
  {}

  /// Prints the line when the interval has passed or the run reaches its maximum; returns `true`.
  bool operator()(const Step_report& r)
  {
    const auto now = std::chrono::steady_clock::now();
    const bool last = r.maximum_iterations != 0 && r.iteration >= r.maximum_iterations;
    if(printed_ && !last && std::chrono::duration<double>(now - last_print_).count() < interval_)
      return true;
    last_print_ = now;
    printed_ = true;
    print(r);
    return true;
  }

  /// Prints the final state and ends the line.
  void on_finish(const Step_report& r)
  {
    print(r);
    *os_ << '\n';
    os_->flush();
    printed_ = false;
  }

  /// The number of lines (or rewrites of the line) printed so far.
  std::size_t number_of_prints() const { return prints_; }

private:
  void print(const Step_report& r)
  {
    ++prints_;
    std::ostream& os = *os_;
    os << '\r';
    if(!label_.empty())
      os << label_ << ' ';
    if(r.maximum_iterations != 0) {
      constexpr int width = 20;
      const double fraction = std::min(1.0, double(r.iteration) / double(r.maximum_iterations));
      const int filled = int(std::lround(fraction * width));
      os << '[' << std::string(std::size_t(filled), '#') << std::string(std::size_t(width - filled), ' ')
         << "] " << std::setw(3) << int(std::lround(100 * fraction)) << "% step " << r.iteration << '/'
         << r.maximum_iterations;
    } else {
      os << "step " << r.iteration;
    }
    if(r.phase != nullptr && r.phase[0] != '\0')
      os << ' ' << r.phase;
    os << " active=" << r.active;
    if(!std::isnan(r.energy))
      os << " energy=" << r.energy;
    if(!std::isnan(r.time))
      os << " t=" << r.time;
    os << "   " << std::flush;
  }

  std::ostream* os_;
  std::string label_;
  double interval_;
  bool printed_ = false;
  std::size_t prints_ = 0;
  std::chrono::steady_clock::time_point last_print_{};
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
