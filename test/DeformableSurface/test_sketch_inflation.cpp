// Shape from a rough sketch: the sketch plane, the field of the strokes (planar distances, signs,
// holes, regions, the thickness profile, the gradient), the inflation of a circle (silhouette and
// depth against the sphere and the ellipsoid), two strokes, a ring, small edges and far strokes, the
// parameters given to the flow, the concurrency tag, and bad input (also an error in the flow).
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/sketch_inflation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace DSP = DS::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Plane = DS::Sketch_plane_3<K>;
using Field = DS::Sketch_field_3<K>;
using Stroke = std::vector<P2>;

namespace {

// a plane that is aligned with no axis: x = (1, 2, 2) / 3, y = (2, 1, -2) / 3
Plane tilted_plane() { return Plane(P3(0.3, -0.2, 0.5), V3(1, 2, 2) / 3, V3(2, 1, -2) / 3); }

Stroke circle(double cx, double cy, double r, int n = 200)
{
  Stroke s;
  for(int k = 0; k < n; ++k) {
    const double a = 2 * CGAL_PI * k / n;
    s.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return s;
}

Stroke square(double x0, double y0, double side)
{
  return {P2(x0, y0), P2(x0 + side, y0), P2(x0 + side, y0 + side), P2(x0, y0 + side)};
}

double length(const V3& v) { return std::sqrt(v.squared_length()); }

// counts the steps of the flow and the topology changes it reports
struct Counting_visitor
{
  std::size_t steps = 0, changes = 0;
  bool operator()(const DS::Step_report&)
  {
    ++steps;
    return true;
  }
  void on_topology_change(const DS::Step_report&) { ++changes; }
};

// what an inflation gave: the status, the topology, whether the mesh is valid, closed and free of
// self-intersections, and what the visitor saw
struct Inflation
{
  Mesh mesh;
  DS::Sketch_inflation_status status;
  DS::Mesh_topology topology;
  bool sound = false;
  Counting_visitor visitor;
};

template <class NamedParameters>
Inflation inflate(const std::vector<Stroke>& strokes, const Plane& plane, const NamedParameters& np)
{
  Inflation r;
  r.status = DS::inflate_sketch(strokes, plane, r.mesh, np.visitor(std::ref(r.visitor)));
  r.topology = DS::mesh_topology(r.mesh);
  r.sound = CGAL::is_valid_polygon_mesh(r.mesh) && CGAL::is_closed(r.mesh) && !PMP::does_self_intersect(r.mesh);
  CHECK(r.visitor.steps == r.status.steps);
  CHECK(r.visitor.changes == r.status.re_extractions);
  return r;
}

// the largest radius of the projections of the vertices on the plane, around `centre`, in each of
// `sectors` angular sectors (0 for an empty sector)
std::vector<double> silhouette_radii(const Mesh& m, const Plane& plane, const P2& centre, int sectors)
{
  std::vector<double> radius(std::size_t(sectors), 0.0);
  for(auto v : m.vertices()) {
    const P2 q = plane.to_plane(m.point(v));
    const double a = std::atan2(q.y() - centre.y(), q.x() - centre.x()) + CGAL_PI;
    const std::size_t s = std::min(std::size_t(sectors) - 1, std::size_t(a / (2 * CGAL_PI) * sectors));
    radius[s] = std::max(radius[s], std::sqrt(CGAL::squared_distance(q, centre)));
  }
  return radius;
}

// stops the flow after `last` steps: by returning false, or by throwing
struct Stopping_visitor
{
  std::size_t last = 0, steps = 0;
  bool throws = false;
  bool operator()(const DS::Step_report&)
  {
    if(++steps < last)
      return true;
    if(throws)
      throw std::runtime_error("the visitor failed at step " + std::to_string(steps));
    return false;
  }
};

} // namespace

TEST_CASE("the sketch plane: coordinates, depth and orthonormal axes", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  CHECK(length(plane.view_direction() - V3(-2, 2, -1) / 3) < 1e-12); // (1, 2, 2) ^ (2, 1, -2) / 9
  const P3 p = plane.to_3(P2(0.7, -1.1), 0.4);
  const P2 q = plane.to_plane(p);
  CHECK(q.x() == Approx(0.7));
  CHECK(q.y() == Approx(-1.1));
  CHECK(plane.depth(p) == Approx(0.4));
  const Plane xy;
  CHECK(xy.to_3(P2(1, 2), 3) == P3(1, 2, 3));

  REQUIRE_THROWS_WITH(Plane(P3(0, 0, 0), V3(1, 0, 0), V3(0.1, 1, 0)), Catch::Contains("orthonormal"));
  REQUIRE_THROWS_WITH(Plane(P3(0, 0, 0), V3(2, 0, 0), V3(0, 1, 0)), Catch::Contains("orthonormal"));
  REQUIRE_THROWS_WITH(Plane(P3(0, std::numeric_limits<double>::quiet_NaN(), 0), V3(1, 0, 0), V3(0, 1, 0)),
                      Catch::Contains("finite"));
}

TEST_CASE("the field of a square stroke: planar distance, sign, deepest point, profile, gradient", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const Field field(std::vector<Stroke>{square(0, 0, 2)}, plane);
  // the square's corners only: a polygon, closed by its last side
  CHECK(field.strokes().size() == 1);
  CHECK(field.strokes()[0].size() == 4);
  CHECK(field.planar_distance(P2(0.5, 1)) == Approx(-0.5).margin(1e-12));
  CHECK(field.planar_distance(P2(1, 0.2)) == Approx(-0.2).margin(1e-12));
  CHECK(field.planar_distance(P2(1, 1)) == Approx(-1).margin(1e-12));
  CHECK(field.planar_distance(P2(3, 1)) == Approx(1).margin(1e-12));
  CHECK(field.planar_distance(P2(3, 3)) == Approx(std::sqrt(2.0)).margin(1e-12));
  CHECK(field.planar_distance(P2(-7, 1)) == Approx(7).margin(1e-12)); // beyond the grid
  CHECK(field.is_inside(P2(1.9, 0.1)));
  CHECK_FALSE(field.is_inside(P2(2.1, 0.1)));

  REQUIRE(field.regions().size() == 1);
  const Field::Region& r = field.regions()[0];
  CHECK(r.inner_distance == Approx(1).epsilon(1e-4));
  CHECK(std::abs(r.deepest_point.x() - 1) < 1e-3);
  CHECK(std::abs(r.deepest_point.y() - 1) < 1e-3);
  CHECK(r.half_thickness == Approx(1).epsilon(1e-4));

  // h = t sqrt(delta (2 D - delta)): at delta = 0.5, D = 1, sqrt(0.75)
  CHECK(field.half_thickness(P2(0.5, 1)) == Approx(std::sqrt(0.75)).epsilon(1e-3));
  CHECK(field.half_thickness(P2(3, 1)) == 0);
  // phi: -D at the deepest point, d on the plane outside, zero at |z| = h
  CHECK(field.value(plane.to_3(P2(1, 1), 0)) == Approx(-1).epsilon(1e-3));
  CHECK(field.value(plane.to_3(P2(3, 1), 0)) == Approx(1).epsilon(1e-9));
  CHECK(field.value(plane.to_3(P2(1, 1), 0.95)) < 0);
  CHECK(field.value(plane.to_3(P2(1, 1), -0.95)) < 0);
  CHECK(field.value(plane.to_3(P2(1, 1), 1.05)) > 0);
  CHECK(field.value(plane.to_3(P2(0.5, 1), 0.8)) < 0);
  CHECK(field.value(plane.to_3(P2(0.5, 1), 0.93)) > 0);

  // the gradient: along the plane's x axis on the plane beyond the right side, along the view
  // direction above the deepest point, and central differences elsewhere
  CHECK(length(field.gradient(plane.to_3(P2(3, 1), 0)) - plane.x_axis()) < 1e-9);
  CHECK(length(field.gradient(plane.to_3(r.deepest_point, 0.5)) - plane.view_direction()) < 1e-6);
  for(const P3& p : {plane.to_3(P2(1.3, 0.6), 0.4), plane.to_3(P2(2.4, -0.3), -0.2), plane.to_3(P2(0.4, 1.2), 0.7)}) {
    const double e = 1e-6;
    const V3 numeric((field.value(p + V3(e, 0, 0)) - field.value(p - V3(e, 0, 0))) / (2 * e),
                     (field.value(p + V3(0, e, 0)) - field.value(p - V3(0, e, 0))) / (2 * e),
                     (field.value(p + V3(0, 0, e)) - field.value(p - V3(0, 0, e))) / (2 * e));
    INFO("at " << p);
    CHECK(length(field.gradient(p) - numeric) < 1e-5);
  }

  // a thinner profile
  const Field thin(std::vector<Stroke>{square(0, 0, 2)}, plane, DSP::thickness(0.5));
  CHECK(thin.regions()[0].half_thickness == Approx(0.5).epsilon(1e-4));
  CHECK(thin.value(plane.to_3(P2(1, 1), 0.45)) < 0);
  CHECK(thin.value(plane.to_3(P2(1, 1), 0.55)) > 0);
}

TEST_CASE("the field: a stroke inside another is a hole; separate strokes are regions of their own depth", "[sketch_inflation]")
{
  const Plane plane;
  const Field ring(std::vector<Stroke>{square(0, 0, 4), square(1, 1, 2)}, plane);
  CHECK(ring.planar_distance(P2(2, 2)) == Approx(1).margin(1e-12)); // in the hole: outside
  CHECK(ring.planar_distance(P2(0.5, 2)) == Approx(-0.5).margin(1e-12));
  CHECK(ring.planar_distance(P2(3.2, 2)) == Approx(-0.2).margin(1e-12));
  CHECK(ring.value(P3(2, 2, 0)) > 0);
  REQUIRE(ring.regions().size() == 1);
  // deepest in a corner of the ring: min(x, y, |(x, y) - (1, 1)|) is largest at x = y = 2 - sqrt(2)
  CHECK(ring.regions()[0].inner_distance == Approx(2 - std::sqrt(2.0)).epsilon(1e-4));

  // an island in the hole is a region again
  const Field island(std::vector<Stroke>{square(0, 0, 4), square(1, 1, 2), square(1.5, 1.5, 1)}, plane);
  CHECK(island.regions().size() == 2);
  CHECK(island.planar_distance(P2(2, 2)) == Approx(-0.5).margin(1e-12));

  // two circles: two regions, each with its own inner distance (so each inflates to its sphere)
  const Field two(std::vector<Stroke>{circle(-1.5, 0, 1), circle(1.2, 0.3, 0.5)}, plane);
  REQUIRE(two.regions().size() == 2);
  std::vector<double> depths{two.regions()[0].inner_distance, two.regions()[1].inner_distance};
  std::sort(depths.begin(), depths.end());
  CHECK(depths[0] == Approx(0.5).epsilon(0.002));
  CHECK(depths[1] == Approx(1).epsilon(0.002));
  // the small sphere's top: h = sqrt(0.5^2 - 0.3^2) = 0.4 at 0.3 from its centre
  CHECK(two.half_thickness(P2(1.5, 0.3)) == Approx(0.4).epsilon(0.01));
  CHECK(DS::sketch_seed_spheres(two).size() == 2);
}

TEST_CASE("a circle inflates to a sphere: one closed genus-0 surface with the circle's silhouette", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const P2 c(0.4, -0.3);
  const double radius = 1;
  Inflation f = inflate({circle(c.x(), c.y(), radius)}, plane, DSP::thickness(1.0));
  CHECK(f.status.strokes == 1);
  CHECK(f.status.regions == 1);
  CHECK(f.status.seeds == 1);
  CHECK(f.status.converged);
  CHECK(f.sound);
  CHECK(f.topology.components == 1);
  CHECK(f.topology.genus == 0);
  CHECK(f.topology.boundary_loops == 0);
  CHECK(f.status.components == 1);
  CHECK(f.status.target_edge_length == Approx(2 * radius / 40).epsilon(0.01));

  // the silhouette: in each of 72 sectors, the largest radius of the projected vertices
  const std::vector<double> radii = silhouette_radii(f.mesh, plane, c, 72);
  double worst = 0;
  for(double r : radii)
    worst = std::max(worst, std::abs(r - radius) / radius);
  INFO("largest relative silhouette error " << worst);
  CHECK(worst < 0.02);

  // the depth: a sphere (every vertex at the radius from the centre)
  const P3 centre = plane.to_3(c, 0);
  double worst_sphere = 0, deepest = 0;
  for(auto v : f.mesh.vertices()) {
    worst_sphere = std::max(worst_sphere, std::abs(std::sqrt(CGAL::squared_distance(f.mesh.point(v), centre)) - radius) / radius);
    deepest = std::max(deepest, std::abs(plane.depth(f.mesh.point(v))));
  }
  INFO("largest relative distance to the sphere " << worst_sphere << ", largest depth " << deepest);
  CHECK(worst_sphere < 0.01);
  CHECK(deepest == Approx(radius).epsilon(0.01));
}

TEST_CASE("the same on Simple_cartesian<double>: a coarse circle inflates to its sphere", "[sketch_inflation]")
{
  using SC = CGAL::Simple_cartesian<double>;
  using SC_mesh = CGAL::Surface_mesh<SC::Point_3>;
  const DS::Sketch_plane_3<SC> plane(SC::Point_3(1, 2, 3), SC::Vector_3(0, 0.6, 0.8), SC::Vector_3(1, 0, 0));
  std::vector<std::vector<SC::Point_2> > strokes(1);
  for(int k = 0; k < 100; ++k)
    strokes[0].emplace_back(2 * std::cos(2 * CGAL_PI * k / 100), 2 * std::sin(2 * CGAL_PI * k / 100));
  // the surface is added to the mesh: a sphere already there stays as it was
  SC_mesh m;
  DS::add_seed_sphere(m, SC::Point_3(50, 50, 50), 1, 0.5);
  const std::vector<SC::Point_3> before = ds_test::positions(m);
  const DS::Sketch_inflation_status s = DS::inflate_sketch(strokes, plane, m, DSP::target_edge_length(0.2));
  CHECK(s.converged);
  CHECK(s.components == 1);
  CHECK(s.target_edge_length == 0.2);
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(t.components == 2);
  CHECK(t.genus == 0);
  CHECK(t.boundary_loops == 0);
  const std::vector<SC::Point_3> after = ds_test::positions(m);
  REQUIRE(after.size() > before.size());
  CHECK(std::equal(before.begin(), before.end(), after.begin()));
  double worst = 0;
  for(std::size_t i = before.size(); i < after.size(); ++i)
    worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(after[i], plane.origin())) - 2) / 2);
  INFO("largest relative distance to the sphere " << worst);
  CHECK(worst < 0.015);
}

