// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_TENSOR_PRODUCT_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_TENSOR_PRODUCT_SURFACE_H

/// \file tensor_product_surface.h
/// B-spline bases and tensor-product surfaces (Bezier, B-spline, NURBS): evaluation and tessellation.

#include <DeformableSurface/internal/checks.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceParametric

  The knot vectors that `B_spline_basis::uniform()` makes for `n` functions of degree `p`.
*/
enum class Knot_vector_type
{
  CLAMPED,  ///< the end knots repeated `p + 1` times, uniform inside: the curve interpolates its end control points (a single span with `n = p + 1` is Bezier)
  OPEN,     ///< uniform knots `0, 1, ..., n + p`, the domain `[p, n]`: the ends are not interpolated
  PERIODIC  ///< uniform knots over `n + p` functions whose last `p` repeat the first `p`: a closed curve
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  The B-spline basis functions `N_i,p` of degree `p` over a non-decreasing knot vector
  `t_0 .. t_{n+p}`, `i = 0 .. n - 1`, by the Cox-de Boor recursion, with their derivatives (the
  algorithm of Piegl and Tiller, "The NURBS Book", A2.3). On its domain `[t_p, t_n]` the functions
  are non-negative and sum to 1.

  A periodic basis (`uniform(p, n, PERIODIC)`) has `n` distinct functions: function `i` of the
  underlying `n + p` functions is function `i mod n`.
*/
class B_spline_basis
{
public:
  /*!
    The basis of degree `degree` over `knots` (`n = knots.size() - degree - 1` functions).
    \throws std::invalid_argument if `degree < 0`, there are fewer than `degree + 1` functions, a
    knot is not finite, the knots decrease, or the domain is empty.
  */
  B_spline_basis(int degree, std::vector<double> knots) : p_(degree), knots_(std::move(knots))
  {
    constexpr const char* where = "B_spline_basis";
    if(degree < 0)
      internal::throw_invalid_argument(where, "the degree must be at least 0 (got " + std::to_string(degree) + ")");
    if(knots_.size() < std::size_t(2 * degree + 2))
      internal::throw_invalid_argument(where, "a basis of degree " + std::to_string(degree) + " needs at least " +
                                                std::to_string(2 * degree + 2) + " knots (got " +
                                                std::to_string(knots_.size()) + ")");
    for(std::size_t i = 0; i < knots_.size(); ++i) {
      if(!std::isfinite(knots_[i]))
        internal::throw_invalid_argument(where, "knot " + std::to_string(i) + " is not finite");
      if(i > 0 && knots_[i] < knots_[i - 1])
        internal::throw_invalid_argument(where, "the knots must not decrease (knot " + std::to_string(i) + ")");
    }
    n_ = knots_.size() - std::size_t(p_) - 1;
    if(!(knots_[n_] > knots_[std::size_t(p_)]))
      internal::throw_invalid_argument(where, "the domain [t_p, t_n] is empty");
    distinct_ = n_;
  }

  /*!
    `n` functions of degree `p` on uniform knots of the given type.
    \throws std::invalid_argument if `p < 0` or `n < p + 1` (`n < p` for a periodic basis, and at least 1 there).
  */
  static B_spline_basis uniform(int p, std::size_t n, Knot_vector_type type)
  {
    if(p < 0)
      internal::throw_invalid_argument("B_spline_basis::uniform", "the degree must be at least 0");
    std::vector<double> t;
    if(type == Knot_vector_type::PERIODIC) {
      if(n < std::size_t(p) || n < 1)
        internal::throw_invalid_argument("B_spline_basis::uniform",
                                         "a periodic basis of degree " + std::to_string(p) + " needs at least " +
                                           std::to_string((std::max)(p, 1)) + " functions");
      for(std::size_t i = 0; i < n + 2 * std::size_t(p) + 1; ++i)
        t.push_back(double(i));
      B_spline_basis b(p, t);
      b.distinct_ = n;
      return b;
    }
    if(n < std::size_t(p) + 1)
      internal::throw_invalid_argument("B_spline_basis::uniform", "a basis of degree " + std::to_string(p) +
                                                                    " needs at least " + std::to_string(p + 1) + " functions");
    if(type == Knot_vector_type::OPEN) {
      for(std::size_t i = 0; i < n + std::size_t(p) + 1; ++i)
        t.push_back(double(i));
    } else {
      const std::size_t inner = n - std::size_t(p); // the number of spans
      for(int i = 0; i < p; ++i)
        t.push_back(0);
      for(std::size_t i = 0; i <= inner; ++i)
        t.push_back(double(i) / double(inner));
      for(int i = 0; i < p; ++i)
        t.push_back(1);
    }
    return B_spline_basis(p, t);
  }

