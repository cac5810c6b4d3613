// Copyright (c) 2026 DeformableSurface contributors.
// The bad-input table's cases of the fields, speeds, readers and the multiple-view reconstruction (see test_bad_input.h).

#include "test_bad_input.h"

#include <DeformableSurface/multi_view_reconstruction.h>

namespace ds_bad_input {

void add_field_cases(Table& t)
{
  // ---- Point_set_field_3
  const std::string psf = "point_set_field_3.h";
  add(t, psf, "Point_set_field_3", Kind::empty, "no point", invalid_argument({"Point_set_field_3", "empty"}),
      [](const Expect& x) { call(x, [] { Field f(std::vector<P3>{}); }); });
  add(t, psf, "Point_set_field_3", Kind::single, "one point", valid(), [](const Expect& x) {
    const std::vector<P3> pts{P3(1, 2, 3)};
    call(x, [&] {
      Field f(pts);
      REQUIRE(f.size() == 1);
      REQUIRE(f.tangent_plane(P3(0, 0, 0)).normal == CGAL::NULL_VECTOR);
      REQUIRE(f.average_spacing() == 0);
      std::array<std::size_t, 3> seed{{7, 7, 7}};
      REQUIRE(!f.seed_triangle(0, seed));
      REQUIRE(seed[0] == 7);
    });
  });
  add(t, psf, "Point_set_field_3", Kind::nan, "a NaN coordinate", invalid_argument({"Point_set_field_3", "point 0", "not finite"}),
      [](const Expect& x) { call(x, [] { Field f(with_first_x(sphere_points(20), nan_value)); }); });
  add(t, psf, "Point_set_field_3", Kind::infinite, "an infinite coordinate",
      invalid_argument({"Point_set_field_3", "point 0", "not finite"}),
      [](const Expect& x) { call(x, [] { Field f(with_first_x(sphere_points(20), inf_value)); }); });
  add(t, psf, "Point_set_field_3", Kind::duplicate, "20 copies of one point", valid(), [](const Expect& x) {
    call(x, [] {
      Field f(repeated(P3(1, 1, 1), 20));
      const auto plane = f.tangent_plane(P3(0, 0, 0));
      REQUIRE(plane.normal == CGAL::NULL_VECTOR);
      REQUIRE(plane.centroid == P3(1, 1, 1));
      std::array<std::size_t, 3> seed;
      REQUIRE(!f.seed_triangle(0, seed));
      REQUIRE(f.distance_to_centroid(P3(1, 1, 2)) == Approx(1));
    });
  });
  add(t, psf, "Point_set_field_3", Kind::collinear, "points on a line", valid(), [](const Expect& x) {
    call(x, [] {
      Field f(line_points());
      const auto plane = f.tangent_plane(P3(0.5, 1, 0));
      REQUIRE(is_finite(plane.normal));
      REQUIRE(plane.normal.squared_length() == Approx(1));
      REQUIRE(std::abs(plane.normal * V3(0.1, 0.2, 0)) < 1e-9); // normal to the line
      std::array<std::size_t, 3> seed;
      REQUIRE(!f.seed_triangle(0, seed)); // no non-collinear triangle
    });
  });
  // huge and tiny coordinates: the same answers as on the unit sphere, scaled
  for(const double s : {1e12, 1e-12})
    add(t, psf, "Point_set_field_3", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12",
        valid(), [s](const Expect& x) {
          const Field unit(sphere_points(300));
          const auto plane1 = unit.tangent_plane(P3(1, 0, 0));
          call(x, [&] {
            const Field f(sphere_points(300, s));
            const auto plane = f.tangent_plane(P3(s, 0, 0));
            REQUIRE(plane.normal.x() == Approx(plane1.normal.x()));
            REQUIRE(plane.centroid.x() == Approx(s * plane1.centroid.x()));
            REQUIRE(f.distance_to_surface(P3(1.1 * s, 0, 0)) == Approx(s * unit.distance_to_surface(P3(1.1, 0, 0))));
            REQUIRE(f.average_spacing() == Approx(s * unit.average_spacing()));
            std::array<std::size_t, 3> seed;
            REQUIRE(f.seed_triangle(0, seed));
          });
        });
  add(t, psf, "Point_set_field_3", Kind::out_of_range, "number_of_neighbors 2",
      invalid_argument({"Point_set_field_3", "number_of_neighbors"}),
      [](const Expect& x) { call(x, [] { Field f(sphere_points(20), DSP::number_of_neighbors(2)); }); });
  add(t, psf, "Point_set_field_3::tangent_plane", Kind::zero_iterations, "k = 0 neighbours",
      invalid_argument({"Point_set_field_3::tangent_plane", "'k'"}), [](const Expect& x) {
        const Field f(sphere_points(20));
        call(x, [&] { f.tangent_plane(P3(1, 0, 0), 0); });
      });
  add(t, psf, "Point_set_field_3::nearest_neighbors", Kind::zero_iterations, "k = 0 neighbours", valid(), [](const Expect& x) {
    const Field f(sphere_points(20));
    std::vector<std::size_t> near;
    call(x, [&] { f.nearest_neighbors(P3(1, 0, 0), 0, std::back_inserter(near)); });
    REQUIRE(near.empty());
  });
  add(t, psf, "Point_set_field_3::seed_triangle", Kind::out_of_range, "a point index past the end",
      invalid_argument({"Point_set_field_3::seed_triangle", "first"}), [](const Expect& x) {
        const Field f(sphere_points(20));
        std::array<std::size_t, 3> seed;
        call(x, [&] { f.seed_triangle(20, seed); });
      });
  add(t, psf, "Point_set_field_3::mark_visited_near", Kind::negative_size, "d = -1",
      invalid_argument({"Point_set_field_3::mark_visited_near", "'d'"}), [](const Expect& x) {
        Field f(sphere_points(20));
        const Mesh m = tetrahedron();
        call(x, [&] { f.mark_visited_near(m, -1.0); });
        REQUIRE(f.number_of_visited() == 0);
      });
  add(t, psf, "Point_set_field_3::mark_visited_near", Kind::nan_parameter, "d = NaN",
      invalid_argument({"Point_set_field_3::mark_visited_near", "'d'"}), [](const Expect& x) {
        Field f(sphere_points(20));
        const Mesh m = tetrahedron();
        call(x, [&] { f.mark_visited_near(m, nan_value); });
        REQUIRE(f.number_of_visited() == 0);
      });
  add(t, psf, "Point_set_field_3::mark_visited_near", Kind::empty, "a mesh without faces", valid(), [](const Expect& x) {
    Field f(sphere_points(20));
    const Mesh m;
    call(x, [&] { REQUIRE(f.mark_visited_near(m, 1.0) == 0); });
  });
  add(t, psf, "Point_set_field_3::mark_visited_near", Kind::degenerate_face, "a face of zero area", valid(),
      [](const Expect& x) {
        Field f(line_points());
        Mesh m;
        m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 2, 0)), m.add_vertex(P3(2, 4, 0)));
        call(x, [&] { REQUIRE(f.mark_visited_near(m, 0.01) == 21); });
      });
  add(t, psf, "Point_set_distance_field_3", Kind::single, "one point", valid(), [](const Expect& x) {
    const Field f(std::vector<P3>{P3(0, 0, 0)});
    call(x, [&] {
      const DS::Point_set_distance_field_3<K, CGAL::Sequential_tag> d(f);
      REQUIRE(d.value(P3(3, 4, 0)) == Approx(5));
      REQUIRE(d.gradient(P3(0, 0, 0)) == CGAL::NULL_VECTOR);
    });
  });

  // ---- Image_field_3
  const std::string if3 = "image_field_3.h";
  add(t, if3, "Image_field_3", Kind::empty, "a zero dimension", invalid_argument({"Image_field_3", "empty"}),
      [](const Expect& x) { call(x, [] { Image3({0, 4, 4}, {1, 1, 1}, P3(0, 0, 0), {}); }); });
  add(t, if3, "Image_field_3", Kind::empty, "an empty CGAL::Image_3", invalid_argument({"Image_field_3", "empty"}),
      [](const Expect& x) { call(x, [] { Image3 im{CGAL::Image_3()}; }); });
  add(t, if3, "Image_field_3", Kind::single, "one voxel", valid(), [](const Expect& x) {
    call(x, [] {
      const Image3 im({1, 1, 1}, {1, 1, 1}, P3(0, 0, 0), {2.0});
      REQUIRE(im.value(P3(5, -3, 1)) == 2.0);
      REQUIRE(im.gradient(P3(0, 0, 0)) == CGAL::NULL_VECTOR);
      REQUIRE(is_finite_image(im.edge_stopping(1.0)));
      REQUIRE(is_finite_image(im.potential(1.0)));
      REQUIRE(std::isinf(im.iso_surface_distance(P3(0, 0, 0), 1.0)));
    });
  });
  add(t, if3, "Image_field_3", Kind::nan, "a NaN voxel", invalid_argument({"Image_field_3", "value 5", "not finite"}),
      [](const Expect& x) {
        std::vector<double> v(8, 0.0);
        v[5] = nan_value;
        call(x, [&] { Image3({2, 2, 2}, {1, 1, 1}, P3(0, 0, 0), v); });
      });
  add(t, if3, "Image_field_3", Kind::infinite, "an infinite voxel", invalid_argument({"Image_field_3", "value 0", "not finite"}),
      [](const Expect& x) {
        std::vector<double> v(8, 0.0);
        v[0] = -inf_value;
        call(x, [&] { Image3({2, 2, 2}, {1, 1, 1}, P3(0, 0, 0), v); });
      });
  add(t, if3, "Image_field_3", Kind::nan, "a NaN origin", invalid_argument({"Image_field_3", "origin"}), [](const Expect& x) {
    call(x, [] { Image3({2, 2, 2}, {1, 1, 1}, P3(nan_value, 0, 0), std::vector<double>(8, 0.0)); });
  });
  add(t, if3, "Image_field_3", Kind::negative_size, "a negative spacing", invalid_argument({"Image_field_3", "spacing"}),
      [](const Expect& x) { call(x, [] { Image3({2, 2, 2}, {1, -1, 1}, P3(0, 0, 0), std::vector<double>(8, 0.0)); }); });
  add(t, if3, "Image_field_3", Kind::nan_parameter, "a NaN spacing", invalid_argument({"Image_field_3", "spacing"}),
      [](const Expect& x) { call(x, [] { Image3({2, 2, 2}, {1, 1, nan_value}, P3(0, 0, 0), std::vector<double>(8, 0.0)); }); });
  add(t, if3, "Image_field_3", Kind::out_of_range, "fewer values than voxels", invalid_argument({"Image_field_3", "expected 8 values, got 7"}),
      [](const Expect& x) { call(x, [] { Image3({2, 2, 2}, {1, 1, 1}, P3(0, 0, 0), std::vector<double>(7, 0.0)); }); });
  add(t, if3, "Image_field_3", Kind::out_of_range, "dimensions whose product overflows",
      invalid_argument({"Image_field_3", "dimensions are too large"}), [](const Expect& x) {
        const std::size_t big = std::size_t(1) << 32;
        call(x, [&] { Image3({big, big, 1}, {1, 1, 1}, P3(0, 0, 0), {}); });
      });
  add(t, if3, "Image_field_3", Kind::huge, "voxels of 1e12", valid(), [](const Expect& x) {
    call(x, [] {
      const Image3 im = ball_image(12, 1e12);
      const V3 g = im.gradient(P3(3e12, 5.5e12, 5.5e12));
      REQUIRE(is_finite(g));
      REQUIRE(g.x() > 0);
      REQUIRE(is_finite_image(im.edge_stopping(1e12, 1e-12)));
      REQUIRE(im.iso_surface_distance(P3(5.5e12, 5.5e12, 5.5e12), 0.5) < 0);
    });
  });
  add(t, if3, "Image_field_3", Kind::tiny, "voxels of 1e-12", valid(), [](const Expect& x) {
    call(x, [] {
      const Image3 im = ball_image(12, 1e-12);
      const V3 g = im.gradient(P3(3e-12, 5.5e-12, 5.5e-12));
      REQUIRE(is_finite(g));
      REQUIRE(g.x() > 0);
      REQUIRE(is_finite_image(im.edge_stopping(1e-12, 1e12)));
    });
  });
  add(t, if3, "Image_field_3::gaussian_smoothed", Kind::tiny, "sigma of 1e12 voxels (voxels of 1e-12, sigma 1)",
      invalid_argument({"Image_field_3::gaussian_smoothed", "sigma"}), [](const Expect& x) {
        const Image3 im = ball_image(6, 1e-12);
        call(x, [&] { im.gaussian_smoothed(1.0); });
      });
  add(t, if3, "Image_field_3::edge_stopping", Kind::tiny, "sigma of 1e12 voxels",
      invalid_argument({"Image_field_3::edge_stopping", "sigma"}), [](const Expect& x) {
        const Image3 im = ball_image(6, 1e-12);
        call(x, [&] { im.edge_stopping(1.0); });
      });
  add(t, if3, "Image_field_3::gaussian_smoothed", Kind::negative_size, "sigma = -1",
      invalid_argument({"Image_field_3::gaussian_smoothed", "'sigma'"}),
      [](const Expect& x) { call(x, [] { ball_image(6).gaussian_smoothed(-1); }); });
  add(t, if3, "Image_field_3::gaussian_smoothed", Kind::nan_parameter, "sigma = NaN",
      invalid_argument({"Image_field_3::gaussian_smoothed", "'sigma'"}),
      [](const Expect& x) { call(x, [] { ball_image(6).gaussian_smoothed(nan_value); }); });
  add(t, if3, "Image_field_3::edge_stopping", Kind::nonpositive_weight, "lambda = 0",
      invalid_argument({"Image_field_3::edge_stopping", "'lambda'"}),
      [](const Expect& x) { call(x, [] { ball_image(6).edge_stopping(1, 0); }); });
  add(t, if3, "Image_field_3::potential", Kind::nan_parameter, "c = NaN", invalid_argument({"Image_field_3::potential", "'c'"}),
      [](const Expect& x) { call(x, [] { ball_image(6).potential(1, nan_value); }); });
  add(t, if3, "Image_field_3::read", Kind::bad_file, "a missing file", runtime_error({"Image_field_3::read", "cannot read", "missing.inr"}),
      [](const Expect& x) { call(x, [] { Image3::read("/nonexistent/missing.inr"); }); });
  add(t, if3, "Image_field_3::read", Kind::bad_file, "a truncated INR header",
      runtime_error({"Image_field_3::read", "cannot read", "truncated.inr"}), [](const Expect& x) {
        const std::string path = temporary_file("truncated.inr", "#INRIMAGE-4#{\nXDIM=4\nYDIM=4\n");
        call(x, [&] { Image3::read(path); });
      });
  add(t, if3, "Image_field_3::read", Kind::bad_file, "an empty file", runtime_error({"Image_field_3::read", "cannot read", "empty.inr"}),
      [](const Expect& x) {
        const std::string path = temporary_file("empty.inr", "");
        call(x, [&] { Image3::read(path); });
      });
  add(t, if3, "Image_field_3::sample", Kind::empty, "zero dimensions", invalid_argument({"Image_field_3", "empty"}),
      [](const Expect& x) {
        const auto f = DS::make_implicit_field<K>([](const P3& p) { return p.x(); });
        call(x, [&] { Image3::sample(f, {0, 0, 0}, {1, 1, 1}, P3(0, 0, 0)); });
      });
  add(t, if3, "Image_field_3::sample", Kind::nan, "a field that is NaN somewhere", invalid_argument({"Image_field_3", "not finite"}),
      [](const Expect& x) {
        const auto f = DS::make_implicit_field<K>([](const P3& p) { return p.x() > 1 ? nan_value : 0.0; });
        call(x, [&] { Image3::sample(f, {3, 3, 3}, {1, 1, 1}, P3(0, 0, 0)); });
      });

  // ---- Image_field_2
  const std::string if2 = "image_field_2.h";
  add(t, if2, "Image_field_2", Kind::empty, "a zero dimension", invalid_argument({"Image_field_2", "empty"}),
      [](const Expect& x) { call(x, [] { Image2({4, 0}, {1, 1}, P2(0, 0), {}); }); });
  add(t, if2, "Image_field_2", Kind::single, "one pixel", valid(), [](const Expect& x) {
    call(x, [] {
      const Image2 im({1, 1}, {1, 1}, P2(0, 0), {3.0});
      REQUIRE(im.value(P2(-4, 9)) == 3.0);
      REQUIRE(im.gradient(P2(0, 0)) == CGAL::NULL_VECTOR);
      REQUIRE(is_finite_image(im.edge_stopping(2.0)));
    });
  });
  add(t, if2, "Image_field_2", Kind::nan, "a NaN pixel", invalid_argument({"Image_field_2", "value 1", "not finite"}),
      [](const Expect& x) { call(x, [] { Image2({2, 1}, {1, 1}, P2(0, 0), {0.0, nan_value}); }); });
  add(t, if2, "Image_field_2", Kind::infinite, "an infinite origin", invalid_argument({"Image_field_2", "origin"}),
      [](const Expect& x) { call(x, [] { Image2({2, 1}, {1, 1}, P2(0, inf_value), {0.0, 1.0}); }); });
  add(t, if2, "Image_field_2", Kind::negative_size, "a zero spacing", invalid_argument({"Image_field_2", "spacing"}),
      [](const Expect& x) { call(x, [] { Image2({2, 1}, {0, 1}, P2(0, 0), {0.0, 1.0}); }); });
  add(t, if2, "Image_field_2", Kind::out_of_range, "more values than pixels", invalid_argument({"Image_field_2", "expected 2 values, got 3"}),
      [](const Expect& x) { call(x, [] { Image2({2, 1}, {1, 1}, P2(0, 0), {0.0, 1.0, 2.0}); }); });
  add(t, if2, "Image_field_2", Kind::out_of_range, "dimensions whose product overflows", invalid_argument({"Image_field_2", "dimensions are too large"}),
      [](const Expect& x) {
        const std::size_t big = std::size_t(1) << 32;
        call(x, [&] { Image2({big, big}, {1, 1}, P2(0, 0), {}); });
      });
  add(t, if2, "Image_field_2", Kind::huge, "pixels of 1e12", valid(), [](const Expect& x) {
    call(x, [] {
      const Image2 im = disc_image(24, 1e12);
      REQUIRE(is_finite_image(im.potential(2e12)));
      REQUIRE(im.gradient(P2(4.5e12, 11.5e12)).x() > 0);
    });
  });
  add(t, if2, "Image_field_2", Kind::tiny, "pixels of 1e-12", valid(), [](const Expect& x) {
    call(x, [] {
      const Image2 im = disc_image(24, 1e-12);
      REQUIRE(is_finite_image(im.potential(2e-12)));
      REQUIRE(im.gradient(P2(4.5e-12, 11.5e-12)).x() > 0);
    });
  });
  add(t, if2, "Image_field_2::gaussian_smoothed", Kind::tiny, "sigma of 1e12 pixels",
      invalid_argument({"Image_field_2::gaussian_smoothed", "sigma"}),
      [](const Expect& x) { call(x, [] { disc_image(8, 1e-12).gaussian_smoothed(1.0); }); });
  add(t, if2, "Image_field_2::gaussian_smoothed", Kind::negative_size, "sigma = -1",
      invalid_argument({"Image_field_2::gaussian_smoothed", "'sigma'"}),
      [](const Expect& x) { call(x, [] { disc_image(8).gaussian_smoothed(-1); }); });
  add(t, if2, "Image_field_2::edge_stopping", Kind::nan_parameter, "lambda = NaN",
      invalid_argument({"Image_field_2::edge_stopping", "'lambda'"}),
      [](const Expect& x) { call(x, [] { disc_image(8).edge_stopping(1, nan_value); }); });
  add(t, if2, "Image_field_2::potential", Kind::infinite, "c = infinity", invalid_argument({"Image_field_2::potential", "'c'"}),
      [](const Expect& x) { call(x, [] { disc_image(8).potential(1, inf_value); }); });

  // ---- Implicit_field_3 / _2
  const std::string imp3 = "implicit_field_3.h", imp2 = "implicit_field_2.h";
  auto f3 = [](const P3& p) { return p.x(); };
  auto f2 = [](const P2& p) { return p.x(); };
  add(t, imp3, "Implicit_field_3", Kind::negative_size, "h = -1", invalid_argument({"Implicit_field_3", "'h'"}),
      [f3](const Expect& x) { call(x, [&] { DS::make_implicit_field<K>(f3, -1.0); }); });
  add(t, imp3, "Implicit_field_3", Kind::nan_parameter, "h = NaN", invalid_argument({"Implicit_field_3", "'h'"}),
      [f3](const Expect& x) { call(x, [&] { DS::Implicit_field_3<K, decltype(f3)> f(f3, nan_value); }); });
  add(t, imp3, "Implicit_field_3", Kind::nan, "a function that is NaN", valid(), [](const Expect& x) {
    // documented: value(p) = f(p), so a NaN function gives NaN values and gradients
    auto nan_f = [](const P3&) { return nan_value; };
    call(x, [&] {
      const auto f = DS::make_implicit_field<K>(nan_f);
      REQUIRE(std::isnan(f.value(P3(0, 0, 0))));
      REQUIRE(std::isnan(f.gradient(P3(0, 0, 0)).x()));
    });
  });
  add(t, imp3, "Implicit_field_3", Kind::huge, "a plane evaluated at 1e12", valid(), [f3](const Expect& x) {
    call(x, [&] {
      const auto f = DS::make_implicit_field<K>(f3, 1e6);
      REQUIRE(f.gradient(P3(1e12, 0, 0)).x() == Approx(1));
    });
  });
  add(t, imp2, "Implicit_field_2", Kind::negative_size, "h = 0", invalid_argument({"Implicit_field_2", "'h'"}),
      [f2](const Expect& x) { call(x, [&] { DS::make_implicit_field_2<K>(f2, 0.0); }); });
  add(t, imp2, "Implicit_field_2", Kind::infinite, "h = infinity", invalid_argument({"Implicit_field_2", "'h'"}),
      [f2](const Expect& x) { call(x, [&] { DS::Implicit_field_2<K, decltype(f2)> f(f2, inf_value); }); });
  add(t, imp2, "Implicit_field_2", Kind::tiny, "a line evaluated at 1e-12 with h = 1e-15", valid(), [f2](const Expect& x) {
    call(x, [&] {
      const auto f = DS::make_implicit_field_2<K>(f2, 1e-15);
      REQUIRE(f.gradient(P2(1e-12, 0)).x() == Approx(1).epsilon(1e-3));
    });
  });
}