TEST_CASE("a circle at thickness 0.5 inflates to the ellipsoid of half depth", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const double radius = 1, t = 0.5;
  Inflation f = inflate({circle(0, 0, radius)}, plane, DSP::thickness(t));
  CHECK(f.status.converged);
  CHECK(f.sound);
  CHECK(f.topology.components == 1);
  CHECK(f.topology.genus == 0);
  // h = t sqrt(R^2 - r^2): the ellipsoid (r / R)^2 + (z / (t R))^2 = 1
  double worst = 0, deepest = 0;
  for(auto v : f.mesh.vertices()) {
    const P3& p = f.mesh.point(v);
    const P2 q = plane.to_plane(p);
    const double z = plane.depth(p);
    const double e = std::sqrt((q.x() * q.x() + q.y() * q.y()) / (radius * radius) + z * z / (t * t * radius * radius));
    worst = std::max(worst, std::abs(e - 1));
    deepest = std::max(deepest, std::abs(z));
  }
  INFO("largest deviation from the ellipsoid " << worst << ", largest depth " << deepest);
  CHECK(worst < 0.01);
  CHECK(deepest == Approx(t * radius).epsilon(0.01));
  const std::vector<double> radii = silhouette_radii(f.mesh, plane, P2(0, 0), 72);
  for(double r : radii)
    CHECK(std::abs(r - radius) < 0.02 * radius);
}

