// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_LEVEL_SET_H
#define CGAL_DEFORMABLE_SURFACE_LEVEL_SET_H

/// \file level_set.h
/// The level-set method in 2D and 3D: `Level_set_2`, `Level_set_3` (narrow band, upwind or WENO
/// steps, reinitialization by fast marching), and the extraction of the front as closed polylines
/// (marching squares) or a closed manifold triangle mesh (marching cubes).

#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/internal/marching.h>
#include <DeformableSurface/internal/mesh_signed_distance.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceModels
  The spatial scheme of the propagation and advection terms of a level set (the curvature term always
  uses central differences).
*/
enum class Level_set_scheme
{
  FIRST_ORDER_UPWIND, ///< Osher-Sethian's first-order upwind differences (narrow band of 3 cells)
  WENO5               ///< fifth-order Hamilton-Jacobi WENO of Jiang and Peng (narrow band of 5 cells)
};

/*!
  \ingroup PkgDeformableSurfaceModels
  What a level-set run did.
*/
struct Level_set_status
{
  std::size_t iterations = 0;        ///< steps done
  std::size_t reinitializations = 0; ///< rebuilds of the narrow band as a signed distance
  std::size_t band_size = 0;         ///< samples in the narrow band at the end
  double time = 0;                   ///< the evolution time reached (sum of the time steps)
  double last_time_step = 0;         ///< the time step of the last step
  double front_change = 0;           ///< how fast the front moves: the RMS change per step, in cells, of the distances of the samples next to it between the last two rebuilds
  double seconds = 0;                ///< wall-clock seconds of `run()`
  bool converged = false;            ///< the front became stationary (see `convergence_tolerance`)
  bool vanished = false;             ///< the front disappeared (everything inside or outside)
  bool cancelled = false;            ///< a visitor stopped the run
};

} // namespace Deformable_surface
} // namespace CGAL

#include <DeformableSurface/internal/level_set_engine.h>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The signed distance to a union of balls (centers, radii) at every sample; throws on a ball whose
// center lies outside the grid or whose radius is not positive.
template <class Engine>
void initialize_from_balls(Engine& engine, const std::vector<std::pair<typename Engine::Coords, double> >& balls,
                           const char* where, const char* what)
{
  constexpr int D = int(std::tuple_size<typename Engine::Coords>::value);
  if(balls.empty())
    throw_invalid_argument(where, std::string(what) + ": no seed given");
  for(std::size_t s = 0; s < balls.size(); ++s) {
    const auto& [c, r] = balls[s];
    if(!(std::isfinite(r) && r > 0))
      throw_invalid_argument(where, std::string(what) + ": seed " + std::to_string(s) + " has a non-positive radius");
    if(!engine.contains(c))
      throw_invalid_argument(where, std::string(what) + ": seed " + std::to_string(s) + " lies outside the grid");
  }
  engine.initialize(
    [&](std::size_t l) {
      const auto p = engine.position(engine.unravel(l));
      double best = std::numeric_limits<double>::infinity();
      for(const auto& [c, r] : balls) {
        double d2 = 0;
        for(int a = 0; a < D; ++a)
          d2 += (p[a] - c[a]) * (p[a] - c[a]);
        best = (std::min)(best, std::sqrt(d2) - r);
      }
      return best;
    },
    what, Engine::Interface::KEEP);
}

