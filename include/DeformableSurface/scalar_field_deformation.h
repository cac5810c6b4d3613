// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SCALAR_FIELD_DEFORMATION_H
#define CGAL_DEFORMABLE_SURFACE_SCALAR_FIELD_DEFORMATION_H

/// \file scalar_field_deformation.h
/// Scalar-field free-form deformation and interactive shape design with the intelligent flow: a
/// scalar field given by the user (Gaussian blobs, values painted on a surface, any implicit
/// function) is the normal speed of a closed mesh for a given time, which raises bumps, digs dents
/// and grows handles while the flow keeps the mesh well shaped.

#include <DeformableSurface/differential_operators.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/deforming_surface.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/spatial_hash.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  A sum of Gaussian blobs, `f(p) = sum_i a_i exp(-|p - c_i|^2 / (2 s_i^2))`, with centres `c_i`,
  amplitudes `a_i` (positive: a bump, negative: a dent, as the speed of `deform_by_scalar_field()`)
  and widths `s_i` (standard deviations, in world units). Its gradient is analytic:
  `grad f(p) = -sum_i a_i (p - c_i) / s_i^2 exp(-|p - c_i|^2 / (2 s_i^2))`. `add_tube()` puts blobs
  along a polyline so that the field is about constant along it: a tube that grows a handle.

  The sums leave out the blobs farther than 8 of their widths from `p` (each of them would add less
  than `exp(-32) = 1.3e-14` times its amplitude); an empty set of blobs is the zero field. With 16
  blobs or more (a tube), the blobs near `p` are found in a uniform grid of cells of 8 of the
  largest widths, built when blobs are added, so that an evaluation costs the blobs near `p` only.
  Evaluation is thread-safe.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Gaussian_blobs_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                ///< the geometric traits (kernel)
  using FT = typename GeomTraits::FT;            ///< the number type
  using Point_3 = typename GeomTraits::Point_3;  ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// One blob: `a exp(-|p - c|^2 / (2 s^2))`.
  struct Blob
  {
    Point_3 centre;        ///< `c`
    double amplitude = 0;  ///< `a`
    double width = 1;      ///< `s`, the standard deviation
  };
  /// @}

  /// \name Creation
  /// @{

  /// The zero field (no blob).
  Gaussian_blobs_3() = default;

  /// Adds the blob of centre `centre`, amplitude `amplitude` and width `width`.
  /// \param centre the centre `c`.
  /// \param amplitude the amplitude `a` (positive: a bump, negative: a dent).
  /// \param width the width `s` (the standard deviation).
  /// \throws std::invalid_argument if `centre` or `amplitude` is not finite or `width` is not positive.
  void add_blob(const Point_3& centre, double amplitude, double width)
  {
    check_blob(centre, amplitude, width, "add_blob");
    blobs_.push_back(Blob{centre, amplitude, width});
    rebuild_index();
  }

  /*!
    Adds a tube of blobs along the polyline `polyline` (its points in order): blobs of width `width`
    at equal arc-length steps `d` (the largest step at most `width / 2` that divides the polyline's
    length), of amplitude `amplitude d / (sqrt(2 pi) width)` (half that at the two ends: the
    trapezoidal rule), so that on a straight polyline the field is `amplitude` on the polyline
    away from its ends and `amplitude / 2` at its ends, and falls off as a Gaussian of width `width`
    with the distance from it. At that spacing the trapezoidal rule of the integral of a Gaussian
    errs by at most `2 exp(-2 pi^2 width^2 / d^2) <= 3e-34` relative, far below the rounding of
    the sum: along a straight polyline the field is `amplitude` to rounding, farther than about 7
    widths from the ends. Along a curved polyline the field on it is a little higher where it bends
    (by about 0.5% for a radius of curvature of five widths). Returns the number of blobs added.

    \tparam PointRange a range of `Point_3`.
    \param polyline the points of the polyline, in order.
    \param amplitude the value of the field along the polyline.
    \param width the width `s` of the blobs: the radius of the tube.
    \throws std::invalid_argument if the polyline has fewer than two points, a point is not
    finite, its length is zero or more than `1e7` widths (which would make more than `2e7`
    blobs), `amplitude` is not finite or `width` is not positive (no blob is added).
  */
  template <class PointRange>
  std::size_t add_tube(const PointRange& polyline, double amplitude, double width)
  {
    const std::vector<Point_3> points(std::begin(polyline), std::end(polyline));
    if(points.size() < 2)
      internal::throw_invalid_argument(where_, "add_tube: the polyline needs at least two points");
    std::vector<double> arc(1, 0.0);
    for(std::size_t i = 0; i < points.size(); ++i) {
      if(!internal::is_finite_point_3(points[i]))
        internal::throw_invalid_argument(where_, "add_tube: the polyline has a non-finite point");
      if(i > 0)
        arc.push_back(arc.back() + std::sqrt(CGAL::to_double(CGAL::squared_distance(points[i - 1], points[i]))));
    }
    check_blob(points.front(), amplitude, width, "add_tube");
    const double length = arc.back();
    if(!(length > 0))
      internal::throw_invalid_argument(where_, "add_tube: the polyline has zero length");
    if(!(length / width <= max_widths_per_tube)) { // also an infinite length or quotient
      std::ostringstream os;
      os << "add_tube: the polyline is " << length / width << " widths long, more than 1e7 (parameter 'width' is too small for it)";
      internal::throw_invalid_argument(where_, os.str());
    }
    const std::size_t steps = static_cast<std::size_t>(std::ceil(length / (0.5 * width)));
    const double d = length / double(steps);
    const double a = amplitude * d / (std::sqrt(2 * CGAL_PI) * width);
    std::size_t segment = 0;
    for(std::size_t k = 0; k <= steps; ++k) {
      const double s = (std::min)(length, double(k) * d);
      while(segment + 2 < arc.size() && arc[segment + 1] < s)
        ++segment;
      const double l = arc[segment + 1] - arc[segment];
      const double u = l > 0 ? std::clamp((s - arc[segment]) / l, 0.0, 1.0) : 0.0;
      const Point_3 c = points[segment] + u * (points[segment + 1] - points[segment]);
      blobs_.push_back(Blob{c, k == 0 || k == steps ? a / 2 : a, width});
    }
    rebuild_index();
    return steps + 1;
  }

  /// Removes every blob.
  void clear()
  {
    blobs_.clear();
    rebuild_index();
  }
  /// @}

  /// \name Evaluation
  /// @{

  /// `f(p)`.
  FT value(const Point_3& p) const
  {
    double f = 0;
    for_each_near(p, [&](const Blob& b, double d2) { f += b.amplitude * std::exp(-d2 / (2 * b.width * b.width)); });
    return FT(f);
  }

  /// The analytic gradient of `f` at `p`.
  Vector_3 gradient(const Point_3& p) const
  {
    double g[3] = {0, 0, 0};
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for_each_near(p, [&](const Blob& b, double d2) {
      const double c[3] = {CGAL::to_double(b.centre.x()), CGAL::to_double(b.centre.y()), CGAL::to_double(b.centre.z())};
      const double s2 = b.width * b.width;
      const double w = -b.amplitude * std::exp(-d2 / (2 * s2)) / s2;
      for(int k = 0; k < 3; ++k)
        g[k] += w * (x[k] - c[k]);
    });
    return Vector_3(g[0], g[1], g[2]);
  }

  /// An upper bound of `|f|`: `sum_i |a_i|`.
  double upper_bound() const
  {
    double s = 0;
    for(const Blob& b : blobs_)
      s += std::abs(b.amplitude);
    return s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The blobs, in the order they were added.
  const std::vector<Blob>& blobs() const { return blobs_; }
  /// The number of blobs.
  std::size_t number_of_blobs() const { return blobs_.size(); }
  /// @}

private:
  static constexpr const char* where_ = "Gaussian_blobs_3";
  static constexpr double cut_off = 8;                 // in widths
  static constexpr std::size_t indexed_from = 16;      // blobs
  static constexpr double max_widths_per_tube = 1e7;
  static constexpr double max_cells = 1e15;            // coordinates of the grid, in cells (far from 2^63)

  static void check_blob(const Point_3& centre, double amplitude, double width, const char* what)
  {
    if(!internal::is_finite_point_3(centre))
      internal::throw_invalid_argument(where_, std::string(what) + ": the centre must be finite");
    if(!std::isfinite(amplitude))
      internal::throw_invalid_argument(where_, std::string(what) + ": parameter 'amplitude' must be finite");
    internal::check_positive(width, (std::string(where_) + ": " + what).c_str(), "width");
  }

  bool in_grid(const Point_3& p) const
  {
    const double m = max_cells * cell_;
    return std::abs(CGAL::to_double(p.x())) < m && std::abs(CGAL::to_double(p.y())) < m && std::abs(CGAL::to_double(p.z())) < m;
  }

  // the grid of the blobs' centres, when there are many
  void rebuild_index()
  {
    indexed_ = false;
    if(blobs_.size() < indexed_from)
      return;
    double widest = 0;
    for(const Blob& b : blobs_)
      widest = (std::max)(widest, b.width);
    cell_ = cut_off * widest;
    if(!std::isfinite(cell_))
      return;
    for(const Blob& b : blobs_)
      if(!in_grid(b.centre))
        return;
    index_.clear(cell_);
    for(std::size_t i = 0; i < blobs_.size(); ++i)
      index_.insert(blobs_[i].centre, i);
    index_.for_each_near(blobs_[0].centre, 0, [](std::size_t, double) {}); // sorts the grid now: queries are then read-only
    indexed_ = true;
  }

  // calls fn(blob, squared distance) for the blobs within their cut-off of p
  template <class Function>
  void for_each_near(const Point_3& p, const Function& fn) const
  {
    if(indexed_ && in_grid(p)) {
      index_.for_each_near(p, cell_, [&](std::size_t i, double d2) {
        const Blob& b = blobs_[i];
        if(d2 <= cut_off * cut_off * b.width * b.width)
          fn(b, d2);
      });
      return;
    }
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    for(const Blob& b : blobs_) {
      const double dx = CGAL::to_double(b.centre.x()) - x, dy = CGAL::to_double(b.centre.y()) - y, dz = CGAL::to_double(b.centre.z()) - z;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if(d2 <= cut_off * cut_off * b.width * b.width)
        fn(b, d2);
    }
  }

  std::vector<Blob> blobs_;
  internal::Spatial_hash_3<std::size_t> index_;
  double cell_ = 1;
  bool indexed_ = false;
};

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  Values painted on a surface, extended to space: a reference triangle mesh carries a value at
  each vertex (what the user painted); the field at a point `p` is the value at the point `q` of the
  reference mesh closest to `p` (found with a `CGAL::AABB_tree`), interpolated linearly in the face
  of `q` from its three corners (barycentric coordinates), times an optional falloff with the
  distance: `f(p) = v(q) exp(-|p - q|^2 / (2 w^2))` with the `transition_width` `w`, or
  `f(p) = v(q)` without it. So `f` equals the painted values at the reference vertices, and a
  surface flowing under `f` keeps the value of the place it started from, as long as it stays
  closer to that place than to another part of the reference.

  The field keeps its own copy of the reference's triangles and values (the reference mesh may
  change or go afterwards; copies of the field share that copy). Evaluation is thread-safe.

  \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
  \tparam VertexValueMap a model of `ReadablePropertyMap` from the vertices of `TriangleMesh` to a
          number type convertible to `double`.
  \tparam VertexPointMap the type of the `vertex_point_map` named parameter of the constructor, a
          model of `ReadablePropertyMap` from the vertices to the points of a CGAL kernel, whose
          point type is the field's `Point_3` (`CGAL::Default`: the internal vertex point map of
          `TriangleMesh`).