void add_speed_cases(Table& t)
{
  const std::string sp = "speed_functions.h";
  using G = DS::Unit_field<K>;
  add(t, sp, "Constant_speed", Kind::nan_parameter, "v = NaN", invalid_argument({"Constant_speed", "'v'"}),
      [](const Expect& x) { call(x, [] { DS::Constant_speed s(nan_value); }); });
  add(t, sp, "Constant_speed", Kind::infinite, "v = infinity", invalid_argument({"Constant_speed", "'v'"}),
      [](const Expect& x) { call(x, [] { DS::Constant_speed s(inf_value); }); });
  add(t, sp, "Curvature_speed", Kind::nan_parameter, "c = NaN", invalid_argument({"Curvature_speed", "'c'"}),
      [](const Expect& x) { call(x, [] { DS::Curvature_speed s(nan_value); }); });
  add(t, sp, "Stopped_curvature_speed", Kind::nan_parameter, "v = NaN", invalid_argument({"Stopped_curvature_speed", "'v'"}),
      [](const Expect& x) { call(x, [] { DS::Stopped_curvature_speed<G> s(nan_value, G()); }); });
  add(t, sp, "Weighted_minimal_surface_speed", Kind::infinite, "v = -infinity",
      invalid_argument({"Weighted_minimal_surface_speed", "'v'"}),
      [](const Expect& x) { call(x, [] { DS::Weighted_minimal_surface_speed<G> s(-inf_value, G()); }); });
  add(t, sp, "Region_speed", Kind::out_of_range, "low > high", invalid_argument({"Region_speed", "'low' <= 'high'"}),
      [](const Expect& x) { call(x, [] { DS::Region_speed<G> s(G(), 2, 1); }); });
  add(t, sp, "Region_speed", Kind::nan_parameter, "low = NaN", invalid_argument({"Region_speed", "'low'"}),
      [](const Expect& x) { call(x, [] { DS::Region_speed<G> s(G(), nan_value, 1); }); });
  add(t, sp, "Region_speed", Kind::negative_size, "width = -1", invalid_argument({"Region_speed", "'width'"}),
      [](const Expect& x) { call(x, [] { DS::Region_speed<G> s(G(), 0, 1, 1, -1); }); });
  add(t, sp, "Region_speed", Kind::out_of_range, "low = high = +infinity", invalid_argument({"Region_speed", "'low'"}),
      [](const Expect& x) { call(x, [] { DS::Region_speed<G> s(G(), inf_value, inf_value); }); });
  add(t, sp, "Sum_speed", Kind::nan_parameter, "a = NaN", invalid_argument({"Sum_speed", "'a'"}), [](const Expect& x) {
    call(x, [] { DS::Sum_speed<DS::Constant_speed, DS::Curvature_speed> s(DS::Constant_speed(1), DS::Curvature_speed(1), nan_value); });
  });
  add(t, sp, "make_sum_speed", Kind::infinite, "b = infinity", invalid_argument({"Sum_speed", "'b'"}), [](const Expect& x) {
    call(x, [] { DS::make_sum_speed(DS::Constant_speed(1), DS::Curvature_speed(1), 1, inf_value); });
  });
  add(t, sp, "make_product_speed", Kind::huge, "a product of speeds of 1e12", valid(), [](const Expect& x) {
    call(x, [] {
      const auto s = DS::make_product_speed(DS::Constant_speed(1e12), DS::Constant_speed(1e12));
      DS::Front_point<K> q;
      q.position = P3(0, 0, 0);
      q.normal = V3(1, 0, 0);
      REQUIRE(s(q) == 1e24);
    });
  });
}

