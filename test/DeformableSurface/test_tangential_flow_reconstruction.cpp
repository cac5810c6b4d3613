#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = Epick::Point_3;
using Mesh = CGAL::Surface_mesh<P>;

namespace {

// points uniform by area on a torus of radii R, r around the z axis through c
std::vector<P> torus_points(std::size_t n, double R, double r, const P& c = P(0, 0, 0), unsigned seed = 3)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> angle(0, 2 * CGAL_PI), w(0, 1);
  std::vector<P> pts;
  while(pts.size() < n) {
    const double u = angle(g), v = angle(g);
    if(w(g) > (R + r * std::cos(v)) / (R + r))
      continue; // rejection: the area element grows with the distance to the axis
    pts.emplace_back(c.x() + (R + r * std::cos(v)) * std::cos(u), c.y() + (R + r * std::cos(v)) * std::sin(u),
                     c.z() + r * std::sin(v));
  }
  return pts;
}

// points uniform on the surface of the cube [-1, 1]^3
std::vector<P> cube_points(std::size_t per_face)
{
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<P> pts;
  for(int f = 0; f < 6; ++f)
    for(std::size_t i = 0; i < per_face; ++i) {
      const double a = u(g), b = u(g), c = (f % 2) ? 1 : -1;
      pts.push_back(f / 2 == 0 ? P(c, a, b) : f / 2 == 1 ? P(a, c, b) : P(a, b, c));
    }
  return pts;
}

double radial_error(const Mesh& m, const P& c, double r, double* mean = nullptr)
{
  double worst = 0, sum = 0;
  for(auto v : m.vertices()) {
    const double e = std::abs(std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(v), c))) - r);
    worst = (std::max)(worst, e);
    sum += e;
  }
  if(mean)
    *mean = sum / double(m.number_of_vertices());
  return worst;
}

// reconstructs pts with the defaults into m, checks that every point is covered and the mesh is
// valid, and returns its topology
DS::Mesh_topology reconstruct_covering(const std::vector<P>& pts, Mesh& m)
{
  const auto status = DS::reconstruct_by_tangential_flow(pts, m);
  CHECK(status.unvisited_points == 0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  return DS::mesh_topology(m);
}

// a visitor that checks the mesh after every step
struct Validity_visitor
{
  const Mesh* mesh;
  std::size_t steps = 0;
  bool all_valid = true;
  bool operator()(const DS::Step_report&)
  {
    ++steps;
    all_valid = all_valid && CGAL::is_valid_polygon_mesh(*mesh) && CGAL::is_triangle_mesh(*mesh);
    return true;
  }
};

} // namespace

TEST_CASE("a sampled sphere gives one closed component within 0.5% of the radius", "[tangential_flow]")
{
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(12000, 2.0, P(1, -1, 0.5));
  Mesh m;
  Validity_visitor check{&m};
  const DS::Tangential_flow_status status =
    DS::reconstruct_by_tangential_flow(pts, m, CGAL::parameters::visitor(std::ref(check)));
  CHECK(status.converged);
  CHECK(status.unvisited_points == 0);
  CHECK(check.steps == status.iterations);
  CHECK(check.all_valid); // every intermediate mesh
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
  CHECK(status.components == 1);
  CHECK(status.boundary_loops == 0);
  CHECK(status.vertices == m.number_of_vertices());
  CHECK(status.faces == m.number_of_faces());
  double mean = 0;
  CHECK(radial_error(m, P(1, -1, 0.5), 2.0, &mean) < 0.005 * 2.0);
  CHECK(mean < 0.002 * 2.0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
}

TEST_CASE("a torus gives Euler characteristic 0, a thin one too", "[tangential_flow]")
{
  for(double r : {0.35, 0.12}) {
    const std::vector<P> pts = torus_points(r > 0.2 ? 8000 : 6000, 1.0, r);
    Mesh m;
    const auto status = DS::reconstruct_by_tangential_flow(pts, m);
    const DS::Mesh_topology t = DS::mesh_topology(m);
    INFO("r = " << r);
    CHECK(status.converged);
    CHECK(t.components == 1);
    CHECK(t.boundary_loops == 0);
    CHECK(t.euler_characteristic == 0);
    CHECK(t.genus == 1);
    CHECK(CGAL::is_valid_polygon_mesh(m));
  }
}

TEST_CASE("two separate spheres give two closed components", "[tangential_flow]")
{
  std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(3000, 1.0);
  const std::vector<P> b = ds_test::fibonacci_sphere<Epick>(3000, 0.7, P(3, 0, 0));
  pts.insert(pts.end(), b.begin(), b.end());
  Mesh m;
  const auto status = DS::reconstruct_by_tangential_flow(pts, m);
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(status.seeds >= 2);
  CHECK(t.components == 2);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 4);
  CHECK(status.unvisited_points == 0);
}

