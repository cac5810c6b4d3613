#include <DeformableSurface/oriented_particles.h>

#include <DeformableSurface/implicit_field_3.h>

#include "test_helpers.h"
#include "test_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;
using K = Epick;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using System = DS::Oriented_particle_system_3<K, CGAL::Sequential_tag>;
using Parallel_system = DS::Oriented_particle_system_3<K, CGAL::Parallel_tag>;

namespace {

constexpr double pi = 3.14159265358979323846;

double angle_degrees(const Vector& a, const Vector& b)
{
  const double c = CGAL::to_double(a * b) / std::sqrt(CGAL::to_double(a.squared_length() * b.squared_length()));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / pi;
}

// the distance from each particle to its nearest other particle
template <class S>
std::vector<double> nearest_distances(const S& s)
{
  std::vector<double> out;
  for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t j = 0; j < s.number_of_particles(); ++j)
      if(j != i)
        best = (std::min)(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(s.position(i), s.position(j)))));
    out.push_back(best);
  }
  return out;
}

double coefficient_of_variation(const std::vector<double>& x)
{
  double mean = 0, var = 0;
  for(double v : x)
    mean += v;
  mean /= double(x.size());
  for(double v : x)
    var += (v - mean) * (v - mean);
  var /= double(x.size());
  return std::sqrt(var) / mean;
}

// a sheet of particles on a hexagonal lattice in the plane z = 0, normals +z
template <class S>
void add_hex_sheet(S& s, int nx, int ny, double h, double x0 = 0, double y0 = 0, double z0 = 0)
{
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
      s.add_particle(Point(x0 + h * (i + 0.5 * (j % 2)), y0 + h * std::sqrt(3.0) / 2 * j, z0), Vector(0, 0, 1));
}

DS::Oriented_particle_parameters parameters_with_spacing(double h)
{
  DS::Oriented_particle_parameters p;
  p.potential = DS::Lennard_jones_potential::from_minimum(h, 1);
  return p;
}

std::vector<Point> sampled_disc(double R, double spacing)
{
  std::vector<Point> out;
  for(double y = -R; y <= R; y += spacing)
    for(double x = -R; x <= R; x += spacing)
      if(x * x + y * y <= R * R)
        out.emplace_back(x, y, 0);
  return out;
}

} // namespace

TEST_CASE("Lennard-Jones potential: minimum, depth, derivative", "[oriented_particles]")
{
  const DS::Lennard_jones_potential lj(2.0, 3.0, 12, 6);
  const double r0 = std::pow(12 * 3.0 / (6 * 2.0), 1.0 / 6);
  CHECK(lj.minimum_distance() == Approx(r0).epsilon(1e-12));
  CHECK(lj.derivative(r0) == Approx(0).margin(1e-9));
  CHECK(lj.second_derivative(r0) > 0);
  const double e = 1e-6;
  for(double r : {0.8, 1.0, 1.3, 2.0})
    CHECK(lj.derivative(r) == Approx((lj(r + e) - lj(r - e)) / (2 * e)).epsilon(1e-6));
  const auto m = DS::Lennard_jones_potential::from_minimum(0.5, 2.0, 8, 4);
  CHECK(m.minimum_distance() == Approx(0.5).epsilon(1e-12));
  CHECK(m.depth() == Approx(2.0).epsilon(1e-12));
  CHECK(m(0.5) < m(0.45));
  CHECK(m(0.5) < m(0.6));
}

TEST_CASE("Two particles settle at the Lennard-Jones minimum distance", "[oriented_particles]")
{
  for(double start : {0.8, 1.3}) {
    System s(parameters_with_spacing(1.0));
    s.add_particle(Point(0, 0, 0), Vector(0, 0, 1));
    s.add_particle(Point(start, 0, 0), Vector(0, 0, 1));
    const auto run = s.run(5000);
    CHECK(run.converged);
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(s.position(0), s.position(1))));
    CHECK(d == Approx(1.0).epsilon(1e-3));
    CHECK(run.potential_energy == Approx(-1.0).epsilon(1e-3));
  }
}

