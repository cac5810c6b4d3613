#include <DeformableSurface/subdivision.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace SM3 = CGAL::Subdivision_method_3;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

namespace {

template <class Mesh>
double max_vertex_difference(const Mesh& a, const Mesh& b)
{
  REQUIRE(a.number_of_vertices() == b.number_of_vertices());
  double d = 0;
  for(auto v : a.vertices())
    d = std::max(d, std::sqrt(CGAL::to_double(CGAL::squared_distance(a.point(v), b.point(v)))));
  return d;
}

template <class Mesh>
bool same_faces(const Mesh& a, const Mesh& b)
{
  if(a.number_of_faces() != b.number_of_faces())
    return false;
  auto fb = b.faces().begin();
  for(auto f : a.faces()) {
    std::vector<std::size_t> va, vb;
    for(auto v : CGAL::vertices_around_face(a.halfedge(f), a))
      va.push_back(std::size_t(v));
    for(auto v : CGAL::vertices_around_face(b.halfedge(*fb), b))
      vb.push_back(std::size_t(v));
    ++fb;
    if(va != vb)
      return false;
  }
  return true;
}

template <class K>
CGAL::Surface_mesh<typename K::Point_3> cube(bool triangulate)
{
  using P = typename K::Point_3;
  CGAL::Surface_mesh<P> m;
  CGAL::make_hexahedron(P(-1, -1, -1), P(1, -1, -1), P(1, 1, -1), P(-1, 1, -1), P(-1, 1, 1), P(-1, -1, 1),
                        P(1, -1, 1), P(1, 1, 1), m);
  if(triangulate)
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

// |x| = 1 on how many axes
template <class P>
int axes_on_cube(const P& p, double tol = 1e-12)
{
  int n = 0;
  for(int i = 0; i < 3; ++i)
    n += std::abs(std::abs(CGAL::to_double(p[i])) - 1) < tol ? 1 : 0;
  return n;
}

} // namespace

TEMPLATE_TEST_CASE("piecewise-smooth Loop without tags is CGAL's Loop on a closed mesh", "[subdivision]", Epick,
                   Cartesian)
{
  using K = TestType;
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  Mesh ours = ds_test::icosphere<K>(1, 1.0);
  // perturb, so that the masks are not trivially symmetric
  double i = 0;
  for(auto v : ours.vertices()) {
    ours.point(v) = ours.point(v) + typename K::Vector_3(0.01 * std::sin(i), 0, 0.02 * std::cos(i));
    i += 1;
  }
  Mesh theirs = ours;
  DS::piecewise_smooth_loop_subdivision(ours, CGAL::parameters::number_of_iterations(3));
  SM3::Loop_subdivision(theirs, CGAL::parameters::number_of_iterations(3));
  CHECK(max_vertex_difference(ours, theirs) < 1e-12);
  CHECK(same_faces(ours, theirs));
  CHECK(CGAL::is_valid_polygon_mesh(ours));
}

TEST_CASE("piecewise-smooth Loop matches CGAL's Loop on CGAL's elephant", "[subdivision][data]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh ours;
  REQUIRE(CGAL::IO::read_polygon_mesh(ds_test::data_path("meshes/elephant.off"), ours));
  REQUIRE(CGAL::is_closed(ours));
  Mesh theirs = ours;
  DS::piecewise_smooth_loop_subdivision(ours, CGAL::parameters::number_of_iterations(2));
  SM3::Loop_subdivision(theirs, CGAL::parameters::number_of_iterations(2));
  CHECK(max_vertex_difference(ours, theirs) < 1e-12);
  CHECK(same_faces(ours, theirs));
}

TEST_CASE("the mask plugs into CGAL's PTQ host", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh a = cube<Epick>(true);
  Mesh b = a;
  auto sharp_a = a.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  auto sharp_b = b.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  CHECK(DS::sharp_edges_by_dihedral_angle(a, 30, sharp_a) == 12);
  DS::sharp_edges_by_dihedral_angle(b, 30, sharp_b);
  DS::piecewise_smooth_loop_subdivision(a, CGAL::parameters::edge_is_constrained_map(sharp_a));
  SM3::PTQ(b, DS::Piecewise_smooth_loop_mask_3<Mesh, Mesh::Property_map<Mesh::Vertex_index, Epick::Point_3>,
                                               decltype(sharp_b)>(&b, b.points(), sharp_b));
  CHECK(max_vertex_difference(a, b) < 1e-15);
}

TEST_CASE("piecewise-smooth Loop on a cube with sharp edges keeps edges straight and corners fixed", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh m = cube<Epick>(true);
  const Mesh original = m;
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  REQUIRE(DS::sharp_edges_by_dihedral_angle(m, 30, sharp) == 12);
  const int levels = 3;
  DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(levels).edge_is_constrained_map(sharp));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(m.number_of_faces() == original.number_of_faces() * 64);
  // corners fixed
  for(auto v : original.vertices())
    CHECK(m.point(v) == original.point(v));
  // the tags were carried: each cube edge is now 2^levels sharp edges, all on the cube's edges
  std::size_t sharp_count = 0;
  for(auto e : m.edges())
    if(sharp[e]) {
      ++sharp_count;
      CHECK(axes_on_cube(m.point(m.source(m.halfedge(e)))) >= 2);
      CHECK(axes_on_cube(m.point(m.target(m.halfedge(e)))) >= 2);
    }
  CHECK(sharp_count == 12 * 8);
  // every vertex stays on the cube's faces: the flat faces are their own smooth limit
  for(auto v : m.vertices())
    CHECK(axes_on_cube(m.point(v)) >= 1);
  // without tags the cube rounds off: its corners move inward
  Mesh round = cube<Epick>(true);
  DS::piecewise_smooth_loop_subdivision(round, CGAL::parameters::number_of_iterations(levels));
  for(auto v : original.vertices())
    CHECK(axes_on_cube(round.point(v), 1e-3) == 0);
}

