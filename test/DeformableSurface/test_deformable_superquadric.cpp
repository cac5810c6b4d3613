#include <DeformableSurface/deformable_superquadric.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using SQ = DS::Superquadric_3<K>;
using Model = DS::Deformable_superquadric_3<K>;

namespace {
constexpr double pi = 3.14159265358979323846;

template <class V>
double length(const V& v)
{
  return std::sqrt(CGAL::to_double(v.squared_length()));
}
Eigen::Vector3d eig(const Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

std::array<double, 4> quaternion(double angle, Eigen::Vector3d axis)
{
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis.normalized()));
  return {{q.w(), q.x(), q.y(), q.z()}};
}

// a posed, tapered and bent superquadric with e1 = 0.5, e2 = 0.8
DS::Superquadric_parameters deformed_parameters()
{
  DS::Superquadric_parameters p;
  p.a = 1.2;
  p.a1 = 1;
  p.a2 = 0.6;
  p.a3 = 1.5;
  p.e1 = 0.5;
  p.e2 = 0.8;
  p.t1 = 0.3;
  p.t2 = -0.2;
  p.b = 0.25;
  p.center = {{1, -2, 0.5}};
  p.rotation = {{0.9, 0.2, -0.3, 0.25}}; // normalized by Superquadric_3
  return p;
}

// points at random parameters (seeded)
template <class S>
std::vector<Point> sample(const S& s, std::size_t n, unsigned seed = 7)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-pi, pi), V(-pi / 2, pi / 2);
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i) {
    const double u = U(rng), v = V(rng);
    const auto p = s.point(u, v);
    out.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return out;
}

// the volume enclosed by a closed triangle mesh
double mesh_volume(const Mesh& m)
{
  double v = 0;
  for(auto f : faces(m)) {
    std::vector<Eigen::Vector3d> p;
    for(auto w : vertices_around_face(halfedge(f, m), m))
      p.emplace_back(m.point(w).x(), m.point(w).y(), m.point(w).z());
    v += p[0].dot(p[1].cross(p[2])) / 6;
  }
  return v;
}

Eigen::Matrix3d rotation_of(const std::array<double, 4>& q)
{
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// points uniformly (by area) on the surface of the box [-h, h] posed by (R, c)
std::vector<Point> box_points(const Eigen::Vector3d& h, const Eigen::Matrix3d& R, const Eigen::Vector3d& c, std::size_t n)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1), A(0, 1);
  const double area[3] = {h.y() * h.z(), h.x() * h.z(), h.x() * h.y()}; // the faces normal to x, y, z
  const double total = area[0] + area[1] + area[2];
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i) {
    const double pick = A(rng) * total;
    const int axis = pick < area[0] ? 0 : (pick < area[0] + area[1] ? 1 : 2);
    Eigen::Vector3d x(U(rng) * h.x(), U(rng) * h.y(), U(rng) * h.z());
    x[axis] = (A(rng) < 0.5 ? -1 : 1) * h[axis];
    const Eigen::Vector3d y = R * x + c;
    out.emplace_back(y.x(), y.y(), y.z());
  }
  return out;
}

// points uniformly (by area) on a closed cylinder of radius r, half height h, axis R e_z, centre c
std::vector<Point> cylinder_points(double r, double h, const Eigen::Matrix3d& R, const Eigen::Vector3d& c, std::size_t n)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> A(0, 1);
  const double side = 2 * pi * r * 2 * h, cap = pi * r * r;
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i) {
    const double t = 2 * pi * A(rng);
    Eigen::Vector3d x;
    if(A(rng) * (side + 2 * cap) < side) {
      x = Eigen::Vector3d(r * std::cos(t), r * std::sin(t), h * (2 * A(rng) - 1));
    } else {
      const double rho = r * std::sqrt(A(rng));
      x = Eigen::Vector3d(rho * std::cos(t), rho * std::sin(t), A(rng) < 0.5 ? -h : h);
    }
    const Eigen::Vector3d y = R * x + c;
    out.emplace_back(y.x(), y.y(), y.z());
  }
  return out;
}
} // namespace

