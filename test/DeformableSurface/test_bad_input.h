#ifndef DS_TEST_BAD_INPUT_H
#define DS_TEST_BAD_INPUT_H

// Copyright (c) 2026 DeformableSurface contributors.
// The table of the bad-input test (test_bad_input.cpp; the cases in test_bad_input_*.cpp, compiled
// apart): bad input sent to every public entry point of the package, one case per row (header,
// entry point, kind of bad input, expected outcome), with the checks and shapes the cases share.
//
// An expected outcome is either an error (an exception of the documented type whose message names
// the entry point and the problem; the caller's mesh or points are unchanged and valid) or a valid
// documented result (a valid mesh with finite coordinates, the documented status). Inputs are
// small and iteration counts low, so no case can hang.

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/adaptive_refinement.h>
#include <DeformableSurface/assembly_deformation.h>
#include <DeformableSurface/boundary_operators.h>
#include <DeformableSurface/deformable_superquadric.h>
#include <DeformableSurface/differential_operators.h>
#include <DeformableSurface/dynamic_nurbs.h>
#include <DeformableSurface/dynamic_subdivision_surface.h>
#include <DeformableSurface/feature_recovery.h>
#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/implicit_field_2.h>
#include <DeformableSurface/implicit_field_3.h>
#include <DeformableSurface/intelligent_balloon.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/mesh_segmentation.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/oriented_particles.h>
#include <DeformableSurface/parametric_surface.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/probabilistic_fitting.h>
#include <DeformableSurface/rubber_sweeper.h>
#include <DeformableSurface/scalar_field_deformation.h>
#include <DeformableSurface/shape_tracking.h>
#include <DeformableSurface/sketch_inflation.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/subdivision.h>
#include <DeformableSurface/swept_surface.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>
#include <DeformableSurface/tensor_product_surface.h>
#include <DeformableSurface/topological_distance.h>
#include <DeformableSurface/topology_adaptive_snake_2.h>
#include <DeformableSurface/visitor.h>

#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include "test_helpers.h"
#include "../../examples/DeformableSurface/example_clouds.h"
#include "../../examples/DeformableSurface/example_images.h"