TEST_CASE("two separate strokes inflate to two components, each to its own depth", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  Inflation f = inflate({circle(-1.2, 0, 0.8), circle(1.1, 0.2, 0.55)}, plane, DSP::thickness(1.0));
  CHECK(f.status.regions == 2);
  CHECK(f.status.seeds == 2);
  CHECK(f.status.converged);
  CHECK(f.sound);
  CHECK(f.topology.components == 2);
  CHECK(f.topology.genus == 0);
  // each component: the sphere of its circle
  double worst_left = 0, worst_right = 0;
  const P3 left = plane.to_3(P2(-1.2, 0)), right = plane.to_3(P2(1.1, 0.2));
  for(auto v : f.mesh.vertices()) {
    const P3& p = f.mesh.point(v);
    const bool on_left = plane.to_plane(p).x() < 0;
    const double e = on_left ? std::abs(std::sqrt(CGAL::squared_distance(p, left)) - 0.8) / 0.8
                             : std::abs(std::sqrt(CGAL::squared_distance(p, right)) - 0.55) / 0.55;
    (on_left ? worst_left : worst_right) = std::max(on_left ? worst_left : worst_right, e);
  }
  INFO("relative distances to the spheres: " << worst_left << ", " << worst_right);
  CHECK(worst_left < 0.02);
  CHECK(worst_right < 0.02);
}

