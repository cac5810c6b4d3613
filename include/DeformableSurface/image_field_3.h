// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_IMAGE_FIELD_3_H
#define CGAL_DEFORMABLE_SURFACE_IMAGE_FIELD_3_H

/// \file image_field_3.h
/// `Image_field_3`: a 3D gray-level image as a scalar field in world coordinates.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/regular_grid.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Image_3.h>

#include <zlib.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Checks an INRIMAGE-4 file (plain or gzip-compressed): a header that starts with the magic line
// and ends with "##}\n" (256 bytes or a multiple as a rule, shorter in some files), positive dimensions, a known voxel type, positive
// voxel sizes, and at least as many bytes of voxels as the header announces.
inline void check_inrimage_file(const std::string& filename, const char* where)
{
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(std::string(where) + ": cannot read the image '" + filename + "': " + why);
  };
  struct Closer
  {
    gzFile f;
    ~Closer() { if(f != nullptr) gzclose(f); }
  } file{gzopen(filename.c_str(), "rb")};
  if(file.f == nullptr)
    fail("cannot open it");
  const std::string magic = "#INRIMAGE-4#{";
  std::string header; // the bytes read so far: the header, then the first voxels
  std::size_t end = std::string::npos;
  std::vector<char> buffer(1 << 16);
  while(end == std::string::npos) {
    const int n = gzread(file.f, buffer.data(), 256);
    if(n > 0)
      header.append(buffer.data(), std::size_t(n));
    if(header.size() >= magic.size() ? header.compare(0, magic.size(), magic) != 0
                                     : header.compare(0, header.size(), magic, 0, header.size()) != 0)
      fail("not an INRIMAGE-4 file (the only format read)");
    end = header.find("##}\n");
    if(end == std::string::npos && (n <= 0 || header.size() >= 65536))
      fail(header.size() < magic.size() ? "not an INRIMAGE-4 file (too short)" : "its header does not end with ##}");
  }
  double found = double(header.size() - (end + 4));
  header.resize(end);
  std::map<std::string, std::string> fields;
  std::istringstream lines(header.substr(magic.size()));
  for(std::string line; std::getline(lines, line);) {
    const std::size_t eq = line.find('=');
    if(eq != std::string::npos)
      fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  auto number = [&](const char* key, double fallback) {
    const auto it = fields.find(key);
    if(it == fields.end())
      return fallback;
    std::istringstream in(it->second);
    double x = std::numeric_limits<double>::quiet_NaN();
    in >> x;
    return x;
  };
  const double dims[4] = {number("XDIM", 0), number("YDIM", 0), number("ZDIM", 1), number("VDIM", 1)};
  for(double d : dims)
    if(!(d >= 1 && d <= double(1 << 20) && d == std::floor(d)))
      fail("its dimensions (XDIM, YDIM, ZDIM, VDIM) must be whole numbers from 1 to 2^20");
  for(const char* key : {"VX", "VY", "VZ"}) {
    const double v = number(key, 1);
    if(!(v > 0) || !std::isfinite(v))
      fail(std::string("its voxel size ") + key + " must be positive and finite");
  }
  const double bits = number("PIXSIZE", 8);
  const std::string type = fields.count("TYPE") ? fields["TYPE"] : std::string("unsigned fixed");
  const bool fixed = type == "unsigned fixed" || type == "signed fixed";
  if(!((fixed && (bits == 8 || bits == 16 || bits == 32 || bits == 64)) || (type == "float" && (bits == 32 || bits == 64))))
    fail("its voxel type (TYPE, PIXSIZE) is not one of unsigned fixed, signed fixed (8, 16, 32, 64 bits) or float (32, 64 bits)");
  const std::string cpu = fields.count("CPU") ? fields["CPU"] : std::string();
  if(!(cpu.rfind("decm", 0) == 0 || cpu.rfind("alpha", 0) == 0 || cpu.rfind("pc", 0) == 0 || cpu.rfind("sun", 0) == 0 ||
       cpu.rfind("sgi", 0) == 0))
    fail("its byte order (CPU) must be one of decm, alpha, pc (little endian), sun, sgi (big endian)");
  const double expected = dims[0] * dims[1] * dims[2] * dims[3] * bits / 8;
  if(expected > 1e12)
    fail("it announces more than 10^12 bytes of voxels");
  while(found < expected) {
    const int n = gzread(file.f, buffer.data(), unsigned(buffer.size()));
    if(n <= 0)
      break;
    found += n;
  }
  if(found < expected)
    fail("it holds " + std::to_string(std::size_t(found)) + " bytes of voxels, its header announces " +
         std::to_string(std::size_t(expected)));
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceFields
  \cgalModels `ScalarField_3`

  A 3D image as a scalar field: voxel `(i, j, k)` sits at `origin + (i vx, j vy, k vz)`, CGAL's
  `Image_3` convention, and every position, sigma and gradient is in world units.

  - `value(p)` interpolates the voxels trilinearly;
  - `gradient(p)` interpolates trilinearly the central-difference gradients of the voxels
    (one-sided differences on the border voxels);
  - **outside the image** (beyond the box spanned by the voxel positions) the field is extended by
    the value of the closest point of the box: `value(p) = value(closest point)`, and `gradient(p)`
    has no component along an axis on which `p` is outside (the gradient of that extension).

  The derived fields `gaussian_smoothed()`, `edge_stopping()` and `potential()` are new images on
  the same grid. The voxels are stored as `double`.

  \tparam GeomTraits a model of `Kernel`.
*/
template <class GeomTraits>
class Image_field_3
{
public:
  /// \name Types
  /// @{

  using Geom_traits = GeomTraits; ///< the geometric traits (kernel)
  using FT = typename GeomTraits::FT; ///< the number type
  using Point_3 = typename GeomTraits::Point_3; ///< the point type
  using Vector_3 = typename GeomTraits::Vector_3; ///< the vector type
  /// @}

  /// \name Construction
  /// @{

  /// Copies the voxels of `image` (any word type; the first component of a vector image).
  /// \throws std::invalid_argument if `image` holds no data or has a non-positive voxel size.
  explicit Image_field_3(const CGAL::Image_3& image)
  {
    constexpr const char* where = "Image_field_3";
    if(!image.is_valid() || image.size() == 0)
      internal::throw_invalid_argument(where, "the image is empty");
    const std::size_t nx = image.xdim(), ny = image.ydim(), nz = image.zdim();
    std::vector<double> values(nx * ny * nz);
    std::size_t l = 0;
    for(std::size_t k = 0; k < nz; ++k)
      for(std::size_t j = 0; j < ny; ++j)
        for(std::size_t i = 0; i < nx; ++i)
          values[l++] = double(image.value(i, j, k));
    grid_ = Grid({nx, ny, nz}, {image.vx(), image.vy(), image.vz()},
                 {double(image.tx()), double(image.ty()), double(image.tz())}, std::move(values), where);
  }

  /// Builds the image from `values` in x-fastest order (`values[i + nx (j + ny k)]` is voxel
  /// `(i, j, k)`), with voxel size `spacing` and the position `origin` of voxel `(0, 0, 0)`.
  /// \throws std::invalid_argument on a zero dimension, a non-positive spacing, a size mismatch
  /// or a value that is not finite.
  Image_field_3(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing,
                const Point_3& origin, std::vector<double> values)
    : grid_(dims, spacing, to_coords(origin), std::move(values), "Image_field_3")
  {}

  /// Reads an INRIMAGE-4 file (`.inr`, or gzip-compressed `.inr.gz`) through `CGAL::Image_3`.
  /// The header is checked first (the magic line, the dimensions, the voxel type and size, the
  /// byte order, the voxel sizes, and that the file holds all the voxels it announces), because CGAL's reader
  /// detects the format by the file's first bytes and can allocate the announced size or loop on a
  /// corrupt file; files of CGAL's other formats are not read.
  /// \throws std::runtime_error naming the file and the problem when it cannot be read.
  static Image_field_3 read(const std::string& filename)
  {
    internal::check_inrimage_file(filename, "Image_field_3::read");
    CGAL::Image_3 image;
    if(!image.read(filename))
      throw std::runtime_error("Image_field_3::read: cannot read the image '" + filename + "'");
    return Image_field_3(image);
  }

  /// Samples `field.value(p)` (a model of `ScalarField_3`, or any object with `value(Point_3)`)
  /// at the voxel positions of a `dims` grid with voxel size `spacing` starting at `origin`.
  template <class ScalarField>
  static Image_field_3 sample(const ScalarField& field, const std::array<std::size_t, 3>& dims,
                              const std::array<double, 3>& spacing, const Point_3& origin)
  {
    std::vector<double> values;
    values.reserve(dims[0] * dims[1] * dims[2]);
    for(std::size_t k = 0; k < dims[2]; ++k)
      for(std::size_t j = 0; j < dims[1]; ++j)
        for(std::size_t i = 0; i < dims[0]; ++i)
          values.push_back(CGAL::to_double(field.value(
            Point_3(origin.x() + double(i) * spacing[0], origin.y() + double(j) * spacing[1],
                    origin.z() + double(k) * spacing[2]))));
    return Image_field_3(dims, spacing, origin, std::move(values));
  }
  /// @}

  /// \name Grid
  /// @{

  /// The number of voxels along x, y and z.
  const std::array<std::size_t, 3>& dimensions() const { return grid_.dims(); }
  /// The voxel size along x, y and z.
  const std::array<double, 3>& spacing() const { return grid_.spacing(); }
  /// The position of voxel `(0, 0, 0)`.
  Point_3 origin() const { return Point_3(grid_.origin()[0], grid_.origin()[1], grid_.origin()[2]); }
  /// The position of voxel `(i, j, k)`.
  Point_3 voxel_position(std::size_t i, std::size_t j, std::size_t k) const
  {
    const auto& o = grid_.origin();
    const auto& s = grid_.spacing();
    return Point_3(o[0] + double(i) * s[0], o[1] + double(j) * s[1], o[2] + double(k) * s[2]);
  }
  /// The value of voxel `(i, j, k)`. \pre `i, j, k` within `dimensions()`.
  double voxel(std::size_t i, std::size_t j, std::size_t k) const { return grid_.at({i, j, k}); }
  /// The voxel values in x-fastest order.
  const std::vector<double>& voxels() const { return grid_.values(); }
  /// Whether `p` lies in the box spanned by the voxel positions.
  bool contains(const Point_3& p) const { return grid_.contains(to_coords(p)); }
  /// The box spanned by the voxel positions (the `domain` of a surface evolving in the image).
  CGAL::Bbox_3 bbox() const
  {
    const Point_3 a = voxel_position(0, 0, 0);
    const auto& d = dimensions();
    const Point_3 b = voxel_position(d[0] - 1, d[1] - 1, d[2] - 1);
    return CGAL::Bbox_3(CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z()), CGAL::to_double(b.x()),
                        CGAL::to_double(b.y()), CGAL::to_double(b.z()));
  }
  /// @}

  /// \name Field
  /// @{

  /// The trilinear interpolation of the voxels at `p` (see the class documentation outside the image).
  FT value(const Point_3& p) const { return FT(grid_.value(to_coords(p))); }
  /// The gradient at `p` in world units (see the class documentation).
  Vector_3 gradient(const Point_3& p) const
  {
    const auto g = grid_.gradient(to_coords(p));
    return Vector_3(g[0], g[1], g[2]);
  }
  /// The first-order signed distance from `p` to the iso-surface `value = iso`:
  /// `(iso - value(p)) / |gradient(p)|`, positive where the value is below `iso` (outside an object
  /// brighter than its background), exact for a linear image. Where the gradient vanishes (a flat
  /// part of the image, no iso-surface nearby), `+-infinity` (0 on the iso-surface itself). The
  /// `fitting_distance` of `Intelligent_flow_3` on an image.
  FT iso_surface_distance(const Point_3& p, double iso) const
  {
    const auto x = to_coords(p);
    const double d = iso - grid_.value(x);
    const auto g = grid_.gradient(x);
    const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if(!(norm > 0))
      return FT(d == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), d));
    return FT(d / norm);
  }
  /// @}

  /// \name Derived fields
  /// @{

  /// The image convolved with a Gaussian of standard deviation `sigma` (world units; 0 copies), the
  /// kernel truncated at 3 sigma, the border voxels replicated.
  /// \throws std::invalid_argument if `sigma` is negative or not finite, or if `3 sigma` spans more
  /// than 2^20 voxels along an axis.
  Image_field_3 gaussian_smoothed(double sigma) const
  {
    internal::check_non_negative(sigma, "Image_field_3::gaussian_smoothed", "sigma");
    return Image_field_3(grid_.gaussian_smoothed(sigma, "Image_field_3::gaussian_smoothed"));
  }

  /// The edge-stopping field `g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)`, sampled at the voxels:
  /// near 1 where the smoothed image is flat, small on its edges.
  /// \throws std::invalid_argument if `sigma < 0` or `lambda <= 0`.
  Image_field_3 edge_stopping(double sigma, double lambda = 1) const
  {
    return Image_field_3(internal::edge_stopping_grid(grid_, sigma, lambda, "Image_field_3::edge_stopping"));
  }

  /// The potential `P = -c |grad(G_sigma * I)|`, sampled at the voxels: lowest on the edges.
  /// \throws std::invalid_argument if `sigma < 0` or `c` is not finite.
  Image_field_3 potential(double sigma, double c = 1) const
  {
    return Image_field_3(internal::potential_grid(grid_, sigma, c, "Image_field_3::potential"));
  }
  /// @}

private:
  using Grid = internal::Regular_grid<3>;
  explicit Image_field_3(Grid grid) : grid_(std::move(grid)) {}
  static std::array<double, 3> to_coords(const Point_3& p)
  {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  Grid grid_;
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
