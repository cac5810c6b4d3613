// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: a D-dimensional regular grid of doubles (the storage of the image fields), with
// multilinear interpolation, central-difference gradients, separable Gaussian smoothing and the
// clamped extension outside the grid.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_REGULAR_GRID_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_REGULAR_GRID_H

#include <DeformableSurface/internal/checks.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

template <int D>
class Regular_grid
{
public:
  using Index = std::array<std::size_t, D>;
  using Coords = std::array<double, D>;

  Regular_grid() = default;

  /// `values` in x-fastest order (`i + nx (j + ny k)`). Throws on an empty grid, a non-positive
  /// spacing, a size mismatch or a non-finite value.
  Regular_grid(const Index& dims, const Coords& spacing, const Coords& origin, std::vector<double> values,
               const char* where)
    : dims_(dims), spacing_(spacing), origin_(origin), values_(std::move(values))
  {
    std::size_t n = 1;
    for(int a = 0; a < D; ++a) {
      if(dims_[a] == 0)
        throw_invalid_argument(where, "the image is empty (a dimension is 0)");
      check_positive(spacing_[a], where, "spacing");
      if(!std::isfinite(origin_[a]))
        throw_invalid_argument(where, "the origin is not finite");
      if(dims_[a] > std::numeric_limits<std::size_t>::max() / n)
        throw_invalid_argument(where, "the dimensions are too large (their product overflows)");
      n *= dims_[a];
    }
    if(values_.size() != n)
      throw_invalid_argument(where, "expected " + std::to_string(n) + " values, got " +
                                      std::to_string(values_.size()));
    for(std::size_t i = 0; i < n; ++i)
      if(!std::isfinite(values_[i]))
        throw_invalid_argument(where, "value " + std::to_string(i) + " is not finite");
    stride_[0] = 1;
    for(int a = 1; a < D; ++a)
      stride_[a] = stride_[a - 1] * dims_[a - 1];
    for(int a = 0; a < D; ++a)
      inv_spacing_[a] = 1 / spacing_[a];
  }

  const Index& dims() const { return dims_; }
  const Coords& spacing() const { return spacing_; }
  const Coords& origin() const { return origin_; }
  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return values_.size(); }

  std::size_t linear(const Index& i) const
  {
    std::size_t l = 0;
    for(int a = 0; a < D; ++a)
      l += i[a] * stride_[a];
    return l;
  }
  double at(const Index& i) const { return values_[linear(i)]; }

  /// Whether `p` lies in the box spanned by the sample positions.
  bool contains(const Coords& p) const
  {
    for(int a = 0; a < D; ++a) {
      const double t = (p[a] - origin_[a]) / spacing_[a];
      if(!(t >= 0 && t <= double(dims_[a] - 1)))
        return false;
    }
    return true;
  }

  /// Multilinear interpolation; outside the box, the value at the closest point of the box.
  double value(const Coords& p) const
  {
    Index base;
    Coords frac;
    locate(p, base, frac, nullptr);
    if(at_sample(frac))
      return at(base);
    double v = 0;
    for(unsigned c = 0; c < (1u << D); ++c) {
      double w = 1;
      Index i = base;
      for(int a = 0; a < D; ++a) {
        if(c & (1u << a)) {
          w *= frac[a];
          i[a] = (std::min)(i[a] + 1, dims_[a] - 1);
        } else {
          w *= 1 - frac[a];
        }
      }
      if(w != 0)
        v += w * at(i);
    }
    return v;
  }

  /// The central-difference gradient at a sample (one-sided at the border, 0 along an axis of size 1).
  Coords sample_gradient(const Index& i) const
  {
    Coords g;
    const std::size_t l = linear(i);
    for(int a = 0; a < D; ++a) {
      const std::size_t n = dims_[a], s = stride_[a];
      if(n < 2)
        g[a] = 0;
      else if(i[a] > 0 && i[a] + 1 < n)
        g[a] = (values_[l + s] - values_[l - s]) * (0.5 * inv_spacing_[a]);
      else if(i[a] == 0)
        g[a] = (values_[l + s] - values_[l]) * inv_spacing_[a];
      else
        g[a] = (values_[l] - values_[l - s]) * inv_spacing_[a];
    }
    return g;
  }

  /// The multilinear interpolation of the sample gradients. Outside the box the field is extended
  /// by the value of the closest point of the box, so its gradient there has no component along the
  /// axes on which the point is outside.
  Coords gradient(const Coords& p) const
  {
    Index base;
    Coords frac;
    std::array<bool, D> outside;
    locate(p, base, frac, &outside);
    Coords g;
    if(at_sample(frac)) {
      g = sample_gradient(base);
    } else {
      g.fill(0);
      for(unsigned c = 0; c < (1u << D); ++c) {
        double w = 1;
        Index i = base;
        for(int a = 0; a < D; ++a) {
          if(c & (1u << a)) {
            w *= frac[a];
            i[a] = (std::min)(i[a] + 1, dims_[a] - 1);
          } else {
            w *= 1 - frac[a];
          }
        }
        if(w == 0)
          continue;
        const Coords gi = sample_gradient(i);
        for(int a = 0; a < D; ++a)
          g[a] += w * gi[a];
      }
    }
    for(int a = 0; a < D; ++a)
      if(outside[a])
        g[a] = 0;
    return g;
  }

  /// The grid of `f(value)` for every sample.
  template <class F>
  Regular_grid map(const F& f) const
  {
    Regular_grid r = *this;
    for(double& v : r.values_)
      v = f(v);
    return r;
  }

  /// The grid of `f(value, gradient)` for every sample (the sample gradients).
  template <class F>
  Regular_grid map_with_gradient(const F& f) const
  {
    Regular_grid r = *this;
    Index i{};
    for(std::size_t l = 0; l < values_.size(); ++l) {
      r.values_[l] = f(values_[l], sample_gradient(i));
      for(int a = 0; a < D; ++a) {
        if(++i[a] < dims_[a])
          break;
        i[a] = 0;
      }
    }
    return r;
  }

  /// Separable Gaussian smoothing with standard deviation `sigma` (world units) on every axis; the
  /// kernel is truncated at 3 sigma and normalised, the border samples are replicated. Throws when
  /// 3 sigma spans more than 2^20 samples along an axis.
  Regular_grid gaussian_smoothed(double sigma, const char* where) const
  {
    Regular_grid r = *this;
    if(sigma == 0)
      return r;
    for(int a = 0; a < D; ++a)
      if(!(3 * sigma / spacing_[a] <= double(1 << 20)))
        throw_invalid_argument(where, "parameter 'sigma' is too large for the spacing (3 sigma spans more than 2^20 samples)");
    std::vector<double> line, out;
    for(int a = 0; a < D; ++a) {
      const double s = sigma / spacing_[a];
      const int radius = int(std::ceil(3 * s));
      if(radius == 0 || dims_[a] < 2)
        continue;
      std::vector<double> kernel(std::size_t(2 * radius + 1));
      double sum = 0;
      for(int t = -radius; t <= radius; ++t)
        sum += kernel[std::size_t(t + radius)] = std::exp(-0.5 * double(t) * double(t) / (s * s));
      for(double& w : kernel)
        w /= sum;
      const std::size_t n = dims_[a], stride = stride_[a];
      line.resize(n);
      out.resize(n);
      // every line along axis a starts at a sample whose coordinate a is 0
      for(std::size_t start = 0; start < r.values_.size(); ++start) {
        if((start / stride) % n != 0)
          continue;
        for(std::size_t t = 0; t < n; ++t)
          line[t] = r.values_[start + t * stride];
        for(std::size_t t = 0; t < n; ++t) {
          double v = 0;
          for(int o = -radius; o <= radius; ++o) {
            const long q = std::clamp(long(t) + o, 0L, long(n) - 1);
            v += kernel[std::size_t(o + radius)] * line[std::size_t(q)];
          }
          out[t] = v;
        }
        for(std::size_t t = 0; t < n; ++t)
          r.values_[start + t * stride] = out[t];
      }
    }
    return r;
  }

