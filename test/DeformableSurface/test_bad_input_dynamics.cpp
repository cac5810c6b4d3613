// Copyright (c) 2026 DeformableSurface contributors.
// The bad-input table's cases of the planar models and the dynamics (see test_bad_input.h).

#include "test_bad_input.h"

namespace ds_bad_input {

void add_snake_cases(Table& t)
{
  const std::string ac = "active_contour_2.h";
  auto error = [](const std::string& what) { return invalid_argument({"Active_contour_2", what}); };
  add(t, ac, "snake_image_potential", Kind::negative_size, "smoothing_sigma -1", invalid_argument({"snake_image_potential", "smoothing_sigma"}),
      [](const Expect& x) { call(x, [] { DS::snake_image_potential(disc_image(16), DSP::smoothing_sigma(-1.)); }); });
  add(t, ac, "snake_image_potential", Kind::nan_parameter, "edge_weight NaN", invalid_argument({"snake_image_potential", "finite"}),
      [](const Expect& x) { call(x, [] { DS::snake_image_potential(disc_image(16), DSP::edge_weight(nan_value)); }); });
  add(t, ac, "snake_image_potential", Kind::single, "a one-pixel image", valid(), [](const Expect& x) {
    const Image2 one({1, 1}, {1, 1}, P2(0, 0), {1.0});
    call(x, [&] { REQUIRE(is_finite_image(DS::snake_image_potential(one))); });
  });
  add(t, ac, "snake_image_potential", Kind::tiny, "pixels of 1e-12 (sigma of 1e12 pixels)",
      invalid_argument({"Image_field_2::gaussian_smoothed", "sigma"}),
      [](const Expect& x) { call(x, [] { DS::snake_image_potential(disc_image(16, 1e-12), DSP::smoothing_sigma(1.0)); }); });
  add(t, ac, "Active_contour_2", Kind::empty, "no point", error("0 points"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(std::vector<P2>{}, im); });
  });
  add(t, ac, "Active_contour_2", Kind::single, "two points of a closed snake", error("at least 3"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(std::vector<P2>{P2(0, 0), P2(1, 0)}, im); });
  });
  add(t, ac, "Active_contour_2", Kind::nan, "a NaN point", error("point 1 is not finite"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(std::vector<P2>{P2(0, 0), P2(nan_value, 0), P2(1, 1)}, im); });
  });
  add(t, ac, "Active_contour_2", Kind::infinite, "an infinite point", error("point 0 is not finite"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(std::vector<P2>{P2(inf_value, 0), P2(0, 0), P2(1, 1)}, im); });
  });
  add(t, ac, "Active_contour_2", Kind::duplicate, "a contour of one repeated point", valid(), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] {
      Snake s(std::vector<P2>(10, P2(12, 12)), im, CGAL::parameters::number_of_iterations(20));
      s.run();
      REQUIRE(finite_points(s.points()));
    });
  });
  add(t, ac, "Active_contour_2", Kind::collinear, "a closed contour on a line", valid(), [](const Expect& x) {
    const Image2 im = disc_image(32);
    std::vector<P2> line;
    for(int i = 0; i < 10; ++i)
      line.emplace_back(5 + i, 5 + i);
    call(x, [&] {
      Snake s(line, im, CGAL::parameters::number_of_iterations(20));
      s.run();
      REQUIRE(finite_points(s.points()));
    });
  });
  for(const double s : {1e12, 1e-12})
    add(t, ac, "Active_contour_2::run", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "an image and a contour at 1e12" : "an image and a contour at 1e-12",
        valid(), [s](const Expect& x) {
          const Image2 im = disc_image(32, s);
          call(x, [&] {
            Snake snake(circle_2(P2(15.5 * s, 15.5 * s), 12 * s, 40), im,
                        DSP::time_step(1.0, DSP::maximum_move(0.5 * s, DSP::point_spacing(0.0, CGAL::parameters::number_of_iterations(30)))));
            snake.run();
            REQUIRE(finite_points(snake.points()));
            for(const P2& p : snake.points())
              REQUIRE(std::abs(p.x() / s - 15.5) < 14);
          });
        });
  add(t, ac, "Active_contour_2", Kind::negative_size, "tension_weight -1", error("tension_weight"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::tension_weight(-1.)); });
  });
  add(t, ac, "Active_contour_2", Kind::infinite, "rigidity_weight infinity", error("rigidity_weight"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::rigidity_weight(inf_value)); });
  });
  add(t, ac, "Active_contour_2", Kind::nonpositive_weight, "time_step 0", error("time_step"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::time_step(0.)); });
  });
  add(t, ac, "Active_contour_2", Kind::nonpositive_weight, "viscosity 0 and mass 0", error("'viscosity' or 'mass'"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::viscosity(0., DSP::mass(0.))); });
  });
  add(t, ac, "Active_contour_2", Kind::nan_parameter, "balloon_weight NaN", error("balloon_weight"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::balloon_weight(nan_value)); });
  });
  add(t, ac, "Active_contour_2", Kind::zero_iterations, "number_of_iterations 0", error("number_of_iterations"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, CGAL::parameters::number_of_iterations(0)); });
  });
  add(t, ac, "Active_contour_2", Kind::negative_size, "point_spacing -2", error("point_spacing"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { Snake s(circle_2(P2(16, 16), 8, 20), im, DSP::point_spacing(-2.)); });
  });
  add(t, ac, "Active_contour_2::set_points", Kind::single, "one point", error("at least 3"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 20), im);
    const auto before = s.points();
    call(x, [&] { s.set_points(std::vector<P2>{P2(0, 0)}); });
    REQUIRE(same_points(before, s.points()));
  });
  add(t, ac, "Active_contour_2::set_points", Kind::nan, "a NaN point", error("not finite"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 20), im);
    const auto before = s.points();
    call(x, [&] { s.set_points(std::vector<P2>{P2(0, 0), P2(1, nan_value), P2(2, 2)}); });
    REQUIRE(same_points(before, s.points()));
  });
  add(t, ac, "Active_contour_2::set_weights", Kind::out_of_range, "too few weights", error("one alpha"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.set_weights(std::vector<double>{1, 1}, std::vector<double>{1, 1, 1}); });
  });
  add(t, ac, "Active_contour_2::set_weights", Kind::nan_parameter, "a NaN beta", error("beta"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.set_weights(std::vector<double>{1, 1, 1}, std::vector<double>{1, nan_value, 1}); });
  });
  add(t, ac, "Active_contour_2::add_anchor_spring", Kind::out_of_range, "a point index out of range", error("out of range"),
      [](const Expect& x) {
        const Image2 im = disc_image(32);
        Snake s(circle_2(P2(16, 16), 8, 3), im);
        call(x, [&] { s.add_anchor_spring(3, P2(0, 0), 1.); });
      });
  add(t, ac, "Active_contour_2::add_anchor_spring", Kind::negative_size, "stiffness -1", error("'k'"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.add_anchor_spring(0, P2(0, 0), -1.); });
  });
  add(t, ac, "Active_contour_2::move_anchor", Kind::empty, "no anchor spring", error("no anchor spring 0"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.move_anchor(0, P2(1, 1)); });
  });
  add(t, ac, "Active_contour_2::add_spring", Kind::out_of_range, "a point index out of range", error("out of range"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.add_spring(0, 7, 1.); });
  });
  add(t, ac, "Active_contour_2::add_repulsion", Kind::nan, "a NaN centre", error("repulsion centre"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.add_repulsion(P2(nan_value, 0), 1.); });
  });
  add(t, ac, "Active_contour_2::move_repulsion", Kind::empty, "no repulsion", error("no repulsion 0"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    Snake s(circle_2(P2(16, 16), 8, 3), im);
    call(x, [&] { s.move_repulsion(0, P2(1, 1)); });
  });
  add(t, ac, "Active_contour_2::step", Kind::nan, "a potential whose gradient is NaN", runtime_error({"Active_contour_2", "not finite"}),
      [](const Expect& x) {
        struct Nan_field
        {
          double value(const P2&) const { return 0; }
          V2 gradient(const P2&) const { return V2(nan_value, 0); }
        } bad;
        DS::Active_contour_2<K, Nan_field> s(circle_2(P2(16, 16), 8, 8), bad);
        const auto before = s.points();
        call(x, [&] { s.step(); });
        REQUIRE(same_points(before, s.points()));
      });
  add(t, ac, "Active_contour_2::set_balloon_modulation", Kind::nan, "a modulation that is NaN", runtime_error({"Active_contour_2", "not finite"}),
      [](const Expect& x) {
        const Image2 im = disc_image(32);
        Snake s(circle_2(P2(16, 16), 8, 8), im, DSP::balloon_weight(1.0));
        s.set_balloon_modulation([](const P2&) { return nan_value; });
        const auto before = s.points();
        call(x, [&] { s.step(); });
        REQUIRE(same_points(before, s.points()));
      });
  add(t, ac, "evolve_active_contour", Kind::single, "two points", error("at least 3"), [](const Expect& x) {
    const Image2 im = disc_image(32);
    std::vector<P2> contour{P2(0, 0), P2(1, 1)};
    const auto before = contour;
    call(x, [&] { DS::evolve_active_contour<K>(contour, im); });
    REQUIRE(same_points(before, contour));
  });
  add(t, ac, "track_active_contour", Kind::empty, "no frame", invalid_argument({"track_active_contour", "empty"}), [](const Expect& x) {
    std::vector<std::vector<P2> > tracks;
    call(x, [&] { DS::track_active_contour<K>(circle_2(P2(16, 16), 8, 20), std::vector<Image2>(), std::back_inserter(tracks)); });
    REQUIRE(tracks.empty());
  });

  // ---- topology_adaptive_snake_2.h
  const std::string ts = "topology_adaptive_snake_2.h";
  auto terror = [](const std::string& what) { return invalid_argument({"Topology_adaptive_snake_2", what}); };
  using Contours = std::vector<std::vector<P2> >;
  add(t, ts, "Topology_adaptive_snake_2", Kind::empty, "no contour", terror("no contour"), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { T_snake s(Contours{}, im); });
  });
  add(t, ts, "Topology_adaptive_snake_2", Kind::single, "a contour of two points", terror("at least 3"), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { T_snake s(Contours{{P2(1, 1), P2(2, 1)}}, im); });
  });
  add(t, ts, "Topology_adaptive_snake_2", Kind::nan, "a NaN point", terror("not finite"), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { T_snake s(Contours{{P2(1, 1), P2(nan_value, 1), P2(2, 2)}}, im); });
  });
  add(t, ts, "Topology_adaptive_snake_2", Kind::nonpositive_weight, "grid_spacing 0", terror("grid_spacing"), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { T_snake s(Contours{circle_2(P2(16, 16), 8, 20)}, im, DSP::grid_spacing(0.)); });
  });
  add(t, ts, "Topology_adaptive_snake_2", Kind::zero_iterations, "reparameterization_period 0", terror("reparameterization_period"),
      [=](const Expect& x) {
        const Image2 im = disc_image(32);
        call(x, [&] { T_snake s(Contours{circle_2(P2(16, 16), 8, 20)}, im, DSP::reparameterization_period(0u)); });
      });
  add(t, ts, "Topology_adaptive_snake_2", Kind::out_of_range, "a contour outside the domain", terror("leaves the domain"), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] { T_snake s(Contours{circle_2(P2(16, 16), 8, 20)}, im, DSP::domain(CGAL::Bbox_2(0, 0, 10, 10))); });
  });
  add(t, ts, "Topology_adaptive_snake_2", Kind::huge, "a contour of radius 1e12 on the default grid", terror("grid"), [=](const Expect& x) {
    const Image2 im = disc_image(32, 1e12);
    call(x, [&] { T_snake s(Contours{circle_2(P2(16e12, 16e12), 8e12, 20)}, im); });
  });
  add(t, ts, "Topology_adaptive_snake_2::run", Kind::huge, "a contour of radius 1e12 on a grid of 2e12", valid(), [=](const Expect& x) {
    const Image2 im = disc_image(32, 1e12);
    call(x, [&] {
      T_snake s(Contours{circle_2(P2(15.5e12, 15.5e12), 12e12, 40)}, im,
                DSP::grid_spacing(2e12, DSP::maximum_move(1e12, CGAL::parameters::number_of_iterations(20u))));
      s.run();
      for(const auto& c : s.contours())
        REQUIRE(finite_points(c));
    });
  });
  add(t, ts, "Topology_adaptive_snake_2::run", Kind::tiny, "a contour of radius 1e-12 on the default grid (below a cell)", valid(),
      [=](const Expect& x) {
        const Image2 im = disc_image(32, 1e-12);
        call(x, [&] {
          T_snake s(Contours{circle_2(P2(15.5e-12, 15.5e-12), 12e-12, 40)}, im, CGAL::parameters::number_of_iterations(10u));
          const auto st = s.run();
          for(const auto& c : s.contours())
            REQUIRE(finite_points(c));
          REQUIRE(st.steps <= 10);
        });
      });
  add(t, ts, "Topology_adaptive_snake_2::run", Kind::disconnected, "two contours", valid(), [=](const Expect& x) {
    const Image2 im = disc_image(32);
    call(x, [&] {
      T_snake s(Contours{circle_2(P2(9, 16), 4, 20), circle_2(P2(23, 16), 4, 20)}, im, CGAL::parameters::number_of_iterations(10u));
      s.run();
      REQUIRE(s.number_of_contours() >= 1);
    });
  });
  add(t, ts, "Topology_adaptive_snake_2::step", Kind::nan, "a potential whose gradient is NaN",
      runtime_error({"Topology_adaptive_snake_2", "not finite"}), [=](const Expect& x) {
        struct Nan_field
        {
          double value(const P2&) const { return 0; }
          V2 gradient(const P2&) const { return V2(nan_value, 0); }
        } bad;
        DS::Topology_adaptive_snake_2<K, Nan_field> s(Contours{circle_2(P2(16, 16), 8, 20)}, bad);
        call(x, [&] { s.step(); });
      });
  add(t, ts, "Image_threshold_inflation", Kind::nan_parameter, "threshold NaN", invalid_argument({"Image_threshold_inflation", "threshold"}),
      [](const Expect& x) {
        const Image2 im = disc_image(16);
        call(x, [&] { DS::Image_threshold_inflation<K> q(im, nan_value); });
      });
}

