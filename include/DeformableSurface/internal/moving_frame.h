// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: moving frames along a curve (the rotation-minimizing frame by double reflection,
// the Frenet frame), shared by the rubber sweeper and the swept surfaces.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_MOVING_FRAME_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_MOVING_FRAME_H

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

#ifndef DOXYGEN_RUNNING // documented in rubber_sweeper.h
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

namespace internal {

// A trajectory behind a virtual interface, so that handles of different trajectory types live in
// one sweeper.
struct Trajectory_base
{
  virtual ~Trajectory_base() = default;
  virtual Vec3 point(double t) const = 0;
  virtual Vec3 derivative(double t) const = 0;
  virtual Vec3 second_derivative(double t) const = 0;
};

template <class Trajectory>
struct Trajectory_holder final : Trajectory_base
{
  explicit Trajectory_holder(const Trajectory& t) : traj(t) {}
  Vec3 point(double t) const override { return vec3_of(traj.point(t)); }
  Vec3 derivative(double t) const override { return vec3_of(traj.derivative(t)); }
  Vec3 second_derivative(double t) const override { return vec3_of(traj.second_derivative(t)); }
  Trajectory traj;
};

// An orthonormal, right-handed frame: the unit tangent t and the normals n and b = t x n. The
// swept surfaces' F = [N B T] has the columns n, b, t (the profile's x, y, z axes); the rubber
// sweeper's local coordinates L(v) = F(0)^-1 (v - P(0)) are stored in the order (t, n, b).
struct Frame3
{
  Vec3 t, n, b;
};

// A frame with the unit tangent t and the normal n from the coordinate axis least aligned with t
// (the first such axis on a tie), projected into the plane orthogonal to t.
inline Frame3 any_frame(const Vec3& t)
{
  const int k = std::abs(t[0]) <= std::abs(t[1]) && std::abs(t[0]) <= std::abs(t[2]) ? 0 : (std::abs(t[1]) <= std::abs(t[2]) ? 1 : 2);
  Vec3 e{0, 0, 0};
  e[std::size_t(k)] = 1;
  Vec3 n = e - dot3(e, t) * t;
  n = (1 / norm3(n)) * n;
  return {t, n, cross3(t, n)};
}

// d / |d|, or `fallback` where that is not finite (d = 0: the curve stops)
inline Vec3 unit_or(const Vec3& d, const Vec3& fallback)
{
  const Vec3 u = (1 / norm3(d)) * d;
  return finite3(u) ? u : fallback;
}

// One step of the double reflection method from the frame `f` at `x0` to the point `x1` with the
// unit tangent `t1`.
inline Frame3 double_reflection(const Frame3& f, const Vec3& x0, const Vec3& x1, const Vec3& t1,
                                bool reorthonormalize = true)
{
  Vec3 r = f.n, t = f.t;
  const Vec3 v1 = x1 - x0;
  const double c1 = dot3(v1, v1);
  if(c1 > 1e-300) {
    r = r - (2 / c1 * dot3(v1, r)) * v1;
    t = t - (2 / c1 * dot3(v1, t)) * v1;
  }
  const Vec3 v2 = t1 - t;
  const double c2 = dot3(v2, v2);
  if(c2 > 1e-300)
    r = r - (2 / c2 * dot3(v2, r)) * v2;
  // the reflections keep the frame orthonormal; a long run of steps re-orthonormalizes against drift
  if(reorthonormalize) {
    r = r - dot3(r, t1) * t1;
    r = (1 / norm3(r)) * r;
  }
  return {t1, r, cross3(t1, r)};
}

// A trajectory with its moving frame, ready for the per-vertex map
// `T(v) = P(t) + F(t) F(0)^-1 (v - P(0))`.
class Swept_path
{
public:
  Swept_path() = default;

  // `first_normal`, when given, sets the normal N(0) of the frame where the Frenet frame does not
  // (projected into the normal plane at P(0)); by default it is any unit normal.
  Swept_path(std::shared_ptr<const Trajectory_base> curve, Moving_frame type, const char* where,
             const Vec3* first_normal = nullptr)
    : curve_(std::move(curve)), type_(type)
  {
    constexpr int M = 2048;
    step_ = 1.0 / M;
    samples_.resize(M + 1);
    length_ = 0;
    for(int j = 0; j <= M; ++j) {
      const double t = j * step_;
      Sample& s = samples_[std::size_t(j)];
      s.p = curve_->point(t);
      const Vec3 d = curve_->derivative(t);
      const Vec3 dd = curve_->second_derivative(t);
      if(!finite3(s.p) || !finite3(d) || !finite3(dd))
        throw_invalid_argument(where, "the trajectory has a non-finite point or derivative at t = " + std::to_string(t));
      const double nd = norm3(d);
      if(!(nd > 0))
        throw_invalid_argument(where, "the trajectory is degenerate: its derivative vanishes at t = " + std::to_string(t));
      s.d = d;
      s.tangent = (1 / nd) * d;
      if(j > 0)
        length_ += norm3(s.p - samples_[std::size_t(j - 1)].p);
    }
    if(!(length_ > 0))
      throw_invalid_argument(where, "the trajectory is degenerate: it has no length");
    // Frenet: where the curvature vanishes the frame is carried by double reflection from the
    // previous sample, and before the first sample with a curvature (a natural spline starts
    // straight) it is carried back from that sample, so that F(t) does not jump near t = 0
    int first = 0; // Frenet: the first sample with a curvature, whose frame is already set
    bool curved = false;
    if(type_ == Moving_frame::FRENET) {
      for(int j = 0; j <= M && !curved; ++j)
        if(frenet(j * step_, samples_[std::size_t(j)].frame)) {
          first = j;
          curved = true;
        }
      for(int j = first - 1; curved && j >= 0; --j)
        samples_[std::size_t(j)].frame = double_reflection(samples_[std::size_t(j + 1)].frame, samples_[std::size_t(j + 1)].p,
                                                           samples_[std::size_t(j)].p, samples_[std::size_t(j)].tangent);
    }
    for(int j = curved ? first + 1 : 0; j <= M; ++j) {
      Sample& s = samples_[std::size_t(j)];
      if(type_ == Moving_frame::FRENET && frenet(j * step_, s.frame))
        continue;
      if(j == 0)
        s.frame = first_normal ? frame_with_normal(s.tangent, *first_normal, where) : any_frame(s.tangent);
      else
        s.frame = double_reflection(samples_[std::size_t(j - 1)].frame, samples_[std::size_t(j - 1)].p, s.p, s.tangent);
    }
    first_curved_ = first * step_;
    p0_ = samples_[0].p;
    f0_ = samples_[0].frame;
  }

