// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_MULTI_VIEW_RECONSTRUCTION_H
#define CGAL_DEFORMABLE_SURFACE_MULTI_VIEW_RECONSTRUCTION_H

/// \file multi_view_reconstruction.h
/// Surface reconstruction from calibrated colour images by the intelligent flow: pinhole cameras,
/// RGB images with a foreground mask, a z-buffer renderer of textured meshes, the photo-consistency
/// of a surface point seen by the views that see it, and the weighted minimal surface flow that it
/// drives from a box down onto the object, coarse to fine.

#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/deforming_surface.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/vec3.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>


namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceFields
  Where a camera sees a point: the pixel coordinates `(u, v)` (the pixel `(i, j)` covers
  `[i, i + 1) x [j, j + 1)`, its centre is at `(i + 0.5, j + 0.5)`; `u` to the right, `v` down) and
  the depth (the distance along the optical axis). A depth that is not positive means that the
  point is behind the camera, and then `u` and `v` mean nothing.
*/
struct Image_point
{
  double u = 0;     ///< the column coordinate, in pixels
  double v = 0;     ///< the row coordinate, in pixels
  double depth = 0; ///< the depth along the optical axis, in world units
};

/*!
  \ingroup PkgDeformableSurfaceFields

  A calibrated pinhole camera: the intrinsics (focal lengths `fx`, `fy`, principal point `cx`, `cy`,
  all in pixels, and the image size `width` x `height`) and the pose (the world-to-camera rotation
  `R` and the camera centre `C`). A world point `p` has the camera coordinates `x = R (p - C)` (`x`
  to the right of the image, `y` down, `z` forward along the optical axis) and is seen at the pixel
  coordinates `u = fx x / z + cx`, `v = fy y / z + cy`, with the depth `z`.

  \tparam GeomTraits a model of `Kernel` (its `Point_3` and `Vector_3`).
*/
template <class GeomTraits>
class Pinhole_camera_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                  ///< the kernel
  using Point_3 = typename GeomTraits::Point_3;   ///< its point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< its vector type
  /// A 3 x 3 matrix, row by row.
  using Rotation = std::array<std::array<double, 3>, 3>;
  /// @}

  /*!
    The camera of focal lengths `fx`, `fy` and principal point `cx`, `cy` (pixels), of images of
    `width` x `height` pixels, whose world-to-camera rotation is `world_to_camera` (its rows are the
    camera's right, down and forward axes in world coordinates) and whose centre is `centre`.

    \throws std::invalid_argument if a focal length is not positive and finite, the principal point or
    the centre is not finite, the image size is zero, or the rotation is not orthonormal with
    determinant +1 (to 1e-6).
  */
  Pinhole_camera_3(double fx, double fy, double cx, double cy, std::size_t width, std::size_t height,
                   const Rotation& world_to_camera, const Point_3& centre)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), width_(width), height_(height), r_(world_to_camera), c_(internal::vec3_of(centre))
  {
    constexpr const char* where = "Pinhole_camera_3";
    internal::check_positive(fx, where, "fx");
    internal::check_positive(fy, where, "fy");
    if(!std::isfinite(cx) || !std::isfinite(cy))
      internal::throw_invalid_argument(where, "the principal point must be finite");
    if(width == 0 || height == 0) {
      std::ostringstream os;
      os << "the image size must not be zero (got " << width << " x " << height << ")";
      internal::throw_invalid_argument(where, os.str());
    }
    if(!internal::finite3(c_))
      internal::throw_invalid_argument(where, "the centre must be finite");
    double worst = 0;
    for(int a = 0; a < 3; ++a)
      for(int b = 0; b < 3; ++b) {
        double d = 0;
        for(int k = 0; k < 3; ++k)
          d += r_[a][k] * r_[b][k];
        worst = (std::max)(worst, std::abs(d - (a == b ? 1.0 : 0.0)));
      }
    const internal::Vec3 x{r_[0][0], r_[0][1], r_[0][2]}, y{r_[1][0], r_[1][1], r_[1][2]}, z{r_[2][0], r_[2][1], r_[2][2]};
    if(!(worst < 1e-6) || !(internal::dot3(internal::cross3(x, y), z) > 0))
      internal::throw_invalid_argument(where, "the rotation must be orthonormal with determinant +1");
  }

  /*!
    The camera at `eye` looking at `target`, with `up` projecting upwards in its images, a vertical
    field of view of `vertical_fov_degrees` and square pixels (`fx = fy = (height / 2) /
    tan(fov / 2)`, the principal point at the centre of the image).

    \throws std::invalid_argument if a point or `up` is not finite, `eye == target`, `up` is parallel
    to the viewing direction, the field of view is not in `(0, 180)` degrees or the size is zero.
  */
  static Pinhole_camera_3 look_at(const Point_3& eye, const Point_3& target, const Vector_3& up,
                                  double vertical_fov_degrees, std::size_t width, std::size_t height)
  {
    constexpr const char* where = "Pinhole_camera_3::look_at";
    const internal::Vec3 e = internal::vec3_of(eye), t = internal::vec3_of(target), u = internal::vec3_of(up);
    if(!internal::finite3(e) || !internal::finite3(t) || !internal::finite3(u))
      internal::throw_invalid_argument(where, "the eye, the target and the up vector must be finite");
    if(!(vertical_fov_degrees > 0 && vertical_fov_degrees < 180))
      internal::throw_invalid_argument(where, "parameter 'vertical_fov_degrees' must be in (0, 180)");
    const internal::Vec3 d = t - e;
    const double l = internal::norm3(d);
    if(!(l > 0))
      internal::throw_invalid_argument(where, "the eye and the target must differ");
    const internal::Vec3 forward = (1 / l) * d;
    const internal::Vec3 right = internal::cross3(forward, u);
    const double lr = internal::norm3(right);
    if(!(lr > 1e-9 * internal::norm3(u)) || !(internal::norm3(u) > 0))
      internal::throw_invalid_argument(where, "the up vector must not be null or parallel to the viewing direction");
    const internal::Vec3 x = (1 / lr) * right;
    const internal::Vec3 y = internal::cross3(forward, x); // down
    const Rotation r{{{x[0], x[1], x[2]}, {y[0], y[1], y[2]}, {forward[0], forward[1], forward[2]}}};
    const double f = 0.5 * double(height) / std::tan(0.5 * vertical_fov_degrees * CGAL_PI / 180);
    return Pinhole_camera_3(f, f, 0.5 * double(width), 0.5 * double(height), width, height, r, eye);
  }

  /// \name Access
  /// @{
  double fx() const { return fx_; }              ///< the horizontal focal length, in pixels
  double fy() const { return fy_; }              ///< the vertical focal length, in pixels
  double cx() const { return cx_; }              ///< the column of the principal point
  double cy() const { return cy_; }              ///< the row of the principal point
  std::size_t width() const { return width_; }   ///< the image width, in pixels
  std::size_t height() const { return height_; } ///< the image height, in pixels
  const Rotation& rotation() const { return r_; } ///< the world-to-camera rotation
  /// The camera centre.
  Point_3 centre() const { return Point_3(c_[0], c_[1], c_[2]); }
  /// The optical axis (unit, forward) in world coordinates.
  Vector_3 viewing_direction() const { return Vector_3(r_[2][0], r_[2][1], r_[2][2]); }
  /// @}

  /// \name Projection
  /// @{

  /// Where the camera sees `p` (see `Image_point`).
  Image_point project(const Point_3& p) const { return project(internal::vec3_of(p)); }

  /// Whether the pixel coordinates `(u, v)` lie in the image, `[0, width] x [0, height]`.
  bool contains(double u, double v) const { return u >= 0 && v >= 0 && u <= double(width_) && v <= double(height_); }

  /// The unit direction, in world coordinates, of the ray from the centre through the pixel
  /// coordinates `(u, v)` (`(i + 0.5, j + 0.5)` for the centre of the pixel `(i, j)`).
  Vector_3 ray_direction(double u, double v) const
  {
    const internal::Vec3 d = ray(u, v);
    const double l = internal::norm3(d);
    return Vector_3(d[0] / l, d[1] / l, d[2] / l);
  }

  /*!
    The camera of the images downsampled by `2^levels` (`Rgb_image::downsampled()` applied `levels`
    times): the focal lengths and the principal point divided by `2^levels`, the size halved
    (rounded up) `levels` times, the same pose.
  */
  Pinhole_camera_3 downsampled(unsigned levels = 1) const
  {
    Pinhole_camera_3 c = *this;
    for(unsigned l = 0; l < levels; ++l) {
      c.fx_ /= 2, c.fy_ /= 2, c.cx_ /= 2, c.cy_ /= 2;
      c.width_ = (c.width_ + 1) / 2, c.height_ = (c.height_ + 1) / 2;
    }
    return c;
  }
  /// @}

  /// \cond SKIP_IN_MANUAL
  Image_point project(const internal::Vec3& p) const
  {
    const internal::Vec3 d = p - c_;
    const double x = r_[0][0] * d[0] + r_[0][1] * d[1] + r_[0][2] * d[2];
    const double y = r_[1][0] * d[0] + r_[1][1] * d[1] + r_[1][2] * d[2];
    const double z = r_[2][0] * d[0] + r_[2][1] * d[1] + r_[2][2] * d[2];
    Image_point q;
    q.depth = z;
    if(z != 0) {
      q.u = fx_ * x / z + cx_;
      q.v = fy_ * y / z + cy_;
    }
    return q;
  }
  // the ray through (u, v), scaled so that its component along the optical axis is 1 (a point
  // at the parameter t along it has the depth t)
  internal::Vec3 ray(double u, double v) const
  {
    const double x = (u - cx_) / fx_, y = (v - cy_) / fy_;
    return {r_[0][0] * x + r_[1][0] * y + r_[2][0], r_[0][1] * x + r_[1][1] * y + r_[2][1],
            r_[0][2] * x + r_[1][2] * y + r_[2][2]};
  }
  const internal::Vec3& centre_vec() const { return c_; }
  /// \endcond