TEST_CASE("Co-planarity is zero on a common plane with equal normals and grows with a tilt", "[oriented_particles]")
{
  using P = DS::Oriented_particle_potentials;
  const Vector n(0, 0, 1), r(1, 0.5, 0);
  CHECK(P::coplanarity(n, r) == 0);
  CHECK(P::conormality(n, n) == 0);
  CHECK(P::cocircularity(n, n, r) == 0);
  double previous = 0;
  for(double degrees : {2.0, 5.0, 10.0, 20.0, 40.0}) {
    const double a = degrees * pi / 180;
    const Vector tilted(std::sin(a), 0, std::cos(a));
    const double e = P::coplanarity(tilted, r);
    CHECK(e > previous);
    previous = e;
  }
  // co-circularity vanishes for two points of a sphere with their radial normals; co-planarity does not
  const Vector pi_(0, 0, 1), pj(std::sin(0.3), 0, std::cos(0.3));
  CHECK(P::cocircularity(pi_, pj, pj - pi_) == Approx(0).margin(1e-15));
  CHECK(P::coplanarity(pi_, pj - pi_) > 1e-3);

  // the same in a system: a flat sheet has no orientation energy; tilting one normal costs energy
  System s(parameters_with_spacing(1.0));
  add_hex_sheet(s, 5, 5, 1.0);
  const double flat = s.potential_energy();
  s.set_normal(12, Vector(std::sin(0.2), 0, std::cos(0.2)));
  const double tilted = s.potential_energy();
  CHECK(tilted > flat + 1e-3);
  // a particle in the local frame of another: d = R^T r, whose third coordinate is n . r
  const Vector d = s.local_coordinates(12, s.position(13));
  CHECK(CGAL::to_double(d.z()) == Approx(CGAL::to_double(s.normal(12) * (s.position(13) - s.position(12)))).margin(1e-12));
}

TEST_CASE("Forces and torques are the derivatives of the energy", "[oriented_particles]")
{
  // a curved cluster with random normals, springs, a tool and a scalar field: f = -dE/dp, checked
  // by central differences, and the energy falls along a damped run
  auto prm = parameters_with_spacing(1.0);
  prm.conormality_weight = 0.5;
  prm.data_normal_weight = 0; // the alignment with the data normal is not a potential of the position
  System s(prm);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      s.add_particle(Point(i + u(rng), j + u(rng), 0.1 * i * i + u(rng)), Vector(u(rng), u(rng), 1));
  s.add_spring(3, Point(3.5, 0.2, 0.4), 2.0);
  s.add_tool(Point(1.5, 1.5, -1), Point(1.5, 1.5, 1), 0.6, 5.0);
  // (an analytic gradient: a central-difference one would make the check measure its round-off)
  const Point centre(0, 0, -3);
  auto sphere = DS::make_implicit_field<K>(
    [centre](const Point& p) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, centre))); },
    [centre](const Point& p) { return (p - centre) / std::sqrt(CGAL::to_double(CGAL::squared_distance(p, centre))); });
  s.set_data(sphere, 3.5);
  const double e0 = s.potential_energy();
  const double h = 1e-6;
  for(std::size_t i : {std::size_t(0), std::size_t(5), std::size_t(3)}) {
    for(int axis = 0; axis < 3; ++axis) {
      const Point p = s.position(i);
      const Vector d(axis == 0 ? h : 0, axis == 1 ? h : 0, axis == 2 ? h : 0);
      s.set_position(i, p + d);
      const double ep = s.potential_energy();
      s.set_position(i, p - d);
      const double em = s.potential_energy();
      s.set_position(i, p);
      const double numeric = -(ep - em) / (2 * h);
      INFO("particle " << i << " axis " << axis);
      CHECK(CGAL::to_double(s.force(i)[axis]) == Approx(numeric).margin(1e-5 * (1 + std::abs(numeric))));
    }
    // a small rotation of the normal changes the energy by -torque . angle
    const Vector n = s.normal(i);
    const Vector axis = CGAL::cross_product(n, Vector(1, 0, 0));
    const Vector unit = axis / std::sqrt(CGAL::to_double(axis.squared_length()));
    auto rotated = [&](double a) { return n * std::cos(a) + CGAL::cross_product(unit, n) * std::sin(a); };
    s.set_normal(i, rotated(h));
    const double ep = s.potential_energy();
    s.set_normal(i, rotated(-h));
    const double em = s.potential_energy();
    s.set_normal(i, n);
    const double numeric = -(ep - em) / (2 * h);
    CHECK(CGAL::to_double(s.torque(i) * unit) == Approx(numeric).margin(1e-5 * (1 + std::abs(numeric))));
  }
  CHECK(s.potential_energy() == Approx(e0).epsilon(1e-12));
  const auto run = s.run(600);
  CHECK(run.potential_energy < e0);
}

