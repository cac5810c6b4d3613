// Shared plumbing of the benchmarks: a timer, the resident memory (current and peak), one table
// printed and written as CSV, and the quality figures of a triangle mesh against points.
#ifndef DS_BENCH_SUPPORT_H
#define DS_BENCH_SUPPORT_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace ds_bench {

// The rubber sweepers' benchmark handle of a mesh: the vertex farthest along x, the mesh's largest
// side, and the control points of a bent trajectory about a fifth of it long from the handle (`bend`
// +1 or -1: towards +y or -y).
template <class Mesh>
struct Sweeper_handle
{
  using Point = typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type;
  typename boost::graph_traits<Mesh>::vertex_descriptor vertex;
  double size = 0;
  std::vector<Point> trajectory(double bend = 1) const
  {
    using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;
    return {p0, p0 + Vector(0.1 * size, bend * 0.05 * size, 0), p0 + Vector(0.15 * size, bend * 0.15 * size, 0.05 * size)};
  }
  Point p0;
};

template <class Mesh>
Sweeper_handle<Mesh> sweeper_handle(const Mesh& m)
{
  Sweeper_handle<Mesh> out;
  const auto vpm = get(CGAL::vertex_point, m);
  CGAL::Bbox_3 box;
  out.vertex = *vertices(m).begin();
  for(auto v : vertices(m)) {
    box += get(vpm, v).bbox();
    if(get(vpm, v).x() > get(vpm, out.vertex).x())
      out.vertex = v;
  }
  out.size = (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  out.p0 = get(vpm, out.vertex);
  return out;
}

inline double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The resident set size of the process in MiB (Linux /proc/self/statm).
inline double resident_mib()
{
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// Gives the free heap memory back to the system (glibc's malloc_trim), so that the resident size
/// is what is in use and the peak growth of a run is not hidden by memory freed earlier.
inline void release_free_memory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

/// Resets the peak resident set size to the current one (Linux >= 4.0: writing 5 to
/// /proc/self/clear_refs). Returns false when the kernel refuses.
inline bool reset_peak_resident()
{
  std::ofstream clear_refs("/proc/self/clear_refs");
  clear_refs << "5";
  clear_refs.flush();
  return bool(clear_refs);
}

/// The peak resident set size of the process in MiB since the start or the last
/// `reset_peak_resident()` (VmHWM of /proc/self/status); 0 if unknown.
inline double peak_resident_mib()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while(status >> key) {
    if(key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib / 1024.0;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

/// `v` with `digits` digits after the point, for the table.
inline std::string fixed(double v, int digits)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

/// A table of strings: printed aligned on stdout, written as CSV.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}

  template <class... T>
  void add(const T&... cells)
  {
    std::vector<std::string> row;
    (row.push_back(to_string(cells)), ...);
    rows_.push_back(std::move(row));
  }

  void print(std::ostream& os, const std::string& title) const
  {
    std::vector<std::size_t> w(header_.size());
    for(std::size_t c = 0; c < header_.size(); ++c) {
      w[c] = header_[c].size();
      for(const auto& r : rows_)
        w[c] = std::max(w[c], r[c].size());
    }
    os << "\n" << title << "\n";
    auto line = [&](const std::vector<std::string>& r) {
      for(std::size_t c = 0; c < r.size(); ++c)
        os << (c ? "  " : "") << std::setw(int(w[c])) << (c == 0 ? std::left : std::right) << r[c];
      os << std::right << "\n";
    };
    line(header_);
    for(const auto& r : rows_)
      line(r);
  }

  // Writes the table as CSV when `path` is not empty (the benchmarks' --csv option); throws when it cannot.
  void write_csv_if_asked(const std::string& path) const
  {
    if(path.empty())
      return;
    if(!write_csv(path))
      throw std::runtime_error("cannot write '" + path + "'");
    std::cerr << "wrote " << path << "\n";
  }

  bool write_csv(const std::string& path) const
  {
    std::ofstream out(path);
    if(!out)
      return false;
    auto line = [&](const std::vector<std::string>& r) {
      for(std::size_t c = 0; c < r.size(); ++c)
        out << (c ? "," : "") << r[c];
      out << "\n";
    };
    line(header_);
    for(const auto& r : rows_)
      line(r);
    return bool(out);
  }

private:
  template <class T>
  static std::string to_string(const T& v)
  {
    std::ostringstream os;
    if constexpr(std::is_floating_point<T>::value)
      os << std::setprecision(4) << v;
    else
      os << v;
    return os.str();
  }
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// --- quality of a triangle mesh ---------------------------------------------------------------

/// Mean and maximum of a set of distances; NaN when there is none.
struct Distance_stats
{
  double mean = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

/// The `Distance_stats` of the values `distance(q)` over `queries`.
template <class PointRange, class Distance>
Distance_stats distance_stats(const PointRange& queries, const Distance& distance)
{
  Distance_stats s;
  double sum = 0, max = 0;
  std::size_t n = 0;
  for(const auto& q : queries) {
    const double d = distance(q);
    sum += d;
    max = (std::max)(max, d);
    ++n;
  }
  if(n > 0) {
    s.mean = sum / double(n);
    s.max = max;
  }
  return s;
}

/// The distances from `queries` to the triangles of `tm` (an AABB tree). NaN if `tm` has no face.
template <class PointRange, class TriangleMesh>
Distance_stats distances_to_mesh(const PointRange& queries, const TriangleMesh& tm)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;
  if(faces(tm).empty())
    return Distance_stats();
  Tree tree(faces(tm).first, faces(tm).second, tm);
  tree.accelerate_distance_queries();
  return distance_stats(queries, [&](const Point& q) { return std::sqrt(tree.squared_distance(q)); });
}

/// The distances from `queries` to their nearest point of `field`, any class with
/// `nearest_point(q)` returning an index and `point(i)` (e.g. `DS::Point_set_field_3`).
template <class PointRange, class Field>
Distance_stats distances_to_points(const PointRange& queries, const Field& field)
{
  return distance_stats(queries, [&](const auto& q) {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(q, field.point(field.nearest_point(q)))));
  });
}

/// `n` points drawn uniformly by area on the triangles of `tm`, deterministically from `seed`
/// (a `std::mt19937`). Empty if `tm` has no area.
template <class TriangleMesh>
auto sample_uniformly(const TriangleMesh& tm, std::size_t n, unsigned seed)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const auto vpm = get(CGAL::vertex_point, tm);
  std::vector<std::array<Point, 3> > triangles;
  std::vector<double> cumulative_area;
  double total = 0;
  for(face_descriptor f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::array<Point, 3> t = {get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm))};
    total += std::sqrt(CGAL::to_double(CGAL::squared_area(t[0], t[1], t[2])));
    triangles.push_back(t);
    cumulative_area.push_back(total);
  }
  std::vector<Point> samples;
  if(!(total > 0))
    return samples;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  samples.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double a = uniform(rng) * total;
    const std::size_t j = std::size_t(std::upper_bound(cumulative_area.begin(), cumulative_area.end(), a) -
                                      cumulative_area.begin());
    const auto& t = triangles[(std::min)(j, triangles.size() - 1)];
    // uniform in the triangle: sqrt trick
    const double r1 = std::sqrt(uniform(rng)), r2 = uniform(rng);
    const double w0 = 1 - r1, w1 = r1 * (1 - r2), w2 = r1 * r2;
    samples.emplace_back(w0 * t[0].x() + w1 * t[1].x() + w2 * t[2].x(), w0 * t[0].y() + w1 * t[1].y() + w2 * t[2].y(),
                         w0 * t[0].z() + w1 * t[1].z() + w2 * t[2].z());
  }
  return samples;
}

