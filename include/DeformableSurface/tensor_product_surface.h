// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_TENSOR_PRODUCT_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_TENSOR_PRODUCT_SURFACE_H

/// \file tensor_product_surface.h
/// B-spline bases, NURBS curves and tensor-product surfaces (Bezier, B-spline, NURBS): evaluation and
/// tessellation, and the NURBS constructions (surfaces of revolution, ruled surfaces).

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/moving_frame.h>
#include <DeformableSurface/parametric_surface.h>

#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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
  /// The Greville abscissae `(t_{i+1} + ... + t_{i+p}) / p` of the functions (`t_i` for degree 0):
  /// control points `x_i` placed at them reproduce the linear function `x(u) = u` exactly.
  std::vector<double> greville_abscissae() const
  {
    std::vector<double> g(distinct_);
    for(std::size_t i = 0; i < distinct_; ++i) {
      if(p_ == 0) {
        g[i] = knots_[i];
        continue;
      }
      double s = 0;
      for(int k = 1; k <= p_; ++k)
        s += knots_[i + std::size_t(k)];
      g[i] = s / p_;
    }
    return g;
  }
  /// The domain `[t_p, t_n]` (for a periodic basis, one period).
  std::pair<double, double> domain() const { return {knots_[std::size_t(p_)], knots_[n_]}; }

  /*!
    Evaluates the `p + 1` functions that may be non-zero at `u` (clamped to the domain) and their
    derivatives up to order `derivatives`: `values(k, j)` is the `k`-th derivative of function
    `first + j` (taken modulo `number_of_functions()` for a periodic basis). Returns `first`.
    \throws std::invalid_argument if `u` is NaN.
  */
  std::size_t evaluate(double u, int derivatives, Eigen::MatrixXd& values) const
  {
    if(std::isnan(u))
      internal::throw_invalid_argument("B_spline_basis::evaluate", "the parameter is not finite");
    const auto dom = domain();
    u = std::clamp(u, dom.first, dom.second);
    const std::size_t span = find_span(u);
    const int p = p_;
    const int nd = (std::max)(0, (std::min)(derivatives, p));
    // The NURBS Book, A2.3
    // scratch space kept per thread: evaluation is the inner loop of fitting and of the D-NURBS
    thread_local Eigen::MatrixXd ndu, a;
    thread_local std::vector<double> left, right;
    ndu.resize(p + 1, p + 1);
    a.resize(2, p + 1);
    left.resize(std::size_t(p) + 1);
    right.resize(std::size_t(p) + 1);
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
    values.setZero(derivatives + 1, p + 1);
    for(int j = 0; j <= p; ++j)
      values(0, j) = ndu(j, p);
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

/// \cond SKIP_IN_MANUAL
namespace internal {

// The control net of a NURBS curve or surface: `n` finite points and as many positive finite weights
// (none given: all 1). `needs` starts the message on a wrong count ("the basis needs").
template <class Point>
void check_control_net(const char* where, const char* needs, std::size_t n, const std::vector<Point>& control,
                       std::vector<double>& weights)
{
  if(control.size() != n)
    throw_invalid_argument(where, std::string(needs) + " " + std::to_string(n) + " control points (got " +
                                    std::to_string(control.size()) + ")");
  if(weights.empty())
    weights.assign(n, 1.0);
  if(weights.size() != n)
    throw_invalid_argument(where, "there must be one weight per control point (" + std::to_string(n) + ", got " +
                                    std::to_string(weights.size()) + ")");
  for(std::size_t k = 0; k < n; ++k) {
    if(!is_finite_point_3(control[k]))
      throw_invalid_argument(where, "control point " + std::to_string(k) + " is not finite");
    if(!(std::isfinite(weights[k]) && weights[k] > 0))
      throw_invalid_argument(where, "weight " + std::to_string(k) + " must be positive and finite");
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceParametric

  A tensor-product rational B-spline (NURBS) surface
  `s(u, v) = sum_ij w_ij p_ij N_i(u) M_j(v) / sum_ij w_ij N_i(u) M_j(v)`: a B-spline surface when
  every weight is 1, a Bezier patch when both bases are clamped with a single span. The control
  points are stored with `i` (along `u`) fastest: `p_ij = control_point(i, j)` at index
  `i + nu * j`.

  \tparam GeomTraits a model of `Kernel`.

  \cgalModels `ParametricSurface_3`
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
    internal::check_control_net("Tensor_product_surface_3", "the bases need",
                                bu_.number_of_functions() * bv_.number_of_functions(), control_, weights_);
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

  /// The parameter domain along `u`.
  std::pair<double, double> domain_u() const { return bu_.domain(); }
  /// The parameter domain along `v`.
  std::pair<double, double> domain_v() const { return bv_.domain(); }
  /// Whether the basis along `u` is periodic (the surface closes smoothly). A clamped surface may
  /// close too (a full revolution): its first and last rows coincide and the tessellation welds them.
  bool is_periodic_u() const { return bu_.is_periodic(); }
  /// Whether the basis along `v` is periodic (the surface closes smoothly). A clamped surface may
  /// close too (a full revolution): its first and last rows coincide and the tessellation welds them.
  bool is_periodic_v() const { return bv_.is_periodic(); }

  /*!
    Tessellates the surface into `tm` (cleared first) with `tessellate_parametric_surface()`: a
    grid of `(resolution_u + 1) x (resolution_v + 1)` parameter points over the domain, closed along
    a periodic direction, at a collapsed row (a pole) and where the first and last rows coincide (the
    seam of a full revolution). Returns the number of faces.
    \throws std::invalid_argument as `tessellate_parametric_surface()`: if a resolution is 0, below 3
    along a closed direction or below 2 between two poles.
  */
  template <class TriangleMesh>
  std::size_t tessellate(TriangleMesh& tm, std::size_t resolution_u, std::size_t resolution_v) const
  {
    return tessellate_parametric_surface(*this, tm, resolution_u, resolution_v);
  }

private:
  B_spline_basis bu_, bv_;
  std::vector<Point_3> control_;
  std::vector<double> weights_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A curve in homogeneous coordinates (w x, w y, w z, w) over a clamped knot vector: the knot
// insertion and degree elevation that bring two curves to a common basis (The NURBS Book, A5.1 and
// the Bezier decomposition of section 5.6).
struct Homogeneous_curve
{
  int p = 0;
  std::vector<double> knots;
  std::vector<Eigen::Vector4d> control;

  // Boehm's insertion of the knot u, strictly inside the domain.
  void insert_knot(double u)
  {
    const std::size_t n = control.size();
    const std::size_t k = std::size_t(std::upper_bound(knots.begin(), knots.end(), u) - knots.begin()) - 1;
    std::vector<Eigen::Vector4d> q(n + 1);
    for(std::size_t i = 0; i <= n; ++i) {
      if(i + std::size_t(p) <= k)
        q[i] = control[i];
      else if(i > k)
        q[i] = control[i - 1];
      else {
        const double a = (u - knots[i]) / (knots[i + std::size_t(p)] - knots[i]);
        q[i] = a * control[i] + (1 - a) * control[i - 1];
      }
    }
    control = std::move(q);
    knots.insert(knots.begin() + std::ptrdiff_t(k) + 1, u);
  }

  std::size_t multiplicity(double u) const { return std::size_t(std::count(knots.begin(), knots.end(), u)); }

  // the distinct interior knots
  std::vector<double> interior_knots() const
  {
    std::vector<double> out;
    for(std::size_t i = std::size_t(p) + 1; i + std::size_t(p) + 1 < knots.size(); ++i)
      if(out.empty() || out.back() != knots[i])
        out.push_back(knots[i]);
    return out;
  }

  // Drops the basis functions that vanish identically (a knot repeated more than p + 1 times, at
  // an end or inside) with their control points: the same curve, every knot at most p + 1 times.
  void drop_null_functions()
  {
    const std::size_t d = std::size_t(p);
    for(std::size_t i = 0; i + d + 1 < knots.size();)
      if(knots[i] == knots[i + d + 1]) {
        knots.erase(knots.begin() + std::ptrdiff_t(i));
        control.erase(control.begin() + std::ptrdiff_t(i));
      } else
        ++i;
  }

  // Degree p -> p + 1 (p >= 1, every knot at most p + 1 times): split into Bezier pieces, elevate
  // each, join them again. An interior knot of multiplicity p + 1 (the curve may jump there) ends a
  // piece whose last point is not the next one's first: it keeps multiplicity p + 2 = q + 1; the
  // others get multiplicity q (exact, not minimal).
  void elevate_degree()
  {
    const std::vector<double> inner = interior_knots();
    for(double u : inner)
      while(multiplicity(u) < std::size_t(p))
        insert_knot(u);
    const std::size_t d = std::size_t(p), q = d + 1;
    std::vector<std::size_t> mult;
    for(double u : inner)
      mult.push_back(multiplicity(u)); // d, or d + 1 where the pieces do not share an end point
    std::vector<Eigen::Vector4d> out;
    std::size_t first = 0; // the first control point of the piece
    for(std::size_t s = 0; s <= inner.size(); ++s) {
      const Eigen::Vector4d* b = &control[first];
      if(s == 0 || mult[s - 1] > d)
        out.push_back(b[0]);
      for(std::size_t j = 1; j <= q; ++j) {
        const double a = double(j) / double(q);
        out.push_back(j == q ? b[d] : Eigen::Vector4d(a * b[j - 1] + (1 - a) * b[j]));
      }
      if(s < inner.size())
        first += mult[s];
    }
    const double lo = knots.front(), hi = knots.back();
    knots.assign(q + 1, lo);
    for(std::size_t s = 0; s < inner.size(); ++s)
      knots.insert(knots.end(), mult[s] + 1, inner[s]);
    knots.insert(knots.end(), q + 1, hi);
    control = std::move(out);
    p = int(q);
  }
};

} // namespace internal
/// \endcond

template <class GeomTraits>
class B_spline_trajectory_3;

/*!
  \ingroup PkgDeformableSurfaceParametric

  A rational B-spline (NURBS) curve `c(t) = sum_i w_i p_i N_i(t) / sum_i w_i N_i(t)` over a
  `B_spline_basis`: a B-spline curve when every weight is 1. It evaluates exactly, with its first
  and second derivatives (the quotient rule of The NURBS Book, A4.2), and it is what the NURBS
  constructions take: the profile of `make_surface_of_revolution()`, the two curves of
  `make_ruled_surface()`, the profile of a `Swept_surface_3`. `trajectory()` reparameterizes it
  over `[0, 1]` as a model of `SweepTrajectory`, so it can also be the spine of a sweep or the
  trajectory of a rubber sweeper.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class B_spline_curve_3
{
public:
  using Geom_traits = GeomTraits;                 ///< the kernel
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// A point of the curve with its derivatives.
  struct Evaluation
  {
    Point_3 point;              ///< `c(t)`
    Vector_3 derivative;        ///< `c'(t)`
    Vector_3 second_derivative; ///< `c''(t)`
  };

  /*!
    The curve over `basis` with `control` (`basis.number_of_functions()` points) and `weights`
    (the same number, positive; empty means all 1).
    \throws std::invalid_argument on a wrong number of points or weights, a point that is not
    finite, or a weight that is not positive.
  */
  B_spline_curve_3(B_spline_basis basis, std::vector<Point_3> control, std::vector<double> weights = std::vector<double>())
    : basis_(std::move(basis)), control_(std::move(control)), weights_(std::move(weights))
  {
    internal::check_control_net("B_spline_curve_3", "the basis needs", basis_.number_of_functions(), control_, weights_);
  }

  /*!
    The exact circle of center `center` and radius `radius` in the plane orthogonal to `normal`,
    counterclockwise around `normal`: the rational quadratic of 9 control points (the corners and
    edge midpoints of the square around the circle), weights `1, sqrt(2)/2, 1, ...` and knots
    `0, 0, 0, 1/4, 1/4, 1/2, 1/2, 3/4, 3/4, 1, 1, 1` (The NURBS Book, section 7.5). It starts
    (and ends) at `center + radius e1`, where `e1` is the unit projection into the plane of the
    coordinate axis least aligned with `normal` (the `x` axis for a normal along `z`), and passes
    `center + radius (normal / |normal|) x e1` at `t = 1/4`. The parameterization is not the
    angle, but the point is on the circle to the last bits: the curve is `C^1` and its derivative
    has a constant direction change per quarter.
    \throws std::invalid_argument if `normal` is null or not finite, or `radius` is not positive.
  */
  static B_spline_curve_3 circle(const Point_3& center, const Vector_3& normal, double radius)
  {
    constexpr const char* where = "B_spline_curve_3::circle";
    internal::check_positive(radius, where, "radius");
    if(!internal::is_finite_point_3(center))
      internal::throw_invalid_argument(where, "the center is not finite");
    Eigen::Vector3d e1, e2;
    plane_basis(normal, where, e1, e2);
    const Eigen::Vector3d c = to_eigen(center);
    const double w = std::sqrt(0.5);
    const double square[9][3] = {{1, 0, 1}, {1, 1, w}, {0, 1, 1}, {-1, 1, w}, {-1, 0, 1}, {-1, -1, w}, {0, -1, 1}, {1, -1, w}, {1, 0, 1}};
    std::vector<Point_3> control;
    std::vector<double> weights;
    for(const auto& s : square) {
      control.push_back(to_point(c + radius * (s[0] * e1 + s[1] * e2)));
      weights.push_back(s[2]);
    }
    return B_spline_curve_3(B_spline_basis(2, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}), std::move(control),
                            std::move(weights));
  }

  /*!
    The straight segment from `a` (at `t = 0`) to `b` (at `t = 1`): degree 1, two control points.
    \throws std::invalid_argument if a point is not finite.
  */
  static B_spline_curve_3 segment(const Point_3& a, const Point_3& b)
  {
    return B_spline_curve_3(B_spline_basis::uniform(1, 2, Knot_vector_type::CLAMPED), {a, b});
  }

  /// The basis.
  const B_spline_basis& basis() const { return basis_; }
  /// The degree.
  int degree() const { return basis_.degree(); }
  /// The number of control points.
  std::size_t number_of_control_points() const { return control_.size(); }
  /// The control point `p_i`.
  const Point_3& control_point(std::size_t i) const { return control_[i]; }
  /// The weight `w_i`.
  double weight(std::size_t i) const { return weights_[i]; }
  /// The control points.
  const std::vector<Point_3>& control_points() const { return control_; }
  /// The weights.
  const std::vector<double>& weights() const { return weights_; }
  /// The parameter domain `[t_p, t_n]` of the basis.
  std::pair<double, double> domain() const { return basis_.domain(); }
  /// Whether the basis is periodic (then the curve is closed and smooth across the ends).
  bool is_periodic() const { return basis_.is_periodic(); }

  /// The point `c(t)` (`t` clamped to the domain).
  Point_3 point(double t) const { return evaluate(t, 0).point; }

  /// The point and the derivatives up to order `derivatives` (at most 2; the others are null) at
  /// `t` (clamped to the domain). At a knot of multiplicity `p` the derivative is one-sided.
  Evaluation evaluate(double t, int derivatives = 2) const
  {
    derivatives = std::clamp(derivatives, 0, 2);
    Eigen::MatrixXd N;
    const std::size_t first = basis_.evaluate(t, derivatives, N);
    const std::size_t n = control_.size();
    Eigen::Vector3d A[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    double W[3] = {0, 0, 0};
    for(int a = 0; a < N.cols(); ++a) {
      const std::size_t i = (first + std::size_t(a)) % n;
      const Eigen::Vector3d wp = weights_[i] * to_eigen(control_[i]);
      for(int k = 0; k <= derivatives; ++k) {
        A[k] += N(k, a) * wp;
        W[k] += N(k, a) * weights_[i];
      }
    }
    const Eigen::Vector3d c0 = A[0] / W[0];
    const Eigen::Vector3d c1 = (A[1] - W[1] * c0) / W[0];
    const Eigen::Vector3d c2 = (A[2] - 2 * W[1] * c1 - W[2] * c0) / W[0];
    Evaluation e{to_point(c0), CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
    if(derivatives >= 1)
      e.derivative = to_vector(c1);
    if(derivatives >= 2)
      e.second_derivative = to_vector(c2);
    return e;
  }

  /// The curve over `[0, 1]` (a model of `SweepTrajectory`): `P(s) = c(t0 + s (t1 - t0))` over the domain `[t0, t1]`.
  B_spline_trajectory_3<GeomTraits> trajectory() const { return B_spline_trajectory_3<GeomTraits>(*this); }

  /// \cond SKIP_IN_MANUAL
  static Eigen::Vector3d to_eigen(const Point_3& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  static Eigen::Vector3d to_eigen(const Vector_3& v)
  {
    return Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
  static Point_3 to_point(const Eigen::Vector3d& x) { return Point_3(x.x(), x.y(), x.z()); }
  static Vector_3 to_vector(const Eigen::Vector3d& x) { return Vector_3(x.x(), x.y(), x.z()); }

  // a right-handed orthonormal basis (e1, e2, n / |n|) of the plane orthogonal to n: the frame of
  // internal::any_frame() (e1 from the coordinate axis least aligned with n), as a sweep's first normal
  static void plane_basis(const Vector_3& normal, const char* where, Eigen::Vector3d& e1, Eigen::Vector3d& e2)
  {
    const Eigen::Vector3d n = to_eigen(normal);
    if(!(n.allFinite() && n.norm() > 0))
      internal::throw_invalid_argument(where, "the normal must be a finite non-zero vector");
    const internal::Vec3 u = (1 / n.norm()) * internal::Vec3{n.x(), n.y(), n.z()};
    const internal::Frame3 f = internal::any_frame(u);
    e1 = Eigen::Vector3d(f.n[0], f.n[1], f.n[2]);
    e2 = Eigen::Vector3d(f.b[0], f.b[1], f.b[2]);
  }
  /// \endcond

private:
  B_spline_basis basis_;
  std::vector<Point_3> control_;
  std::vector<double> weights_;
};

/*!
  \ingroup PkgDeformableSurfaceParametric
  \cgalModels `SweepTrajectory`

  A `B_spline_curve_3` over `[0, 1]`: `P(s) = c(t0 + s (t1 - t0))`, `P'(s) = (t1 - t0) c'`,
  `P''(s) = (t1 - t0)^2 c''`, where `[t0, t1]` is the curve's domain. Made by
  `B_spline_curve_3::trajectory()`. The derivative of a curve whose control points repeat may
  vanish. A sweep (`Swept_surface_3`, `Rubber_sweeper_deformation_3`) samples its frame at the 2049
  parameters `s = k / 2048` and throws where the derivative vanishes at one of them; where it
  vanishes between two samples, the frame there keeps the tangent of the sample below (the last
  valid one) and stays finite.
*/
template <class GeomTraits>
class B_spline_trajectory_3
{
public:
  using FT = typename GeomTraits::FT;             ///< the number type
  using Point_3 = typename GeomTraits::Point_3;   ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type

  /// The curve `c` over `[0, 1]`.
  explicit B_spline_trajectory_3(B_spline_curve_3<GeomTraits> c) : curve_(std::move(c)) {}

  /// `P(s)`, `s` clamped to `[0, 1]`.
  Point_3 point(double s) const { return curve_.evaluate(parameter(s), 0).point; }
  /// `P'(s)`.
  Vector_3 derivative(double s) const { return scale() * curve_.evaluate(parameter(s), 1).derivative; }
  /// `P''(s)`.
  Vector_3 second_derivative(double s) const { return (scale() * scale()) * curve_.evaluate(parameter(s), 2).second_derivative; }
  /// The curve.
  const B_spline_curve_3<GeomTraits>& curve() const { return curve_; }

private:
  double scale() const { return curve_.domain().second - curve_.domain().first; }
  double parameter(double s) const
  {
    const auto d = curve_.domain();
    return s >= 1 ? d.second : d.first + (d.second - d.first) * std::clamp(s, 0.0, 1.0);
  }

  B_spline_curve_3<GeomTraits> curve_;
};

/*!
  \ingroup PkgDeformableSurfaceParametric

  The surface of revolution of `profile` around the axis through `axis_point` along
  `axis_direction`, swept counterclockwise (around `axis_direction`) by `angle`: the exact NURBS
  surface of The NURBS Book, A8.1. Along `u` it is the rational quadratic arc of every control
  point (1 to 4 arcs of at most 90 degrees, double interior knots, the domain `[0, 1]`; for a full
  turn the 9-point circle of `B_spline_curve_3::circle()`); along `v` it is the profile with its own
  basis and domain. The control point `(i, j)` is control point `j` of the profile turned by the
  `i`-th arc angle (the arc midpoints pushed out by `1 / cos(half arc)`), with the weight of the
  profile's point times `cos(half arc)` at the midpoints. A profile point on the axis (to a few
  units in the last place of its coordinates) is a pole: its row of control points is that point
  itself, repeated, and the tessellation closes it with a fan.

  Where the profile runs along `axis_direction` away from the axis, the normal `s_u x s_v` points
  away from the axis. A full turn is not a periodic basis (`is_periodic_u()` is `false`: the seam's
  control points are repeated, bitwise), but its first and last rows coincide, so `tessellate()`
  welds them and the mesh is closed around the axis.

  \tparam GeomTraits a model of `Kernel`.
  \throws std::invalid_argument if `axis_direction` is null or not finite, `axis_point` is not
  finite, or `angle` is outside `(0, 2 pi]`.
*/
template <class GeomTraits>
Tensor_product_surface_3<GeomTraits> make_surface_of_revolution(const B_spline_curve_3<GeomTraits>& profile,
                                                                const typename GeomTraits::Point_3& axis_point,
                                                                const typename GeomTraits::Vector_3& axis_direction,
                                                                double angle = 2 * CGAL_PI)
{
  constexpr const char* where = "make_surface_of_revolution";
  using Curve = B_spline_curve_3<GeomTraits>;
  using Point_3 = typename GeomTraits::Point_3;
  if(!(std::isfinite(angle) && angle > 0 && angle <= 2 * CGAL_PI))
    internal::throw_invalid_argument(where, "the angle must be in (0, 2 pi] (got " + std::to_string(angle) + ")");
  if(!internal::is_finite_point_3(axis_point))
    internal::throw_invalid_argument(where, "the axis point is not finite");
  const Eigen::Vector3d a = Curve::to_eigen(axis_direction);
  if(!(a.allFinite() && a.norm() > 0))
    internal::throw_invalid_argument(where, "the axis direction must be a finite non-zero vector");
  const Eigen::Vector3d axis = a.normalized(), o = Curve::to_eigen(axis_point);
  const bool full = angle >= 2 * CGAL_PI;
  const int arcs = angle <= CGAL_PI / 2 ? 1 : angle <= CGAL_PI ? 2 : angle <= 3 * CGAL_PI / 2 ? 3 : 4;
  const double step = angle / arcs, wm = std::cos(step / 2);
  std::vector<double> knots(3, 0.0);
  for(int k = 1; k < arcs; ++k)
    knots.insert(knots.end(), 2, double(k) / double(arcs));
  knots.insert(knots.end(), 3, 1.0);
  const std::size_t nu = std::size_t(2 * arcs + 1), nv = profile.number_of_control_points();
  std::vector<Point_3> control(nu * nv);
  std::vector<double> weights(nu * nv);
  for(std::size_t j = 0; j < nv; ++j) {
    const Eigen::Vector3d p = Curve::to_eigen(profile.control_point(j));
    const Eigen::Vector3d c = o + (p - o).dot(axis) * axis; // the foot on the axis
    const Eigen::Vector3d x = p - c, y = axis.cross(x);     // |x| = |y| = the distance to the axis
    // a point on the axis to the rounding of its coordinates and of the foot (a few ulps) is a
    // pole: every control point of its row is the profile's point itself, bitwise, not c + r(...)
    const bool pole =
      x.norm() <= 8 * std::numeric_limits<double>::epsilon() * (std::max)(p.cwiseAbs().maxCoeff(), o.cwiseAbs().maxCoeff());
    for(std::size_t i = 0; i < nu; ++i) {
      const double theta = step * double(i) / 2;
      const bool mid = i % 2 == 1;
      const double r = mid ? 1 / wm : 1;
      Point_3 q = profile.control_point(j);
      if(i > 0 && !pole)
        q = (full && i + 1 == nu) ? control[nu * j] : Curve::to_point(c + r * (std::cos(theta) * x + std::sin(theta) * y));
      control[i + nu * j] = q;
      weights[i + nu * j] = profile.weight(j) * (mid ? wm : 1);
    }
  }
  return Tensor_product_surface_3<GeomTraits>(B_spline_basis(2, knots), profile.basis(), std::move(control), std::move(weights));
}

/*!
  \ingroup PkgDeformableSurfaceParametric

  The ruled surface between the curves `a` (at `v = 0`) and `b` (at `v = 1`): along `u` their
  common basis, along `v` degree 1 over `[0, 1]`, so every curve `v -> s(u, v)` is the segment from
  `a(u)` to `b(u)` (with the parameter `v` itself when the weights at `u` agree, as for
  non-rational curves: `s(u, v) = (1 - v) a(u) + v b(u)`). Two straight segments give the bilinear
  patch (a hyperbolic paraboloid when they are skew).

  When the bases differ, both curves are brought to a common one without changing them: their
  domains are mapped to the domain of `a` (an affine change of parameter: the rulings join the
  points at the same relative parameter), the curve of lower degree is degree-elevated (Bezier
  decomposition, The NURBS Book, section 5.6), and the knots missing in either are inserted
  (Boehm). The result is exact, though not minimal (elevated interior knots keep full multiplicity).
  A curve may jump at an interior knot of multiplicity `p + 1` (its pieces need not meet): the
  surface keeps the jump, and basis functions that vanish identically (a knot repeated more than
  `p + 1` times) are dropped.

  \tparam GeomTraits a model of `Kernel`.
  \throws std::invalid_argument if the bases differ and one of them is periodic, is not clamped
  (its end knots repeated `p + 1` times), or has degree 0.
*/
template <class GeomTraits>
Tensor_product_surface_3<GeomTraits> make_ruled_surface(const B_spline_curve_3<GeomTraits>& a, const B_spline_curve_3<GeomTraits>& b)
{
  constexpr const char* where = "make_ruled_surface";
  using Curve = B_spline_curve_3<GeomTraits>;
  using Point_3 = typename GeomTraits::Point_3;
  const B_spline_basis linear = B_spline_basis::uniform(1, 2, Knot_vector_type::CLAMPED);
  const B_spline_basis &ba = a.basis(), &bb = b.basis();
  if(ba.degree() == bb.degree() && ba.knots() == bb.knots() && ba.is_periodic() == bb.is_periodic()) {
    std::vector<Point_3> control(a.control_points());
    control.insert(control.end(), b.control_points().begin(), b.control_points().end());
    std::vector<double> weights(a.weights());
    weights.insert(weights.end(), b.weights().begin(), b.weights().end());
    return Tensor_product_surface_3<GeomTraits>(ba, linear, std::move(control), std::move(weights));
  }
  auto clamped = [](const B_spline_basis& s) {
    const auto& t = s.knots();
    const std::size_t p = std::size_t(s.degree());
    return std::count(t.begin(), t.end(), t.front()) >= std::ptrdiff_t(p + 1) &&
           std::count(t.begin(), t.end(), t.back()) >= std::ptrdiff_t(p + 1) && t[p] == t.front() &&
           t[t.size() - p - 1] == t.back();
  };
  for(const B_spline_basis* s : {&ba, &bb}) {
    const std::string name = s == &ba ? "the first curve" : "the second curve";
    if(s->is_periodic())
      internal::throw_invalid_argument(where, "the curves' bases differ and " + name +
                                                "'s is periodic: only clamped bases can be brought to a common one");
    if(!clamped(*s))
      internal::throw_invalid_argument(where, "the curves' bases differ and " + name +
                                                "'s is not clamped (end knots repeated p + 1 times): only clamped bases can be brought to a common one");
    if(s->degree() == 0 && ba.degree() != bb.degree())
      internal::throw_invalid_argument(where, "the curves' degrees differ and " + name + " has degree 0, which is not elevated");
  }
  const auto dom = ba.domain(), domb = bb.domain();
  const double len = dom.second - dom.first;
  auto homogeneous = [&](const Curve& c, bool remap) {
    internal::Homogeneous_curve h;
    h.p = c.degree();
    for(double t : c.basis().knots()) {
      double x = remap ? dom.first + (t - domb.first) / (domb.second - domb.first) * len : t;
      for(double k : ba.knots()) // snap to a knot of `a` within the rounding of the remap
        if(std::abs(x - k) <= 1e-12 * len)
          x = k;
      h.knots.push_back(x);
    }
    for(std::size_t i = 0; i < c.number_of_control_points(); ++i) {
      const double w = c.weight(i);
      const Eigen::Vector3d p = Curve::to_eigen(c.control_point(i));
      h.control.emplace_back(w * p.x(), w * p.y(), w * p.z(), w);
    }
    h.drop_null_functions();
    return h;
  };
  internal::Homogeneous_curve ha = homogeneous(a, false), hb = homogeneous(b, true);
  while(ha.p < hb.p)
    ha.elevate_degree();
  while(hb.p < ha.p)
    hb.elevate_degree();
  // merge the interior knots: each knot with the larger multiplicity
  for(double u : ha.interior_knots())
    while(hb.multiplicity(u) < ha.multiplicity(u))
      hb.insert_knot(u);
  for(double u : hb.interior_knots())
    while(ha.multiplicity(u) < hb.multiplicity(u))
      ha.insert_knot(u);
  std::vector<Point_3> control;
  std::vector<double> weights;
  for(const auto* h : {&ha, &hb})
    for(const Eigen::Vector4d& x : h->control) {
      control.push_back(Curve::to_point(x.head<3>() / x[3]));
      weights.push_back(x[3]);
    }
  return Tensor_product_surface_3<GeomTraits>(B_spline_basis(ha.p, ha.knots), linear, std::move(control), std::move(weights));
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
