// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: the second-order system M u_tt + D u_t + K u = f of the Lagrangian models
// (Lagrangian_dynamics_3, Dynamic_subdivision_surface_3), integrated implicitly with a
// prefactorized matrix, and the mass and stiffness matrices of a triangle mesh given as an indexed
// triangle set.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_LAGRANGIAN_SYSTEM_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_LAGRANGIAN_SYSTEM_H

#include <DeformableSurface/internal/checks.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

namespace internal {

using Sparse = Eigen::SparseMatrix<double>;
using Coords = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// The lumped areas (a third of the areas of the faces around each vertex) and the symmetric
/// positive semi-definite Laplacian of the triangles `faces` on `x`.
inline std::pair<Eigen::VectorXd, Sparse> mesh_laplacian(const Coords& x, const std::vector<std::array<std::size_t, 3> >& faces,
                                                        bool cotangent, const char* where)
{
  const Eigen::Index n = x.rows();
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(12 * faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f) {
    const auto& v = faces[f];
    const Eigen::Vector3d p[3] = {x.row(Eigen::Index(v[0])).transpose(), x.row(Eigen::Index(v[1])).transpose(),
                                  x.row(Eigen::Index(v[2])).transpose()};
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    if(!(a > 0))
      throw_invalid_argument(where, "face " + std::to_string(f) + " is degenerate (zero area)");
    for(int k = 0; k < 3; ++k) {
      area(Eigen::Index(v[std::size_t(k)])) += a / 3;
      // the edge opposite corner k
      const std::size_t i = v[std::size_t((k + 1) % 3)], j = v[std::size_t((k + 2) % 3)];
      double w = 0.5; // uniform: each edge is seen by two faces (one on a border: 1/2, as the cotangent weight)
      if(cotangent) {
        const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
        w = 0.5 * e1.dot(e2) / e1.cross(e2).norm();
      }
      t.emplace_back(Eigen::Index(i), Eigen::Index(j), -w);
      t.emplace_back(Eigen::Index(j), Eigen::Index(i), -w);
      t.emplace_back(Eigen::Index(i), Eigen::Index(i), w);
      t.emplace_back(Eigen::Index(j), Eigen::Index(j), w);
    }
  }
  Sparse l(n, n);
  l.setFromTriplets(t.begin(), t.end());
  if(!cotangent) {
    // an interior edge got 1/2 from each of its faces: -1; a border edge only -1/2: make it -1
    for(Eigen::Index c = 0; c < l.outerSize(); ++c)
      for(Sparse::InnerIterator it(l, c); it; ++it)
        if(it.row() != it.col())
          it.valueRef() = -1;
    for(Eigen::Index c = 0; c < l.outerSize(); ++c) {
      double degree = 0;
      for(Sparse::InnerIterator it(l, c); it; ++it)
        if(it.row() != it.col())
          degree += 1;
      l.coeffRef(c, c) = degree;
    }
  }
  return {area, l};
}

/// `K = w1 L + w2 L B L` with `B` the inverse lumped areas (cotangent weights) or the identity (uniform).
inline Sparse mesh_stiffness(const Eigen::VectorXd& area, const Sparse& l, bool cotangent, double w1, double w2)
{
  Sparse k = w1 * l;
  if(w2 != 0) {
    if(cotangent) {
      Eigen::VectorXd inv = area.cwiseInverse();
      k += w2 * Sparse(l * inv.asDiagonal() * l);
    } else {
      k += w2 * Sparse(l * l);
    }
  }
  return k;
}

/// `M u_tt + D u_t + K u = f` over n degrees of freedom (3 coordinates each), some fixed (their u
/// does not change), integrated implicitly with a prefactorized matrix.
class Second_order_system
{
public:
  void set_matrices(Sparse m, Sparse d, Sparse k)
  {
    m_ = std::move(m);
    d_ = std::move(d);
    k_ = std::move(k);
    const Eigen::Index n = m_.rows();
    if(u_.rows() != n) {
      u_ = Coords::Zero(n, 3);
      v_ = Coords::Zero(n, 3);
      a_ = Coords::Zero(n, 3);
      fixed_.assign(std::size_t(n), false);
    }
    factorized_ = false;
    have_acceleration_ = false;
  }
  void set_fixed(std::vector<bool> fixed)
  {
    fixed_ = std::move(fixed);
    factorized_ = false;
    have_acceleration_ = false;
  }
  /// Newmark's average acceleration, or backward Euler
  void set_scheme(bool newmark, double dt)
  {
    newmark_ = newmark;
    dt_ = dt;
    factorized_ = false;
  }
  const Sparse& stiffness() const { return k_; }
  const Sparse& mass() const { return m_; }
  Coords& displacement() { return u_; }
  const Coords& displacement() const { return u_; }
  const Coords& velocity() const { return v_; }
  void reset_motion()
  {
    v_.setZero();
    a_.setZero();
    have_acceleration_ = false;
  }

  /// One step under the generalized forces `f` (n x 3, at the start of the step; for Newmark also
  /// taken as the force at its end).
  void step(const Coords& f, const char* where)
  {
    if(!factorized_)
      factorize(where);
    const double dt = dt_;
    if(!newmark_) {
      const Coords rhs = m_ * v_ + dt * (f - k_ * u_);
      const Coords vf = solve_free(s_, rhs, where);
      v_ = vf;
      u_ += dt * v_;
      return;
    }
    if(!have_acceleration_) {
      // the consistent initial acceleration M a = f - D v - K u
      a_ = solve_free(mass_, f - d_ * v_ - k_ * u_, where);
      have_acceleration_ = true;
    }
    const Coords rhs = f - d_ * (v_ + 0.5 * dt * a_) - k_ * (u_ + dt * v_ + 0.25 * dt * dt * a_);
    const Coords a1 = solve_free(s_, rhs, where);
    u_ += dt * v_ + 0.25 * dt * dt * (a_ + a1);
    v_ += 0.5 * dt * (a_ + a1);
    a_ = a1;
  }