TEST_CASE("a ring (a stroke inside another) inflates to a torus of genus 1", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const double r_out = 1, r_in = 0.5;
  Inflation f = inflate({circle(0, 0, r_out), circle(0, 0, r_in)}, plane, DSP::thickness(1.0));
  CHECK(f.status.regions == 1);
  CHECK(f.status.seeds == 1);
  CHECK(f.status.converged);
  CHECK(f.status.merges >= 1);
  CHECK(f.sound);
  CHECK(f.topology.components == 1);
  CHECK(f.topology.genus == 1);
  CHECK(f.status.genus == 1);
  // the torus of tube radius (r_out - r_in) / 2 around the circle of radius (r_out + r_in) / 2
  const double a = (r_out + r_in) / 2, b = (r_out - r_in) / 2;
  double worst = 0;
  for(auto v : f.mesh.vertices()) {
    const P3& p = f.mesh.point(v);
    const P2 q = plane.to_plane(p);
    const double rho = std::sqrt(q.x() * q.x() + q.y() * q.y()), z = plane.depth(p);
    worst = std::max(worst, std::abs(std::hypot(rho - a, z) - b) / b);
  }
  INFO("largest relative distance to the torus' tube " << worst);
  CHECK(worst < 0.02);
}

TEST_CASE("bad sketches and parameters are named, and the mesh is unchanged", "[sketch_inflation]")
{
  const Plane plane;
  Mesh m;
  DS::add_seed_sphere(m, P3(5, 5, 5), 1, 0.5);
  const std::vector<P3> before = ds_test::positions(m);
  const auto unchanged = [&]() { return ds_test::positions(m) == before && m.number_of_faces() > 0; };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Stroke arc; // a densely sampled half circle: its ends are far apart
  for(int k = 0; k <= 50; ++k)
    arc.emplace_back(std::cos(CGAL_PI * k / 50), std::sin(CGAL_PI * k / 50));
  Stroke with_nan = circle(0, 0, 1, 20);
  with_nan[7] = P2(nan, 0);

  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>(), plane, m), Catch::Contains("the sketch is empty"));
  CHECK(unchanged());
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1), {P2(0, 0), P2(1, 0)}}, plane, m),
                      Catch::Contains("stroke 1 has fewer than 3 points"));
  CHECK(unchanged());
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{{P2(0, 0), P2(1, 0), P2(1, 0), P2(0, 0)}}, plane, m),
                      Catch::Contains("stroke 0 has fewer than 3 distinct points"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{arc}, plane, m), Catch::Contains("stroke 0 is not closed"));
  CHECK(unchanged());
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(3, 0, 1), with_nan}, plane, m),
                      Catch::Contains("stroke 1 has a non-finite coordinate (point 7)"));
  CHECK(unchanged());
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{{P2(0, 0), P2(1, 0), P2(2, 0)}}, plane, m),
                      Catch::Contains("stroke 0 is degenerate"));
  CHECK(unchanged());
  // two equal strokes cancel (even-odd rule)
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{square(0, 0, 1), square(0, 0, 1)}, plane, m),
                      Catch::Contains("enclose no region"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1)}, plane, m, DSP::thickness(0.0)),
                      Catch::Contains("thickness"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1)}, plane, m, DSP::velocity(-1.0)),
                      Catch::Contains("velocity"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1)}, plane, m, DSP::curvature_weight(-1.0)),
                      Catch::Contains("curvature_weight"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1)}, plane, m, DSP::target_edge_length(-1.0)),
                      Catch::Contains("target_edge_length"));
  // a region far thinner than the edge length asked for gets no seed
  REQUIRE_THROWS_WITH(DS::inflate_sketch(std::vector<Stroke>{circle(0, 0, 1)}, plane, m, DSP::target_edge_length(0.6)),
                      Catch::Contains("too thin"));
  REQUIRE_THROWS_WITH(Field(std::vector<Stroke>{circle(0, 0, 1)}, plane, DSP::grid_spacing(1e-5)),
                      Catch::Contains("grid_spacing"));
  CHECK(unchanged());
  // the other parameters, each named
  const std::vector<Stroke> disc{circle(0, 0, 1)};
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::transition_width(0.0)),
                      Catch::Contains("inflate_sketch: parameter 'transition_width' must be a positive"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::grid_spacing(-0.01)),
                      Catch::Contains("inflate_sketch: parameter 'grid_spacing' must be a non-negative"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::grid_spacing(1e-5)),
                      Catch::Contains("inflate_sketch: parameter 'grid_spacing' is too small"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::convergence_tolerance(-1e-3)),
                      Catch::Contains("inflate_sketch: parameter 'convergence_tolerance'"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, CGAL::parameters::number_of_iterations(0)),
                      Catch::Contains("inflate_sketch: parameter 'number_of_iterations' must be positive"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::cfl_number(1.5)),
                      Catch::Contains("inflate_sketch: parameter 'cfl_number' must be at most 1"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::cfl_number(0.0)),
                      Catch::Contains("inflate_sketch: parameter 'cfl_number'"));
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::collision_distance(-1.0)),
                      Catch::Contains("inflate_sketch: parameter 'collision_distance'"));
  CHECK(unchanged());
  // 0 is the default grid spacing of the field; a negative one is an error
  CHECK(Field(disc, plane, DSP::grid_spacing(0.0)).grid_spacing() == Approx(2.0 / 256));
  REQUIRE_THROWS_WITH(Field(disc, plane, DSP::grid_spacing(-1.0)),
                      Catch::Contains("Sketch_field_3: parameter 'grid_spacing' must be a non-negative"));
}