TEMPLATE_TEST_CASE("Superquadric_3: the implicit function, the normal and its gradient", "[deformable_superquadric]", K,
                   CGAL::Simple_cartesian<double>)
{
  using P = typename TestType::Point_3;
  using S = DS::Superquadric_3<TestType>;
  const S s(deformed_parameters());
  CHECK(std::abs(s.rotation()[0] * s.rotation()[0] + s.rotation()[1] * s.rotation()[1] + s.rotation()[2] * s.rotation()[2] +
                 s.rotation()[3] * s.rotation()[3] - 1) < 1e-14);
  CHECK(s.inside_outside_function(s.center()) == Approx(0).margin(1e-12));
  std::size_t checked_normals = 0;
  for(double u : {-2.9, -2.5, -1.0, -0.3, 0.4, 1.3, 2.2, 2.9})
    for(double v : {-1.3, -1.2, -0.5, 0.3, 1.0, 1.4}) {
      const P p = s.point(u, v);
      // F = 1 on the surface, < 1 inside, > 1 outside (across the outward normal)
      CHECK(s.inside_outside_function(p) == Approx(1).epsilon(1e-9));
      const auto n = s.normal(u, v);
      REQUIRE(length(n) == Approx(1).epsilon(1e-12));
      CHECK(s.inside_outside_function(p - 1e-3 * n) < 1 - 1e-5);
      CHECK(s.inside_outside_function(p + 1e-3 * n) > 1 + 1e-5);
      // the normal against central differences of the parametrization
      const double h = 1e-6;
      const auto pu = s.point(u + h, v) - s.point(u - h, v), pv = s.point(u, v + h) - s.point(u, v - h);
      const auto m = CGAL::cross_product(pu, pv);
      CHECK(CGAL::to_double(m * n) / length(m) > 1 - 1e-6);
      ++checked_normals;
      // the gradient of F: along the normal on the surface, and against central differences off it
      const auto g = s.inside_outside_gradient(p);
      CHECK(CGAL::to_double(g * n) / length(g) > 1 - 1e-9);
      const P q = p + 0.1 * n;
      const auto gq = s.inside_outside_gradient(q);
      for(int k = 0; k < 3; ++k) {
        const double d[3] = {k == 0 ? h : 0, k == 1 ? h : 0, k == 2 ? h : 0};
        const typename TestType::Vector_3 e(d[0], d[1], d[2]);
        const double fd = (s.inside_outside_function(q + e) - s.inside_outside_function(q - e)) / (2 * h);
        CHECK(CGAL::to_double(gq[k]) == Approx(fd).epsilon(1e-5).margin(1e-6 * length(gq)));
      }
    }
  CHECK(checked_normals == 48);
  // the model frame: the centre goes to the origin, a surface point to F = 1 of the superellipsoid
  CHECK(length(s.to_model_frame(s.center()) - CGAL::ORIGIN) == Approx(0).margin(1e-12));

  // e1 = e2 = 1 without deformation is the ellipsoid x^2/A1^2 + y^2/A2^2 + z^2/A3^2 (a quadric)
  DS::Superquadric_parameters ep;
  ep.a = 2;
  ep.a1 = 0.5;
  ep.a2 = 0.75;
  ep.a3 = 1.5; // semi-axes 1, 1.5, 3
  const S e(ep);
  CHECK(e.is_ellipsoid());
  CHECK_FALSE(s.is_ellipsoid());
  for(const P& x : {P(0.3, -0.2, 1.1), P(1, 1, 1), P(-0.7, 0.1, 0)})
    CHECK(e.inside_outside_function(x) ==
          Approx(x.x() * x.x() + x.y() * x.y() / 2.25 + x.z() * x.z() / 9).epsilon(1e-12));
  CHECK(length(e.point(0.7, 0.4) - P(std::cos(0.4) * std::cos(0.7), 1.5 * std::cos(0.4) * std::sin(0.7), 3 * std::sin(0.4))) ==
        Approx(0).margin(1e-12));
  // the poles are single points
  CHECK(length(s.point(0.3, pi / 2) - s.point(-2, pi / 2)) == 0);
  CHECK(length(s.point(0.3, -pi / 2) - s.point(2.5, -pi / 2)) == 0);
}