void add_reader_cases(Table& t)
{
  const std::string img = "example_images.h", cl = "example_clouds.h";
  add(t, img, "read_gray_image", Kind::bad_file, "a missing file", runtime_error({"cannot open", "missing.pgm"}),
      [](const Expect& x) { call(x, [] { ds_example::read_gray_image("/nonexistent/missing.pgm"); }); });
  add(t, img, "read_gray_image", Kind::empty, "an empty file", runtime_error({"empty.pgm", "not a PGM file"}), [](const Expect& x) {
    const std::string path = temporary_file("empty.pgm", "");
    call(x, [&] { ds_example::read_gray_image(path); });
  });
  add(t, img, "read_pgm", Kind::bad_file, "a truncated P2 raster", runtime_error({"truncated.pgm", "truncated"}), [](const Expect& x) {
    const std::string path = temporary_file("truncated.pgm", "P2\n3 2\n255\n1 2 3 4\n");
    call(x, [&] { ds_example::read_gray_image(path); });
  });
  add(t, img, "read_pgm", Kind::bad_file, "a truncated P5 raster", runtime_error({"truncated5.pgm", "truncated"}), [](const Expect& x) {
    const std::string path = temporary_file("truncated5.pgm", "P5\n3 2\n255\n\x01\x02");
    call(x, [&] { ds_example::read_gray_image(path); });
  });
  add(t, img, "read_pgm", Kind::zero_iterations, "a width of 0", runtime_error({"zero.pgm", "not a valid PGM file"}),
      [](const Expect& x) {
        const std::string path = temporary_file("zero.pgm", "P2\n0 2\n255\n");
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "read_pgm", Kind::nan, "a NaN pixel", runtime_error({"nan.pgm", "truncated"}), [](const Expect& x) {
    const std::string path = temporary_file("nan.pgm", "P2\n2 1\n255\n1 nan\n");
    call(x, [&] { ds_example::read_gray_image(path); });
  });
  add(t, img, "read_pgm", Kind::single, "one pixel", valid(), [](const Expect& x) {
    const std::string path = temporary_file("one.pgm", "P2\n1 1\n255\n7\n");
    call(x, [&] {
      const auto im = ds_example::read_gray_image(path);
      REQUIRE(im.width == 1);
      REQUIRE(im.height == 1);
      REQUIRE(im.pixels == std::vector<double>{7.0});
    });
  });
  add(t, img, "read_pgm", Kind::out_of_range, "dimensions whose product overflows",
      runtime_error({"overflow.pgm", "truncated", "4294967296 x 4294967296"}), [](const Expect& x) {
        const std::string path = temporary_file("overflow.pgm", "P2\n4294967296 4294967296\n255\n");
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "read_pgm", Kind::huge, "10^5 x 10^5 pixels in a few bytes", runtime_error({"huge.pgm", "truncated"}),
      [](const Expect& x) {
        const std::string path = temporary_file("huge.pgm", "P5\n100000 100000\n255\n\x01\x02");
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "read_png", Kind::bad_file, "a PNG signature only", runtime_error({"signature.png", "only non-interlaced 8-bit"}),
      [](const Expect& x) {
        const std::string path = temporary_file("signature.png", std::string("\x89PNG\r\n\x1a\n", 8));
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "read_png", Kind::bad_file, "a truncated chunk", runtime_error({"chunk.png", "truncated PNG chunk"}), [](const Expect& x) {
    const std::string path = temporary_file("chunk.png", std::string("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x00\x02\x00\x00", 22));
    call(x, [&] { ds_example::read_gray_image(path); });
  });
  add(t, img, "read_png", Kind::bad_file, "corrupt image data", runtime_error({"corrupt.png", "corrupt PNG image data"}),
      [](const Expect& x) {
        const std::string path = temporary_file("corrupt.png", gray_png(2, 2, "not zlib data"));
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "read_png", Kind::huge, "60000 x 60000 pixels in 13 bytes", runtime_error({"huge.png", "corrupt PNG image data"}),
      [](const Expect& x) {
        const std::string path = temporary_file("huge.png", gray_png(60000, 60000, "not zlib data"));
        call(x, [&] { ds_example::read_gray_image(path); });
      });
  add(t, img, "write_png", Kind::bad_file, "an unwritable path", runtime_error({"cannot write", "/nonexistent/out.png"}),
      [](const Expect& x) {
        call(x, [] { ds_example::write_png("/nonexistent/out.png", 1, 1, std::vector<unsigned char>(3, 0)); });
      });

  add(t, cl, "read_point_cloud", Kind::bad_file, "a missing file", runtime_error({"cannot open", "missing.xyz"}),
      [](const Expect& x) { call(x, [] { ds_example::read_point_cloud<P3>("/nonexistent/missing.xyz"); }); });
  add(t, cl, "read_point_cloud", Kind::empty, "an empty file", runtime_error({"cannot read points", "empty.xyz"}),
      [](const Expect& x) {
        const std::string path = temporary_file("empty.xyz", "");
        call(x, [&] { ds_example::read_point_cloud<P3>(path); });
      });
  add(t, cl, "read_point_cloud", Kind::nan, "a NaN coordinate", valid(), [](const Expect& x) {
    // the reader stops at the first coordinate it cannot parse: the points before it are read
    const std::string path = temporary_file("nan.xyz", "0 0 0\n1 0 0\nnan 0 0\n0 1 0\n");
    call(x, [&] {
      const auto pts = ds_example::read_point_cloud<P3>(path);
      REQUIRE(!pts.empty());
      require_finite(pts);
    });
  });
  add(t, cl, "read_point_cloud", Kind::bad_file, "an OFF file that is not a mesh", runtime_error({"cannot read points", "bad.off"}),
      [](const Expect& x) {
        const std::string path = temporary_file("bad.off", "OFF\n3 1 0\n0 0 0\n");
        call(x, [&] { ds_example::read_point_cloud<P3>(path); });
      });
  add(t, cl, "read_or_sample_points", Kind::bad_file, "a missing file", runtime_error({"cannot open", "missing.off"}),
      [](const Expect& x) { call(x, [] { ds_example::read_or_sample_points<P3>("/nonexistent/missing.off", 10); }); });
  add(t, cl, "read_or_sample_points", Kind::bad_file, "a corrupt OFF file", runtime_error({"cannot read a mesh", "corrupt.off"}),
      [](const Expect& x) {
        const std::string path = temporary_file("corrupt.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n");
        call(x, [&] { ds_example::read_or_sample_points<P3>(path, 10); });
      });
  add(t, cl, "read_or_sample_points", Kind::degenerate_face, "a mesh whose faces have zero area",
      invalid_argument({"no face of positive area"}), [](const Expect& x) {
        const std::string path = temporary_file("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
        call(x, [&] { ds_example::read_or_sample_points<P3>(path, 10); });
      });
  add(t, cl, "read_or_sample_points", Kind::zero_iterations, "n = 0 samples", valid(), [](const Expect& x) {
    const std::string path = temporary_file("tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    call(x, [&] { REQUIRE(ds_example::read_or_sample_points<P3>(path, 0).empty()); });
  });
  add(t, cl, "read_or_sample_points", Kind::non_triangle, "a quad mesh", valid(), [](const Expect& x) {
    const std::string path = temporary_file("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
    call(x, [&] {
      const auto pts = ds_example::read_or_sample_points<P3>(path, 50);
      REQUIRE(pts.size() == 50);
      for(const auto& p : pts)
        REQUIRE((p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1 && p.z() == 0));
    });
  });
}

// A textured unit sphere seen by 6 cameras along the axes (distance 6, 24 x 24 pixels).
std::vector<DS::Calibrated_view_3<K> > sphere_views()
{
  static const std::vector<DS::Calibrated_view_3<K> > views = [] {
    const Mesh shape = sphere(2);
    std::vector<DS::Calibrated_view_3<K> > out;
    const P3 eyes[6] = {P3(6, 0, 0.5), P3(-6, 0, 0.5), P3(0, 6, 0.5), P3(0, -6, 0.5), P3(0.5, 0, 6), P3(0.5, 0, -6)};
    for(const P3& e : eyes) {
      const auto c = DS::Pinhole_camera_3<K>::look_at(e, P3(0, 0, 0), std::abs(e.z()) > 1 ? V3(0, 1, 0) : V3(0, 0, 1), 30, 24, 24);
      const auto colour = [](const P3& p) {
        return DS::Rgb_image::Colour{{0.5 + 0.4 * std::sin(7 * p.x()), 0.5 + 0.4 * std::sin(7 * p.y()), 0.5 + 0.4 * std::sin(7 * p.z())}};
      };
      out.emplace_back(c, DS::render_view(shape, colour, c, DS::Rgb_image::Colour{{0.1, 0.1, 0.1}}).image);
    }
    return out;
  }();
  return views;
}

void add_multi_view_cases(Table& t)
{
  const std::string mv = "multi_view_reconstruction.h";
  using Views = std::vector<DS::Calibrated_view_3<K> >;
  using Camera = DS::Pinhole_camera_3<K>;
  const auto box = [] {
    Mesh m;
    DS::add_seed_box(m, CGAL::Bbox_3(-1.3, -1.3, -1.3, 1.3, 1.3, 1.3), 0.4);
    return m;
  };
  add(t, mv, "reconstruct_from_views", Kind::empty, "no views", invalid_argument({"reconstruct_from_views", "no views"}), [box](const Expect& x) {
    Mesh m = box();
    mesh_call(x, m, [&] { DS::reconstruct_from_views(Views(), m); });
  });
  add(t, mv, "reconstruct_from_views", Kind::single, "one view", invalid_argument({"reconstruct_from_views", "at least 2 views"}),
      [](const Expect& x) {
        Mesh m;
        mesh_call(x, m, [&] { DS::reconstruct_from_views(Views(1, sphere_views()[0]), m); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::out_of_range, "a camera inside the start box",
      invalid_argument({"Multi_view_reconstruction_3", "camera 6 is behind the object"}), [box](const Expect& x) {
        Views v = sphere_views();
        v.emplace_back(Camera::look_at(P3(0, 0, 0.5), P3(0, 0, 2), V3(0, 1, 0), 40, 24, 24), v[0].image);
        Mesh m = box();
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, v); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::non_manifold, "an open start mesh",
      invalid_argument({"Multi_view_reconstruction_3", "closed triangle mesh"}), [](const Expect& x) {
        Mesh m = sheet(4);
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, sphere_views()); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::nonpositive_weight, "colour_sigma 0",
      invalid_argument({"Multi_view_reconstruction_3", "colour_sigma"}), [box](const Expect& x) {
        Mesh m = box();
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, sphere_views(), DSP::colour_sigma(0)); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::zero_iterations, "number_of_resolution_levels 0",
      invalid_argument({"Multi_view_reconstruction_3", "number_of_resolution_levels"}), [box](const Expect& x) {
        Mesh m = box();
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, sphere_views(), DSP::number_of_resolution_levels(0u)); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::nan_parameter, "target_edge_length NaN",
      invalid_argument({"Multi_view_reconstruction_3", "target_edge_length"}), [box](const Expect& x) {
        Mesh m = box();
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, sphere_views(), DSP::target_edge_length(nan_value)); });
      });
  add(t, mv, "Multi_view_reconstruction_3", Kind::nan, "a NaN start vertex", invalid_argument({"Multi_view_reconstruction_3"}),
      [box](const Expect& x) {
        Mesh m = with_first_x(box(), nan_value);
        mesh_call(x, m, [&] { DS::Multi_view_reconstruction_3<Mesh> r(m, sphere_views()); });
      });
  add(t, mv, "Calibrated_view_3", Kind::out_of_range, "an image of the wrong size",
      invalid_argument({"Calibrated_view_3", "16 x 8 pixels"}), [](const Expect& x) {
        call(x, [] { DS::Calibrated_view_3<K>(sphere_views()[0].camera, DS::Rgb_image(16, 8)); });
      });
  add(t, mv, "Pinhole_camera_3", Kind::nan, "a NaN centre", invalid_argument({"Pinhole_camera_3", "centre must be finite"}),
      [](const Expect& x) {
        call(x, [] {
          const std::array<std::array<double, 3>, 3> identity{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
          Camera(100, 100, 12, 12, 24, 24, identity, P3(nan_value, 0, 0));
        });
      });
  add(t, mv, "Pinhole_camera_3::look_at", Kind::duplicate, "the eye at the target", invalid_argument({"look_at", "must differ"}),
      [](const Expect& x) { call(x, [] { Camera::look_at(P3(1, 1, 1), P3(1, 1, 1), V3(0, 0, 1), 40, 24, 24); }); });
  add(t, mv, "Pinhole_camera_3", Kind::negative_size, "a zero image size", invalid_argument({"Pinhole_camera_3", "image size"}),
      [](const Expect& x) { call(x, [] { Camera::look_at(P3(5, 0, 0), P3(0, 0, 0), V3(0, 0, 1), 40, 0, 24); }); });
  add(t, mv, "Rgb_image", Kind::empty, "a zero size", invalid_argument({"Rgb_image", "size must not be zero"}),
      [](const Expect& x) { call(x, [] { DS::Rgb_image(0, 3); }); });
  add(t, mv, "render_view", Kind::empty, "an empty mesh: the background", valid(), [](const Expect& x) {
    const Mesh m;
    const auto c = sphere_views()[0].camera;
    call(x, [&] {
      const auto r = DS::render_view(m, [](const P3&) { return DS::Rgb_image::Colour{{1, 1, 1}}; }, c, DS::Rgb_image::Colour{{0, 0, 0}});
      REQUIRE_FALSE(r.image.is_foreground(12, 12));
    });
  });
}

} // namespace ds_bad_input