TEST_CASE("an error in the flow leaves the mesh unchanged; a visitor can stop the flow", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const std::vector<Stroke> disc{circle(0, 0, 1, 100)};
  Mesh m;
  DS::add_seed_sphere(m, P3(5, 5, 5), 1, 0.5);
  const std::vector<P3> before = ds_test::positions(m);
  const std::size_t faces = m.number_of_faces();
  // a visitor that throws at the 4th step, when the surface has grown from its seed
  Stopping_visitor failing{4, 0, true};
  REQUIRE_THROWS_WITH(DS::inflate_sketch(disc, plane, m, DSP::target_edge_length(0.2).visitor(std::ref(failing))),
                      Catch::Equals("the visitor failed at step 4"));
  CHECK(failing.steps == 4);
  CHECK(ds_test::positions(m) == before);
  CHECK(m.number_of_faces() == faces);

  // one that stops it at the 4th step: the surface grown so far is added
  Stopping_visitor stopping{4, 0, false};
  const DS::Sketch_inflation_status s = DS::inflate_sketch(disc, plane, m, DSP::target_edge_length(0.2).visitor(std::ref(stopping)));
  CHECK(s.cancelled);
  CHECK_FALSE(s.converged);
  CHECK(s.steps == 4);
  CHECK(s.time > 0);
  CHECK(s.components == 1);
  CHECK(m.number_of_faces() > faces);
  CHECK(CGAL::is_closed(m));
  const std::vector<P3> after = ds_test::positions(m);
  CHECK(std::equal(before.begin(), before.end(), after.begin()));
  // the grown surface is inside the sphere of the circle, and no longer the seed of radius 0.5
  double farthest = 0;
  for(std::size_t i = before.size(); i < after.size(); ++i)
    farthest = std::max(farthest, std::sqrt(CGAL::squared_distance(after[i], plane.origin())));
  CHECK(farthest > 0.5);
  CHECK(farthest < 1);
}

