// Copyright (c) 2026 DeformableSurface contributors.
// The bad-input table's cases of the surface models (see test_bad_input.h).

#include "test_bad_input.h"

namespace ds_bad_input {

void add_tangential_flow_cases(Table& t)
{
  const std::string tf = "tangential_flow_reconstruction.h";
  auto error = [](const std::string& what) { return invalid_argument({"Tangential_flow_reconstruction_3", what}); };
  auto run_tf = [](const std::vector<P3>& pts, Mesh& m, const auto& np) { return DS::reconstruct_by_tangential_flow<CGAL::Sequential_tag>(pts, m, np); };
  const auto few = CGAL::parameters::number_of_iterations(60);
  add(t, tf, "reconstruct_by_tangential_flow", Kind::empty, "no point", error("at least 3 points"), [=](const Expect& x) {
    const std::vector<P3> pts;
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::single, "one point", error("got 1"), [=](const Expect& x) {
    const std::vector<P3> pts{P3(0, 0, 0)};
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::nan, "a NaN coordinate", error("not finite"), [=](const Expect& x) {
    const std::vector<P3> pts = with_first_x(sphere_points(100), nan_value);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::infinite, "an infinite coordinate", error("not finite"), [=](const Expect& x) {
    const std::vector<P3> pts = with_first_x(sphere_points(100), -inf_value);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::duplicate, "20 copies of a point", error("coincide"), [=](const Expect& x) {
    const std::vector<P3> pts = repeated(P3(1, 2, 3), 20);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::duplicate, "every point of a sphere twice", valid(), [=](const Expect& x) {
    std::vector<P3> pts = sphere_points(150);
    const std::vector<P3> copy = pts;
    pts.insert(pts.end(), copy.begin(), copy.end());
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
    REQUIRE(m.number_of_faces() > 0);
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::collinear, "points on a line", error("collinear"), [=](const Expect& x) {
    const std::vector<P3> pts = line_points();
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::coplanar, "a flat grid of points (an open sheet)", valid(), [=](const Expect& x) {
    const std::vector<P3> pts = plane_points(10);
    Mesh m;
    DS::Tangential_flow_status s;
    points_call(x, pts, m, [&] { s = run_tf(pts, m, few); });
    REQUIRE(m.number_of_faces() > 0);
    for(auto v : m.vertices())
      REQUIRE(std::abs(m.point(v).z()) < 1e-9);
  });
  for(const double s : {1e12, 1e-12})
    add(t, tf, "reconstruct_by_tangential_flow", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12",
        valid(), [=](const Expect& x) {
          const std::vector<P3> pts = sphere_points(200, s);
          Mesh m;
          points_call(x, pts, m, [&] { run_tf(pts, m, few); });
          REQUIRE(m.number_of_faces() > 0);
          for(auto v : m.vertices())
            REQUIRE(std::sqrt(CGAL::squared_distance(m.point(v), P3(0, 0, 0))) == Approx(s).epsilon(0.1));
        });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::disconnected, "two spheres of points", valid(), [=](const Expect& x) {
    std::vector<P3> pts = sphere_points(150);
    const std::vector<P3> other = sphere_points(150, 1, P3(4, 0, 0));
    pts.insert(pts.end(), other.begin(), other.end());
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, CGAL::parameters::number_of_iterations(400)); });
    REQUIRE(DS::mesh_topology(m).components == 2);
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::non_manifold, "a mesh that is not empty", error("must be empty"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m = tetrahedron();
    points_call(x, pts, m, [&] { run_tf(pts, m, few); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::negative_size, "target_edge_length -1", error("target_edge_length"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, DSP::target_edge_length(-1.0)); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::nan_parameter, "time_step NaN", error("time_step"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, DSP::time_step(nan_value)); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::nonpositive_weight, "velocity 0", error("velocity"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, DSP::velocity(0.0)); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::zero_iterations, "number_of_seeds 0", error("number_of_seeds"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, DSP::number_of_seeds(std::size_t(0))); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::out_of_range, "number_of_neighbors 2", error("number_of_neighbors"), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    points_call(x, pts, m, [&] { run_tf(pts, m, DSP::number_of_neighbors(std::size_t(2))); });
  });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::out_of_range, "minimum above half the maximum edge length",
      error("minimum_edge_length"), [=](const Expect& x) {
        const std::vector<P3> pts = sphere_points(100);
        Mesh m;
        points_call(x, pts, m, [&] { run_tf(pts, m, DSP::minimum_edge_length(0.8, DSP::maximum_edge_length(1.0))); });
      });
  add(t, tf, "reconstruct_by_tangential_flow", Kind::zero_iterations, "number_of_iterations 0", valid(), [=](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    DS::Tangential_flow_status s;
    points_call(x, pts, m, [&] { s = run_tf(pts, m, CGAL::parameters::number_of_iterations(0)); });
    REQUIRE(s.iterations == 0);
    REQUIRE(m.is_empty());
  });
  add(t, tf, "Tangential_flow_reconstruction_3", Kind::nan_parameter, "collision_distance NaN", error("collision_distance"),
      [](const Expect& x) {
        const std::vector<P3> pts = sphere_points(100);
        Mesh m;
        points_call(x, pts, m, [&] { Tflow flow(pts, m, DSP::collision_distance(nan_value)); });
      });
  add(t, tf, "Tangential_flow_reconstruction_3::add_seed_triangle", Kind::degenerate_face, "a seed with two equal corners",
      invalid_argument({"Tangential_flow_reconstruction_3::add_seed_triangle", "degenerate"}), [](const Expect& x) {
        const std::vector<P3> pts = sphere_points(100);
        Mesh m;
        Tflow flow(pts, m);
        mesh_call(x, m, [&] { flow.add_seed_triangle(P3(0, 0, 1), P3(0, 0, 1), P3(1, 0, 0)); });
      });
  add(t, tf, "Tangential_flow_reconstruction_3::add_seed_triangle", Kind::nan, "a NaN corner",
      invalid_argument({"Tangential_flow_reconstruction_3::add_seed_triangle", "not finite"}), [](const Expect& x) {
        const std::vector<P3> pts = sphere_points(100);
        Mesh m;
        Tflow flow(pts, m);
        mesh_call(x, m, [&] { flow.add_seed_triangle(P3(nan_value, 0, 1), P3(0, 1, 0), P3(1, 0, 0)); });
      });
  add(t, tf, "Tangential_flow_reconstruction_3::step", Kind::huge, "a seed triangle far from the data (1e12)", valid(), [](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    Tflow flow(pts, m, CGAL::parameters::number_of_iterations(20));
    mesh_call(x, m, [&] {
      flow.add_seed_triangle(P3(1e12, 0, 0), P3(1e12, 1, 0), P3(1e12, 0, 1));
      for(int i = 0; i < 5 && flow.step(); ++i) {
      }
    });
  });
  add(t, tf, "Tangential_flow_reconstruction_3::refine", Kind::empty, "refine before any growth", valid(), [](const Expect& x) {
    const std::vector<P3> pts = sphere_points(100);
    Mesh m;
    Tflow flow(pts, m);
    mesh_call(x, m, [&] { flow.refine(2); });
    REQUIRE(m.is_empty());
  });
}

void add_level_set_cases(Table& t)
{
  const std::string ls = "level_set.h";
  using LS3 = DS::Level_set_3<K, DS::Constant_speed>;
  using LS2 = DS::Level_set_2<K, DS::Constant_speed>;
  using Circle = K::Circle_2;
  using Sphere = K::Sphere_3;
  const std::array<std::size_t, 3> d3{{12, 12, 12}};
  const std::array<double, 3> s3{{1, 1, 1}};
  const DS::Constant_speed v(1);
  auto ball = [](double c, double r) { return std::vector<Sphere>{Sphere(P3(c, c, c), r * r)}; };
  add(t, ls, "Level_set_3", Kind::empty, "a zero dimension", invalid_argument({"Level_set_3", "empty"}),
      [=](const Expect& x) { call(x, [&] { LS3({12, 0, 12}, s3, P3(0, 0, 0), v); }); });
  add(t, ls, "Level_set_3", Kind::negative_size, "a negative spacing", invalid_argument({"Level_set_3", "spacing"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, {1, -1, 1}, P3(0, 0, 0), v); }); });
  add(t, ls, "Level_set_3", Kind::nan, "a NaN origin", invalid_argument({"Level_set_3", "origin"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, s3, P3(0, nan_value, 0), v); }); });
  add(t, ls, "Level_set_3", Kind::out_of_range, "10^6 samples along each axis", invalid_argument({"Level_set_3", "too many samples"}),
      [=](const Expect& x) { call(x, [&] { LS3({1000000, 1000000, 1000000}, s3, P3(0, 0, 0), v); }); });
  add(t, ls, "Level_set_3", Kind::out_of_range, "narrow_band_width 1", invalid_argument({"Level_set_3", "narrow_band_width"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, s3, P3(0, 0, 0), v, DSP::narrow_band_width(1.0)); }); });
  add(t, ls, "Level_set_3", Kind::out_of_range, "cfl_number 2", invalid_argument({"Level_set_3", "cfl_number"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, s3, P3(0, 0, 0), v, DSP::cfl_number(2.0)); }); });
  add(t, ls, "Level_set_3", Kind::nonpositive_weight, "time_step -1", invalid_argument({"Level_set_3", "time_step"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, s3, P3(0, 0, 0), v, DSP::time_step(-1.0)); }); });
  add(t, ls, "Level_set_3", Kind::nan_parameter, "convergence_tolerance NaN", invalid_argument({"Level_set_3", "convergence_tolerance"}),
      [=](const Expect& x) { call(x, [&] { LS3(d3, s3, P3(0, 0, 0), v, DSP::convergence_tolerance(nan_value)); }); });
  add(t, ls, "Level_set_3::initialize_from_spheres", Kind::empty, "no sphere",
      invalid_argument({"Level_set_3", "initialize_from_spheres", "no seed"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_spheres(std::vector<Sphere>{}); });
      });
  add(t, ls, "Level_set_3::initialize_from_spheres", Kind::negative_size, "a radius of 0",
      invalid_argument({"Level_set_3", "initialize_from_spheres", "non-positive radius"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_spheres(ball(5, 0)); });
      });
  add(t, ls, "Level_set_3::initialize_from_spheres", Kind::nan, "a NaN center",
      invalid_argument({"Level_set_3", "initialize_from_spheres", "outside the grid"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_spheres(std::vector<Sphere>{Sphere(P3(nan_value, 5, 5), 4)}); });
      });
  add(t, ls, "Level_set_3::initialize_from_spheres", Kind::out_of_range, "a ball holding every sample",
      invalid_argument({"Level_set_3", "initialize_from_spheres", "front is empty"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_spheres(ball(5, 100)); });
      });
  add(t, ls, "Level_set_3::initialize_from_mask", Kind::out_of_range, "a mask of the wrong size",
      invalid_argument({"Level_set_3", "initialize_from_mask", "expected 1728"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_mask(std::vector<bool>(10, true)); });
      });
  add(t, ls, "Level_set_3::initialize_from_mask", Kind::empty, "an empty mask", invalid_argument({"Level_set_3", "front is empty"}),
      [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_mask(std::vector<bool>(1728, false)); });
      });
  add(t, ls, "Level_set_3::initialize_from_function", Kind::nan, "a function that is NaN",
      invalid_argument({"Level_set_3", "initialize_from_function", "NaN"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        call(x, [&] { l.initialize_from_function([](const P3& p) { return p.x() > 6 ? nan_value : p.x() - 3; }); });
      });
  add(t, ls, "Level_set_3::initialize_from_function", Kind::infinite, "a function that is -infinity inside", valid(), [=](const Expect& x) {
    LS3 l(d3, s3, P3(0, 0, 0), v);
    call(x, [&] { l.initialize_from_function([](const P3& p) { return p.x() < 5 ? -inf_value : inf_value; }); });
    for(double phi : l.values())
      REQUIRE(std::isfinite(phi));
  });
  add(t, ls, "Level_set_3::initialize_from_mesh", Kind::empty, "an empty mesh", invalid_argument({"Level_set_3::initialize_from_mesh", "empty"}),
      [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        const Mesh m;
        call(x, [&] { l.initialize_from_mesh(m); });
      });
  add(t, ls, "Level_set_3::initialize_from_mesh", Kind::non_manifold, "an open mesh", invalid_argument({"Level_set_3::initialize_from_mesh", "closed"}),
      [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        const Mesh m = sheet(3, 5);
        call(x, [&] { l.initialize_from_mesh(m); });
      });
  add(t, ls, "Level_set_3::initialize_from_mesh", Kind::nan, "a NaN vertex", invalid_argument({"Level_set_3::initialize_from_mesh", "not finite"}),
      [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        const Mesh m = with_first_x(seed_sphere(3, P3(5, 5, 5)), nan_value);
        call(x, [&] { l.initialize_from_mesh(m); });
      });
  add(t, ls, "Level_set_3::initialize_from_mesh", Kind::non_triangle, "a cube of quads",
      invalid_argument({"Level_set_3::initialize_from_mesh", "triangle"}), [=](const Expect& x) {
        LS3 l(d3, s3, P3(0, 0, 0), v);
        const Mesh m = scaled(cube_of_quads(), 5);
        call(x, [&] { l.initialize_from_mesh(m); });
      });
  add(t, ls, "Level_set_3::initialize_from_mesh", Kind::disconnected, "two spheres", valid(), [=](const Expect& x) {
    LS3 l(d3, s3, P3(0, 0, 0), v);
    const Mesh m = two_spheres(2, 5);
    Mesh shifted = m;
    for(auto u : shifted.vertices())
      shifted.point(u) = shifted.point(u) + V3(3, 5, 5);
    call(x, [&] { l.initialize_from_mesh(shifted); });
    Mesh out;
    l.extract_surface(out);
    require_valid(out);
    REQUIRE(DS::mesh_topology(out).components == 2);
  });
  add(t, ls, "Level_set_3::step", Kind::empty, "a step before any initialization", valid(), [=](const Expect& x) {
    LS3 l(d3, s3, P3(0, 0, 0), v);
    call(x, [&] { REQUIRE(!l.step()); });
    Mesh out;
    l.extract_surface(out);
    REQUIRE(out.is_empty());
  });
  add(t, ls, "Level_set_3::run", Kind::nan, "a speed that is NaN", runtime_error({"Level_set_3", "not finite"}), [=](const Expect& x) {
    auto nan_speed = [](const DS::Front_point<K>& q) { return q.position.x() > 7 ? nan_value : 1.0; };
    DS::Level_set_3<K, decltype(nan_speed)> l(d3, s3, P3(0, 0, 0), nan_speed, CGAL::parameters::number_of_iterations(20));
    l.initialize_from_spheres(ball(5.5, 2.5));
    const std::vector<double> before = l.values();
    call(x, [&] { l.run(); });
    REQUIRE(l.values() == before);
  });
  for(const double s : {1e12, 1e-12})
    add(t, ls, "Level_set_3::run", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a grid of spacing 1e12" : "a grid of spacing 1e-12", valid(),
        [=](const Expect& x) {
          LS3 l(d3, {s, s, s}, P3(0, 0, 0), DS::Constant_speed(s), CGAL::parameters::number_of_iterations(10));
          l.initialize_from_spheres(std::vector<Sphere>{Sphere(P3(5.5 * s, 5.5 * s, 5.5 * s), 6.25 * s * s)});
          DS::Level_set_status st;
          call(x, [&] { st = l.run(); });
          REQUIRE(st.iterations == 10);
          REQUIRE(st.time > 0);
          Mesh out;
          l.extract_surface(out);
          require_valid(out);
          REQUIRE(CGAL::is_closed(out));
        });
  add(t, ls, "Level_set_3", Kind::zero_iterations, "number_of_iterations 0 (the default limit)", valid(), [=](const Expect& x) {
    DS::Level_set_3<K, DS::Curvature_speed> l(d3, s3, P3(0, 0, 0), DS::Curvature_speed(1), CGAL::parameters::number_of_iterations(0));
    l.initialize_from_spheres(ball(5.5, 2.5));
    DS::Level_set_status st;
    call(x, [&] { st = l.run(); });
    REQUIRE((st.vanished || st.converged));
  });
  add(t, ls, "Level_set_3", Kind::single, "a grid of one sample", valid(), [=](const Expect& x) {
    call(x, [&] {
      LS3 l({1, 1, 1}, s3, P3(0, 0, 0), v);
      REQUIRE_THROWS_WITH(l.initialize_from_spheres(ball(0, 0.5)), Catch::Contains("front is empty"));
    });
  });

  // ---- Level_set_2
  const std::array<std::size_t, 2> d2{{16, 16}};
  const std::array<double, 2> s2{{1, 1}};
  add(t, ls, "Level_set_2", Kind::empty, "a zero dimension", invalid_argument({"Level_set_2", "empty"}),
      [=](const Expect& x) { call(x, [&] { LS2({0, 16}, s2, P2(0, 0), v); }); });
  add(t, ls, "Level_set_2", Kind::nan_parameter, "a NaN spacing", invalid_argument({"Level_set_2", "spacing"}),
      [=](const Expect& x) { call(x, [&] { LS2(d2, {nan_value, 1}, P2(0, 0), v); }); });
  add(t, ls, "Level_set_2", Kind::out_of_range, "a WENO band of 3 cells", invalid_argument({"Level_set_2", "narrow_band_width"}),
      [=](const Expect& x) {
        call(x, [&] { LS2(d2, s2, P2(0, 0), v, DSP::spatial_scheme(DS::Level_set_scheme::WENO5, DSP::narrow_band_width(3.0))); });
      });
  add(t, ls, "Level_set_2::initialize_from_circles", Kind::empty, "no circle", invalid_argument({"Level_set_2", "no seed"}),
      [=](const Expect& x) {
        LS2 l(d2, s2, P2(0, 0), v);
        call(x, [&] { l.initialize_from_circles(std::vector<Circle>{}); });
      });
  add(t, ls, "Level_set_2::initialize_from_circles", Kind::out_of_range, "a center outside the grid",
      invalid_argument({"Level_set_2", "outside the grid"}), [=](const Expect& x) {
        LS2 l(d2, s2, P2(0, 0), v);
        call(x, [&] { l.initialize_from_circles(std::vector<Circle>{Circle(P2(-5, 3), 4)}); });
      });
  add(t, ls, "Level_set_2::initialize_from_mask", Kind::out_of_range, "a full mask", invalid_argument({"Level_set_2", "front is empty"}),
      [=](const Expect& x) {
        LS2 l(d2, s2, P2(0, 0), v);
        call(x, [&] { l.initialize_from_mask(std::vector<int>(256, 1)); });
      });
  add(t, ls, "Level_set_2::initialize_from_function", Kind::nan, "a NaN function", invalid_argument({"Level_set_2", "NaN"}),
      [=](const Expect& x) {
        LS2 l(d2, s2, P2(0, 0), v);
        call(x, [&] { l.initialize_from_function([](const P2&) { return nan_value; }); });
      });
  add(t, ls, "Level_set_2::run", Kind::nan, "a speed that is NaN", runtime_error({"Level_set_2", "not finite"}), [=](const Expect& x) {
    auto nan_speed = [](const DS::Front_point_2<K>&) { return nan_value; };
    DS::Level_set_2<K, decltype(nan_speed)> l(d2, s2, P2(0, 0), nan_speed, CGAL::parameters::number_of_iterations(5));
    l.initialize_from_circles(std::vector<Circle>{Circle(P2(8, 8), 9)});
    call(x, [&] { l.run(); });
  });
  add(t, ls, "Level_set_2::extract_contours", Kind::disconnected, "two discs", valid(), [=](const Expect& x) {
    LS2 l(d2, s2, P2(0, 0), v);
    l.initialize_from_circles(std::vector<Circle>{Circle(P2(4, 4), 4), Circle(P2(11, 11), 4)});
    std::vector<std::vector<P2> > contours;
    call(x, [&] { l.extract_contours(contours); });
    REQUIRE(contours.size() == 2);
  });
}