TEST_CASE("Particles released on a sphere's data end uniformly spaced with the sphere's normals", "[oriented_particles]")
{
  const auto data = ds_test::fibonacci_sphere<K>(20000, 1.0);
  DS::Point_set_field_3<K, CGAL::Sequential_tag> field(data, DS::parameters::number_of_neighbors(std::size_t(10)));
  const double h = 0.15;
  auto prm = parameters_with_spacing(h);
  prm.growth = true;
  prm.shrinking = true;
  System s(prm);
  // released at random on the sphere, with random (outward-leaning) normals
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for(int i = 0; i < 300; ++i) {
    Vector v(g(rng), g(rng), g(rng));
    v = v / std::sqrt(CGAL::to_double(v.squared_length()));
    s.add_particle(CGAL::ORIGIN + 1.02 * v, v + Vector(0.3 * g(rng), 0.3 * g(rng), 0.3 * g(rng)));
  }
  s.set_data(field);
  const auto run = s.run(3000);
  INFO("steps " << run.steps << " particles " << s.number_of_particles() << " added " << run.added << " removed " << run.removed);
  const auto nn = nearest_distances(s);
  const double cv = coefficient_of_variation(nn);
  INFO("cv " << cv);
  CHECK(cv < 0.10);
  double worst = 0, off = 0;
  for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
    const Vector radial = s.position(i) - CGAL::ORIGIN;
    worst = (std::max)(worst, angle_degrees(s.normal(i), radial));
    off = (std::max)(off, std::abs(std::sqrt(CGAL::to_double(radial.squared_length())) - 1));
  }
  INFO("worst normal " << worst << " off " << off);
  CHECK(worst < 5);
  CHECK(off < 0.02);
  // the whole sphere is covered: every data point has a particle within h
  double gap = 0;
  for(std::size_t k = 0; k < data.size(); k += 7) {
    double best = 1e9;
    for(std::size_t i = 0; i < s.number_of_particles(); ++i)
      best = (std::min)(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(data[k], s.position(i)))));
    gap = (std::max)(gap, best);
  }
  CHECK(gap < h);

  Mesh tm;
  const auto tri = s.triangulate(tm);
  INFO("unanimous " << tri.unanimous_faces << " majority " << tri.majority_faces << " gap " << tri.gap_faces << " holes " << tri.holes_filled);
  CHECK(tri.topology.is_closed());
  CHECK(tri.topology.components == 1);
  CHECK(tri.topology.genus == 0);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
}

namespace {

template <class Tag>
DS::Oriented_particle_system_3<K, Tag> grow_over_disc(const DS::Point_set_field_3<K, Tag>& field, DS::Oriented_particle_run& run)
{
  auto prm = parameters_with_spacing(0.1);
  prm.growth = true;
  prm.shrinking = true;
  DS::Oriented_particle_system_3<K, Tag> s(prm);
  s.add_particle(Point(0, 0, 0.01), Vector(0.1, 0, 1));
  s.set_data(field);
  run = s.run(5000);
  return s;
}

} // namespace