*/
template <class TriangleMesh, class VertexValueMap, class VertexPointMap = CGAL::Default>
class Painted_surface_field_3
{
public:
  /// \name Types
  /// @{

  /// the vertex point map of the reference
  using Vertex_point_map = typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type;
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type; ///< the point type
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;             ///< the kernel of the points
  using FT = typename Geom_traits::FT;                                          ///< the number type
  using Vector_3 = typename Geom_traits::Vector_3;                              ///< the vector type
  /// @}

  /*!
    The field of the values `values` painted on the vertices of `reference`.

    \tparam NamedParameters a sequence of named parameters.
    \param reference the painted triangle mesh (copied).
    \param values the painted value of each vertex of `reference`.
    \param np the named parameters below.

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{the positions of the vertices of `reference`}
        \cgalParamType{`VertexPointMap`}
        \cgalParamDefault{the internal vertex point map of `reference`}
      \cgalParamNEnd
      \cgalParamNBegin{transition_width}
        \cgalParamDescription{the width `w` of the Gaussian falloff of the value with the distance
          from the reference (0: no falloff)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `reference` has no face or a face that is not a triangle, a
    non-finite vertex coordinate or value, all its edges of zero length, or `transition_width`
    is negative or not finite.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Painted_surface_field_3(const TriangleMesh& reference, const VertexValueMap& values,
                          const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const Vertex_point_map vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                                  get_const_property_map(CGAL::vertex_point, reference));
    const double falloff = double(choose_parameter(get_parameter(np, internal_np::transition_width), 0.0));
    internal::check_non_negative(falloff, where_, "transition_width");
    if(faces(reference).empty())
      internal::throw_invalid_argument(where_, "the reference mesh is empty");
    if(!CGAL::is_triangle_mesh(reference))
      internal::throw_invalid_argument(where_, "the reference mesh must be a triangle mesh");
    auto data = std::make_shared<Data>();
    data->falloff = falloff;
    double longest = 0;
    for(auto f : faces(reference)) {
      std::array<Point_3, 3> p;
      std::array<double, 3> v;
      int k = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, reference), reference)) {
        p[k] = get(vpm, target(h, reference));
        v[k] = CGAL::to_double(get(values, target(h, reference)));
        if(!internal::is_finite_point_3(p[k]))
          internal::throw_invalid_argument(where_, "the reference mesh has a non-finite vertex coordinate");
        if(!std::isfinite(v[k]))
          internal::throw_invalid_argument(where_, "a painted value is not finite");
        ++k;
      }
      for(int i = 0; i < 3; ++i)
        longest = (std::max)(longest, CGAL::to_double(CGAL::squared_distance(p[i], p[(i + 1) % 3])));
      data->triangles.emplace_back(p[0], p[1], p[2]);
      data->values.push_back(v);
    }
    if(!(longest > 0))
      internal::throw_invalid_argument(where_, "the reference mesh is degenerate (all its edges have zero length)");
    data->tree.rebuild(data->triangles.begin(), data->triangles.end()); // builds the tree
    data->tree.accelerate_distance_queries();
    data_ = std::move(data);
  }

  /// \name Evaluation
  /// @{

  /// The painted value at the point of the reference closest to `p`, times the falloff.
  FT value(const Point_3& p) const
  {
    const auto pp = data_->tree.closest_point_and_primitive(p);
    const std::size_t i = static_cast<std::size_t>(std::distance(data_->triangles.cbegin(), pp.second));
    double v = interpolated(i, pp.first);
    if(data_->falloff > 0)
      v *= std::exp(-CGAL::to_double(CGAL::squared_distance(p, pp.first)) / (2 * data_->falloff * data_->falloff));
    return FT(v);
  }

  /*!
    The gradient of `value()` at `p` on the side of the closest face: with `q` the closest point
    of the reference and `G` the gradient of the linear interpolation of the painted values in its
    face, `grad v(q(p))` is `G` where `p` lies over the face (its projection on the face's plane is
    in the face), `(G . e) e` where `q` is on an edge of direction `e`, and 0 where `q` is a corner
    (the closest point does not move); times the falloff `g = exp(-|p - q|^2 / (2 w^2))`, plus the
    gradient of the falloff: `g grad v(q(p)) - v(q) g (p - q) / w^2`. This is the exact gradient
    wherever the closest face does not change near `p`. Where two parts of the reference are
    equally close to `p` (a medial ridge, across which `value()` may jump from one painting to
    another), it is the gradient on one side: the jump is left out, so the gradient stays bounded
    by the slopes of the painting on the faces (plus `|v| |p - q| / w^2` with a falloff).
  */
  Vector_3 gradient(const Point_3& p) const
  {
    const auto pp = data_->tree.closest_point_and_primitive(p);
    const std::size_t i = static_cast<std::size_t>(std::distance(data_->triangles.cbegin(), pp.second));
    const Point_3& q = pp.first;
    std::array<double, 3> g = surface_gradient(i, p, q);
    if(data_->falloff > 0) {
      const double w2 = data_->falloff * data_->falloff;
      const double d[3] = {CGAL::to_double(p.x()) - CGAL::to_double(q.x()), CGAL::to_double(p.y()) - CGAL::to_double(q.y()),
                           CGAL::to_double(p.z()) - CGAL::to_double(q.z())};
      const double e = std::exp(-(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (2 * w2));
      const double v = interpolated(i, q);
      for(int k = 0; k < 3; ++k)
        g[std::size_t(k)] = e * g[std::size_t(k)] - v * e * d[k] / w2;
    }
    return Vector_3(g[0], g[1], g[2]);
  }

  /// The point of the reference closest to `p`.
  Point_3 closest_point(const Point_3& p) const { return data_->tree.closest_point(p); }
  /// @}

  /// \name Access
  /// @{

  /// The falloff width `w` (0: none).
  double transition_width() const { return data_->falloff; }
  /// The number of triangles of the reference.
  std::size_t number_of_triangles() const { return data_->triangles.size(); }
  /// @}

private:
  static constexpr const char* where_ = "Painted_surface_field_3";
  using Triangle_3 = typename Geom_traits::Triangle_3;
  using Iterator = typename std::vector<Triangle_3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<Geom_traits, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Geom_traits, Primitive> >;

  struct Data
  {
    std::vector<Triangle_3> triangles;
    std::vector<std::array<double, 3> > values;
    Tree tree;
    double falloff = 0;
  };

  // the frame of the triangle i: its edges e0 = t1 - t0, e1 = t2 - t0 and their dot products;
  // false when it is degenerate
  struct Frame
  {
    Vector_3 e0, e1;
    double d00 = 0, d01 = 0, d11 = 0, det = 0;
  };
  Frame frame(std::size_t i) const
  {
    const Triangle_3& t = data_->triangles[i];
    Frame f;
    f.e0 = t[1] - t[0];
    f.e1 = t[2] - t[0];
    f.d00 = CGAL::to_double(f.e0 * f.e0);
    f.d01 = CGAL::to_double(f.e0 * f.e1);
    f.d11 = CGAL::to_double(f.e1 * f.e1);
    f.det = f.d00 * f.d11 - f.d01 * f.d01;
    return f;
  }
  static bool degenerate(const Frame& f) { return !(f.det > 1e-14 * f.d00 * f.d11); }

  // the barycentric coordinates (of the corners 1 and 2) of the projection of x on the plane of the triangle i
  std::array<double, 2> barycentric(std::size_t i, const Frame& f, const Point_3& x) const
  {
    const Vector_3 e2 = x - data_->triangles[i][0];
    const double d20 = CGAL::to_double(e2 * f.e0), d21 = CGAL::to_double(e2 * f.e1);
    return {(f.d11 * d20 - f.d01 * d21) / f.det, (f.d00 * d21 - f.d01 * d20) / f.det};
  }

  // the linear interpolation in the triangle i of the values of its corners at its point q
  double interpolated(std::size_t i, const Point_3& q) const
  {
    const Triangle_3& t = data_->triangles[i];
    const std::array<double, 3>& v = data_->values[i];
    const Frame f = frame(i);
    if(degenerate(f)) {
      // a degenerate face: the value of the closest corner
      std::size_t best = 0;
      double closest = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < 3; ++k) {
        const double d = CGAL::to_double(CGAL::squared_distance(q, t[int(k)]));
        if(d < closest) {
          closest = d;
          best = k;
        }
      }
      return v[best];
    }
    const std::array<double, 2> b = barycentric(i, f, q);
    double b1 = std::clamp(b[0], 0.0, 1.0), b2 = std::clamp(b[1], 0.0, 1.0);
    if(b1 + b2 > 1) {
      const double s = b1 + b2;
      b1 /= s;
      b2 /= s;
    }
    return (1 - b1 - b2) * v[0] + b1 * v[1] + b2 * v[2];
  }