private:
  double fx_, fy_, cx_, cy_;
  std::size_t width_, height_;
  Rotation r_;
  internal::Vec3 c_;
};

/*!
  \ingroup PkgDeformableSurfaceFields

  A colour image of `width` x `height` pixels, red, green and blue as doubles in `[0, 1]`, row by
  row from the top, with a foreground mask: a weight in `[0, 1]` per pixel (1 where the object
  covers the pixel, 0 on the background; fractions after `downsampled()`). Pixel `(i, j)` is column
  `i`, row `j`, centred at `(i + 0.5, j + 0.5)` in pixel coordinates (see `Image_point`).
*/
class Rgb_image
{
public:
  /// A colour: red, green, blue in `[0, 1]`.
  using Colour = std::array<double, 3>;

  /// An empty image (0 x 0).
  Rgb_image() = default;

  /// An image of `width` x `height` pixels of the colour `fill`, all background (mask 0).
  /// \throws std::invalid_argument if the size is zero or `fill` is not in `[0, 1]`.
  Rgb_image(std::size_t width, std::size_t height, const Colour& fill = Colour{{0, 0, 0}})
    : width_(width), height_(height)
  {
    if(width == 0 || height == 0)
      internal::throw_invalid_argument("Rgb_image", "the image size must not be zero");
    check_colour(fill, "Rgb_image");
    pixels_.assign(width * height, fill);
    mask_.assign(width * height, 0.0);
  }

  /// \name Access
  /// @{
  std::size_t width() const { return width_; }   ///< the width, in pixels
  std::size_t height() const { return height_; } ///< the height, in pixels
  bool empty() const { return pixels_.empty(); } ///< whether the image has no pixel
  /// The colour of the pixel `(i, j)` (column, row).
  const Colour& colour(std::size_t i, std::size_t j) const { return pixels_[i + width_ * j]; }
  /// Sets the colour of the pixel `(i, j)`. \throws std::invalid_argument if `c` is not in `[0, 1]`.
  void set_colour(std::size_t i, std::size_t j, const Colour& c)
  {
    check_colour(c, "Rgb_image::set_colour");
    pixels_[i + width_ * j] = c;
  }
  /// The mask weight of the pixel `(i, j)`.
  double mask(std::size_t i, std::size_t j) const { return mask_[i + width_ * j]; }
  /// Sets the mask weight of the pixel `(i, j)`, clamped to `[0, 1]` (NaN is 0).
  void set_mask(std::size_t i, std::size_t j, double m)
  {
    mask_[i + width_ * j] = m > 0 ? (m < 1 ? m : 1.0) : 0.0;
  }
  /// Whether the pixel `(i, j)` is foreground (its mask weight is at least 0.5).
  bool is_foreground(std::size_t i, std::size_t j) const { return mask(i, j) >= 0.5; }
  /// @}

  /// \name Sampling
  /// @{

  /// The colour at the pixel coordinates `(u, v)`, bilinear between the four nearest pixel centres
  /// (clamped to the image).
  Colour colour_at(double u, double v) const
  {
    std::size_t i0, j0, i1, j1;
    double a, b;
    cell(u, v, i0, j0, i1, j1, a, b);
    Colour c;
    for(std::size_t k = 0; k < 3; ++k)
      c[k] = (1 - b) * ((1 - a) * colour(i0, j0)[k] + a * colour(i1, j0)[k]) +
             b * ((1 - a) * colour(i0, j1)[k] + a * colour(i1, j1)[k]);
    return c;
  }
  /// The colour of the foreground at the pixel coordinates `(u, v)`: bilinear as `colour_at()`, the
  /// weight of each of the four pixels multiplied by its mask weight (so that the background does
  /// not bleed into the colours near the silhouette); `colour_at()` where the four have no weight.
  Colour foreground_colour_at(double u, double v) const
  {
    std::size_t i0, j0, i1, j1;
    double a, b;
    cell(u, v, i0, j0, i1, j1, a, b);
    const double w[4] = {(1 - a) * (1 - b) * mask(i0, j0), a * (1 - b) * mask(i1, j0), (1 - a) * b * mask(i0, j1),
                         a * b * mask(i1, j1)};
    const double total = w[0] + w[1] + w[2] + w[3];
    if(!(total > 0))
      return colour_at(u, v);
    Colour c;
    for(std::size_t k = 0; k < 3; ++k)
      c[k] = (w[0] * colour(i0, j0)[k] + w[1] * colour(i1, j0)[k] + w[2] * colour(i0, j1)[k] + w[3] * colour(i1, j1)[k]) / total;
    return c;
  }
  /// The mask weight at the pixel coordinates `(u, v)`, bilinear as `colour_at()`.
  double mask_at(double u, double v) const
  {
    std::size_t i0, j0, i1, j1;
    double a, b;
    cell(u, v, i0, j0, i1, j1, a, b);
    return (1 - b) * ((1 - a) * mask(i0, j0) + a * mask(i1, j0)) + b * ((1 - a) * mask(i0, j1) + a * mask(i1, j1));
  }
  /// @}

  /// The image at half the resolution, `ceil(width / 2)` x `ceil(height / 2)`: each pixel the mean
  /// colour and mask weight of the (up to) 2 x 2 pixels that it covers.
  Rgb_image downsampled() const
  {
    Rgb_image out;
    out.width_ = (width_ + 1) / 2;
    out.height_ = (height_ + 1) / 2;
    out.pixels_.assign(out.width_ * out.height_, Colour{{0, 0, 0}});
    out.mask_.assign(out.width_ * out.height_, 0.0);
    for(std::size_t j = 0; j < out.height_; ++j)
      for(std::size_t i = 0; i < out.width_; ++i) {
        Colour c{{0, 0, 0}};
        double m = 0, n = 0;
        for(std::size_t dj = 0; dj < 2; ++dj)
          for(std::size_t di = 0; di < 2; ++di) {
            const std::size_t x = 2 * i + di, y = 2 * j + dj;
            if(x >= width_ || y >= height_)
              continue;
            for(std::size_t k = 0; k < 3; ++k)
              c[k] += colour(x, y)[k];
            m += mask(x, y);
            n += 1;
          }
        for(std::size_t k = 0; k < 3; ++k)
          c[k] /= n;
        out.pixels_[i + out.width_ * j] = c;
        out.mask_[i + out.width_ * j] = m / n;
      }
    return out;
  }

private:
  static void check_colour(const Colour& c, const char* where)
  {
    for(double x : c)
      if(!(x >= 0 && x <= 1))
        internal::throw_invalid_argument(where, "a colour must have its components in [0, 1]");
  }
  void cell(double u, double v, std::size_t& i0, std::size_t& j0, std::size_t& i1, std::size_t& j1, double& a,
            double& b) const
  {
    const double x = std::clamp(u - 0.5, 0.0, double(width_ - 1)), y = std::clamp(v - 0.5, 0.0, double(height_ - 1));
    i0 = (std::min)(std::size_t(x), width_ - 1);
    j0 = (std::min)(std::size_t(y), height_ - 1);
    i1 = (std::min)(i0 + 1, width_ - 1);
    j1 = (std::min)(j0 + 1, height_ - 1);
    a = x - double(i0);
    b = y - double(j0);
  }