void add_flow_cases(Table& t)
{
  const std::string fl = "intelligent_flow.h";
  using Flow = DS::Intelligent_flow_3<Mesh, DS::Curvature_speed, CGAL::Sequential_tag>;
  const DS::Curvature_speed c(1);
  auto error = [](const std::string& what) { return invalid_argument({"Intelligent_flow_3", what}); };
  add(t, fl, "Intelligent_flow_3", Kind::empty, "an empty mesh", error("empty"), [=](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::non_manifold, "an open mesh", error("closed"), [=](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::non_manifold, "a non-manifold vertex", error("closed"), [=](const Expect& x) {
    Mesh m = pinched_tetrahedra();
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::non_triangle, "a cube of quads", error("triangle"), [=](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::nan, "a NaN vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(), nan_value);
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::infinite, "an infinite vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(), inf_value);
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::coplanar, "a flat closed mesh (zero volume)", error("positive volume"), [=](const Expect& x) {
    Mesh m = tetrahedron();
    for(auto u : m.vertices())
      m.point(u) = P3(m.point(u).x(), m.point(u).y(), 0);
    mesh_call(x, m, [&] { Flow f(m, c); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::degenerate_face, "a face of zero area", valid(), [=](const Expect& x) {
    Mesh m = with_degenerate_face(seed_sphere());
    mesh_call(x, m, [&] {
      Flow f(m, c, CGAL::parameters::number_of_iterations(3));
      f.run();
    });
  });
  add(t, fl, "Intelligent_flow_3", Kind::disconnected, "two spheres", valid(), [=](const Expect& x) {
    Mesh m = two_spheres(2, 6);
    mesh_call(x, m, [&] {
      Flow f(m, c, CGAL::parameters::number_of_iterations(3));
      f.run();
    });
    REQUIRE(DS::mesh_topology(m).components == 2);
  });
  for(const double s : {1e12, 1e-12})
    add(t, fl, "Intelligent_flow_3::run", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 2e12" : "a sphere of radius 2e-12",
        valid(), [=](const Expect& x) {
          Mesh m = scaled(seed_sphere(), s);
          DS::Intelligent_flow_status st;
          mesh_call(x, m, [&] {
            Flow f(m, c, CGAL::parameters::number_of_iterations(5));
            st = f.run();
          });
          REQUIRE(st.steps == 5);
          REQUIRE(st.time > 0);
          REQUIRE(CGAL::is_closed(m));
        });
  add(t, fl, "Intelligent_flow_3", Kind::negative_size, "target_edge_length -1", error("target_edge_length"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::target_edge_length(-1.0)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::nan_parameter, "time_step NaN", error("time_step"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::time_step(nan_value)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::out_of_range, "cfl_number 2", error("cfl_number"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::cfl_number(2.0)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::out_of_range, "sharpness_angle 5", error("sharpness_angle"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, CGAL::parameters::sharpness_angle(5)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::nonpositive_weight, "fitting_tolerance 0", error("fitting_tolerance"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::fitting_tolerance(0.0)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::out_of_range, "7 refinement levels", error("number_of_refinement_levels"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::number_of_refinement_levels(7u)); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::out_of_range, "a mesh outside the domain", error("domain"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Flow f(m, c, DSP::domain(CGAL::Bbox_3(10, 10, 10, 20, 20, 20))); });
  });
  add(t, fl, "Intelligent_flow_3", Kind::zero_iterations, "number_of_iterations 0", valid(), [=](const Expect& x) {
    Mesh m = seed_sphere();
    const Mesh_snapshot before(m);
    DS::Intelligent_flow_status st;
    mesh_call(x, m, [&] {
      Flow f(m, c, CGAL::parameters::number_of_iterations(0));
      st = f.run();
    });
    REQUIRE(st.steps == 0);
    REQUIRE(before.same_as(m));
  });
  add(t, fl, "Intelligent_flow_3::step", Kind::nan, "a speed that is NaN", runtime_error({"Intelligent_flow_3", "not finite"}),
      [](const Expect& x) {
        Mesh m = seed_sphere();
        auto nan_speed = [](const DS::Front_point<K>& q) { return q.position.x() > 1 ? nan_value : 0.1; };
        DS::Intelligent_flow_3<Mesh, decltype(nan_speed), CGAL::Sequential_tag> f(m, nan_speed);
        mesh_call(x, m, [&] { f.step(); });
      });
  add(t, fl, "Intelligent_flow_3::step", Kind::out_of_range, "a time step far above the stable one",
      runtime_error({"Intelligent_flow_3", "two target edge lengths"}), [](const Expect& x) {
        Mesh m = seed_sphere();
        DS::Intelligent_flow_3<Mesh, DS::Constant_speed, CGAL::Sequential_tag> f(m, DS::Constant_speed(1), DSP::time_step(100.0));
        mesh_call(x, m, [&] { f.step(); });
      });
  add(t, fl, "Intelligent_flow_3::refine", Kind::out_of_range, "7 levels", invalid_argument({"Intelligent_flow_3", "refine", "at most 6"}),
      [=](const Expect& x) {
        Mesh m = seed_sphere();
        Flow f(m, c);
        mesh_call(x, m, [&] { f.refine(7); });
      });
  add(t, fl, "evolve_surface", Kind::nan, "a NaN vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(), nan_value);
    mesh_call(x, m, [&] { DS::evolve_surface(m, c); });
  });
  add(t, fl, "evolve_surface", Kind::non_manifold, "an open mesh", error("closed"), [=](const Expect& x) {
    Mesh m = bowtie();
    mesh_call(x, m, [&] { DS::evolve_surface(m, c); });
  });
  add(t, fl, "add_seed_sphere", Kind::negative_size, "radius 0", invalid_argument({"add_seed_sphere", "'r'"}), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::add_seed_sphere(m, P3(0, 0, 0), 0, 1); });
  });
  add(t, fl, "add_seed_sphere", Kind::nan_parameter, "edge_length NaN", invalid_argument({"add_seed_sphere", "edge_length"}),
      [](const Expect& x) {
        Mesh m = tetrahedron();
        mesh_call(x, m, [&] { DS::add_seed_sphere(m, P3(0, 0, 0), 1, nan_value); });
      });
  add(t, fl, "add_seed_sphere", Kind::nan, "a NaN center", invalid_argument({"add_seed_sphere", "center"}), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::add_seed_sphere(m, P3(nan_value, 0, 0), 1, 1); });
  });
  add(t, fl, "add_seed_sphere", Kind::out_of_range, "an edge length 1e9 times below the radius",
      invalid_argument({"add_seed_sphere", "edge_length", "2^24 faces"}), [](const Expect& x) {
        Mesh m = tetrahedron();
        mesh_call(x, m, [&] { DS::add_seed_sphere(m, P3(0, 0, 0), 1, 1e-9); });
      });
  for(const double s : {1e12, 1e-12})
    add(t, fl, "add_seed_sphere", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "radius 1e12" : "radius 1e-12", valid(), [s](const Expect& x) {
      Mesh m;
      mesh_call(x, m, [&] { DS::add_seed_sphere(m, P3(s, 0, 0), s, s); });
      REQUIRE(CGAL::is_closed(m));
      for(auto u : m.vertices())
        REQUIRE(std::sqrt(CGAL::squared_distance(m.point(u), P3(s, 0, 0))) == Approx(s));
    });
  add(t, fl, "add_seed_box", Kind::coplanar, "a flat box", invalid_argument({"add_seed_box", "box"}), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::add_seed_box(m, CGAL::Bbox_3(0, 0, 0, 1, 1, 0), 0.5); });
  });
  add(t, fl, "add_seed_box", Kind::infinite, "an infinite box", invalid_argument({"add_seed_box", "box"}), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::add_seed_box(m, CGAL::Bbox_3(0, 0, 0, inf_value, 1, 1), 0.5); });
  });
  add(t, fl, "add_seed_box", Kind::negative_size, "edge_length -1", invalid_argument({"add_seed_box", "edge_length"}), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::add_seed_box(m, CGAL::Bbox_3(0, 0, 0, 1, 1, 1), -1); });
  });
  add(t, fl, "add_seed_box", Kind::out_of_range, "an edge length 1e9 times below the box",
      invalid_argument({"add_seed_box", "edge_length", "2^24 faces"}), [](const Expect& x) {
        Mesh m = tetrahedron();
        mesh_call(x, m, [&] { DS::add_seed_box(m, CGAL::Bbox_3(0, 0, 0, 1, 1, 1), 1e-9); });
      });
  add(t, fl, "make_image_surface_speed", Kind::nonpositive_weight, "sigma 0", invalid_argument({"make_image_surface_speed", "sigma"}),
      [](const Expect& x) { call(x, [] { DS::make_image_surface_speed(ball_image(8), 0.5, 1, 0); }); });
  add(t, fl, "make_image_surface_speed", Kind::nan_parameter, "iso NaN", invalid_argument({"make_image_surface_speed", "iso"}),
      [](const Expect& x) { call(x, [] { DS::make_image_surface_speed(ball_image(8), nan_value, 1, 1); }); });
  add(t, fl, "make_image_surface_speed", Kind::negative_size, "width -1", invalid_argument({"make_image_surface_speed", "width"}),
      [](const Expect& x) { call(x, [] { DS::make_image_surface_speed(ball_image(8), 0.5, 1, 1, -1); }); });
  add(t, fl, "make_image_surface_speed", Kind::single, "a constant image", invalid_argument({"make_image_surface_speed", "constant"}),
      [](const Expect& x) {
        const Image3 flat({4, 4, 4}, {1, 1, 1}, P3(0, 0, 0), std::vector<double>(64, 2.0));
        call(x, [&] { DS::make_image_surface_speed(flat, 0.5, 1, 1); });
      });
  add(t, fl, "automatic_seed_spheres", Kind::out_of_range, "low > high", invalid_argument({"automatic_seed_spheres", "'low' <= 'high'"}),
      [](const Expect& x) { call(x, [] { DS::automatic_seed_spheres(ball_image(8), 1.0, 0.0); }); });
  add(t, fl, "automatic_seed_spheres", Kind::nan_parameter, "low NaN", invalid_argument({"automatic_seed_spheres", "NaN"}),
      [](const Expect& x) { call(x, [] { DS::automatic_seed_spheres(ball_image(8), nan_value, 1.0); }); });
  add(t, fl, "automatic_seed_spheres", Kind::empty, "no voxel in the range", valid(), [](const Expect& x) {
    call(x, [] { REQUIRE(DS::automatic_seed_spheres(ball_image(8), 5.0, 6.0).empty()); });
  });
  add(t, fl, "automatic_seed_spheres", Kind::single, "a one-voxel image", valid(), [](const Expect& x) {
    const Image3 one({1, 1, 1}, {1, 1, 1}, P3(0, 0, 0), {1.0});
    call(x, [&] { REQUIRE(DS::automatic_seed_spheres(one, 0.5, 2.0, 1).size() == 1); });
  });
}