  // the gradient of v(q(p)) (see gradient()), q the point of the triangle i closest to p
  std::array<double, 3> surface_gradient(std::size_t i, const Point_3& p, const Point_3& q) const
  {
    const Frame f = frame(i);
    if(degenerate(f))
      return {0, 0, 0}; // the value of a corner
    const std::array<double, 3>& v = data_->values[i];
    // G = (v1 - v0) grad b1 + (v2 - v0) grad b2, grad b1 = (d11 e0 - d01 e1) / det, grad b2 = (d00 e1 - d01 e0) / det
    const Vector_3 G = ((v[1] - v[0]) * (f.d11 * f.e0 - f.d01 * f.e1) + (v[2] - v[0]) * (f.d00 * f.e1 - f.d01 * f.e0)) / f.det;
    const std::array<double, 2> bp = barycentric(i, f, p);
    if(bp[0] >= 0 && bp[1] >= 0 && bp[0] + bp[1] <= 1)
      return {CGAL::to_double(G.x()), CGAL::to_double(G.y()), CGAL::to_double(G.z())};
    // p is beside the face: q is on its border, on an edge or at a corner
    const std::array<double, 2> bq = barycentric(i, f, q);
    const double c[3] = {1 - bq[0] - bq[1], bq[0], bq[1]};
    const double tolerance = 1e-9;
    int zeros = 0, opposite = -1;
    for(int k = 0; k < 3; ++k)
      if(c[k] <= tolerance) {
        ++zeros;
        opposite = k;
      }
    if(zeros >= 2)
      return {0, 0, 0};
    if(zeros == 0) // rounding: q inside the face
      return {CGAL::to_double(G.x()), CGAL::to_double(G.y()), CGAL::to_double(G.z())};
    const Triangle_3& t = data_->triangles[i];
    Vector_3 e = t[(opposite + 2) % 3] - t[(opposite + 1) % 3];
    e = e / std::sqrt(CGAL::to_double(e * e));
    const Vector_3 along = CGAL::to_double(G * e) * e;
    return {CGAL::to_double(along.x()), CGAL::to_double(along.y()), CGAL::to_double(along.z())};
  }