  Moving_frame frame_type() const { return type_; }
  const std::shared_ptr<const Trajectory_base>& curve() const { return curve_; }

  Vec3 point(double t) const { return curve_->point(t); }

  // F(t) at t in [0, 1]
  Frame3 frame(double t) const
  {
    Frame3 f;
    if(type_ == Moving_frame::FRENET && t >= first_curved_ && frenet(t, f))
      return f;
    const std::size_t j = std::min(samples_.size() - 1, std::size_t(std::max(0.0, t) / step_));
    const Sample& s = samples_[j];
    if(t == j * step_)
      return s.frame;
    // where P' vanishes between the samples (where it vanishes at a sample the constructor throws)
    // the tangent is the sample's: the last valid one
    return double_reflection(s.frame, s.p, curve_->point(t), unit_or(curve_->derivative(t), s.tangent));
  }

  // L(v) = F(0)^-1 (v - P(0))
  Vec3 local(const Vec3& v) const
  {
    const Vec3 d = v - p0_;
    return {dot3(f0_.t, d), dot3(f0_.n, d), dot3(f0_.b, d)};
  }

  // T(v) = P(t) + F(t) L(v). The rotation-minimizing frame comes from the sampled frames: P and
  // P' at t by cubic Hermite interpolation of the samples' exact values (exact at the samples, an
  // error of order step^4 elsewhere, step^3 times the jump of the third derivative at a spline
  // knot), then one double reflection from the sample below. The Frenet frame is evaluated on the
  // curve itself.
  Vec3 transform(double t, const Vec3& v) const
  {
    if(t <= 0)
      return v;
    const Vec3 l = local(v);
    Frame3 f;
    Vec3 p;
    if(type_ == Moving_frame::FRENET) {
      f = frame(t);
      p = curve_->point(t);
    } else {
      const double x = std::min(t, 1.0) / step_;
      const std::size_t j = std::min(samples_.size() - 2, std::size_t(x));
      const double u = x - double(j);
      const Sample& a = samples_[j];
      if(u == 0) {
        f = a.frame;
        p = a.p;
      } else {
        const Sample& b = samples_[j + 1];
        const double u2 = u * u, u3 = u2 * u;
        p = (2 * u3 - 3 * u2 + 1) * a.p + (step_ * (u3 - 2 * u2 + u)) * a.d + (3 * u2 - 2 * u3) * b.p +
            (step_ * (u3 - u2)) * b.d;
        const Vec3 d = ((6 * u2 - 6 * u) / step_) * (a.p - b.p) + (3 * u2 - 4 * u + 1) * a.d + (3 * u2 - 2 * u) * b.d;
        f = double_reflection(a.frame, a.p, p, unit_or(d, a.tangent), false); // the sample's tangent where d = 0
      }
    }
    return p + l[0] * f.t + l[1] * f.n + l[2] * f.b;
  }

private:
  struct Sample
  {
    Vec3 p, d, tangent; // P, P' and P' / |P'|
    Frame3 frame;
  };

  static Frame3 frame_with_normal(const Vec3& t, const Vec3& normal, const char* where)
  {
    const Vec3 n = normal - dot3(normal, t) * t;
    const double l = norm3(n);
    if(!(l > 1e-12 * norm3(normal)) || !finite3(normal))
      throw_invalid_argument(where, "the first normal must be finite and not parallel to the tangent P'(0)");
    return {t, (1 / l) * n, cross3(t, (1 / l) * n)};
  }

  // The Frenet frame at t; false where the curvature (relative to the length) vanishes.
  bool frenet(double t, Frame3& f) const
  {
    const Vec3 d = curve_->derivative(t), dd = curve_->second_derivative(t);
    const Vec3 c = cross3(d, dd);
    const double nd = norm3(d), nc = norm3(c);
    if(!(nc / (nd * nd * nd) * length_ > 1e-6))
      return false;
    f.t = (1 / nd) * d;
    f.b = (1 / nc) * c;
    f.n = cross3(f.b, f.t);
    return true;
  }

  std::shared_ptr<const Trajectory_base> curve_;
  Moving_frame type_ = Moving_frame::ROTATION_MINIMIZING;
  std::vector<Sample> samples_;
  double step_ = 1;
  double first_curved_ = 0; // Frenet: the parameter of the first sample with a curvature
  double length_ = 0;
  Vec3 p0_{0, 0, 0};
  Frame3 f0_;
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
