// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_RUBBER_SWEEPER_H
#define CGAL_DEFORMABLE_SURFACE_RUBBER_SWEEPER_H

/// \file rubber_sweeper.h
/// Rubber sweepers (Li, Ge, Wang): a mesh pulled or pushed along trajectory curves,
/// `Rubber_sweeper_deformation_3` and `deform_by_rubber_sweeper()`, with the trajectories
/// `Cubic_spline_trajectory_3` (also fitted to a hand-drawn polyline) and `Parametric_trajectory_3`.

#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/moving_frame.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/vec3.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/topological_distance.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

#ifdef DOXYGEN_RUNNING // the declaration is in internal/moving_frame.h
/*!
  \ingroup PkgDeformableSurfaceSweepers
  The moving frame `F(t)` that a trajectory carries along (Li, Ge, Wang, section 2).
*/
enum class Moving_frame
{
  ROTATION_MINIMIZING, ///< the rotation-minimizing frame (double reflection, Wang, Jüttler, Zheng, Liu 2008): no twist, defined on straight pieces, where a straight trajectory is a pure translation
  FRENET               ///< the Frenet frame (tangent, principal normal, binormal) of the paper, falling back to the rotation-minimizing frame where the curvature vanishes; it flips at inflections
};
#endif

/*!
  \ingroup PkgDeformableSurfaceSweepers
  The sweeping parameter `H` as a function of the global parameter `G` in `[0, 1]` and the index
  factor `alpha > 0`.
*/
enum class Sweeping_function
{
  POWER, ///< the paper's `H = (1 - G)^alpha` (equation 5): a kink at the handle (a cone tip), and at the far end for `alpha < 1`, where its slope is infinite
  SMOOTH ///< `H = S(b(1 - G))`, `S(x) = 3x^2 - 2x^3` and Schlick's bias `b(u) = u / ((1/a - 2)(1 - u) + 1)` with `S(a) = 2^-alpha`: equal to the power function half way (`H = 2^-alpha` at `G = 1/2`), concentrated alike as `alpha` grows, and with a zero slope at both ends for every `alpha`, so the handle's neighbourhood moves as a smooth cap and the far end blends in without a crease
};

/*!
  \ingroup PkgDeformableSurfaceSweepers
  What a deformation pass did.
*/
struct Rubber_sweep_report
{
  std::size_t moved_vertices = 0;  ///< vertices with a positive sweeping parameter
  double largest_displacement = 0; ///< the longest move from the original position
};