TEST_CASE("a small target edge length: the default grid is refined no further than it fits", "[sketch_inflation]")
{
  // a circle of radius 0.5 and a tiny square 100 away: the sketch's size L is 100.6, and an edge of
  // 0.1 (L / 1006) would ask for a grid of spacing L / 3018, too fine for 2048 nodes along a side;
  // the square is too thin for a seed at that edge
  const Plane plane = tilted_plane();
  const std::vector<Stroke> strokes{circle(0, 0, 0.5, 100), square(100, -0.05, 0.1)};
  Mesh m;
  const DS::Sketch_inflation_status s = DS::inflate_sketch(strokes, plane, m, DSP::target_edge_length(0.1));
  const double size = 100.1 + 0.5;
  CHECK(s.target_edge_length == 0.1);
  CHECK(s.grid_spacing == Approx(size / 1600).epsilon(1e-9));
  CHECK(s.regions == 2);
  CHECK(s.seeds == 1);
  CHECK(s.converged);
  CHECK(s.components == 1);
  CHECK(s.genus == 0);
  CHECK(CGAL::is_closed(m));
  // the circle's sphere
  double worst = 0;
  for(auto v : m.vertices())
    worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(m.point(v), plane.origin())) - 0.5) / 0.5);
  INFO("largest relative distance to the sphere " << worst);
  CHECK(worst < 0.03);
  // the default grid of the field alone is L / 256
  CHECK(Field(strokes, plane).grid_spacing() == Approx(size / 256).epsilon(1e-9));
}

