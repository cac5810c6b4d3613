// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTELLIGENT_BALLOON_H
#define CGAL_DEFORMABLE_SURFACE_INTELLIGENT_BALLOON_H

/// \file intelligent_balloon.h
/// The intelligent balloon of Duan and Qin: a subdivision-based deformable surface that inflates by
/// minimizing a per-vertex cost function (a `CostFunction`) until it meets the boundary of the data,
/// merging on the way, then refines by global subdivision for its levels of detail.

#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/deforming_surface.h>
#include <DeformableSurface/internal/grid_components.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/subdivision.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The state of a vertex of an intelligent balloon that a `CostFunction` reads: the cost of the
  vertex at a trial position `x` is a function of `x` and of this state, taken at the start of the
  step (the vertex's neighbours do not move while its gradient is estimated).
*/
template <class GeomTraits>
struct Balloon_vertex
{
  typename GeomTraits::Point_3 position;               ///< where the vertex is at the start of the step
  typename GeomTraits::Vector_3 normal;                ///< its outward unit normal
  std::vector<typename GeomTraits::Point_3> ring;      ///< its neighbours, in order around it (consecutive ones share a face)
  double edge_length = 1;                              ///< the mean length of its edges
  double target_edge_length = 1;                       ///< the balloon's target edge length
};

/*!
  \ingroup PkgDeformableSurfaceBalloon
  \cgalModels `CostFunction`

  The deformation potential `D(x) = -s(x) (x - x_i) . n_i` of the balloon (Duan and Qin's inflating
  term): `x_i` and `n_i` the vertex's position and outward normal at the start of the step, `s` the
  inflation, a callable `double(const Point_3&)` in `[-1, 1]`, positive inside the data, zero on its
  boundary (and negative beyond, for an image). The central-difference gradient of `D` at `x_i` is
  `-s n_i`: the vertex moves outward by `s` (times the step) and stops where `s` vanishes.
*/
template <class GeomTraits, class Inflation>
class Deformation_potential
{
public:
  /// The potential of the inflation `s`.
  explicit Deformation_potential(Inflation s) : s_(std::move(s)) {}
  /// `D(x)`.
  double operator()(const Balloon_vertex<GeomTraits>& v, const typename GeomTraits::Point_3& x) const
  {
    return -double(s_(x)) * CGAL::to_double((x - v.position) * v.normal);
  }
  /// The inflation.
  const Inflation& inflation() const { return s_; }

private:
  Inflation s_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon
  \cgalModels `CostFunction`

  The boundary constraint `B(x) = min(d(x)^2, b^2) / (2 h)` of the balloon: `d` the (signed or
  unsigned) distance from `x` to the data boundary, a callable `double(const Point_3&)`
  (`+-infinity` far from it), `h` the target edge length and `b = band h`. Its gradient `d grad d / h`
  pulls a vertex within `b` of the boundary onto it (by the fraction `d / h` of the step), and
  vanishes farther away.
*/
template <class GeomTraits, class Distance>
class Boundary_constraint
{
public:
  /// The constraint of the distance `d`, active within `band` target edge lengths of the boundary.
  /// \throws std::invalid_argument if `band` is not positive.
  explicit Boundary_constraint(Distance d, double band = 2) : d_(std::move(d)), band_(band)
  {
    internal::check_positive(band, "Boundary_constraint", "band");
  }
  /// `B(x)`.
  double operator()(const Balloon_vertex<GeomTraits>& v, const typename GeomTraits::Point_3& x) const
  {
    const double h = v.target_edge_length, b = band_ * h;
    double d = std::abs(double(d_(x)));
    if(!(d < b))
      d = b;
    return d * d / (2 * h);
  }
  /// The distance.
  const Distance& distance() const { return d_; }

private:
  Distance d_;
  double band_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon
  \cgalModels `CostFunction`

  The curvature constraint (smoothness) of the balloon, `V(x) = |x - c_i|^2 / (2 l_i)`: `c_i` the
  centroid of the vertex's neighbours and `l_i` its mean edge length. Its gradient `(x - c_i) / l_i`
  moves the vertex towards the centroid (the umbrella operator, whose normal part is the discrete
  mean curvature normal): minimal where the surface is locally flat and its vertices evenly spaced.
*/
template <class GeomTraits>
struct Curvature_constraint
{
  /// `V(x)`.
  double operator()(const Balloon_vertex<GeomTraits>& v, const typename GeomTraits::Point_3& x) const
  {
    if(v.ring.empty())
      return 0;
    double c[3] = {0, 0, 0};
    for(const auto& p : v.ring) {
      c[0] += CGAL::to_double(p.x());
      c[1] += CGAL::to_double(p.y());
      c[2] += CGAL::to_double(p.z());
    }
    const double n = double(v.ring.size());
    const double dx = CGAL::to_double(x.x()) - c[0] / n, dy = CGAL::to_double(x.y()) - c[1] / n,
                 dz = CGAL::to_double(x.z()) - c[2] / n;
    return (dx * dx + dy * dy + dz * dz) / (2 * v.edge_length);
  }
};

/*!
  \ingroup PkgDeformableSurfaceBalloon
  \cgalModels `CostFunction`

  The angular constraint (well-shaped triangles) of the balloon,
  `A(x) = l_i sum_t sum_k (theta_tk(x) - pi/3)^2`: the sum over the triangles `t = (x, r_j, r_j+1)`
  around the vertex (`r` its ring) of the squared deviations of their three angles from 60 degrees,
  times its mean edge length `l_i` (so that its gradient, like the others', has no unit). Zero for
  equilateral triangles.
*/
template <class GeomTraits>
struct Angular_constraint
{
  /// `A(x)`.
  double operator()(const Balloon_vertex<GeomTraits>& v, const typename GeomTraits::Point_3& x) const
  {
    const std::size_t n = v.ring.size();
    if(n < 3)
      return 0;
    constexpr double third = 1.0471975511965976; // pi / 3
    auto angle = [](const typename GeomTraits::Vector_3& a, const typename GeomTraits::Vector_3& b) {
      const double la = std::sqrt(CGAL::to_double(a * a)), lb = std::sqrt(CGAL::to_double(b * b));
      if(!(la > 0 && lb > 0))
        return 0.0;
      return std::acos(std::clamp(CGAL::to_double(a * b) / (la * lb), -1.0, 1.0));
    };
    double sum = 0;
    for(std::size_t j = 0; j < n; ++j) {
      const auto& a = v.ring[j];
      const auto& b = v.ring[(j + 1) % n];
      const double t0 = angle(a - x, b - x), t1 = angle(x - a, b - a);
      const double t2 = 3 * third - t0 - t1;
      sum += (t0 - third) * (t0 - third) + (t1 - third) * (t1 - third) + (t2 - third) * (t2 - third);
    }
    return v.edge_length * sum;
  }
};

/*!
  \ingroup PkgDeformableSurfaceBalloon
  \cgalModels `CostFunction`

  The cost function of the intelligent balloon, `C_i(x) = a0 D(x) + a1 B(x) + a2 V(x) + a3 A(x)`
  (Duan and Qin): the weighted sum of the deformation potential, the boundary constraint, the
  curvature constraint and the angular constraint, each a `CostFunction` (the package's are
  `Deformation_potential`, `Boundary_constraint`, `Curvature_constraint` and `Angular_constraint`;
  any may be replaced). A term of weight 0 is not evaluated.
*/
template <class GeomTraits, class D, class B, class V = Curvature_constraint<GeomTraits>,
          class A = Angular_constraint<GeomTraits> >
class Balloon_cost_function
{
public:
  /// The weighted sum of the four terms.
  /// \throws std::invalid_argument if a weight is negative or not finite.
  Balloon_cost_function(D d, B b, V v, A a, const std::array<double, 4>& weights)
    : d_(std::move(d)), b_(std::move(b)), v_(std::move(v)), a_(std::move(a)), w_(weights)
  {
    static const char* names[4] = {"deformation_weight", "boundary_weight", "curvature_weight", "angular_weight"};
    for(int k = 0; k < 4; ++k)
      internal::check_non_negative(w_[std::size_t(k)], "Balloon_cost_function", names[k]);
  }
  /// `C_i(x)`.
  double operator()(const Balloon_vertex<GeomTraits>& v, const typename GeomTraits::Point_3& x) const
  {
    double c = 0;
    if(w_[0] != 0)
      c += w_[0] * d_(v, x);
    if(w_[1] != 0)
      c += w_[1] * b_(v, x);
    if(w_[2] != 0)
      c += w_[2] * v_(v, x);
    if(w_[3] != 0)
      c += w_[3] * a_(v, x);
    return c;
  }
  /// The weights `a0, a1, a2, a3`.
  const std::array<double, 4>& weights() const { return w_; }
  /// The deformation potential.
  const D& deformation_potential() const { return d_; }
  /// The boundary constraint.
  const B& boundary_constraint() const { return b_; }
  /// The curvature constraint.
  const V& curvature_constraint() const { return v_; }
  /// The angular constraint.
  const A& angular_constraint() const { return a_; }

private:
  D d_;
  B b_;
  V v_;
  A a_;
  std::array<double, 4> w_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The inflation of an image: `s(x) = clamp(-phi(x) / w, -1, 1)`, `phi` the first-order signed
  distance to the iso-surface `I = iso` (`Image_field_3::iso_surface_distance()`, negative inside
  the bright region `I > iso`), so that the balloon inflates inside the region, deflates outside it,
  and `s` turns from one to the other over `2 w` across the boundary. Keeps a reference to the image.
*/
template <class GeomTraits>
class Image_inflation
{
public:
  /// The inflation of `image` about `iso` over the width `w` (world units).
  /// \throws std::invalid_argument if `iso` is not finite or `w` is not positive.
  Image_inflation(const Image_field_3<GeomTraits>& image, double iso, double w) : image_(&image), iso_(iso), w_(w)
  {
    if(!std::isfinite(iso))
      internal::throw_invalid_argument("Image_inflation", "parameter 'iso' must be finite");
    internal::check_positive(w, "Image_inflation", "w");
  }
  /// `s(p)`.
  double operator()(const typename GeomTraits::Point_3& p) const
  {
    const double phi = double(image_->iso_surface_distance(p, iso_));
    if(std::isnan(phi))
      return 0;
    return std::clamp(-phi / w_, -1.0, 1.0);
  }

private:
  const Image_field_3<GeomTraits>* image_;
  double iso_, w_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The distance to the iso-surface of an image, `|phi(x)|` (`Image_field_3::iso_surface_distance()`):
  the boundary of the `Boundary_constraint` of an image. Keeps a reference to the image.
*/
template <class GeomTraits>
class Image_boundary_distance
{
public:
  /// The distance to the iso-surface `I = iso` of `image`. \throws std::invalid_argument if `iso` is not finite.
  Image_boundary_distance(const Image_field_3<GeomTraits>& image, double iso) : image_(&image), iso_(iso)
  {
    if(!std::isfinite(iso))
      internal::throw_invalid_argument("Image_boundary_distance", "parameter 'iso' must be finite");
  }
  /// `|phi(p)|`.
  double operator()(const typename GeomTraits::Point_3& p) const
  {
    return std::abs(double(image_->iso_surface_distance(p, iso_)));
  }

private:
  const Image_field_3<GeomTraits>* image_;
  double iso_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The inflation of range data (points on the boundary, no inside or outside): `s(x) = clamp((d(x) -
  w) / w, 0, 1)`, `d` the distance to the nearest data point, so that the balloon inflates at full
  speed farther than `2 w` from the data and stops within `w` of it (`w` about the sampling
  spacing); the `Boundary_constraint` then pulls it onto the sampled surface. Keeps a reference to
  the field.
*/
template <class GeomTraits, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Point_set_inflation
{
public:
  /// The inflation of the points of `field` over the width `w` (world units).
  /// \throws std::invalid_argument if `w` is not positive.
  Point_set_inflation(const Point_set_field_3<GeomTraits, ConcurrencyTag>& field, double w) : field_(&field), w_(w)
  {
    internal::check_positive(w, "Point_set_inflation", "w");
  }
  /// `s(p)`.
  double operator()(const typename GeomTraits::Point_3& p) const
  {
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, field_->point(field_->nearest_point(p)))));
    return std::clamp((d - w_) / w_, 0.0, 1.0);
  }

private:
  const Point_set_field_3<GeomTraits, ConcurrencyTag>* field_;
  double w_;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The distance to the surface sampled by range data: `sqrt(t(x)^2 + max(0, d(x) - w)^2)`, `t` the
  distance to the weighted tangent plane of the `k + 1` data points nearest to `x` (`k` the field's
  `number_of_neighbors()`, at least 8): the plane through their weighted centroid, normal to the
  direction of their least weighted variance, each point weighted by `(1 - r^2 / R^2)^2`, `r` its
  distance to `x` and `R` that of the farthest of them; and `d` the distance to the nearest one.
  The weight of a point vanishes as it leaves the neighbourhood, so that the distance is continuous
  in `x` (the gradient's central differences see no jump where the set of nearest points changes).
  It is the distance to the local surface within `w` of the data, and about the distance to the
  data farther away (where the tangent plane of the nearest points says nothing). Keeps a
  reference to the field.
*/
template <class GeomTraits, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Point_set_boundary_distance
{
public:
  /// The distance to the surface sampled by the points of `field`, `w` about their spacing.
  /// \throws std::invalid_argument if `w` is negative or not finite.
  Point_set_boundary_distance(const Point_set_field_3<GeomTraits, ConcurrencyTag>& field, double w)
    : field_(&field), w_(w)
  {
    internal::check_non_negative(w, "Point_set_boundary_distance", "w");
  }
  /// The distance at `p`.
  double operator()(const typename GeomTraits::Point_3& p) const
  {
    constexpr std::size_t most = 33;
    std::array<std::size_t, most> near;
    const std::size_t k = (std::min)(most, (std::max)(field_->number_of_neighbors(), std::size_t(8)) + 1);
    const std::size_t m = std::size_t(field_->nearest_neighbors(p, k, near.begin()) - near.begin());
    const Eigen::Vector3d x(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    auto at = [&](std::size_t j) {
      const auto& q = field_->point(near[j]);
      return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    };
    const double d = (at(0) - x).norm();
    const double e = (std::max)(0.0, d - w_);
    const double R2 = (at(m - 1) - x).squaredNorm();
    if(m < 4 || !(R2 > 0))
      return std::sqrt(d * d + e * e);
    double sum = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    std::array<double, most> weight;
    for(std::size_t j = 0; j < m; ++j) {
      const double u = 1 - (at(j) - x).squaredNorm() / R2;
      weight[j] = u * u;
      sum += weight[j];
      c += weight[j] * at(j);
    }
    if(!(sum > 0))
      return std::sqrt(d * d + e * e);
    c /= sum;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector3d y = at(j) - c;
      cov.noalias() += weight[j] * y * y.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(cov);
    const double t = std::abs((x - c).dot(solver.eigenvectors().col(0)));
    return std::sqrt(t * t + e * e);
  }

private:
  const Point_set_field_3<GeomTraits, ConcurrencyTag>* field_;
  double w_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class NamedParameters>
std::array<double, 4> balloon_weights(const NamedParameters& np, const char* where)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::array<double, 4> w{{double(choose_parameter(get_parameter(np, internal_np::deformation_weight), 1.0)),
                                 double(choose_parameter(get_parameter(np, internal_np::boundary_weight), 1.0)),
                                 double(choose_parameter(get_parameter(np, internal_np::curvature_weight), 0.5)),
                                 double(choose_parameter(get_parameter(np, internal_np::angular_weight), 0.1))}};
  static const char* names[4] = {"deformation_weight", "boundary_weight", "curvature_weight", "angular_weight"};
  for(int k = 0; k < 4; ++k)
    check_non_negative(w[std::size_t(k)], where, names[k]);
  return w;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The balloon's cost function for the region `I > iso` of an image: `Deformation_potential` of
  `Image_inflation`, `Boundary_constraint` of `Image_boundary_distance`, `Curvature_constraint`,
  `Angular_constraint`. Keeps a reference to `image`.

  \cgalNamedParamsBegin
    \cgalParamNBegin{deformation_weight}
      \cgalParamDescription{`a0`, the weight of the deformation potential}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{boundary_weight}
      \cgalParamDescription{`a1`, the weight of the boundary constraint}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{curvature_weight}
      \cgalParamDescription{`a2`, the weight of the curvature constraint}
      \cgalParamType{`double`}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{angular_weight}
      \cgalParamDescription{`a3`, the weight of the angular constraint}
      \cgalParamType{`double`}
      \cgalParamDefault{0.1}
    \cgalParamNEnd
    \cgalParamNBegin{transition_width}
      \cgalParamDescription{`w` of `Image_inflation`, world units}
      \cgalParamType{`double`}
      \cgalParamDefault{the smallest voxel side}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `iso` is not finite, a weight is negative or the width not positive.
*/
template <class GeomTraits, class NamedParameters = parameters::Default_named_parameters>
Balloon_cost_function<GeomTraits, Deformation_potential<GeomTraits, Image_inflation<GeomTraits> >,
                      Boundary_constraint<GeomTraits, Image_boundary_distance<GeomTraits> > >
make_image_balloon_cost(const Image_field_3<GeomTraits>& image, double iso, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const char* where = "make_image_balloon_cost";
  if(!std::isfinite(iso))
    internal::throw_invalid_argument(where, "parameter 'iso' must be finite");
  const auto& s = image.spacing();
  const double w = double(choose_parameter(get_parameter(np, internal_np::transition_width), (std::min)({s[0], s[1], s[2]})));
  internal::check_positive(w, where, "transition_width");
  using D = Deformation_potential<GeomTraits, Image_inflation<GeomTraits> >;
  using B = Boundary_constraint<GeomTraits, Image_boundary_distance<GeomTraits> >;
  return Balloon_cost_function<GeomTraits, D, B>(D(Image_inflation<GeomTraits>(image, iso, w)),
                                                 B(Image_boundary_distance<GeomTraits>(image, iso)),
                                                 Curvature_constraint<GeomTraits>(), Angular_constraint<GeomTraits>(),
                                                 internal::balloon_weights(np, where));
}

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The balloon's cost function for range data: `Deformation_potential` of `Point_set_inflation`,
  `Boundary_constraint` of `Point_set_boundary_distance`, `Curvature_constraint`,
  `Angular_constraint`. Keeps a reference to `field`. Named parameters as
  `make_image_balloon_cost()`, the `transition_width` `w` defaulting to 1.5 times the average
  spacing of the points (`Point_set_field_3::average_spacing()`).

  \throws std::invalid_argument if the field has fewer than 2 points, a weight is negative or the
  width not positive.
*/
template <class GeomTraits, class ConcurrencyTag, class NamedParameters = parameters::Default_named_parameters>
Balloon_cost_function<GeomTraits, Deformation_potential<GeomTraits, Point_set_inflation<GeomTraits, ConcurrencyTag> >,
                      Boundary_constraint<GeomTraits, Point_set_boundary_distance<GeomTraits, ConcurrencyTag> > >
make_point_set_balloon_cost(const Point_set_field_3<GeomTraits, ConcurrencyTag>& field,
                            const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const char* where = "make_point_set_balloon_cost";
  if(field.size() < 2)
    internal::throw_invalid_argument(where, "the point set needs at least 2 points");
  const double w = double(choose_parameter(get_parameter(np, internal_np::transition_width),
                                           1.5 * CGAL::to_double(field.average_spacing())));
  internal::check_positive(w, where, "transition_width");
  using D = Deformation_potential<GeomTraits, Point_set_inflation<GeomTraits, ConcurrencyTag> >;
  using B = Boundary_constraint<GeomTraits, Point_set_boundary_distance<GeomTraits, ConcurrencyTag> >;
  return Balloon_cost_function<GeomTraits, D, B>(D(Point_set_inflation<GeomTraits, ConcurrencyTag>(field, w)),
                                                 B(Point_set_boundary_distance<GeomTraits, ConcurrencyTag>(field, w)),
                                                 Curvature_constraint<GeomTraits>(), Angular_constraint<GeomTraits>(),
                                                 internal::balloon_weights(np, where));
}

/*!
  \ingroup PkgDeformableSurfaceBalloon
  What an intelligent-balloon run did.
*/
struct Intelligent_balloon_status
{
  std::size_t steps = 0;                ///< steps done (over all levels)
  std::size_t stressed_edges = 0;       ///< over-stretched edges split (step 2)
  std::size_t subdivided_faces = 0;     ///< faces that grew large and were subdivided (step 4)
  std::size_t merges = 0;               ///< re-extractions that merged two sheets (of one balloon or of two)
  std::size_t splits = 0;               ///< re-extractions that split the surface
  std::size_t re_extractions = 0;       ///< topology changes
  std::size_t local_re_extractions = 0; ///< those done in boxes around the collisions
  std::size_t removed_specks = 0;       ///< times that components below the resolution were removed
  std::size_t subdivision_levels = 0;   ///< levels of global subdivision done (step 7)
  double front_change = 0;              ///< the RMS of the normal components of the vertices' moves in the last step, in target edge lengths
  double mean_cost = 0;                 ///< the mean cost of the vertices at the start of the last step
  double seconds = 0;                   ///< wall-clock seconds of `run()`
  bool converged = false;               ///< the balloon became stationary at the last level
  bool vanished = false;                ///< the balloon vanished
  bool cancelled = false;               ///< the visitor stopped the run
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  The intelligent balloon (Duan and Qin, "Intelligent balloon: a subdivision-based deformable model
  for surface reconstruction of arbitrary unknown topology"): a closed triangle mesh whose vertices
  descend a per-vertex cost function `C_i` (a `CostFunction`, by default `Balloon_cost_function`:
  `a0 D + a1 B + a2 V + a3 A`), so that it inflates like a balloon until it meets the boundary of the
  data, and merges where its sheets meet, so that it ends with the data's topology.

  The seven steps of the model:
  1. model initialization: `tm` holds one closed seed or several (`add_seed_sphere()`,
     `automatic_seed_spheres()` for an image or a point set), inside the object;
  2. stressed-edge resolution (each step): the edges longer than 4/3 of the `target_edge_length`
     `h` are split (`relax_mesh_region()` with only its splits);
  3. model growing (each step): every vertex moves opposite to the gradient of its cost,
     `x_i <- x_i - s h grad C_i(x_i)`, `s` the `descent_step`, the gradient estimated by central
     differences over a twentieth of `h` along the three axes (the cost reads the
     `Balloon_vertex` state at the start of the step); a move is at most a quarter of `h`, and is
     halved until it lowers the cost (at most four times), so that a vertex
     does not overshoot a steep minimum (an image's edge) and oscillate about it; vertices stay in
     the `domain`;
  4. local subdivision (each step): a face whose area grew above twice that of the equilateral
     triangle of side `h` is split 1-to-4 (`refine_faces()`, butterfly rule, closed red-green);
  5. mesh optimization: the parts of the surface that moved by a fifth of `h` since they were last
     relaxed are relaxed (`relax_mesh_region()`: splits, collapses, valence flips, tangential
     smoothing), keeping edges near `h`;
  6. collision detection and topology changes (right after the move of step 3): two vertices
     closer than the `collision_distance` on two sheets that approach each other make the sheets
     merge (or the surface split where the thin region between them is inside), by a local change
     of the surface's signed distance and a re-extraction in boxes around the collisions, as
     `Intelligent_flow_3` does; two balloons of different seeds that meet merge the same way. So the
     final surface has the data's genus. Components below the resolution are removed;
  7. global subdivision, at the end of `run()` (`number_of_subdivision_levels` times, or by
     `subdivide()`): one level of `piecewise_smooth_loop_subdivision()`, then the target edge
     length halves and the balloon descends its cost again until it is stationary, so that each
     level fits the data closer.

  The run stops when the balloon is stationary: the RMS of the normal components of the vertices'
  moves stays under `convergence_tolerance` target edge lengths per step for 10 steps (the
  tangential components, by which the curvature and angular constraints even out the vertices
  over the surface, do not change its shape, and die out slowly on a large mesh).

  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` property map
          (tested with `CGAL::Surface_mesh`).
  \tparam CostFunction a model of `CostFunction` called with `Balloon_vertex<GeomTraits>`.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag`: the costs of the vertices are evaluated in parallel;
          the result does not depend on it.
*/
template <class TriangleMesh, class CostFunction, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Intelligent_balloon_3
{
public:
  /// \name Types
  /// @{
  using Triangle_mesh = TriangleMesh;   ///< the mesh type
  using Cost_function = CostFunction;   ///< the cost type
  /// The mesh's internal vertex point map.
  using Vertex_point_map = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  /// The mesh's point type.
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type;
  /// The kernel of the mesh's points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  /// The kernel's vector type.
  using Vector_3 = typename Geom_traits::Vector_3;
  /// The mesh's vertex type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The mesh's face type.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// @}

  /// \name Creation
  /// @{

  /*!
    Prepares the balloon `tm` (kept by reference and changed by `step()`) under `cost`.

    \cgalNamedParamsBegin
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the edge length `h` that the relaxation keeps at level 0, and the grid
          spacing of a re-extraction}
        \cgalParamType{`double`}
        \cgalParamDefault{the mean edge length of `tm`}
      \cgalParamNEnd
      \cgalParamNBegin{descent_step}
        \cgalParamDescription{the step `s` of the gradient descent, in target edge lengths per unit gradient}
        \cgalParamType{`double`}
        \cgalParamDefault{0.25}
      \cgalParamNEnd
      \cgalParamNBegin{collision_distance}
        \cgalParamDescription{how close two sheets come before they merge}
        \cgalParamType{`double`}
        \cgalParamDefault{1.5 `target_edge_length`}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the RMS normal displacement per step, in target edge lengths, under which the balloon is stationary}
        \cgalParamType{`double`}
        \cgalParamDefault{`5e-3`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of `run()` at each level}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{5000}
      \cgalParamNEnd
      \cgalParamNBegin{topology_changes}
        \cgalParamDescription{whether colliding sheets merge (else they stop where they meet)}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{domain}
        \cgalParamDescription{a box the vertices cannot leave (for an image: its bounding box)}
        \cgalParamType{`CGAL::Bbox_3`}
        \cgalParamDefault{unbounded}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_relaxation_steps}
        \cgalParamDescription{rounds of tangential smoothing of each relaxation}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_subdivision_levels}
        \cgalParamDescription{the levels of global subdivision at the end of `run()` (at most 4)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{0}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument when `tm` is empty, not a closed triangle mesh, has a non-finite
    coordinate, encloses a negative volume (inward oriented) or leaves the `domain`, or a parameter
    is out of range (`tm` is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Intelligent_balloon_3(TriangleMesh& tm, CostFunction cost, const NamedParameters& np = parameters::default_values())
    : tm_(tm), surface_(tm, where_), vpm_(surface_.vpm_), verts_(surface_.verts_), drift_(surface_.drift_),
      cost_(std::move(cost))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double mean = surface_.checked_mean_edge_length();
    h_ = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), mean));
    internal::check_positive(h_, where_, "target_edge_length");
    delta_ = double(choose_parameter(get_parameter(np, internal_np::collision_distance), 1.5 * h_));
    internal::check_positive(delta_, where_, "collision_distance");
    surface_.set_lengths(h_, delta_);
    step_ = double(choose_parameter(get_parameter(np, internal_np::descent_step), 0.25));
    internal::check_positive(step_, where_, "descent_step");
    tolerance_ = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 5e-3));
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");
    max_iterations_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5000u));
    if(max_iterations_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'number_of_iterations' must be positive");
    topology_ = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
    smoothing_ = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
    levels_ = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_subdivision_levels), 0u));
    if(levels_ > max_levels)
      internal::throw_invalid_argument(where_, "parameter 'number_of_subdivision_levels' must be at most 4");
    const double inf = std::numeric_limits<double>::infinity();
    surface_.set_domain(choose_parameter(get_parameter(np, internal_np::domain), CGAL::Bbox_3(-inf, -inf, -inf, inf, inf, inf)));
  }
  /// @}

  /// \name Evolution
  /// @{

  /*!
    One step of the balloon (steps 2 to 6 of the class description); `false` when it is stationary
    or vanished.
    \throws std::runtime_error when the cost is not finite at a vertex (the mesh is left as it was
    before the step, but for the splits of stressed edges).
  */
  bool step()
  {
    if(vanished_ || faces(tm_).empty()) {
      vanished_ = true;
      return false;
    }
    resolve_stressed_edges();
    // 3. model growing
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    const std::size_t n = verts_.size();
    const std::vector<Vector_3> normals = surface_.vertex_normals(verts_);
    std::vector<Vector_3> moves(n, CGAL::NULL_VECTOR);
    std::vector<double> costs(n, 0.0);
    std::vector<char> bad(n, 0);
    const double e = 0.05 * h_, cap = 0.25 * h_;
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      Balloon_vertex<Geom_traits> v;
      v.position = get(vpm_, verts_[i]);
      v.normal = normals[i];
      v.target_edge_length = h_;
      double sum = 0;
      for(vertex_descriptor u : CGAL::vertices_around_target(halfedge(verts_[i], tm_), tm_)) {
        v.ring.push_back(get(vpm_, u));
        sum += internal::vector_length(v.ring.back() - v.position);
      }
      v.edge_length = v.ring.empty() || !(sum > 0) ? h_ : sum / double(v.ring.size());
      costs[i] = double(cost_(v, v.position));
      double g[3];
      for(int a = 0; a < 3; ++a) {
        const Vector_3 d(a == 0 ? e : 0, a == 1 ? e : 0, a == 2 ? e : 0);
        g[a] = (double(cost_(v, v.position + d)) - double(cost_(v, v.position - d))) / (2 * e);
      }
      if(!(std::isfinite(costs[i]) && std::isfinite(g[0]) && std::isfinite(g[1]) && std::isfinite(g[2]))) {
        bad[i] = 1;
        return;
      }
      Vector_3 m(-step_ * h_ * g[0], -step_ * h_ * g[1], -step_ * h_ * g[2]);
      const double l = internal::vector_length(m);
      if(l > cap)
        m = m * (cap / l);
      // backtracking: the move is halved until it lowers the cost (a step across a steep minimum,
      // such as an image's edge, would overshoot it and make the vertex oscillate about it)
      // (at most four times: a vertex whose cost the noise of the data makes rise in every
      // direction keeps a sixteenth of its move, as its neighbours do, instead of freezing while
      // they move on, which crumpled the balloon on range data and let it through the points)
      for(int halvings = 0; halvings < 4 && !(double(cost_(v, v.position + m)) < costs[i]); ++halvings)
        m = m / 2;
      moves[i] = m;
    }, 64);
    for(std::size_t i = 0; i < n; ++i)
      if(bad[i]) {
        std::ostringstream os;
        os.precision(17);
        os << where_ << ": the cost or its gradient is not finite at the vertex (" << get(vpm_, verts_[i]) << ")";
        throw std::runtime_error(os.str());
      }
    if(drift_.size() != n)
      drift_.assign(n, 0.0);
    double normal2 = 0, max_drift = 0, total = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const Point_3 p = get(vpm_, verts_[i]);
      const Point_3 q = surface_.clamped(p + moves[i]);
      moves[i] = q - p;
      put(vpm_, verts_[i], q);
      const double d = internal::vector_length(moves[i]);
      const double a = CGAL::to_double(moves[i] * normals[i]);
      normal2 += a * a;
      drift_[i] += d;
      max_drift = (std::max)(max_drift, drift_[i]);
      total += costs[i];
    }
    mean_cost_ = n > 0 ? total / double(n) : 0;
    front_change_ = n > 0 ? std::sqrt(normal2 / double(n)) / h_ : 0;
    calm_ = front_change_ <= tolerance_ ? calm_ + 1 : 0;
    ++steps_;
    // 6. collisions and topology changes, on the vertices that just moved
    bool changed = false;
    if(topology_) {
      surface_.detect_collisions(normals, moves);
      if(!surface_.collisions_.empty()) {
        surface_.re_extract();
        calm_ = 0;
        changed = true;
      }
    }
    // 4. local subdivision
    subdivide_large_faces();
    // 5. mesh optimization
    if(!changed && max_drift >= 0.2 * h_)
      surface_.relax(smoothing_, 0.02 * h_);
    surface_.remove_specks();
    if(faces(tm_).empty())
      vanished_ = true;
    converged_ = !vanished_ && calm_ >= stationary_steps;
    return !(converged_ || vanished_);
  }

  /*!
    Runs `step()` until the balloon is stationary or vanishes, `number_of_iterations` steps are
    done, or the visitor (a model of `Visitor`) returns `false`; then `subdivide()`
    `number_of_subdivision_levels` times, unless the visitor stopped the run. The visitor is
    called after every step (`energy` is the mean cost, `phase` `"growing"` or `"level 1"`, ...), its
    `on_topology_change()` hook after every merge or split, and its `on_finish()` hook on the final
    mesh.
  */
  template <class Visitor = Default_visitor>
  Intelligent_balloon_status run(Visitor&& visitor = Visitor())
  {
    const auto start = std::chrono::steady_clock::now();
    bool cancelled = !descend(visitor);
    for(unsigned l = 0; !cancelled && !vanished_ && l < levels_; ++l)
      cancelled = !subdivide(visitor);
    internal::visit_finish(visitor, report(converged_ ? "converged" : (vanished_ ? "vanished" : "stopped")));
    Intelligent_balloon_status s = status();
    s.cancelled = cancelled;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  }

  /*!
    Step 7, one level of global subdivision: `piecewise_smooth_loop_subdivision()` of the mesh, the
    target edge length and the collision distance halved, and `step()` until the balloon is
    stationary again (at most `number_of_iterations` steps, each reported to the visitor), so that
    the finer mesh fits the data closer. Returns `false` if the visitor stopped it.
    \throws std::invalid_argument if 4 levels are done already.
  */
  template <class Visitor = Default_visitor>
  bool subdivide(Visitor&& visitor = Visitor())
  {
    if(level_ >= max_levels)
      internal::throw_invalid_argument(where_, "subdivide: at most 4 levels");
    if(vanished_ || faces(tm_).empty())
      return true;
    piecewise_smooth_loop_subdivision(tm_);
    ++level_;
    h_ /= 2;
    delta_ /= 2;
    surface_.set_lengths(h_, delta_);
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.assign(verts_.size(), 0.0);
    calm_ = 0;
    converged_ = false;
    return descend(visitor);
  }

  /// The state reached so far.
  Intelligent_balloon_status status() const
  {
    Intelligent_balloon_status s;
    s.steps = steps_;
    s.stressed_edges = stressed_edges_;
    s.subdivided_faces = subdivided_faces_;
    s.merges = surface_.merges_;
    s.splits = surface_.splits_;
    s.re_extractions = surface_.re_extractions_;
    s.local_re_extractions = surface_.local_re_extractions_;
    s.removed_specks = surface_.removed_specks_;
    s.subdivision_levels = level_;
    s.front_change = front_change_;
    s.mean_cost = mean_cost_;
    s.converged = converged_;
    s.vanished = vanished_;
    return s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The balloon's mesh.
  const TriangleMesh& mesh() const { return tm_; }
  /// The cost function.
  const CostFunction& cost_function() const { return cost_; }
  /// The target edge length at the current level.
  double target_edge_length() const { return h_; }
  /// The levels of global subdivision done.
  unsigned level() const { return level_; }
  /// @}

private:
  static constexpr std::size_t stationary_steps = 10;
  static constexpr unsigned max_levels = 4;
  static constexpr const char* where_ = "Intelligent_balloon_3";
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;

  template <class Visitor>
  bool descend(Visitor& visitor)
  {
    const std::size_t first = steps_;
    while(steps_ - first < max_iterations_) {
      const std::size_t changes = surface_.re_extractions_;
      const bool go_on = step();
      const Step_report r = report(level_ == 0 ? "growing" : level_names[level_ - 1]);
      if(surface_.re_extractions_ != changes)
        internal::visit_topology_change(visitor, r);
      if(!internal::visit_step(visitor, r))
        return false;
      if(!go_on)
        break;
    }
    return true;
  }

  Step_report report(const char* phase) const
  {
    Step_report r;
    r.iteration = steps_;
    r.active = static_cast<std::size_t>(num_vertices(tm_));
    r.energy = mean_cost_;
    r.phase = phase;
    return r;
  }

  // Runs `change` (which adds vertices to the mesh) keeping the drift of the old vertices; the new
  // ones get a drift of a target edge, so that the next relaxation reaches them.
  template <class Change>
  void keeping_drift(Change&& change)
  {
    auto drift = get(CGAL::dynamic_vertex_property_t<double>(), tm_);
    for(auto v : vertices(tm_))
      put(drift, v, h_);
    if(drift_.size() == verts_.size())
      for(std::size_t i = 0; i < verts_.size(); ++i)
        put(drift, verts_[i], drift_[i]);
    change();
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.resize(verts_.size());
    for(std::size_t i = 0; i < verts_.size(); ++i)
      drift_[i] = get(drift, verts_[i]);
  }

  // the faces for which `test(f)` holds (tested in parallel)
  template <class Test>
  std::vector<face_descriptor> faces_where(const Test& test) const
  {
    const std::vector<face_descriptor> all(faces(tm_).begin(), faces(tm_).end());
    std::vector<char> in(all.size(), 0);
    internal::parallel_for<ConcurrencyTag>(all.size(), [&](std::size_t i) { in[i] = test(all[i]) ? 1 : 0; }, 1024);
    std::vector<face_descriptor> out;
    for(std::size_t i = 0; i < all.size(); ++i)
      if(in[i])
        out.push_back(all[i]);
    return out;
  }

  // 2. the edges longer than 4/3 h are split (with the faces on both sides)
  void resolve_stressed_edges()
  {
    const double longest = 4.0 / 3.0 * h_;
    const std::vector<face_descriptor> region = faces_where([&](face_descriptor f) {
      for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, tm_), tm_))
        if(surface_.edge_length(g) > longest)
          return true;
      return false;
    });
    if(region.empty())
      return;
    keeping_drift([&] {
      const Relaxation_report r = relax_mesh_region(tm_, region,
                                                    parameters::maximum_edge_length(longest,
                                                    CGAL::parameters::do_flip(false)));
      stressed_edges_ += r.splits;
    });
  }

  // 4. the faces whose area grew above twice that of the equilateral triangle of side h
  void subdivide_large_faces()
  {
    const double largest = 2 * std::sqrt(3.0) / 4 * h_ * h_;
    const std::vector<face_descriptor> large = faces_where([&](face_descriptor f) {
      return CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, tm_)) > largest;
    });
    if(large.empty())
      return;
    keeping_drift([&] { refine_faces(tm_, large); });
    subdivided_faces_ += large.size();
  }

  static constexpr const char* level_names[max_levels] = {"level 1", "level 2", "level 3", "level 4"};

  TriangleMesh& tm_;
  internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag> surface_;
  Vertex_point_map& vpm_;
  std::vector<vertex_descriptor>& verts_;
  std::vector<double>& drift_;
  CostFunction cost_;
  double h_ = 1, delta_ = 1.5, step_ = 0.25, tolerance_ = 5e-3;
  std::size_t max_iterations_ = 5000;
  bool topology_ = true;
  unsigned smoothing_ = 1, levels_ = 0, level_ = 0;
  double front_change_ = 0, mean_cost_ = 0;
  std::size_t steps_ = 0, calm_ = 0, stressed_edges_ = 0, subdivided_faces_ = 0;
  bool converged_ = false, vanished_ = false;
};

/*!
  \ingroup PkgDeformableSurfaceBalloon

  Inflates the balloon `tm` (closed seeds inside the object) under `cost` until it is stationary,
  then refines it by `number_of_subdivision_levels` levels of global subdivision (see
  `Intelligent_balloon_3`, whose named parameters it takes, plus `visitor`).
*/
template <class TriangleMesh, class CostFunction, class NamedParameters = parameters::Default_named_parameters,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
Intelligent_balloon_status inflate_balloon(TriangleMesh& tm, const CostFunction& cost,
                                           const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Intelligent_balloon_3<TriangleMesh, CostFunction, ConcurrencyTag> balloon(tm, cost, np);
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  return balloon.run(visitor);
}

/*!
  \ingroup PkgDeformableSurfaceBalloon

  Seeds placed automatically in range data (the balloon's model initialization for points): the
  bounding box of the points, enlarged by two cells, is cut into cells of `cell` (default: twice
  the average spacing of the points, `Point_set_field_3::average_spacing()`, and at least the box's
  longest side over 160); the cells that hold a point are walls, the empty cells that a walk through
  empty cells from the box's border reaches are outside, and the other empty cells are inside. One
  ball goes in each connected inside region of `minimum_cells` cells or more, at its cell farthest
  from the walls (in steps), of radius half that depth (at least half a cell). When the walls have
  holes that let the outside in everywhere, the walls are thickened by a cell and the search is done
  again (up to three times). Deterministic; may return no seed.

  \throws std::invalid_argument if the field is empty or `cell` is negative.
*/
template <class GeomTraits, class ConcurrencyTag>
std::vector<typename GeomTraits::Sphere_3> automatic_seed_spheres(const Point_set_field_3<GeomTraits, ConcurrencyTag>& field,
                                                                  double cell = 0, std::size_t minimum_cells = 8)
{
  const char* where = "automatic_seed_spheres";
  if(field.size() == 0)
    internal::throw_invalid_argument(where, "the point set is empty");
  internal::check_non_negative(cell, where, "cell");
  CGAL::Bbox_3 box;
  for(std::size_t i = 0; i < field.size(); ++i)
    box += field.point(i).bbox();
  const double side = (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  const double c = cell > 0 ? cell : (side > 0 ? (std::max)(2 * CGAL::to_double(field.average_spacing()), side / 160) : 1);
  const double lo[3] = {box.xmin() - 2 * c, box.ymin() - 2 * c, box.zmin() - 2 * c};
  std::array<std::size_t, 3> d;
  d[0] = std::size_t(std::ceil((box.xmax() - box.xmin()) / c)) + 5;
  d[1] = std::size_t(std::ceil((box.ymax() - box.ymin()) / c)) + 5;
  d[2] = std::size_t(std::ceil((box.zmax() - box.zmin()) / c)) + 5;
  const std::size_t n = d[0] * d[1] * d[2];
  if(n > std::size_t(1) << 27)
    internal::throw_invalid_argument(where, "parameter 'cell' is too small for the points' extent");
  std::vector<char> wall(n, 0);
  for(std::size_t i = 0; i < field.size(); ++i) {
    const auto& p = field.point(i);
    const std::size_t x = std::size_t((CGAL::to_double(p.x()) - lo[0]) / c), y = std::size_t((CGAL::to_double(p.y()) - lo[1]) / c),
                      z = std::size_t((CGAL::to_double(p.z()) - lo[2]) / c);
    wall[x + d[0] * (y + d[1] * z)] = 1;
  }
  const auto neighbors = [&](std::size_t l, auto&& f) { internal::for_each_grid_neighbor(d, l, f); };
  std::vector<typename GeomTraits::Sphere_3> seeds;
  for(int thickening = 0; thickening <= 3 && seeds.empty(); ++thickening) {
    if(thickening > 0) {
      const std::vector<char> old = wall;
      for(std::size_t l = 0; l < n; ++l)
        if(old[l])
          neighbors(l, [&](std::size_t m) { wall[m] = 1; });
    }
    // 0 inside, 1 wall, 2 outside
    std::vector<char> state(n);
    std::vector<std::size_t> stack;
    for(std::size_t l = 0; l < n; ++l) {
      state[l] = wall[l] ? 1 : 0;
      const std::size_t x = l % d[0], y = (l / d[0]) % d[1], z = l / (d[0] * d[1]);
      if(!wall[l] && (x == 0 || y == 0 || z == 0 || x + 1 == d[0] || y + 1 == d[1] || z + 1 == d[2])) {
        state[l] = 2;
        stack.push_back(l);
      }
    }
    while(!stack.empty()) {
      const std::size_t l = stack.back();
      stack.pop_back();
      neighbors(l, [&](std::size_t m) {
        if(state[m] == 0) {
          state[m] = 2;
          stack.push_back(m);
        }
      });
    }
    std::vector<char> inside(n);
    for(std::size_t l = 0; l < n; ++l)
      inside[l] = state[l] == 0;
    for(const auto& cell : internal::deepest_cells_of_components(d, inside, minimum_cells)) {
      const double r = (std::max)(0.5, 0.5 * double(cell.second)) * c;
      const std::size_t l = cell.first, x = l % d[0], y = (l / d[0]) % d[1], z = l / (d[0] * d[1]);
      seeds.emplace_back(typename GeomTraits::Point_3(lo[0] + (double(x) + 0.5) * c, lo[1] + (double(y) + 0.5) * c,
                                                      lo[2] + (double(z) + 0.5) * c),
                         r * r);
    }
  }
  return seeds;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
