// Shared plumbing of the image examples: reading a gray-level picture (PGM, or 8-bit PNG through
// zlib) and writing an RGB picture as PNG, with no image library.
#ifndef DS_EXAMPLE_IMAGES_H
#define DS_EXAMPLE_IMAGES_H

#include "example_support.h"

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ds_example {

/// A gray-level picture: `pixels[i + width * j]`, row j = 0 at the top of the file.
struct Gray_image
{
  std::size_t width = 0, height = 0;
  std::vector<double> pixels;
};

namespace detail {

inline std::uint32_t be32(const unsigned char* p)
{
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

inline Gray_image read_pgm(const std::string& path, const std::string& bytes)
{
  std::istringstream is(bytes);
  std::string magic;
  is >> magic;
  auto next_number = [&]() {
    while(is >> std::ws && is.peek() == '#') {
      std::string comment;
      std::getline(is, comment);
    }
    long v = -1;
    if(!(is >> v) || v <= 0)
      throw std::runtime_error("'" + path + "' is not a valid PGM file");
    return std::size_t(v);
  };
  if(magic != "P2" && magic != "P5")
    throw std::runtime_error("'" + path + "' is not a PGM file (P2 or P5)");
  Gray_image im;
  im.width = next_number();
  im.height = next_number();
  const std::size_t maxval = next_number();
  // every pixel takes a byte at least (two characters in P2): a size the file cannot hold is
  // corrupt, not a reason to allocate it
  if(double(im.width) * double(im.height) > double(bytes.size()))
    throw std::runtime_error("'" + path + "' is truncated (" + std::to_string(im.width) + " x " +
                             std::to_string(im.height) + " pixels in " + std::to_string(bytes.size()) + " bytes)");
  const std::size_t n = im.width * im.height;
  im.pixels.resize(n);
  if(magic == "P2") {
    for(double& v : im.pixels)
      if(!(is >> v))
        throw std::runtime_error("'" + path + "' is truncated");
    return im;
  }
  is.get(); // the single whitespace before the raster
  const std::size_t bpp = maxval > 255 ? 2 : 1;
  std::string raster(n * bpp, '\0');
  if(!is.read(&raster[0], std::streamsize(raster.size())))
    throw std::runtime_error("'" + path + "' is truncated");
  for(std::size_t i = 0; i < n; ++i) {
    const auto* p = reinterpret_cast<const unsigned char*>(raster.data()) + i * bpp;
    im.pixels[i] = bpp == 1 ? double(p[0]) : double(p[0] << 8 | p[1]);
  }
  return im;
}

inline Gray_image read_png(const std::string& path, const std::string& bytes)
{
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  auto bad = [&](const std::string& why) { return std::runtime_error("'" + path + "': " + why); };
  std::size_t pos = 8;
  std::uint32_t width = 0, height = 0;
  int depth = 0, color = -1, interlace = 0;
  std::string idat;
  while(pos + 12 <= size) {
    const std::uint32_t length = be32(data + pos);
    const std::string type(bytes, pos + 4, 4);
    if(pos + 12 + length > size)
      throw bad("truncated PNG chunk");
    const unsigned char* body = data + pos + 8;
    if(type == "IHDR") {
      if(length != 13)
        throw bad("corrupt PNG header chunk");
      width = be32(body);
      height = be32(body + 4);
      depth = body[8];
      color = body[9];
      interlace = body[12];
    } else if(type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(body), length);
    } else if(type == "IEND") {
      break;
    }
    pos += 12 + length;
  }
  const int channels = color == 0 ? 1 : color == 2 ? 3 : color == 4 ? 2 : color == 6 ? 4 : 0;
  if(width == 0 || height == 0 || channels == 0 || depth != 8 || interlace != 0)
    throw bad("only non-interlaced 8-bit gray, gray+alpha, RGB or RGBA PNG files are read");
  const std::size_t stride = std::size_t(width) * std::size_t(channels);
  // zlib expands its data by 1032 times at most: a larger image than that is corrupt, and is not
  // allocated
  if((double(stride) + 1) * double(height) > 1032.0 * double(idat.size()) + 64)
    throw bad("corrupt PNG image data (" + std::to_string(width) + " x " + std::to_string(height) +
              " pixels in " + std::to_string(idat.size()) + " compressed bytes)");
  std::vector<unsigned char> raw((stride + 1) * height);
  uLongf raw_size = uLongf(raw.size());
  if(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), uLong(idat.size())) != Z_OK ||
     raw_size != raw.size())
    throw bad("corrupt PNG image data");
  // undo the per-row filters (PNG specification, section 9)
  std::vector<unsigned char> prev(stride, 0), row(stride);
  Gray_image im;
  im.width = width;
  im.height = height;
  im.pixels.resize(std::size_t(width) * height);
  for(std::size_t j = 0; j < height; ++j) {
    const unsigned char filter = raw[j * (stride + 1)];
    const unsigned char* src = &raw[j * (stride + 1) + 1];
    for(std::size_t i = 0; i < stride; ++i) {
      const int a = i >= std::size_t(channels) ? row[i - channels] : 0, b = prev[i],
                c = i >= std::size_t(channels) ? prev[i - channels] : 0;
      int predictor = 0;
      switch(filter) {
        case 0: predictor = 0; break;
        case 1: predictor = a; break;
        case 2: predictor = b; break;
        case 3: predictor = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: throw bad("unknown PNG row filter");
      }
      row[i] = static_cast<unsigned char>(src[i] + predictor);
    }
    for(std::size_t i = 0; i < width; ++i) {
      const unsigned char* px = &row[i * std::size_t(channels)];
      im.pixels[i + width * j] = channels >= 3 ? 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2] : double(px[0]);
    }
    prev.swap(row);
  }
  return im;
}

