// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_DYNAMIC_SUBDIVISION_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_DYNAMIC_SUBDIVISION_SURFACE_H

/// \file dynamic_subdivision_surface.h
/// The dynamic subdivision surface (Qin, Mandal, Vemuri): `Dynamic_subdivision_surface_3`.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/lagrangian_system.h>
#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Loop's weights: the vertex weight beta(n) of a valence-n interior vertex, and the limit mask
// (v + sum of the neighbours / omega) with omega = 3 / (8 beta)
inline double loop_beta(std::size_t n)
{
  const double c = 0.375 + 0.25 * std::cos(2 * CGAL_PI / double(n));
  return (0.625 - c * c) / double(n);
}

// One triangle mesh level as an indexed triangle set with its edges; the sparse matrices of one
// Loop step (the new points from the old) and of the limit positions.
struct Loop_level
{
  std::size_t n = 0; // points
  std::vector<std::array<std::size_t, 3> > faces;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edges; // (a < b) -> opposite corners
  std::vector<std::vector<std::size_t> > neighbours, border_neighbours;

  void build(const char* where)
  {
    edges.clear();
    for(const auto& f : faces)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)], c = f[std::size_t((k + 2) % 3)];
        edges[{(std::min)(a, b), (std::max)(a, b)}].push_back(c);
      }
    neighbours.assign(n, {});
    border_neighbours.assign(n, {});
    for(const auto& [e, opposite] : edges) {
      if(opposite.size() > 2)
        throw_invalid_argument(where, "the control mesh is not manifold (an edge has " + std::to_string(opposite.size()) + " faces)");
      neighbours[e.first].push_back(e.second);
      neighbours[e.second].push_back(e.first);
      if(opposite.size() == 1) {
        border_neighbours[e.first].push_back(e.second);
        border_neighbours[e.second].push_back(e.first);
      }
    }
  }

  // the rule of an old point: interior (beta), border (3/4, 1/8, 1/8), or a corner (a non-manifold border vertex: kept)
  template <class Add>
  void vertex_rule(std::size_t v, bool limit, Add add) const
  {
    const auto& border = border_neighbours[v];
    if(border.empty()) {
      const std::size_t k = neighbours[v].size();
      const double beta = loop_beta(k);
      const double w = limit ? 1 / (3 / (8 * beta) + double(k)) : beta;
      add(v, 1 - double(k) * w);
      for(std::size_t u : neighbours[v])
        add(u, w);
    } else if(border.size() == 2) {
      const double w = limit ? 1. / 6 : 1. / 8;
      add(v, 1 - 2 * w);
      add(border[0], w);
      add(border[1], w);
    } else {
      add(v, 1.);
    }
  }

  // S (the next level's points from these) and the next level's faces
  Sparse subdivide(Loop_level& next) const
  {
    std::vector<Eigen::Triplet<double> > t;
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_point;
    std::size_t m = n;
    for(const auto& [e, opposite] : edges) {
      edge_point[e] = m;
      if(opposite.size() == 2) {
        t.emplace_back(Eigen::Index(m), Eigen::Index(e.first), 0.375);
        t.emplace_back(Eigen::Index(m), Eigen::Index(e.second), 0.375);
        t.emplace_back(Eigen::Index(m), Eigen::Index(opposite[0]), 0.125);
        t.emplace_back(Eigen::Index(m), Eigen::Index(opposite[1]), 0.125);
      } else {
        t.emplace_back(Eigen::Index(m), Eigen::Index(e.first), 0.5);
        t.emplace_back(Eigen::Index(m), Eigen::Index(e.second), 0.5);
      }
      ++m;
    }
    for(std::size_t v = 0; v < n; ++v)
      vertex_rule(v, false, [&](std::size_t u, double w) { t.emplace_back(Eigen::Index(v), Eigen::Index(u), w); });
    Sparse s{Eigen::Index(m), Eigen::Index(n)};
    s.setFromTriplets(t.begin(), t.end());
    next.n = m;
    next.faces.clear();
    auto mid = [&](std::size_t a, std::size_t b) { return edge_point.at({(std::min)(a, b), (std::max)(a, b)}); };
    for(const auto& f : faces) {
      const std::size_t a = f[0], b = f[1], c = f[2], ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.faces.push_back({a, ab, ca});
      next.faces.push_back({ab, b, bc});
      next.faces.push_back({ca, bc, c});
      next.faces.push_back({ab, bc, ca});
    }
    return s;
  }

  Sparse limit() const
  {
    std::vector<Eigen::Triplet<double> > t;
    for(std::size_t v = 0; v < n; ++v)
      vertex_rule(v, true, [&](std::size_t u, double w) { t.emplace_back(Eigen::Index(v), Eigen::Index(u), w); });
    Sparse l{Eigen::Index(n), Eigen::Index(n)};
    l.setFromTriplets(t.begin(), t.end());
    return l;
  }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceDynamics

  The dynamic subdivision surface (Qin, Mandal and Vemuri, "Dynamic Catmull-Clark subdivision
  surfaces", 1998, here on Loop's scheme; the survey's "dynamic subdivision surface"): the control
  points `p` of a Loop subdivision surface are the generalized coordinates of a Lagrangian model.
  The smooth limit surface is sampled at the vertices of the control mesh subdivided
  `number_of_subdivision_levels` times, pushed to their limit positions: `s = J p`, `J` the
  (sparse) product of the Loop steps and of Loop's limit masks (interior vertex of valence `n`:
  `(omega v + sum of its neighbours) / (omega + n)`, `omega = 3 / (8 beta_n)`,
  `beta_n = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n`; border vertex: the cubic B-spline's
  `(v_prev + 4 v + v_next) / 6`). The motion `s_t = J p_t` gives the equations
  `M p_tt + D p_t + K (p - p0) = f_p` with `M = J^T M_s J`, `D = gamma M`, `K = J^T K_s J`
  (`M_s`, `K_s` the lumped mass and the membrane and thin-plate stiffness of the limit mesh at
  rest, as in `Lagrangian_dynamics_3`), and the generalized forces `f_p = J^T f_s` of the forces
  applied on the limit surface: loads on limit points, a force field per unit area, springs from
  limit points to anchors (`k |J_i p - a|^2`). So a user pulls on the smooth surface and the
  control points move.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces (the control mesh, closed or with borders).
  \tparam VertexPointMap a model of `ReadWritePropertyMap` from vertices to `Point_3`.