private:
  static bool at_sample(const Coords& frac)
  {
    for(int a = 0; a < D; ++a)
      if(frac[a] != 0)
        return false;
    return true;
  }

  // The cell of p (clamped to the box) and the fractional position in it.
  void locate(const Coords& p, Index& base, Coords& frac, std::array<bool, D>* outside) const
  {
    for(int a = 0; a < D; ++a) {
      double t = (p[a] - origin_[a]) * inv_spacing_[a];
      // a point at a sample (up to rounding) reads that sample alone
      const double nearest = std::round(t);
      if(std::abs(t - nearest) < 1e-9)
        t = nearest;
      const double tmax = double(dims_[a] - 1);
      bool out = false;
      if(!(t > 0)) { // also catches NaN
        out = t < 0;
        t = 0;
      } else if(t > tmax) {
        out = true;
        t = tmax;
      }
      std::size_t b = std::size_t(t);
      if(b + 1 >= dims_[a])
        b = dims_[a] >= 2 ? dims_[a] - 2 : 0;
      base[a] = b;
      frac[a] = dims_[a] >= 2 ? t - double(b) : 0;
      if(outside)
        (*outside)[a] = out;
    }
  }

  Index dims_{};
  Coords spacing_{};
  Coords inv_spacing_{};
  Coords origin_{};
  Index stride_{};
  std::vector<double> values_;
};

/// The edge-stopping field `g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)` of `image`, sampled on its grid.
template <int D>
Regular_grid<D> edge_stopping_grid(const Regular_grid<D>& image, double sigma, double lambda, const char* where)
{
  check_non_negative(sigma, where, "sigma");
  check_positive(lambda, where, "lambda");
  const double inv_l2 = 1.0 / (lambda * lambda);
  return image.gaussian_smoothed(sigma, where).map_with_gradient([inv_l2](double, const std::array<double, D>& g) {
    double n2 = 0;
    for(int a = 0; a < D; ++a)
      n2 += g[a] * g[a];
    return 1.0 / (1.0 + n2 * inv_l2);
  });
}

/// The potential `P = -c |grad(G_sigma * I)|` of `image`, sampled on its grid.
template <int D>
Regular_grid<D> potential_grid(const Regular_grid<D>& image, double sigma, double c, const char* where)
{
  check_non_negative(sigma, where, "sigma");
  if(!std::isfinite(c))
    throw_invalid_argument(where, "parameter 'c' must be finite");
  return image.gaussian_smoothed(sigma, where).map_with_gradient([c](double, const std::array<double, D>& g) {
    double n2 = 0;
    for(int a = 0; a < D; ++a)
      n2 += g[a] * g[a];
    return -c * std::sqrt(n2);
  });
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