TEST_CASE("a small stroke far from the origin is not degenerate", "[sketch_inflation]")
{
  // a circle of radius 1e-3 at 1e6 from the origin: the shoelace formula on absolute coordinates
  // gives it no area
  const Plane plane;
  const double r = 1e-3;
  const Field field(std::vector<Stroke>{circle(6e5, 8e5, r)}, plane);
  REQUIRE(field.regions().size() == 1);
  const double apothem = r * std::cos(CGAL_PI / 200); // of the 200-gon
  CHECK(field.regions()[0].inner_distance == Approx(apothem).epsilon(1e-5));
  CHECK(field.planar_distance(P2(6e5, 8e5)) == Approx(-apothem).epsilon(1e-6));
  CHECK(field.planar_distance(P2(6e5 + 2 * r, 8e5)) == Approx(r).epsilon(1e-6));
  // a unit circle there inflates to its sphere
  Mesh m;
  const DS::Sketch_inflation_status s =
    DS::inflate_sketch(std::vector<Stroke>{circle(6e5, 8e5, 1, 100)}, plane, m, DSP::target_edge_length(0.2));
  CHECK(s.converged);
  CHECK(s.components == 1);
  double worst = 0;
  for(auto v : m.vertices())
    worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(m.point(v), P3(6e5, 8e5, 0))) - 1));
  INFO("largest distance to the unit sphere " << worst);
  CHECK(worst < 0.015);
}

