// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_POINT_SET_FIELD_3_H
#define CGAL_DEFORMABLE_SURFACE_POINT_SET_FIELD_3_H

/// \file point_set_field_3.h
/// `Point_set_field_3`: an unorganized point set as the data that drives a deformable model.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_iso_box.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/Kernel/global_functions_3.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields

  A local tangent plane of a point set: the centroid of the `k` nearest data points of a query
  and the unit eigenvector of the smallest eigenvalue of their covariance matrix (principal
  component analysis, as in \cgalCite{duan2004active}, section 5.1).

  The normal is not oriented: its sign is arbitrary (but deterministic).
*/
template <class GeomTraits>
struct Tangent_plane_3
{
  /// The centroid of the neighbours.
  typename GeomTraits::Point_3 centroid;
  /// The unit normal of the plane (unoriented); the null vector when the neighbours are all equal.
  typename GeomTraits::Vector_3 normal;
  /// The eigenvalues of the covariance matrix (divided by the number of neighbours), in
  /// increasing order: `eigenvalues[0]` is the variance along the normal.
  double eigenvalues[3] = {0, 0, 0};
};

/*!
  \ingroup PkgDeformableSurfaceFields

  An unorganized point set (with optional normals) prepared for the local queries of the
  deformable models that grow over it: nearest neighbours through a CGAL kd-tree, local tangent
  planes by principal component analysis of the `k` nearest points, projection onto the local
  surface, the distances a moving front needs, and per-point "visited" marks.

  The field copies the points (and normals), so the input range may go away after construction.
  After construction every const member function may be called from several threads at once;
  the visited marks are atomic.

  \tparam GeomTraits a model of `Kernel` (`Search_traits_3<GeomTraits>` must be valid).
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`: how the tree is built and how the batched queries
  (`tangent_planes()`, `mark_visited_near()`) run. Results do not depend on it.
*/
template <class GeomTraits, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Point_set_field_3
{
public:
  /// \name Types
  /// @{

  using Geom_traits = GeomTraits; ///< the geometric traits (kernel)
  using Concurrency_tag = ConcurrencyTag; ///< how the batched queries run
  using FT = typename GeomTraits::FT; ///< the number type
  using Point_3 = typename GeomTraits::Point_3; ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  using Tangent_plane = Tangent_plane_3<GeomTraits>; ///< a local tangent plane
  /// The index of a data point, in input order.
  using size_type = std::size_t;
  /// @}

private:
  using Point_pmap = CGAL::Pointer_property_map<Point_3>;
  using Base_traits = CGAL::Search_traits_3<GeomTraits>;
  using Traits = CGAL::Search_traits_adapter<std::size_t, typename Point_pmap::const_type, Base_traits>;
  using Distance =
    CGAL::Distance_adapter<std::size_t, typename Point_pmap::const_type, CGAL::Euclidean_distance<Base_traits> >;
  using Splitter = CGAL::Sliding_midpoint<Traits>;
  using Tree = CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true>;
  using Knn = CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree>;
  using Box = CGAL::Fuzzy_iso_box<Traits>;

public:
  /// \name Construction
  /// @{

  /*!
    Builds the field from `points`.

    \tparam PointRange a model of `ConstRange` whose value type is the key type of the point map.
    \tparam NamedParameters a sequence of named parameters.

    \param points the data points; at least one.
    \param np an optional sequence of named parameters among the ones listed below.

    \cgalNamedParamsBegin
      \cgalParamNBegin{point_map}
        \cgalParamDescription{a property map associating points to the elements of `points`}
        \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Point_3`}
        \cgalParamDefault{`CGAL::Identity_property_map<Point_3>`}
      \cgalParamNEnd
      \cgalParamNBegin{normal_map}
        \cgalParamDescription{a property map associating normals to the elements of `points`}
        \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Vector_3`}
        \cgalParamDefault{none: `has_normals()` is `false`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_neighbors}
        \cgalParamDescription{the number `k` of nearest points of a local tangent plane}
        \cgalParamType{`std::size_t`}
        \cgalParamDefault{5, as in the 2.5D active contour paper}
        \cgalParamExtra{must be at least 3; it is capped to the number of points}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `points` is empty, a coordinate is not finite, or
    `number_of_neighbors` is below 3.
  */
  template <class PointRange, class NamedParameters = parameters::Default_named_parameters>
  explicit Point_set_field_3(const PointRange& points,
                             const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    using CGAL_NP = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
    const auto point_map = CGAL_NP::get_const_point_map(points, np);
    const std::size_t k =
      choose_parameter(get_parameter(np, internal_np::number_of_neighbors), std::size_t(5));
    constexpr const char* where = "Point_set_field_3";
    if(k < 3)
      internal::throw_invalid_argument(where, "parameter 'number_of_neighbors' must be at least 3");

    const std::size_t n = static_cast<std::size_t>(std::distance(std::begin(points), std::end(points)));
    if(n == 0)
      internal::throw_invalid_argument(where, "the point range is empty");
    std::vector<Point_3> input_points;
    input_points.reserve(n);
    for(const auto& item : points) {
      const Point_3& p = get(point_map, item);
      if(!internal::is_finite_point_3(p))
        internal::throw_invalid_argument(where, "point " + std::to_string(input_points.size()) +
                                                  " has a coordinate that is not finite");
      input_points.push_back(p);
    }
    if constexpr(CGAL_NP::has_normal_map()) {
      const auto normal_map = CGAL_NP::get_normal_map(points, np);
      normals_.reserve(n);
      for(const auto& item : points)
        normals_.push_back(get(normal_map, item));
    }
    k_ = (std::min)(k, n);
    visited_.reset(new std::atomic<std::uint8_t>[n]);
    for(std::size_t i = 0; i < n; ++i)
      visited_[i].store(0, std::memory_order_relaxed);

    // The tree holds the points in Hilbert order, so that a query and its neighbours, and
    // consecutive queries of a batch, touch nearby memory; the public indices stay the input's.
    input_of_.resize(n);
    std::iota(input_of_.begin(), input_of_.end(), std::size_t(0));
    using Sort_traits = CGAL::Spatial_sort_traits_adapter_3<GeomTraits, Const_point_pmap>;
    CGAL::hilbert_sort<ConcurrencyTag>(input_of_.begin(), input_of_.end(),
                                       Sort_traits(Const_point_pmap(input_points.data())));
    points_.resize(n);
    rank_of_.resize(n);
    for(std::size_t j = 0; j < n; ++j) {
      points_[j] = input_points[input_of_[j]];
      rank_of_[input_of_[j]] = j;
    }
    std::vector<std::size_t> slots(n);
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    tree_.reset(new Tree(slots.begin(), slots.end(), Splitter(), traits()));
    tree_->template build<ConcurrencyTag>();
  }

  /// Moves the field (it cannot be copied: it owns a kd-tree and atomic marks).
  Point_set_field_3(Point_set_field_3&&) = default;
  /// Moves the field.
  Point_set_field_3& operator=(Point_set_field_3&&) = default;
  /// @}

  /// \name Data
  /// @{

  /// The number of data points.
  size_type size() const { return points_.size(); }
  /// The data point of index `i`.
  const Point_3& point(size_type i) const { return points_[rank_of_[i]]; }
  /// Whether a `normal_map` was given.
  bool has_normals() const { return !normals_.empty(); }
  /// The input normal of point `i`. \pre `has_normals()`
  const Vector_3& normal(size_type i) const { return normals_[i]; }
  /// The default number of neighbours `k` of the local estimates.
  std::size_t number_of_neighbors() const { return k_; }
  /// @}

  /// \name Nearest neighbours
  /// @{

  /// Writes the indices of the `k` data points nearest to `q` to `out`, nearest first, and
  /// returns the iterator past the last. A data point at `q` is its own nearest neighbour.
  template <class OutputIterator>
  OutputIterator nearest_neighbors(const Point_3& q, std::size_t k, OutputIterator out) const
  {
    if(k == 0)
      return out;
    Knn search(*tree_, q, static_cast<unsigned int>((std::min)(k, size())), FT(0), true, distance());
    for(auto it = search.begin(); it != search.end(); ++it)
      *out++ = input_of_[it->first];
    return out;
  }

  /// The index of the data point nearest to `q`.
  size_type nearest_point(const Point_3& q) const
  {
    Knn search(*tree_, q, 1, FT(0), true, distance());
    return input_of_[search.begin()->first];
  }

  /// Writes the indices of the data points in the axis-aligned box `[lo, hi]` to `out`.
  template <class OutputIterator>
  OutputIterator points_in_box(const Point_3& lo, const Point_3& hi, OutputIterator out) const
  {
    std::vector<std::size_t> slots;
    slots_in_box(lo, hi, slots);
    for(std::size_t j : slots)
      *out++ = input_of_[j];
    return out;
  }
  /// @}

  /// \name Local surface
  /// @{

  /// The tangent plane of the `number_of_neighbors()` data points nearest to `q`.
  Tangent_plane tangent_plane(const Point_3& q) const { return tangent_plane(q, k_); }

  /// The tangent plane of the `k` data points nearest to `q` (`k` is capped to `size()`).
  /// \throws std::invalid_argument if `k` is 0.
  Tangent_plane tangent_plane(const Point_3& q, std::size_t k) const
  {
    if(k == 0)
      internal::throw_invalid_argument("Point_set_field_3::tangent_plane", "parameter 'k' must be at least 1");
    k = (std::min)(k, size());
    Knn search(*tree_, q, static_cast<unsigned int>(k), FT(0), true, distance());
    return fit_plane(search);
  }

  /// The tangent plane at data point `i` (from its `number_of_neighbors()` nearest points, itself included).
  Tangent_plane tangent_plane_at(size_type i) const { return tangent_plane(point(i), k_); }

  /// The orthogonal projection of `q` onto its local tangent plane (`q` when the plane has no normal).
  Point_3 project(const Point_3& q) const { return project(q, tangent_plane(q)); }

  /// The orthogonal projection of `q` onto `plane`.
  static Point_3 project(const Point_3& q, const Tangent_plane& plane)
  {
    const Vector_3 d = q - plane.centroid;
    return q - (d * plane.normal) * plane.normal;
  }

  /*!
    The projection of `q` onto the local surface of order 2: the height field `z = f(x, y)`, a
    quadratic polynomial fitted by least squares to the `number_of_neighbors()` nearest points in the
    frame of their tangent plane (an osculating jet, as in Cazals and Pouget), evaluated above the
    footprint of `q` on the plane. On a curved surface it removes the bias of the plane, whose
    centroid lies inside the curvature by about `r^2 / 2R` (`r` the neighbourhood radius); it falls
    back to `project()` with fewer than 6 neighbours, when the neighbours do not span the plane, or
    when their variance along the normal exceeds 2% of the in-plane one (a crease or a corner).
  */
  Point_3 project_onto_quadric(const Point_3& q) const
  {
    const std::size_t k = (std::min)(k_, size());
    Knn search(*tree_, q, static_cast<unsigned int>(k), FT(0), true, distance());
    const Tangent_plane plane = fit_plane(search);
    // at a crease or a corner (a large normal variance) a smooth quadric rounds the feature off
    // and the plane is the safer estimate
    if(k < 6 || plane.normal == CGAL::NULL_VECTOR ||
       plane.eigenvalues[0] > 0.02 * (plane.eigenvalues[1] + plane.eigenvalues[2]))
      return project(q, plane);
    // an orthonormal frame (u, v, n) at the centroid
    const Eigen::Vector3d n(CGAL::to_double(plane.normal.x()), CGAL::to_double(plane.normal.y()),
                            CGAL::to_double(plane.normal.z()));
    const Eigen::Vector3d u = (std::abs(n.x()) < 0.9 ? n.cross(Eigen::Vector3d::UnitX()) : n.cross(Eigen::Vector3d::UnitY())).normalized();
    const Eigen::Vector3d v = n.cross(u);
    const Eigen::Vector3d c(CGAL::to_double(plane.centroid.x()), CGAL::to_double(plane.centroid.y()),
                            CGAL::to_double(plane.centroid.z()));
    auto local = [&](const Point_3& p) {
      const Eigen::Vector3d d = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())) - c;
      return Eigen::Vector3d(d.dot(u), d.dot(v), d.dot(n));
    };
    double scale = 0;
    for(auto it = search.begin(); it != search.end(); ++it) {
      const Eigen::Vector3d l = local(points_[it->first]);
      scale = (std::max)({scale, std::abs(l.x()), std::abs(l.y())});
    }
    if(!(scale > 0))
      return project(q, plane);
    auto basis = [&](double x, double y) {
      x /= scale;
      y /= scale;
      Eigen::Matrix<double, 6, 1> phi;
      phi << 1, x, y, x * x, x * y, y * y;
      return phi;
    };
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for(auto it = search.begin(); it != search.end(); ++it) {
      const Eigen::Vector3d l = local(points_[it->first]);
      const Eigen::Matrix<double, 6, 1> phi = basis(l.x(), l.y());
      A.noalias() += phi * phi.transpose();
      b.noalias() += phi * l.z();
    }
    const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 6> > qr(A);
    if(qr.rank() < 6)
      return project(q, plane);
    const Eigen::Matrix<double, 6, 1> coefficients = qr.solve(b);
    const Eigen::Vector3d lq = local(q);
    const double z = basis(lq.x(), lq.y()).dot(coefficients);
    // far outside the neighbourhood the polynomial means nothing
    if(!std::isfinite(z) || std::abs(z) > scale || std::abs(lq.x()) > 2 * scale || std::abs(lq.y()) > 2 * scale)
      return project(q, plane);
    const Eigen::Vector3d out = c + lq.x() * u + lq.y() * v + z * n;
    return Point_3(out.x(), out.y(), out.z());
  }

  /// The distance from `q` to its local tangent plane: the distance to the local surface.
  FT distance_to_surface(const Point_3& q) const
  {
    const Tangent_plane plane = tangent_plane(q);
    return CGAL::abs((q - plane.centroid) * plane.normal);
  }

  /// The distance from `q` to the centroid of its `number_of_neighbors()` nearest data points.
  /// Far from the data, or past the border of an open sampled surface, it is much larger than
  /// the local spacing (the open-border test of the 2.5D active contour).
  FT distance_to_centroid(const Point_3& q) const
  {
    return CGAL::approximate_sqrt(GeomTraits().compute_squared_distance_3_object()(q, tangent_plane(q).centroid));
  }

  /// The average spacing of the data exactly as `CGAL::compute_average_spacing(points, k)`
  /// computes it: for every data point, the mean of its distances to its `k + 1` nearest data
  /// points (itself among them, at distance 0), averaged over all points.
  FT average_spacing(std::size_t k = 6) const
  {
    const std::size_t n = size();
    if(n < 2)
      return FT(0);
    k = (std::min)(k + 1, n);
    std::vector<double> means(n);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
      Knn search(*tree_, points_[i], static_cast<unsigned int>(k), FT(0), true, distance());
      double s = 0;
      for(auto it = search.begin(); it != search.end(); ++it)
        s += CGAL::sqrt(CGAL::to_double(it->second));
      means[i] = s / double(k); // in tree order: the sum below is the same for every tag
    });
    double total = 0;
    for(double m : means)
      total += m;
    return FT(total / double(n));
  }
  /// @}

  /// \name Batched queries (parallel under `ConcurrencyTag`)
  /// @{

  /// The tangent plane at every data point, in input order.
  std::vector<Tangent_plane> tangent_planes() const
  {
    std::vector<Tangent_plane> out(size());
    internal::parallel_for<ConcurrencyTag>(size(), [&](std::size_t j) { out[input_of_[j]] = tangent_plane(points_[j], k_); });
    return out;
  }

  /// The tangent plane of every query point of `queries` (a random-access range of `Point_3`), in order.
  template <class QueryRange>
  std::vector<Tangent_plane> tangent_planes(const QueryRange& queries) const
  {
    const std::size_t n = static_cast<std::size_t>(std::distance(std::begin(queries), std::end(queries)));
    std::vector<Tangent_plane> out(n);
    const auto first = std::begin(queries);
    internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { out[i] = tangent_plane(*(first + i)); });
    return out;
  }
  /// @}

  /// \name Seeds
  /// @{

  /*!
    A seed triangle around data point `first`, as the 2.5D active contour places it (section 2.1):
    `first`, its nearest unvisited data point `second`, and the unvisited data point nearest to their
    midpoint that is not collinear with them (the triangle's smallest angle above 1 degree), all
    three distinct. Returns `false` when no such triangle exists among the `max_candidates`
    nearest points (then `out` is unchanged).
    \throws std::invalid_argument if `first` is not the index of a data point.
  */
  bool seed_triangle(size_type first, std::array<size_type, 3>& out, std::size_t max_candidates = 64) const
  {
    if(first >= size())
      internal::throw_invalid_argument("Point_set_field_3::seed_triangle", "parameter 'first' is not the index of a data point");
    const std::size_t m = (std::min)(max_candidates, size());
    std::vector<size_type> near;
    nearest_neighbors(point(first), m, std::back_inserter(near));
    size_type second = first;
    bool found = false;
    for(size_type i : near)
      if(i != first && !is_visited(i) && point(i) != point(first)) {
        second = i;
        found = true;
        break;
      }
    if(!found)
      return false;
    const Point_3 mid = CGAL::midpoint(point(first), point(second));
    near.clear();
    nearest_neighbors(mid, m, std::back_inserter(near));
    const double min_sin = std::sin(CGAL_PI / 180);
    for(size_type i : near) {
      if(i == first || i == second || is_visited(i))
        continue;
      const Vector_3 a = point(second) - point(first), b = point(i) - point(first), c = point(i) - point(second);
      const double la = std::sqrt(CGAL::to_double(a.squared_length())), lb = std::sqrt(CGAL::to_double(b.squared_length())),
                   lc = std::sqrt(CGAL::to_double(c.squared_length()));
      if(la == 0 || lb == 0 || lc == 0)
        continue;
      const double twice_area = std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length()));
      // sin of the smallest angle: opposite the shortest side
      const double lmax = (std::max)({la, lb, lc});
      if(twice_area / (la * lb * lc / lmax) < min_sin)
        continue;
      out = {first, second, i};
      return true;
    }
    return false;
  }
  /// @}

  /// \name Visited marks
  /// A moving front marks the data points it has flowed over; a model stops when every point is visited.
  /// @{

  /// Whether point `i` is marked visited.
  bool is_visited(size_type i) const { return visited_[i].load(std::memory_order_relaxed) != 0; }
  /// Marks (or unmarks) point `i`.
  void set_visited(size_type i, bool visited = true)
  {
    const bool was = visited_[i].exchange(visited ? 1 : 0, std::memory_order_relaxed) != 0;
    if(was != visited)
      visited_count_ = visited ? visited_count_ + 1 : visited_count_ - 1;
  }
  /// Unmarks every point.
  void reset_visited()
  {
    for(std::size_t i = 0; i < size(); ++i)
      visited_[i].store(0, std::memory_order_relaxed);
    visited_count_ = 0;
  }
  /// The number of visited points (kept up to date by the marks: constant time).
  std::size_t number_of_visited() const { return visited_count_; }

  /*!
    Marks visited every data point within distance `d` of a face of `faces` (triangles of `tm`)
    and returns the number of points newly marked. Costs a range query per face, so a growing
    front passes only its new or moved faces.

    \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::%face_descriptor`.
    \tparam TriangleMesh a model of `FaceGraph` with triangle faces.

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{a property map associating points to the vertices of `tm`}
        \cgalParamType{a model of `ReadablePropertyMap` with value type `Point_3`}
        \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `d` is negative or not finite.
  */
  template <class FaceRange, class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
  std::size_t mark_visited_near(const FaceRange& faces, const TriangleMesh& tm, const FT& d,
                                const NamedParameters& np = parameters::default_values())
  {
    internal::check_non_negative(d, "Point_set_field_3::mark_visited_near", "d");
    using parameters::choose_parameter;
    using parameters::get_parameter;
    using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, tm));
    // faces that lie close together share one box query: a tree walk per group of faces instead of
    // one per face, with the same points marked. The groups are the faces whose centroids fall in
    // one cell of a grid twice as fine as the largest face (at most 8 faces a group)
    using Triangle_3 = typename GeomTraits::Triangle_3;
    struct Group
    {
      CGAL::Bbox_3 box;
      std::size_t begin, end; // in triangles
    };
    std::vector<Triangle_3> triangles;
    for(face_descriptor f : faces) {
      const auto h = halfedge(f, tm);
      triangles.emplace_back(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
    }
    double cell = 0;
    for(const Triangle_3& t : triangles) {
      const CGAL::Bbox_3 b = t.bbox();
      cell = (std::max)({cell, b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
    }
    std::vector<std::pair<std::array<std::int64_t, 3>, std::size_t> > keyed;
    keyed.reserve(triangles.size());
    for(std::size_t i = 0; i < triangles.size(); ++i) {
      const Point_3 c = CGAL::centroid(triangles[i].vertex(0), triangles[i].vertex(1), triangles[i].vertex(2));
      auto key = [&](const FT& x) { return cell > 0 ? static_cast<std::int64_t>(std::floor(CGAL::to_double(x) / (2 * cell))) : 0; };
      keyed.push_back({{key(c.x()), key(c.y()), key(c.z())}, i});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<Triangle_3> grouped;
    grouped.reserve(triangles.size());
    std::vector<Group> groups;
    constexpr std::size_t max_group = 8;
    for(std::size_t i = 0; i < keyed.size(); ++i) {
      const Triangle_3& t = triangles[keyed[i].second];
      if(i > 0 && keyed[i].first == keyed[i - 1].first && groups.back().end - groups.back().begin < max_group) {
        groups.back().box += t.bbox();
        ++groups.back().end;
      } else
        groups.push_back(Group{t.bbox(), grouped.size(), grouped.size() + 1});
      grouped.push_back(t);
    }
    std::vector<CGAL::Bbox_3> boxes;
    boxes.reserve(grouped.size());
    for(const Triangle_3& t : grouped)
      boxes.push_back(t.bbox());
    const FT d2 = d * d;
    const double dd = CGAL::to_double(d);
    const auto squared_distance = GeomTraits().compute_squared_distance_3_object();
    std::atomic<std::size_t> newly{0};
    internal::parallel_for<ConcurrencyTag>(groups.size(), [&](std::size_t gi) {
      const Group& g = groups[gi];
      const Point_3 lo(g.box.xmin() - dd, g.box.ymin() - dd, g.box.zmin() - dd);
      const Point_3 hi(g.box.xmax() + dd, g.box.ymax() + dd, g.box.zmax() + dd);
      thread_local std::vector<std::size_t> slots; // one buffer per thread, not one allocation per group
      slots.clear();
      slots_in_box(lo, hi, slots);
      std::size_t local = 0;
      for(std::size_t j : slots) {
        const std::size_t i = input_of_[j];
        if(is_visited(i))
          continue;
        const Point_3& p = points_[j];
        const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y()), pz = CGAL::to_double(p.z());
        for(std::size_t ti = g.begin; ti < g.end; ++ti) {
          const CGAL::Bbox_3& b = boxes[ti]; // (the exact distance only where the box is near)
          if(px < b.xmin() - dd || px > b.xmax() + dd || py < b.ymin() - dd || py > b.ymax() + dd || pz < b.zmin() - dd ||
             pz > b.zmax() + dd)
            continue;
          if(squared_distance(p, grouped[ti]) <= d2) {
            std::uint8_t expected = 0;
            if(visited_[i].compare_exchange_strong(expected, 1, std::memory_order_relaxed))
              ++local;
            break;
          }
        }
      }
      newly.fetch_add(local, std::memory_order_relaxed);
    });
    visited_count_ += newly.load();
    return newly.load();
  }

  /// Marks visited every data point within distance `d` of `tm` (all its faces); see the face-range overload.
  template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
  std::size_t mark_visited_near(const TriangleMesh& tm, const FT& d,
                                const NamedParameters& np = parameters::default_values())
  {
    return mark_visited_near(faces(tm), tm, d, np);
  }
  /// @}

private:
  using Const_point_pmap = typename Point_pmap::const_type;
  void slots_in_box(const Point_3& lo, const Point_3& hi, std::vector<std::size_t>& slots) const
  {
    Box box(lo, hi, FT(0), traits());
    tree_->search(std::back_inserter(slots), box);
  }
  Traits traits() const { return Traits(Const_point_pmap(points_.data())); }
  Distance distance() const { return Distance(Const_point_pmap(points_.data())); }

  Tangent_plane fit_plane(const Knn& search) const
  {
    // Two passes, centred on the centroid: exact for coplanar points, well conditioned far from the origin.
    double cx = 0, cy = 0, cz = 0;
    std::size_t m = 0;
    for(auto it = search.begin(); it != search.end(); ++it, ++m) {
      const Point_3& p = points_[it->first];
      cx += CGAL::to_double(p.x());
      cy += CGAL::to_double(p.y());
      cz += CGAL::to_double(p.z());
    }
    Tangent_plane plane;
    if(m == 0)
      return plane;
    cx /= double(m);
    cy /= double(m);
    cz /= double(m);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(auto it = search.begin(); it != search.end(); ++it) {
      const Point_3& p = points_[it->first];
      const Eigen::Vector3d v(CGAL::to_double(p.x()) - cx, CGAL::to_double(p.y()) - cy,
                              CGAL::to_double(p.z()) - cz);
      cov.noalias() += v * v.transpose();
    }
    cov /= double(m);
    plane.centroid = Point_3(cx, cy, cz);
    if(cov.isZero(0)) {
      plane.normal = CGAL::NULL_VECTOR;
      return plane;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(cov);
    Eigen::Vector3d nrm = solver.eigenvectors().col(0);
    // A near-degenerate spectrum can defeat the closed form; fall back to the iterative solver.
    if(!nrm.allFinite() || std::abs(nrm.norm() - 1) > 1e-6) {
      solver.compute(cov);
      nrm = solver.eigenvectors().col(0);
    }
    nrm.normalize();
    for(int i = 0; i < 3; ++i)
      plane.eigenvalues[i] = solver.eigenvalues()(i);
    plane.normal = Vector_3(nrm.x(), nrm.y(), nrm.z());
    return plane;
  }

  std::vector<Point_3> points_;          // in tree (Hilbert) order
  std::vector<std::size_t> input_of_;    // tree slot -> input index
  std::vector<std::size_t> rank_of_;     // input index -> tree slot
  std::vector<Vector_3> normals_;        // in input order
  std::size_t k_ = 5;
  std::unique_ptr<std::atomic<std::uint8_t>[]> visited_;
  std::size_t visited_count_ = 0;        // the points marked in visited_
  std::unique_ptr<Tree> tree_;
};

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  The unsigned distance to the points of a `Point_set_field_3`, `d(p) = min_i |p - p_i|`, with the
  gradient `(p - p_nearest) / d(p)` (the null vector at a data point): the data term of Zhao, Osher
  and Fedkiw's implicit reconstruction from unorganized points. As the stopping field of
  `Weighted_minimal_surface_speed` with `v = 0`, it moves a front by `F = d H - grad d . n`, the
  gradient flow of the surface energy `int d ds`, so a level set around the points shrinks onto them.

  It keeps a reference to the point-set field, which must outlive it.
*/
template <class GeomTraits, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Point_set_distance_field_3
{
public:
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  using Field = Point_set_field_3<GeomTraits, ConcurrencyTag>; ///< the point-set field

  /// The distance to the points of `field`.
  explicit Point_set_distance_field_3(const Field& field) : field_(&field) {}

  /// The distance from `p` to the nearest data point.
  FT value(const Point_3& p) const
  {
    return FT(std::sqrt(CGAL::to_double((p - field_->point(field_->nearest_point(p))).squared_length())));
  }
  /// The unit vector from the nearest data point to `p` (the null vector at a data point).
  Vector_3 gradient(const Point_3& p) const
  {
    const Vector_3 v = p - field_->point(field_->nearest_point(p));
    const double d = std::sqrt(CGAL::to_double(v.squared_length()));
    return d > 0 ? v / FT(d) : Vector_3(CGAL::NULL_VECTOR);
  }

private:
  const Field* field_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