namespace ds_bad_input {

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;
using P2 = K::Point_2;
using P3 = K::Point_3;
using V2 = K::Vector_2;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;
using vertex_descriptor = Mesh::Vertex_index;
using face_descriptor = Mesh::Face_index;

const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double inf_value = std::numeric_limits<double>::infinity();

// ------------------------------------------------------------------------------------------- table

// The kinds of bad input.
enum class Kind
{
  empty,              // no element at all
  single,             // one element (or too few)
  nan,                // a NaN coordinate or value
  infinite,           // an infinite coordinate or value
  duplicate,          // duplicate points
  collinear,          // all points on a line
  coplanar,           // all points on a plane where a volume is needed
  huge,               // coordinates of 1e12
  tiny,               // coordinates of 1e-12
  degenerate_face,    // a face of zero area
  non_triangle,       // a face that is not a triangle
  non_manifold,       // a non-manifold vertex or edge, or an open mesh where a closed one is needed
  disconnected,       // several components
  negative_size,      // a negative (or zero) length, size, radius, spacing
  zero_iterations,    // zero iterations, levels, resolution
  nonpositive_weight, // alpha <= 0: a weight, stiffness, time step that is not positive
  nan_parameter,      // a NaN parameter
  out_of_range,       // another parameter out of its documented range
  bad_file            // a missing, truncated or corrupt file
};

inline const char* kind_name(Kind k)
{
  switch(k) {
    case Kind::empty: return "empty";
    case Kind::single: return "single element";
    case Kind::nan: return "NaN coordinate";
    case Kind::infinite: return "infinite coordinate";
    case Kind::duplicate: return "duplicate points";
    case Kind::collinear: return "collinear";
    case Kind::coplanar: return "coplanar";
    case Kind::huge: return "coordinates 1e12";
    case Kind::tiny: return "coordinates 1e-12";
    case Kind::degenerate_face: return "degenerate face";
    case Kind::non_triangle: return "non-triangle face";
    case Kind::non_manifold: return "non-manifold or open";
    case Kind::disconnected: return "disconnected";
    case Kind::negative_size: return "negative size";
    case Kind::zero_iterations: return "zero iterations";
    case Kind::nonpositive_weight: return "weight <= 0";
    case Kind::nan_parameter: return "NaN parameter";
    case Kind::out_of_range: return "parameter out of range";
    case Kind::bad_file: return "bad file";
  }
  return "?";
}

// The expected outcome of a case.
enum class Outcome
{
  error, // an exception of `type` whose message contains every word of `words`
  valid, // no exception; the case checks the documented result
  pending  // a header without cases yet (see the header check)
};

struct Expect
{
  Outcome outcome = Outcome::valid;
  std::string type;               // "std::invalid_argument" or "std::runtime_error"
  std::vector<std::string> words; // the entry point and the problem, as the message names them
  bool is_error() const { return outcome == Outcome::error; }
};

inline Expect invalid_argument(std::vector<std::string> words) { return Expect{Outcome::error, "std::invalid_argument", std::move(words)}; }
inline Expect runtime_error(std::vector<std::string> words) { return Expect{Outcome::error, "std::runtime_error", std::move(words)}; }
inline Expect valid() { return Expect{Outcome::valid, "", {}}; }
inline Expect pending() { return Expect{Outcome::pending, "", {}}; }

struct Entry
{
  std::string header; // the file name in include/DeformableSurface
  std::string entry;  // the entry point
  Kind kind;
  std::string input;  // what the input is, in a few words
  Expect expect;
  std::function<void(const Expect&)> run;
};

using Table = std::vector<Entry>;

// A header without cases yet: it stays in the table, and the header check fails once it declares a
// public entry point.
inline void add_pending(Table& t, const std::string& header)
{
  t.push_back(Entry{header, "(pending)", Kind::empty, "(no case yet)", pending(), nullptr});
}

inline void add(Table& t, const std::string& header, const std::string& entry, Kind kind, const std::string& input, Expect expect,
         std::function<void(const Expect&)> run)
{
  t.push_back(Entry{header, entry, kind, input, std::move(expect), std::move(run)});
}

// ------------------------------------------------------------------------------------------- checks

// Runs `f` once and checks its outcome against `x`: no exception for a valid result; otherwise an
// exception of the expected type whose message contains each expected word.
template <class F>
void call(const Expect& x, F&& f)
{
  std::string type = "none", message;
  try {
    f();
  } catch(const std::invalid_argument& e) {
    type = "std::invalid_argument";
    message = e.what();
  } catch(const std::runtime_error& e) {
    type = "std::runtime_error";
    message = e.what();
  } catch(const Catch::TestFailureException&) {
    throw; // a failed check inside the call
  } catch(const std::exception& e) {
    type = std::string("another std::exception: ") + e.what();
    message = e.what();
  } catch(...) {
    type = "a non-standard exception";
  }
  INFO("exception: " << type << ", message: " << message);
  if(!x.is_error()) {
    REQUIRE(type == "none");
    return;
  }
  REQUIRE(type == x.type);
  for(const std::string& w : x.words)
    REQUIRE_THAT(message, Catch::Contains(w));
}

inline bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

inline bool same_point(const P3& a, const P3& b)
{
  return same_number(a.x(), b.x()) && same_number(a.y(), b.y()) && same_number(a.z(), b.z());
}
inline bool same_point(const P2& a, const P2& b) { return same_number(a.x(), b.x()) && same_number(a.y(), b.y()); }

inline bool is_finite(const P3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
inline bool is_finite(const P2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }
inline bool is_finite(const V3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// The counts and the positions of a mesh, to check that a failed call left it as it was.
struct Mesh_snapshot
{
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::vector<P3> points;
  explicit Mesh_snapshot(const Mesh& m) : vertices(m.number_of_vertices()), edges(m.number_of_edges()), faces(m.number_of_faces())
  {
    for(auto v : m.vertices())
      points.push_back(m.point(v));
  }
  bool same_as(const Mesh& m) const
  {
    if(m.number_of_vertices() != vertices || m.number_of_edges() != edges || m.number_of_faces() != faces)
      return false;
    std::size_t i = 0;
    for(auto v : m.vertices())
      if(!same_point(points[i++], m.point(v)))
        return false;
    return true;
  }
};

template <class Point>
bool same_points(const std::vector<Point>& a, const std::vector<Point>& b)
{
  if(a.size() != b.size())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(!same_point(a[i], b[i]))
      return false;
  return true;
}

// A valid polygon mesh with finite coordinates.
inline void require_valid(const Mesh& m)
{
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  for(auto v : m.vertices())
    REQUIRE(is_finite(m.point(v)));
}

template <class Point>
void require_finite(const std::vector<Point>& points)
{
  for(const auto& p : points)
    REQUIRE(is_finite(p));
}

// Runs `f` on the mesh `m` (a call that may change it): on an error `m` must be unchanged, on a
// valid result it must be a valid mesh with finite coordinates. A valid input mesh stays valid.
template <class F>
void mesh_call(const Expect& x, Mesh& m, F&& f)
{
  const Mesh_snapshot before(m);
  const bool was_valid = CGAL::is_valid_polygon_mesh(m);
  call(x, f);
  if(x.is_error()) {
    REQUIRE(before.same_as(m));
    REQUIRE(CGAL::is_valid_polygon_mesh(m) == was_valid);
  } else {
    require_valid(m);
  }
}

// Runs `f` that reads the points `pts` (and may write the mesh `out`, empty on entry): the points are
// unchanged, and `out` stays empty on an error and is valid on success.
template <class Point, class F>
void points_call(const Expect& x, const std::vector<Point>& pts, Mesh& out, F&& f)
{
  const std::vector<Point> before = pts;
  mesh_call(x, out, f);
  REQUIRE(same_points(before, pts));
}

// ------------------------------------------------------------------------------------------- shapes

// A closed, outward-oriented tetrahedron.
inline Mesh tetrahedron(double s = 1, P3 c = P3(0, 0, 0))
{
  Mesh m;
  CGAL::make_tetrahedron(P3(c.x() + s, c.y() + s, c.z() + s), P3(c.x() - s, c.y() - s, c.z() + s),
                         P3(c.x() - s, c.y() + s, c.z() - s), P3(c.x() + s, c.y() - s, c.z() - s), m);
  return m;
}

// The unit-radius icosphere (Loop levels `levels`) scaled by `s` around `c`.
inline Mesh sphere(int levels = 1, double s = 1, P3 c = P3(0, 0, 0)) { return ds_test::icosphere<K>(levels, s, c); }

// The unit square sheet with n x n vertices, scaled by s.
inline Mesh sheet(int n = 4, double s = 1)
{
  Mesh m = ds_test::unit_square_sheet<Mesh>(n);
  for(auto v : m.vertices())
    m.point(v) = P3(s * m.point(v).x(), s * m.point(v).y(), s * m.point(v).z());
  return m;
}

// The mesh with every coordinate multiplied by s.
inline Mesh scaled(Mesh m, double s)
{
  for(auto v : m.vertices())
    m.point(v) = P3(s * m.point(v).x(), s * m.point(v).y(), s * m.point(v).z());
  return m;
}

// The mesh with the first coordinate of its first vertex set to x (NaN, infinity).
inline Mesh with_first_x(Mesh m, double x)
{
  const auto v = *m.vertices().begin();
  m.point(v) = P3(x, m.point(v).y(), m.point(v).z());
  return m;
}

// The mesh with a face of zero area: a vertex moved onto a neighbour (exactly).
inline Mesh with_degenerate_face(Mesh m)
{
  const auto h = *m.halfedges().begin();
  m.point(m.target(h)) = m.point(m.source(h));
  return m;
}

// A closed quad mesh (a cube).
inline Mesh cube_of_quads()
{
  Mesh m;
  CGAL::make_hexahedron(P3(0, 0, 0), P3(1, 0, 0), P3(1, 1, 0), P3(0, 1, 0), P3(0, 1, 1), P3(0, 0, 1), P3(1, 0, 1),
                        P3(1, 1, 1), m);
  return m;
}

// Two triangles that share one vertex only (a non-manifold vertex).
inline Mesh bowtie()
{
  Mesh m;
  const auto o = m.add_vertex(P3(0, 0, 0));
  const auto a = m.add_vertex(P3(1, 0, 0)), b = m.add_vertex(P3(1, 1, 0));
  const auto c = m.add_vertex(P3(-1, 0, 0)), d = m.add_vertex(P3(-1, -1, 0));
  m.add_face(o, a, b);
  m.add_face(o, c, d);
  return m;
}

// Two disjoint closed meshes.
inline Mesh two_spheres(double r = 1, double gap = 3)
{
  Mesh m = sphere(1, r);
  Mesh other = sphere(1, r, P3(gap, 0, 0));
  CGAL::copy_face_graph(other, m);
  return m;
}

// Points on a line, on a plane.
inline std::vector<P3> line_points(std::size_t n = 40)
{
  std::vector<P3> pts;
  for(std::size_t i = 0; i < n; ++i)
    pts.emplace_back(0.1 * double(i), 0.2 * double(i), 0.0);
  return pts;
}
inline std::vector<P3> plane_points(std::size_t n = 8)
{
  std::vector<P3> pts;
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      pts.emplace_back(double(i) / double(n - 1), double(j) / double(n - 1), 0.0);
  return pts;
}
inline std::vector<P3> sphere_points(std::size_t n = 200, double r = 1, P3 c = P3(0, 0, 0))
{
  return ds_test::fibonacci_sphere<K>(n, r, c);
}
inline std::vector<P3> scaled(std::vector<P3> pts, double s)
{
  for(auto& p : pts)
    p = P3(s * p.x(), s * p.y(), s * p.z());
  return pts;
}
inline std::vector<P3> with_first_x(std::vector<P3> pts, double x)
{
  pts[0] = P3(x, pts[0].y(), pts[0].z());
  return pts;
}
inline std::vector<P3> repeated(const P3& p, std::size_t n)
{
  return std::vector<P3>(n, p);
}

} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- fields

namespace ds_bad_input {

using Image3 = DS::Image_field_3<K>;
using Image2 = DS::Image_field_2<K>;
using Field = DS::Point_set_field_3<K, CGAL::Sequential_tag>;

// A small image of a bright ball (1 inside, 0 outside) with voxels of `spacing`.
inline Image3 ball_image(std::size_t n = 12, double spacing = 1)
{
  const double c = 0.5 * double(n - 1), r = 0.3 * double(n);
  std::vector<double> v(n * n * n);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < n; ++i) {
        const double d = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c)) - r;
        v[i + n * (j + n * k)] = std::clamp(0.5 - d, 0.0, 1.0);
      }
  return Image3({n, n, n}, {spacing, spacing, spacing}, P3(0, 0, 0), v);
}