TEST_CASE("Superquadric_3: the tessellation is closed and has the volume", "[deformable_superquadric]")
{
  // the ellipsoid: 4/3 pi abc (the inscribed mesh is a little smaller)
  DS::Superquadric_parameters ep;
  ep.a = 1;
  ep.a1 = 1.5;
  ep.a2 = 1;
  ep.a3 = 0.7;
  ep.center = {{3, -1, 2}};
  ep.rotation = quaternion(1.1, Eigen::Vector3d(1, 2, -0.5));
  const SQ e(ep);
  Mesh m;
  const std::size_t faces = e.tessellate(m, 128, 64);
  CHECK(faces == 2 * 128 * 64 - 2 * 128);
  CHECK(CGAL::is_closed(m));
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(num_vertices(m) == 128 * 63 + 2);
  const double exact = 4.0 / 3.0 * pi * 1.5 * 1 * 0.7;
  CHECK(e.volume() == Approx(exact).epsilon(1e-12));
  CHECK(mesh_volume(m) < exact);
  CHECK(mesh_volume(m) > exact * (1 - 2e-3));

  // squareness 0.5, 0.8, tapered and bent: the Beta-function volume
  const SQ s(deformed_parameters());
  Mesh ms;
  s.tessellate(ms, 512, 256);
  CHECK(CGAL::is_closed(ms));
  CHECK(mesh_volume(ms) == Approx(s.volume()).epsilon(5e-3));
  // a near box: the volume tends to 8 A1 A2 A3
  DS::Superquadric_parameters bp;
  bp.e1 = bp.e2 = 0.05;
  CHECK(SQ(bp).volume() == Approx(8).epsilon(0.05));
  CHECK(SQ(bp).volume() < 8);
}

TEST_CASE("Deformable_superquadric_3: the Jacobian, the generalized force, the mesh", "[deformable_superquadric]")
{
  const SQ s(deformed_parameters());
  Model model(s);
  const double u = 0.7, v = -0.4, h = 1e-6;
  const Model::Global_jacobian L = model.global_jacobian(u, v);
  auto point_of = [&](const DS::Superquadric_parameters& p) { return SQ(p).point(u, v); };
  const DS::Superquadric_parameters p0 = model.global_parameters(); // a renormalized: a1 a2 a3 = 1
  for(int k = 0; k < 15; ++k) {
    DS::Superquadric_parameters pp = p0, pm = p0;
    if(k < 3) {
      pp.center[std::size_t(k)] += h;
      pm.center[std::size_t(k)] -= h;
    } else if(k < 6) {
      const Eigen::Quaterniond q(p0.rotation[0], p0.rotation[1], p0.rotation[2], p0.rotation[3]);
      const Eigen::Quaterniond qp = Eigen::Quaterniond(Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k - 3))) * q;
      const Eigen::Quaterniond qm = Eigen::Quaterniond(Eigen::AngleAxisd(-h, Eigen::Vector3d::Unit(k - 3))) * q;
      pp.rotation = {{qp.w(), qp.x(), qp.y(), qp.z()}};
      pm.rotation = {{qm.w(), qm.x(), qm.y(), qm.z()}};
    } else {
      double* fields[9] = {&pp.a, &pp.a1, &pp.a2, &pp.a3, &pp.e1, &pp.e2, &pp.t1, &pp.t2, &pp.b};
      double* fieldm[9] = {&pm.a, &pm.a1, &pm.a2, &pm.a3, &pm.e1, &pm.e2, &pm.t1, &pm.t2, &pm.b};
      *fields[k - 6] += h;
      *fieldm[k - 6] -= h;
    }
    const Eigen::Vector3d fd = eig(point_of(pp) - point_of(pm)) / (2 * h);
    INFO("degree of freedom " << k);
    CHECK((L.col(k) - fd).norm() <= 1e-5 * (1 + fd.norm()));
  }
  // points of the model itself: no distance, no force
  const std::vector<Point> on = sample(s, 400);
  model.set_data(on);
  CHECK(model.rms_distance() < 1e-9);
  CHECK(model.generalized_force().norm() < 1e-9);
  // the same points lifted along z: the force pulls the model up
  std::vector<Point> lifted;
  for(const Point& p : on)
    lifted.push_back(p + Vector(0, 0, 0.05));
  model.set_data(lifted);
  const Eigen::VectorXd f = model.generalized_force();
  CHECK(f.size() == 15);
  CHECK(f[2] > 0.01);
  CHECK(std::abs(f[0]) < f[2]);
  // one step lowers the energy; a run finds the lift
  const double before = model.energy();
  const DS::Deformable_superquadric_step st = model.step();
  CHECK(st.accepted);
  CHECK(st.energy < before);
  const DS::Deformable_superquadric_run run = model.run(50);
  CHECK(run.converged);
  CHECK(run.rms_distance < 1e-6);
  CHECK(model.global_parameters().center[2] == Approx(0.55).epsilon(1e-6));
  // the local displacements: 3 per node, and the mesh is the closed grid of the nodes
  model.set_local_deformation(true);
  CHECK(model.generalized_force().size() == Eigen::Index(15 + 3 * model.number_of_nodes()));
  CHECK(model.number_of_nodes() == 32 * 15 + 2);
  Mesh m;
  model.mesh(m);
  CHECK(CGAL::is_closed(m));
  CHECK(num_vertices(m) == model.number_of_nodes());
}