  std::shared_ptr<const Data> data_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`

  The speed of a scalar-field deformation: `F = s f(p) + c H`, with `f` a scalar field (a model of
  `ScalarField_3`: `Gaussian_blobs_3`, `Painted_surface_field_3`, `Implicit_field_3`, an image...),
  the scale `s` (world units per unit time per unit of `f`), the smoothing weight `c >= 0` and `H`
  the mean curvature of the front point (`-1/r` on a sphere: `c H` smooths). So a surface moves out
  where `s f > 0` and in where `s f < 0`, at the speed `s f`, and stands still where `f = 0` (with
  `c = 0`). `deform_by_scalar_field()` evaluates it at the midpoint of each step's move.

  \tparam ScalarField a model of `ScalarField_3`.
*/
template <class ScalarField>
class Scalar_field_speed
{
public:
  /// `terms()` reads the position of the front point only.
  static constexpr bool terms_depend_on_position_only = true;

  /// `F = s f + c H`.
  /// \param f the field `f` (copied).
  /// \param s the scale `s`.
  /// \param c the smoothing weight `c`.
  /// \throws std::invalid_argument if `s` is not finite or `c` is negative or not finite.
  explicit Scalar_field_speed(ScalarField f, double s = 1, double c = 0) : f_(std::move(f)), s_(s), c_(c)
  {
    if(!std::isfinite(s))
      internal::throw_invalid_argument("Scalar_field_speed", "parameter 'scale' must be finite");
    internal::check_non_negative(c, "Scalar_field_speed", "curvature_weight");
  }

  /// `s f(p) + c H` at `q` (a `Front_point`).
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const
  {
    return propagation(q.position) + c_ * q.curvature;
  }

  /// The terms of `F` at `q`: propagation `s f(p)`, curvature weight `c`.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint& q) const
  {
    return internal::speed_terms<FrontPoint>(propagation(q.position), c_);
  }

  /// The propagation term `s f(p)` at the point `p`.
  template <class Point>
  double propagation(const Point& p) const
  {
    return s_ * CGAL::to_double(f_.value(p));
  }

  /// The field `f`.
  const ScalarField& field() const { return f_; }
  /// The scale `s`.
  double scale() const { return s_; }
  /// The smoothing weight `c`.
  double curvature_weight() const { return c_; }

private:
  ScalarField f_;
  double s_, c_;
};

/// \ingroup PkgDeformableSurfaceSpeeds
/// The speed `F = s f(p) + c H` of the field `f`: `Scalar_field_speed<ScalarField>(f, s, c)`.
/// \tparam ScalarField a model of `ScalarField_3`.
/// \param f the field (copied).
/// \param s the scale `s`.
/// \param c the smoothing weight `c`.
/// \throws std::invalid_argument if `s` is not finite or `c` is negative or not finite.
template <class ScalarField>
Scalar_field_speed<ScalarField> make_scalar_field_speed(ScalarField f, double s = 1, double c = 0)
{
  return Scalar_field_speed<ScalarField>(std::move(f), s, c);
}

/*!
  \ingroup PkgDeformableSurfaceModels
  What `deform_by_scalar_field()` did, and the mesh it left.
*/
struct Scalar_field_deformation_status
{
  std::size_t steps = 0;          ///< steps of the flow
  double time = 0;                ///< the evolution time reached, the sum of the time steps: the given `evolution_time` up to rounding, unless cancelled or vanished
  double last_time_step = 0;      ///< the time step of the last step
  std::size_t replans = 0;        ///< times that the remaining time was divided again into shorter equal steps (the speed on the surface grew, or its edges got shorter)
  std::size_t merges = 0;         ///< topology changes in which two parts of the surface met and merged (a handle forms)
  std::size_t splits = 0;         ///< topology changes in which a thin part pinched off
  std::size_t re_extractions = 0; ///< re-extractions of the surface at the topology changes
  std::size_t components = 0;     ///< connected components of the mesh at the end
  long genus = 0;                 ///< the total genus of the mesh at the end
  std::size_t vertices = 0;       ///< vertices of the mesh at the end
  std::size_t faces = 0;          ///< faces of the mesh at the end
  double minimum_angle = 0;       ///< the smallest angle of a triangle at the end, in degrees (see `triangle_angle_quality()`)
  double small_angle_fraction = 0; ///< the fraction of the triangles with an angle under 20 degrees at the end
  double seconds = 0;             ///< wall-clock seconds
  bool vanished = false;          ///< the surface shrank to nothing
  bool cancelled = false;         ///< a visitor stopped the run
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A number that no earlier call returned (the generations of the tables below).
inline std::uint64_t next_generation()
{
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

// The exact coordinates of a point, as a key.
using Point_key = std::array<std::uint64_t, 3>;
inline std::uint64_t double_bits(double x)
{
  x += 0.0; // -0 and 0 are one point
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
template <class Point>
Point_key point_key(const Point& p)
{
  return {double_bits(CGAL::to_double(p.x())), double_bits(CGAL::to_double(p.y())), double_bits(CGAL::to_double(p.z()))};
}

// The values of a field at points, by their exact coordinates (an open-addressing table): the
// values at the vertices that deform_by_scalar_field() computes before each step, which the flow
// asks for again. Filled between the steps, read concurrently during a step; each filling is a
// new generation.
class Point_value_table
{
public:
  // forgets every value; room for about n values
  void reset(std::size_t n)
  {
    std::size_t capacity = 16;
    while(capacity < 2 * n)
      capacity *= 2;
    slots_.assign(capacity, Slot());
    size_ = 0;
    generation_ = next_generation();
  }

  template <class Point>
  void insert(const Point& p, double value)
  {
    if(2 * (size_ + 1) > slots_.size())
      grow();
    const Point_key k = point_key(p);
    std::size_t i = slot(k);
    while(slots_[i].used && slots_[i].key != k)
      i = (i + 1) & (slots_.size() - 1);
    if(!slots_[i].used)
      ++size_;
    slots_[i] = Slot{k, value, true};
  }

  template <class Point>
  bool find(const Point& p, double& value) const
  {
    if(slots_.empty())
      return false;
    const Point_key k = point_key(p);
    for(std::size_t i = slot(k);; i = (i + 1) & (slots_.size() - 1)) {
      if(!slots_[i].used)
        return false;
      if(slots_[i].key == k) {
        value = slots_[i].value;
        return true;
      }
    }
  }

  std::size_t size() const { return size_; }
  std::uint64_t generation() const { return generation_; }

private:
  struct Slot
  {
    Point_key key{};
    double value = 0;
    bool used = false;
  };

  std::size_t slot(const Point_key& k) const
  {
    std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29)) + k[1] * 0xC2B2AE3D27D4EB4Full;
    h = (h ^ (h >> 31)) + k[2] * 0x165667B19E3779F9ull;
    h ^= h >> 32;
    return static_cast<std::size_t>(h) & (slots_.size() - 1);
  }
  void grow()
  {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign((std::max)(std::size_t(16), 2 * old.size()), Slot());
    size_ = 0;
    for(const Slot& s : old)
      if(s.used) {
        std::size_t i = slot(s.key);
        while(slots_[i].used)
          i = (i + 1) & (slots_.size() - 1);
        slots_[i] = s;
        ++size_;
      }
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::uint64_t generation_ = 0;
};

// The last few values of a field computed on this thread away from the table (the flow asks
// for the value at a vertex's midpoint twice, for F and for its terms, with probes between).
struct Recent_values
{
  static constexpr int size = 4;
  std::uint64_t generation[size] = {0, 0, 0, 0};
  Point_key key[size];
  double value[size] = {0, 0, 0, 0};
  int next = 0;
  bool find(std::uint64_t g, const Point_key& k, double& v) const
  {
    for(int i = 0; i < size; ++i)
      if(generation[i] == g && key[i] == k) {
        v = value[i];
        return true;
      }
    return false;
  }
  void store(std::uint64_t g, const Point_key& k, double v)
  {
    generation[next] = g;
    key[next] = k;
    value[next] = v;
    next = (next + 1) % size;
  }
};

// A field (a ScalarField_3) that answers from the table of the step where it has the value, else
// from the values recently computed on this thread for the same table, else evaluates `f`: the
// same values as `f`, each computed once. The table is used only for double coordinates (exact
// keys).
template <class ScalarField>
class Step_field
{
public:
  Step_field(const ScalarField& f, const Point_value_table* table) : f_(&f), table_(table) {}
  template <class Point>
  double value(const Point& p) const
  {
    if constexpr(uses_table<Point>()) {
      double v;
      if(table_->find(p, v))
        return v;
      thread_local Recent_values recent;
      const Point_key k = point_key(p);
      if(recent.find(table_->generation(), k, v))
        return v;
      v = CGAL::to_double(f_->value(p));
      recent.store(table_->generation(), k, v);
      return v;
    } else {
      return CGAL::to_double(f_->value(p));
    }
  }
  template <class Point>
  auto gradient(const Point& p) const { return f_->gradient(p); }
  // whether the table holds the value at p (then `v` is it)
  template <class Point>
  bool known(const Point& p, double& v) const
  {
    return table_->find(p, v);
  }
  template <class Point>
  static constexpr bool uses_table()
  {
    return std::is_same<std::decay_t<decltype(std::declval<Point>().x())>, double>::value;
  }
  const ScalarField& field() const { return *f_; }

private:
  const ScalarField* f_;
  const Point_value_table* table_;
};

// The speed of a step of deform_by_scalar_field(): Scalar_field_speed taken at the midpoint of the
// move along the normal, F = s f(p + tau s f(p) n) + c H (tau = dt / 2: the explicit midpoint
// rule, second order in dt for the field term). The field's values at the vertices come from the
// table of the step, filled by deform_by_scalar_field(). At a point that is not a vertex of the
// step (the flow's probes of dF/dn along the normal, which set only the stable time step, unused
// under the fixed time step that deform_by_scalar_field() gives), the speed is taken at the point
// itself.
template <class ScalarField>
class Midpoint_field_speed
{
public:
  using Speed = Scalar_field_speed<Step_field<ScalarField> >;
  static constexpr bool terms_depend_on_position_only = false;

  Midpoint_field_speed(const ScalarField& f, const Point_value_table& table, double s, double c, double tau)
    : speed_(Step_field<ScalarField>(f, &table), s, c), tau_(tau)
  {}

  template <class FrontPoint>
  double operator()(const FrontPoint& q) const { return speed_(at_midpoint(q)); }
  template <class FrontPoint>
  Speed_terms<Front_vector<FrontPoint> > terms(const FrontPoint& q) const { return speed_.terms(at_midpoint(q)); }

private:
  template <class FrontPoint>
  FrontPoint at_midpoint(const FrontPoint& q) const
  {
    using Point = std::decay_t<decltype(q.position)>;
    double f = 0;
    if constexpr(Step_field<ScalarField>::template uses_table<Point>()) {
      if(!speed_.field().known(q.position, f))
        return q; // a probe
    } else {
      f = CGAL::to_double(speed_.field().field().value(q.position));
    }
    const double propagation = speed_.scale() * f;
    if(tau_ == 0 || !std::isfinite(propagation))
      return q;
    FrontPoint m = q;
    m.position = q.position + (tau_ * propagation) * q.normal;
    return m;
  }

  Speed speed_;
  double tau_;
};

// The state of the vertices of a deforming mesh that plans the steps of deform_by_scalar_field():
// the field at each vertex, the shortest edge around it (at most `longest` = 0.6 target edge
// lengths, the relaxation's shortest edge), and the largest speed |s f + c H| per such edge, the
// largest rate of change of the speed and the shortest of those edges.
template <class TriangleMesh, class ScalarField, class ConcurrencyTag>
class Vertex_samples
{
public:
  using Vertex_point_map = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type;
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  Vertex_samples(TriangleMesh& tm, const ScalarField& field, double s, double c, double longest, const char* where)
    : tm_(tm), field_(field), s_(s), c_(c), longest_(longest), where_(where)
  {}

  // samples the mesh as it is now; throws std::invalid_argument where the field is not finite
  void sample()
  {
    const Vertex_point_map vpm = get(CGAL::vertex_point, tm_);
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    const std::size_t n = verts_.size();
    points_.resize(n);
    values_.resize(n);
    rates_.resize(n);
    edges_.resize(n);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      const vertex_descriptor v = verts_[i];
      points_[i] = get(vpm, v);
      values_[i] = CGAL::to_double(field_.value(points_[i]));
      double l = longest_;
      for(auto h : CGAL::halfedges_around_target(halfedge(v, tm_), tm_))
        l = (std::min)(l, vector_length(get(vpm, source(h, tm_)) - points_[i]));
      edges_[i] = l;
      double curvature = 0;
      if(c_ > 0) {
        bool boundary = false;
        curvature = one_ring_curvature<Geom_traits>(v, tm_, vpm, &boundary).mean_curvature;
      }
      rates_[i] = std::abs(s_ * values_[i] + c_ * curvature) / l;
    }, 256);
    rate_ = 0;
    shortest_ = longest_;
    for(std::size_t i = 0; i < n; ++i) {
      if(!std::isfinite(values_[i]))
        throw_at(i, "the field is not finite at the vertex");
      rate_ = (std::max)(rate_, rates_[i]);
      shortest_ = (std::min)(shortest_, edges_[i]);
    }
  }

  // the largest |s grad f| over the vertices sampled; throws std::invalid_argument where it is not finite
  double maximum_gradient() const
  {
    std::vector<double> g(points_.size());
    parallel_for<ConcurrencyTag>(g.size(), [&](std::size_t i) {
      g[i] = std::abs(s_) * std::sqrt(CGAL::to_double(field_.gradient(points_[i]).squared_length()));
    }, 256);
    double m = 0;
    for(std::size_t i = 0; i < g.size(); ++i) {
      if(!std::isfinite(g[i]))
        throw_at(i, "the field's gradient is not finite at the vertex");
      m = (std::max)(m, g[i]);
    }
    return m;
  }

  // fills the table with the field at the vertices sampled (a new generation)
  void fill(Point_value_table& table) const
  {
    table.reset(points_.size());
    for(std::size_t i = 0; i < points_.size(); ++i)
      table.insert(points_[i], values_[i]);
  }

  // the largest |F| per shortest edge (1 / time), and the shortest edge (at most `longest`)
  double rate() const { return rate_; }
  double shortest_edge() const { return shortest_; }

private:
  [[noreturn]] void throw_at(std::size_t i, const char* what) const
  {
    std::ostringstream os;
    os.precision(17);
    os << what << " (" << points_[i] << ")";
    throw_invalid_argument(where_, os.str());
  }

  TriangleMesh& tm_;
  const ScalarField& field_;
  double s_, c_, longest_;
  const char* where_;
  std::vector<vertex_descriptor> verts_;
  std::vector<Point_3> points_;
  std::vector<double> values_, rates_, edges_;
  double rate_ = 0, shortest_ = 0;
};

// A copy of a mesh (the same elements in the same order, with its property maps, when the mesh
// type can be copied).
template <class TriangleMesh>
TriangleMesh mesh_copy(const TriangleMesh& tm)
{
  if constexpr(std::is_copy_constructible<TriangleMesh>::value) {
    return TriangleMesh(tm);
  } else {
    TriangleMesh copy;
    CGAL::copy_face_graph(tm, copy);
    return copy;
  }
}

// Whether the mesh is a CGAL::Surface_mesh: it can be emptied without removing its property maps,
// and joined by another (which copies the values of the property maps of the same name and type)
template <class TriangleMesh, class = void>
struct Is_surface_mesh_like : std::false_type {};
template <class TriangleMesh>
struct Is_surface_mesh_like<TriangleMesh,
                            std::void_t<decltype(std::declval<TriangleMesh&>().clear_without_removing_property_maps()),
                                        decltype(std::declval<TriangleMesh&>().join(std::declval<const TriangleMesh&>()))> >
  : std::true_type {};

// Makes tm what `by` is: on a CGAL::Surface_mesh, the same elements with the same indices, and the
// property maps of tm stay the same maps (whose handles the caller may hold), with the values
// that the maps of the same name in `by` have (else the default values); otherwise by copy
// assignment, or by CGAL::clear() and CGAL::copy_face_graph().
template <class TriangleMesh>
void replace_mesh(TriangleMesh& tm, const TriangleMesh& by)
{
  if constexpr(Is_surface_mesh_like<TriangleMesh>::value) {
    tm.clear_without_removing_property_maps();
    tm.join(by);
  } else if constexpr(std::is_copy_assignable<TriangleMesh>::value) {
    tm = by;
  } else {
    CGAL::clear(tm);
    CGAL::copy_face_graph(by, tm);
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceModels

  Scalar-field free-form deformation (Duan and Qin's interactive shape design with the intelligent
  flow): the closed triangle mesh `tm` evolves by `ds/dt = F n` with `F = s f(p) + c H`
  (`Scalar_field_speed`) for the `evolution_time` `t`, where `f` is the scalar field `field`
  (a model of `ScalarField_3`): a surface under a blob of `Gaussian_blobs_3` of amplitude `a`
  rises by `s a t` under its centre (to first order in `a t` over the blob's width), one under a
  negative amplitude sinks, parts where `f = 0` stay. The flow (`Intelligent_flow_3`) keeps the
  edges near the `target_edge_length` as the surface stretches, and with `topology_changes` two
  parts of the surface that grow into each other merge (a tube of blobs between two points of a
  surface grows a handle).

  A step is the flow's explicit step `p += dt F n` with its speed `Scalar_field_speed` taken at
  the midpoint of the move, `F = s f(p + (dt / 2) s f(p) n) + c H` (the explicit midpoint rule
  along the normal, second order in `dt`, so that a surface moving through a steep part of the
  field keeps the time of the field's ordinary differential equation `dp/dt = s f(p) n`). The field
  is evaluated once at each vertex and once at its midpoint per step (and at the flow's two probes
  of the speed's rate of change along the normal, unused with the fixed steps given here).

  The time: each vertex `i` may move by `cfl l_i` in a step, `l_i` the shortest edge at the vertex
  but at most `0.6 target_edge_length` (the relaxation's shortest edge, which the surface's moving
  parts get), so the stable time step of the mesh at the start is
  `dt_s = min(cfl / max_i (|F_i| / l_i), 1 / max |s grad f|)`, the maxima over the vertices, also
  bounded by a given `time_step` and, for an explicit curvature term, by `cfl l^2 / c` with `l` the
  shortest of the `l_i`; the run is `n = ceil(t / dt_s)` equal steps of `t / n`. After each step
  the speeds and edges of the mesh are measured again; where the step would now move a vertex by
  more than 1.5 `cfl l_i` (a surface moving into a stronger part of the field, or shorter edges
  after a topology change), or exceed the explicit curvature bound by half, the remaining time is
  divided again into equal shorter steps by the same bounds, the gradient's included (a replan,
  counted in the status). So the time reached is `t` up to rounding, whatever the field. The
  stationarity test, the sharp-edge recovery and the refinement of `Intelligent_flow_3::run()` are
  not used: parts of the surface far from the field are stationary, but the deformation goes on
  for its time.

  The function deforms a copy of `tm` and, when it succeeds, puts the result into `tm`. On a
  `CGAL::Surface_mesh` that is as if `tm` had been deformed in place: the property maps added to
  `tm` stay the same maps, and keep their values at the vertices (faces, edges) that the flow kept,
  with the default value at the new ones (after a topology change, which re-extracts the surface,
  at every element); the same holds for the copies of `Shape_design_3`. Another mesh type is
  copied (copy constructor) and assigned back. On an error, `tm` is not touched at all.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the flow's); the result does not depend on it.
  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` property map,
          copy constructible and assignable (else default constructible: copied with
          `CGAL::copy_face_graph()`), which `Intelligent_flow_3` accepts (tested with
          `CGAL::Surface_mesh`).
  \tparam ScalarField a model of `ScalarField_3` with the point type of the mesh (read while the
          function runs, concurrently with the `Parallel_tag`, not copied).
  \tparam NamedParameters a sequence of named parameters.