/*!
  \ingroup PkgDeformableSurfaceSweepers
  What an adaptive subdivision did (`Rubber_sweeper_deformation_3::refine()`).
*/
struct Rubber_sweep_refinement_report
{
  std::size_t levels = 0;       ///< the refinement levels done
  std::size_t new_vertices = 0; ///< vertices inserted, numbered after the existing ones
  double longest_edge = 0;      ///< the longest deformed edge at the end
  bool converged = false;       ///< no deformed edge is longer than the threshold
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline double smoothstep(double x) { return x * x * (3 - 2 * x); }

// H(G) for the index factor alpha
inline double sweeping_parameter(double G, double alpha, Sweeping_function f)
{
  if(!(G < 1))
    return 0;
  const double u = 1 - std::max(0.0, G);
  if(f == Sweeping_function::POWER)
    return std::pow(u, alpha);
  const double y = std::pow(0.5, alpha);                              // S(a) = 2^-alpha
  // a = S^-1(y); for a tiny y (a large alpha) the closed form loses its digits: S(a) ~ 3 a^2
  const double a = y < 1e-6 ? std::sqrt(y / 3) : 0.5 - std::sin(std::asin(1 - 2 * y) / 3);
  const double b = u / ((1 / a - 2) * (1 - u) + 1);                    // Schlick's bias, b(1/2) = a
  return smoothstep(b);
}

// The smallest Euclidean distance from each query to a set of sites (a kd-tree).
inline std::vector<double> euclidean_distances_to(const std::vector<Vec3>& sites, const std::vector<Vec3>& queries)
{
  using K = CGAL::Simple_cartesian<double>;
  using Traits = CGAL::Search_traits_3<K>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  std::vector<double> out(queries.size(), std::numeric_limits<double>::infinity());
  if(sites.empty())
    return out;
  std::vector<K::Point_3> pts;
  pts.reserve(sites.size());
  for(const Vec3& s : sites)
    pts.emplace_back(s[0], s[1], s[2]);
  typename Search::Tree tree(pts.begin(), pts.end());
  tree.build();
  for(std::size_t i = 0; i < queries.size(); ++i) {
    Search search(tree, K::Point_3(queries[i][0], queries[i][1], queries[i][2]), 1);
    out[i] = std::sqrt(search.begin()->second);
  }
  return out;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSweepers
  \cgalModels `SweepTrajectory`

  A smooth trajectory `P(t)`, `t` in `[0, 1]`, through (or near) user points: per coordinate a
  natural cubic spline over the chord-length parameters `u_i` of the points (scaled to `[0, 1]`).
  With `smoothing = 0` it interpolates the points; with `smoothing = lambda > 0` it is the cubic
  smoothing spline (Reinsch's algorithm) minimizing
  `(1/n) sum |P(u_i) - p_i|^2 + lambda int_0^1 |P''(u)|^2 du`, which is how a hand-drawn path is
  smoothed (`fit_sketch_trajectory()`). Two points give a straight segment. The curve is
  parameterized by chord length, so a sweep moves along it at a nearly even pace.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Cubic_spline_trajectory_3
{
public:
  /// The kernel.
  using Geom_traits = GeomTraits;
  /// The number type.
  using FT = typename GeomTraits::FT;
  /// The point type.
  using Point_3 = typename GeomTraits::Point_3;
  /// The vector type.
  using Vector_3 = typename GeomTraits::Vector_3;

  /*!
    Builds the spline through `points` (consecutive repeated points count once).
    \tparam PointRange a range of `Point_3`.
    \throws std::invalid_argument if a point is not finite, if fewer than two distinct points are
    given, or if `smoothing` is negative or not finite.
  */
  template <class PointRange>
  explicit Cubic_spline_trajectory_3(const PointRange& points, double smoothing = 0)
  {
    const char* where = "Cubic_spline_trajectory_3";
    internal::check_non_negative(smoothing, where, "smoothing");
    std::vector<internal::Vec3> p;
    for(const Point_3& q : points) {
      const internal::Vec3 v = internal::vec3_of(q);
      if(!internal::finite3(v))
        internal::throw_invalid_argument(where, "a trajectory point is not finite");
      if(p.empty() || internal::norm3(v - p.back()) > 0)
        p.push_back(v);
    }
    if(p.size() < 2)
      internal::throw_invalid_argument(where, "the trajectory is degenerate: fewer than two distinct points");
    const std::size_t n = p.size();
    u_.assign(n, 0);
    for(std::size_t i = 1; i < n; ++i)
      u_[i] = u_[i - 1] + internal::norm3(p[i] - p[i - 1]);
    const double total = u_.back();
    for(double& x : u_)
      x /= total;
    u_.back() = 1;
    y_ = p;
    m_.assign(n, internal::Vec3{0, 0, 0});
    if(n < 3)
      return;
    // Reinsch: (R + lambda' Q^T Q) gamma = Q^T y, y' = y - lambda' Q gamma, lambda' = n lambda
    const std::size_t k = n - 2;
    std::vector<double> h(n - 1);
    for(std::size_t i = 0; i + 1 < n; ++i)
      h[i] = u_[i + 1] - u_[i];
    using SpMat = Eigen::SparseMatrix<double>;
    SpMat Q(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
    SpMat R(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    std::vector<Eigen::Triplet<double> > tq, tr;
    for(std::size_t j = 1; j + 1 < n; ++j) {
      const Eigen::Index c = Eigen::Index(j - 1);
      tq.emplace_back(Eigen::Index(j - 1), c, 1 / h[j - 1]);
      tq.emplace_back(Eigen::Index(j), c, -1 / h[j - 1] - 1 / h[j]);
      tq.emplace_back(Eigen::Index(j + 1), c, 1 / h[j]);
      tr.emplace_back(c, c, (h[j - 1] + h[j]) / 3);
      if(j + 2 < n) {
        tr.emplace_back(c, c + 1, h[j] / 6);
        tr.emplace_back(c + 1, c, h[j] / 6);
      }
    }
    Q.setFromTriplets(tq.begin(), tq.end());
    R.setFromTriplets(tr.begin(), tr.end());
    const double lambda = smoothing * double(n);
    SpMat A = R;
    if(lambda > 0)
      A = SpMat(R + lambda * SpMat(Q.transpose() * Q));
    Eigen::MatrixXd Y(Eigen::Index(n), 3);
    for(std::size_t i = 0; i < n; ++i)
      for(int c = 0; c < 3; ++c)
        Y(Eigen::Index(i), c) = p[i][std::size_t(c)];
    Eigen::SimplicialLDLT<SpMat> solver(A);
    if(solver.info() != Eigen::Success)
      internal::throw_invalid_argument(where, "the spline system is singular");
    const Eigen::MatrixXd gamma = solver.solve(SpMat(Q.transpose()) * Y);
    if(lambda > 0) {
      const Eigen::MatrixXd fitted = Y - lambda * (Q * gamma);
      for(std::size_t i = 0; i < n; ++i)
        y_[i] = {fitted(Eigen::Index(i), 0), fitted(Eigen::Index(i), 1), fitted(Eigen::Index(i), 2)};
    }
    for(std::size_t j = 1; j + 1 < n; ++j)
      m_[j] = {gamma(Eigen::Index(j - 1), 0), gamma(Eigen::Index(j - 1), 1), gamma(Eigen::Index(j - 1), 2)};
  }

  /// `P(t)`, `t` clamped to `[0, 1]`.
  Point_3 point(const FT& t) const { return to_point(eval(CGAL::to_double(t), 0)); }
  /// `P'(t)`.
  Vector_3 derivative(const FT& t) const { return to_vector(eval(CGAL::to_double(t), 1)); }
  /// `P''(t)`.
  Vector_3 second_derivative(const FT& t) const { return to_vector(eval(CGAL::to_double(t), 2)); }

  /// The parameters `u_i` of the (distinct) points, from 0 to 1.
  const std::vector<double>& knots() const { return u_; }
  /// `P(u_i)`: the points themselves without smoothing.
  Point_3 knot_point(std::size_t i) const { return to_point(y_.at(i)); }
  /// The number of distinct points.
  std::size_t number_of_knots() const { return u_.size(); }

private:
  static Point_3 to_point(const internal::Vec3& v) { return Point_3(v[0], v[1], v[2]); }
  static Vector_3 to_vector(const internal::Vec3& v) { return Vector_3(v[0], v[1], v[2]); }

  internal::Vec3 eval(double t, int order) const
  {
    t = std::min(1.0, std::max(0.0, t));
    const std::size_t i =
      std::min(u_.size() - 2, std::size_t(std::upper_bound(u_.begin(), u_.end(), t) - u_.begin()) - 1);
    const double h = u_[i + 1] - u_[i], a = u_[i + 1] - t, b = t - u_[i];
    if(order == 0 && (b == 0 || a == 0)) // exactly the knot's point
      return b == 0 ? y_[i] : y_[i + 1];
    internal::Vec3 out;
    for(std::size_t c = 0; c < 3; ++c) {
      const double m0 = m_[i][c], m1 = m_[i + 1][c], c0 = y_[i][c] / h - m0 * h / 6, c1 = y_[i + 1][c] / h - m1 * h / 6;
      if(order == 0)
        out[c] = (m0 * a * a * a + m1 * b * b * b) / (6 * h) + c0 * a + c1 * b;
      else if(order == 1)
        out[c] = (-m0 * a * a + m1 * b * b) / (2 * h) - c0 + c1;
      else
        out[c] = (m0 * a + m1 * b) / h;
    }
    return out;
  }

  std::vector<double> u_;
  std::vector<internal::Vec3> y_, m_;
};

/*!
  \ingroup PkgDeformableSurfaceSweepers

  The trajectory of a hand-drawn path, as the paper does for mouse input (section 5): the polyline
  is simplified by Douglas-Peucker with `tolerance` (the simplified path stays within `tolerance`
  of every input point; its ends are kept), then fitted by a `Cubic_spline_trajectory_3` with the
  given `smoothing`.

  \tparam PointRange a range of `GeomTraits::Point_3`.
  \throws std::invalid_argument if `tolerance` is negative, or as `Cubic_spline_trajectory_3`.
*/
template <class GeomTraits, class PointRange>
Cubic_spline_trajectory_3<GeomTraits> fit_sketch_trajectory(const PointRange& polyline, double tolerance,
                                                            double smoothing = 1e-6)
{
  internal::check_non_negative(tolerance, "fit_sketch_trajectory", "tolerance");
  std::vector<internal::Vec3> p;
  for(const auto& q : polyline)
    p.push_back(internal::vec3_of(q));
  std::vector<char> keep(p.size(), 0);
  if(!p.empty()) {
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t> > stack{{0, p.size() - 1}};
    while(!stack.empty()) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      if(b <= a + 1)
        continue;
      const internal::Vec3 ab = p[b] - p[a];
      const double l2 = internal::dot3(ab, ab);
      double worst = -1;
      std::size_t at = a;
      for(std::size_t i = a + 1; i < b; ++i) {
        const internal::Vec3 ap = p[i] - p[a];
        const double s = l2 > 0 ? std::min(1.0, std::max(0.0, internal::dot3(ap, ab) / l2)) : 0.0;
        const double d = internal::norm3(ap - s * ab);
        if(d > worst) {
          worst = d;
          at = i;
        }
      }
      if(worst > tolerance) {
        keep[at] = 1;
        stack.emplace_back(a, at);
        stack.emplace_back(at, b);
      }
    }
  }
  std::vector<typename GeomTraits::Point_3> kept;
  for(std::size_t i = 0; i < p.size(); ++i)
    if(keep[i])
      kept.emplace_back(p[i][0], p[i][1], p[i][2]);
  return Cubic_spline_trajectory_3<GeomTraits>(kept, smoothing);
}

/*!
  \ingroup PkgDeformableSurfaceSweepers
  \cgalModels `SweepTrajectory`

  Any curve given by three callables: `P(t)`, `P'(t)` and `P''(t)` (for example an analytic
  helix); see `make_parametric_trajectory()`.
*/
template <class GeomTraits, class PointFunction, class DerivativeFunction, class SecondDerivativeFunction>
class Parametric_trajectory_3
{
public:
  /// The number type.
  using FT = typename GeomTraits::FT;
  /// The point type.
  using Point_3 = typename GeomTraits::Point_3;
  /// The vector type.
  using Vector_3 = typename GeomTraits::Vector_3;

  /// The curve of `p`, with the derivatives `dp` and `ddp`.
  Parametric_trajectory_3(PointFunction p, DerivativeFunction dp, SecondDerivativeFunction ddp)
    : p_(std::move(p)), dp_(std::move(dp)), ddp_(std::move(ddp))
  {
  }
  /// `P(t)`.
  Point_3 point(const FT& t) const { return p_(t); }
  /// `P'(t)`.
  Vector_3 derivative(const FT& t) const { return dp_(t); }
  /// `P''(t)`.
  Vector_3 second_derivative(const FT& t) const { return ddp_(t); }

private:
  PointFunction p_;
  DerivativeFunction dp_;
  SecondDerivativeFunction ddp_;
};

/*!
  \ingroup PkgDeformableSurfaceSweepers
  A `Parametric_trajectory_3` from callables returning `GeomTraits::Point_3` and `GeomTraits::Vector_3`.
*/
template <class GeomTraits, class P, class DP, class DDP>
Parametric_trajectory_3<GeomTraits, P, DP, DDP> make_parametric_trajectory(P p, DP dp, DDP ddp)
{
  return Parametric_trajectory_3<GeomTraits, P, DP, DDP>(std::move(p), std::move(dp), std::move(ddp));
}

/*!
  \ingroup PkgDeformableSurfaceSweepers

  Surface deformation with rubber sweepers (Li, Ge, Wang, "Dynamic surface deformation and modeling
  using rubber sweepers"): the mesh is pulled or pushed along trajectory curves like a rubber band.

  For a handle vertex `h` and a trajectory `P(t)` with its moving frame `F(t)`, every vertex `v`
  gets its local coordinates `L(v) = F(0)^-1 (v - P(0))` and its global parameter `G(v)` in
  `[0, 1]` (0 at the handle, 1 where nothing moves), and goes to
  `T(v) = P(H(v)) + F(H(v)) L(v)` with the sweeping parameter `H = (1 - G)^alpha`
  (`Sweeping_function`). Without constraints, `G = D / max D`, `D(v)` the topological distance
  from the handle (`topological_distances()`) or the Euclidean one (`Distance_metric`).
  Constraints (sections 4.2, 4.3 and 4.5 of the paper):
  - the boundary constraint: the border of an open surface stays, through `B(v)`, the distance to
    the border computed from all border vertices at once, and `G = D / (D + B)`;
  - locked vertices `l_i`: `G_i = D / (D + D(v, l_i))`. The paper combines them harmonically,
    `G = k / sum 1/G_i`, which is below 1 at a locked vertex as soon as `k > 1`, so that vertex
    would move. This class takes the harmonic mean of the complements instead,
    `1 - G = k / sum 1/(1 - G_i)`: identical for one constraint, and with several it is 1 at every
    locked vertex (and at the border with the boundary constraint, whose term joins the others);
  - a region of interest per handle: the faces of a segmentation (for example
    `marker_controlled_segmentation()`) or the vertices within a distance of the handle; nothing
    outside moves, and the region's border carries the boundary constraint.

  With several handles, `T(v) = sum H_i T_i(v) / sum H_i` (equation 6): each handle is then pulled
  short of the end of its curve by the others. The animation frame `S(s)`, `s` in `[0, 1]`, is
  `T` with `P` and `F` at `s H(v)` (equation 11).

  The distances and parameters of a handle are computed once (`preprocess()`); a new trajectory
  or a new `s` costs one pass over the vertices, in parallel with `CGAL::Parallel_tag`.
  `refine()` is the adaptive subdivision of section 4.4. The original positions are kept, so the
  deformation is always from the undeformed mesh; `reset()` puts them back.

  The mesh must not be changed by other code while the sweeper lives (except through `refine()`).

  \tparam TriangleMesh a model of `MutableFaceGraph` (triangle faces for `refine()`).
  \tparam VertexPointMap a model of `ReadWritePropertyMap` from vertices to points.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`.
*/
template <class TriangleMesh,
          class VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Rubber_sweeper_deformation_3
{
public:
  /// \name Types
  /// @{

  /// The mesh type.
  using Triangle_mesh = TriangleMesh;
  /// The vertex point map.
  using Vertex_point_map = VertexPointMap;
  /// The point type.
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  /// The kernel of the points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  /// The vertex type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The face type.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// @}

  /*!
    Prepares the sweeper of `tm` and keeps its original positions.

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{the positions; deformations are written there}
        \cgalParamType{`VertexPointMap`}
        \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
      \cgalParamNEnd
      \cgalParamNBegin{distance_metric}
        \cgalParamDescription{the distance `D` that parameterizes the sweep}
        \cgalParamType{`Distance_metric`}
        \cgalParamDefault{`Distance_metric::TOPOLOGICAL`}
      \cgalParamNEnd
      \cgalParamNBegin{boundary_constraint}
        \cgalParamDescription{whether the border of an open surface stays (ignored on a closed mesh)}
        \cgalParamType{`bool`}
        \cgalParamDefault{`false`}
      \cgalParamNEnd
      \cgalParamNBegin{sweeping_function}
        \cgalParamDescription{the form of `H(G)`}
        \cgalParamType{`Sweeping_function`}
        \cgalParamDefault{`Sweeping_function::POWER`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `tm` has no vertex or a vertex with a non-finite coordinate.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Rubber_sweeper_deformation_3(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : tm_(&tm),
      vpm_(parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                        get(CGAL::vertex_point, tm))),
      slot_(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    metric_ = choose_parameter(get_parameter(np, internal_np::distance_metric), Distance_metric::TOPOLOGICAL);
    boundary_constraint_ = choose_parameter(get_parameter(np, internal_np::boundary_constraint), false);
    function_ = choose_parameter(get_parameter(np, internal_np::sweeping_function), Sweeping_function::POWER);
    for(vertex_descriptor v : vertices(tm)) {
      const internal::Vec3 p = internal::vec3_of(get(vpm_, v));
      if(!internal::finite3(p))
        internal::throw_invalid_argument(where_, "a vertex of the mesh has a non-finite coordinate");
      verts_.push_back(v);
      orig_.push_back(p);
    }
    if(verts_.empty())
      internal::throw_invalid_argument(where_, "the mesh has no vertex");
    for(std::size_t i = 0; i < verts_.size(); ++i)
      put(slot_, verts_[i], i);
  }

  /// \name Handles
  /// @{

  /*!
    Adds the handle `h` that the trajectory `trajectory` (a model of `SweepTrajectory`) pulls;
    returns its index. `P(0)` is the origin of the local coordinates, so `h` lands at `P(1)` when
    `P(0)` is its position (the usual case).

    \cgalNamedParamsBegin
      \cgalParamNBegin{index_factor}
        \cgalParamDescription{`alpha`: the larger, the more concentrated the deformation around the handle}
        \cgalParamType{`double`, positive}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{moving_frame}
        \cgalParamDescription{the frame `F(t)`}
        \cgalParamType{`Moving_frame`}
        \cgalParamDefault{`Moving_frame::ROTATION_MINIMIZING`}
      \cgalParamNEnd
      \cgalParamNBegin{region_of_interest_distance}
        \cgalParamDescription{when finite, only the vertices closer to the handle (in the sweeper's metric) move, and the region's border is held}
        \cgalParamType{`double`, positive}
        \cgalParamDefault{infinity (the whole mesh)}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `h` is not a vertex of the mesh or is locked, if the trajectory
    is degenerate (a vanishing or non-finite derivative) or a parameter is out of range; nothing is
    added then.
  */
  template <class Trajectory, class NamedParameters = parameters::Default_named_parameters>
  std::size_t add_handle(vertex_descriptor h, const Trajectory& trajectory,
                         const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const std::size_t s = slot_of(h, "add_handle");
    if(is_locked(s))
      internal::throw_invalid_argument("add_handle", "the handle vertex is locked");
    if(boundary_constraint_ && CGAL::is_border(h, *tm_))
      internal::throw_invalid_argument("add_handle", "the handle vertex is on the border held by the boundary constraint");
    Handle handle;
    handle.slot = s;
    handle.alpha = choose_parameter(get_parameter(np, internal_np::index_factor), 1.0);
    internal::check_positive(handle.alpha, "add_handle", "index_factor");
    const Moving_frame frame =
      choose_parameter(get_parameter(np, internal_np::moving_frame), Moving_frame::ROTATION_MINIMIZING);
    const double roi = choose_parameter(get_parameter(np, internal_np::region_of_interest_distance),
                                        std::numeric_limits<double>::infinity());
    if(!(roi > 0))
      internal::throw_invalid_argument("add_handle", "parameter 'region_of_interest_distance' must be positive");
    handle.path = make_path(trajectory, frame, "add_handle");
    if(std::isfinite(roi)) {
      handle.roi = Region::DISTANCE;
      handle.roi_distance = roi;
    }
    handles_.push_back(std::move(handle));
    return handles_.size() - 1;
  }

  /*!
    Adds a handle at the vertex closest to `P(0)` (the paper's rule when `P(0)` is off the mesh);
    see the other overload.
  */
  template <class Trajectory, class NamedParameters = parameters::Default_named_parameters>
  std::size_t add_handle(const Trajectory& trajectory, const NamedParameters& np = parameters::default_values())
  {
    return add_handle(closest_vertex(trajectory.point(0)), trajectory, np);
  }

  /// The vertex of the mesh closest to `p` in the original positions.
  vertex_descriptor closest_vertex(const Point_3& p) const
  {
    const internal::Vec3 q = internal::vec3_of(p);
    if(!internal::finite3(q))
      internal::throw_invalid_argument("closest_vertex", "the point is not finite");
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < orig_.size(); ++i) {
      const internal::Vec3 d = orig_[i] - q;
      const double d2 = internal::dot3(d, d);
      if(d2 < bd) {
        bd = d2;
        best = i;
      }
    }
    return verts_[best];
  }

  /// Replaces the trajectory of handle `i` (its frame type stays); costs nothing until `deform()`.
  template <class Trajectory>
  void set_trajectory(std::size_t i, const Trajectory& trajectory)
  {
    check_handle(i);
    handles_[i].path = make_path(trajectory, handles_[i].path.frame_type(), "set_trajectory");
  }

  /// Sets the frame that the trajectory of handle `i` carries.
  void set_moving_frame(std::size_t i, Moving_frame frame)
  {
    check_handle(i);
    handles_[i].path = internal::Swept_path(handles_[i].path.curve(), frame, "set_moving_frame");
  }

  /// Sets the index factor `alpha > 0` of handle `i`; one pass over the vertices at the next `deform()`.
  void set_index_factor(std::size_t i, double alpha)
  {
    check_handle(i);
    internal::check_positive(alpha, "set_index_factor", "index_factor");
    handles_[i].alpha = alpha;
    handles_[i].stale_sweep = true;
  }

  /// Sets the form of the sweeping parameter of every handle.
  void set_sweeping_function(Sweeping_function f)
  {
    function_ = f;
    for(Handle& h : handles_)
      h.stale_sweep = true;
  }

  /*!
    Limits handle `i` to the vertices of the faces `faces` (which must hold the handle): the
    vertices of the region that are also on a face outside it (or on the mesh border, under the
    boundary constraint) form its border, which does not move; distances are measured inside.
    \tparam FaceRange a range of `face_descriptor`.
  */
  template <class FaceRange>
  void set_region_of_interest(std::size_t i, const FaceRange& faces_of_region)
  {
    check_handle(i);
    std::vector<unsigned char> label(verts_.size(), OUT);
    auto in_face = get(CGAL::dynamic_face_property_t<bool>(), *tm_);
    for(face_descriptor f : faces(*tm_))
      put(in_face, f, false);
    for(face_descriptor f : faces_of_region) {
      put(in_face, f, true);
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, *tm_), *tm_))
        label[get(slot_, v)] = IN;
    }
    for(face_descriptor f : faces(*tm_))
      if(!get(in_face, f))
        for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, *tm_), *tm_))
          if(label[get(slot_, v)] == IN)
            label[get(slot_, v)] = ANCHOR;
    if(label[handles_[i].slot] != IN)
      internal::throw_invalid_argument("set_region_of_interest", "the handle is not inside the region (or is on its border)");
    handles_[i].roi = Region::VERTICES;
    handles_[i].label = std::move(label);
    handles_[i].stale_distances = true;
  }

  /*!
    Limits handle `i` to the faces of the patch `patch` of a user segmentation (for example the
    output of `marker_controlled_segmentation()`), as the other overload does with those faces.
    \tparam FacePatchMap a model of `ReadablePropertyMap` from faces to the type of `patch`.
  */
  template <class FacePatchMap, class PatchId>
  void set_region_of_interest(std::size_t i, const FacePatchMap& face_patch_map, const PatchId& patch)
  {
    std::vector<face_descriptor> region;
    for(face_descriptor f : faces(*tm_))
      if(get(face_patch_map, f) == patch)
        region.push_back(f);
    set_region_of_interest(i, region);
  }

  /// Limits handle `i` to the vertices closer than `d > 0` to it.
  void set_region_of_interest_distance(std::size_t i, double d)
  {
    check_handle(i);
    internal::check_positive(d, "set_region_of_interest_distance", "region_of_interest_distance");
    handles_[i].roi = Region::DISTANCE;
    handles_[i].roi_distance = d;
    handles_[i].stale_distances = true;
  }

  /// Lets handle `i` move the whole mesh again.
  void clear_region_of_interest(std::size_t i)
  {
    check_handle(i);
    handles_[i].roi = Region::NONE;
    handles_[i].label.clear();
    handles_[i].stale_distances = true;
  }

  /// The number of handles.
  std::size_t number_of_handles() const { return handles_.size(); }
  /// The vertex of handle `i`.
  vertex_descriptor handle_vertex(std::size_t i) const
  {
    check_handle(i);
    return verts_[handles_[i].slot];
  }
  /// @}

  /// \name Constraints
  /// @{

  /*!
    Sets whether the border of an open surface stays (`G = D / (D + B)`).
    \throws std::invalid_argument if a handle is on the border (nothing changes).
  */
  void set_boundary_constraint(bool b)
  {
    if(b)
      for(const Handle& h : handles_)
        if(CGAL::is_border(verts_[h.slot], *tm_))
          internal::throw_invalid_argument("set_boundary_constraint", "a handle is on the border that the constraint would hold");
    if(b != boundary_constraint_)
      mark_all_stale();
    boundary_constraint_ = b;
  }
  /// Whether the boundary constraint is on.
  bool boundary_constraint() const { return boundary_constraint_; }

  /*!
    Locks `v`: it never moves; it is one point constraint `l_i` of the paper.
    \throws std::invalid_argument if `v` is not a vertex or is a handle.
  */
  void insert_locked_vertex(vertex_descriptor v) { insert_locked_vertices(std::vector<vertex_descriptor>{v}); }

  /*!
    Locks every vertex of `range` as one point constraint: its term uses the distance to the
    nearest of them, `G_l = D / (D + D(v, range))` (one multi-source search, so that locking a
    whole region costs what locking one vertex does).
    \throws std::invalid_argument if a vertex is not a vertex of the mesh or is a handle (nothing is locked then).
  */
  template <class VertexRange>
  void insert_locked_vertices(const VertexRange& range)
  {
    const char* where = "insert_locked_vertices";
    std::vector<vertex_descriptor> wanted(std::begin(range), std::end(range));
    if(wanted.empty())
      return;
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::vector<std::size_t> term;
    for(std::size_t i = 0; i < verts_.size(); ++i) // one pass: safe for descriptors of other meshes
      if(std::binary_search(wanted.begin(), wanted.end(), verts_[i]))
        term.push_back(i);
    if(term.size() != wanted.size())
      internal::throw_invalid_argument(where, "a vertex is not a vertex of the mesh");
    for(const Handle& h : handles_)
      if(std::binary_search(term.begin(), term.end(), h.slot))
        internal::throw_invalid_argument(where, "the vertex is a handle");
    locked_.resize(verts_.size(), 0);
    for(std::size_t i : term)
      locked_[i] = 1;
    locks_.push_back(std::move(term));
    lock_distances_.clear();
    mark_all_stale();
  }
  /// Unlocks every vertex.
  void clear_locked_vertices()
  {
    locks_.clear();
    locked_.clear();
    lock_distances_.clear();
    mark_all_stale();
  }
  /// @}

  /// \name Deformation
  /// @{

  /*!
    Computes the distances and the global and sweeping parameters of the handles that need them
    (new handles, changed regions or constraints); `deform()` calls it when needed.
    \returns `false` if a handle reaches no other vertex (an isolated vertex, or a region of one
    vertex): that handle moves alone.
  */
  bool preprocess()
  {
    bool ok = true;
    for(Handle& h : handles_) {
      if(h.stale_distances)
        compute_global_parameter(h);
      if(h.stale_distances || h.stale_sweep)
        compute_sweeping_parameter(h);
      h.stale_distances = h.stale_sweep = false;
      ok = ok && h.reaches_others;
    }
    return ok;
  }

  /*!
    Writes the deformed positions `T(v)` for the animation parameter `s` in `[0, 1]` (`s = 1`: the
    handles at the ends of their curves, `s = 0`: the original mesh) into the vertex point map.
    \throws std::invalid_argument if `s` is not in `[0, 1]`.
  */
  Rubber_sweep_report deform(double s = 1)
  {
    if(!(s >= 0 && s <= 1))
      internal::throw_invalid_argument("deform", "parameter 's' must be in [0, 1]");
    preprocess();
    s_ = s;
    const std::size_t n = verts_.size(), k = handles_.size();
    std::vector<double>& moved = moved_; // kept across passes: no allocation per pass
    moved.assign(n, -1);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      internal::Vec3 acc{0, 0, 0};
      double wsum = 0;
      for(std::size_t j = 0; j < k; ++j) {
        const double H = handles_[j].H[i];
        if(!(H > 0))
          continue;
        acc = acc + H * handles_[j].path.transform(s * H, orig_[i]);
        wsum += H;
      }
      if(wsum > 0) {
        const internal::Vec3 p = (1 / wsum) * acc;
        put(vpm_, verts_[i], Point_3(p[0], p[1], p[2]));
        moved[i] = internal::norm3(p - orig_[i]);
      } else {
        put(vpm_, verts_[i], Point_3(orig_[i][0], orig_[i][1], orig_[i][2]));
      }
    }, 1024);
    Rubber_sweep_report report;
    for(double m : moved)
      if(m >= 0) {
        ++report.moved_vertices;
        report.largest_displacement = std::max(report.largest_displacement, m);
      }
    return report;
  }

  /*!
    The adaptive subdivision of section 4.4: while some deformed edge is longer than
    `maximum_edge_length`, the faces around such edges are refined on the undeformed mesh by
    `refine_faces()` with the modified butterfly rule (red-green closure, no T-junction), the global
    parameters of the new vertices are interpolated from the ends of their edges (so a vertex keeps
    its place from one level to the next), and the mesh is deformed again with the last `s`. New
    vertices are numbered after the existing ones.

    \cgalNamedParamsBegin
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most refinement levels}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{10}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if the mesh is not a triangle mesh or `maximum_edge_length` is
    not positive (the mesh is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Rubber_sweep_refinement_report refine(double maximum_edge_length, const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    internal::check_positive(maximum_edge_length, "refine", "maximum_edge_length");
    if(!CGAL::is_triangle_mesh(*tm_))
      internal::throw_invalid_argument("refine", "the mesh is not a triangle mesh");
    const unsigned levels = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10u);
    Rubber_sweep_refinement_report report;
    deform(s_);
    for(;;) {
      std::vector<face_descriptor> selected;
      report.longest_edge = 0;
      auto chosen = get(CGAL::dynamic_face_property_t<bool>(), *tm_);
      for(face_descriptor f : faces(*tm_))
        put(chosen, f, false);
      for(auto e : edges(*tm_)) {
        const auto hd = halfedge(e, *tm_);
        const double l = internal::norm3(internal::vec3_of(get(vpm_, source(hd, *tm_))) -
                                         internal::vec3_of(get(vpm_, target(hd, *tm_))));
        report.longest_edge = std::max(report.longest_edge, l);
        if(!(l > maximum_edge_length))
          continue;
        for(auto g : {hd, opposite(hd, *tm_)})
          if(!is_border(g, *tm_) && !get(chosen, face(g, *tm_))) {
            put(chosen, face(g, *tm_), true);
            selected.push_back(face(g, *tm_));
          }
      }
      if(selected.empty()) {
        report.converged = true;
        break;
      }
      if(report.levels == levels)
        break;
      restore_positions();
      auto on_split = [this](vertex_descriptor v, vertex_descriptor a, vertex_descriptor b) { add_midway_vertex(v, a, b); };
      const auto r = refine_faces(*tm_, selected,
                                  parameters::refinement_rule(Refinement_rule::BUTTERFLY,
                                                              parameters::edge_split_visitor(std::ref(on_split)))
                                    .vertex_point_map(vpm_));
      report.new_vertices += r.new_vertices;
      ++report.levels;
      boundary_distance_.clear();
      lock_distances_.clear();
      for(Handle& h : handles_)
        if(!h.stale_distances)
          h.stale_sweep = true;
      deform(s_);
    }
    return report;
  }

  /// Puts the original positions back (the handles and parameters stay).
  void reset()
  {
    restore_positions();
    s_ = 0;
  }
  /// @}

  /// \name Access
  /// @{

  /// The global parameter `G(v)` in `[0, 1]` of handle `i` (after `preprocess()`).
  double global_parameter(std::size_t i, vertex_descriptor v) const { return parameters_of(i).G[get(slot_, v)]; }
  /// The sweeping parameter `H(v)` of handle `i` (after `preprocess()`).
  double sweeping_parameter(std::size_t i, vertex_descriptor v) const { return parameters_of(i).H[get(slot_, v)]; }
  /// The distance `D(v)` from handle `i` (after `preprocess()`; `+infinity` when not reached).
  double distance_to_handle(std::size_t i, vertex_descriptor v) const { return parameters_of(i).D[get(slot_, v)]; }
  /// The original (undeformed) position of `v`.
  Point_3 original_position(vertex_descriptor v) const
  {
    const internal::Vec3& p = orig_[get(slot_, v)];
    return Point_3(p[0], p[1], p[2]);
  }
  /// The trajectory point `P(t)` of handle `i` (its frame is applied to the local coordinates).
  Point_3 trajectory_point(std::size_t i, double t) const
  {
    check_handle(i);
    const internal::Vec3 p = handles_[i].path.point(t);
    return Point_3(p[0], p[1], p[2]);
  }
  /// The metric of the distances.
  Distance_metric distance_metric() const { return metric_; }
  /// @}

private:
  enum Label : unsigned char { OUT = 0, IN = 1, ANCHOR = 2 };
  using Slot_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type;
  enum class Region { NONE, DISTANCE, VERTICES };

  struct Handle
  {
    std::size_t slot = 0;
    internal::Swept_path path;
    double alpha = 1;
    Region roi = Region::NONE;
    double roi_distance = std::numeric_limits<double>::infinity();
    std::vector<unsigned char> label; // Region::VERTICES
    std::vector<double> D, G, H;
    bool stale_distances = true, stale_sweep = true, reaches_others = true;
  };

  struct Original_point_map
  {
    using key_type = vertex_descriptor;
    using value_type = internal::Vec3;
    using reference = const internal::Vec3&;
    using category = boost::readable_property_map_tag;
    const std::vector<internal::Vec3>* orig;
    Slot_map slot;
    friend const internal::Vec3& get(const Original_point_map& m, vertex_descriptor v) { return (*m.orig)[get(m.slot, v)]; }
  };

  struct Label_map
  {
    using key_type = vertex_descriptor;
    using value_type = bool;
    using reference = bool;
    using category = boost::readable_property_map_tag;
    const std::vector<unsigned char>* label;
    Slot_map slot;
    friend bool get(const Label_map& m, vertex_descriptor v) { return (*m.label)[get(m.slot, v)] != OUT; }
  };

  static constexpr const char* where_ = "Rubber_sweeper_deformation_3";
  static constexpr double inf_ = std::numeric_limits<double>::infinity();

  template <class Trajectory>
  static internal::Swept_path make_path(const Trajectory& trajectory, Moving_frame frame, const char* where)
  {
    return internal::Swept_path(std::make_shared<internal::Trajectory_holder<Trajectory> >(trajectory), frame, where);
  }

  std::size_t slot_of(vertex_descriptor v, const char* where) const
  {
    // a linear search: safe for a descriptor that is not of this mesh
    const auto it = std::find(verts_.begin(), verts_.end(), v);
    if(it == verts_.end())
      internal::throw_invalid_argument(where, "the vertex is not a vertex of the mesh");
    return std::size_t(it - verts_.begin());
  }

  void check_handle(std::size_t i) const
  {
    if(i >= handles_.size())
      internal::throw_invalid_argument(where_, "no handle " + std::to_string(i) + " (there are " +
                                                 std::to_string(handles_.size()) + ")");
  }

  const Handle& parameters_of(std::size_t i) const
  {
    check_handle(i);
    if(handles_[i].stale_distances || handles_[i].stale_sweep)
      internal::throw_invalid_argument(where_, "call preprocess() or deform() before reading the parameters");
    return handles_[i];
  }

  bool is_locked(std::size_t s) const { return s < locked_.size() && locked_[s]; }

  void mark_all_stale()
  {
    for(Handle& h : handles_)
      h.stale_distances = true;
  }

  void restore_positions()
  {
    for(std::size_t i = 0; i < verts_.size(); ++i)
      put(vpm_, verts_[i], Point_3(orig_[i][0], orig_[i][1], orig_[i][2]));
  }

  // Distances from `sources` in the sweeper's metric over the original positions, through the
  // vertices that `label` does not mark OUT (all without a label).
  std::vector<double> distances_from(const std::vector<std::size_t>& sources, const std::vector<unsigned char>* label) const
  {
    std::vector<double> d(verts_.size(), inf_);
    if(metric_ == Distance_metric::EUCLIDEAN) {
      std::vector<internal::Vec3> sites;
      for(std::size_t s : sources)
        sites.push_back(orig_[s]);
      d = internal::euclidean_distances_to(sites, orig_);
      if(label)
        for(std::size_t i = 0; i < d.size(); ++i)
          if((*label)[i] == OUT)
            d[i] = inf_;
      return d;
    }
    std::vector<vertex_descriptor> src;
    for(std::size_t s : sources)
      src.push_back(verts_[s]);
    const auto dmap = boost::make_iterator_property_map(d.data(), slot_);
    const Original_point_map opm{&orig_, slot_};
    if(label)
      topological_distances(*tm_, src, dmap,
                            parameters::vertex_region_map(Label_map{label, slot_}).vertex_point_map(opm).vertex_index_map(slot_));
    else
      topological_distances(*tm_, src, dmap, CGAL::parameters::vertex_point_map(opm).vertex_index_map(slot_));
    return d;
  }

  std::vector<std::size_t> border_slots() const
  {
    std::vector<std::size_t> out;
    for(std::size_t i = 0; i < verts_.size(); ++i)
      if(CGAL::is_border(verts_[i], *tm_))
        out.push_back(i);
    return out;
  }

  void compute_global_parameter(Handle& h)
  {
    const std::size_t n = verts_.size();
    const std::vector<unsigned char>* label = h.roi == Region::VERTICES ? &h.label : nullptr;
    h.D = distances_from({h.slot}, label);
    std::vector<unsigned char> region; // Region::DISTANCE: IN below the threshold, ANCHOR next to it
    if(h.roi == Region::DISTANCE) {
      region.assign(n, OUT);
      for(std::size_t i = 0; i < n; ++i)
        if(h.D[i] < h.roi_distance)
          region[i] = IN;
      for(std::size_t i = 0; i < n; ++i)
        if(region[i] == OUT)
          for(vertex_descriptor w : CGAL::vertices_around_target(halfedge(verts_[i], *tm_), *tm_))
            if(region[get(slot_, w)] == IN) {
              region[i] = ANCHOR;
              break;
            }
      if(metric_ == Distance_metric::EUCLIDEAN) // the region's border: the vertices just outside it
        for(std::size_t i = 0; i < n; ++i)
          if(region[i] == ANCHOR)
            region[i] = OUT;
      label = &region;
    }

    // the anchor term: the region's border and, under the boundary constraint, the mesh border
    std::vector<std::size_t> anchors;
    if(label)
      for(std::size_t i = 0; i < n; ++i)
        if((*label)[i] == ANCHOR || ((*label)[i] == IN && boundary_constraint_ && CGAL::is_border(verts_[i], *tm_)))
          anchors.push_back(i);
    std::vector<double> B;
    if(label) {
      if(h.roi == Region::DISTANCE && metric_ == Distance_metric::EUCLIDEAN) {
        // the border of a Euclidean ball: its distance to the sphere, plus the mesh border
        B.assign(n, inf_);
        for(std::size_t i = 0; i < n; ++i)
          if(region[i] == IN)
            B[i] = h.roi_distance - h.D[i];
        if(!anchors.empty()) {
          const std::vector<double> b2 = distances_from(anchors, label);
          for(std::size_t i = 0; i < n; ++i)
            B[i] = std::min(B[i], b2[i]);
        }
      } else if(!anchors.empty()) {
        B = distances_from(anchors, label);
      }
    }
    const std::vector<double>* border_term = B.empty() ? nullptr : &B;
    if(!label && boundary_constraint_) { // the mesh border's distances, shared by the handles
      if(boundary_distance_.size() != n) {
        const std::vector<std::size_t> border = border_slots();
        boundary_distance_ = border.empty() ? std::vector<double>(n, inf_) : distances_from(border, nullptr);
      }
      border_term = &boundary_distance_;
    }

    // the lock terms
    if(lock_distances_.size() != locks_.size()) {
      lock_distances_.clear();
      for(const std::vector<std::size_t>& term : locks_)
        lock_distances_.push_back(distances_from(term, nullptr));
    }
    std::vector<const std::vector<double>*> terms;
    if(border_term && std::isfinite((*border_term)[h.slot]))
      terms.push_back(border_term);
    for(const std::vector<double>& dl : lock_distances_)
      if(std::isfinite(dl[h.slot]))
        terms.push_back(&dl);

    double largest = 0;
    std::size_t reached = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(std::isfinite(h.D[i]) && (!label || (*label)[i] == IN)) {
        largest = std::max(largest, h.D[i]);
        ++reached;
      }
    h.reaches_others = reached > 1;
    h.G.assign(n, 1.0);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      const double D = h.D[i];
      if(!std::isfinite(D) || (label && (*label)[i] != IN))
        return;
      if(terms.empty()) {
        h.G[i] = largest > 0 ? D / largest : 0.0;
        return;
      }
      double sum = 0;
      for(const std::vector<double>* a : terms) {
        const double A = (*a)[i];
        if(!(A > 0)) {
          sum = inf_;
          break;
        }
        sum += std::isfinite(A) ? (D + A) / A : 1.0;
      }
      h.G[i] = std::min(1.0, std::max(0.0, 1 - double(terms.size()) / sum));
    }, 4096);
    h.G[h.slot] = 0;
  }

  void compute_sweeping_parameter(Handle& h)
  {
    h.H.resize(h.G.size());
    internal::parallel_for<ConcurrencyTag>(h.G.size(), [&](std::size_t i) {
      h.H[i] = internal::sweeping_parameter(h.G[i], h.alpha, function_);
    }, 4096);
  }

  // A vertex of the adaptive subdivision, on the edge (a, b) of the undeformed mesh: its
  // parameters are interpolated (those of a handle whose distances are stale are recomputed later).
  void add_midway_vertex(vertex_descriptor v, vertex_descriptor a, vertex_descriptor b)
  {
    const std::size_t sa = get(slot_, a), sb = get(slot_, b);
    put(slot_, v, verts_.size());
    verts_.push_back(v);
    orig_.push_back(internal::vec3_of(get(vpm_, v)));
    for(Handle& h : handles_) {
      if(h.roi == Region::VERTICES) {
        const unsigned char la = h.label[sa], lb = h.label[sb];
        h.label.push_back(la == OUT || lb == OUT ? OUT : (la == IN || lb == IN ? IN : ANCHOR));
      }
      if(h.stale_distances)
        continue;
      h.G.push_back(0.5 * (h.G[sa] + h.G[sb]));
      h.D.push_back(0.5 * (h.D[sa] + h.D[sb]));
      h.H.push_back(0);
    }
  }

  TriangleMesh* tm_;
  VertexPointMap vpm_;
  Slot_map slot_;
  std::vector<vertex_descriptor> verts_;
  std::vector<internal::Vec3> orig_;
  std::vector<Handle> handles_;
  std::vector<std::vector<std::size_t> > locks_; // the point constraints, each a set of vertices
  std::vector<unsigned char> locked_;
  std::vector<std::vector<double> > lock_distances_;
  std::vector<double> boundary_distance_;
  Distance_metric metric_ = Distance_metric::TOPOLOGICAL;
  bool boundary_constraint_ = false;
  Sweeping_function function_ = Sweeping_function::POWER;
  double s_ = 1;
  std::vector<double> moved_; // per vertex, the last pass's move (-1: not moved)
};

/*!
  \ingroup PkgDeformableSurfaceSweepers

  Deforms `tm` with one rubber sweeper: the handle is the vertex closest to `P(0)` of `trajectory`
  (a model of `SweepTrajectory`), and the mesh is swept with `Rubber_sweeper_deformation_3` to
  `s = 1`, then refined adaptively when `maximum_edge_length` is given.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the positions, read and written}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{index_factor}
      \cgalParamDescription{`alpha`}
      \cgalParamType{`double`, positive}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{moving_frame, sweeping_function, distance_metric, boundary_constraint, region_of_interest_distance}
      \cgalParamDescription{as for `Rubber_sweeper_deformation_3`}
      \cgalParamType{see there}
      \cgalParamDefault{see there}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{the locked vertices (`true`), together one point constraint (`insert_locked_vertices()`)}
      \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
      \cgalParamDefault{no vertex locked}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_edge_length}
      \cgalParamDescription{when positive, the adaptive subdivision until no deformed edge is longer}
      \cgalParamType{`double`}
      \cgalParamDefault{0 (no subdivision)}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the most levels of the adaptive subdivision}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{10}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the report of the deformation pass (after the subdivision, if any).
  \throws std::invalid_argument on bad input, as the class does; the mesh is unchanged then.
*/
template <class TriangleMesh, class Trajectory, class NamedParameters = parameters::Default_named_parameters>
Rubber_sweep_report deform_by_rubber_sweeper(TriangleMesh& tm, const Trajectory& trajectory,
                                             const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get(CGAL::vertex_point, tm));
  using Sweeper = Rubber_sweeper_deformation_3<TriangleMesh, decltype(vpm)>;
  Sweeper sweeper(tm, np);
  const double max_length = choose_parameter(get_parameter(np, internal_np::maximum_edge_length), 0.0);
  internal::check_non_negative(max_length, "deform_by_rubber_sweeper", "maximum_edge_length");
  const std::size_t h = sweeper.add_handle(trajectory, np);
  if constexpr(!is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value) {
    const auto locked = get_parameter(np, CGAL::internal_np::vertex_is_constrained);
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> range;
    for(auto v : vertices(tm))
      if(get(locked, v) && v != sweeper.handle_vertex(h))
        range.push_back(v);
    sweeper.insert_locked_vertices(range); // one point constraint: the distance to the nearest locked vertex
  }
  if(max_length > 0 && !CGAL::is_triangle_mesh(tm))
    internal::throw_invalid_argument("deform_by_rubber_sweeper", "the mesh is not a triangle mesh (needed by maximum_edge_length)");
  sweeper.preprocess();
  Rubber_sweep_report report = sweeper.deform(1);
  if(max_length > 0) {
    sweeper.refine(max_length, np);
    report = sweeper.deform(1);
  }
  return report;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
