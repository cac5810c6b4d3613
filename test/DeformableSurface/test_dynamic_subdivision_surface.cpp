#include <DeformableSurface/dynamic_subdivision_surface.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;
using Surface = DS::Dynamic_subdivision_surface_3<Mesh>;

namespace {

Mesh sheet(int n) { return ds_test::unit_square_sheet<Mesh>(n); }

} // namespace

TEST_CASE("the limit matrix: affine, and Loop's first step as CGAL's", "[dynamic_subdivision_surface]")
{
  Mesh control = ds_test::icosphere<K>(0, 2.0);
  Surface one(control, DS::parameters::number_of_subdivision_levels(1u));
  const auto& j = one.limit_matrix();
  CHECK(std::size_t(j.cols()) == num_vertices(control));
  CHECK(one.number_of_limit_points() == 12 + 30);
  const Eigen::VectorXd rows = j * Eigen::VectorXd::Ones(j.cols());
  CHECK((rows.array() - 1).abs().maxCoeff() < 1e-12);
  // the limit points lie inside the control polyhedron's circumsphere and near a sphere
  for(const Point& p : one.limit_points()) {
    const double r = std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length()));
    CHECK(r < 2.0);
    CHECK(r > 1.3);
  }
  // the limit of one Loop step of CGAL's = the limit points of a single level here: the limit
  // surface is that of the control mesh at every level
  Mesh refined = control;
  CGAL::Subdivision_method_3::Loop_subdivision(refined, CGAL::parameters::number_of_iterations(1));
  Surface zero_step(refined, DS::parameters::number_of_subdivision_levels(1u));
  Surface two(control, DS::parameters::number_of_subdivision_levels(2u));
  const std::vector<Point> a = zero_step.limit_points(), b = two.limit_points();
  REQUIRE(a.size() == b.size());
  for(const Point& p : a) {
    double best = 1e9;
    for(const Point& q : b)
      best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(p, q)));
    CHECK(best < 1e-20);
  }
  // the limit mesh: closed, Euler characteristic 2
  Mesh limit;
  two.limit_mesh(limit);
  CHECK(num_vertices(limit) == two.number_of_limit_points());
  CHECK(num_faces(limit) == 20 * 16);
  CHECK(CGAL::is_closed(limit));
  CHECK(CGAL::is_valid_polygon_mesh(limit));
}

TEST_CASE("the dynamic subdivision surface's limit points follow the applied force", "[dynamic_subdivision_surface]")
{
  Mesh control = sheet(7);
  auto fixed = control.add_property_map<VD, bool>("v:fixed", false).first;
  for(VD v : vertices(control)) {
    const Point& p = control.point(v);
    fixed[v] = p.x() == 0 || p.y() == 0 || p.x() == 1 || p.y() == 1;
  }
  Surface surface(control, DS::parameters::viscosity(2., DS::parameters::number_of_subdivision_levels(2u))
                             .vertex_is_constrained_map(fixed).number_of_iterations(5000));
  const std::vector<Point> rest = surface.limit_points();
  const std::size_t grabbed = surface.nearest_limit_point(Point(0.5, 0.5, 0));
  CHECK(CGAL::squared_distance(rest[grabbed], Point(0.5, 0.5, 0)) < 1e-6);
  surface.set_limit_force(grabbed, Vector(0, 0, 0.05));
  const std::vector<Point> target = surface.static_solution();
  const DS::Lagrangian_dynamics_status s = surface.run();
  CHECK(s.settled);
  // the control points settled on the static solution, and the limit points are J p
  std::size_t k = 0;
  for(VD v : vertices(control)) {
    CHECK(std::sqrt(CGAL::squared_distance(control.point(v), target[k++])) < 1e-4);
    if(fixed[v])
      CHECK(control.point(v).z() == 0);
  }
  const std::vector<Point> moved = surface.limit_points();
  // the grabbed point moved along the force, the most of all
  const double lift = CGAL::to_double(moved[grabbed].z());
  CHECK(lift > 1e-3);
  CHECK(std::abs(CGAL::to_double(moved[grabbed].x()) - 0.5) < 1e-6);
  for(std::size_t i = 0; i < moved.size(); ++i)
    CHECK(CGAL::to_double(moved[i].z()) <= lift + 1e-12);
  // the opposite force, the opposite move (linear)
  surface.set_limit_force(grabbed, Vector(0, 0, -0.05));
  surface.run();
  CHECK(CGAL::to_double(surface.limit_points()[grabbed].z()) == Approx(-lift).epsilon(1e-3));
  // a spring from a limit point to an anchor pulls it there when it is stiff
  surface.set_limit_force(grabbed, Vector(0, 0, 0));
  const std::size_t spring = surface.add_limit_spring(grabbed, Point(0.5, 0.5, 0.2), 1000.);
  surface.run();
  CHECK(CGAL::to_double(surface.limit_points()[grabbed].z()) == Approx(0.2).epsilon(0.02));
  surface.move_anchor(spring, Point(0.5, 0.5, -0.1));
  surface.run();
  CHECK(CGAL::to_double(surface.limit_points()[grabbed].z()) == Approx(-0.1).epsilon(0.02));
}

TEST_CASE("bad control meshes get a clear error", "[dynamic_subdivision_surface]")
{
  Mesh empty;
  CHECK_THROWS_WITH(Surface(empty), Catch::Contains("empty"));
  Mesh quad;
  {
    const VD a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)), c = quad.add_vertex(Point(1, 1, 0)),
             d = quad.add_vertex(Point(0, 1, 0));
    quad.add_face(a, b, c, d);
  }
  CHECK_THROWS_WITH(Surface(quad), Catch::Contains("not a triangle"));
  Mesh m = sheet(3);
  CHECK_THROWS_WITH(Surface(m, DS::parameters::number_of_subdivision_levels(0u)), Catch::Contains("number_of_subdivision_levels"));
  CHECK_THROWS_WITH(Surface(m, DS::parameters::number_of_subdivision_levels(6u)), Catch::Contains("number_of_subdivision_levels"));
  CHECK_THROWS_WITH(Surface(m, DS::parameters::mass(-1.)), Catch::Contains("mass"));
  Surface s(m);
  CHECK_THROWS_WITH(s.set_limit_force(100000, Vector(0, 0, 1)), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(s.add_limit_spring(0, Point(0, 0, std::numeric_limits<double>::quiet_NaN()), 1.), Catch::Contains("anchor"));
  m.point(*vertices(m).begin()) = Point(std::numeric_limits<double>::infinity(), 0, 0);
  CHECK_THROWS_WITH(Surface(m), Catch::Contains("non-finite"));
}