*/
template <class TriangleMesh,
          class VertexPointMap = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>
class Dynamic_subdivision_surface_3 : private internal::Lagrangian_model
{
public:
  /// \name Types
  /// @{
  using Triangle_mesh = TriangleMesh; ///< the control mesh type
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor; ///< a control vertex
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type; ///< the point type
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;          ///< the kernel
  using Vector_3 = typename Geom_traits::Vector_3;                             ///< the vector type
  /// A force field `F(s, v)` per unit area of the limit surface at `s` with velocity `v`.
  using Force_field = std::function<Vector_3(const Point_3&, const Vector_3&)>;
  /// @}

  /*!
    The dynamic surface of the control mesh `control` (kept by reference: `step()` moves its vertices).

    \cgalNamedParamsBegin
      \cgalParamNBegin{number_of_subdivision_levels}
        \cgalParamDescription{the Loop steps before the limit masks (1 to 5)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{2}
      \cgalParamNEnd
      \cgalParamExtra{`vertex_point_map`, `vertex_is_constrained_map` (fixed control points), `mass`,
        `viscosity`, `tension_weight`, `rigidity_weight`, `laplacian_weights`, `time_integration`,
        `time_step`, `number_of_iterations`, `convergence_tolerance` (the largest speed of a control
        point): as for `Lagrangian_dynamics_3`}
    \cgalNamedParamsEnd

    \throws std::invalid_argument when `control` is empty, has a face that is not a triangle, is
    not manifold, has a non-finite coordinate or a degenerate limit face, or a parameter is out of
    range (`control` is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Dynamic_subdivision_surface_3(TriangleMesh& control, const NamedParameters& np = parameters::default_values())
    : vpm_(parameters::choose_parameter(parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_property_map(CGAL::vertex_point, control)))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    levels_ = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_subdivision_levels), 2u));
    if(levels_ < 1 || levels_ > 5)
      internal::throw_invalid_argument(where_, "parameter 'number_of_subdivision_levels' must be between 1 and 5");
    read_parameters(np, where_);

    internal::Loop_level level;
    internal::read_triangle_mesh(control, vpm_, np, verts_, index_, p0_, level.faces, fixed_, where_);
    level.n = verts_.size();
    // J = limit * S_k ... S_1
    level.build(where_);
    internal::Sparse j = internal::identity_scaled(Eigen::VectorXd::Ones(Eigen::Index(level.n)));
    for(unsigned l = 0; l < levels_; ++l) {
      internal::Loop_level next;
      const internal::Sparse s = level.subdivide(next);
      j = internal::Sparse(s * j);
      level = std::move(next);
      level.build(where_);
    }
    j_ = internal::Sparse(level.limit() * j);
    limit_faces_ = level.faces;
    s0_ = j_ * p0_;
    auto laplacian = internal::mesh_laplacian(s0_, limit_faces_, cotangent_, where_);
    area_ = std::move(laplacian.first);
    const internal::Sparse ms = internal::identity_scaled(mu_ * area_);
    ks_ = internal::mesh_stiffness(area_, laplacian.second, cotangent_, w1_, w2_);
    m_ = internal::Sparse(j_.transpose() * ms * j_);

    read_tolerance(np, internal::mean_edge_length(s0_, limit_faces_), where_);
    loads_ = internal::Coords::Zero(j_.rows(), 3);
    assemble();
  }

  /// \name The limit surface
  /// @{

  /// The number of limit points (the vertices of the subdivided mesh).
  std::size_t number_of_limit_points() const { return std::size_t(j_.rows()); }
  /// The limit matrix `J` (limit points x control points): `s = J p`.
  const Eigen::SparseMatrix<double>& limit_matrix() const { return j_; }
  /// The limit points `J p` now.
  std::vector<Point_3> limit_points() const { return to_points(j_ * positions()); }
  /// The index of the limit point nearest to `q` (where a user's tool grabs the surface).
  std::size_t nearest_limit_point(const Point_3& q) const
  {
    const internal::Coords s = j_ * positions();
    const Eigen::RowVector3d x(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    Eigen::Index best = 0;
    (s.rowwise() - x).rowwise().squaredNorm().minCoeff(&best);
    return std::size_t(best);
  }
  /// Writes the limit surface (the subdivided mesh at the limit points) into `out` (cleared first).
  template <class PolygonMesh>
  void limit_mesh(PolygonMesh& out) const
  {
    CGAL::clear(out);
    using V = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
    using P = typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
    const internal::Coords s = j_ * positions();
    auto vpm = get(CGAL::vertex_point, out);
    std::vector<V> v;
    for(Eigen::Index i = 0; i < s.rows(); ++i) {
      v.push_back(add_vertex(out));
      put(vpm, v.back(), P(s(i, 0), s(i, 1), s(i, 2)));
    }
    for(const auto& f : limit_faces_)
      CGAL::Euler::add_face(std::array<V, 3>{v[f[0]], v[f[1]], v[f[2]]}, out);
  }
  /// @}

  /// \name Forces on the limit surface
  /// @{

  /// Sets the load on limit point `i`.
  void set_limit_force(std::size_t i, const Vector_3& f)
  {
    check_limit_index(i);
    const Eigen::RowVector3d r(CGAL::to_double(f.x()), CGAL::to_double(f.y()), CGAL::to_double(f.z()));
    if(!r.allFinite())
      internal::throw_invalid_argument(where_, "the force is not finite");
    loads_.row(Eigen::Index(i)) = r;
  }
  /// Sets the force field per unit area of the limit surface (an empty function removes it).
  void set_force_field(Force_field field) { field_ = std::move(field); }
  /// Adds the spring `k |s_i - a|^2` from limit point `i` to the anchor `a`; returns its index.
  std::size_t add_limit_spring(std::size_t i, const Point_3& a, double k)
  {
    check_limit_index(i);
    if(!internal::is_finite_point_3(a))
      internal::throw_invalid_argument(where_, "the anchor is not finite");
    internal::check_positive(k, where_, "k");
    springs_.push_back({i, Eigen::RowVector3d(CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z())), k});
    assemble();
    return springs_.size() - 1;
  }
  /// Moves the anchor of spring `s`.
  void move_anchor(std::size_t s, const Point_3& a)
  {
    if(s >= springs_.size())
      internal::throw_invalid_argument(where_, "no limit spring " + std::to_string(s));
    if(!internal::is_finite_point_3(a))
      internal::throw_invalid_argument(where_, "the anchor is not finite");
    springs_[s].a = Eigen::RowVector3d(CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z()));
  }
  /// Fixes or frees control vertex `v`.
  void set_fixed(vertex_descriptor v, bool fixed = true)
  {
    const auto it = index_.find(v);
    if(it == index_.end())
      internal::throw_invalid_argument(where_, "the vertex is not one of the control mesh's");
    fixed_[it->second] = fixed;
    system_.set_fixed(fixed_);
  }
  /// @}

  /// \name Evolution
  /// @{

  /// One time step; the control vertices move.
  void step()
  {
    advance(generalized_forces(), where_);
    const internal::Coords p = positions();
    for(std::size_t i = 0; i < verts_.size(); ++i)
      put(vpm_, verts_[i], Point_3(p(Eigen::Index(i), 0), p(Eigen::Index(i), 1), p(Eigen::Index(i), 2)));
  }
  /// Runs `step()` until the control points settle or `number_of_iterations` steps are done.
  template <class Visitor = Default_visitor>
  Lagrangian_dynamics_status run(Visitor&& visitor = Visitor())
  {
    return run_model(visitor, [this] { step(); }, "dynamic subdivision", verts_.size());
  }
  /// The control points of the static solution `K (p - p0) = f_p`, without moving them.
  std::vector<Point_3> static_solution() const
  {
    return to_points(p0_ + system_.static_solution(generalized_forces(), where_));
  }
  /// The status so far.
  Lagrangian_dynamics_status status() const { return current_status(); }
  /// @}

private:
  struct Spring { std::size_t i; Eigen::RowVector3d a; double k; };
  static constexpr const char* where_ = "Dynamic_subdivision_surface_3";

  void check_limit_index(std::size_t i) const
  {
    if(i >= number_of_limit_points())
      internal::throw_invalid_argument(where_, "limit point " + std::to_string(i) + " out of range");
  }
  internal::Coords positions() const { return p0_ + system_.displacement(); }
  std::vector<Point_3> to_points(const internal::Coords& x) const
  {
    std::vector<Point_3> r;
    for(Eigen::Index i = 0; i < x.rows(); ++i)
      r.emplace_back(x(i, 0), x(i, 1), x(i, 2));
    return r;
  }
  void assemble()
  {
    internal::Sparse k = internal::Sparse(j_.transpose() * ks_ * j_);
    for(const Spring& s : springs_) {
      const internal::Sparse row = j_.row(Eigen::Index(s.i));
      k += 2 * s.k * internal::Sparse(row.transpose() * row);
    }
    system_.set_matrices(m_, gamma_ * m_, k);
    system_.set_fixed(fixed_);
  }
  internal::Coords generalized_forces() const
  {
    internal::Coords fs = loads_;
    const internal::Coords s = j_ * positions();
    for(const Spring& sp : springs_)
      fs.row(Eigen::Index(sp.i)) += 2 * sp.k * (sp.a - s0_.row(Eigen::Index(sp.i)));
    if(field_) {
      const internal::Coords vs = j_ * system_.velocity();
      for(Eigen::Index i = 0; i < s.rows(); ++i) {
        const Vector_3 g = field_(Point_3(s(i, 0), s(i, 1), s(i, 2)), Vector_3(vs(i, 0), vs(i, 1), vs(i, 2)));
        const Eigen::RowVector3d gi(CGAL::to_double(g.x()), CGAL::to_double(g.y()), CGAL::to_double(g.z()));
        if(!gi.allFinite())
          throw std::runtime_error(std::string(where_) + ": the force field is not finite at limit point " + std::to_string(i));
        fs.row(i) += area_(i) * gi;
      }
    }
    return j_.transpose() * fs;
  }
  VertexPointMap vpm_;
  std::vector<vertex_descriptor> verts_;
  std::unordered_map<vertex_descriptor, std::size_t> index_;
  std::vector<std::array<std::size_t, 3> > limit_faces_;
  internal::Sparse j_, ks_, m_;
  internal::Coords p0_, s0_, loads_;
  Eigen::VectorXd area_;
  std::vector<bool> fixed_;
  std::vector<Spring> springs_;
  Force_field field_;
  unsigned levels_ = 2;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