TEST_CASE("a crease on a curved surface: the crease vertices follow the crease curve rule", "[subdivision]")
{
  using P = Epick::Point_3;
  using Mesh = CGAL::Surface_mesh<P>;
  // a folded sheet: two flat halves meeting at the x axis at 90 degrees, tagged sharp along the fold
  Mesh m;
  std::vector<std::vector<Mesh::Vertex_index>> grid(7, std::vector<Mesh::Vertex_index>(7));
  for(int i = 0; i < 7; ++i)
    for(int j = 0; j < 7; ++j) {
      const double y = j - 3.0;
      grid[i][j] = m.add_vertex(y <= 0 ? P(i, y, 0) : P(i, 0, y));
    }
  for(int i = 0; i < 6; ++i)
    for(int j = 0; j < 6; ++j) {
      m.add_face(grid[i][j], grid[i + 1][j], grid[i + 1][j + 1]);
      m.add_face(grid[i][j], grid[i + 1][j + 1], grid[i][j + 1]);
    }
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  CHECK(DS::sharp_edges_by_dihedral_angle(m, 45, sharp) == 6);
  DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(2).edge_is_constrained_map(sharp));
  // the fold stays on the x axis, and each half stays flat
  for(auto v : m.vertices()) {
    const P& p = m.point(v);
    CHECK((std::abs(p.z()) < 1e-12 || std::abs(p.y()) < 1e-12));
  }
  std::size_t on_fold = 0;
  for(auto v : m.vertices())
    on_fold += (std::abs(m.point(v).y()) < 1e-12 && std::abs(m.point(v).z()) < 1e-12) ? 1 : 0;
  CHECK(on_fold == 25); // 7 + 6 + 12 vertices along the fold after two levels
}

TEMPLATE_TEST_CASE("modified butterfly interpolates and reproduces planes", "[subdivision]", Epick, Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  using Mesh = CGAL::Surface_mesh<P>;
  // an irregular tilted disc (centre of valence 24, border), on the plane z = 0.3 x - 0.2 y + 1
  Mesh m = ds_test::polar_disc<K>(4, 24, 2.0);
  for(auto v : m.vertices()) {
    const P& p = m.point(v);
    m.point(v) = P(p.x(), p.y(), 0.3 * p.x() - 0.2 * p.y() + 1);
  }
  const Mesh original = m;
  DS::modified_butterfly_subdivision(m, CGAL::parameters::number_of_iterations(2));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  for(auto v : original.vertices())
    CHECK(m.point(v) == original.point(v));
  for(auto v : m.vertices()) {
    const P& p = m.point(v);
    CHECK(CGAL::to_double(p.z()) == Approx(0.3 * CGAL::to_double(p.x()) - 0.2 * CGAL::to_double(p.y()) + 1).margin(1e-12));
  }
}