template <class Engine, class MaskRange>
void initialize_from_mask(Engine& engine, const MaskRange& mask, const char* where)
{
  std::vector<double> values;
  values.reserve(engine.size());
  for(const auto& m : mask)
    values.push_back(static_cast<bool>(m) ? -0.5 : 0.5);
  if(values.size() != engine.size())
    throw_invalid_argument(where, "initialize_from_mask: expected " + std::to_string(engine.size()) +
                                    " mask values, got " + std::to_string(values.size()));
  // a half-cell offset puts the front midway between an inside and an outside sample
  const double h = (std::min)({engine.spacing()[0], engine.spacing()[1]});
  engine.initialize([&](std::size_t l) { return values[l] * h; }, "initialize_from_mask", Engine::Interface::CROSSING);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceModels

  The level-set method in the plane (Osher-Sethian; Malladi-Sethian-Vemuri; Caselles-Kimmel-Sapiro):
  a front `s(t) = {x | phi(x, t) = 0}` on a regular grid moved by `d phi/dt + F |grad phi| = 0`, with
  `phi < 0` inside, the outward normal `n = grad phi / |grad phi|` and the curvature
  `k = -div(n)` (`-1/r` on a circle of radius `r`), so that `F > 0` grows the region and the same
  `SpeedFunction` drives an explicit front.

  - **Narrow band**: `phi` is a signed distance in a band of `narrow_band_width` cells around the
    front and `+-` a constant beyond; a step updates the band only, so its cost follows the front,
    not the grid. The band is rebuilt (reinitialized to a signed distance by fast marching from the
    samples next to the front, whose distance is interpolated linearly) whenever the front may have
    moved by a cell, and at least every 20 steps.
  - **Schemes**: the propagation term is upwinded (Osher-Sethian, first order, or fifth-order
    HJ-WENO), the curvature term uses central differences, and the advection term of a speed with
    `terms()` (the `-grad g . n` of the geodesic active contour) is upwinded along its vector. A speed
    without `terms()` is linearized in the curvature.
  - **Time step**: the CFL bound `cfl_number / max(|F0| / h + 4 |b| / h^2)` over the band, or a
    fixed `time_step`.
  - **Convergence**: a run stops when the front is stationary, when it vanishes, after
    `number_of_iterations` steps, or when the visitor says so. Stationary: the distances to the front
    of the samples next to it, compared from one rebuild of the band to the next, change by less than
    `convergence_tolerance` cells per step (RMS) for 10 steps. (Between rebuilds the samples beside a
    stationary front drift, each at the speed of its own position, so a per-step change of `phi`
    would not settle.)

  The grid's samples are at `origin + (i sx, j sy)`; the samples outside the grid are taken as
  outside the front when it is extracted, so every contour is closed.

  \tparam GeomTraits a model of `Kernel`.
  \tparam SpeedFunction a model of `SpeedFunction` called on `Front_point_2<GeomTraits>`.
  \tparam Visitor a model of `Visitor`, called by `run()` after each step.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`: how the band's updates run. Results do not depend on it.
*/
template <class GeomTraits, class SpeedFunction, class Visitor = Default_visitor,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Level_set_2
{
  using Engine = internal::Level_set_engine<2, GeomTraits, SpeedFunction, ConcurrencyTag>;

public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;          ///< the kernel
  using Speed_function = SpeedFunction;    ///< the speed
  using Point_2 = typename GeomTraits::Point_2;   ///< the point type
  using Circle_2 = typename GeomTraits::Circle_2; ///< the seed type
  using Polyline = std::vector<Point_2>;   ///< a closed polyline (the last point joins the first)
  /// @}

  /// \name Construction
  /// @{

  /*!
    A level set on the grid of `dims` samples with sample spacing `spacing` and sample `(0, 0)` at
    `origin`. The front is empty until an `initialize_from_...()` call.

    \param dims the number of samples along x and y
    \param spacing the distance between two samples along x and y
    \param origin the position of sample `(0, 0)`
    \param speed the speed `F`
    \param np optional named parameters among:
    \cgalNamedParamsBegin
      \cgalParamNBegin{spatial_scheme}
        \cgalParamDescription{the upwind scheme of the propagation and advection terms}
        \cgalParamType{`Level_set_scheme`}
        \cgalParamDefault{`Level_set_scheme::FIRST_ORDER_UPWIND`}
      \cgalParamNEnd
      \cgalParamNBegin{narrow_band_width}
        \cgalParamDescription{the half width of the narrow band, in cells (at least 2, 4 for WENO)}
        \cgalParamType{`double`}
        \cgalParamDefault{3 (5 for WENO)}
      \cgalParamNEnd
      \cgalParamNBegin{cfl_number}
        \cgalParamDescription{the fraction of the stable time step taken, in (0, 1]}
        \cgalParamType{`double`}
        \cgalParamDefault{0.5}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{a fixed time step instead of the CFL bound (0: the CFL bound)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps `run()` takes (0: until the front is stationary, at most 10000)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the RMS change of the front's distances, in cells per step, under which the front is stationary}
        \cgalParamType{`double`}
        \cgalParamDefault{0.001}
      \cgalParamNEnd
      \cgalParamNBegin{visitor}
        \cgalParamDescription{the visitor `run()` calls}
        \cgalParamType{`Visitor`}
        \cgalParamDefault{`Visitor()`}
      \cgalParamNEnd
    \cgalNamedParamsEnd
    \throws std::invalid_argument on an empty grid, a non-positive spacing or a parameter out of range.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Level_set_2(const std::array<std::size_t, 2>& dims, const std::array<double, 2>& spacing, const Point_2& origin,
              SpeedFunction speed, const NamedParameters& np = parameters::default_values())
    : engine_(dims, spacing, Dim::coords(origin), std::move(speed), np, "Level_set_2"),
      visitor_(internal::visitor_parameter<Visitor>(np))
  {}

  /// A level set on the pixel grid of `image` (same dimensions, spacing and origin).
  template <class NamedParameters = parameters::Default_named_parameters>
  Level_set_2(const Image_field_2<GeomTraits>& image, SpeedFunction speed,
              const NamedParameters& np = parameters::default_values())
    : Level_set_2(image.dimensions(), image.spacing(), image.origin(), std::move(speed), np)
  {}
  /// @}

  /// \name Initialization
  /// Each sets `phi` to the signed distance to the initial front in the band and resets the time.
  /// @{

  /// The union of the disks `circles`. \throws std::invalid_argument when there is no circle, a
  /// center lies outside the grid, or the disks hold no sample (or every sample).
  template <class CircleRange>
  void initialize_from_circles(const CircleRange& circles)
  {
    std::vector<std::pair<Coords, double> > balls;
    for(const auto& c : circles)
      balls.emplace_back(Dim::coords(c.center()), std::sqrt(CGAL::to_double(c.squared_radius())));
    internal::initialize_from_balls(engine_, balls, "Level_set_2", "initialize_from_circles");
  }

  /// The region of the samples whose `mask` value (x-fastest, one per sample) converts to `true`;
  /// the front passes midway between an inside and an outside sample.
  /// \throws std::invalid_argument on a size mismatch or an empty or full mask.
  template <class MaskRange>
  void initialize_from_mask(const MaskRange& mask)
  {
    internal::initialize_from_mask(engine_, mask, "Level_set_2");
  }

  /// The zero level of `f(Point_2)` (negative inside), sampled on the grid.
  /// \throws std::invalid_argument when a value is NaN or the front is empty.
  template <class Function>
  void initialize_from_function(const Function& f)
  {
    engine_.initialize([&](std::size_t l) { return double(f(Dim::point(engine_.position(engine_.unravel(l))))); },
                       "initialize_from_function");
  }
  /// @}

  /// \name Evolution
  /// @{

  /// One step of the evolution; `false` when the front is stationary or has vanished.
  /// \throws std::runtime_error when the speed is not finite at a sample of the band (`phi` is unchanged).
  bool step() { return engine_.step(); }

  /// Steps until the front is stationary, vanishes, `number_of_iterations` steps are done or the
  /// visitor returns `false`. \throws std::runtime_error as `step()`.
  Level_set_status run() { return engine_.run(visitor_); }

  /// Rebuilds the band as a signed distance to the current front.
  void reinitialize() { engine_.reinitialize(); }

  /// The state reached so far.
  Level_set_status status() const
  {
    Level_set_status s;
    engine_.fill(s);
    return s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The number of samples along x and y.
  const std::array<std::size_t, 2>& dimensions() const { return engine_.dims(); }
  /// The sample spacing.
  const std::array<double, 2>& spacing() const { return engine_.spacing(); }
  /// The position of sample `(i, j)`.
  Point_2 sample_position(std::size_t i, std::size_t j) const { return Dim::point(engine_.position({i, j})); }
  /// `phi` at sample `(i, j)`: the signed distance in the band, `+-` a constant beyond.
  double value(std::size_t i, std::size_t j) const { return engine_.values()[engine_.linear({i, j})]; }
  /// `phi` at every sample, x-fastest.
  const std::vector<double>& values() const { return engine_.values(); }
  /// The samples of the narrow band, as indices into `values()`.
  const std::vector<std::size_t>& band() const { return engine_.band(); }
  /// The evolution time reached.
  double time() const { return engine_.time(); }
  /// The speed.
  const SpeedFunction& speed() const { return engine_.speed(); }
  /// @}

  /// \name Extraction
  /// @{

  /// The front as closed polylines (marching squares with the asymptotic decider), each
  /// counter-clockwise around the inside (clockwise around a hole), appended to `out`.
  void extract_contours(std::vector<Polyline>& out) const
  {
    std::vector<std::array<double, 2> > points;
    std::vector<std::vector<std::size_t> > loops;
    internal::marching_squares(engine_.dims(), engine_.spacing(), engine_.origin(), engine_.values(),
                               engine_.far_value(), points, loops);
    for(const auto& loop : loops) {
      Polyline polyline;
      polyline.reserve(loop.size());
      for(std::size_t v : loop)
        polyline.push_back(Dim::point(points[v]));
      out.push_back(std::move(polyline));
    }
  }
  /// @}

private:
  using Dim = typename Engine::Dim;
  using Coords = typename Engine::Coords;
  Engine engine_;
  Visitor visitor_;
};

/*!
  \ingroup PkgDeformableSurfaceModels

  The level-set method in space (Osher-Sethian; Malladi-Sethian-Vemuri; Caselles-Kimmel-Sapiro; the
  narrow band of Adalsteinsson-Sethian), the 3D counterpart of `Level_set_2` with the same numerics:
  `d phi/dt + F |grad phi| = 0`, `phi < 0` inside, `n = grad phi / |grad phi|`, `H = -div(n) / 2`
  (`-1/r` on a sphere of radius `r`), so `F > 0` grows the region and the same `SpeedFunction`
  drives an explicit surface. See `Level_set_2` for the band, the schemes, the time step and the
  convergence test, which are the same here (the CFL bound is `cfl_number / max(|F0| / h + 3 |b| / h^2)`).

  The grid is a regular grid with its own spacing along each axis, for example an image's
  (`Image_field_3`, CGAL's `Image_3` convention: voxel `(i, j, k)` at `origin + (i vx, j vy, k vz)`).

  \tparam GeomTraits a model of `Kernel`.
  \tparam SpeedFunction a model of `SpeedFunction` called on `Front_point<GeomTraits>`.
  \tparam Visitor a model of `Visitor`, called by `run()` after each step.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`. Results do not depend on it.
*/
template <class GeomTraits, class SpeedFunction, class Visitor = Default_visitor,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Level_set_3
{
  using Engine = internal::Level_set_engine<3, GeomTraits, SpeedFunction, ConcurrencyTag>;

public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;          ///< the kernel
  using Speed_function = SpeedFunction;    ///< the speed
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Sphere_3 = typename GeomTraits::Sphere_3; ///< the seed type
  /// @}

  /// \name Construction
  /// @{

  /// A level set on the grid of `dims` samples with spacing `spacing` and sample `(0, 0, 0)` at
  /// `origin`; `np` takes the named parameters of `Level_set_2`'s constructor.
  /// \throws std::invalid_argument on an empty grid, a non-positive spacing or a parameter out of range.
  template <class NamedParameters = parameters::Default_named_parameters>
  Level_set_3(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing, const Point_3& origin,
              SpeedFunction speed, const NamedParameters& np = parameters::default_values())
    : engine_(dims, spacing, Dim::coords(origin), std::move(speed), np, "Level_set_3"),
      visitor_(internal::visitor_parameter<Visitor>(np))
  {}

  /// A level set on the voxel grid of `image` (same dimensions, voxel size and origin).
  template <class NamedParameters = parameters::Default_named_parameters>
  Level_set_3(const Image_field_3<GeomTraits>& image, SpeedFunction speed,
              const NamedParameters& np = parameters::default_values())
    : Level_set_3(image.dimensions(), image.spacing(), image.origin(), std::move(speed), np)
  {}
  /// @}

  /// \name Initialization
  /// Each sets `phi` to the signed distance to the initial front in the band and resets the time.
  /// @{

  /// The union of the balls `spheres`. \throws std::invalid_argument when there is no sphere, a
  /// center lies outside the grid, or the balls hold no sample (or every sample).
  template <class SphereRange>
  void initialize_from_spheres(const SphereRange& spheres)
  {
    std::vector<std::pair<Coords, double> > balls;
    for(const auto& s : spheres)
      balls.emplace_back(Dim::coords(s.center()), std::sqrt(CGAL::to_double(s.squared_radius())));
    internal::initialize_from_balls(engine_, balls, "Level_set_3", "initialize_from_spheres");
  }

  /// The region of the samples whose `mask` value (x-fastest, one per sample) converts to `true`.
  /// \throws std::invalid_argument on a size mismatch or an empty or full mask.
  template <class MaskRange>
  void initialize_from_mask(const MaskRange& mask)
  {
    internal::initialize_from_mask(engine_, mask, "Level_set_3");
  }

  /// The zero level of `f(Point_3)` (negative inside), sampled on the grid.
  /// \throws std::invalid_argument when a value is NaN or the front is empty.
  template <class Function>
  void initialize_from_function(const Function& f)
  {
    engine_.initialize([&](std::size_t l) { return double(f(Dim::point(engine_.position(engine_.unravel(l))))); },
                       "initialize_from_function");
  }

  /*!
    The volume bounded by the closed triangle mesh `tm`: the signed distance through CGAL's AABB tree
    (`squared_distance()`) and `Side_of_triangle_mesh` at the samples within a band of the surface;
    the other samples take the side of the region of samples they are connected to.

    \tparam TriangleMesh a model of `FaceListGraph` with a `vertex_point` map of points of `GeomTraits`.
    \throws std::invalid_argument when `tm` is empty, not a closed triangle mesh, has a coordinate that
    is not finite, or holds no sample.
  */
  template <class TriangleMesh>
  void initialize_from_mesh(const TriangleMesh& tm)
  {
    constexpr const char* what = "initialize_from_mesh";
    const std::vector<double> values = internal::mesh_signed_distance<GeomTraits, ConcurrencyTag>(
      frame(), tm, get_const_property_map(CGAL::vertex_point, tm), engine_.far_value(), "Level_set_3::initialize_from_mesh");
    engine_.initialize([&](std::size_t l) { return values[l]; }, what, Engine::Interface::KEEP);
  }
  /// @}

  /// \name Evolution
  /// @{

  /// One step of the evolution; `false` when the front is stationary or has vanished.
  /// \throws std::runtime_error when the speed is not finite at a sample of the band (`phi` is unchanged).
  bool step() { return engine_.step(); }

  /// Steps until the front is stationary, vanishes, `number_of_iterations` steps are done or the
  /// visitor returns `false`. \throws std::runtime_error as `step()`.
  Level_set_status run() { return engine_.run(visitor_); }

  /// Rebuilds the band as a signed distance to the current front.
  void reinitialize() { engine_.reinitialize(); }

  /// The state reached so far.
  Level_set_status status() const
  {
    Level_set_status s;
    engine_.fill(s);
    return s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The number of samples along x, y and z.
  const std::array<std::size_t, 3>& dimensions() const { return engine_.dims(); }
  /// The sample spacing.
  const std::array<double, 3>& spacing() const { return engine_.spacing(); }
  /// The position of sample `(i, j, k)`.
  Point_3 sample_position(std::size_t i, std::size_t j, std::size_t k) const
  {
    return Dim::point(engine_.position({i, j, k}));
  }
  /// `phi` at sample `(i, j, k)`: the signed distance in the band, `+-` a constant beyond.
  double value(std::size_t i, std::size_t j, std::size_t k) const { return engine_.values()[engine_.linear({i, j, k})]; }
  /// `phi` at every sample, x-fastest.
  const std::vector<double>& values() const { return engine_.values(); }
  /// The samples of the narrow band, as indices into `values()`.
  const std::vector<std::size_t>& band() const { return engine_.band(); }
  /// The evolution time reached.
  double time() const { return engine_.time(); }
  /// The speed.
  const SpeedFunction& speed() const { return engine_.speed(); }
  /// @}

  /// \name Extraction
  /// @{

  /*!
    Adds the front to `mesh` as a closed, manifold triangle mesh oriented outward (marching cubes
    with the asymptotic decider on ambiguous faces; one vertex per crossed grid edge, no degenerate
    face). The samples outside the grid count as outside, so the mesh is closed even where the front
    touches the grid's border.

    \tparam FaceGraph a model of `MutableFaceGraph` with a `vertex_point` map.
  */
  template <class FaceGraph>
  void extract_surface(FaceGraph& mesh) const
  {
    internal::marching_cubes_mesh(frame(), engine_.values(), engine_.far_value(), mesh);
  }
  /// @}

private:
  using Dim = typename Engine::Dim;
  using Coords = typename Engine::Coords;
  internal::Grid_frame_3 frame() const
  {
    internal::Grid_frame_3 g;
    g.dims = engine_.dims();
    g.spacing = engine_.spacing();
    for(int a = 0; a < 3; ++a)
      g.origin[a] = engine_.origin()[a];
    return g;
  }
  Engine engine_;
  Visitor visitor_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