  \param tm the closed, outward-oriented triangle mesh, deformed.
  \param field the scalar field `f`.
  \param np the named parameters below.

  \cgalNamedParamsBegin
    \cgalParamNBegin{evolution_time}
      \cgalParamDescription{the time `t` of the deformation (required)}
      \cgalParamType{`double`}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{velocity}
      \cgalParamDescription{the scale `s` of the field in the speed (negative: the field's bumps dig dents)}
      \cgalParamType{`double`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{curvature_weight}
      \cgalParamDescription{the smoothing weight `c` of `F = s f + c H`}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{semi_implicit}
      \cgalParamDescription{whether the curvature term `c H` is integrated implicitly (the flow's
        implicit fairing step), which has no time-step bound. Used when `c > 0`. The default is
        `true`, unlike `Intelligent_flow_3`'s: the explicit bound `cfl l^2 / c` falls with the
        square of the edge length, so that a fine mesh or a large `c` would make an edit take far
        more steps than its field needs (for `c = 0.05` on edges of 0.075 it is already about the
        field's bound at `|F| = 1`), while the time of an edit should be set by its field alone}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{target_edge_length}
      \cgalParamDescription{the edge length that the relaxation keeps (see `Intelligent_flow_3`)}
      \cgalParamType{`double`}
      \cgalParamDefault{the mean edge length of `tm`}
    \cgalParamNEnd
    \cgalParamNBegin{collision_distance}
      \cgalParamDescription{how close two parts of the surface come before they merge}
      \cgalParamType{`double`}
      \cgalParamDefault{1.5 `target_edge_length`}
    \cgalParamNEnd
    \cgalParamNBegin{topology_changes}
      \cgalParamDescription{whether parts of the surface that meet merge (and thin parts split);
        without, the flow does not look for collisions (see `Intelligent_flow_3`)}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{cfl_number}
      \cgalParamDescription{the largest move of a vertex in one step, in shortest edges `l_i` at the vertex}
      \cgalParamType{`double` in (0, 1]}
      \cgalParamDefault{0.25}
    \cgalParamNEnd
    \cgalParamNBegin{time_step}
      \cgalParamDescription{an upper bound of the time step (0: none)}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_relaxation_steps}
      \cgalParamDescription{rounds of tangential smoothing in the relaxation after a step}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the most steps that the deformation may take}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{10000}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after every step with a `Step_report` (`maximum_iterations` the
        planned steps, `time` the time reached, `active` the vertices); `false` stops the
        deformation there (the mesh deformed so far replaces `tm`); its `on_topology_change()` and
        `on_finish()` hooks, when it has them. It sees the reports, not the mesh being deformed (a
        copy)}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the steps, the time, the topology changes, and the topology and angle quality of the
  mesh at the end.

  \throws std::invalid_argument, with `tm` unchanged, if `evolution_time` is missing, not positive
  or not finite, `velocity` is not finite, `curvature_weight` is negative or not finite, another
  parameter is out of range, `tm` is empty, not a closed triangle mesh, not finite or inward
  oriented, the field or its gradient is not finite at a vertex of `tm`, or the time needs more
  than `number_of_iterations` steps at the stable time step of the start.
  \throws std::runtime_error, with `tm` unchanged, if the field turns out not finite where the
  surface goes, a step fails (see `Intelligent_flow_3::step()`), or a replan would take the steps
  beyond `number_of_iterations` (the speed grew on the way).
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class TriangleMesh, class ScalarField,
          class NamedParameters = parameters::Default_named_parameters>
Scalar_field_deformation_status deform_by_scalar_field(TriangleMesh& tm, const ScalarField& field,
                                                       const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  using Speed = internal::Midpoint_field_speed<ScalarField>;
  using Flow = Intelligent_flow_3<TriangleMesh, Speed, ConcurrencyTag>;
  using Surface = internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag>;
  constexpr const char* where = "deform_by_scalar_field";
  const auto start = std::chrono::steady_clock::now();

  // every check before anything else
  if(is_default_parameter<NamedParameters, internal_np::evolution_time_t>::value)
    internal::throw_invalid_argument(where, "the named parameter 'evolution_time' is required");
  const double t = double(choose_parameter(get_parameter(np, internal_np::evolution_time), 0.0));
  internal::check_positive(t, where, "evolution_time");
  const double s = double(choose_parameter(get_parameter(np, internal_np::velocity), 1.0));
  if(!std::isfinite(s))
    internal::throw_invalid_argument(where, "parameter 'velocity' (the scale of the field) must be finite");
  const double c = double(choose_parameter(get_parameter(np, internal_np::curvature_weight), 0.0));
  internal::check_non_negative(c, where, "curvature_weight");
  const bool semi = c > 0 && bool(choose_parameter(get_parameter(np, internal_np::semi_implicit), true));
  const double cfl = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.25));
  internal::check_positive(cfl, where, "cfl_number");
  if(cfl > 1)
    internal::throw_invalid_argument(where, "parameter 'cfl_number' must be at most 1");
  const double max_dt = double(choose_parameter(get_parameter(np, internal_np::time_step), 0.0));
  internal::check_non_negative(max_dt, where, "time_step");
  const std::size_t max_steps = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10000u));
  if(max_steps == 0)
    internal::throw_invalid_argument(where, "parameter 'number_of_iterations' must be positive");
  const bool topology = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
  const unsigned smoothing = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
  const double mean = Surface(tm, where).checked_mean_edge_length();
  const double h = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), mean));
  internal::check_positive(h, where, "target_edge_length");
  const double delta = double(choose_parameter(get_parameter(np, internal_np::collision_distance), 1.5 * h));
  internal::check_positive(delta, where, "collision_distance");
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());

  // the copy that is deformed, and its state
  TriangleMesh work = internal::mesh_copy(tm);
  internal::Vertex_samples<TriangleMesh, ScalarField, ConcurrencyTag> samples(work, field, s, c, Surface::min_edge_ratio * h, where);
  // the stable step for a largest speed per edge `rate`, rate of change `max_g` and shortest edge `l`
  const auto stable_step = [&](double rate, double max_g, double l) {
    double dt = std::numeric_limits<double>::infinity();
    if(rate > 0)
      dt = cfl / rate;
    if(max_g > 0)
      dt = (std::min)(dt, 1 / max_g);
    if(c > 0 && !semi)
      dt = (std::min)(dt, cfl * l * l / c);
    if(max_dt > 0)
      dt = (std::min)(dt, max_dt);
    return dt;
  };
  const auto steps_for = [&](double time, double dt) -> std::size_t {
    if(!(dt < std::numeric_limits<double>::infinity()))
      return 1; // nothing moves: one step covers the time
    const double n = std::ceil(time / dt * (1 - 1e-12));
    return n < 1 ? 1 : (n > 1e15 ? std::size_t(1e15) : std::size_t(n));
  };
  samples.sample();
  std::size_t planned = steps_for(t, stable_step(samples.rate(), samples.maximum_gradient(), samples.shortest_edge()));
  if(planned > max_steps) {
    std::ostringstream os;
    os << "the evolution time needs " << planned << " steps at the stable time step, more than 'number_of_iterations' (" << max_steps << ")";
    internal::throw_invalid_argument(where, os.str());
  }

  Scalar_field_deformation_status status;
  internal::Point_value_table table;
  std::unique_ptr<Speed> speed;
  std::unique_ptr<Flow> flow;
  std::size_t flow_merges = 0, flow_splits = 0, flow_re_extractions = 0; // of the flows before the current one
  double time = 0, dt = t / double(planned);
  std::size_t left = planned; // steps left in the current plan
  const auto make_flow = [&]() {
    if(flow) {
      const Intelligent_flow_status f = flow->status();
      flow_merges += f.merges;
      flow_splits += f.splits;
      flow_re_extractions += f.re_extractions;
    }
    flow.reset();
    speed.reset(new Speed(field, table, s, c, dt / 2));
    samples.fill(table);
    flow.reset(new Flow(work, *speed,
                        parameters::time_step(dt, parameters::target_edge_length(h, parameters::collision_distance(delta,
                        parameters::topology_changes(topology, parameters::semi_implicit(semi, parameters::convergence_tolerance(0.0,
                        CGAL::parameters::number_of_relaxation_steps(smoothing)))))))));
  };
  try {
    make_flow();
    while(left > 0) {
      const std::size_t changes = flow->status().re_extractions;
      flow->step();
      ++status.steps;
      --left;
      time += dt;
      status.last_time_step = dt;
      if(flow->status().vanished) {
        status.vanished = true;
        break;
      }
      Step_report report;
      report.iteration = status.steps;
      report.maximum_iterations = status.steps + left;
      report.active = static_cast<std::size_t>(num_vertices(work));
      report.time = time;
      report.phase = "deforming";
      if(flow->status().re_extractions != changes)
        internal::visit_topology_change(visitor, report);
      if(!internal::visit_step(visitor, report)) {
        status.cancelled = true;
        break;
      }
      if(left == 0)
        break;
      // the mesh now: a step that would move a vertex by more than 1.5 cfl l_i (or exceed the
      // explicit curvature bound by half) is replanned: the remaining time in shorter equal steps
      samples.sample();
      const bool too_fast = samples.rate() * dt > 1.5 * cfl;
      const bool too_stiff = c > 0 && !semi && dt > 1.5 * cfl * samples.shortest_edge() * samples.shortest_edge() / c;
      if(too_fast || too_stiff) {
        const double remaining = t - time;
        const std::size_t n = steps_for(remaining, stable_step(samples.rate(), samples.maximum_gradient(), samples.shortest_edge()));
        if(status.steps + n > max_steps) {
          std::ostringstream os;
          os << "the speed grew on the way: the evolution time needs more than 'number_of_iterations' (" << max_steps << ") steps";
          throw std::runtime_error(os.str());
        }
        dt = remaining / double(n);
        left = n;
        ++status.replans;
        make_flow();
      } else {
        samples.fill(table);
      }
    }
  } catch(const std::exception& e) {
    flow.reset();
    std::string what = e.what();
    if(what.rfind(where, 0) != 0)
      what = std::string(where) + ": " + what;
    throw std::runtime_error(what + " (the mesh is unchanged)");
  }
  const Intelligent_flow_status f = flow->status();
  status.merges = flow_merges + f.merges;
  status.splits = flow_splits + f.splits;
  status.re_extractions = flow_re_extractions + f.re_extractions;
  status.time = time;
  flow.reset();
  internal::replace_mesh(tm, work);
  const Mesh_topology topo = mesh_topology(tm);
  status.components = topo.components;
  status.genus = topo.genus;
  status.vertices = topo.vertices;
  status.faces = topo.faces;
  const Triangle_angle_quality quality = triangle_angle_quality(tm);
  status.minimum_angle = quality.minimum_angle;
  status.small_angle_fraction = quality.small_angle_fraction;
  Step_report last;
  last.iteration = status.steps;
  last.maximum_iterations = status.steps;
  last.active = status.vertices;
  last.time = status.time;
  last.phase = status.vanished ? "vanished" : (status.cancelled ? "cancelled" : "done");
  internal::visit_finish(visitor, last);
  status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