TEST_CASE("fit_deformable_superquadric: recovers a posed superquadric", "[deformable_superquadric]")
{
  DS::Superquadric_parameters truth;
  truth.a = 1;
  truth.a1 = 1.2;
  truth.a2 = 0.8;
  truth.a3 = 1.6;
  truth.e1 = 0.5;
  truth.e2 = 0.8;
  truth.center = {{0.5, -1, 2}};
  truth.rotation = quaternion(0.7, Eigen::Vector3d(0.3, -0.5, 0.8));
  const SQ t(truth);
  const std::vector<Point> points = sample(t, 1500);
  const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(points);
  const SQ& f = fit.superquadric;
  const auto& fp = f.parameters();
  INFO("e1 " << fp.e1 << " e2 " << fp.e2 << " sizes " << f.semi_axis(0) << ' ' << f.semi_axis(1) << ' ' << f.semi_axis(2)
             << " t " << fp.t1 << ' ' << fp.t2 << " b " << fp.b << " rms " << fit.rms_distance << " steps " << fit.iterations);
  CHECK(fit.converged);
  CHECK(fit.rms_distance < 1e-4);
  CHECK(fp.e1 == Approx(0.5).epsilon(0.01));
  CHECK(fp.e2 == Approx(0.8).epsilon(0.01));
  // the z axis is the axis of e1; x and y may swap (the cross-section is symmetric under x <-> y)
  CHECK(std::abs(eig(f.axis(2)).dot(eig(t.axis(2)))) > std::cos(0.5 * pi / 180));
  const bool same = std::abs(eig(f.axis(0)).dot(eig(t.axis(0)))) > std::abs(eig(f.axis(0)).dot(eig(t.axis(1))));
  CHECK(std::abs(eig(f.axis(same ? 0 : 1)).dot(eig(t.axis(0)))) > std::cos(0.5 * pi / 180));
  CHECK(f.semi_axis(same ? 0 : 1) == Approx(t.semi_axis(0)).epsilon(0.01));
  CHECK(f.semi_axis(same ? 1 : 0) == Approx(t.semi_axis(1)).epsilon(0.01));
  CHECK(f.semi_axis(2) == Approx(t.semi_axis(2)).epsilon(0.01));
  CHECK(length(f.center() - t.center()) < 0.01 * t.semi_axis(1));
  CHECK(std::abs(fp.t1) < 0.01);
  CHECK(std::abs(fp.t2) < 0.01);
  CHECK(std::abs(fp.b) < 0.01);
}