void add_balloon_cases(Table& t)
{
  const std::string bl = "intelligent_balloon.h";
  auto error = [](const std::string& what) { return invalid_argument({"Intelligent_balloon_3", what}); };
  // a cost whose gradient inflates: -(x - x_i) . n_i
  auto inflate = [](const DS::Balloon_vertex<K>& v, const P3& p) { return -((p - v.position) * v.normal); };
  using Balloon = DS::Intelligent_balloon_3<Mesh, decltype(inflate), CGAL::Sequential_tag>;
  add(t, bl, "Intelligent_balloon_3", Kind::empty, "an empty mesh", error("empty"), [=](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { Balloon b(m, inflate); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::non_manifold, "an open mesh", error("closed"), [=](const Expect& x) {
    Mesh m = pinched_tetrahedra();
    mesh_call(x, m, [&] { Balloon b(m, inflate); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::non_triangle, "a cube of quads", error("triangle"), [=](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { Balloon b(m, inflate); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::nan, "a NaN vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(), nan_value);
    mesh_call(x, m, [&] { Balloon b(m, inflate); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::nonpositive_weight, "descent_step 0", error("descent_step"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Balloon b(m, inflate, DSP::descent_step(0.0)); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::negative_size, "target_edge_length -1", error("target_edge_length"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Balloon b(m, inflate, DSP::target_edge_length(-1.0)); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::nan_parameter, "collision_distance NaN", error("collision_distance"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Balloon b(m, inflate, DSP::collision_distance(nan_value)); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::zero_iterations, "number_of_iterations 0", error("number_of_iterations"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Balloon b(m, inflate, CGAL::parameters::number_of_iterations(0)); });
  });
  add(t, bl, "Intelligent_balloon_3", Kind::out_of_range, "5 subdivision levels", error("number_of_subdivision_levels"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    mesh_call(x, m, [&] { Balloon b(m, inflate, DSP::number_of_subdivision_levels(5)); });
  });
  add(t, bl, "Intelligent_balloon_3::step", Kind::nan, "a cost that is NaN", runtime_error({"Intelligent_balloon_3", "not finite"}),
      [](const Expect& x) {
        Mesh m = seed_sphere();
        auto nan_cost = [](const DS::Balloon_vertex<K>&, const P3& p) { return p.x() > 1 ? nan_value : 0.0; };
        DS::Intelligent_balloon_3<Mesh, decltype(nan_cost), CGAL::Sequential_tag> b(m, nan_cost);
        mesh_call(x, m, [&] { b.step(); });
      });
  for(const double s : {1e12, 1e-12})
    add(t, bl, "Intelligent_balloon_3::run", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 2e12" : "a sphere of radius 2e-12",
        valid(), [=](const Expect& x) {
          Mesh m = scaled(seed_sphere(), s);
          DS::Intelligent_balloon_status st;
          mesh_call(x, m, [&] {
            Balloon b(m, inflate, CGAL::parameters::number_of_iterations(4));
            st = b.run();
          });
          REQUIRE(st.steps == 4);
          REQUIRE(CGAL::is_closed(m));
        });
  add(t, bl, "Intelligent_balloon_3::subdivide", Kind::out_of_range, "a fifth level", error("at most 4"), [=](const Expect& x) {
    Mesh m = seed_sphere();
    Balloon b(m, inflate, CGAL::parameters::number_of_iterations(1));
    for(int i = 0; i < 4; ++i)
      b.subdivide();
    mesh_call(x, m, [&] { b.subdivide(); });
  });
  add(t, bl, "inflate_balloon", Kind::disconnected, "two spheres", valid(), [=](const Expect& x) {
    Mesh m = two_spheres(2, 8);
    mesh_call(x, m, [&] { DS::inflate_balloon(m, inflate, CGAL::parameters::number_of_iterations(2)); });
    REQUIRE(DS::mesh_topology(m).components == 2);
  });
  add(t, bl, "inflate_balloon", Kind::nan, "an infinite vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(), inf_value);
    mesh_call(x, m, [&] { DS::inflate_balloon(m, inflate); });
  });
  // the cost terms
  add(t, bl, "Curvature_constraint", Kind::empty, "a vertex without a ring", valid(), [](const Expect& x) {
    DS::Balloon_vertex<K> v;
    v.position = P3(0, 0, 0);
    v.normal = V3(0, 0, 1);
    call(x, [&] { REQUIRE(DS::Curvature_constraint<K>()(v, P3(1, 0, 0)) == 0); });
  });
  add(t, bl, "Angular_constraint", Kind::duplicate, "a ring of coincident points", valid(), [](const Expect& x) {
    DS::Balloon_vertex<K> v;
    v.position = P3(0, 0, 0);
    v.normal = V3(0, 0, 1);
    v.ring = std::vector<P3>(6, P3(1, 0, 0));
    call(x, [&] { REQUIRE(std::isfinite(DS::Angular_constraint<K>()(v, P3(0, 0, 0)))); });
  });
  add(t, bl, "Deformation_potential", Kind::huge, "a vertex at 1e12", valid(), [](const Expect& x) {
    DS::Balloon_vertex<K> v;
    v.position = P3(1e12, 0, 0);
    v.normal = V3(1, 0, 0);
    auto s = [](const P3&) { return 1.0; };
    call(x, [&] { REQUIRE(DS::Deformation_potential<K, decltype(s)>(s)(v, P3(1e12 + 1, 0, 0)) == Approx(-1)); });
  });
  auto d = [](const P3& p) { return p.x(); };
  add(t, bl, "Boundary_constraint", Kind::nonpositive_weight, "band 0", invalid_argument({"Boundary_constraint", "band"}), [=](const Expect& x) {
    call(x, [&] { DS::Boundary_constraint<K, decltype(d)> b(d, 0); });
  });
  add(t, bl, "Boundary_constraint", Kind::nan_parameter, "band NaN", invalid_argument({"Boundary_constraint", "band"}), [=](const Expect& x) {
    call(x, [&] { DS::Boundary_constraint<K, decltype(d)> b(d, nan_value); });
  });
  add(t, bl, "Balloon_cost_function", Kind::nonpositive_weight, "a negative weight", invalid_argument({"Balloon_cost_function", "boundary_weight"}),
      [=](const Expect& x) {
        auto s = [](const P3&) { return 1.0; };
        using D = DS::Deformation_potential<K, decltype(s)>;
        using B = DS::Boundary_constraint<K, decltype(d)>;
        call(x, [&] { DS::Balloon_cost_function<K, D, B> f(D(s), B(d), DS::Curvature_constraint<K>(), DS::Angular_constraint<K>(), {{1, -1, 1, 1}}); });
      });
  add(t, bl, "Balloon_cost_function", Kind::nan_parameter, "a NaN weight", invalid_argument({"Balloon_cost_function", "deformation_weight"}),
      [=](const Expect& x) {
        auto s = [](const P3&) { return 1.0; };
        using D = DS::Deformation_potential<K, decltype(s)>;
        using B = DS::Boundary_constraint<K, decltype(d)>;
        call(x, [&] { DS::Balloon_cost_function<K, D, B> f(D(s), B(d), DS::Curvature_constraint<K>(), DS::Angular_constraint<K>(), {{nan_value, 1, 1, 1}}); });
      });
  add(t, bl, "make_image_balloon_cost", Kind::nan_parameter, "iso NaN", invalid_argument({"make_image_balloon_cost", "iso"}),
      [](const Expect& x) {
        const Image3 im = ball_image(8);
        call(x, [&] { DS::make_image_balloon_cost(im, nan_value); });
      });
  add(t, bl, "make_image_balloon_cost", Kind::nonpositive_weight, "transition_width 0", invalid_argument({"make_image_balloon_cost", "transition_width"}),
      [](const Expect& x) {
        const Image3 im = ball_image(8);
        call(x, [&] { DS::make_image_balloon_cost(im, 0.5, DSP::transition_width(0)); });
      });
  add(t, bl, "make_image_balloon_cost", Kind::negative_size, "curvature_weight -1", invalid_argument({"make_image_balloon_cost", "curvature_weight"}),
      [](const Expect& x) {
        const Image3 im = ball_image(8);
        call(x, [&] { DS::make_image_balloon_cost(im, 0.5, DSP::curvature_weight(-1)); });
      });
  add(t, bl, "make_point_set_balloon_cost", Kind::single, "one point", invalid_argument({"make_point_set_balloon_cost", "at least 2"}),
      [](const Expect& x) {
        const Field f(std::vector<P3>{P3(0, 0, 0)});
        call(x, [&] { DS::make_point_set_balloon_cost(f); });
      });
  add(t, bl, "make_point_set_balloon_cost", Kind::duplicate, "20 copies of a point", invalid_argument({"make_point_set_balloon_cost", "transition_width"}),
      [](const Expect& x) {
        const Field f(repeated(P3(1, 1, 1), 20));
        call(x, [&] { DS::make_point_set_balloon_cost(f); });
      });
  add(t, bl, "Image_inflation", Kind::nonpositive_weight, "w = 0", invalid_argument({"Image_inflation", "'w'"}), [](const Expect& x) {
    const Image3 im = ball_image(8);
    call(x, [&] { DS::Image_inflation<K> s(im, 0.5, 0); });
  });
  add(t, bl, "Image_inflation", Kind::nan_parameter, "iso NaN", invalid_argument({"Image_inflation", "'iso'"}), [](const Expect& x) {
    const Image3 im = ball_image(8);
    call(x, [&] { DS::Image_inflation<K> s(im, nan_value, 1); });
  });
  add(t, bl, "Image_boundary_distance", Kind::nan_parameter, "iso NaN", invalid_argument({"Image_boundary_distance", "'iso'"}),
      [](const Expect& x) {
        const Image3 im = ball_image(8);
        call(x, [&] { DS::Image_boundary_distance<K> s(im, nan_value); });
      });
  add(t, bl, "Point_set_inflation", Kind::nonpositive_weight, "w = 0", invalid_argument({"Point_set_inflation", "'w'"}), [](const Expect& x) {
    const Field f(sphere_points(20));
    call(x, [&] { DS::Point_set_inflation<K, CGAL::Sequential_tag> s(f, 0); });
  });
  add(t, bl, "Point_set_boundary_distance", Kind::negative_size, "w = -1", invalid_argument({"Point_set_boundary_distance", "'w'"}),
      [](const Expect& x) {
        const Field f(sphere_points(20));
        call(x, [&] { DS::Point_set_boundary_distance<K, CGAL::Sequential_tag> s(f, -1); });
      });
  add(t, bl, "automatic_seed_spheres (points)", Kind::negative_size, "cell -1", invalid_argument({"automatic_seed_spheres", "cell"}),
      [](const Expect& x) {
        const Field f(sphere_points(100));
        call(x, [&] { DS::automatic_seed_spheres(f, -1.0); });
      });
  add(t, bl, "automatic_seed_spheres (points)", Kind::out_of_range, "a cell 1e-9 of the extent", invalid_argument({"automatic_seed_spheres", "cell"}),
      [](const Expect& x) {
        const Field f(sphere_points(100));
        call(x, [&] { DS::automatic_seed_spheres(f, 1e-9); });
      });
  add(t, bl, "automatic_seed_spheres (points)", Kind::coplanar, "a flat grid of points (no inside)", valid(), [](const Expect& x) {
    const Field f(plane_points(10));
    call(x, [&] { REQUIRE(DS::automatic_seed_spheres(f).empty()); });
  });
  add(t, bl, "automatic_seed_spheres (points)", Kind::single, "one point", valid(), [](const Expect& x) {
    const Field f(std::vector<P3>{P3(0, 0, 0)});
    call(x, [&] { REQUIRE(DS::automatic_seed_spheres(f).empty()); });
  });
  add(t, bl, "automatic_seed_spheres (points)", Kind::huge, "a sphere of points of radius 1e12", valid(), [](const Expect& x) {
    const Field f(sphere_points(400, 1e12));
    call(x, [&] {
      const auto seeds = DS::automatic_seed_spheres(f);
      REQUIRE(seeds.size() == 1);
      REQUIRE(std::sqrt(CGAL::squared_distance(seeds[0].center(), P3(0, 0, 0))) < 0.5e12);
    });
  });
}

void add_tracking_cases(Table& t)
{
  const std::string st = "shape_tracking.h";
  using Tracker = DS::Surface_tracker_3<Mesh, CGAL::Sequential_tag>;
  auto error = [](const std::string& what) { return invalid_argument({"Surface_tracker_3", what}); };
  add(t, st, "Surface_tracker_3", Kind::empty, "an empty mesh", error("empty"), [=](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { Tracker tr(m); });
  });
  add(t, st, "Surface_tracker_3", Kind::non_manifold, "an open mesh", error("closed"), [=](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { Tracker tr(m); });
  });
  add(t, st, "Surface_tracker_3", Kind::nan, "a NaN vertex", error("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(seed_sphere(3, P3(6, 6, 6)), nan_value);
    mesh_call(x, m, [&] { Tracker tr(m); });
  });
  add(t, st, "Surface_tracker_3", Kind::negative_size, "target_edge_length -1", error("target_edge_length"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    mesh_call(x, m, [&] { Tracker tr(m, DSP::target_edge_length(-1.0)); });
  });
  add(t, st, "Surface_tracker_3", Kind::zero_iterations, "number_of_iterations 0", error("number_of_iterations"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    mesh_call(x, m, [&] { Tracker tr(m, CGAL::parameters::number_of_iterations(0u)); });
  });
  add(t, st, "Surface_tracker_3", Kind::nonpositive_weight, "velocity 0", error("velocity"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    mesh_call(x, m, [&] { Tracker tr(m, DSP::velocity(0.0)); });
  });
  add(t, st, "Surface_tracker_3", Kind::nan_parameter, "smoothing_sigma NaN", error("smoothing_sigma"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    mesh_call(x, m, [&] { Tracker tr(m, DSP::smoothing_sigma(nan_value)); });
  });
  add(t, st, "Surface_tracker_3::track", Kind::nan_parameter, "iso NaN", error("iso"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    Tracker tr(m);
    const Image3 im = ball_image(12);
    mesh_call(x, m, [&] { tr.track(im, nan_value); });
    REQUIRE(tr.frames().empty());
  });
  // the error names make_image_surface_speed, which track() calls for the frame's speed; the mesh is
  // unchanged
  add(t, st, "Surface_tracker_3::track", Kind::single, "a constant image", invalid_argument({"make_image_surface_speed", "constant"}),
      [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    Tracker tr(m);
    const Image3 flat({12, 12, 12}, {1, 1, 1}, P3(0, 0, 0), std::vector<double>(1728, 1.0));
    mesh_call(x, m, [&] { tr.track(flat, 0.5); });
  });
  add(t, st, "Surface_tracker_3::track", Kind::out_of_range, "a frame that does not hold the surface", error("domain"), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(30, 30, 30));
    Tracker tr(m);
    const Image3 im = ball_image(12);
    mesh_call(x, m, [&] { tr.track(im, 0.5); });
  });
  add(t, st, "Surface_tracker_3::track", Kind::tiny, "a frame of voxels of 1e-12", valid(), [=](const Expect& x) {
    Mesh m = scaled(seed_sphere(3, P3(6, 6, 6)), 1e-12);
    Tracker tr(m, CGAL::parameters::number_of_iterations(5u));
    const Image3 im = ball_image(12, 1e-12);
    mesh_call(x, m, [&] { tr.track(im, 0.5); });
    REQUIRE(tr.frames().size() == 1);
    REQUIRE(CGAL::is_closed(m));
  });
  add(t, st, "Surface_tracker_3::track_speed", Kind::nan, "a speed that is NaN", runtime_error({"not finite"}), [=](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    Tracker tr(m);
    auto nan_speed = [](const DS::Front_point<K>&) { return nan_value; };
    mesh_call(x, m, [&] { tr.track_speed(nan_speed); });
  });
  add(t, st, "Surface_tracker_3::track_speed", Kind::out_of_range, "a domain that does not hold the surface",
      error("domain"), [=](const Expect& x) {
        Mesh m = seed_sphere(3, P3(6, 6, 6));
        Tracker tr(m);
        mesh_call(x, m, [&] { tr.track_speed(DS::Constant_speed(0), CGAL::Bbox_3(20, 20, 20, 30, 30, 30)); });
      });
  add(t, st, "track_surface", Kind::empty, "no frame", invalid_argument({"track_surface", "no frames"}), [](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    std::vector<Mesh> surfaces;
    mesh_call(x, m, [&] { DS::track_surface(std::vector<Image3>{}, 0.5, m, std::back_inserter(surfaces)); });
    REQUIRE(surfaces.empty());
  });
  add(t, st, "track_surface", Kind::nan_parameter, "iso NaN", invalid_argument({"track_surface", "iso"}), [](const Expect& x) {
    Mesh m = seed_sphere(3, P3(6, 6, 6));
    std::vector<Mesh> surfaces;
    mesh_call(x, m, [&] { DS::track_surface(std::vector<Image3>{ball_image(12)}, nan_value, m, std::back_inserter(surfaces)); });
  });
  add(t, st, "track_surface", Kind::empty, "an empty mesh and a first frame without object", invalid_argument({"track_surface", "no voxel above"}),
      [](const Expect& x) {
        Mesh m;
        std::vector<Mesh> surfaces;
        const Image3 dark({12, 12, 12}, {1, 1, 1}, P3(0, 0, 0), std::vector<double>(1728, 0.0));
        mesh_call(x, m, [&] { DS::track_surface(std::vector<Image3>{dark}, 0.5, m, std::back_inserter(surfaces)); });
      });
  add(t, st, "track_surface", Kind::negative_size, "target_edge_length -1", invalid_argument({"target_edge_length"}), [](const Expect& x) {
    Mesh m;
    std::vector<Mesh> surfaces;
    mesh_call(x, m, [&] {
      DS::track_surface(std::vector<Image3>{ball_image(12)}, 0.5, m, std::back_inserter(surfaces), DSP::target_edge_length(-1.0));
    });
  });
}

} // namespace ds_bad_input