TEST_CASE("A patch grows until it covers a sampled disc and stops at its border; sequential and parallel agree",
          "[oriented_particles]")
{
  const auto data = sampled_disc(1.0, 0.02);
  DS::Point_set_field_3<K, CGAL::Sequential_tag> field(data, DS::parameters::number_of_neighbors(std::size_t(10)));
  DS::Oriented_particle_run run;
  const auto s = grow_over_disc(field, run);
  INFO("steps " << run.steps << " particles " << s.number_of_particles());
  CHECK(run.converged);
  CHECK(run.added + 1 == s.number_of_particles());
  // covered: every data point has a particle within h
  double gap = 0;
  for(const Point& q : data) {
    double best = 1e9;
    for(std::size_t i = 0; i < s.number_of_particles(); ++i)
      best = (std::min)(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(q, s.position(i)))));
    gap = (std::max)(gap, best);
  }
  CHECK(gap < 0.1);
  // stopped at the border: no particle farther out than the half spacing the data spring allows
  double reach = 0, height = 0;
  for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
    const Point p = s.position(i);
    reach = (std::max)(reach, std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y())));
    height = (std::max)(height, std::abs(CGAL::to_double(p.z())));
    CHECK(angle_degrees(s.normal(i), Vector(0, 0, 1)) < 2);
  }
  CHECK(reach < 1.07);
  CHECK(reach > 0.95);
  CHECK(height < 1e-6);
  // about as many particles as a hexagonal packing of the disc at the rest spacing
  const double hexagonal = pi / (std::sqrt(3.0) / 2 * 0.01);
  CHECK(double(s.number_of_particles()) > 0.85 * hexagonal);
  CHECK(double(s.number_of_particles()) < 1.15 * hexagonal);
  CHECK(coefficient_of_variation(nearest_distances(s)) < 0.10);
  // the triangulation is one disc
  Mesh tm;
  const auto tri = s.triangulate(tm);
  CHECK(tri.topology.components == 1);
  CHECK(tri.topology.boundary_loops == 1);
  CHECK(tri.topology.genus == 0);

  // the same run under the parallel tag, particle for particle
  DS::Point_set_field_3<K, CGAL::Parallel_tag> pfield(data, DS::parameters::number_of_neighbors(std::size_t(10)));
  DS::Oriented_particle_run prun;
  const auto p = grow_over_disc(pfield, prun);
  REQUIRE(p.number_of_particles() == s.number_of_particles());
  CHECK(prun.steps == run.steps);
  for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
    CHECK(p.position(i) == s.position(i));
    CHECK(p.normal(i) == s.normal(i));
  }
}

namespace {

// particles grown from `seed` over the iso-surface `iso` of `field`, a sphere: at least `particles`
// of them, within `off` of the sphere with normals within `degrees` of radial, and a closed
// triangulation of genus 0
template <class Field>
void check_grown_sphere(const Field& field, double iso, const Point& centre, double radius, double h, const Point& seed,
                        std::size_t particles, double off, double degrees)
{
  auto prm = parameters_with_spacing(h);
  prm.growth = true;
  prm.shrinking = true;
  System s(prm);
  s.add_particle(seed, seed - centre + Vector(0, 0.1 * radius, 0));
  s.set_data(field, iso);
  s.run(3000);
  CHECK(s.number_of_particles() > particles);
  double worst_off = 0, worst_angle = 0;
  for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
    const Vector radial = s.position(i) - centre;
    worst_off = (std::max)(worst_off, std::abs(std::sqrt(CGAL::to_double(radial.squared_length())) - radius));
    worst_angle = (std::max)(worst_angle, angle_degrees(s.normal(i), radial));
  }
  CHECK(worst_off < off);
  CHECK(worst_angle < degrees);
  Mesh tm;
  const auto tri = s.triangulate(tm);
  CHECK(tri.topology.is_closed());
  CHECK(tri.topology.components == 1);
  CHECK(tri.topology.genus == 0);
}

} // namespace