TEST_CASE("modified butterfly on a sphere stays close to it", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh m = ds_test::icosphere<Epick>(1, 1.0); // valences 5 and 6
  const Mesh original = m;
  DS::modified_butterfly_subdivision(m, CGAL::parameters::number_of_iterations(2));
  for(auto v : original.vertices())
    CHECK(m.point(v) == original.point(v));
  double worst = 0;
  for(auto v : m.vertices())
    worst = std::max(worst, std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - 1));
  CHECK(worst < 0.02); // the edges of the input are about 0.55 long
}

TEST_CASE("Catmull-Clark with creases keeps tagged edges sharp", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  // without tags: CGAL's Catmull-Clark
  Mesh ours = cube<Epick>(false), theirs = cube<Epick>(false);
  DS::crease_catmull_clark_subdivision(ours, CGAL::parameters::number_of_iterations(2));
  SM3::CatmullClark_subdivision(theirs, CGAL::parameters::number_of_iterations(2));
  CHECK(max_vertex_difference(ours, theirs) < 1e-12);
  CHECK(same_faces(ours, theirs));
  // all edges sharp: corners fixed, edges straight, faces flat
  Mesh m = cube<Epick>(false);
  const Mesh original = m;
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", true).first;
  DS::crease_catmull_clark_subdivision(m, CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp));
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  CHECK(m.number_of_faces() == 6 * 64);
  for(auto v : original.vertices())
    CHECK(m.point(v) == original.point(v));
  std::size_t sharp_count = 0;
  for(auto e : m.edges())
    sharp_count += sharp[e] ? 1 : 0;
  CHECK(sharp_count == 12 * 8);
  for(auto v : m.vertices())
    CHECK(axes_on_cube(m.point(v)) >= 1);
  // the mask in CGAL's PQQ host gives the package's first level
  Mesh via_cgal = cube<Epick>(false), via_ds = cube<Epick>(false);
  auto sharp_cgal = via_cgal.add_property_map<Mesh::Edge_index, bool>("e:sharp", true).first;
  auto sharp_ds = via_ds.add_property_map<Mesh::Edge_index, bool>("e:sharp", true).first;
  SM3::PQQ(via_cgal, DS::Crease_catmull_clark_mask_3<Mesh, Mesh::Property_map<Mesh::Vertex_index, Epick::Point_3>,
                                                     decltype(sharp_cgal)>(&via_cgal, via_cgal.points(), sharp_cgal));
  DS::crease_catmull_clark_subdivision(via_ds, CGAL::parameters::edge_is_constrained_map(sharp_ds));
  CHECK(max_vertex_difference(via_cgal, via_ds) < 1e-15);
  CHECK(same_faces(via_cgal, via_ds));
  // a triangle mesh refines into a valid quad mesh
  Mesh belt = cube<Epick>(false);
  CGAL::Polygon_mesh_processing::triangulate_faces(belt);
  auto belt_sharp = belt.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  DS::crease_catmull_clark_subdivision(belt, CGAL::parameters::edge_is_constrained_map(belt_sharp));
  CHECK(CGAL::is_valid_polygon_mesh(belt));
}

TEST_CASE("a visitor follows the levels and can stop them", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  struct Stop_after_two
  {
    std::vector<std::size_t> faces;
    bool finished = false;
    bool operator()(const DS::Step_report& r)
    {
      faces.push_back(r.active);
      return r.iteration < 2;
    }
    void on_finish(const DS::Step_report&) { finished = true; }
  } visitor;
  Mesh m = cube<Epick>(true);
  DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(5).visitor(std::ref(visitor)));
  CHECK(visitor.faces == std::vector<std::size_t>{48, 192});
  CHECK(visitor.finished);
  CHECK(m.number_of_faces() == 192);
}

TEST_CASE("bad input to the subdivisions", "[subdivision]")
{
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh quads = cube<Epick>(false);
  const std::size_t nv = quads.number_of_vertices();
  CHECK_THROWS_WITH(DS::piecewise_smooth_loop_subdivision(quads), Catch::Contains("not a triangle mesh"));
  CHECK_THROWS_AS(DS::modified_butterfly_subdivision(quads), std::invalid_argument);
  CHECK(quads.number_of_vertices() == nv);
  CHECK(CGAL::is_valid_polygon_mesh(quads));
  Mesh tri = cube<Epick>(true);
  auto sharp = tri.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  CHECK_THROWS_WITH(DS::sharp_edges_by_dihedral_angle(tri, 200, sharp), Catch::Contains("angle_degrees"));
  // zero levels: nothing changes
  const Mesh before = tri;
  DS::piecewise_smooth_loop_subdivision(tri, CGAL::parameters::number_of_iterations(0));
  CHECK(tri.number_of_faces() == before.number_of_faces());
}