/// The fraction (in [0, 1]) of the triangles of `tm` whose smallest angle is below `degrees`;
/// degenerate triangles count as such. NaN if `tm` has no face.
template <class TriangleMesh>
double fraction_of_small_angles(const TriangleMesh& tm, double degrees)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  const double cos_bound = std::cos(degrees * 3.14159265358979323846 / 180.0);
  std::size_t small = 0, n = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto &a = get(vpm, source(h, tm)), &b = get(vpm, target(h, tm)), &c = get(vpm, target(next(h, tm), tm));
    std::array<double, 3> l2 = {CGAL::to_double(CGAL::squared_distance(b, c)), CGAL::to_double(CGAL::squared_distance(c, a)),
                                CGAL::to_double(CGAL::squared_distance(a, b))};
    std::sort(l2.begin(), l2.end());
    ++n;
    // the smallest angle is opposite the shortest edge (law of cosines)
    const double denominator = 2 * std::sqrt(l2[1] * l2[2]);
    if(!(l2[0] > 0) || !(denominator > 0) || (l2[1] + l2[2] - l2[0]) / denominator > cos_bound)
      ++small;
  }
  return n > 0 ? double(small) / double(n) : std::numeric_limits<double>::quiet_NaN();
}

/// The non-empty pieces of `s` between the separators `sep` (a comma-separated option).
inline std::vector<std::string> split(const std::string& s, char sep)
{
  std::vector<std::string> parts;
  std::istringstream is(s);
  std::string part;
  while(std::getline(is, part, sep))
    if(!part.empty())
      parts.push_back(part);
  return parts;
}

/// The `key=value` lines of a file (a peer's summary); empty when the file cannot be read.
inline std::map<std::string, std::string> read_summary(const std::string& path)
{
  std::map<std::string, std::string> kv;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line)) {
    const auto eq = line.find('=');
    if(eq != std::string::npos)
      kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

/// The number at `key` of a summary, NaN when it is missing or not a number.
inline double summary_number(const std::map<std::string, std::string>& kv, const std::string& key)
{
  const auto it = kv.find(key);
  if(it == kv.end())
    return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(it->second);
  } catch(const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

} // namespace ds_bench

#endif