TEST_CASE("Particles follow the iso-surface of a scalar field", "[oriented_particles]")
{
  const auto sphere = DS::make_implicit_field<K>(
    [](const Point& p) { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())); },
    [](const Point& p) { return (p - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())); });
  check_grown_sphere(sphere, 1.0, CGAL::ORIGIN, 1.0, 0.2, Point(0, 0, 1.1), 200, 0.03, 5);
}

TEST_CASE("Particles follow the boundary of an object in a 3D image", "[oriented_particles]")
{
  // a ball of radius 10 voxels; the image ramps from 1 inside to 0 outside over one voxel, so the
  // iso-surface 0.5 is the sphere and the particles feel it only within half a voxel of it
  const auto image = ds_test::shape_image<K>(ds_test::ball_sdf(16, 16, 16, 10), 33);
  check_grown_sphere(image, 0.5, Point(16, 16, 16), 10.0, 2.0, Point(16, 16, 26.2), 250, 0.5, 10);
}

TEST_CASE("User forces deform the particle surface, which splits and joins", "[oriented_particles]")
{
  const double h = 0.1;
  SECTION("a tool pushes a dent into a sheet held at its border")
  {
    System s(parameters_with_spacing(h));
    add_hex_sheet(s, 16, 16, h);
    for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
      const Point p = s.position(i);
      if(p.x() < 0.15 || p.x() > 1.4 || p.y() < 0.15 || p.y() > 1.15)
        s.add_spring(i, p, 500.0);
    }
    const std::size_t tool = s.add_tool(Point(0.8, 0.65, 0.35), Point(0.8, 0.65, 0.35), 0.3, 2000.0);
    for(int it = 0; it < 400; ++it) {
      const double z = 0.35 - 0.25 * (std::min)(1.0, it / 300.0);
      s.move_tool(tool, Point(0.8, 0.65, z), Point(0.8, 0.65, z));
      s.step();
    }
    double lowest = 0;
    for(std::size_t i = 0; i < s.number_of_particles(); ++i)
      lowest = (std::min)(lowest, CGAL::to_double(s.position(i).z()));
    CHECK(lowest < -0.15); // the ball's bottom reaches -0.2
    CHECK(s.number_of_components() == 1);
    Mesh tm;
    const auto tri = s.triangulate(tm);
    CHECK(tri.topology.components == 1);
    CHECK(tri.topology.boundary_loops == 1);
  }
  SECTION("springs pull a sheet apart; released halves near each other join")
  {
    System s(parameters_with_spacing(h));
    add_hex_sheet(s, 16, 8, h);
    std::vector<std::size_t> springs;
    std::vector<Point> anchors;
    for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
      const Point p = s.position(i);
      if(p.x() < 0.3 || p.x() > 1.25) {
        springs.push_back(s.add_spring(i, p, 200.0));
        anchors.push_back(p);
      }
    }
    for(int it = 0; it < 600; ++it) {
      const double t = (std::min)(1.0, it / 400.0);
      for(std::size_t k = 0; k < springs.size(); ++k) {
        const double side = anchors[k].x() < 0.75 ? -1 : 1;
        s.set_spring_anchor(springs[k], anchors[k] + Vector(side * 0.6 * t, 0, 0));
      }
      s.step();
    }
    std::vector<std::size_t> component;
    CHECK(s.connected_components(component) >= 2); // (the tear may leave a strand between the halves)
    CHECK(component[s.spring_particle(springs.front())] != component[s.spring_particle(springs.back())]);
    s.clear_springs();
    // bring the halves back within reach of their attraction: they join
    for(std::size_t i = 0; i < s.number_of_particles(); ++i) {
      const Point p = s.position(i);
      s.set_position(i, p + Vector(CGAL::to_double(p.x()) < 0.75 ? 0.6 : -0.6, 0, 0));
    }
    CHECK(s.number_of_components() <= 2);
    s.run(1500);
    CHECK(s.number_of_components() == 1);
  }
}