inline void put32(std::string& out, std::uint32_t v)
{
  for(int s = 24; s >= 0; s -= 8)
    out.push_back(char((v >> s) & 0xff));
}

} // namespace detail

/// Reads a PGM (P2, P5) or an 8-bit PNG file as gray levels (colour converted by luma).
/// Throws std::runtime_error naming the file when it cannot be read.
inline Gray_image read_gray_image(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw std::runtime_error("cannot open '" + path + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0)
    return detail::read_png(path, bytes);
  return detail::read_pgm(path, bytes);
}

/// Writes an RGB picture (`rgb[3 * (i + width * j)]`, row 0 at the top) as a PNG file.
inline void write_png(const std::string& path, std::size_t width, std::size_t height,
                      const std::vector<unsigned char>& rgb)
{
  std::string raw;
  raw.reserve((3 * width + 1) * height);
  for(std::size_t j = 0; j < height; ++j) {
    raw.push_back('\0'); // no filter
    raw.append(reinterpret_cast<const char*>(&rgb[3 * width * j]), 3 * width);
  }
  std::vector<unsigned char> z(compressBound(uLong(raw.size())));
  uLongf z_size = uLongf(z.size());
  if(compress2(z.data(), &z_size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6) != Z_OK)
    throw std::runtime_error("cannot compress the picture");
  std::string png("\x89PNG\r\n\x1a\n", 8);
  auto chunk = [&](const char* type, const std::string& body) {
    detail::put32(png, std::uint32_t(body.size()));
    const std::string typed = std::string(type, 4) + body;
    png += typed;
    detail::put32(png, std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
  };
  std::string header;
  detail::put32(header, std::uint32_t(width));
  detail::put32(header, std::uint32_t(height));
  header += std::string("\x08\x02\x00\x00\x00", 5); // 8-bit RGB, no interlace
  chunk("IHDR", header);
  chunk("IDAT", std::string(reinterpret_cast<const char*>(z.data()), z_size));
  chunk("IEND", std::string());
  std::ofstream out(path, std::ios::binary);
  if(!(out << png))
    throw std::runtime_error("cannot write '" + path + "'");
}

/// Draws the segment (x0, y0)-(x1, y1) (pixel units) in `colour` into an RGB picture.
inline void draw_segment(std::vector<unsigned char>& rgb, std::size_t width, std::size_t height, double x0, double y0,
                         double x1, double y1, const std::array<unsigned char, 3>& colour)
{
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = int(std::ceil(2 * len)) + 1;
  for(int s = 0; s <= steps; ++s) {
    const double t = double(s) / double(steps);
    const long i = std::lround(x0 + t * (x1 - x0)), j = std::lround(y0 + t * (y1 - y0));
    if(i < 0 || j < 0 || i >= long(width) || j >= long(height))
      continue;
    for(int c = 0; c < 3; ++c)
      rgb[3 * (std::size_t(i) + width * std::size_t(j)) + std::size_t(c)] = colour[std::size_t(c)];
  }
}

/// The picture in gray, stretched from its lowest to its highest value, as an RGB picture.
inline std::vector<unsigned char> gray_to_rgb(const Gray_image& im)
{
  double lo = 1e300, hi = -1e300;
  for(double v : im.pixels) {
    lo = (std::min)(lo, v);
    hi = (std::max)(hi, v);
  }
  std::vector<unsigned char> rgb(3 * im.width * im.height);
  for(std::size_t p = 0; p < im.pixels.size(); ++p)
    for(int c = 0; c < 3; ++c)
      rgb[3 * p + std::size_t(c)] = static_cast<unsigned char>(hi > lo ? 255 * (im.pixels[p] - lo) / (hi - lo) : 0);
  return rgb;
}

/// Draws each closed polyline of `polylines` (ranges of points with `x()` and `y()` in pixels) in `colour`.
template <class Polylines>
void draw_closed_polylines(std::vector<unsigned char>& rgb, std::size_t width, std::size_t height,
                           const Polylines& polylines, const std::array<unsigned char, 3>& colour)
{
  for(const auto& poly : polylines)
    for(std::size_t s = 0; s < poly.size(); ++s) {
      const auto& a = poly[s];
      const auto& b = poly[(s + 1) % poly.size()];
      draw_segment(rgb, width, height, double(a.x()), double(a.y()), double(b.x()), double(b.y()), colour);
    }
}

/// Writes the picture in gray with the closed polylines drawn in `colour` as a PNG file.
template <class Polylines>
void write_contours_picture(const std::string& path, const Gray_image& im, const Polylines& polylines,
                            const std::array<unsigned char, 3>& colour = {255, 30, 30})
{
  std::vector<unsigned char> rgb = gray_to_rgb(im);
  draw_closed_polylines(rgb, im.width, im.height, polylines, colour);
  write_png(path, im.width, im.height, rgb);
}

/// A shaded picture of triangles and polylines in 3D, seen along a direction (orthographic, a
/// z-buffer, Lambert shading with a headlight): the pictures of the mesh examples, with no library.
class Mesh_picture
{
public:
  using P3 = std::array<double, 3>;

  /// Seen from `elevation` and `azimuth` (degrees; 0, 0 looks along -x with z up, as render.py).
  Mesh_picture(double elevation, double azimuth, std::size_t width = 800, std::size_t height = 600)
    : width_(width), height_(height)
  {
    const double e = elevation * M_PI / 180, a = azimuth * M_PI / 180;
    view_ = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)}; // towards the viewer
    right_ = {-std::sin(a), std::cos(a), 0};
    up_ = {-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
  }

  void add_triangle(const P3& a, const P3& b, const P3& c, const std::array<unsigned char, 3>& colour)
  {
    triangles_.push_back({{a, b, c}, colour});
  }
  void add_polyline(const std::vector<P3>& points, const std::array<unsigned char, 3>& colour)
  {
    polylines_.push_back({points, colour});
  }
  /// Every face of a polygon mesh (split into fans).
  template <class PolygonMesh>
  void add_mesh(const PolygonMesh& mesh, const std::array<unsigned char, 3>& colour)
  {
    for(auto f : faces(mesh)) {
      std::vector<P3> c;
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) {
        const auto& p = get(CGAL::vertex_point, mesh, v);
        c.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
      }
      for(std::size_t k = 1; k + 1 < c.size(); ++k)
        add_triangle(c[0], c[k], c[k + 1], colour);
    }
  }
  /// A point drawn as a small octahedron of half size `size`.
  void add_marker(const P3& c, double size, const std::array<unsigned char, 3>& colour)
  {
    for(int sx : {-1, 1})
      for(int sy : {-1, 1})
        for(int sz : {-1, 1}) {
          P3 a = c, b = c, d = c;
          a[0] += sx * size;
          b[1] += sy * size;
          d[2] += sz * size;
          add_triangle(a, b, d, colour);
        }
  }

  void write(const std::string& path) const
  {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    auto fit = [&](const P3& p) {
      const double u = dot(p, right_), v = dot(p, up_);
      lo[0] = (std::min)(lo[0], u), hi[0] = (std::max)(hi[0], u);
      lo[1] = (std::min)(lo[1], v), hi[1] = (std::max)(hi[1], v);
    };
    for(const auto& t : triangles_)
      for(const P3& p : t.first)
        fit(p);
    for(const auto& l : polylines_)
      for(const P3& p : l.first)
        fit(p);
    const double scale = 0.92 * (std::min)(double(width_) / (std::max)(1e-300, hi[0] - lo[0]),
                                           double(height_) / (std::max)(1e-300, hi[1] - lo[1]));
    const double cu = (lo[0] + hi[0]) / 2, cv = (lo[1] + hi[1]) / 2;
    auto project = [&](const P3& p) {
      return P3{double(width_) / 2 + scale * (dot(p, right_) - cu), double(height_) / 2 - scale * (dot(p, up_) - cv),
                dot(p, view_)};
    };
    std::vector<unsigned char> rgb(3 * width_ * height_, 255);
    std::vector<double> depth(width_ * height_, -1e300);
    for(const auto& t : triangles_) {
      const P3 a = project(t.first[0]), b = project(t.first[1]), c = project(t.first[2]);
      const P3 e1{t.first[1][0] - t.first[0][0], t.first[1][1] - t.first[0][1], t.first[1][2] - t.first[0][2]};
      const P3 e2{t.first[2][0] - t.first[0][0], t.first[2][1] - t.first[0][1], t.first[2][2] - t.first[0][2]};
      const P3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      const double ln = std::sqrt(dot(n, n));
      const double shade = ln > 0 ? 0.25 + 0.75 * std::abs(dot(n, view_)) / ln : 0.25;
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
      if(std::abs(area) < 1e-12)
        continue;
      const long i0 = (std::max)(0L, long(std::floor((std::min)({a[0], b[0], c[0]}))));
      const long i1 = (std::min)(long(width_) - 1, long(std::ceil((std::max)({a[0], b[0], c[0]}))));
      const long j0 = (std::max)(0L, long(std::floor((std::min)({a[1], b[1], c[1]}))));
      const long j1 = (std::min)(long(height_) - 1, long(std::ceil((std::max)({a[1], b[1], c[1]}))));
      for(long j = j0; j <= j1; ++j)
        for(long i = i0; i <= i1; ++i) {
          const double x = double(i) + 0.5, y = double(j) + 0.5;
          const double wa = ((b[0] - x) * (c[1] - y) - (c[0] - x) * (b[1] - y)) / area;
          const double wb = ((c[0] - x) * (a[1] - y) - (a[0] - x) * (c[1] - y)) / area;
          const double wc = 1 - wa - wb;
          if(wa < 0 || wb < 0 || wc < 0)
            continue;
          const double z = wa * a[2] + wb * b[2] + wc * c[2];
          const std::size_t k = std::size_t(i) + width_ * std::size_t(j);
          if(z <= depth[k])
            continue;
          depth[k] = z;
          for(int ch = 0; ch < 3; ++ch)
            rgb[3 * k + std::size_t(ch)] = static_cast<unsigned char>(shade * t.second[std::size_t(ch)]);
        }
    }
    for(const auto& l : polylines_)
      for(std::size_t s = 0; s + 1 < l.first.size(); ++s) {
        const P3 a = project(l.first[s]), b = project(l.first[s + 1]);
        for(double o : {-1.0, 0.0, 1.0}) {
          draw_segment(rgb, width_, height_, a[0] + o, a[1], b[0] + o, b[1], l.second);
          draw_segment(rgb, width_, height_, a[0], a[1] + o, b[0], b[1] + o, l.second);
        }
      }
    write_png(path, width_, height_, rgb);
  }

private:
  static double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

  std::size_t width_, height_;
  P3 view_, right_, up_;
  std::vector<std::pair<std::array<P3, 3>, std::array<unsigned char, 3> > > triangles_;
  std::vector<std::pair<std::vector<P3>, std::array<unsigned char, 3> > > polylines_;
};

/// Writes closed 2D polylines in CGAL's polylines format: one line per polyline, the number of
/// points, then `x y 0` for each, the first repeated at the end (precision 17).
template <class Polylines>
void write_closed_polylines(const std::string& path, const Polylines& polylines)
{
  std::ofstream out(path);
  out << std::setprecision(17);
  for(const auto& poly : polylines) {
    out << poly.size() + 1;
    for(std::size_t s = 0; s <= poly.size(); ++s)
      out << ' ' << poly[s % poly.size()].x() << ' ' << poly[s % poly.size()].y() << " 0";
    out << '\n';
  }
  if(!out)
    throw std::runtime_error("cannot write '" + path + "'");
}

} // namespace ds_example

#endif