/*!
  \ingroup PkgDeformableSurfaceModels

  An interactive shape-design session: successive scalar-field edits (`apply()`) of one closed
  mesh by `deform_by_scalar_field()`, all at the same resolution (the `target_edge_length` fixed at
  the start, so that repeated edits do not drift), with the report of every edit and, for the last
  `undo_depth` edits, a copy of the mesh before it (`undo()`): the memory of that many meshes.

  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` property map,
          as `deform_by_scalar_field()` takes (the copies of the history are made as its copy).
  \tparam ConcurrencyTag the flow's concurrency tag.
*/
template <class TriangleMesh, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Shape_design_3
{
public:
  /*!
    A session on `tm` (kept by reference and changed by `apply()` and `undo()`), with the
    parameters of every edit (see `deform_by_scalar_field()`).

    \tparam NamedParameters a sequence of named parameters.
    \param tm the closed, outward-oriented triangle mesh to edit.
    \param np the named parameters below.

    \cgalNamedParamsBegin
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the edge length of every edit}
        \cgalParamType{`double`}
        \cgalParamDefault{the mean edge length of `tm` at the start}
      \cgalParamNEnd
      \cgalParamNBegin{velocity}
        \cgalParamDescription{the scale `s` of the fields}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{curvature_weight}
        \cgalParamDescription{the smoothing weight `c` of every edit}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{semi_implicit}
        \cgalParamDescription{whether the curvature term is implicit}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{topology_changes}
        \cgalParamDescription{whether parts that meet merge}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{collision_distance}
        \cgalParamDescription{how close two parts come before they merge}
        \cgalParamType{`double`}
        \cgalParamDefault{1.5 `target_edge_length`}
      \cgalParamNEnd
      \cgalParamNBegin{cfl_number}
        \cgalParamDescription{the largest move of a vertex in a step, in shortest edges}
        \cgalParamType{`double` in (0, 1]}
        \cgalParamDefault{0.25}
      \cgalParamNEnd
      \cgalParamNBegin{time_step}
        \cgalParamDescription{an upper bound of the time step (0: none)}
        \cgalParamType{`double`}
        \cgalParamDefault{0}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of an edit}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{10000}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_relaxation_steps}
        \cgalParamDescription{rounds of tangential smoothing after a step}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{undo_depth}
        \cgalParamDescription{how many of the last edits can be undone: a copy of the mesh is kept
          for each (0: none)}
        \cgalParamType{`std::size_t`}
        \cgalParamDefault{16}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `tm` is empty, not a closed triangle mesh, not finite or inward
    oriented, or a parameter is out of range.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Shape_design_3(TriangleMesh& tm, const NamedParameters& np = parameters::default_values()) : tm_(tm)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double mean = internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag>(tm, where_).checked_mean_edge_length();
    h_ = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), mean));
    internal::check_positive(h_, where_, "target_edge_length");
    s_ = double(choose_parameter(get_parameter(np, internal_np::velocity), 1.0));
    if(!std::isfinite(s_))
      internal::throw_invalid_argument(where_, "parameter 'velocity' (the scale of the field) must be finite");
    c_ = double(choose_parameter(get_parameter(np, internal_np::curvature_weight), 0.0));
    internal::check_non_negative(c_, where_, "curvature_weight");
    semi_ = bool(choose_parameter(get_parameter(np, internal_np::semi_implicit), true));
    topology_ = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
    delta_ = double(choose_parameter(get_parameter(np, internal_np::collision_distance), 1.5 * h_));
    internal::check_positive(delta_, where_, "collision_distance");
    cfl_ = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.25));
    if(!(cfl_ > 0 && cfl_ <= 1))
      internal::throw_invalid_argument(where_, "parameter 'cfl_number' must be in (0, 1]");
    max_dt_ = double(choose_parameter(get_parameter(np, internal_np::time_step), 0.0));
    internal::check_non_negative(max_dt_, where_, "time_step");
    iterations_ = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 10000u));
    if(iterations_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'number_of_iterations' must be positive");
    smoothing_ = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
    depth_ = std::size_t(choose_parameter(get_parameter(np, internal_np::undo_depth), std::size_t(16)));
  }

  /*!
    Deforms the mesh under `field` for the time `t` with the session's parameters
    (`deform_by_scalar_field()`), records the report and, within the `undo_depth`, a copy of the
    mesh before the edit (the oldest copy goes beyond it). A cancelled edit is recorded too: it
    changed the mesh.

    \tparam ScalarField a model of `ScalarField_3` with the point type of the mesh.
    \tparam NamedParameters a sequence of named parameters.
    \param field the scalar field of the edit.
    \param t the time of the edit (the `evolution_time`).
    \param np the named parameters below.

    \cgalNamedParamsBegin
      \cgalParamNBegin{visitor}
        \cgalParamDescription{the progress of the edit, see `deform_by_scalar_field()` (`false`
          stops it)}
        \cgalParamType{a model of `Visitor`}
        \cgalParamDefault{`Default_visitor`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \returns the report of the edit.
    \throws std::invalid_argument or std::runtime_error as `deform_by_scalar_field()` (the mesh is
    unchanged and nothing is recorded).
  */
  template <class ScalarField, class NamedParameters = parameters::Default_named_parameters>
  Scalar_field_deformation_status apply(const ScalarField& field, double t, const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
    TriangleMesh before = depth_ > 0 ? internal::mesh_copy(tm_) : TriangleMesh();
    const Scalar_field_deformation_status s = deform_by_scalar_field<ConcurrencyTag>(
      tm_, field,
      parameters::evolution_time(t, parameters::target_edge_length(h_, parameters::velocity(s_, parameters::curvature_weight(c_,
      parameters::semi_implicit(semi_, parameters::topology_changes(topology_, parameters::collision_distance(delta_,
      parameters::cfl_number(cfl_, parameters::time_step(max_dt_, CGAL::parameters::number_of_iterations(iterations_)
                                                                    .number_of_relaxation_steps(smoothing_)
                                                                    .visitor(visitor)))))))))));
    if(depth_ > 0) {
      before_.push_back(std::move(before));
      if(before_.size() > depth_)
        before_.pop_front();
    }
    history_.push_back(s);
    return s;
  }

  /// Restores the mesh to what it was before the last edit (on a `CGAL::Surface_mesh`: the same
  /// elements with the same indices, and the property maps added to it keep being the same maps,
  /// with the values they had then) and forgets that edit; `false` when there is no edit to undo
  /// (none, or beyond the `undo_depth`).
  bool undo()
  {
    if(before_.empty())
      return false;
    internal::replace_mesh(tm_, before_.back());
    before_.pop_back();
    history_.pop_back();
    return true;
  }

  /// The reports of the edits, in order (an undone edit is forgotten).
  const std::vector<Scalar_field_deformation_status>& history() const { return history_; }
  /// The number of edits.
  std::size_t number_of_edits() const { return history_.size(); }
  /// The number of the last edits that `undo()` can undo (at most the `undo_depth`).
  std::size_t number_of_undoable_edits() const { return before_.size(); }
  /// The mesh.
  const TriangleMesh& mesh() const { return tm_; }
  /// The target edge length of every edit.
  double target_edge_length() const { return h_; }

private:
  static constexpr const char* where_ = "Shape_design_3";
  TriangleMesh& tm_;
  double h_ = 1, s_ = 1, c_ = 0, delta_ = 1.5, cfl_ = 0.25, max_dt_ = 0;
  unsigned iterations_ = 10000, smoothing_ = 1;
  bool semi_ = true, topology_ = true;
  std::size_t depth_ = 16;
  std::vector<Scalar_field_deformation_status> history_;
  std::deque<TriangleMesh> before_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