  /// The degree `p`.
  int degree() const { return p_; }
  /// The number of distinct functions (of control points along this direction).
  std::size_t number_of_functions() const { return distinct_; }
  /// Whether the basis is periodic (`uniform(p, n, PERIODIC)`).
  bool is_periodic() const { return distinct_ != n_; }
  /// The knots.
  const std::vector<double>& knots() const { return knots_; }
  /// The domain `[t_p, t_n]` (for a periodic basis, one period).
  std::pair<double, double> domain() const { return {knots_[std::size_t(p_)], knots_[n_]}; }

  /*!
    Evaluates the `p + 1` functions that may be non-zero at `u` (clamped to the domain) and their
    derivatives up to order `derivatives`: `values(k, j)` is the `k`-th derivative of function
    `first + j` (taken modulo `number_of_functions()` for a periodic basis). Returns `first`.
  */
  std::size_t evaluate(double u, int derivatives, Eigen::MatrixXd& values) const
  {
    const auto dom = domain();
    u = std::clamp(u, dom.first, dom.second);
    const std::size_t span = find_span(u);
    const int p = p_;
    const int nd = (std::max)(0, (std::min)(derivatives, p));
    // The NURBS Book, A2.3
    Eigen::MatrixXd ndu(p + 1, p + 1);
    std::vector<double> left(std::size_t(p) + 1), right(std::size_t(p) + 1);
    ndu(0, 0) = 1;
    for(int j = 1; j <= p; ++j) {
      left[std::size_t(j)] = u - knots_[span + 1 - std::size_t(j)];
      right[std::size_t(j)] = knots_[span + std::size_t(j)] - u;
      double saved = 0;
      for(int r = 0; r < j; ++r) {
        ndu(j, r) = right[std::size_t(r) + 1] + left[std::size_t(j - r)];
        const double temp = ndu(r, j - 1) / ndu(j, r);
        ndu(r, j) = saved + right[std::size_t(r) + 1] * temp;
        saved = left[std::size_t(j - r)] * temp;
      }
      ndu(j, j) = saved;
    }
    values = Eigen::MatrixXd::Zero(derivatives + 1, p + 1);
    for(int j = 0; j <= p; ++j)
      values(0, j) = ndu(j, p);
    Eigen::MatrixXd a(2, p + 1);
    for(int r = 0; r <= p; ++r) {
      int s1 = 0, s2 = 1;
      a(0, 0) = 1;
      for(int k = 1; k <= nd; ++k) {
        double d = 0;
        const int rk = r - k, pk = p - k;
        if(r >= k) {
          a(s2, 0) = a(s1, 0) / ndu(pk + 1, rk);
          d = a(s2, 0) * ndu(rk, pk);
        }
        const int j1 = rk >= -1 ? 1 : -rk;
        const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
        for(int j = j1; j <= j2; ++j) {
          a(s2, j) = (a(s1, j) - a(s1, j - 1)) / ndu(pk + 1, rk + j);
          d += a(s2, j) * ndu(rk + j, pk);
        }
        if(r <= pk) {
          a(s2, k) = -a(s1, k - 1) / ndu(pk + 1, r);
          d += a(s2, k) * ndu(r, pk);
        }
        values(k, r) = d;
        std::swap(s1, s2);
      }
    }
    double factor = p;
    for(int k = 1; k <= nd; ++k) {
      for(int j = 0; j <= p; ++j)
        values(k, j) *= factor;
      factor *= double(p - k);
    }
    return span - std::size_t(p);
  }

private:
  std::size_t find_span(double u) const
  {
    const std::size_t p = std::size_t(p_);
    if(u >= knots_[n_]) { // the last non-empty span
      std::size_t s = n_ - 1;
      while(s > p && !(knots_[s] < knots_[s + 1]))
        --s;
      return s;
    }
    const auto it = std::upper_bound(knots_.begin() + std::ptrdiff_t(p), knots_.begin() + std::ptrdiff_t(n_) + 1, u);
    return std::size_t(it - knots_.begin()) - 1;
  }