inline Image2 disc_image(std::size_t n = 24, double spacing = 1)
{
  const double c = 0.5 * double(n - 1), r = 0.3 * double(n);
  std::vector<double> v(n * n);
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      const double d = std::sqrt((i - c) * (i - c) + (j - c) * (j - c)) - r;
      v[i + n * j] = std::clamp(0.5 - d, 0.0, 1.0);
    }
  return Image2({n, n}, {spacing, spacing}, P2(0, 0), v);
}

inline bool is_finite_image(const Image3& im)
{
  for(double v : im.voxels())
    if(!std::isfinite(v))
      return false;
  return true;
}
inline bool is_finite_image(const Image2& im)
{
  for(double v : im.pixels())
    if(!std::isfinite(v))
      return false;
  return true;
}

// A directory of this process for the files of the reader cases, removed at exit.
struct Scratch_directory
{
  std::filesystem::path path =
    std::filesystem::temp_directory_path() / ("ds_bad_input_" + std::to_string(long(::getpid())));
  Scratch_directory() { std::filesystem::create_directories(path); }
  ~Scratch_directory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

// A file of the scratch directory with the given bytes.
inline std::string temporary_file(const std::string& name, const std::string& bytes)
{
  static const Scratch_directory scratch;
  const std::string path = (scratch.path / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}


// ------------------------------------------------------------------------------------------- speeds


// ------------------------------------------------------------------------------------------- readers

// A gray 8-bit PNG file of the given size whose IDAT chunk is `idat` (the CRCs are not checked).
inline std::string gray_png(std::uint32_t width, std::uint32_t height, const std::string& idat)
{
  std::string png("\x89PNG\r\n\x1a\n", 8);
  auto chunk = [&](const std::string& type, const std::string& body) {
    ds_example::detail::put32(png, std::uint32_t(body.size()));
    png += type + body;
    ds_example::detail::put32(png, 0);
  };
  std::string header;
  ds_example::detail::put32(header, width);
  ds_example::detail::put32(header, height);
  header += std::string("\x08\x00\x00\x00\x00", 5);
  chunk("IHDR", header);
  chunk("IDAT", idat);
  chunk("IEND", "");
  return png;
}


} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- toolkit

namespace ds_bad_input {

// Every vertex curvature of `m` is finite.
inline void require_finite_curvatures(const Mesh& m)
{
  for(auto v : m.vertices()) {
    const auto c = DS::vertex_curvature(v, m);
    REQUIRE(is_finite(c.normal));
    REQUIRE(is_finite(c.mean_curvature_normal));
    REQUIRE(std::isfinite(c.mean_curvature));
    REQUIRE(std::isfinite(c.gaussian_curvature));
    REQUIRE(std::isfinite(c.area));
  }
}

inline Mesh::Halfedge_index first_border_halfedge(const Mesh& m)
{
  for(auto h : m.halfedges())
    if(m.is_border(h))
      return h;
  return Mesh::null_halfedge();
}

inline std::vector<face_descriptor> all_faces(const Mesh& m) { return std::vector<face_descriptor>(m.faces().begin(), m.faces().end()); }

// A soup of three triangles on one edge (a non-manifold edge).
inline std::vector<std::vector<std::size_t> > three_triangles_on_an_edge() { return {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}; }



} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- surface models

namespace ds_bad_input {

using Tflow = DS::Tangential_flow_reconstruction_3<Mesh, CGAL::Sequential_tag>;

// A closed seed sphere of radius r (edges about r / 2) around c.
inline Mesh seed_sphere(double r = 2, P3 c = P3(0, 0, 0))
{
  Mesh m;
  DS::add_seed_sphere(m, c, r, 0.5 * r);
  return m;
}

// A mesh with an open non-manifold vertex: two tetrahedra that share a vertex, each with a face missing
// at it (a closed non-manifold vertex cannot be built in a halfedge structure).
inline Mesh pinched_tetrahedra()
{
  Mesh m;
  const auto v = m.add_vertex(P3(0, 0, 0));
  const auto a0 = m.add_vertex(P3(1, 0, 0)), a1 = m.add_vertex(P3(1, 1, 0)), a2 = m.add_vertex(P3(1, 0, 1));
  const auto b0 = m.add_vertex(P3(-1, 0, 0)), b1 = m.add_vertex(P3(-1, 0, 1)), b2 = m.add_vertex(P3(-1, 1, 0));
  m.add_face(v, a1, a0);
  m.add_face(v, a0, a2);
  m.add_face(v, b1, b0);
  m.add_face(v, b0, b2);
  m.add_face(a0, a1, a2);
  m.add_face(b0, b1, b2);
  return m;
}






} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- planar models

namespace ds_bad_input {

using Snake = DS::Active_contour_2<K>;
using T_snake = DS::Topology_adaptive_snake_2<K>;

inline std::vector<P2> circle_2(P2 c, double r, std::size_t n)
{
  std::vector<P2> pts;
  for(std::size_t i = 0; i < n; ++i) {
    const double a = 2 * CGAL_PI * double(i) / double(n);
    pts.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return pts;
}

inline bool finite_points(const std::vector<P2>& pts)
{
  for(const P2& p : pts)
    if(!is_finite(p))
      return false;
  return true;
}


} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- dynamics, sweepers, assemblies

namespace ds_bad_input {

using Dynamics = DS::Lagrangian_dynamics_3<Mesh>;
using Dss = DS::Dynamic_subdivision_surface_3<Mesh>;
using Sweeper = DS::Rubber_sweeper_deformation_3<Mesh, Mesh::Property_map<vertex_descriptor, P3>, CGAL::Sequential_tag>;
using Spline = DS::Cubic_spline_trajectory_3<K>;
using Assembly = DS::Assembly_deformation_3<Mesh>;
using PV = Assembly::Vertex;


} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- parametric models, particles, fitting

namespace ds_bad_input {

using Basis = DS::B_spline_basis;
using Surface = DS::Tensor_product_surface_3<K>;
using Curve = DS::B_spline_curve_3<K>;
using Nurbs = DS::Dynamic_nurbs_3<K>;
using Superquadric = DS::Superquadric_3<K>;
using Dsq = DS::Deformable_superquadric_3<K>;
using Particles = DS::Oriented_particle_system_3<K, CGAL::Sequential_tag>;

// A flat bicubic patch over [0, 3] x [0, 3] with n x n control points.
inline Surface flat_patch(std::size_t n = 4)
{
  std::vector<P3> control;
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      control.emplace_back(3.0 * double(i) / double(n - 1), 3.0 * double(j) / double(n - 1), 0);
  return Surface(Basis::uniform(3, n, DS::Knot_vector_type::CLAMPED), Basis::uniform(3, n, DS::Knot_vector_type::CLAMPED), control);
}

// A surface whose points are NaN.
struct Nan_surface
{
  using Point_3 = P3;
  P3 point(double, double) const { return P3(nan_value, 0, 0); }
  std::pair<double, double> domain_u() const { return {0, 1}; }
  std::pair<double, double> domain_v() const { return {0, 1}; }
  bool is_periodic_u() const { return false; }
  bool is_periodic_v() const { return false; }
};

// A flat sheet z = 0 over [0, 1]^2.
struct Flat_sheet
{
  using Point_3 = P3;
  double s = 1;
  P3 point(double u, double v) const { return P3(s * u, s * v, 0); }
  std::pair<double, double> domain_u() const { return {0, 1}; }
  std::pair<double, double> domain_v() const { return {0, 1}; }
  bool is_periodic_u() const { return false; }
  bool is_periodic_v() const { return false; }
};


// ------------------------------------------------------------------------------- sketch inflation

// A closed stroke: the circle of radius r about (cx, cy), n points.
inline std::vector<P2> stroke_circle(double cx, double cy, double r, int n = 60)
{
  std::vector<P2> s;
  for(int k = 0; k < n; ++k)
    s.emplace_back(cx + r * std::cos(2 * CGAL_PI * k / n), cy + r * std::sin(2 * CGAL_PI * k / n));
  return s;
}


// ------------------------------------------------------------------------ scalar-field deformation


} // namespace ds_bad_input

namespace ds_bad_input {

// the cases, one group per function (each part of the test defines some)
void add_field_cases(Table& t);
void add_speed_cases(Table& t);
void add_reader_cases(Table& t);
void add_operator_cases(Table& t);
void add_mesh_tool_cases(Table& t);
void add_tangential_flow_cases(Table& t);
void add_level_set_cases(Table& t);
void add_flow_cases(Table& t);
void add_balloon_cases(Table& t);
void add_tracking_cases(Table& t);
void add_snake_cases(Table& t);
void add_dynamics_cases(Table& t);
void add_parametric_cases(Table& t);
void add_sketch_cases(Table& t);
void add_scalar_field_cases(Table& t);
void add_multi_view_cases(Table& t);

} // namespace ds_bad_input

#endif