TEST_CASE("several seeds at once on one sphere stitch into one closed surface", "[tangential_flow]")
{
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(6000, 1.0);
  Mesh m;
  const auto status = DS::reconstruct_by_tangential_flow(pts, m, DS::parameters::number_of_seeds(3));
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(status.seeds >= 3);
  CHECK(status.stitches + status.post_stitches > 0);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
}

TEST_CASE("a cube's points give a closed mesh near the cube", "[tangential_flow]")
{
  const std::vector<P> pts = cube_points(1500);
  Mesh m;
  const auto status = DS::reconstruct_by_tangential_flow(pts, m);
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(status.converged);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
  // every vertex near a face of the cube: max |coordinate| close to 1
  double worst = 0;
  for(auto v : m.vertices()) {
    const P& p = m.point(v);
    const double linf = (std::max)({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
    worst = (std::max)(worst, std::abs(linf - 1));
  }
  CHECK(worst < 0.1);
}

TEST_CASE("the class steps, reports its fronts and takes a seed from the user", "[tangential_flow]")
{
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(4000, 1.0);
  Mesh m;
  DS::Tangential_flow_reconstruction_3<Mesh, CGAL::Sequential_tag> flow(pts, m, CGAL::parameters::random_seed(7u));
  CHECK(flow.target_edge_length() == Approx(2 * flow.average_spacing()));
  CHECK(flow.time_step() > 0);
  flow.add_seed_triangle(P(0, 0, 1), P(0.05, 0, 1), P(0, 0.05, 1));
  CHECK(m.number_of_faces() == 1);
  for(auto v : m.vertices())
    CHECK(flow.is_active(v));
  REQUIRE(flow.step());
  CHECK(flow.status().iterations == 1);
  CHECK(flow.status().seeds == 1); // the user's seed grew: no automatic one
  for(int i = 0; i < 10; ++i)
    flow.step();
  std::size_t active = 0;
  for(auto v : m.vertices())
    active += flow.is_active(v) ? 1 : 0;
  CHECK(active == flow.status().active_vertices);
  CHECK(active > 3); // the front grew
  const auto status = flow.run();
  CHECK(status.converged);
  CHECK(status.seeds == 1);
  CHECK(DS::mesh_topology(m).euler_characteristic == 2);
  CHECK_FALSE(flow.step()); // nothing left to do
}

TEST_CASE("a visitor can stop the run and leaves a valid mesh", "[tangential_flow]")
{
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(4000, 1.0);
  Mesh m;
  std::size_t calls = 0;
  auto stop_at_5 = [&](const DS::Step_report& r) {
    ++calls;
    CHECK(std::string(r.phase) == "growing");
    return r.iteration < 5;
  };
  const auto status = DS::reconstruct_by_tangential_flow(pts, m, CGAL::parameters::visitor(stop_at_5));
  CHECK(status.cancelled);
  CHECK_FALSE(status.converged);
  CHECK(status.iterations == 5);
  CHECK(calls == 5);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(status.unvisited_points > 0);
}

TEST_CASE("the result does not depend on the concurrency tag and is deterministic", "[tangential_flow]")
{
  const std::vector<P> pts = torus_points(5000, 1.0, 0.4);
  Mesh a, b, c;
  DS::reconstruct_by_tangential_flow<CGAL::Sequential_tag>(pts, a);
  DS::reconstruct_by_tangential_flow<CGAL::Parallel_if_available_tag>(pts, b);
  DS::reconstruct_by_tangential_flow<CGAL::Sequential_tag>(pts, c);
  REQUIRE(a.number_of_vertices() == b.number_of_vertices());
  REQUIRE(a.number_of_faces() == b.number_of_faces());
  REQUIRE(a.number_of_vertices() == c.number_of_vertices());
  bool same = true;
  auto vb = b.vertices().begin(), vc = c.vertices().begin();
  for(auto va = a.vertices().begin(); va != a.vertices().end(); ++va, ++vb, ++vc)
    same = same && a.point(*va) == b.point(*vb) && a.point(*va) == c.point(*vc);
  CHECK(same);
}

TEST_CASE("Simple_cartesian kernel", "[tangential_flow]")
{
  using SC = CGAL::Simple_cartesian<double>;
  const std::vector<SC::Point_3> pts = ds_test::fibonacci_sphere<SC>(3000, 1.0);
  CGAL::Surface_mesh<SC::Point_3> m;
  const auto status = DS::reconstruct_by_tangential_flow(pts, m);
  CHECK(status.components == 1);
  CHECK(DS::mesh_topology(m).euler_characteristic == 2);
}

TEST_CASE("a refinement level brings the mesh closer to the data and keeps it closed", "[tangential_flow]")
{
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(6000, 1.0);
  Mesh coarse, fine;
  DS::reconstruct_by_tangential_flow(pts, coarse, DS::parameters::target_edge_length(0.2));
  const auto status = DS::reconstruct_by_tangential_flow(
    pts, fine,
    DS::parameters::target_edge_length(
      0.2, DS::parameters::number_of_refinement_levels(1u, DS::parameters::refinement_mode(
                                                                DS::Refinement_mode::GLOBAL, DS::parameters::variance_threshold(0.0)))));
  // (a zero threshold: every face is above it, so the level is done whatever the fitting error)
  CHECK(status.refinement_levels == 1);
  CHECK(fine.number_of_faces() > coarse.number_of_faces());
  const DS::Mesh_topology t = DS::mesh_topology(fine);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
  // the face centroids get closer to the sphere
  auto centroid_error = [](const Mesh& m) {
    double sum = 0;
    for(auto f : m.faces()) {
      const auto h = m.halfedge(f);
      const P c = CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
      sum += 1 - std::sqrt(CGAL::to_double((c - CGAL::ORIGIN).squared_length()));
    }
    return sum / double(m.number_of_faces());
  };
  CHECK(centroid_error(fine) < 0.5 * centroid_error(coarse));
}

TEST_CASE("a hemisphere gives one open component whose border lies on the rim", "[tangential_flow]")
{
  std::vector<P> pts;
  for(const P& p : ds_test::fibonacci_sphere<Epick>(16000, 1.0))
    if(p.z() >= 0)
      pts.push_back(p);
  Mesh m;
  const DS::Mesh_topology t = reconstruct_covering(pts, m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 1);
  CHECK(t.euler_characteristic == 1);
  // the border was moved back from where the fronts stalled (up to a few edges past the rim)
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for(auto h : m.halfedges())
    if(m.is_border(h)) {
      const P& p = m.point(m.target(h));
      const double d = std::hypot(std::hypot(p.x(), p.y()) - 1, p.z());
      sum += d;
      worst = (std::max)(worst, d);
      ++n;
    }
  REQUIRE(n > 20);
  CHECK(sum / double(n) < 0.005);
  CHECK(worst < 0.01); // every border vertex within 1% of the radius from the true rim
}

TEST_CASE("the fronts stop at the border of a hole in the data", "[tangential_flow]")
{
  // a wavy square sheet with a round hole of radius 0.3 (about 6 edge lengths): the fronts used
  // to flow across the hole, folding over each other inside it
  const std::vector<P> pts = ds_example::sheet_with_hole_cloud<P>();
  Mesh m;
  const DS::Mesh_topology t = reconstruct_covering(pts, m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 2); // the sheet's border and the hole
  CHECK(t.euler_characteristic == 0);
  // nothing covers the hole (the border may stop up to an edge inside it)
  std::size_t inside = 0, outside = 0;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const P c = CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
    const double r = std::hypot(c.x(), c.y());
    inside += r < 0.2 ? 1 : 0;
    outside += std::max(std::abs(c.x()), std::abs(c.y())) > 1.06 ? 1 : 0;
  }
  CHECK(inside == 0);
  CHECK(outside == 0); // nor does the mesh spill over the sheet's border
  // wherever the seed starts (two fronts that met at the rim of the hole used to leave a third loop)
  for(unsigned seed = 1; seed <= 3; ++seed) {
    Mesh other;
    DS::reconstruct_by_tangential_flow(pts, other, CGAL::parameters::random_seed(seed));
    const DS::Mesh_topology o = DS::mesh_topology(other);
    CHECK(o.components == 1);
    CHECK(o.boundary_loops == 2);
    CHECK(o.euler_characteristic == 0);
  }
}

TEST_CASE("a sphere with a ring on its equator gives one surface whose junction is the equator", "[tangential_flow]")
{
  const std::vector<P> pts = ds_example::saturn_cloud<P>();
  Mesh m;
  DS::Tangential_flow_reconstruction_3<Mesh, CGAL::Sequential_tag> flow(pts, m);
  Validity_visitor visitor{&m};
  const DS::Tangential_flow_status status = flow.run(std::ref(visitor));
  CHECK(visitor.all_valid);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(status.unvisited_points == 0);
  CHECK(status.converged);
  // as sheets: the closed sphere and the ring, apart
  const DS::Mesh_topology sheets = DS::mesh_topology(m);
  CHECK(sheets.components == 2);
  // welded: one surface, the ring's outer rim its only border
  CHECK(status.components == 1);
  CHECK(status.boundary_loops == 1);
  REQUIRE(status.junction_curves == 1);
  const auto& junction = flow.junctions().front();
  CHECK(junction.closed);
  REQUIRE(junction.sheet.size() == junction.model.size());
  for(std::size_t i = 0; i < junction.sheet.size(); ++i)
    CHECK(m.point(junction.sheet[i]) == m.point(junction.model[i])); // coincident
  std::vector<P> points;
  std::vector<std::vector<std::size_t> > faces;
  DS::weld_junctions(m, flow.junctions(), points, faces);
  const DS::Soup_topology welded = DS::polygon_soup_topology(faces);
  CHECK(welded.components == 1);
  CHECK(welded.nonmanifold_edges == status.nonmanifold_edges);
  // the status's counts (welded_topology(), on the mesh) are the written soup's
  CHECK(welded.boundary_loops == status.boundary_loops);
  const DS::Soup_topology counted = DS::welded_topology(m, flow.junctions());
  ds_test::check_same_counts(counted, welded);
  CHECK(counted.boundary_edges == welded.boundary_edges);
  // the junction goes round the equator (circumference 2 pi, edges of about L) ...
  CHECK(double(welded.nonmanifold_edges) > 0.7 * 2 * CGAL_PI / flow.target_edge_length());
  CHECK(double(welded.nonmanifold_edges) < 2.0 * 2 * CGAL_PI / flow.target_edge_length());
  // ... and the non-manifold edges are there and nowhere else
  std::map<std::pair<std::size_t, std::size_t>, int> count;
  for(const auto& f : faces)
    for(std::size_t i = 0; i < f.size(); ++i)
      ++count[std::make_pair((std::min)(f[i], f[(i + 1) % f.size()]), (std::max)(f[i], f[(i + 1) % f.size()]))];
  double worst_z = 0, worst_r = 0;
  for(const auto& e : count)
    if(e.second > 2)
      for(std::size_t v : {e.first.first, e.first.second}) {
        worst_z = (std::max)(worst_z, std::abs(points[v].z()));
        worst_r = (std::max)(worst_r, std::abs(std::sqrt(CGAL::to_double((points[v] - CGAL::ORIGIN).squared_length())) - 1));
      }
  CHECK(worst_z < 0.5 * flow.target_edge_length());
  CHECK(worst_r < 0.03);

  // a level of detail keeps the junction: its vertices stay, its split edges stay paired
  const std::size_t before = status.nonmanifold_edges;
  flow.refine(1);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(flow.status().components == 1);
  CHECK(flow.status().boundary_loops == 1);
  CHECK(flow.status().nonmanifold_edges >= before);
  const auto& refined = flow.junctions().front();
  CHECK(refined.closed);
  REQUIRE(refined.sheet.size() == refined.model.size());
  for(std::size_t i = 0; i < refined.sheet.size(); ++i)
    CHECK(m.point(refined.sheet[i]) == m.point(refined.model[i]));
}

TEST_CASE("junctions that would weld two corners of a face are dropped, and the soup stays valid", "[tangential_flow]")
{
  // with this seed the ring's fronts fold along the equator: two chains of the ring were attached
  // along the same vertices of the sphere, and welding both made faces with two equal corners
  // (the status then threw)
  const std::vector<P> pts = ds_example::saturn_cloud<P>();
  Mesh m;
  DS::Tangential_flow_reconstruction_3<Mesh, CGAL::Sequential_tag> flow(pts, m, CGAL::parameters::random_seed(4u));
  DS::Tangential_flow_status status;
  REQUIRE_NOTHROW(status = flow.run());
  CHECK(status.converged);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  std::vector<P> points;
  std::vector<std::vector<std::size_t> > faces;
  DS::weld_junctions(m, flow.junctions(), points, faces);
  DS::Soup_topology welded;
  REQUIRE_NOTHROW(welded = DS::polygon_soup_topology(faces)); // every polygon has three distinct corners
  CHECK(welded.components == status.components);
  CHECK(welded.boundary_loops == status.boundary_loops);
  CHECK(welded.nonmanifold_edges == status.nonmanifold_edges);
  CHECK(status.junction_curves == flow.junctions().size());
}

TEST_CASE("a plane strip touching a sphere tangentially is not a junction", "[tangential_flow]")
{
  const std::vector<P> pts = ds_example::sphere_and_tangent_strip_cloud<P>();
  Mesh m;
  const DS::Tangential_flow_status status = DS::reconstruct_by_tangential_flow(pts, m);
  CHECK(status.converged); // (fronts held between the two surfaces used to move for ever)
  CHECK(status.unvisited_points == 0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(status.junction_curves == 0);
  CHECK(status.nonmanifold_edges == 0);
  CHECK(status.components == 2);
}

TEST_CASE("the collision grid finds exactly the points within the radius", "[tangential_flow]")
{
  // cells hashed into shared buckets, negative coordinates, an empty grid, a rebuild
  std::mt19937 g(17);
  std::uniform_real_distribution<double> U(-3, 3);
  CGAL::Deformable_surface::internal::Spatial_hash_3<int> grid;
  grid.clear(0.25);
  int calls = 0;
  grid.for_each_near(P(0, 0, 0), 1.0, [&](int, double) { ++calls; });
  CHECK(calls == 0);
  for(int round = 0; round < 2; ++round) {
    std::vector<P> pts;
    for(int i = 0; i < 2000; ++i)
      pts.emplace_back(U(g), U(g), U(g));
    grid.clear(round == 0 ? 0.25 : 0.6);
    for(int i = 0; i < int(pts.size()); ++i)
      grid.insert(pts[i], i);
    for(int q = 0; q < 50; ++q) {
      const P c(U(g), U(g), U(g));
      const double r = 0.1 + 0.02 * q;
      std::vector<int> found, expected;
      grid.for_each_near(c, r, [&](int i, double d2) {
        found.push_back(i);
        CHECK(d2 == Approx(CGAL::squared_distance(c, pts[i])));
      });
      for(int i = 0; i < int(pts.size()); ++i)
        if(CGAL::squared_distance(c, pts[i]) <= r * r)
          expected.push_back(i);
      std::sort(found.begin(), found.end());
      CHECK(found == expected); // each once
    }
  }
}

TEST_CASE("a seed much smaller than the edge length grows", "[tangential_flow]")
{
  // at the corners of a tiny triangle the tangential curvature exceeds the velocity
  const std::vector<P> pts = ds_test::fibonacci_sphere<Epick>(4000, 1.0);
  Mesh m;
  DS::Tangential_flow_reconstruction_3<Mesh, CGAL::Sequential_tag> flow(pts, m);
  const double e = 0.01 * flow.target_edge_length();
  flow.add_seed_triangle(P(0, 0, 1), P(e, 0, 1), P(0, e, 1));
  for(int i = 0; i < 20; ++i)
    flow.step();
  CHECK(m.number_of_faces() > 10);
  flow.run();
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(t.components == 1);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 2);
}

TEST_CASE("the CGAL kitten gives one closed component of genus 1 that covers every point", "[tangential_flow][data]")
{
  std::vector<P> pts;
  std::ifstream in(ds_test::data_path("points_3/kitten.xyz"));
  double x, y, z, nx, ny, nz;
  while(in >> x >> y >> z >> nx >> ny >> nz)
    pts.emplace_back(x, y, z);
  REQUIRE(pts.size() == 5210);
  Mesh m;
  const auto status = DS::reconstruct_by_tangential_flow(pts, m);
  CHECK(status.components == 1);
  CHECK(status.unvisited_points == 0);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  // the tail makes the handle: the fronts that meet around it weld into one, and its tip is no cap
  const DS::Mesh_topology t = DS::mesh_topology(m);
  CHECK(t.boundary_loops == 0);
  CHECK(t.euler_characteristic == 0);
}

TEST_CASE("bad input gets a clear error and leaves the mesh as it was", "[tangential_flow]")
{
  using Catch::Matchers::Contains;
  Mesh m;
  const std::vector<P> none;
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(none, m), Contains("at least 3 points"));
  const std::vector<P> two = {P(0, 0, 0), P(1, 0, 0)};
  CHECK_THROWS_AS(DS::reconstruct_by_tangential_flow(two, m), std::invalid_argument);
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(two, m), Contains("got 2"));
  std::vector<P> nan = ds_test::fibonacci_sphere<Epick>(100, 1.0);
  nan[17] = P(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(nan, m), Contains("not finite"));
  std::vector<P> line;
  for(int i = 0; i < 50; ++i)
    line.emplace_back(i, 2 * i, -i);
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(line, m), Contains("collinear"));
  const std::vector<P> same(20, P(1, 2, 3));
  CHECK_THROWS_AS(DS::reconstruct_by_tangential_flow(same, m), std::invalid_argument);
  CHECK(m.is_empty());

  const std::vector<P> ok = ds_test::fibonacci_sphere<Epick>(500, 1.0);
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(ok, m, DS::parameters::target_edge_length(-1.0)),
                    Contains("target_edge_length"));
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(ok, m, DS::parameters::number_of_seeds(std::size_t(0))),
                    Contains("number_of_seeds"));
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(ok, m, DS::parameters::velocity(0.0)), Contains("velocity"));
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(ok, m, DS::parameters::number_of_neighbors(std::size_t(2))),
                    Contains("number_of_neighbors"));
  CHECK(m.is_empty());

  // a mesh that is not empty is refused and kept
  Mesh full = ds_test::icosphere<Epick>(1);
  const std::size_t faces_before = full.number_of_faces();
  CHECK_THROWS_WITH(DS::reconstruct_by_tangential_flow(ok, full), Contains("must be empty"));
  CHECK(full.number_of_faces() == faces_before);

  DS::Tangential_flow_reconstruction_3<Mesh> flow(ok, m);
  CHECK_THROWS_WITH(flow.add_seed_triangle(P(0, 0, 1), P(0, 0, 1), P(1, 0, 0)), Contains("degenerate"));
  CHECK(m.is_empty());
}
