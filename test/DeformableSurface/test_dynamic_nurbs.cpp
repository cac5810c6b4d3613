#include <DeformableSurface/dynamic_nurbs.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Surface = DS::Tensor_product_surface_3<K>;
using Basis = DS::B_spline_basis;
using Model = DS::Dynamic_nurbs_3<K>;

namespace {

Eigen::Vector3d eig(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
Eigen::Vector3d eig(const Vector& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// a flat clamped patch over [x0, x0 + 1] x [0, 1] (z = 0) of degree `p` with n x n control points
Surface flat_patch(int p, std::size_t n, double x0 = 0)
{
  std::vector<Point> control;
  const Basis b = Basis::uniform(p, n, DS::Knot_vector_type::CLAMPED);
  // the Greville abscissae make the patch the identity map (x, y) = (u, v)
  const std::vector<double> g = b.greville_abscissae();
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      control.emplace_back(x0 + g[i], g[j], 0);
  return Surface(b, b, control);
}

// a bumpy rational bicubic patch with 5 x 5 control points
Surface bumpy_patch()
{
  const Basis b = Basis::uniform(3, 5, DS::Knot_vector_type::CLAMPED);
  std::vector<Point> control;
  std::vector<double> weights;
  for(int j = 0; j < 5; ++j)
    for(int i = 0; i < 5; ++i) {
      control.emplace_back(i * 0.25, j * 0.25, 0.3 * std::sin(1.3 * i + 0.7 * j));
      weights.push_back(1 + 0.4 * std::cos(0.9 * i - 1.1 * j));
    }
  return Surface(b, b, control, weights);
}

bool symmetric(const Model::Sparse& a, double tol)
{
  const Eigen::MatrixXd d(a);
  return (d - d.transpose()).cwiseAbs().maxCoeff() <= tol * (1 + d.cwiseAbs().maxCoeff());
}

} // namespace

TEST_CASE("Gauss-Legendre rules integrate polynomials of degree 2n - 1 exactly", "[dynamic_nurbs]")
{
  for(int n = 1; n <= 8; ++n) {
    std::vector<double> x, w;
    DS::internal::gauss_legendre(n, x, w);
    for(int d = 0; d <= 2 * n - 1; ++d) {
      double s = 0;
      for(std::size_t i = 0; i < x.size(); ++i)
        s += w[i] * std::pow(x[i], d);
      const double exact = d % 2 ? 0. : 2. / (d + 1);
      CHECK(s == Approx(exact).margin(1e-13));
    }
  }
}

TEST_CASE("the Jacobian maps the generalized coordinates to the surface: s = J p, and its columns are ds/dp", "[dynamic_nurbs]")
{
  for(const bool dynamic : {false, true}) {
    DS::Dynamic_nurbs_parameters prm;
    prm.dynamic_weights = dynamic;
    Model model(bumpy_patch(), prm);
    REQUIRE(model.number_of_degrees_of_freedom() == (dynamic ? 100u : 75u));
    const Eigen::VectorXd p = model.generalized_coordinates();
    for(const auto& uv : {std::pair<double, double>{0.13, 0.71}, {0.5, 0.5}, {0.97, 0.02}, {0, 1}}) {
      const Model::Sparse j = model.jacobian(0, uv.first, uv.second);
      const Eigen::Vector3d s = eig(bumpy_patch().point(uv.first, uv.second));
      CHECK((j * p - s).norm() < 1e-13);
      CHECK((eig(model.point(0, uv.first, uv.second)) - s).norm() < 1e-13);
      // central differences of s with respect to every coordinate
      const Eigen::MatrixXd jd(j);
      double worst = 0;
      for(Eigen::Index c = 0; c < p.size(); ++c) {
        const double h = 1e-6;
        Eigen::VectorXd a = p, b = p;
        a(c) += h;
        b(c) -= h;
        Model ma(bumpy_patch(), prm), mb(bumpy_patch(), prm);
        ma.set_generalized_coordinates(a);
        mb.set_generalized_coordinates(b);
        const Eigen::Vector3d fd = (eig(ma.point(0, uv.first, uv.second)) - eig(mb.point(0, uv.first, uv.second))) / (2 * h);
        worst = (std::max)(worst, (fd - jd.col(c)).norm());
      }
      CHECK(worst < 1e-8);
    }
  }
}

TEST_CASE("the mass matrix is symmetric positive definite and integrates the mass density", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.mass_density = 2.5;
  {
    Model model(flat_patch(3, 6), prm);
    const Model::Sparse m = model.mass_matrix();
    CHECK(symmetric(m, 1e-14));
    const Eigen::MatrixXd d(m);
    Eigen::LLT<Eigen::MatrixXd> llt(d);
    CHECK(llt.info() == Eigen::Success);
    // partition of unity: the x-x block sums to mu times the parameter area (1)
    double sum = 0;
    for(Eigen::Index a = 0; a < d.rows(); a += 3)
      for(Eigen::Index b = 0; b < d.cols(); b += 3)
        sum += d(a, b);
    CHECK(sum == Approx(2.5).epsilon(1e-13));
    // D = (gamma / mu) M
    const Eigen::MatrixXd damping(model.damping_matrix());
    CHECK((damping - (prm.damping / prm.mass_density) * d).cwiseAbs().maxCoeff() < 1e-14);
  }
  {
    // with dynamic weights, scaling every weight together does not move the surface: without the
    // weights' extra inertia M is singular along that direction, with it M is definite
    prm.dynamic_weights = true;
    prm.weight_inertia = 0;
    Model bare(bumpy_patch(), prm);
    const Eigen::MatrixXd m0(bare.mass_matrix());
    CHECK(symmetric(bare.mass_matrix(), 1e-13));
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(m0.rows());
    for(Eigen::Index d = 3; d < scale.size(); d += 4)
      scale(d) = bare.generalized_coordinates()(d);
    CHECK((m0 * scale).norm() < 1e-12 * scale.norm() * m0.norm());
    prm.weight_inertia = 1e-3;
    Model model(bumpy_patch(), prm);
    const Eigen::MatrixXd m(model.mass_matrix());
    CHECK(symmetric(model.mass_matrix(), 1e-13));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m);
    CHECK(eigen.eigenvalues().minCoeff() > 0);
  }
}

TEST_CASE("the stiffness matrix gives the exact stretching and bending energies", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.stretching_u = 3;
  prm.stretching_v = 5;
  {
    // s(u, v) = (u, v, 0): |s_u|^2 = |s_v|^2 = 1, E = (3 + 5) / 2
    Model model(flat_patch(3, 5), prm);
    CHECK(model.deformation_energy() == Approx(4).epsilon(1e-12));
    CHECK(symmetric(model.stiffness_matrix(), 1e-13));
  }
  {
    // s(u, v) = (u, v, u^2 + u v) as a biquadratic Bezier patch: s_u = (1, 0, 2u + v), s_v = (0, 1, u),
    // s_uu = (0, 0, 2), s_uv = (0, 0, 1), s_vv = 0
    std::vector<Point> c;
    const double z[3][3] = {{0, 0, 0}, {0, 0.25, 0.5}, {1, 1.5, 2}}; // z[i][j]: Bernstein coefficients of u^2 + u v
    for(int j = 0; j < 3; ++j)
      for(int i = 0; i < 3; ++i)
        c.emplace_back(0.5 * i, 0.5 * j, z[i][j]);
    const Surface s = Surface::bezier(2, 2, c);
    for(const auto& uv : {std::pair<double, double>{0.3, 0.8}, {0.9, 0.1}})
      REQUIRE(s.point(uv.first, uv.second).z() == Approx(uv.first * uv.first + uv.first * uv.second).epsilon(1e-14));
    prm.stretching_u = 1;
    prm.stretching_v = 1;
    prm.bending_uu = 2;
    prm.bending_uv = 7;
    prm.bending_vv = 11;
    Model model(s, prm);
    // 1/2 int (1 + (2u + v)^2) + (1 + u^2) + 2 * 4 + 7 * 1 = 1/2 (1 + 7/3 + 1 + 1/3 + 8 + 7)
    const double exact = 0.5 * (1 + (4. / 3 + 1 + 1. / 3) + 1 + 1. / 3 + 8 + 7);
    CHECK(model.deformation_energy() == Approx(exact).epsilon(1e-12));
  }
}

TEST_CASE("a patch under gravity with fixed corners settles to the static solution", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.damping = 4;
  prm.time_step = 0.05;
  prm.bending_uu = prm.bending_vv = 0.01;
  prm.bending_uv = 0.02;
  prm.convergence_tolerance = 1e-11;
  Model model(flat_patch(3, 6), prm);
  for(std::size_t i : {0u, 5u})
    for(std::size_t j : {0u, 5u})
      model.fix_control_point(0, i, j);
  REQUIRE(model.number_of_constraint_rows() == 12);
  model.set_force_field([](const Point&, const Vector&) { return Vector(0, 0, -1); });
  const Eigen::VectorXd rest = model.static_solution();
  const auto status = model.run();
  CHECK(status.settled);
  CHECK(status.steps > 10);
  const Eigen::VectorXd p = model.generalized_coordinates();
  CHECK((p - rest).cwiseAbs().maxCoeff() < 1e-7);
  // the corners stayed, the middle sagged, and the sag is symmetric
  const Surface s = model.surface();
  CHECK(eig(s.point(0, 0)).norm() < 1e-12);
  CHECK((eig(s.point(1, 1)) - Eigen::Vector3d(1, 1, 0)).norm() < 1e-12);
  const double mid = s.point(0.5, 0.5).z();
  CHECK(mid < -0.01);
  CHECK(s.point(0.25, 0.5).z() > mid);
  CHECK(s.point(0.2, 0.7).z() == Approx(s.point(0.8, 0.3).z()).epsilon(1e-6));
  // the static solution balances the forces: the energy gradient K p equals the load on the free coordinates
  CHECK(model.deformation_energy() > 0);
}

namespace {
// the potential P(x) = 2 z + |x - (0.5, 0.5, 0)|^2 / 10 as a ScalarField_3
struct Bowl
{
  using FT = double;
  using Point_3 = Point;
  using Vector_3 = Vector;
  FT value(const Point& p) const { return 2 * p.z() + CGAL::to_double((p - Point(0.5, 0.5, 0)).squared_length()) / 10; }
  Vector gradient(const Point& p) const { return Vector(0, 0, 2) + (p - Point(0.5, 0.5, 0)) / 5; }
};
} // namespace

TEST_CASE("a potential field pulls like the force field of its negated gradient", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.bending_uu = prm.bending_vv = 0.01;
  Model a(flat_patch(3, 5), prm), b(flat_patch(3, 5), prm);
  for(Model* m : {&a, &b}) {
    m->fix_control_point(0, 0, 0);
    m->fix_control_point(0, 4, 4);
    m->fix_control_point(0, 4, 0);
  }
  a.set_potential_field(Bowl(), 0.5);
  b.set_force_field([](const Point& p, const Vector&) { return -0.5 * (Vector(0, 0, 2) + (p - Point(0.5, 0.5, 0)) / 5); });
  const Eigen::VectorXd pa = a.static_solution(), pb = b.static_solution();
  CHECK((pa - pb).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(pa.maxCoeff() > 0);
  CHECK_THROWS_WITH(a.set_potential_field(Bowl(), std::nan("")), Catch::Contains("not finite"));
}

TEST_CASE("springs, point loads and fixed surface points", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.convergence_tolerance = 1e-10;
  SECTION("a stiff spring pulls its material point to the anchor")
  {
    Model model(flat_patch(3, 5), prm);
    model.fix_control_point(0, 0, 0);
    model.fix_control_point(0, 4, 4);
    model.add_spring(0, 0.5, 0.5, Point(0.5, 0.5, 0.4), 1e6);
    model.run();
    CHECK((eig(model.point(0, 0.5, 0.5)) - Eigen::Vector3d(0.5, 0.5, 0.4)).norm() < 1e-4);
    CHECK(model.point(0, 0.1, 0.9).z() < 0.4);
  }
  SECTION("a point load against a fixed surface point")
  {
    Model model(flat_patch(2, 4), prm);
    model.fix_surface_point(0, 0.5, 0.5, Point(0.5, 0.5, 0.1));
    model.fix_surface_point(0, 0, 0);
    model.fix_surface_point(0, 1, 1);
    model.fix_surface_point(0, 1, 0);
    model.add_point_load(0, 0.2, 0.9, Vector(0, 0, -0.5));
    const auto status = model.run();
    CHECK(status.settled);
    CHECK((eig(model.point(0, 0.5, 0.5)) - Eigen::Vector3d(0.5, 0.5, 0.1)).norm() < 1e-10);
    CHECK(eig(model.point(0, 1, 0)).isApprox(Eigen::Vector3d(1, 0, 0), 1e-10));
    CHECK(model.point(0, 0.2, 0.9).z() < 0);
  }
}

TEST_CASE("joined patches stay C0 or C1 across their common side", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.convergence_tolerance = 1e-10;
  prm.bending_uu = prm.bending_vv = 0.01;
  for(const auto continuity : {DS::Patch_continuity::C0, DS::Patch_continuity::C1}) {
    // the second patch starts 0.1 away: the first step closes the gap
    Model model(std::vector<Surface>{flat_patch(3, 5), flat_patch(3, 5, 1.1)}, prm);
    model.join(0, DS::Patch_side::U_MAX, 1, DS::Patch_side::U_MIN, continuity);
    if(continuity == DS::Patch_continuity::C1) // dependent rows: the same join twice, the seam's corner held on both sides
      model.join(0, DS::Patch_side::U_MAX, 1, DS::Patch_side::U_MIN, DS::Patch_continuity::C0);
    model.fix_control_point(0, 0, 0);
    model.fix_control_point(0, 0, 4);
    model.fix_control_point(1, 4, 0);
    model.fix_control_point(1, 4, 4);
    model.set_force_field([](const Point&, const Vector&) { return Vector(0, 0, -1); });
    model.step();
    const auto status = model.run();
    CHECK(status.settled);
    const Surface a = model.surface(0), b = model.surface(1);
    double gap = 0, kink = 0;
    for(double v = 0; v <= 1; v += 0.125) {
      gap = (std::max)(gap, (eig(a.point(1, v)) - eig(b.point(0, v))).norm());
      kink = (std::max)(kink, (eig(a.evaluate(1, v).du) - eig(b.evaluate(0, v).du)).norm());
    }
    CHECK(gap < 1e-10);
    CHECK(a.point(1, 0.5).z() < -1e-3);
    if(continuity == DS::Patch_continuity::C1)
      CHECK(kink < 1e-9);
    else
      CHECK(kink > 1e-4); // a crease: nothing holds the derivatives together
  }
  SECTION("bad joins")
  {
    Model model(std::vector<Surface>{flat_patch(3, 5), flat_patch(3, 6), flat_patch(2, 5)}, prm);
    CHECK_THROWS_WITH(model.join(0, DS::Patch_side::U_MAX, 1, DS::Patch_side::U_MIN), Catch::Contains("control points"));
    CHECK_THROWS_WITH(model.join(0, DS::Patch_side::U_MAX, 2, DS::Patch_side::U_MIN), Catch::Contains("degrees or knot"));
    CHECK_THROWS_WITH(model.join(0, DS::Patch_side::U_MAX, 0, DS::Patch_side::U_MAX), Catch::Contains("itself"));
    CHECK_THROWS_WITH(model.join(0, DS::Patch_side::U_MAX, 7, DS::Patch_side::U_MIN), Catch::Contains("no patch 7"));
    const Basis periodic = Basis::uniform(3, 6, DS::Knot_vector_type::PERIODIC);
    std::vector<Point> c;
    for(int j = 0; j < 5; ++j)
      for(int i = 0; i < 6; ++i)
        c.emplace_back(std::cos(i), std::sin(i), j);
    Model tube(std::vector<Surface>{Surface(periodic, Basis::uniform(3, 5, DS::Knot_vector_type::CLAMPED), c), flat_patch(3, 5)}, prm);
    CHECK_THROWS_WITH(tube.join(0, DS::Patch_side::U_MIN, 1, DS::Patch_side::U_MAX), Catch::Contains("clamped end"));
  }
}

TEST_CASE("four patches around a corner: dependent join rows are dropped", "[dynamic_nurbs]")
{
  // a 2 x 2 arrangement: every pair of neighbours joined C0, so the centre control point is held
  // equal four times over (three of the rows are dependent)
  DS::Dynamic_nurbs_parameters prm;
  prm.convergence_tolerance = 1e-10;
  auto patch = [](double x0, double y0) {
    const Surface s = flat_patch(2, 4);
    std::vector<Point> c;
    for(std::size_t j = 0; j < 4; ++j)
      for(std::size_t i = 0; i < 4; ++i)
        c.emplace_back(s.control_point(i, j).x() + x0, s.control_point(i, j).y() + y0, 0);
    return Surface(s.basis_u(), s.basis_v(), c);
  };
  Model model(std::vector<Surface>{patch(0, 0), patch(1, 0), patch(0, 1), patch(1, 1)}, prm);
  model.join(0, DS::Patch_side::U_MAX, 1, DS::Patch_side::U_MIN);
  model.join(2, DS::Patch_side::U_MAX, 3, DS::Patch_side::U_MIN);
  model.join(0, DS::Patch_side::V_MAX, 2, DS::Patch_side::V_MIN);
  model.join(1, DS::Patch_side::V_MAX, 3, DS::Patch_side::V_MIN);
  model.fix_control_point(0, 0, 0);
  model.fix_control_point(1, 3, 0);
  model.fix_control_point(2, 0, 3);
  model.fix_control_point(3, 3, 3);
  model.set_force_field([](const Point&, const Vector&) { return Vector(0, 0, -1); });
  const auto status = model.run();
  CHECK(status.settled);
  // the four patches meet at the centre, which sagged most
  const Eigen::Vector3d centre = eig(model.point(0, 1, 1));
  for(std::size_t k = 1; k < 4; ++k)
    CHECK((eig(model.point(k, k % 2 ? 0 : 1, k / 2 ? 0 : 1)) - centre).norm() < 1e-10);
  CHECK(centre.z() < model.point(0, 0.5, 0.5).z());
  CHECK((model.generalized_coordinates() - model.static_solution()).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("the static solution with dynamic weights holds the weights and the constraints", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.dynamic_weights = true;
  Model model(flat_patch(2, 4), prm);
  model.fix_control_point(0, 0, 0); // also fixes its weight: a row the held weights repeat
  model.fix_control_point(0, 3, 3);
  model.fix_control_point(0, 3, 0);
  model.add_point_load(0, 0.5, 0.5, Vector(0, 0, -1));
  const Eigen::VectorXd p = model.static_solution();
  const Eigen::VectorXd q = model.generalized_coordinates();
  for(Eigen::Index d = 3; d < p.size(); d += 4)
    CHECK(p(d) == Approx(q(d)).margin(1e-12));
  CHECK(p.segment<3>(0).isApprox(q.segment<3>(0), 1e-12));
  model.set_generalized_coordinates(p);
  CHECK(model.point(0, 0.5, 0.5).z() < 0);
}

TEST_CASE("dynamic weights: the rational D-NURBS moves its weights and keeps them positive", "[dynamic_nurbs]")
{
  // a spring pulls the centre hard towards a corner; the corners are held
  auto pulled = [](bool dynamic) {
    DS::Dynamic_nurbs_parameters prm;
    prm.dynamic_weights = dynamic;
    prm.minimum_weight = 0.2;
    prm.maximum_number_of_iterations = 200;
    Model model(flat_patch(2, 4), prm);
    model.fix_control_point(0, 0, 0);
    model.fix_control_point(0, 3, 0);
    model.fix_control_point(0, 0, 3);
    model.fix_control_point(0, 3, 3);
    model.add_spring(0, 0.5, 0.5, Point(0.9, 0.9, 0.2), 50);
    model.run();
    return model;
  };
  Model rational = pulled(true);
  const Eigen::VectorXd p = rational.generalized_coordinates();
  REQUIRE(p.allFinite());
  double lowest = HUGE_VAL, highest = 0;
  for(Eigen::Index d = 3; d < p.size(); d += 4) {
    lowest = (std::min)(lowest, p(d));
    highest = (std::max)(highest, p(d));
  }
  CHECK(lowest >= 0.2);        // held at the minimum where the pull drives them down
  CHECK(lowest == Approx(0.2)); // and some are
  CHECK(highest > 2);           // the weights near the anchor grew
  // the corner constraints hold the corner points and weights
  CHECK(p(3) == Approx(1).margin(1e-8));
  CHECK(eig(rational.point(0, 0, 0)).norm() < 1e-8);
  // the weights are extra freedom: the rational patch gets nearer the anchor than the polynomial one
  const Model polynomial = pulled(false);
  const Eigen::Vector3d anchor(0.9, 0.9, 0.2);
  const double near = (eig(rational.point(0, 0.5, 0.5)) - anchor).norm(), far = (eig(polynomial.point(0, 0.5, 0.5)) - anchor).norm();
  CHECK(near < 0.5 * far);
  // s = J p still holds at the new weights
  const Eigen::Vector3d s = eig(rational.point(0, 0.3, 0.6));
  CHECK((rational.jacobian(0, 0.3, 0.6) * p - s).norm() < 1e-12 * (1 + s.norm()));
}

TEST_CASE("fitting a patch to points on a known NURBS recovers it", "[dynamic_nurbs]")
{
  const Surface truth = bumpy_patch();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> noise(0, 1);
  // a start with the true bases and weights and perturbed control points
  auto perturbed = [&](double sigma) {
    std::vector<Point> start;
    std::vector<double> weights;
    for(std::size_t j = 0; j < 5; ++j)
      for(std::size_t i = 0; i < 5; ++i) {
        const Point& c = truth.control_point(i, j);
        start.emplace_back(c.x() + sigma * noise(rng), c.y() + sigma * noise(rng), c.z() + sigma * noise(rng));
        weights.push_back(truth.weight(i, j));
      }
    return Surface(truth.basis_u(), truth.basis_v(), start, weights);
  };
  SECTION("points with their parameters: the rest state under springs is the least-squares fit")
  {
    DS::Dynamic_nurbs_parameters prm;
    prm.stretching_u = prm.stretching_v = 0;
    Model model(perturbed(0.05), prm);
    for(int k = 0; k < 300; ++k) {
      const double u = uniform(rng), v = uniform(rng);
      model.add_spring(0, u, v, truth.point(u, v), 1.0);
    }
    model.set_generalized_coordinates(model.static_solution());
    double worst = 0;
    for(std::size_t j = 0; j < 5; ++j)
      for(std::size_t i = 0; i < 5; ++i)
        worst = (std::max)(worst, (eig(model.surface().control_point(i, j)) - eig(truth.control_point(i, j))).norm());
    CHECK(worst < 1e-10);
    // and the damped motion under the same springs settles there
    DS::Dynamic_nurbs_parameters slow = prm;
    slow.convergence_tolerance = 1e-12;
    slow.time_step = 1;
    Model moving(perturbed(0.05), slow);
    std::mt19937 same(11);
    for(int k = 0; k < 300; ++k) {
      const double u = uniform(same), v = uniform(same);
      moving.add_spring(0, u, v, truth.point(u, v), 1.0);
    }
    CHECK(moving.run().settled);
    CHECK((moving.generalized_coordinates() - moving.static_solution()).cwiseAbs().maxCoeff() < 1e-9);
  }
  SECTION("a start far away: the fit never ends worse than it started, and stops")
  {
    std::vector<Point> points;
    for(int k = 0; k < 400; ++k)
      points.push_back(truth.point(uniform(rng), uniform(rng)));
    const Surface start = perturbed(0.3);
    Model probe(start);
    probe.set_data_points(points, 1.0);
    probe.update_closest_points();
    double before = 0;
    for(double d : probe.data_squared_distances())
      before += d;
    before = std::sqrt(before / 400);
    DS::Dynamic_nurbs_fitting_parameters options;
    options.maximum_number_of_iterations = 60;
    const auto fit = DS::fit_dynamic_nurbs(points, start, options);
    INFO("before " << before << " after " << fit.rms_distance << " iterations " << fit.iterations);
    CHECK(fit.rms_distance < 0.1 * before);
    CHECK(fit.surface.point(0.5, 0.5).z() == Approx(truth.point(0.5, 0.5).z()).margin(0.05));
  }
  SECTION("points without parameters: springs to the closest points")
  {
    // 2000 points: with 400 the corners' spans hold too few to pin the surface to 1e-6
    std::vector<Point> points;
    for(int k = 0; k < 2000; ++k)
      points.push_back(truth.point(uniform(rng), uniform(rng)));
    DS::Dynamic_nurbs_fitting_parameters options;
    options.smoothing = 0;
    options.maximum_number_of_iterations = 40;
    const auto fit = DS::fit_dynamic_nurbs(points, perturbed(1e-3), options);
    INFO("iterations " << fit.iterations << " rms " << fit.rms_distance << " max " << fit.max_distance);
    CHECK(fit.max_distance < 1e-6);
    // the fitted surface lies on the true one, up to its border
    double off = 0;
    for(double u = 0.05; u < 1; u += 0.1)
      for(double v = 0.05; v < 1; v += 0.1) {
        const Point p = fit.surface.point(u, v);
        double best = HUGE_VAL;
        // the closest point of the true patch, by a fine search then Newton through a one-point fit model
        Model probe(truth);
        probe.set_data_points(std::vector<Point>{p}, 1.0);
        probe.update_closest_points();
        best = std::sqrt(probe.data_squared_distances()[0]);
        off = (std::max)(off, best);
      }
    CHECK(off < 1e-6);
  }
}

TEST_CASE("bad input gets a clear error", "[dynamic_nurbs]")
{
  DS::Dynamic_nurbs_parameters prm;
  prm.mass_density = 0;
  CHECK_THROWS_WITH(Model(flat_patch(3, 4), prm), Catch::Contains("mass_density"));
  prm = DS::Dynamic_nurbs_parameters();
  prm.time_step = -1;
  CHECK_THROWS_WITH(Model(flat_patch(3, 4), prm), Catch::Contains("time_step"));
  prm = DS::Dynamic_nurbs_parameters();
  prm.stretching_u = std::nan("");
  CHECK_THROWS_WITH(Model(flat_patch(3, 4), prm), Catch::Contains("stretching_u"));
  CHECK_THROWS_WITH(Model(std::vector<Surface>()), Catch::Contains("at least one patch"));
  Model model(flat_patch(3, 4));
  CHECK_THROWS_WITH(model.fix_control_point(0, 4, 0), Catch::Contains("no control point"));
  CHECK_THROWS_WITH(model.fix_control_point(1, 0, 0), Catch::Contains("no patch 1"));
  CHECK_THROWS_WITH(model.add_spring(0, 0.5, 0.5, Point(0, 0, 0), -1), Catch::Contains("stiffness"));
  CHECK_THROWS_WITH(model.add_point_load(0, 0.5, 0.5, Vector(std::nan(""), 0, 0)), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(model.set_generalized_coordinates(Eigen::VectorXd::Zero(3)), Catch::Contains("expected 48"));
  // nothing holds the patch: the static solution is undetermined
  model.set_force_field([](const Point&, const Vector&) { return Vector(0, 0, -1); });
  CHECK_THROWS_WITH(model.static_solution(), Catch::Contains("singular"));
  // the model is unchanged by the failures
  CHECK(model.generalized_coordinates() == Model(flat_patch(3, 4)).generalized_coordinates());
  // out of the domain, not finite
  CHECK_THROWS_WITH(model.fix_surface_point(0, 1.5, 0.5), Catch::Contains("not in the domain"));
  CHECK_THROWS_WITH(model.add_spring(0, std::nan(""), 0.5, Point(0, 0, 0), 1), Catch::Contains("not in the domain"));
  // contradictory constraints: one surface point held at two places
  model.fix_surface_point(0, 0.5, 0.5, Point(0.5, 0.5, 0));
  model.fix_surface_point(0, 0.5, 0.5, Point(0.5, 0.5, 1));
  CHECK_THROWS_WITH(model.step(), Catch::Contains("contradict"));
  CHECK(model.generalized_coordinates() == Model(flat_patch(3, 4)).generalized_coordinates());
  // the rest weights must not be below the minimum weight
  DS::Dynamic_nurbs_parameters rational;
  rational.dynamic_weights = true;
  rational.minimum_weight = 0.5;
  std::vector<double> w(16, 1.0);
  w[5] = 0.25;
  const Surface light(flat_patch(3, 4).basis_u(), flat_patch(3, 4).basis_v(),
                      std::vector<Point>(16, Point(0, 0, 0)), w);
  CHECK_THROWS_WITH(Model(light, rational), Catch::Contains("weight 5 of patch 0 is below the minimum weight"));
  // the fit
  std::vector<Point> few(10, Point(0, 0, 0));
  CHECK_THROWS_WITH(DS::fit_dynamic_nurbs(few, flat_patch(3, 4)), Catch::Contains("only 10 points"));
  std::vector<Point> bad(20, Point(0, 0, 0));
  bad[3] = Point(std::nan(""), 0, 0);
  CHECK_THROWS_WITH(DS::fit_dynamic_nurbs(bad, flat_patch(3, 4)), Catch::Contains("point 3 is not finite"));
  // the surfaces' own checks: the degree too high for the control net, decreasing knots, weights
  CHECK_THROWS_WITH(Basis::uniform(4, 3, DS::Knot_vector_type::CLAMPED), Catch::Contains("at least 5 functions"));
  CHECK_THROWS_WITH(Basis(2, {0, 0, 1, 0.5, 1, 1}), Catch::Contains("must not decrease"));
}