TEST_CASE("fit_oriented_particles: the kitten becomes one closed mesh of its genus; unoriented points are oriented",
          "[oriented_particles]")
{
  using Pwn = std::pair<Point, Vector>;
  std::vector<Pwn> kitten;
  {
    std::ifstream in(ds_test::data_path("points_3/kitten.xyz"));
    double x, y, z, a, b, c;
    while(in >> x >> y >> z >> a >> b >> c)
      kitten.emplace_back(Point(x, y, z), Vector(a, b, c));
  }
  REQUIRE(kitten.size() == 5210);
  Mesh tm;
  std::vector<Pwn> particles;
  const auto fit = DS::fit_oriented_particles<CGAL::Sequential_tag>(
    kitten, tm,
    DS::parameters::number_of_particles(std::size_t(2000), DS::parameters::particle_output(std::back_inserter(particles)))
      .point_map(CGAL::First_of_pair_property_map<Pwn>())
      .normal_map(CGAL::Second_of_pair_property_map<Pwn>()));
  INFO("particles " << fit.particles << " steps " << fit.run.steps);
  CHECK(fit.particles == particles.size());
  CHECK(double(fit.particles) > 0.75 * 2000);
  CHECK(double(fit.particles) < 1.15 * 2000);
  CHECK(fit.triangulation.topology.is_closed());
  CHECK(fit.triangulation.topology.components == 1);
  CHECK(fit.triangulation.topology.genus == 1); // the kitten's tail makes a handle
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  // the particles lie on the data: within a fifth of their spacing of the nearest point
  DS::Point_set_field_3<K, CGAL::Sequential_tag> field(kitten, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>()));
  double worst = 0, mean = 0;
  for(const Pwn& p : particles) {
    const double d = CGAL::to_double(field.distance_to_surface(p.first));
    worst = (std::max)(worst, d);
    mean += d / double(particles.size());
  }
  CHECK(mean < 0.1 * fit.spacing);
  CHECK(worst < 0.5 * fit.spacing);

  // points without normals: the tangent planes are oriented outward over the particles
  const auto sphere = ds_test::fibonacci_sphere<K>(6000, 1.0);
  Mesh ts;
  std::vector<Pwn> sp;
  const auto fs = DS::fit_oriented_particles<CGAL::Parallel_tag>(
    sphere, ts, DS::parameters::number_of_particles(std::size_t(1000), DS::parameters::particle_output(std::back_inserter(sp))));
  CHECK(fs.triangulation.topology.is_closed());
  CHECK(fs.triangulation.topology.genus == 0);
  for(const Pwn& p : sp)
    CHECK(angle_degrees(p.second, p.first - CGAL::ORIGIN) < 10);
}