  int p_;
  std::vector<double> knots_;
  std::size_t n_ = 0, distinct_ = 0;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  A tensor-product rational B-spline (NURBS) surface
  `s(u, v) = sum_ij w_ij p_ij N_i(u) M_j(v) / sum_ij w_ij N_i(u) M_j(v)`: a B-spline surface when
  every weight is 1, a Bezier patch when both bases are clamped with a single span. The control
  points are stored with `i` (along `u`) fastest: `p_ij = control_point(i, j)` at index
  `i + nu * j`.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Tensor_product_surface_3
{
public:
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// A point of the surface with its partial derivatives.
  struct Evaluation
  {
    Point_3 point;       ///< `s(u, v)`
    Vector_3 du;         ///< `s_u`
    Vector_3 dv;         ///< `s_v`
    Vector_3 duu;        ///< `s_uu`
    Vector_3 duv;        ///< `s_uv`
    Vector_3 dvv;        ///< `s_vv`
    Vector_3 normal;     ///< `s_u x s_v` normalized (the null vector where it vanishes)
  };

  /*!
    The surface over the bases `u` and `v` with `control` (`u.number_of_functions() *
    v.number_of_functions()` points, `i` fastest) and `weights` (the same number, positive; empty
    means all 1).
    \throws std::invalid_argument on a wrong number of points or weights, a point that is not
    finite, or a weight that is not positive.
  */
  Tensor_product_surface_3(B_spline_basis u, B_spline_basis v, std::vector<Point_3> control,
                           std::vector<double> weights = std::vector<double>())
    : bu_(std::move(u)), bv_(std::move(v)), control_(std::move(control)), weights_(std::move(weights))
  {
    constexpr const char* where = "Tensor_product_surface_3";
    const std::size_t n = bu_.number_of_functions() * bv_.number_of_functions();
    if(control_.size() != n)
      internal::throw_invalid_argument(where, "the bases need " + std::to_string(n) + " control points (got " +
                                                std::to_string(control_.size()) + ")");
    if(weights_.empty())
      weights_.assign(n, 1.0);
    if(weights_.size() != n)
      internal::throw_invalid_argument(where, "there must be one weight per control point (" + std::to_string(n) +
                                                ", got " + std::to_string(weights_.size()) + ")");
    for(std::size_t k = 0; k < n; ++k) {
      if(!internal::is_finite_point_3(control_[k]))
        internal::throw_invalid_argument(where, "control point " + std::to_string(k) + " is not finite");
      if(!(std::isfinite(weights_[k]) && weights_[k] > 0))
        internal::throw_invalid_argument(where, "weight " + std::to_string(k) + " must be positive and finite");
    }
  }

  /// A Bezier patch of degrees `(degree_u, degree_v)` over `[0, 1]^2` with `(degree_u + 1) (degree_v + 1)` control points.
  static Tensor_product_surface_3 bezier(int degree_u, int degree_v, std::vector<Point_3> control)
  {
    return Tensor_product_surface_3(B_spline_basis::uniform(degree_u, std::size_t(degree_u) + 1, Knot_vector_type::CLAMPED),
                                    B_spline_basis::uniform(degree_v, std::size_t(degree_v) + 1, Knot_vector_type::CLAMPED),
                                    std::move(control));
  }

  /// The basis along `u`.
  const B_spline_basis& basis_u() const { return bu_; }
  /// The basis along `v`.
  const B_spline_basis& basis_v() const { return bv_; }
  /// The control point `p_ij`.
  const Point_3& control_point(std::size_t i, std::size_t j) const { return control_[i + bu_.number_of_functions() * j]; }
  /// The weight `w_ij`.
  double weight(std::size_t i, std::size_t j) const { return weights_[i + bu_.number_of_functions() * j]; }

  /// The point `s(u, v)` (the parameters are clamped to the domain).
  Point_3 point(double u, double v) const { return evaluate(u, v, 0).point; }

  /// The point, the first and second partial derivatives and the unit normal at `(u, v)`
  /// (up to order `derivatives`, at most 2; the others are null).
  Evaluation evaluate(double u, double v, int derivatives = 2) const
  {
    derivatives = std::clamp(derivatives, 0, 2);
    Eigen::MatrixXd Nu, Nv;
    const std::size_t fu = bu_.evaluate(u, derivatives, Nu), fv = bv_.evaluate(v, derivatives, Nv);
    const std::size_t nu = bu_.number_of_functions(), nv = bv_.number_of_functions();
    // A(k, l) = sum w p N^(k) M^(l) and W(k, l) = sum w N^(k) M^(l): the homogeneous derivatives
    Eigen::Vector3d A[3][3];
    double W[3][3];
    for(int k = 0; k < 3; ++k)
      for(int l = 0; l < 3; ++l) {
        A[k][l] = Eigen::Vector3d::Zero();
        W[k][l] = 0;
      }
    for(int b = 0; b < Nv.cols(); ++b)
      for(int a = 0; a < Nu.cols(); ++a) {
        const std::size_t i = (fu + std::size_t(a)) % nu, j = (fv + std::size_t(b)) % nv;
        const double w = weights_[i + nu * j];
        const Point_3& p = control_[i + nu * j];
        const Eigen::Vector3d wp = w * Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
        for(int k = 0; k <= derivatives; ++k)
          for(int l = 0; k + l <= derivatives; ++l) {
            const double c = Nu(k, a) * Nv(l, b);
            A[k][l] += c * wp;
            W[k][l] += c * w;
          }
      }
    // the rational derivatives (The NURBS Book, A4.4)
    Eigen::Vector3d S[3][3];
    const int binom[3][3] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
    for(int k = 0; k <= derivatives; ++k)
      for(int l = 0; k + l <= derivatives; ++l) {
        Eigen::Vector3d x = A[k][l];
        for(int j = 1; j <= l; ++j)
          x -= binom[l][j] * W[0][j] * S[k][l - j];
        for(int i = 1; i <= k; ++i) {
          x -= binom[k][i] * W[i][0] * S[k - i][l];
          Eigen::Vector3d y = Eigen::Vector3d::Zero();
          for(int j = 1; j <= l; ++j)
            y += binom[l][j] * W[i][j] * S[k - i][l - j];
          x -= binom[k][i] * y;
        }
        S[k][l] = x / W[0][0];
      }
    auto vec = [](const Eigen::Vector3d& x) { return Vector_3(x.x(), x.y(), x.z()); };
    Evaluation e;
    e.point = Point_3(S[0][0].x(), S[0][0].y(), S[0][0].z());
    e.du = e.dv = e.duu = e.duv = e.dvv = e.normal = CGAL::NULL_VECTOR;
    if(derivatives >= 1) {
      e.du = vec(S[1][0]);
      e.dv = vec(S[0][1]);
      const Eigen::Vector3d n = S[1][0].cross(S[0][1]);
      if(n.norm() > 0)
        e.normal = vec(n.normalized());
    }
    if(derivatives >= 2) {
      e.duu = vec(S[2][0]);
      e.duv = vec(S[1][1]);
      e.dvv = vec(S[0][2]);
    }
    return e;
  }

  /*!
    Tessellates the surface into `tm` (cleared first): a grid of `(resolution_u + 1) x
    (resolution_v + 1)` parameter points over the domain (a periodic direction shares its first and
    last row, so the mesh closes there), each grid cell split into two triangles along its shorter
    diagonal. Returns the number of faces.
    \throws std::invalid_argument if a resolution is 0.
  */
  template <class TriangleMesh>
  std::size_t tessellate(TriangleMesh& tm, std::size_t resolution_u, std::size_t resolution_v) const
  {
    if(resolution_u == 0 || resolution_v == 0)
      internal::throw_invalid_argument("Tensor_product_surface_3::tessellate", "the resolutions must be at least 1");
    using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
    clear(tm);
    auto vpm = get(CGAL::vertex_point, tm);
    const bool pu = bu_.is_periodic(), pv = bv_.is_periodic();
    const std::size_t cu = pu ? resolution_u : resolution_u + 1, cv = pv ? resolution_v : resolution_v + 1;
    const auto du = bu_.domain(), dv = bv_.domain();
    std::vector<vertex_descriptor> grid(cu * cv);
    std::vector<Point_3> points(cu * cv);
    for(std::size_t j = 0; j < cv; ++j)
      for(std::size_t i = 0; i < cu; ++i) {
        const double u = du.first + (du.second - du.first) * double(i) / double(resolution_u);
        const double v = dv.first + (dv.second - dv.first) * double(j) / double(resolution_v);
        points[i + cu * j] = point(u, v);
        grid[i + cu * j] = add_vertex(tm);
        put(vpm, grid[i + cu * j], points[i + cu * j]);
      }
    std::size_t faces = 0;
    auto at = [&](std::size_t i, std::size_t j) { return (i % cu) + cu * (j % cv); };
    for(std::size_t j = 0; j < resolution_v; ++j)
      for(std::size_t i = 0; i < resolution_u; ++i) {
        const std::size_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        std::array<std::array<std::size_t, 3>, 2> t;
        const auto sq = GeomTraits().compute_squared_distance_3_object();
        if(sq(points[a], points[c]) <= sq(points[b], points[d]))
          t = {{{a, b, c}, {a, c, d}}};
        else
          t = {{{a, b, d}, {b, c, d}}};
        for(const auto& f : t) {
          if(f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
            continue; // a degenerate periodic grid of one cell
          const std::array<vertex_descriptor, 3> vs{grid[f[0]], grid[f[1]], grid[f[2]]};
          if(CGAL::Euler::add_face(vs, tm) != boost::graph_traits<TriangleMesh>::null_face())
            ++faces;
        }
      }
    return faces;
  }

private:
  B_spline_basis bu_, bv_;
  std::vector<Point_3> control_;
  std::vector<double> weights_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