TEST_CASE("fit_deformable_superquadric: a box is square, a cylinder square along its axis only", "[deformable_superquadric]")
{
  const Eigen::Matrix3d R = rotation_of(quaternion(0.5, Eigen::Vector3d(1, 1, 0)));
  const Eigen::Vector3d c(1, 2, -1);
  {
    const std::vector<Point> points = box_points(Eigen::Vector3d(1, 0.7, 0.45), R, c, 1500);
    const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(points);
    const auto& p = fit.superquadric.parameters();
    INFO("box: e1 " << p.e1 << " e2 " << p.e2 << " rms " << fit.rms_distance << " steps " << fit.iterations);
    CHECK(p.e1 < 0.3);
    CHECK(p.e2 < 0.3);
    std::vector<double> sizes = {fit.superquadric.semi_axis(0), fit.superquadric.semi_axis(1), fit.superquadric.semi_axis(2)};
    std::sort(sizes.begin(), sizes.end());
    CHECK(sizes[0] == Approx(0.45).epsilon(0.05));
    CHECK(sizes[1] == Approx(0.7).epsilon(0.05));
    CHECK(sizes[2] == Approx(1).epsilon(0.05));
    CHECK(fit.rms_distance < 0.02);
  }
  {
    const std::vector<Point> points = cylinder_points(0.5, 0.9, R, c, 1500);
    const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(points);
    const auto& p = fit.superquadric.parameters();
    INFO("cylinder: e1 " << p.e1 << " e2 " << p.e2 << " rms " << fit.rms_distance << " steps " << fit.iterations);
    CHECK(p.e1 < 0.3);
    CHECK(p.e2 == Approx(1).margin(0.1));
    CHECK(std::abs(eig(fit.superquadric.axis(2)).dot(R.col(2))) > 0.999);
    CHECK(fit.superquadric.semi_axis(2) == Approx(0.9).epsilon(0.05));
    CHECK(fit.superquadric.semi_axis(0) == Approx(0.5).epsilon(0.05));
    CHECK(fit.superquadric.semi_axis(1) == Approx(0.5).epsilon(0.05));
  }
}

TEST_CASE("fit_deformable_superquadric: the local displacements fit a bump", "[deformable_superquadric]")
{
  // a unit sphere with a bump of height 0.3 around +x
  std::vector<Point> points;
  const std::size_t n = 1500;
  for(std::size_t i = 0; i < n; ++i) {
    const double z = 1 - (2 * double(i) + 1) / double(n), r = std::sqrt(1 - z * z), phi = double(i) * pi * (3 - std::sqrt(5.0));
    const Eigen::Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    const double angle = std::acos(std::clamp(d.x(), -1.0, 1.0));
    const Eigen::Vector3d x = (1 + 0.3 * std::exp(-angle * angle / (2 * 0.3 * 0.3))) * d;
    points.emplace_back(x.x(), x.y(), x.z());
  }
  DS::Superquadric_fit_parameters prm;
  const DS::Superquadric_fit<K> global = DS::fit_deformable_superquadric(points, prm);
  prm.local_deformation = true;
  const DS::Superquadric_fit<K> local = DS::fit_deformable_superquadric(points, prm);
  INFO("global rms " << global.rms_distance << ", local rms " << local.rms_distance << " after " << local.local_iterations);
  CHECK(local.global_rms_distance == Approx(global.rms_distance).epsilon(1e-6));
  CHECK(local.local_iterations > 0);
  CHECK(local.rms_distance < 0.5 * global.rms_distance);
  CHECK(local.max_distance < global.max_distance);
  Mesh m;
  local.model.mesh(m);
  CHECK(CGAL::is_closed(m));
  CHECK(num_vertices(m) == local.model.number_of_nodes());
}