void add_dynamics_cases(Table& t)
{
  // ---- lagrangian_dynamics.h
  const std::string ld = "lagrangian_dynamics.h";
  auto lerror = [](const std::string& what) { return invalid_argument({"Lagrangian_dynamics_3", what}); };
  add(t, ld, "Lagrangian_dynamics_3", Kind::empty, "an empty mesh", lerror("empty"), [=](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { Dynamics d(m); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::non_triangle, "a cube of quads", lerror("not a triangle"), [=](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { Dynamics d(m); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::degenerate_face, "a face of zero area", lerror("degenerate"), [=](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(1));
    mesh_call(x, m, [&] { Dynamics d(m); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::nan, "a NaN vertex", lerror("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(sheet(4), nan_value);
    mesh_call(x, m, [&] { Dynamics d(m); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::nonpositive_weight, "mass 0", lerror("mass"), [=](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { Dynamics d(m, DSP::mass(0.)); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::nan_parameter, "time_step NaN", lerror("time_step"), [=](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { Dynamics d(m, DSP::time_step(nan_value)); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::zero_iterations, "number_of_iterations 0", lerror("number_of_iterations"), [=](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { Dynamics d(m, CGAL::parameters::number_of_iterations(0)); });
  });
  add(t, ld, "Lagrangian_dynamics_3", Kind::non_manifold, "a bowtie", valid(), [=](const Expect& x) {
    Mesh m = bowtie();
    mesh_call(x, m, [&] {
      Dynamics d(m, CGAL::parameters::number_of_iterations(5));
      d.set_vertex_force(*m.vertices().begin(), V3(0, 0, 1));
      d.run();
    });
  });
  for(const double s : {1e12, 1e-12})
    add(t, ld, "Lagrangian_dynamics_3::run", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sheet of side 1e12" : "a sheet of side 1e-12", valid(),
        [=](const Expect& x) {
          Mesh m = sheet(4, s);
          mesh_call(x, m, [&] {
            Dynamics d(m, CGAL::parameters::number_of_iterations(10));
            d.set_fixed(vertex_descriptor(0));
            d.set_vertex_force(vertex_descriptor(15), V3(0, 0, s));
            d.run();
          });
          REQUIRE(m.point(vertex_descriptor(15)).z() > 0);
        });
  add(t, ld, "Lagrangian_dynamics_3::add_anchor_spring", Kind::infinite, "an infinite anchor", lerror("anchor"), [=](const Expect& x) {
    Mesh m = sheet(4);
    Dynamics d(m);
    call(x, [&] { d.add_anchor_spring(vertex_descriptor(0), P3(0, 0, inf_value), 1.); });
  });
  add(t, ld, "Lagrangian_dynamics_3::add_anchor_spring", Kind::nonpositive_weight, "stiffness 0", lerror("'k'"), [=](const Expect& x) {
    Mesh m = sheet(4);
    Dynamics d(m);
    call(x, [&] { d.add_anchor_spring(vertex_descriptor(0), P3(0, 0, 1), 0.); });
  });
  add(t, ld, "Lagrangian_dynamics_3::add_anchor_spring", Kind::out_of_range, "a vertex that is not in the mesh", lerror("not one of the mesh"),
      [=](const Expect& x) {
        Mesh m = sheet(4);
        Dynamics d(m);
        call(x, [&] { d.add_anchor_spring(vertex_descriptor(1000), P3(0, 0, 1), 1.); });
      });
  add(t, ld, "Lagrangian_dynamics_3::set_vertex_force", Kind::nan, "a NaN force", lerror("not finite"), [=](const Expect& x) {
    Mesh m = sheet(4);
    Dynamics d(m);
    call(x, [&] { d.set_vertex_force(vertex_descriptor(0), V3(nan_value, 0, 0)); });
  });
  add(t, ld, "Lagrangian_dynamics_3::move_anchor", Kind::empty, "no anchor spring", lerror("no anchor spring"), [=](const Expect& x) {
    Mesh m = sheet(4);
    Dynamics d(m);
    call(x, [&] { d.move_anchor(3, P3(0, 0, 0)); });
  });
  add(t, ld, "Lagrangian_dynamics_3::step", Kind::nan, "a force field that is NaN", runtime_error({"Lagrangian_dynamics_3", "not finite"}),
      [=](const Expect& x) {
        Mesh m = sheet(4);
        Dynamics d(m);
        d.set_force_field([](const P3&, const V3&) { return V3(nan_value, 0, 0); });
        mesh_call(x, m, [&] { d.step(); });
      });
  add(t, ld, "Lagrangian_dynamics_3::static_solution", Kind::empty, "nothing fixed: a singular stiffness",
      runtime_error({"Lagrangian_dynamics_3", "singular"}), [=](const Expect& x) {
        Mesh m = sheet(4);
        Dynamics d(m);
        call(x, [&] { d.static_solution(); });
      });

  // ---- dynamic_subdivision_surface.h
  const std::string dss = "dynamic_subdivision_surface.h";
  auto derror = [](const std::string& what) { return invalid_argument({"Dynamic_subdivision_surface_3", what}); };
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::empty, "an empty control mesh", derror("empty"), [=](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { Dss s(m); });
  });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::non_triangle, "a cube of quads", derror("not a triangle"), [=](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { Dss s(m); });
  });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::infinite, "an infinite vertex", derror("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(sheet(3), inf_value);
    mesh_call(x, m, [&] { Dss s(m); });
  });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::zero_iterations, "0 subdivision levels", derror("number_of_subdivision_levels"),
      [=](const Expect& x) {
        Mesh m = sheet(3);
        mesh_call(x, m, [&] { Dss s(m, DSP::number_of_subdivision_levels(0u)); });
      });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::out_of_range, "6 subdivision levels", derror("number_of_subdivision_levels"),
      [=](const Expect& x) {
        Mesh m = sheet(3);
        mesh_call(x, m, [&] { Dss s(m, DSP::number_of_subdivision_levels(6u)); });
      });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::negative_size, "mass -1", derror("mass"), [=](const Expect& x) {
    Mesh m = sheet(3);
    mesh_call(x, m, [&] { Dss s(m, DSP::mass(-1.)); });
  });
  add(t, dss, "Dynamic_subdivision_surface_3", Kind::degenerate_face, "a control face of zero area (the limit surface has none)", valid(),
      [=](const Expect& x) {
        Mesh m = with_degenerate_face(sphere(1));
        mesh_call(x, m, [&] {
          Dss s(m, CGAL::parameters::number_of_iterations(3));
          s.set_limit_force(0, V3(0, 0, 0.1));
          s.run();
          require_finite(s.limit_points());
        });
      });
  add(t, dss, "Dynamic_subdivision_surface_3::set_limit_force", Kind::out_of_range, "a limit point out of range", derror("out of range"),
      [=](const Expect& x) {
        Mesh m = sheet(3);
        Dss s(m);
        call(x, [&] { s.set_limit_force(100000, V3(0, 0, 1)); });
      });
  add(t, dss, "Dynamic_subdivision_surface_3::add_limit_spring", Kind::nan, "a NaN anchor", derror("anchor"), [=](const Expect& x) {
    Mesh m = sheet(3);
    Dss s(m);
    call(x, [&] { s.add_limit_spring(0, P3(0, 0, nan_value), 1.); });
  });
  add(t, dss, "Dynamic_subdivision_surface_3::step", Kind::nan, "a force field that is NaN",
      runtime_error({"Dynamic_subdivision_surface_3", "not finite"}), [=](const Expect& x) {
        Mesh m = sheet(3);
        Dss s(m);
        s.set_force_field([](const P3&, const V3&) { return V3(0, nan_value, 0); });
        mesh_call(x, m, [&] { s.step(); });
      });
  add(t, dss, "Dynamic_subdivision_surface_3::run", Kind::huge, "a sheet of side 1e12", valid(), [=](const Expect& x) {
    Mesh m = sheet(3, 1e12);
    mesh_call(x, m, [&] {
      Dss s(m, CGAL::parameters::number_of_iterations(5));
      s.set_fixed(vertex_descriptor(0));
      s.set_limit_force(0, V3(0, 0, 1e12));
      s.run();
      std::vector<P3> limit = s.limit_points();
      require_finite(limit);
    });
  });

  // ---- rubber_sweeper.h
  const std::string rs = "rubber_sweeper.h";
  add(t, rs, "Cubic_spline_trajectory_3", Kind::empty, "no point", invalid_argument({"Cubic_spline_trajectory_3", "degenerate"}),
      [](const Expect& x) { call(x, [] { Spline s(std::vector<P3>{}); }); });
  add(t, rs, "Cubic_spline_trajectory_3", Kind::duplicate, "two equal points", invalid_argument({"Cubic_spline_trajectory_3", "degenerate"}),
      [](const Expect& x) { call(x, [] { Spline s(std::vector<P3>{P3(1, 1, 1), P3(1, 1, 1)}); }); });
  add(t, rs, "Cubic_spline_trajectory_3", Kind::nan, "a NaN point", invalid_argument({"Cubic_spline_trajectory_3", "not finite"}),
      [](const Expect& x) { call(x, [] { Spline s(std::vector<P3>{P3(0, 0, 0), P3(nan_value, 0, 0)}); }); });
  add(t, rs, "Cubic_spline_trajectory_3", Kind::negative_size, "smoothing -1", invalid_argument({"Cubic_spline_trajectory_3", "smoothing"}),
      [](const Expect& x) { call(x, [] { Spline s(std::vector<P3>{P3(0, 0, 0), P3(1, 0, 0)}, -1); }); });
  add(t, rs, "Cubic_spline_trajectory_3", Kind::collinear, "points on a line", valid(), [](const Expect& x) {
    call(x, [] {
      const Spline s(line_points(10));
      REQUIRE(is_finite(s.point(0.5)));
      REQUIRE(std::abs(s.point(0.5).z()) < 1e-12);
    });
  });
  add(t, rs, "Cubic_spline_trajectory_3", Kind::huge, "points at 1e12", valid(), [](const Expect& x) {
    call(x, [] {
      const Spline s(scaled(line_points(5), 1e12));
      REQUIRE(is_finite(s.point(0.3)));
      REQUIRE(is_finite(s.second_derivative(0.3)));
    });
  });
  add(t, rs, "fit_sketch_trajectory", Kind::negative_size, "tolerance -1", invalid_argument({"fit_sketch_trajectory", "tolerance"}),
      [](const Expect& x) { call(x, [] { DS::fit_sketch_trajectory<K>(line_points(10), -1.0); }); });
  add(t, rs, "fit_sketch_trajectory", Kind::single, "one point", invalid_argument({"degenerate"}),
      [](const Expect& x) { call(x, [] { DS::fit_sketch_trajectory<K>(std::vector<P3>{P3(0, 0, 0)}, 0.1); }); });
  add(t, rs, "make_parametric_trajectory", Kind::nan, "a trajectory that is NaN, given to add_handle", invalid_argument({"add_handle", "non-finite"}),
      [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        auto bad = DS::make_parametric_trajectory<K>([](double) { return P3(nan_value, 0, 0); }, [](double) { return V3(1, 0, 0); },
                                                     [](double) { return V3(0, 0, 0); });
        mesh_call(x, m, [&] { sw.add_handle(vertex_descriptor(5), bad); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3", Kind::empty, "an empty mesh", invalid_argument({"Rubber_sweeper_deformation_3", "no vertex"}),
      [](const Expect& x) {
        Mesh m;
        mesh_call(x, m, [&] { Sweeper sw(m); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3", Kind::infinite, "an infinite vertex",
      invalid_argument({"Rubber_sweeper_deformation_3", "non-finite"}), [](const Expect& x) {
        Mesh m = with_first_x(sheet(4), inf_value);
        mesh_call(x, m, [&] { Sweeper sw(m); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::add_handle", Kind::out_of_range, "a vertex that is not in the mesh",
      invalid_argument({"add_handle", "not a vertex of the mesh"}), [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        mesh_call(x, m, [&] { sw.add_handle(vertex_descriptor(100000), Spline(std::vector<P3>{P3(0, 0, 0), P3(0, 0, 1)})); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::add_handle", Kind::nonpositive_weight, "index_factor 0", invalid_argument({"add_handle", "index_factor"}),
      [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        mesh_call(x, m, [&] { sw.add_handle(vertex_descriptor(5), Spline(std::vector<P3>{P3(0, 0, 0), P3(0, 0, 1)}), DSP::index_factor(0.0)); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::add_handle", Kind::single, "a trajectory that does not move", invalid_argument({"add_handle", "degenerate"}),
      [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        auto still = DS::make_parametric_trajectory<K>([](double) { return P3(0, 0, 0); }, [](double) { return V3(0, 0, 0); },
                                                       [](double) { return V3(0, 0, 0); });
        mesh_call(x, m, [&] { sw.add_handle(vertex_descriptor(5), still); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::deform", Kind::out_of_range, "s = 1.5", invalid_argument({"deform", "[0, 1]"}), [](const Expect& x) {
    Mesh m = sheet(4);
    Sweeper sw(m);
    sw.add_handle(vertex_descriptor(5), Spline(std::vector<P3>{m.point(vertex_descriptor(5)), P3(0.3, 0.3, 1)}));
    mesh_call(x, m, [&] { sw.deform(1.5); });
  });
  add(t, rs, "Rubber_sweeper_deformation_3::deform", Kind::nan_parameter, "s = NaN", invalid_argument({"deform", "[0, 1]"}), [](const Expect& x) {
    Mesh m = sheet(4);
    Sweeper sw(m);
    sw.add_handle(vertex_descriptor(5), Spline(std::vector<P3>{m.point(vertex_descriptor(5)), P3(0.3, 0.3, 1)}));
    mesh_call(x, m, [&] { sw.deform(nan_value); });
  });
  add(t, rs, "Rubber_sweeper_deformation_3::deform", Kind::empty, "no handle", valid(), [](const Expect& x) {
    Mesh m = sheet(4);
    const Mesh_snapshot before(m);
    Sweeper sw(m);
    mesh_call(x, m, [&] { sw.deform(1.0); });
    REQUIRE(before.same_as(m));
  });
  add(t, rs, "Rubber_sweeper_deformation_3::deform", Kind::disconnected, "a handle on one of two spheres", valid(), [](const Expect& x) {
    Mesh m = two_spheres();
    const P3 far = m.point(vertex_descriptor(m.number_of_vertices() - 1));
    Sweeper sw(m);
    const vertex_descriptor h(0);
    sw.add_handle(h, Spline(std::vector<P3>{m.point(h), m.point(h) + V3(0, 0, 0.5)}));
    mesh_call(x, m, [&] { sw.deform(1.0); });
    REQUIRE(m.point(vertex_descriptor(m.number_of_vertices() - 1)) == far); // the other component does not move
  });
  add(t, rs, "Rubber_sweeper_deformation_3::refine", Kind::negative_size, "maximum_edge_length -1",
      invalid_argument({"refine", "maximum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        mesh_call(x, m, [&] { sw.refine(-1.0); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::refine", Kind::non_triangle, "a cube of quads", invalid_argument({"refine", "not a triangle mesh"}),
      [](const Expect& x) {
        Mesh m = cube_of_quads();
        Sweeper sw(m);
        mesh_call(x, m, [&] { sw.refine(0.1); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::set_index_factor", Kind::out_of_range, "no handle 3", invalid_argument({"no handle 3"}),
      [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        call(x, [&] { sw.set_index_factor(3, 1.0); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::insert_locked_vertices", Kind::out_of_range, "a vertex that is not in the mesh",
      invalid_argument({"not a vertex"}), [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        call(x, [&] { sw.insert_locked_vertices(std::vector<vertex_descriptor>{vertex_descriptor(3), vertex_descriptor(100000)}); });
      });
  add(t, rs, "Rubber_sweeper_deformation_3::set_region_of_interest_distance", Kind::negative_size, "d = -1",
      invalid_argument({"region_of_interest_distance"}), [](const Expect& x) {
        Mesh m = sheet(4);
        Sweeper sw(m);
        sw.add_handle(vertex_descriptor(5), Spline(std::vector<P3>{m.point(vertex_descriptor(5)), P3(0.3, 0.3, 1)}));
        call(x, [&] { sw.set_region_of_interest_distance(0, -1.0); });
      });
  add(t, rs, "deform_by_rubber_sweeper", Kind::non_triangle, "a cube of quads", valid(), [](const Expect& x) {
    // documented: the sweep works on any polygon mesh (only refine() needs triangles)
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { DS::deform_by_rubber_sweeper(m, Spline(std::vector<P3>{m.point(vertex_descriptor(0)), P3(-1, -1, -1)})); });
  });
  add(t, rs, "deform_by_rubber_sweeper", Kind::tiny, "a sheet of side 1e-12", valid(), [](const Expect& x) {
    Mesh m = sheet(4, 1e-12);
    const P3 p = m.point(vertex_descriptor(5));
    mesh_call(x, m, [&] { DS::deform_by_rubber_sweeper(m, Spline(std::vector<P3>{p, p + V3(0, 0, 1e-12)})); });
    REQUIRE(m.point(vertex_descriptor(5)).z() == Approx(1e-12));
  });

  // ---- assembly_deformation.h
  const std::string ad = "assembly_deformation.h";
  auto aerror = [](const std::string& what) { return invalid_argument({"Assembly_deformation_3", what}); };
  add(t, ad, "Assembly_deformation_3", Kind::empty, "no part", aerror("no part"), [=](const Expect& x) {
    std::vector<Mesh> none;
    call(x, [&] { Assembly d(none); });
  });
  add(t, ad, "Assembly_deformation_3", Kind::nan, "a NaN vertex", aerror("non-finite"), [=](const Expect& x) {
    Mesh m = with_first_x(sphere(1), nan_value);
    mesh_call(x, m, [&] { Assembly d(m); });
  });
  add(t, ad, "Assembly_deformation_3", Kind::degenerate_face, "a face of zero area", aerror("degenerate face"), [=](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(1));
    mesh_call(x, m, [&] { Assembly d(m); });
  });
  add(t, ad, "Assembly_deformation_3", Kind::non_triangle, "a cube of quads", aerror("triangle"), [=](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { Assembly d(m); });
  });
  add(t, ad, "Assembly_deformation_3::preprocess", Kind::empty, "no fixed vertex nor handle", aerror("no vertex is fixed or a handle"),
      [=](const Expect& x) {
        Mesh m = sphere(1);
        Assembly d(m);
        mesh_call(x, m, [&] { d.preprocess(); });
      });
  add(t, ad, "Assembly_deformation_3::insert_handle_vertices", Kind::out_of_range, "a vertex that is not in the part",
      invalid_argument({"insert_handle_vertices", "not a vertex of part 0"}), [=](const Expect& x) {
        Mesh m = sphere(1);
        Assembly d(m);
        call(x, [&] { d.insert_handle_vertices(std::vector<PV>{PV{0, vertex_descriptor(1000)}}); });
      });
  add(t, ad, "Assembly_deformation_3::add_link", Kind::duplicate, "a link of a vertex to itself", invalid_argument({"add_link", "itself"}), [=](const Expect& x) {
    Mesh m = sphere(1);
    Assembly d(m);
    call(x, [&] { d.add_link(PV{0, vertex_descriptor(0)}, PV{0, vertex_descriptor(0)}); });
  });
  add(t, ad, "Assembly_deformation_3::add_link", Kind::nan_parameter, "a NaN weight", invalid_argument({"add_link", "[0, 1]"}), [=](const Expect& x) {
    Mesh m = sphere(1);
    Assembly d(m);
    call(x, [&] { d.add_link(PV{0, vertex_descriptor(0)}, {PV{0, vertex_descriptor(1)}, PV{0, vertex_descriptor(2)}}, {nan_value, 0.5}); });
  });
  add(t, ad, "Assembly_deformation_3::add_form_feature", Kind::empty, "no vertex", invalid_argument({"add_form_feature", "no vertex"}), [=](const Expect& x) {
    Mesh m = sphere(1);
    Assembly d(m);
    call(x, [&] { d.add_form_feature(std::vector<PV>{}); });
  });
  add(t, ad, "Assembly_deformation_3::add_links_in_region", Kind::negative_size, "distance -1", invalid_argument({"add_links_in_region", "distance"}), [=](const Expect& x) {
    std::vector<Mesh> parts{sphere(1), sphere(1, 1, P3(2.5, 0, 0))};
    Assembly d(parts);
    call(x, [&] { d.add_links_in_region(std::vector<PV>{PV{1, vertex_descriptor(0)}}, -1.0); });
    REQUIRE(d.number_of_links() == 0);
  });
  add(t, ad, "Assembly_deformation_3::set_handle_transformation", Kind::out_of_range, "a quaternion that is not unit",
      invalid_argument({"set_handle_transformation", "unit quaternion"}), [=](const Expect& x) {
        Mesh m = sphere(1);
        Assembly d(m);
        call(x, [&] { d.set_handle_transformation(Eigen::Quaterniond(2, 0, 0, 0), V3(0, 0, 0)); });
      });
  add(t, ad, "Assembly_deformation_3::set_handle_transformation", Kind::nan, "a NaN translation", invalid_argument({"set_handle_transformation", "not finite"}), [=](const Expect& x) {
    Mesh m = sphere(1);
    Assembly d(m);
    call(x, [&] { d.set_handle_transformation(V3(nan_value, 0, 0)); });
  });
  add(t, ad, "Assembly_deformation_3::deform", Kind::disconnected, "two parts, handles on one", valid(), [=](const Expect& x) {
    std::vector<Mesh> parts{sphere(1), sphere(1, 1, P3(3, 0, 0))};
    Assembly d(parts);
    d.insert_fixed_vertices_if([](const P3& p) { return p.x() > 2.5; });
    d.insert_handle_vertices_if([](const P3& p) { return p.x() < -0.5; });
    call(x, [&] {
      REQUIRE(d.preprocess());
      d.set_handle_transformation(V3(-0.5, 0, 0));
      d.deform();
    });
    require_valid(parts[0]);
    require_valid(parts[1]);
  });
  add(t, ad, "Assembly_deformation_3::deform", Kind::huge, "a sphere of radius 1e12", valid(), [=](const Expect& x) {
    Mesh m = sphere(1, 1e12);
    Assembly d(m);
    d.insert_fixed_vertices_if([](const P3& p) { return p.z() < -0.6e12; });
    d.insert_handle_vertices_if([](const P3& p) { return p.z() > 0.6e12; });
    mesh_call(x, m, [&] {
      REQUIRE(d.preprocess());
      d.set_handle_transformation(V3(0, 0, 0.2e12));
      d.deform();
    });
    for(auto v : m.vertices())
      if(m.point(v).z() > 0.7e12)
        REQUIRE(m.point(v).z() > 0.75e12);
  });
}

} // namespace ds_bad_input