  /// The static solution `K u = f` (the fixed degrees of freedom keep their u).
  Coords static_solution(const Coords& f, const char* where) const
  {
    const std::vector<Eigen::Index> free = free_indices();
    if(free.empty())
      return u_;
    const Sparse kff = restrict(k_, free);
    Eigen::SimplicialLDLT<Sparse> ldlt(kff);
    const Eigen::VectorXd pivots = ldlt.vectorD().cwiseAbs();
    if(ldlt.info() != Eigen::Success || pivots.size() == 0 || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff()))
      throw std::runtime_error(std::string(where) + ": the stiffness matrix is singular (fix vertices or add springs)");
    Coords rhs = f - k_ * fixed_part(u_);
    Coords rf(Eigen::Index(free.size()), 3);
    for(std::size_t r = 0; r < free.size(); ++r)
      rf.row(Eigen::Index(r)) = rhs.row(free[r]);
    const Coords sol = ldlt.solve(rf);
    if(ldlt.info() != Eigen::Success || !sol.allFinite())
      throw std::runtime_error(std::string(where) + ": the stiffness matrix is singular (fix vertices or add springs)");
    Coords u = u_;
    for(std::size_t r = 0; r < free.size(); ++r)
      u.row(free[r]) = sol.row(Eigen::Index(r));
    return u;
  }

  double kinetic_energy() const { return 0.5 * (v_.transpose() * (m_ * v_)).trace(); }
  double strain_energy() const { return 0.5 * (u_.transpose() * (k_ * u_)).trace(); }

private:
  std::vector<Eigen::Index> free_indices() const
  {
    std::vector<Eigen::Index> free;
    for(std::size_t i = 0; i < fixed_.size(); ++i)
      if(!fixed_[i])
        free.push_back(Eigen::Index(i));
    return free;
  }
  static Sparse restrict(const Sparse& a, const std::vector<Eigen::Index>& free)
  {
    std::vector<Eigen::Index> map(std::size_t(a.rows()), -1);
    for(std::size_t r = 0; r < free.size(); ++r)
      map[std::size_t(free[r])] = Eigen::Index(r);
    std::vector<Eigen::Triplet<double> > t;
    for(Eigen::Index c = 0; c < a.outerSize(); ++c)
      for(Sparse::InnerIterator it(a, c); it; ++it)
        if(map[std::size_t(it.row())] >= 0 && map[std::size_t(it.col())] >= 0)
          t.emplace_back(map[std::size_t(it.row())], map[std::size_t(it.col())], it.value());
    Sparse r(Eigen::Index(free.size()), Eigen::Index(free.size()));
    r.setFromTriplets(t.begin(), t.end());
    return r;
  }
  Coords fixed_part(const Coords& u) const
  {
    Coords r = Coords::Zero(u.rows(), 3);
    for(std::size_t i = 0; i < fixed_.size(); ++i)
      if(fixed_[i])
        r.row(Eigen::Index(i)) = u.row(Eigen::Index(i));
    return r;
  }
  void factorize(const char* where)
  {
    free_ = free_indices();
    const double dt = dt_;
    const Sparse s = !newmark_ ? Sparse(m_ + dt * d_ + dt * dt * k_)
                                                                  : Sparse(m_ + 0.5 * dt * d_ + 0.25 * dt * dt * k_);
    s_ = std::make_shared<Eigen::SimplicialLDLT<Sparse> >(restrict(s, free_));
    if(s_->info() != Eigen::Success)
      throw std::runtime_error(std::string(where) + ": the system matrix could not be factorized (is the mass positive?)");
    if(newmark_) {
      mass_ = std::make_shared<Eigen::SimplicialLDLT<Sparse> >(restrict(m_, free_));
      if(mass_->info() != Eigen::Success)
        throw std::runtime_error(std::string(where) + ": the mass matrix could not be factorized (is the mass positive?)");
    }
    factorized_ = true;
  }
  // solves on the free degrees of freedom; the fixed ones get 0
  Coords solve_free(const std::shared_ptr<Eigen::SimplicialLDLT<Sparse> >& solver, const Coords& rhs, const char* where) const
  {
    Coords rf(Eigen::Index(free_.size()), 3);
    for(std::size_t r = 0; r < free_.size(); ++r)
      rf.row(Eigen::Index(r)) = rhs.row(free_[r]);
    const Coords sol = solver->solve(rf);
    if(!sol.allFinite())
      throw std::runtime_error(std::string(where) + ": the step diverged (a coordinate is not finite)");
    Coords r = Coords::Zero(rhs.rows(), 3);
    for(std::size_t k = 0; k < free_.size(); ++k)
      r.row(free_[k]) = sol.row(Eigen::Index(k));
    return r;
  }

  Sparse m_, d_, k_;
  Coords u_, v_, a_;
  std::vector<bool> fixed_;
  std::vector<Eigen::Index> free_;
  double dt_ = 0.1;
  bool newmark_ = false, factorized_ = false, have_acceleration_ = false;
  std::shared_ptr<Eigen::SimplicialLDLT<Sparse> > s_, mass_;
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