TEST_CASE("fit_deformable_superquadric and Superquadric_3: bad input", "[deformable_superquadric]")
{
  auto message = [](auto&& f) {
    try {
      f();
    } catch(const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const SQ unit;
  std::vector<Point> few = sample(unit, 5);
  CHECK(message([&] { DS::fit_deformable_superquadric(few); }) ==
        "fit_deformable_superquadric: at least 10 points are needed (got 5)");
  std::vector<Point> bad = sample(unit, 50);
  bad[3] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  CHECK(message([&] { DS::fit_deformable_superquadric(bad); }) ==
        "fit_deformable_superquadric: point 3 has a coordinate that is not finite");
  std::vector<Point> plane, line;
  for(int i = 0; i < 40; ++i) {
    plane.emplace_back(std::cos(i), std::sin(2 * i), 0.5 * std::cos(i) - std::sin(2 * i));
    line.emplace_back(i, 2 * i, -i);
  }
  CHECK(message([&] { DS::fit_deformable_superquadric(plane); }) ==
        "fit_deformable_superquadric: the points are all on a plane: their extent across it is at most 1e-9 times their "
        "extent along it");
  CHECK(message([&] { DS::fit_deformable_superquadric(line); }) ==
        "fit_deformable_superquadric: the points are all on a line (or all equal): their extent across it is at most 1e-9 "
        "times their extent along it");
  // a slab 1e-10 thick and 1 wide is a plane; 1e-7 thick, it is a (thin) volume
  std::vector<Point> slab = sample(unit, 200);
  for(Point& q : slab)
    q = Point(q.x(), q.y(), 1e-10 * q.z());
  CHECK(message([&] { DS::fit_deformable_superquadric(slab); }).find("all on a plane") != std::string::npos);
  for(Point& q : slab)
    q = Point(q.x(), q.y(), 1e3 * q.z());
  DS::Superquadric_fit_parameters quick;
  quick.number_of_iterations = 5;
  CHECK(message([&] { DS::fit_deformable_superquadric(slab, quick); }) == "no exception");
  DS::Superquadric_fit_parameters none;
  none.number_of_iterations = 0;
  CHECK(message([&] { DS::fit_deformable_superquadric(sample(unit, 50), none); }) ==
        "fit_deformable_superquadric: parameter 'number_of_iterations' must be at least 1");

  DS::Superquadric_parameters p;
  p.e1 = 0.01;
  CHECK(message([&] { SQ s(p); }) == "Superquadric_3: parameter 'e1' must be in [0.05, 4] (got 0.010000)");
  p = DS::Superquadric_parameters();
  p.a2 = -1;
  CHECK(message([&] { SQ s(p); }) == "Superquadric_3: parameter 'a2' must be a positive finite number (got -1)");
  p = DS::Superquadric_parameters();
  p.t1 = 1;
  CHECK(message([&] { SQ s(p); }) == "Superquadric_3: parameter 't1' must be in (-1, 1) (got 1.000000)");
  p = DS::Superquadric_parameters();
  p.rotation = {{0, 0, 0, 0}};
  CHECK(message([&] { SQ s(p); }) == "Superquadric_3: parameter 'rotation' must be a non-null quaternion");
  p = DS::Superquadric_parameters();
  p.center[1] = std::numeric_limits<double>::infinity();
  CHECK(message([&] { SQ s(p); }) == "Superquadric_3: parameter 'center' must be finite");

  DS::Deformable_superquadric_parameters dp;
  dp.resolution_u = 2;
  CHECK(message([&] { Model m(unit, dp); }) == "Deformable_superquadric_3: parameter 'resolution_u' must be at least 3");
  dp = DS::Deformable_superquadric_parameters();
  dp.minimum_squareness = 0.01;
  CHECK(message([&] { Model m(unit, dp); }).find("'minimum_squareness'") != std::string::npos);
  Model empty(unit);
  CHECK(message([&] { empty.step(); }) == "Deformable_superquadric_3::step: there is no data (call set_data())");
  CHECK(message([&] { empty.set_data(bad); }) == "Deformable_superquadric_3::set_data: point 3 has a coordinate that is not finite");
}

namespace {
// the fit of 800 points of a posed, tapered and bent superquadric, all coordinates times `scale`
DS::Superquadric_fit<K> scaled_fit(double scale)
{
  DS::Superquadric_parameters p;
  p.a1 = 1.5;
  p.a2 = 1;
  p.a3 = 0.6;
  p.e1 = 0.3;
  p.e2 = 0.6;
  p.t1 = 0.2;
  p.b = 0.1;
  p.center = {{0.3, -0.2, 0.1}};
  p.rotation = quaternion(0.6, Eigen::Vector3d(1, -2, 0.5));
  std::vector<Point> points;
  for(const Point& q : sample(SQ(p), 800, 1))
    points.emplace_back(scale * q.x(), scale * q.y(), scale * q.z());
  return DS::fit_deformable_superquadric(points);
}
} // namespace

TEST_CASE("fit_deformable_superquadric: the fit does not depend on the scale of the data", "[deformable_superquadric]")
{
  const DS::Superquadric_fit<K> unit = scaled_fit(1);
  const auto& p1 = unit.superquadric.parameters();
  INFO("scale 1: e1 " << p1.e1 << " e2 " << p1.e2 << " t " << p1.t1 << ' ' << p1.t2 << " b " << p1.b << " rms "
                      << unit.rms_distance << " steps " << unit.iterations);
  CHECK(unit.converged);
  CHECK(p1.e1 == Approx(0.3).epsilon(0.05));
  CHECK(p1.e2 == Approx(0.6).epsilon(0.05));
  for(double scale : {1e-6, 1e6}) {
    const DS::Superquadric_fit<K> fit = scaled_fit(scale);
    const auto& p = fit.superquadric.parameters();
    INFO("scale " << scale << ": e1 " << p.e1 << " e2 " << p.e2 << " t " << p.t1 << ' ' << p.t2 << " b " << p.b
                  << " rms / scale " << fit.rms_distance / scale << " steps " << fit.iterations);
    CHECK(fit.converged);
    CHECK(p.e1 == Approx(p1.e1).epsilon(0.01));
    CHECK(p.e2 == Approx(p1.e2).epsilon(0.01));
    // the tapering and the bending: 1% of the largest of them (one of the tapers may be near 0)
    const double tol = 0.01 * (std::max)({std::abs(p1.t1), std::abs(p1.t2), std::abs(p1.b)});
    CHECK(p.t1 == Approx(p1.t1).margin(tol));
    CHECK(p.t2 == Approx(p1.t2).margin(tol));
    CHECK(p.b == Approx(p1.b).margin(tol));
    CHECK(fit.superquadric.semi_axis(2) / scale == Approx(unit.superquadric.semi_axis(2)).epsilon(0.01));
    CHECK(fit.rms_distance / scale < 1.5 * unit.rms_distance + 1e-9);
    CHECK(fit.rms_distance / scale > unit.rms_distance / 1.5 - 1e-9);
  }
}

TEST_CASE("Superquadric_3: the gradient is finite near the axis and beyond the apex of a tapering",
          "[deformable_superquadric]")
{
  // near the axis: (|X|^(2/e2) + |Y|^(2/e2)) underflows, its power e2/e1 - 1 overflows
  DS::Superquadric_parameters p;
  p.e1 = 2;
  p.e2 = 0.05;
  const SQ s(p);
  const Vector g = s.inside_outside_gradient(Point(1e-8, 5e-9, 0));
  INFO("gradient " << g);
  REQUIRE(std::isfinite(g.x()));
  REQUIRE(std::isfinite(g.y()));
  REQUIRE(std::isfinite(g.z()));
  // F = (|x|^40 + |y|^40)^(1/40) + z = |x| (1 + 2^-40)^(1/40) here: dF/dx = 1, dF/dy ~ 0
  CHECK(g.x() == Approx(1).epsilon(1e-9));
  CHECK(std::abs(g.y()) < 1e-9);
  CHECK(g.z() == 0);
  // every squareness, points near the axis and far from it: F and its gradient finite
  std::size_t bad = 0, tried = 0;
  for(double e1 : {0.05, 0.1, 0.5, 1.0, 2.0, 4.0})
    for(double e2 : {0.05, 0.1, 0.5, 1.0, 2.0, 4.0}) {
      DS::Superquadric_parameters q;
      q.e1 = e1;
      q.e2 = e2;
      const SQ t(q);
      for(double x : {1e-300, 1e-200, 1e-20, 1e-8, 0.3, 1.0, 3.0})
        for(double z : {0.0, 1e-300, 1e-12, 0.5, 1.0, 3.0}) {
          ++tried;
          const Vector gq = t.inside_outside_gradient(Point(x, 0.5 * x, z));
          const double F = t.inside_outside_function(Point(x, 0.5 * x, z));
          if(!(std::isfinite(F) && std::isfinite(gq.x()) && std::isfinite(gq.y()) && std::isfinite(gq.z())))
            ++bad;
        }
    }
  CHECK(tried == 36 * 42);
  CHECK(bad == 0);
  // beyond the apex of a tapering (1 + t1 z / A3 <= 0), where the inverse tapering is clamped:
  // the gradient is the one of the clamped F (central differences)
  DS::Superquadric_parameters tp;
  tp.t1 = 0.9;
  tp.t2 = -0.5;
  tp.b = 0.3;
  const SQ tapered(tp);
  for(const Point& q : {Point(0.3, 0.2, -1.2), Point(-0.4, 0.1, -1.5), Point(0.2, -0.3, 0.7)}) {
    const Vector gq = tapered.inside_outside_gradient(q);
    INFO("at " << q << ": gradient " << gq);
    REQUIRE((std::isfinite(gq.x()) && std::isfinite(gq.y()) && std::isfinite(gq.z())));
    for(int k = 0; k < 3; ++k) {
      const double h = 1e-7;
      const Vector e(k == 0 ? h : 0, k == 1 ? h : 0, k == 2 ? h : 0);
      const double fd = (tapered.inside_outside_function(q + e) - tapered.inside_outside_function(q - e)) / (2 * h);
      CHECK(gq[k] == Approx(fd).epsilon(1e-5).margin(1e-7 * length(gq)));
    }
  }
}

TEST_CASE("fit_deformable_superquadric: a raised maximum squareness fits a pinched shape", "[deformable_superquadric]")
{
  DS::Superquadric_parameters truth;
  truth.a1 = 1.2;
  truth.a2 = 0.9;
  truth.a3 = 1 / (1.2 * 0.9);
  truth.e1 = 2.5;
  truth.e2 = 1;
  truth.center = {{0.2, 0.1, -0.3}};
  truth.rotation = quaternion(0.4, Eigen::Vector3d(0.2, 1, -0.3));
  const std::vector<Point> points = sample(SQ(truth), 1500);
  // the default range stops at 2
  DS::Superquadric_fit_parameters prm;
  prm.tapering = prm.bending = false;
  const DS::Superquadric_fit<K> capped = DS::fit_deformable_superquadric(points, prm);
  CHECK(capped.superquadric.parameters().e1 <= 2);
  CHECK(capped.superquadric.parameters().e2 <= 2);
  prm.maximum_squareness = 3.5;
  const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(points, prm);
  const auto& fp = fit.superquadric.parameters();
  INFO("capped: e1 " << capped.superquadric.parameters().e1 << " rms " << capped.rms_distance << "; raised: e1 " << fp.e1
                     << " e2 " << fp.e2 << " rms " << fit.rms_distance << " steps " << fit.iterations);
  CHECK(fp.e1 > 2);
  CHECK(fp.e1 == Approx(2.5).epsilon(0.02));
  CHECK(fp.e2 == Approx(1).epsilon(0.02));
  CHECK(fit.rms_distance < 0.5 * capped.rms_distance);
  // the fit parameters are those of the model
  CHECK(fit.model.parameters().maximum_squareness == 3.5);
  CHECK_FALSE(fit.model.parameters().tapering);
}
