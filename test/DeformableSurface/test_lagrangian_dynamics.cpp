#include <DeformableSurface/lagrangian_dynamics.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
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

namespace {

template <class M>
M sheet(int n)
{
  return ds_test::unit_square_sheet<M>(n);
}

bool on_border(const Point& p)
{
  return p.x() == 0 || p.y() == 0 || p.x() == 1 || p.y() == 1;
}

VD centre_vertex(const Mesh& m)
{
  for(VD v : vertices(m))
    if(std::abs(m.point(v).x() - 0.5) < 1e-9 && std::abs(m.point(v).y() - 0.5) < 1e-9)
      return v;
  throw std::logic_error("no centre vertex");
}

} // namespace

TEST_CASE("a damped membrane under a load settles to the static solution K u = f", "[lagrangian_dynamics]")
{
  for(auto weights : {DS::Laplacian_weights::COTANGENT, DS::Laplacian_weights::UNIFORM})
  for(auto scheme : {DS::Time_integration::BACKWARD_EULER, DS::Time_integration::NEWMARK}) {
    Mesh m = sheet<Mesh>(21);
    auto fixed = m.add_property_map<VD, bool>("v:fixed", false).first;
    for(VD v : vertices(m))
      fixed[v] = on_border(m.point(v));
    DS::Lagrangian_dynamics_3<Mesh> dyn(
      m, DS::parameters::laplacian_weights(weights, DS::parameters::time_step(0.05, DS::parameters::time_integration(scheme, DS::parameters::viscosity(4.))))
           .vertex_is_constrained_map(fixed).number_of_iterations(20000));
    dyn.set_force_field([](const Point&, const Vector&) { return Vector(0, 0, -1); });
    const std::vector<Point> target = dyn.static_solution();
    const DS::Lagrangian_dynamics_status s = dyn.run();
    CHECK(s.settled);
    CHECK(s.steps < 20000);
    double worst = 0;
    std::size_t k = 0;
    for(VD v : vertices(m)) {
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(m.point(v), target[k++])));
      if(fixed[v])
        CHECK(m.point(v).z() == 0);
    }
    CHECK(worst < 1e-4);
    // -w1 Laplace(u) = f on the unit square, u = 0 on the border: u(1/2, 1/2) = -0.07367 f / w1
    // (the uniform Laplacian, a net of unit springs, is not a discretization of it)
    if(weights == DS::Laplacian_weights::COTANGENT)
      CHECK(m.point(centre_vertex(m)).z() == Approx(-0.07367).epsilon(0.02));
    else
      CHECK(m.point(centre_vertex(m)).z() < -0.01);
  }
}

TEST_CASE("Newmark conserves the energy of an undamped system, backward Euler dissipates it", "[lagrangian_dynamics]")
{
  // H = 1/2 v^T M v + 1/2 u^T K u - f^T u, constant under a constant force
  auto energies = [](DS::Time_integration scheme) {
    Mesh m = sheet<Mesh>(9);
    auto fixed = m.add_property_map<VD, bool>("v:fixed", false).first;
    for(VD v : vertices(m))
      fixed[v] = on_border(m.point(v));
    DS::Lagrangian_dynamics_3<Mesh> dyn(
      m, DS::parameters::time_step(0.05, DS::parameters::time_integration(scheme, DS::parameters::viscosity(0.)))
           .vertex_is_constrained_map(fixed));
    const VD c = centre_vertex(m);
    dyn.set_vertex_force(c, Vector(0, 0, 0.01));
    std::vector<double> h;
    for(int k = 0; k < 200; ++k) {
      dyn.step();
      h.push_back(dyn.kinetic_energy() + dyn.strain_energy() - 0.01 * m.point(c).z());
    }
    return h;
  };
  const std::vector<double> newmark = energies(DS::Time_integration::NEWMARK);
  const std::vector<double> euler = energies(DS::Time_integration::BACKWARD_EULER);
  const double scale = std::abs(newmark.front()) + 1e-30;
  for(double e : newmark)
    CHECK(std::abs(e - newmark.front()) < 1e-8 * scale + 1e-15);
  CHECK(euler.back() < euler.front() - 0.01 * std::abs(euler.front()));
}