TEST_CASE("the flow's parameters reach the flow, and the result does not depend on the concurrency tag", "[sketch_inflation]")
{
  const Plane plane = tilted_plane();
  const std::vector<Stroke> disc{circle(0, 0, 1, 100)};
  // one step: the time step is proportional to the cfl number (the seed deep inside the solid,
  // where F is v + c H); the semi-implicit step takes max |F| without c H < 0, so a shorter step
  const auto one_step = [&](auto np) {
    Mesh m;
    const DS::Sketch_inflation_status s = DS::inflate_sketch(disc, plane, m, np.number_of_iterations(1));
    CHECK(s.steps == 1);
    CHECK_FALSE(s.converged);
    return s.time;
  };
  const double t1 = one_step(DSP::target_edge_length(0.2, DSP::cfl_number(0.1)));
  const double t2 = one_step(DSP::target_edge_length(0.2, DSP::cfl_number(0.2)));
  const double explicit_default = one_step(DSP::target_edge_length(0.2));
  const double semi = one_step(DSP::target_edge_length(0.2, DSP::semi_implicit(true)));
  CHECK(t2 == Approx(2 * t1).epsilon(1e-9));
  CHECK(explicit_default == Approx(2.5 * t1).epsilon(1e-9));
  CHECK(semi < 0.97 * explicit_default);

  // a semi-implicit inflation still gives the sphere
  Mesh semi_mesh;
  const DS::Sketch_inflation_status ss = DS::inflate_sketch(disc, plane, semi_mesh, DSP::target_edge_length(0.2, DSP::semi_implicit(true)));
  CHECK(ss.converged);
  double worst = 0;
  for(auto v : semi_mesh.vertices())
    worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(semi_mesh.point(v), plane.origin())) - 1));
  INFO("semi-implicit: largest distance to the unit sphere " << worst);
  CHECK(worst < 0.015);

  // without topology changes, the front around a ring's hole stops where it meets itself (at the
  // 140th step with them): genus 0 after 200 steps (the fronts then press on each other, and the
  // flow would not become stationary)
  const std::vector<Stroke> ring{circle(0, 0, 1, 100), circle(0, 0, 0.5, 60)};
  Mesh kept;
  const DS::Sketch_inflation_status k =
    DS::inflate_sketch(ring, plane, kept, DSP::target_edge_length(0.1, DSP::topology_changes(false)).number_of_iterations(200));
  CHECK(k.steps == 200);
  CHECK(k.merges == 0);
  CHECK(k.re_extractions == 0);
  CHECK(k.genus == 0);
  CHECK(k.components == 1);

  // the ring with topology changes, sequential and parallel: the same surface
  const auto run = [&](auto tag) {
    Mesh m;
    const DS::Sketch_inflation_status s = DS::inflate_sketch<decltype(tag)>(ring, plane, m, DSP::target_edge_length(0.1));
    CHECK(s.genus == 1);
    CHECK(s.merges >= 1);
    return std::make_pair(s.steps, ds_test::positions(m));
  };
  const auto a = run(CGAL::Sequential_tag());
  const auto b = run(CGAL::Parallel_tag());
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
}