  std::size_t width_ = 0, height_ = 0;
  std::vector<Colour> pixels_;
  std::vector<double> mask_;
};

/*!
  \ingroup PkgDeformableSurfaceFields
  What `render_view()` makes: the image (colours, and the mask of the pixels that the surface
  covers) and the depth map (the depth of the surface at each pixel centre, `+infinity` where no
  surface is seen), row by row as the image.
*/
struct Rendered_view
{
  Rgb_image image;           ///< the colours and the mask
  std::vector<double> depth; ///< the depth per pixel, `+infinity` on the background
  /// The depth at the pixel `(i, j)`.
  double depth_at(std::size_t i, std::size_t j) const { return depth[i + image.width() * j]; }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The z-buffer of `tm` seen by `camera`: per pixel, the depth of the nearest surface point along
// the ray through the pixel centre, and the point itself. A triangle in front of the camera is
// rasterized in the image (its pixel centres by their barycentric coordinates in the image, the
// depth by the perspective-correct interpolation of 1 / depth, exact for a plane); a triangle that
// crosses the camera's plane is intersected with the ray of every pixel (Moller-Trumbore).
template <class TriangleMesh, class GeomTraits>
void z_buffer(const TriangleMesh& tm, const Pinhole_camera_3<GeomTraits>& camera, std::vector<double>& depth,
              std::vector<Vec3>* hits)
{
  const std::size_t w = camera.width(), h = camera.height();
  const double inf = std::numeric_limits<double>::infinity();
  depth.assign(w * h, inf);
  if(hits != nullptr)
    hits->assign(w * h, Vec3{{0, 0, 0}});
  const auto vpm = get(CGAL::vertex_point, tm);
  const Vec3 c = camera.centre_vec();
  const auto keep = [&](std::size_t i, std::size_t j, double t) {
    const std::size_t k = i + w * j;
    if(t > 0 && t < depth[k]) {
      depth[k] = t;
      if(hits != nullptr)
        (*hits)[k] = c + t * camera.ray(double(i) + 0.5, double(j) + 0.5);
    }
  };
  for(auto f : faces(tm)) {
    const auto g = halfedge(f, tm);
    const Vec3 a = vec3_of(get(vpm, source(g, tm))), b = vec3_of(get(vpm, target(g, tm))),
               d = vec3_of(get(vpm, target(next(g, tm), tm)));
    const Image_point pa = camera.project(a), pb = camera.project(b), pd = camera.project(d);
    if(!(pa.depth > 0) && !(pb.depth > 0) && !(pd.depth > 0))
      continue;
    if(pa.depth > 0 && pb.depth > 0 && pd.depth > 0) {
      const double area = (pb.u - pa.u) * (pd.v - pa.v) - (pd.u - pa.u) * (pb.v - pa.v);
      if(!(std::abs(area) > 0) || !std::isfinite(area))
        continue;
      const double umin = (std::min)({pa.u, pb.u, pd.u}), umax = (std::max)({pa.u, pb.u, pd.u});
      const double vmin = (std::min)({pa.v, pb.v, pd.v}), vmax = (std::max)({pa.v, pb.v, pd.v});
      if(!(umax >= 0 && vmax >= 0 && umin <= double(w) && vmin <= double(h)))
        continue;
      const long i0 = (std::max)(0L, long(std::floor(umin - 0.5))), i1 = (std::min)(long(w) - 1, long(std::ceil(umax - 0.5)));
      const long j0 = (std::max)(0L, long(std::floor(vmin - 0.5))), j1 = (std::min)(long(h) - 1, long(std::ceil(vmax - 0.5)));
      const double za = 1 / pa.depth, zb = 1 / pb.depth, zd = 1 / pd.depth;
      for(long j = j0; j <= j1; ++j)
        for(long i = i0; i <= i1; ++i) {
          const double x = double(i) + 0.5, y = double(j) + 0.5;
          const double wa = ((pb.u - x) * (pd.v - y) - (pd.u - x) * (pb.v - y)) / area;
          const double wb = ((pd.u - x) * (pa.v - y) - (pa.u - x) * (pd.v - y)) / area;
          const double wd = 1 - wa - wb;
          if(wa < 0 || wb < 0 || wd < 0)
            continue;
          keep(std::size_t(i), std::size_t(j), 1 / (wa * za + wb * zb + wd * zd));
        }
      continue;
    }
    // the triangle crosses the plane of the camera: Moller-Trumbore on the ray of every pixel,
    // c + t r with the depth t
    const Vec3 e1 = b - a, e2 = d - a, s = c - a;
    const double scale = norm3(e1) * norm3(e2);
    for(std::size_t j = 0; j < h; ++j)
      for(std::size_t i = 0; i < w; ++i) {
        const Vec3 r = camera.ray(double(i) + 0.5, double(j) + 0.5);
        const Vec3 p = cross3(r, e2);
        const double det = dot3(e1, p);
        if(!(std::abs(det) > 1e-14 * scale * norm3(r)))
          continue;
        const double x = dot3(s, p) / det;
        if(x < 0 || x > 1)
          continue;
        const Vec3 q = cross3(s, e1);
        const double y = dot3(r, q) / det;
        if(y < 0 || x + y > 1)
          continue;
        keep(i, j, dot3(e2, q) / det);
      }
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceFields

  Renders the triangle mesh `tm` seen by `camera`: a z-buffer of the surface points on the rays
  through the pixel centres (the nearest in front of the camera wins; the depth of a triangle by the
  perspective-correct interpolation of `1 / depth` in the image, which is exact for a plane, and by
  the exact ray-triangle intersection for a triangle that crosses the plane of the camera), the colour
  of a covered pixel `colour_of_point(p)` at its surface point `p` (a solid texture, called once per
  covered pixel), its mask weight 1; the other pixels have the colour `background`, the mask weight
  0 and the depth `+infinity`. No shading: a view of the texture alone, as the photo-consistency
  expects of a Lambertian surface under a uniform light.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces and an internal `vertex_point` map.
  \tparam ColourFunction a callable `std::array<double, 3>(const GeomTraits::Point_3&)`, its values in `[0, 1]`
          (clamped).

  \throws std::invalid_argument if `background` is not in `[0, 1]` or a colour is not finite.
*/
template <class TriangleMesh, class ColourFunction, class GeomTraits>
Rendered_view render_view(const TriangleMesh& tm, const ColourFunction& colour_of_point,
                          const Pinhole_camera_3<GeomTraits>& camera,
                          const Rgb_image::Colour& background = Rgb_image::Colour{{0, 0, 0}})
{
  Rendered_view out;
  out.image = Rgb_image(camera.width(), camera.height(), background);
  std::vector<internal::Vec3> hits;
  internal::z_buffer(tm, camera, out.depth, &hits);
  for(std::size_t j = 0; j < camera.height(); ++j)
    for(std::size_t i = 0; i < camera.width(); ++i) {
      const std::size_t k = i + camera.width() * j;
      if(!std::isfinite(out.depth[k]))
        continue;
      const internal::Vec3& p = hits[k];
      Rgb_image::Colour c = colour_of_point(typename GeomTraits::Point_3(p[0], p[1], p[2]));
      for(double& x : c) {
        if(!std::isfinite(x))
          internal::throw_invalid_argument("render_view", "the colour of a surface point is not finite");
        x = std::clamp(x, 0.0, 1.0);
      }
      out.image.set_colour(i, j, c);
      out.image.set_mask(i, j, 1);
    }
  return out;
}

/*!
  \ingroup PkgDeformableSurfaceFields
  A calibrated view: a camera and the colour image (with its foreground mask) that it took.
  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
struct Calibrated_view_3
{
  Pinhole_camera_3<GeomTraits> camera; ///< the camera
  Rgb_image image;                     ///< its image, of the camera's size

  /// The view of `camera` with `image`.
  /// \throws std::invalid_argument if the image is not of the camera's size.
  Calibrated_view_3(const Pinhole_camera_3<GeomTraits>& camera, Rgb_image image) : camera(camera), image(std::move(image))
  {
    const std::string what = size_mismatch();
    if(!what.empty())
      internal::throw_invalid_argument("Calibrated_view_3", what);
  }

  /// \cond SKIP_IN_MANUAL
  // empty when the image has the camera's size, else what is wrong
  std::string size_mismatch() const
  {
    if(image.width() == camera.width() && image.height() == camera.height())
      return std::string();
    std::ostringstream os;
    os << "the image is " << image.width() << " x " << image.height() << " pixels but its camera's is "
       << camera.width() << " x " << camera.height();
    return os.str();
  }
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The checks of a set of views: at least two, each image of its camera's size.
template <class GeomTraits>
void check_views(const std::vector<Calibrated_view_3<GeomTraits> >& views, const char* where)
{
  if(views.empty())
    throw_invalid_argument(where, "no views");
  if(views.size() < 2) {
    std::ostringstream os;
    os << "at least 2 views are needed (got " << views.size() << ")";
    throw_invalid_argument(where, os.str());
  }
  for(std::size_t i = 0; i < views.size(); ++i) {
    const std::string what = views[i].size_mismatch();
    if(!what.empty())
      throw_invalid_argument(where, "view " + std::to_string(i) + ": " + what);
    const auto& c = views[i].camera;
    if(!(c.fx() > 0 && c.fy() > 0 && std::isfinite(c.fx() + c.fy() + c.cx() + c.cy())) ||
       !finite3(c.centre_vec()))
      throw_invalid_argument(where, "camera " + std::to_string(i) + " is not finite");
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceFields
  What `Photo_consistency_3::evaluate()` found at a surface point.
*/
struct Photo_consistency_sample
{
  double value = 0;            ///< the photo-consistency `g` in `[0, 1]`
  std::size_t cameras = 0;     ///< the views whose colours were compared (`w_i > 0`)
  double variance = 0;         ///< their weighted colour variance `s^2` (see `Photo_consistency_3`)
  double effective_views = 0;  ///< their effective number `k = (sum_i w_i)^2 / sum_i w_i^2`
  double confidence = 0;       ///< the confidence `min(1, max(0, 4 (k - 1)))` of their comparison
  double silhouette = 1;       ///< the product `prod_i (1 - b_i)`: 1 inside every silhouette, 0 outside one seen head-on
  bool background = false;     ///< a view sees the point on its background (mask weight below 0.5, with `b_i > 0`)
  std::size_t background_view = 0; ///< the view with the largest `b_i`, when `background`
};

/*!
  \ingroup PkgDeformableSurfaceFields

  The photo-consistency of calibrated views at a surface point: the data weight `g` of the weighted
  minimal surface flow `F = g (v + H) - grad g . n` for a reconstruction from images (after
  Faugeras and Keriven's variational stereo, and Duan and Qin's multiple-view reconstruction by the
  intelligent flow). It combines the two cues of the views, their silhouettes and their colours.

  At a point `p` with the outward unit normal `n`, for each view `i` in front of which `p` lies
  (its camera centre `C_i`, `cos_i = n . (C_i - p) / |C_i - p|`, `m_i` the bilinear mask weight at
  the projection of `p`, 0 outside the image):

  - the silhouette: a point of the object projects inside every silhouette, whatever hides it, so a
    view that sees the background through `p` puts `p` outside the object. Its weight
    `b_i = min(1, max(0, 1 - 2 m_i)) min(1, max(0, (|cos_i| - cos_min) / 0.3))` (1 for a pure
    background pixel seen at more than 17 degrees off the grazing direction, 0 for a mask weight of
    0.5 or more; views near the grazing direction, for which the points of the surface lie on the
    silhouette's rim, count less), and `S = prod_i (1 - b_i)`;
  - the colours: a view sees the colour of `p` when it faces `p`, `cos_i > cos_min` (the
    `minimum_cosine`, 0.2 by default), and the current surface does not hide `p`: with depth maps
    of the current surface (`update_visibility()`: each pixel holds the smallest depth of the
    surface over the 3 x 3 pixels around it, so that the pixels next to an occluding contour, whose
    colours mix the occluder's, do not count as seeing what lies behind it), per pixel `j` of the
    four around the projection of `p` `a_ij = min(1, max(0, 2 - (z_i - D_ij) / tol))`, `z_i` the
    depth of `p`, `D_ij` the depth of the map (1 for a point of the surface itself, 0 for a point
    more than twice the `tolerance` behind the surface); `a_ij = 1` without depth maps; `a_i` is
    the bilinear sum of the `a_ij` and `c_i` the bilinear mean of the colours of the pixels, each
    weighted by its `a_ij` and its mask weight. The colour `c_i` has the weight
    `w_i = a_i min(1, max(0, 2 m_i - 1)) (cos_i - cos_min) / (1 - cos_min)` (a view at a grazing
    angle, which sees the texture foreshortened, and a pixel at the silhouette count less). With
    the weighted mean `c` and the weighted colour variance
    `s^2 = sum_i w_i |c_i - c|^2 / (3 sum_i w_i)` (the mean over the three channels), the effective
    number of views `k = (sum_i w_i)^2 / sum_i w_i^2` and the confidence
    `q = min(1, max(0, 4 (k - 1)))` (0 for a single view, 1 from `k = 1.25`), the colour
    disagreement is `P = q (1 - exp(-s^2 / sigma^2))`, `sigma` the `colour_sigma`.

  Then `g = 1 - (1 - P) S`: 1 where a view sees the background through `p` head-on, near 1 where
  the views disagree, near 0 where they agree (a point of a Lambertian surface) and 0 where fewer
  than two views see `p` inside every silhouette (no evidence either way: as in space carving, what
  the views cannot see is kept). So the views must see the whole object (its image inside every
  image) on a background that the masks tell apart.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Photo_consistency_3
{
public:
  /// \name Types
  /// @{
  using Geom_traits = GeomTraits;                  ///< the kernel
  using Point_3 = typename GeomTraits::Point_3;   ///< its point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< its vector type
  using View = Calibrated_view_3<GeomTraits>;     ///< a calibrated view
  /// @}

  /*!
    The photo-consistency of `views` with the colour scale `colour_sigma` (in colour units, the
    colours being in `[0, 1]`).
    \throws std::invalid_argument if there are fewer than 2 views, an image is not of its camera's
    size, `colour_sigma` is not positive, or `minimum_cosine` is not in `[0, 1)`.
  */
  Photo_consistency_3(std::vector<View> views, double colour_sigma, double minimum_cosine = 0.2)
    : views_(std::move(views)), sigma_(colour_sigma), cos_min_(minimum_cosine)
  {
    internal::check_views(views_, "Photo_consistency_3");
    internal::check_positive(colour_sigma, "Photo_consistency_3", "colour_sigma");
    if(!(minimum_cosine >= 0 && minimum_cosine < 1))
      internal::throw_invalid_argument("Photo_consistency_3", "parameter 'minimum_cosine' must be in [0, 1)");
  }

  /// The views.
  const std::vector<View>& views() const { return views_; }
  /// The colour scale `sigma`.
  double colour_sigma() const { return sigma_; }
  /// Whether depth maps of a current surface are used (see `update_visibility()`).
  bool has_visibility() const { return !depth_.empty(); }

  /*!
    Renders the depth map of `tm` (the current surface) in every view, each pixel then the smallest
    depth over the 3 x 3 pixels around it; from now on a point hidden by `tm` in a view, deeper than
    the map by more than `tolerance`, is not seen by that view.
    \tparam ConcurrencyTag the views are rendered in parallel with `CGAL::Parallel_tag`.
    \throws std::invalid_argument if `tolerance` is not positive.
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh>
  void update_visibility(const TriangleMesh& tm, double tolerance)
  {
    internal::check_positive(tolerance, "Photo_consistency_3::update_visibility", "tolerance");
    tolerance_ = tolerance;
    version_ = next_version();
    depth_.resize(views_.size());
    internal::parallel_for<ConcurrencyTag>(views_.size(), [&](std::size_t i) {
      std::vector<double> raw;
      internal::z_buffer(tm, views_[i].camera, raw, nullptr);
      // conservative: each pixel gets the smallest depth of the 3 x 3 pixels around it, so that a
      // pixel next to an occluding contour (whose colour mixes the occluder's) does not see behind it
      const std::size_t w = views_[i].camera.width(), h = views_[i].camera.height();
      depth_[i].assign(w * h, std::numeric_limits<double>::infinity());
      for(std::size_t y = 0; y < h; ++y)
        for(std::size_t x = 0; x < w; ++x) {
          double d = raw[x + w * y];
          for(std::size_t yy = (y > 0 ? y - 1 : 0); yy <= (std::min)(y + 1, h - 1); ++yy)
            for(std::size_t xx = (x > 0 ? x - 1 : 0); xx <= (std::min)(x + 1, w - 1); ++xx)
              d = (std::min)(d, raw[xx + w * yy]);
          depth_[i][x + w * y] = d;
        }
    }, 1);
  }

  /// Forgets the depth maps: every view that faces a point sees it.
  void clear_visibility()
  {
    depth_.clear();
    version_ = next_version();
  }

  /// A number that changes whenever the visibility changes, unique among the photo-consistencies
  /// (for the caches of the speeds).
  std::size_t version() const { return version_; }

  /// The photo-consistency `g` at `p` for the outward normal `n` (see the class description).
  double operator()(const Point_3& p, const Vector_3& n) const { return evaluate(p, n).value; }

  /// `g` at `p` for the outward normal `n`, and what it was computed from.
  Photo_consistency_sample evaluate(const Point_3& p, const Vector_3& n) const
  {
    return evaluate(internal::vec3_of(p), internal::vec3_of(n));
  }

  /// \cond SKIP_IN_MANUAL
  Photo_consistency_sample evaluate(const internal::Vec3& p, const internal::Vec3& normal) const
  {
    Photo_consistency_sample s;
    const double ln = internal::norm3(normal);
    if(!(ln > 0) || !internal::finite3(p) || !internal::finite3(normal)) {
      s.value = 1;
      return s;
    }
    const internal::Vec3 n = (1 / ln) * normal;
    double sum[3] = {0, 0, 0}, sum2 = 0, weights = 0, weights2 = 0, inside = 1, worst = 0;
    std::size_t k = 0;
    for(std::size_t i = 0; i < views_.size(); ++i) {
      const auto& camera = views_[i].camera;
      const internal::Vec3 to = camera.centre_vec() - p;
      const double cosine = internal::dot3(n, to) / internal::norm3(to);
      const Image_point q = camera.project(p);
      if(!(q.depth > 0))
        continue;
      const Rgb_image& image = views_[i].image;
      const double m = camera.contains(q.u, q.v) ? image.mask_at(q.u, q.v) : 0.0;
      // the background seen through p, by any view (a point of the object is seen inside every
      // silhouette, whatever hides it): 0 for a mask weight of 0.5 and more, 1 for 0, weighted
      // down where the view is at a grazing angle (near the silhouette's rim)
      const double background = std::clamp(1 - 2 * m, 0.0, 1.0) * std::clamp((std::abs(cosine) - cos_min_) / 0.3, 0.0, 1.0);
      if(background > 0) {
        inside *= 1 - background;
        if(m < 0.5 && background > worst) {
          worst = background;
          s.background = true;
          s.background_view = i;
        }
      }
      if(!(cosine > cos_min_))
        continue;
      const double ramp = (cosine - cos_min_) / (1 - cos_min_);
      Rgb_image::Colour c;
      const double seen = visible_colour(i, q, c);
      const double w = seen * std::clamp(2 * m - 1, 0.0, 1.0) * ramp;
      if(!(w > 0))
        continue;
      for(int j = 0; j < 3; ++j) {
        sum[j] += w * c[std::size_t(j)];
        sum2 += w * c[std::size_t(j)] * c[std::size_t(j)];
      }
      weights += w;
      weights2 += w * w;
      ++k;
    }
    s.cameras = k;
    if(k >= 2) {
      const double mean2 = (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) / (weights * weights);
      s.variance = (std::max)(0.0, (sum2 / weights - mean2) / 3);
      s.effective_views = weights * weights / weights2;
    } else if(k == 1) {
      s.effective_views = 1;
    }
    s.silhouette = inside;
    s.confidence = std::clamp(4 * (s.effective_views - 1), 0.0, 1.0);
    const double photo = s.confidence * (1 - std::exp(-s.variance / (sigma_ * sigma_)));
    s.value = 1 - (1 - photo) * inside;
    return s;
  }
  /// \endcond

private:
  static std::size_t next_version()
  {
    static std::atomic<std::size_t> counter(0);
    return ++counter;
  }

  // The colour that view i sees at q, bilinear over the four pixel centres around q, each pixel
  // weighted by its mask weight and, with depth maps, by how much the current surface lets it see
  // the point: 1 where the depth of the map at the pixel is at least the point's depth minus the
  // tolerance, 0 where it is twice the tolerance in front of the point, linear between (so that
  // a pixel of an occluder next to the point does not lend it its colour). Returns the sum of the
  // bilinear weights of the pixels that see the point (0 when the surface hides it, 1 when nothing
  // does); `c` is meaningful when it and the mask weights are positive.
  double visible_colour(std::size_t i, const Image_point& q, Rgb_image::Colour& c) const
  {
    const Rgb_image& image = views_[i].image;
    const std::size_t w = image.width(), h = image.height();
    const double x = std::clamp(q.u - 0.5, 0.0, double(w - 1)), y = std::clamp(q.v - 0.5, 0.0, double(h - 1));
    const std::size_t i0 = (std::min)(std::size_t(x), w - 1), j0 = (std::min)(std::size_t(y), h - 1);
    const std::size_t i1 = (std::min)(i0 + 1, w - 1), j1 = (std::min)(j0 + 1, h - 1);
    const double a = x - double(i0), b = y - double(j0);
    const std::size_t px[4] = {i0, i1, i0, i1}, py[4] = {j0, j0, j1, j1};
    const double bw[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
    double seen = 0, total = 0;
    c = Rgb_image::Colour{{0, 0, 0}};
    for(int k = 0; k < 4; ++k) {
      double v = 1;
      if(!depth_.empty())
        v = std::clamp(2 - (q.depth - depth_[i][px[k] + w * py[k]]) / tolerance_, 0.0, 1.0);
      seen += bw[k] * v;
      const double weight = bw[k] * v * image.mask(px[k], py[k]);
      if(weight > 0) {
        const Rgb_image::Colour& pc = image.colour(px[k], py[k]);
        for(std::size_t j = 0; j < 3; ++j)
          c[j] += weight * pc[j];
        total += weight;
      }
    }
    if(total > 0)
      for(std::size_t j = 0; j < 3; ++j)
        c[j] /= total;
    return total > 0 ? seen : 0.0;
  }

  std::vector<View> views_;
  double sigma_, cos_min_;
  double tolerance_ = 0;
  std::size_t version_ = next_version();
  std::vector<std::vector<double> > depth_;
};

/*!
  \ingroup PkgDeformableSurfaceSpeeds
  \cgalModels `SpeedFunction`

  The weighted minimal surface flow of a photo-consistency: `F = g (v + H) - dg/dn`, with `g` the
  `Photo_consistency_3` at the front point (for its normal), `H` the mean curvature and `dg/dn` the
  derivative of `g` along the normal by central differences over `derivative_step`,
  `(g(p + e n) - g(p - e n)) / (2 e)` (the normal being kept): only the normal part of `grad g`
  enters `F`. `v < 0` shrinks the surface. The photo-consistency is shared (a `std::shared_ptr`), so
  that its visibility can be updated while a flow holds a copy of the speed.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Photo_consistency_speed
{
public:
  /// The shared photo-consistency.
  using Photo_consistency = Photo_consistency_3<GeomTraits>;

  /// `F = g (v + H) - dg/dn` with `g` from `g`.
  /// \throws std::invalid_argument if `g` is null, `v` is not finite or `derivative_step` is not positive.
  Photo_consistency_speed(std::shared_ptr<const Photo_consistency> g, double v, double derivative_step)
    : g_(std::move(g)), v_(v), e_(derivative_step)
  {
    if(!g_)
      internal::throw_invalid_argument("Photo_consistency_speed", "the photo-consistency must not be null");
    if(!std::isfinite(v))
      internal::throw_invalid_argument("Photo_consistency_speed", "parameter 'v' must be finite");
    internal::check_positive(derivative_step, "Photo_consistency_speed", "derivative_step");
  }

  /// `g (v + H) - dg/dn` at `q`.
  template <class FrontPoint>
  double operator()(const FrontPoint& q) const
  {
    double g, dg;
    values(q, g, dg);
    return g * (v_ + q.curvature) - dg;
  }

  /// The terms of `F`: propagation `v g`, curvature weight `g`, advection `-(dg/dn) n`.
  template <class FrontPoint>
  Speed_terms<internal::Front_vector<FrontPoint> > terms(const FrontPoint& q) const
  {
    double g, dg;
    values(q, g, dg);
    auto t = internal::speed_terms<FrontPoint>(v_ * g, g);
    t.advection = -dg * q.normal;
    return t;
  }

  /// The photo-consistency.
  const std::shared_ptr<const Photo_consistency>& photo_consistency() const { return g_; }

private:
  // g and dg/dn at q; the last few results of each thread are kept, since an engine asks for F
  // and for its terms at the same front point (the key: the photo-consistency and its version,
  // the derivative step, the position and the normal)
  template <class FrontPoint>
  void values(const FrontPoint& q, double& g, double& dg) const
  {
    struct Entry
    {
      const void* owner = nullptr;
      std::size_t version = 0;
      double step = 0;
      internal::Vec3 p{{0, 0, 0}}, n{{0, 0, 0}};
      double g = 0, dg = 0;
    };
    static thread_local std::array<Entry, 4> cache;
    static thread_local std::size_t next = 0;
    const internal::Vec3 p = internal::vec3_of(q.position), n = internal::vec3_of(q.normal);
    const auto same = [](const internal::Vec3& a, const internal::Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
    for(const Entry& c : cache)
      if(c.owner == g_.get() && c.version == g_->version() && c.step == e_ && same(c.p, p) && same(c.n, n)) {
        g = c.g;
        dg = c.dg;
        return;
      }
    g = g_->evaluate(p, n).value;
    const double ln = internal::norm3(n);
    dg = 0;
    if(ln > 0) {
      const internal::Vec3 d = (e_ / ln) * n;
      dg = (g_->evaluate(p + d, n).value - g_->evaluate(p - d, n).value) / (2 * e_);
    }
    Entry& c = cache[next++ % cache.size()];
    c.owner = g_.get();
    c.version = g_->version();
    c.step = e_;
    c.p = p;
    c.n = n;
    c.g = g;
    c.dg = dg;
  }

  std::shared_ptr<const Photo_consistency> g_;
  double v_, e_;
};

/*!
  \ingroup PkgDeformableSurfaceModels
  What a multiple-view reconstruction did.
*/
struct Multi_view_reconstruction_status
{
  std::size_t steps = 0;              ///< flow steps, over all the levels
  std::size_t levels = 0;             ///< resolution levels done
  std::vector<std::size_t> level_steps; ///< the steps of each level done, coarsest first
  std::size_t visibility_updates = 0; ///< times that the depth maps of the current surface were rendered
  std::size_t merges = 0;             ///< merges of the flow (over all the levels)
  std::size_t splits = 0;             ///< splits of the flow (a box shrinking onto a torus opens its hole by a split)
  std::size_t re_extractions = 0;     ///< topology changes of the flow
  double target_edge_length = 0;      ///< the target edge length of the last level started
  double seconds = 0;                 ///< wall-clock seconds of `run()`
  bool converged = false;             ///< the finest level became stationary (else it stopped at `number_of_iterations`)
  bool vanished = false;              ///< the surface shrank to nothing (no photo-consistent surface was found)
  bool cancelled = false;             ///< the visitor stopped the run
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The box of the grid samples of `box` (n per side) that every view sees on its foreground.
template <class GeomTraits>
bool foreground_box(const std::vector<Calibrated_view_3<GeomTraits> >& views, const CGAL::Bbox_3& box, unsigned n,
                    CGAL::Bbox_3& out)
{
  bool any = false;
  const double inf = std::numeric_limits<double>::infinity();
  double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
  for(unsigned k = 0; k < n; ++k)
    for(unsigned j = 0; j < n; ++j)
      for(unsigned i = 0; i < n; ++i) {
        const double t[3] = {(i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n};
        Vec3 p;
        for(int a = 0; a < 3; ++a)
          p[std::size_t(a)] = box.min(a) + t[a] * (box.max(a) - box.min(a));
        bool inside = true;
        for(const auto& view : views) {
          const Image_point q = view.camera.project(p);
          if(!(q.depth > 0) || !view.camera.contains(q.u, q.v) || view.image.mask_at(q.u, q.v) < 0.5) {
            inside = false;
            break;
          }
        }
        if(!inside)
          continue;
        any = true;
        for(std::size_t a = 0; a < 3; ++a) {
          lo[a] = (std::min)(lo[a], p[a]);
          hi[a] = (std::max)(hi[a], p[a]);
        }
      }
  out = CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  return any;
}

inline CGAL::Bbox_3 grown_box(const CGAL::Bbox_3& b, const double margin[3])
{
  return CGAL::Bbox_3(b.xmin() - margin[0], b.ymin() - margin[1], b.zmin() - margin[2], b.xmax() + margin[0],
                      b.ymax() + margin[1], b.zmax() + margin[2]);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceModels

  The bounding box of the visual hull of `views` (the points that every view sees on its foreground,
  the mask weight at their projection at least 0.5), estimated on two grids of `resolution^3`
  samples: the first over the cube centred at the point nearest to the optical axes of the cameras
  (least squares; the centroid of the centres when the axes are parallel) with half the largest
  distance from it to a camera centre as its half side; the second over the box of the first grid's
  samples in the hull, grown by 1.5 of its cells. The result is the box of the second grid's samples
  in the hull, grown by one of its cells and by 2% of its diagonal, so that it encloses the visual
  hull (the object must lie inside every image).

  \throws std::invalid_argument if the views are not valid (see `Photo_consistency_3`),
  `resolution < 8`, or no sample is in the hull.
*/
template <class GeomTraits>
CGAL::Bbox_3 visual_hull_bounding_box(const std::vector<Calibrated_view_3<GeomTraits> >& views, unsigned resolution = 40)
{
  constexpr const char* where = "visual_hull_bounding_box";
  internal::check_views(views, where);
  if(resolution < 8)
    internal::throw_invalid_argument(where, "parameter 'resolution' must be at least 8");
  // the point nearest to the optical axes: sum_i (I - d_i d_i^T) (x - c_i) = 0
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
  internal::Vec3 centroid{{0, 0, 0}};
  for(const auto& view : views) {
    const auto r = view.camera.rotation();
    const internal::Vec3 d{r[2][0], r[2][1], r[2][2]}, c = view.camera.centre_vec();
    centroid = centroid + (1.0 / double(views.size())) * c;
    for(std::size_t i = 0; i < 3; ++i)
      for(std::size_t j = 0; j < 3; ++j) {
        const double m = (i == j ? 1.0 : 0.0) - d[i] * d[j];
        a[i][j] += m;
        b[i] += m * c[j];
      }
  }
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  internal::Vec3 x = centroid;
  if(std::abs(det) > 1e-6 * double(views.size() * views.size() * views.size())) {
    // Cramer's rule
    for(std::size_t k = 0; k < 3; ++k) {
      double m[3][3];
      for(std::size_t i = 0; i < 3; ++i)
        for(std::size_t j = 0; j < 3; ++j)
          m[i][j] = j == k ? b[i] : a[i][j];
      x[k] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
              m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
    }
  }
  double half = 0;
  for(const auto& view : views)
    half = (std::max)(half, internal::norm3(view.camera.centre_vec() - x));
  half *= 0.5;
  CGAL::Bbox_3 box(x[0] - half, x[1] - half, x[2] - half, x[0] + half, x[1] + half, x[2] + half), found;
  if(!internal::foreground_box(views, box, resolution, found))
    internal::throw_invalid_argument(where, "no point is seen on the foreground of every view (are the masks empty, "
                                            "or do the cameras not look at a common object?)");
  double cell[3];
  for(int i = 0; i < 3; ++i)
    cell[i] = 1.5 * (box.max(i) - box.min(i)) / resolution;
  box = internal::grown_box(found, cell);
  internal::foreground_box(views, box, resolution, found);
  const double diagonal = std::sqrt(CGAL::square(found.xmax() - found.xmin()) + CGAL::square(found.ymax() - found.ymin()) +
                                    CGAL::square(found.zmax() - found.zmin()));
  for(int i = 0; i < 3; ++i)
    cell[i] = (box.max(i) - box.min(i)) / resolution + 0.02 * diagonal;
  return internal::grown_box(found, cell);
}

/*!
  \ingroup PkgDeformableSurfaceModels

  Multiple-view surface reconstruction by the intelligent flow (Duan and Qin): the closed mesh `tm`
  (the start surface, around the object: a box, a visual hull) shrinks by the weighted minimal
  surface flow of the photo-consistency `g` of the calibrated views (`Photo_consistency_3`,
  `Photo_consistency_speed`),

  `F = g (H - v) - dg/dn`,

  `v` the `velocity`, `H` the mean curvature (`-1/r` on a sphere), driven by `Intelligent_flow_3`
  (relaxed as it moves, merging and splitting on the way: a box shrinking onto a torus opens its
  hole by a split where its top and bottom sheets meet). `g` is 1 where a view sees the background
  through the point (outside the visual hull) and near 1 where the views disagree, so the surface
  shrinks there at the speed `v`; it is near 0 on the object, where the advection `- dg/dn` holds
  the surface in the valley of `g`. The visibility of the points is that of the current surface:
  its depth maps are rendered in every view at the start of a level, every 5 steps and after every
  topology change, with the level's target edge length as the depth tolerance.

  The reconstruction is progressive, coarse to fine, over `number_of_resolution_levels` levels
  `L`: level `l = 0, ..., L - 1` has the target edge length `h_l = 2^(L - 1 - l) h` (`h` the
  `target_edge_length`) and the images and cameras downsampled `L - 1 - l` times
  (`Rgb_image::downsampled()`, `Pinhole_camera_3::downsampled()`), so that the coarse levels see a
  smoother `g` with wider valleys. Each level starts with the relaxation of the whole mesh to its
  edge length (`relax_mesh_region()`, edges between 0.6 and 4/3 of `h_l`) and runs until the flow is
  stationary (`convergence_tolerance`) or `number_of_iterations` steps. Per level: the derivative
  step of `dg/dn` is `e = h_l / 4` (`3 h_l / 20` at the finest level, where the valleys are the
  narrowest), so that `|dg/dn| <= 1 / (2 e)`; the default velocity `v = 1 / (2 h_l)` keeps the
  shrinking speed at a fraction of that bound (a larger `v` may push the surface through a shallow
  valley); the flow's `collision_distance` is `h_l / 2` (a split changes the side of the inside samples
  within the collision distance of the surface around each collision, and so cuts into the parts of
  the object thinner than a few collision distances; a cut into the object is not repaired, since
  the views see the inside of the cut in disagreement: the coarsest edge length must stay well below
  the object's thinnest part, half the torus's tube radius in the tests). The vertices stay in
  the start surface's bounding box grown by a coarsest edge length.

  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` map (tested with
          `CGAL::Surface_mesh`).
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
          (of the flow and of the rendering of the depth maps); the result does not depend on it.
*/
template <class TriangleMesh, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Multi_view_reconstruction_3
{
public:
  /// \name Types
  /// @{
  using Triangle_mesh = TriangleMesh; ///< the mesh type
  /// The mesh's point type.
  using Point_3 = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  /// The kernel of the mesh's points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using View = Calibrated_view_3<Geom_traits>;                 ///< a calibrated view
  using Photo_consistency = Photo_consistency_3<Geom_traits>;  ///< the photo-consistency of a level
  using Speed = Photo_consistency_speed<Geom_traits>;          ///< the speed of the flow
  using Flow = Intelligent_flow_3<TriangleMesh, Speed, ConcurrencyTag>; ///< the flow of a level
  using Triangle_3 = typename Geom_traits::Triangle_3; ///< the kernel's triangle
  /// @}

  /*!
    Prepares the reconstruction of the object seen by `views` from the start surface `tm` (kept by
    reference and changed by `step()`; nothing is changed before the first step).

    \cgalNamedParamsBegin
      \cgalParamNBegin{velocity}
        \cgalParamDescription{the shrinking speed `v` where the views disagree (the inverse of a length, as the curvature, in the flow's units of time), at every level}
        \cgalParamType{`double`}
        \cgalParamDefault{`1 / (2 h_l)` at the level of target edge length `h_l`}
      \cgalParamNEnd
      \cgalParamNBegin{colour_sigma}
        \cgalParamDescription{the colour deviation `sigma` of `g = 1 - exp(-s^2 / sigma^2)`, in colour units (colours in `[0, 1]`)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.05}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_resolution_levels}
        \cgalParamDescription{the levels of the coarse-to-fine reconstruction (each coarser level doubles the edge length and halves the images)}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{2}
        \cgalParamExtra{from 1 to 6; the coarsest images must be at least 8 pixels wide and high}
      \cgalParamNEnd
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the edge length of the finest level}
        \cgalParamType{`double`}
        \cgalParamDefault{the mean edge length of `tm`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of each level}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1000}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{a level ends when the flow is stationary at this tolerance (see `Intelligent_flow_3`)}
        \cgalParamType{`double`}
        \cgalParamDefault{0.01}
      \cgalParamNEnd
      \cgalParamNBegin{visitor}
        \cgalParamDescription{called after every step of `run()` (false stops the run; the phase of its `Step_report` is `"coarse"` or `"finest"`), its `on_topology_change()` hook, when it has one, after a step that merged or split, and its `on_finish()` hook at the end}
        \cgalParamType{a model of `Visitor`}
        \cgalParamDefault{`Default_visitor`}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument (`tm` is unchanged) if there are no views or fewer than 2, an image
    is not of its camera's size, a camera is not finite, a camera is behind the object (a corner
    of the bounding box of `tm` has a depth that is not positive), `tm` is empty, not a closed
    triangle mesh, not finite or inward oriented, or a parameter is out of range.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  Multi_view_reconstruction_3(TriangleMesh& tm, const std::vector<View>& views,
                              const NamedParameters& np = parameters::default_values())
    : tm_(tm)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    internal::check_views(views, where_);
    const double mean = internal::Deforming_surface_3<TriangleMesh, ConcurrencyTag>(tm, where_).checked_mean_edge_length();
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(tm);
    for(std::size_t i = 0; i < views.size(); ++i)
      for(int corner = 0; corner < 8; ++corner) {
        const Point_3 p(corner & 1 ? box.xmax() : box.xmin(), corner & 2 ? box.ymax() : box.ymin(),
                        corner & 4 ? box.zmax() : box.zmin());
        const Image_point q = views[i].camera.project(p);
        if(!(q.depth > 0)) {
          std::ostringstream os;
          os << "camera " << i << " is behind the object: the corner (" << p << ") of the start surface's box has the depth "
             << q.depth << " <= 0";
          internal::throw_invalid_argument(where_, os.str());
        }
      }
    if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::velocity_t>::value) {
      velocity_ = double(get_parameter(np, internal_np::velocity));
      internal::check_positive(velocity_, where_, "velocity");
    }
    sigma_ = double(choose_parameter(get_parameter(np, internal_np::colour_sigma), 0.05));
    internal::check_positive(sigma_, where_, "colour_sigma");
    h_ = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), mean));
    internal::check_positive(h_, where_, "target_edge_length");
    tolerance_ = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 0.01));
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");
    max_steps_ = std::size_t(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1000u));
    const unsigned levels = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_resolution_levels), 2u));
    if(levels < 1 || levels > 6)
      internal::throw_invalid_argument(where_, "parameter 'number_of_resolution_levels' must be from 1 to 6");
    for(std::size_t i = 0; i < views.size(); ++i) {
      const auto coarse = views[i].camera.downsampled(levels - 1);
      if(coarse.width() < 8 || coarse.height() < 8) {
        std::ostringstream os;
        os << "parameter 'number_of_resolution_levels' is too large for the " << views[i].camera.width() << " x "
           << views[i].camera.height() << " image of view " << i << " (its coarsest image would be under 8 x 8 pixels)";
        internal::throw_invalid_argument(where_, os.str());
      }
    }
    {
      auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
      auto held = std::make_shared<decltype(visitor)>(visitor);
      visitor_ = [held](const Step_report& r) { return internal::visit_step(*held, r); };
      topology_visitor_ = [held](const Step_report& r) { internal::visit_topology_change(*held, r); };
      finish_visitor_ = [held](const Step_report& r) { internal::visit_finish(*held, r); };
    }
    // the views of each level, coarsest first
    levels_.assign(levels, std::vector<View>());
    levels_[levels - 1] = views;
    for(unsigned l = levels - 1; l-- > 0;)
      for(const View& view : levels_[l + 1])
        levels_[l].emplace_back(view.camera.downsampled(), view.image.downsampled());
    const double coarsest = h_ * std::pow(2.0, double(levels - 1));
    const double margin[3] = {coarsest, coarsest, coarsest};
    domain_ = internal::grown_box(box, margin);
  }

  /// \name Evolution
  /// @{

  /*!
    One step of the flow at the current level (the first step starts the coarsest level); when the
    level's flow is stationary or has done `number_of_iterations` steps, the next level starts.
    `false` when the finest level is done or the surface vanished.
    \throws std::runtime_error as `Intelligent_flow_3::step()`.
  */
  bool step()
  {
    if(done_)
      return false;
    if(!flow_)
      start_level(0);
    const std::size_t changes = flow_->status().re_extractions;
    const bool go_on = flow_->step();
    ++status_.steps;
    ++level_steps_;
    const Intelligent_flow_status s = flow_->status();
    status_.merges = merges_before_ + s.merges;
    status_.splits = splits_before_ + s.splits;
    status_.re_extractions = re_extractions_before_ + s.re_extractions;
    if(s.vanished || faces(tm_).empty()) {
      status_.vanished = true;
      finish_level();
      done_ = true;
      return false;
    }
    (void)go_on; // the flow's own test: an RMS, which a small part still moving passes
    bool stationary = false;
    if(level_steps_ % stationary_period == 0) {
      stationary = moved_fraction_below();
      take_snapshot();
    }
    const bool level_done = stationary || level_steps_ >= max_steps_;
    if(level_done) {
      const bool converged = stationary;
      finish_level();
      if(level_ + 1 < levels_.size()) {
        start_level(level_ + 1);
      } else {
        status_.converged = converged;
        done_ = true;
        return false;
      }
    } else if(s.re_extractions != changes || level_steps_ % visibility_period == 0) {
      refresh_visibility();
    }
    return true;
  }

  /*!
    Runs `step()` until the finest level is done, the surface vanishes or the visitor returns
    `false`; the visitor's `Step_report` has the step count, the vertices (`active`), the flow's front
    change (`energy`) and the level's evolution time.
  */
  Multi_view_reconstruction_status run()
  {
    const auto start = std::chrono::steady_clock::now();
    while(true) {
      const std::size_t changes = status_.re_extractions;
      const bool go_on = step();
      const Step_report r = report(level_ + 1 < levels_.size() ? "coarse" : "finest");
      if(status_.re_extractions != changes)
        topology_visitor_(r);
      if(!visitor_(r)) {
        status_.cancelled = true;
        break;
      }
      if(!go_on)
        break;
    }
    status_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    finish_visitor_(report(status_.converged ? "converged" : (status_.vanished ? "vanished" : "stopped")));
    return status_;
  }
  /// @}

  /// \name Access
  /// @{

  /// The state reached so far.
  const Multi_view_reconstruction_status& status() const { return status_; }
  /// The number of resolution levels.
  std::size_t number_of_levels() const { return levels_.size(); }
  /// The current level (0 the coarsest; `number_of_levels()` when done).
  std::size_t current_level() const { return done_ ? levels_.size() : level_; }
  /// The views of the level `l` (0 the coarsest), their images and cameras downsampled.
  const std::vector<View>& level_views(std::size_t l) const { return levels_.at(l); }
  /// The photo-consistency of the current level, null before the first step.
  std::shared_ptr<const Photo_consistency> photo_consistency() const { return g_; }
  /// @}

private:
  static constexpr std::size_t visibility_period = 5;
  static constexpr std::size_t stationary_period = 10;

  // The triangles of the mesh, for the stationarity test.
  void take_snapshot()
  {
    const auto vpm = get(CGAL::vertex_point, tm_);
    snapshot_.clear();
    for(auto f : faces(tm_)) {
      const auto h = halfedge(f, tm_);
      snapshot_.emplace_back(get(vpm, source(h, tm_)), get(vpm, target(h, tm_)), get(vpm, target(next(h, tm_), tm_)));
    }
  }

  // Whether 99% of the vertices are within `convergence_tolerance` edge lengths of the surface of
  // the last snapshot (taken `stationary_period` steps before).
  bool moved_fraction_below() const
  {
    if(snapshot_.empty() || num_vertices(tm_) == 0)
      return false;
    using Primitive = CGAL::AABB_triangle_primitive<Geom_traits, typename std::vector<Triangle_3>::const_iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Geom_traits, Primitive> >;
    Tree tree(snapshot_.begin(), snapshot_.end());
    tree.accelerate_distance_queries();
    const auto vpm = get(CGAL::vertex_point, tm_);
    std::vector<double> d;
    d.reserve(num_vertices(tm_));
    for(auto v : vertices(tm_))
      d.push_back(std::sqrt(CGAL::to_double(tree.squared_distance(get(vpm, v)))));
    const std::size_t k = std::min(d.size() - 1, std::size_t(0.99 * double(d.size())));
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(k), d.end());
    return d[k] <= tolerance_ * level_edge_length(level_);
  }

  Step_report report(const char* phase) const
  {
    Step_report r;
    r.iteration = status_.steps;
    r.active = static_cast<std::size_t>(num_vertices(tm_));
    if(flow_) {
      const Intelligent_flow_status s = flow_->status();
      r.energy = s.front_change;
      r.time = s.time;
    }
    r.phase = phase;
    return r;
  }

  double level_edge_length(std::size_t l) const { return h_ * std::pow(2.0, double(levels_.size() - 1 - l)); }

  void start_level(std::size_t l)
  {
    flow_.reset();
    level_ = l;
    level_steps_ = 0;
    snapshot_.clear();
    const double h = level_edge_length(l);
    status_.target_edge_length = h;
    relax_mesh_region(tm_, faces(tm_), parameters::maximum_edge_length(4.0 / 3.0 * h,
                                       parameters::minimum_edge_length(0.6 * h, CGAL::parameters::number_of_relaxation_steps(2u))));
    g_ = std::make_shared<Photo_consistency>(levels_[l], sigma_);
    refresh_visibility();
    const bool finest = l + 1 == levels_.size();
    const auto np = parameters::collision_distance(0.5 * h, parameters::target_edge_length(h, parameters::domain(domain_,
                    parameters::convergence_tolerance(tolerance_))));
    flow_.reset(new Flow(tm_, Speed(g_, -(velocity_ > 0 ? velocity_ : 0.5 / h), (finest ? 0.15 : 0.25) * h), np));
  }

  void finish_level()
  {
    if(!flow_)
      return;
    const Intelligent_flow_status s = flow_->status();
    merges_before_ += s.merges;
    splits_before_ += s.splits;
    re_extractions_before_ += s.re_extractions;
    status_.level_steps.push_back(level_steps_);
    ++status_.levels;
    flow_.reset();
  }

  void refresh_visibility()
  {
    g_->template update_visibility<ConcurrencyTag>(tm_, level_edge_length(level_));
    ++status_.visibility_updates;
  }

  static constexpr const char* where_ = "Multi_view_reconstruction_3";
  TriangleMesh& tm_;
  std::vector<std::vector<View> > levels_;
  std::shared_ptr<Photo_consistency> g_;
  std::unique_ptr<Flow> flow_;
  std::vector<Triangle_3> snapshot_;
  std::function<bool(const Step_report&)> visitor_;
  std::function<void(const Step_report&)> topology_visitor_, finish_visitor_;
  CGAL::Bbox_3 domain_;
  double velocity_ = 0, sigma_ = 0.05, h_ = 1, tolerance_ = 0.01; // velocity_ 0: the default of each level
  std::size_t max_steps_ = 1000, level_ = 0, level_steps_ = 0;
  std::size_t merges_before_ = 0, splits_before_ = 0, re_extractions_before_ = 0;
  bool done_ = false;
  Multi_view_reconstruction_status status_;
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Reconstructs the object seen by `views` into `tm` by `Multi_view_reconstruction_3` (whose named
  parameters it takes). When `tm` is empty, the start surface is the box of
  `visual_hull_bounding_box(views)` (`add_seed_box()` at the coarsest level's edge length), and the
  default `target_edge_length` is a fortieth of its diagonal; else `tm` is the start surface.

  \tparam ConcurrencyTag the tag of `Multi_view_reconstruction_3` (`CGAL::Parallel_if_available_tag` by
  default); the result does not depend on it.

  \throws std::invalid_argument as `Multi_view_reconstruction_3` and `visual_hull_bounding_box()`
  (`tm` is unchanged).
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class TriangleMesh, class GeomTraits,
          class NamedParameters = parameters::Default_named_parameters>
Multi_view_reconstruction_status reconstruct_from_views(const std::vector<Calibrated_view_3<GeomTraits> >& views,
                                                        TriangleMesh& tm,
                                                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Reconstruction = Multi_view_reconstruction_3<TriangleMesh, ConcurrencyTag>;
  internal::check_views(views, "reconstruct_from_views");
  if(!faces(tm).empty()) {
    Reconstruction r(tm, views, np);
    return r.run();
  }
  const CGAL::Bbox_3 box = visual_hull_bounding_box(views);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double h = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), diagonal / 40));
  internal::check_positive(h, "reconstruct_from_views", "target_edge_length");
  const unsigned levels = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_resolution_levels), 2u));
  if(levels < 1 || levels > 6)
    internal::throw_invalid_argument("reconstruct_from_views", "parameter 'number_of_resolution_levels' must be from 1 to 6");
  TriangleMesh start;
  add_seed_box(start, box, h * std::pow(2.0, double(levels - 1)));
  Reconstruction r(start, views, parameters::target_edge_length(h, np));
  const Multi_view_reconstruction_status status = r.run();
  CGAL::copy_face_graph(start, tm);
  return status;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