TEST_CASE("Bad input gets a clear error and leaves the system unchanged", "[oriented_particles]")
{
  auto message_of = [](auto&& f) {
    try {
      f();
    } catch(const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(message_of([] { DS::Lennard_jones_potential(1, 1, 6, 6); }), Contains("must exceed"));
  CHECK_THAT(message_of([] { DS::Lennard_jones_potential(1, 1, 4, 6); }), Contains("must exceed"));
  CHECK_THAT(message_of([] { DS::Lennard_jones_potential(-1, 1, 12, 6); }), Contains("'A'"));
  CHECK_THAT(message_of([] { DS::Lennard_jones_potential::from_minimum(0, 1); }), Contains("'spacing'"));
  CHECK_THAT(message_of([] {
               DS::Oriented_particle_parameters p;
               p.cutoff = 1.2;
               System s(p);
             }),
             Contains("cutoff"));
  CHECK_THAT(message_of([] {
               DS::Oriented_particle_parameters p;
               p.mass = 0;
               System s(p);
             }),
             Contains("'mass'"));
  System s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(message_of([&] { s.add_particle(Point(nan, 0, 0), Vector(0, 0, 1)); }), Contains("not finite"));
  CHECK_THAT(message_of([&] { s.add_particle(Point(0, 0, 0), Vector(0, 0, 0)); }), Contains("normal is null"));
  const std::vector<Point> bad{Point(0, 0, 0), Point(1, 0, 0), Point(0, nan, 0)};
  CHECK_THAT(message_of([&] { s.add_particles(bad); }), Contains("not finite"));
  CHECK(s.number_of_particles() == 0); // nothing added
  CHECK_THAT(message_of([&] { s.add_spring(0, Point(0, 0, 0), 1.0); }), Contains("does not exist"));
  CHECK_THROWS_AS(s.force(0), std::out_of_range);
  CHECK_THROWS_AS(s.set_position(3, Point(0, 0, 0)), std::out_of_range);
  // an empty system: a step and a run do nothing, the triangulation is empty
  CHECK(s.step().maximum_move == 0);
  CHECK(s.run(10).converged);
  Mesh tm;
  CHECK(s.triangulate(tm).topology.faces == 0);
  CHECK(s.number_of_components() == 0);

  // coincident particles are pushed apart; a force that is not finite stops the step before any move
  {
    System t;
    t.add_particle(Point(0, 0, 0), Vector(0, 0, 1));
    t.add_particle(Point(0, 0, 0), Vector(0, 0, 1));
    t.run(3000);
    CHECK(std::sqrt(CGAL::to_double(CGAL::squared_distance(t.position(0), t.position(1)))) == Approx(1.0).epsilon(1e-3));
    t.set_external_force([nan](std::size_t, const Point&, const Vector&) { return Vector(nan, 0, 0); });
    const Point before = t.position(0);
    CHECK_THROWS_AS(t.step(), std::runtime_error);
    CHECK(t.position(0) == before);
  }

  // the free function: no points, NaN, a line, zero iterations
  Mesh out;
  CGAL::make_tetrahedron(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), out);
  const std::vector<Point> none;
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(none, out); }), Contains("at least 3 points"));
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(bad, out); }), Contains("not finite"));
  std::vector<Point> line;
  for(int i = 0; i < 50; ++i)
    line.emplace_back(0.1 * i, 0, 0);
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(line, out); }), Contains("span no surface"));
  const auto sphere = ds_test::fibonacci_sphere<K>(500, 1.0);
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(sphere, out, CGAL::parameters::number_of_iterations(0)); }),
             Contains("'number_of_iterations'"));
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(sphere, out, DS::parameters::point_spacing(0.0)); }),
             Contains("'point_spacing'"));
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(sphere, out, DS::parameters::maximum_gap_size(-1.0)); }),
             Contains("'maximum_gap_size'"));
  const std::vector<Point> same(10, Point(1, 2, 3));
  CHECK_THAT(message_of([&] { DS::fit_oriented_particles(same, out); }), Contains("span no surface"));
  CHECK(out.number_of_faces() == 4); // the caller's mesh is untouched on error
  // an explicit spacing sets the particles' rest distance
  const auto fit = DS::fit_oriented_particles(sphere, out, DS::parameters::point_spacing(0.25));
  CHECK(fit.spacing == 0.25);
  CHECK(fit.triangulation.topology.is_closed());
}

TEST_CASE("Oriented particles on the Simple_cartesian kernel", "[oriented_particles]")
{
  using CK = Cartesian;
  DS::Oriented_particle_parameters prm;
  DS::Oriented_particle_system_3<CK, CGAL::Sequential_tag> s(prm);
  s.add_particle(CK::Point_3(0, 0, 0), CK::Vector_3(0, 0, 1));
  s.add_particle(CK::Point_3(1.2, 0, 0), CK::Vector_3(0, 0, 1));
  s.run(5000);
  CHECK(std::sqrt(CGAL::squared_distance(s.position(0), s.position(1))) == Approx(1.0).epsilon(1e-3));
}