TEST_CASE("a spring pulls a mesh, which swings and settles", "[lagrangian_dynamics]")
{
  Mesh m = sheet<Mesh>(11);
  auto fixed = m.add_property_map<VD, bool>("v:fixed", false).first;
  for(VD v : vertices(m))
    fixed[v] = on_border(m.point(v));
  DS::Lagrangian_dynamics_3<Mesh> dyn(
    m, DS::parameters::time_integration(DS::Time_integration::NEWMARK, DS::parameters::viscosity(0.3,
       DS::parameters::rigidity_weight(0.01, DS::parameters::laplacian_weights(DS::Laplacian_weights::UNIFORM))))
         .vertex_is_constrained_map(fixed).number_of_iterations(5000));
  const VD c = centre_vertex(m);
  const std::size_t spring = dyn.add_anchor_spring(c, Point(0.5, 0.5, 0.5), 2.);
  const std::vector<Point> target = dyn.static_solution();
  double highest = 0;
  struct Track
  {
    const Mesh* m;
    VD c;
    double* highest;
    bool operator()(const DS::Step_report&) const
    {
      *highest = (std::max)(*highest, m->point(c).z());
      return true;
    }
  };
  const auto s = dyn.run(Track{&m, c, &highest});
  CHECK(s.settled);
  const double final_z = m.point(c).z();
  CHECK(final_z > 0.05);
  CHECK(final_z < 0.5);
  CHECK(highest > final_z + 0.02); // it swung past its rest position
  std::size_t k = 0;
  for(VD v : vertices(m))
    CHECK(std::sqrt(CGAL::squared_distance(m.point(v), target[k++])) < 1e-4);
  // the anchor dragged down: the mesh follows, no refactorization needed
  dyn.move_anchor(spring, Point(0.5, 0.5, -0.5));
  dyn.run();
  CHECK(m.point(c).z() == Approx(-final_z).margin(1e-3));
}

TEST_CASE("Lagrangian dynamics on another kernel and bad input", "[lagrangian_dynamics]")
{
  using KS = CGAL::Simple_cartesian<double>;
  using MS = CGAL::Surface_mesh<KS::Point_3>;
  MS ms = sheet<MS>(5);
  CHECK_NOTHROW(DS::Lagrangian_dynamics_3<MS>(ms));
  // no fixed vertex and no spring: K is singular
  DS::Lagrangian_dynamics_3<MS> loose(ms);
  CHECK_THROWS_WITH(loose.static_solution(), Catch::Contains("singular"));

  Mesh empty;
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(empty), Catch::Contains("empty"));
  Mesh quad;
  {
    const VD a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)), c = quad.add_vertex(Point(1, 1, 0)),
             d = quad.add_vertex(Point(0, 1, 0));
    quad.add_face(a, b, c, d);
  }
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(quad), Catch::Contains("not a triangle"));
  Mesh flat;
  {
    const VD a = flat.add_vertex(Point(0, 0, 0)), b = flat.add_vertex(Point(1, 0, 0)), c = flat.add_vertex(Point(2, 0, 0));
    flat.add_face(a, b, c);
  }
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(flat), Catch::Contains("degenerate"));
  Mesh m = sheet<Mesh>(4);
  const Point before = m.point(*vertices(m).begin());
  m.point(*std::next(vertices(m).begin(), 5)) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(m), Catch::Contains("non-finite"));
  CHECK(m.point(*vertices(m).begin()) == before);
  Mesh g = sheet<Mesh>(4);
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(g, DS::parameters::mass(0.)), Catch::Contains("mass"));
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(g, DS::parameters::time_step(-1.)), Catch::Contains("time_step"));
  CHECK_THROWS_WITH(DS::Lagrangian_dynamics_3<Mesh>(g, DS::parameters::tension_weight(-1.)), Catch::Contains("tension_weight"));
  DS::Lagrangian_dynamics_3<Mesh> dyn(g);
  CHECK_THROWS_WITH(dyn.add_anchor_spring(*vertices(g).begin(), Point(0, 0, std::numeric_limits<double>::infinity()), 1.),
                    Catch::Contains("anchor"));
  CHECK_THROWS_WITH(dyn.set_vertex_force(*vertices(g).begin(), Vector(std::numeric_limits<double>::quiet_NaN(), 0, 0)),
                    Catch::Contains("not finite"));
  CHECK_THROWS_WITH(dyn.move_anchor(3, Point(0, 0, 0)), Catch::Contains("no anchor spring"));
  dyn.set_force_field([](const Point&, const Vector&) { return Vector(std::numeric_limits<double>::quiet_NaN(), 0, 0); });
  CHECK_THROWS_WITH(dyn.step(), Catch::Contains("not finite"));
}
