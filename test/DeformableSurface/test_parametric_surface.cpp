#include <DeformableSurface/parametric_surface.h>

#include <DeformableSurface/mesh_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {
constexpr double pi = 3.14159265358979323846;

// the concept's own example, written by hand: a sphere of radius r (periodic in u, poles at the ends of v)
struct Sphere
{
  using Point_3 = Point;
  double r = 1;
  Point c = Point(0, 0, 0);
  std::pair<double, double> domain_u() const { return {0, 2 * pi}; }
  std::pair<double, double> domain_v() const { return {-pi / 2, pi / 2}; }
  bool is_periodic_u() const { return true; }
  bool is_periodic_v() const { return false; }
  Point_3 point(double u, double v) const
  {
    return Point_3(c.x() + r * std::cos(v) * std::cos(u), c.y() + r * std::cos(v) * std::sin(u), c.z() + r * std::sin(v));
  }
};

// a cylinder that closes along u by geometry only (not declared periodic): its seam must be welded
struct Tube
{
  using Point_3 = Point;
  std::pair<double, double> domain_u() const { return {0, 1}; }
  std::pair<double, double> domain_v() const { return {0, 2}; }
  bool is_periodic_u() const { return false; }
  bool is_periodic_v() const { return false; }
  Point_3 point(double u, double v) const
  {
    const double a = 2 * pi * (u >= 1 ? 0 : u); // exactly the first row at u = 1
    return Point_3(std::cos(a), std::sin(a), v);
  }
};

// a flat sheet: open in both directions, nothing to weld
struct Sheet
{
  using Point_3 = Point;
  double nan_at = 2; // a parameter u at which the point is not finite (none by default)
  std::pair<double, double> domain_u() const { return {0, 1}; }
  std::pair<double, double> domain_v() const { return {0, 1}; }
  bool is_periodic_u() const { return false; }
  bool is_periodic_v() const { return false; }
  Point_3 point(double u, double v) const
  {
    return Point_3(u, v, u == nan_at ? std::numeric_limits<double>::quiet_NaN() : 0.);
  }
};
} // namespace

TEST_CASE("a sphere closes at its poles and along its periodic direction, oriented outward", "[parametric_surface]")
{
  for(const double offset : {0., 1e9}) {
    Sphere s;
    s.r = 2;
    s.c = Point(offset, -offset, offset);
    Mesh m;
    const std::size_t faces = DS::tessellate_parametric_surface(s, m, 24, 12);
    // 24 x 11 interior grid points and one vertex per pole; fans of 24 triangles at the poles
    CHECK(num_vertices(m) == 24u * 11u + 2u);
    CHECK(faces == 2u * 24u * 10u + 2u * 24u);
    CHECK(faces == num_faces(m));
    CHECK(CGAL::is_closed(m));
    const DS::Mesh_topology t = DS::mesh_topology(m);
    CHECK(t.components == 1u);
    CHECK(t.genus == 0);
    if(offset == 0) {
      // the normals s_u x s_v point outward: a positive volume, close to the ball's
      const double volume = CGAL::to_double(CGAL::Polygon_mesh_processing::volume(m));
      CHECK(volume > 0);
      CHECK(volume == Approx(4. / 3 * pi * 8).epsilon(0.05));
      CHECK(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
    }
  }
}

TEST_CASE("a seam that coincides is welded, an open sheet stays open", "[parametric_surface]")
{
  Mesh tube;
  DS::tessellate_parametric_surface(Tube(), tube, 16, 4);
  CHECK(num_vertices(tube) == 16u * 5u); // the last column is the first one
  const DS::Mesh_topology t = DS::mesh_topology(tube);
  CHECK(t.boundary_loops == 2u); // the two rims of the cylinder
  CHECK(t.genus == 0);
  Mesh sheet;
  CHECK(DS::tessellate_parametric_surface(Sheet(), sheet, 5, 3) == 30u);
  CHECK(num_vertices(sheet) == 6u * 4u);
  CHECK(DS::mesh_topology(sheet).boundary_loops == 1u);
}

TEST_CASE("bad resolutions and points that are not finite get a clear error", "[parametric_surface]")
{
  Mesh m;
  CHECK_THROWS_WITH(DS::tessellate_parametric_surface(Sheet(), m, 0, 3), Catch::Contains("resolution"));
  CHECK_THROWS_WITH(DS::tessellate_parametric_surface(Sphere(), m, 2, 8), Catch::Contains("at least 3"));
  Sheet bad;
  bad.nan_at = 0.5;
  CHECK_THROWS_WITH(DS::tessellate_parametric_surface(bad, m, 4, 4), Catch::Contains("not finite"));
  CHECK(num_faces(m) == 0u);
}
