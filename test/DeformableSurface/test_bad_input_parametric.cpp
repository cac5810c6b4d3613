// Copyright (c) 2026 DeformableSurface contributors.
// The bad-input table's cases of the parametric models, particles, fitting, sketch inflation and scalar-field deformation (see test_bad_input.h).

#include "test_bad_input.h"

namespace ds_bad_input {

void add_parametric_cases(Table& t)
{
  // ---- tensor_product_surface.h
  const std::string tp = "tensor_product_surface.h";
  add(t, tp, "B_spline_basis", Kind::negative_size, "degree -1", invalid_argument({"B_spline_basis", "degree"}),
      [](const Expect& x) { call(x, [] { Basis b(-1, {0, 1}); }); });
  add(t, tp, "B_spline_basis", Kind::single, "too few knots", invalid_argument({"B_spline_basis"}),
      [](const Expect& x) { call(x, [] { Basis b(2, {0, 0, 1, 1}); }); });
  add(t, tp, "B_spline_basis", Kind::nan, "a NaN knot", invalid_argument({"B_spline_basis", "finite"}),
      [](const Expect& x) { call(x, [] { Basis b(1, {0, nan_value, 1, 2}); }); });
  add(t, tp, "B_spline_basis", Kind::duplicate, "all knots equal (empty domain)", invalid_argument({"B_spline_basis", "domain"}),
      [](const Expect& x) { call(x, [] { Basis b(1, {0, 0, 0, 0}); }); });
  add(t, tp, "B_spline_basis::uniform", Kind::zero_iterations, "0 functions", invalid_argument({"B_spline_basis", "functions"}),
      [](const Expect& x) { call(x, [] { Basis::uniform(3, 0, DS::Knot_vector_type::CLAMPED); }); });
  add(t, tp, "B_spline_basis::evaluate", Kind::nan_parameter, "u = NaN", invalid_argument({"B_spline_basis::evaluate", "not finite"}),
      [](const Expect& x) {
        const Basis b = Basis::uniform(3, 5, DS::Knot_vector_type::CLAMPED);
        Eigen::MatrixXd values;
        call(x, [&] { b.evaluate(nan_value, 1, values); });
      });
  add(t, tp, "Tensor_product_surface_3", Kind::out_of_range, "too few control points", invalid_argument({"Tensor_product_surface_3"}),
      [](const Expect& x) { call(x, [] { Surface::bezier(1, 1, {P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0)}); }); });
  add(t, tp, "Tensor_product_surface_3", Kind::nan, "a NaN control point", invalid_argument({"Tensor_product_surface_3", "not finite"}),
      [](const Expect& x) { call(x, [] { Surface::bezier(1, 1, {P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), P3(nan_value, 1, 1)}); }); });
  add(t, tp, "Tensor_product_surface_3", Kind::nonpositive_weight, "a weight of 0", invalid_argument({"Tensor_product_surface_3", "weight"}),
      [](const Expect& x) {
        call(x, [] { Surface s(Basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED), Basis::uniform(1, 2, DS::Knot_vector_type::CLAMPED),
                               {P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), P3(1, 1, 0)}, {1, 1, 0, 1}); });
      });
  add(t, tp, "Tensor_product_surface_3", Kind::collinear, "control points on a line (a degenerate patch)", valid(), [](const Expect& x) {
    call(x, [] {
      const Surface s = Surface::bezier(1, 1, {P3(0, 0, 0), P3(1, 0, 0), P3(2, 0, 0), P3(3, 0, 0)});
      const auto e = s.evaluate(0.5, 0.5);
      REQUIRE(is_finite(e.point));
      Mesh m;
      s.tessellate(m, 4, 4);
      require_valid(m);
    });
  });
  add(t, tp, "Tensor_product_surface_3::tessellate", Kind::zero_iterations, "resolution 0", invalid_argument({"tessellate_parametric_surface", "resolution"}),
      [](const Expect& x) {
        Mesh m;
        mesh_call(x, m, [&] { flat_patch().tessellate(m, 0, 3); });
      });
  add(t, tp, "Tensor_product_surface_3::tessellate", Kind::huge, "a patch of side 3e12", valid(), [](const Expect& x) {
    std::vector<P3> control;
    for(std::size_t j = 0; j < 4; ++j)
      for(std::size_t i = 0; i < 4; ++i)
        control.emplace_back(1e12 * double(i), 1e12 * double(j), 0);
    const Surface s(Basis::uniform(3, 4, DS::Knot_vector_type::CLAMPED), Basis::uniform(3, 4, DS::Knot_vector_type::CLAMPED), control);
    Mesh m;
    mesh_call(x, m, [&] { s.tessellate(m, 4, 4); });
    REQUIRE(m.number_of_faces() == 32);
  });
  add(t, tp, "B_spline_curve_3", Kind::nan, "a NaN control point", invalid_argument({"B_spline_curve_3", "not finite"}), [](const Expect& x) {
    call(x, [] { Curve c(Basis::uniform(2, 4, DS::Knot_vector_type::CLAMPED), {P3(0, 0, 0), P3(1, nan_value, 0), P3(2, 0, 0), P3(3, 0, 0)}); });
  });
  add(t, tp, "B_spline_curve_3::circle", Kind::negative_size, "radius 0", invalid_argument({"B_spline_curve_3::circle", "radius"}),
      [](const Expect& x) { call(x, [] { Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 0); }); });
  add(t, tp, "B_spline_curve_3::circle", Kind::empty, "a null normal", invalid_argument({"B_spline_curve_3::circle", "normal"}),
      [](const Expect& x) { call(x, [] { Curve::circle(P3(0, 0, 0), V3(0, 0, 0), 1); }); });
  add(t, tp, "B_spline_curve_3::segment", Kind::infinite, "an infinite end", invalid_argument({"B_spline_curve_3", "not finite"}),
      [](const Expect& x) { call(x, [] { Curve::segment(P3(0, 0, 0), P3(inf_value, 0, 0)); }); });
  add(t, tp, "B_spline_curve_3::segment", Kind::duplicate, "equal ends", valid(), [](const Expect& x) {
    call(x, [] {
      const Curve c = Curve::segment(P3(1, 1, 1), P3(1, 1, 1));
      REQUIRE(c.point(0.5) == P3(1, 1, 1));
    });
  });
  add(t, tp, "make_surface_of_revolution", Kind::empty, "a null axis", invalid_argument({"make_surface_of_revolution", "axis"}),
      [](const Expect& x) { call(x, [] { DS::make_surface_of_revolution(Curve::segment(P3(1, 0, 0), P3(1, 0, 1)), P3(0, 0, 0), V3(0, 0, 0)); }); });
  add(t, tp, "make_surface_of_revolution", Kind::nan_parameter, "angle NaN", invalid_argument({"make_surface_of_revolution", "angle"}),
      [](const Expect& x) {
        call(x, [] { DS::make_surface_of_revolution(Curve::segment(P3(1, 0, 0), P3(1, 0, 1)), P3(0, 0, 0), V3(0, 0, 1), nan_value); });
      });
  add(t, tp, "make_ruled_surface", Kind::out_of_range, "a periodic and a clamped curve", invalid_argument({"make_ruled_surface"}),
      [](const Expect& x) {
        const Curve periodic(Basis::uniform(2, 4, DS::Knot_vector_type::PERIODIC), {P3(0, 0, 1), P3(1, 0, 1), P3(1, 1, 1), P3(0, 1, 1)});
        call(x, [&] { DS::make_ruled_surface(Curve::segment(P3(0, 0, 0), P3(1, 0, 0)), periodic); });
      });

  // ---- parametric_surface.h
  const std::string ps = "parametric_surface.h";
  add(t, ps, "tessellate_parametric_surface", Kind::zero_iterations, "resolution 0", invalid_argument({"tessellate_parametric_surface", "resolution"}),
      [](const Expect& x) {
        Mesh m = tetrahedron();
        call(x, [&] { DS::tessellate_parametric_surface(Flat_sheet(), m, 0, 3); });
        REQUIRE(m.is_empty()); // documented: tm is left empty
      });
  add(t, ps, "tessellate_parametric_surface", Kind::nan, "a surface that is NaN", invalid_argument({"tessellate_parametric_surface", "not finite"}),
      [](const Expect& x) {
        Mesh m;
        call(x, [&] { DS::tessellate_parametric_surface(Nan_surface(), m, 4, 4); });
        REQUIRE(m.is_empty());
      });
  add(t, ps, "tessellate_parametric_surface", Kind::out_of_range, "resolutions whose product overflows",
      invalid_argument({"tessellate_parametric_surface", "too large"}), [](const Expect& x) {
        Mesh m;
        const std::size_t big = std::size_t(1) << 32;
        call(x, [&] { DS::tessellate_parametric_surface(DS::Ellipsoid_3<K>(P3(0, 0, 0), 1, 1, 1), m, big, big); });
        REQUIRE(m.is_empty());
      });
  add(t, ps, "tessellate_parametric_surface", Kind::tiny, "a sheet of side 1e-12", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { REQUIRE(DS::tessellate_parametric_surface(Flat_sheet{1e-12}, m, 3, 3) == 18); });
  });
  add(t, ps, "tessellate_parametric_surface", Kind::single, "a 1 x 1 sheet", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { REQUIRE(DS::tessellate_parametric_surface(Flat_sheet(), m, 1, 1) == 2); });
  });

  // ---- swept_surface.h
  const std::string sw = "swept_surface.h";
  using Sweep = DS::Swept_surface_3<K, DS::B_spline_trajectory_3<K>, Curve>;
  add(t, sw, "Swept_surface_3", Kind::duplicate, "a spine that does not move", invalid_argument({"Swept_surface_3"}), [](const Expect& x) {
    call(x, [] { Sweep s(Curve::segment(P3(0, 0, 0), P3(0, 0, 0)).trajectory(), Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 0.5)); });
  });
  add(t, sw, "Swept_surface_3", Kind::nan, "a NaN first normal", invalid_argument({"Swept_surface_3"}), [](const Expect& x) {
    call(x, [] {
      Sweep s(Curve::segment(P3(0, 0, 0), P3(0, 0, 1)).trajectory(), Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 0.5), V3(nan_value, 0, 0));
    });
  });
  add(t, sw, "Swept_surface_3", Kind::collinear, "a first normal along the spine", invalid_argument({"Swept_surface_3"}), [](const Expect& x) {
    call(x, [] {
      Sweep s(Curve::segment(P3(0, 0, 0), P3(0, 0, 1)).trajectory(), Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 0.5), V3(0, 0, 2));
    });
  });
  add(t, sw, "Swept_surface_3::tessellate", Kind::zero_iterations, "resolution 0", invalid_argument({"tessellate_parametric_surface"}),
      [](const Expect& x) {
        const Sweep s(Curve::segment(P3(0, 0, 0), P3(0, 0, 1)).trajectory(), Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 0.5));
        Mesh m;
        mesh_call(x, m, [&] { s.tessellate(m, 0, 4); });
      });
  add(t, sw, "make_swept_surface", Kind::huge, "a tube of length 1e12", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] {
      const auto s = DS::make_swept_surface<K>(Curve::segment(P3(0, 0, 0), P3(0, 0, 1e12)).trajectory(), Curve::circle(P3(0, 0, 0), V3(0, 0, 1), 1e11));
      s.tessellate(m, 8, 4);
    });
    REQUIRE(m.number_of_faces() > 0);
  });
  using Q = DS::Quadric_3<K>;
  add(t, sw, "Quadric_3", Kind::zero_iterations, "all coefficients but a9 zero", invalid_argument({"Quadric_3", "constant"}),
      [](const Expect& x) { call(x, [] { Q q({0, 0, 0, 0, 0, 0, 0, 0, 0, 1}); }); });
  add(t, sw, "Quadric_3", Kind::nan, "a NaN coefficient", invalid_argument({"Quadric_3", "a5 is not finite"}),
      [](const Expect& x) { call(x, [] { Q q({1, 1, 1, 0, 0, nan_value, 0, 0, 0, 1}); }); });
  add(t, sw, "Quadric_3::sphere", Kind::negative_size, "radius -1", invalid_argument({"Quadric_3::sphere", "radius"}),
      [](const Expect& x) { call(x, [] { Q::sphere(P3(0, 0, 0), -1); }); });
  add(t, sw, "Quadric_3::ellipsoid", Kind::nan, "a NaN center", invalid_argument({"Quadric_3::ellipsoid", "not finite"}),
      [](const Expect& x) { call(x, [] { Q::ellipsoid(P3(nan_value, 0, 0), 1, 1, 1); }); });
  add(t, sw, "Quadric_3::cylinder", Kind::empty, "a null axis", invalid_argument({"Quadric_3::cylinder", "axis"}),
      [](const Expect& x) { call(x, [] { Q::cylinder(P3(0, 0, 0), V3(0, 0, 0), 1); }); });
  add(t, sw, "Quadric_3::cone", Kind::out_of_range, "a half angle of pi/2", invalid_argument({"Quadric_3::cone"}),
      [](const Expect& x) { call(x, [] { Q::cone(P3(0, 0, 0), V3(0, 0, 1), CGAL_PI / 2); }); });
  add(t, sw, "Ellipsoid_3", Kind::negative_size, "a semi-axis of 0", invalid_argument({"Ellipsoid_3", "'b'"}),
      [](const Expect& x) { call(x, [] { DS::Ellipsoid_3<K> e(P3(0, 0, 0), 1, 0, 1); }); });
  add(t, sw, "Ellipsoid_3::tessellate", Kind::out_of_range, "resolution_v 1 between the poles", invalid_argument({"tessellate_parametric_surface", "pole"}),
      [](const Expect& x) {
        Mesh m;
        mesh_call(x, m, [&] { DS::Ellipsoid_3<K>(P3(0, 0, 0), 1, 1, 1).tessellate(m, 8, 1); });
      });
  add(t, sw, "Ellipsoid_3::tessellate", Kind::tiny, "semi-axes of 1e-12", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::Ellipsoid_3<K>(P3(0, 0, 0), 1e-12, 2e-12, 3e-12).tessellate(m, 8, 4); });
    REQUIRE(CGAL::is_closed(m));
  });

  // ---- deformable_superquadric.h
  const std::string dsq = "deformable_superquadric.h";
  add(t, dsq, "Superquadric_3", Kind::negative_size, "size a = -1", invalid_argument({"Superquadric_3", "'a'"}), [](const Expect& x) {
    DS::Superquadric_parameters p;
    p.a = -1;
    call(x, [&] { Superquadric s(p); });
  });
  add(t, dsq, "Superquadric_3", Kind::out_of_range, "squareness 5", invalid_argument({"Superquadric_3", "'e1'"}), [](const Expect& x) {
    DS::Superquadric_parameters p;
    p.e1 = 5;
    call(x, [&] { Superquadric s(p); });
  });
  add(t, dsq, "Superquadric_3", Kind::nan_parameter, "a NaN tapering", invalid_argument({"Superquadric_3", "'t1'"}), [](const Expect& x) {
    DS::Superquadric_parameters p;
    p.t1 = nan_value;
    call(x, [&] { Superquadric s(p); });
  });
  add(t, dsq, "Superquadric_3", Kind::zero_iterations, "a null quaternion", invalid_argument({"Superquadric_3", "rotation"}), [](const Expect& x) {
    DS::Superquadric_parameters p;
    p.rotation = {{0, 0, 0, 0}};
    call(x, [&] { Superquadric s(p); });
  });
  add(t, dsq, "Superquadric_3::tessellate", Kind::out_of_range, "resolution_u 2", invalid_argument({"tessellate_parametric_surface"}),
      [](const Expect& x) {
        Mesh m;
        mesh_call(x, m, [&] { Superquadric().tessellate(m, 2, 8); });
      });
  add(t, dsq, "Deformable_superquadric_3", Kind::nonpositive_weight, "time_step 0", invalid_argument({"Deformable_superquadric_3", "time_step"}),
      [](const Expect& x) {
        DS::Deformable_superquadric_parameters p;
        p.time_step = 0;
        call(x, [&] { Dsq d(Superquadric(), p); });
      });
  add(t, dsq, "Deformable_superquadric_3", Kind::out_of_range, "resolution_u 2", invalid_argument({"Deformable_superquadric_3", "resolution_u"}),
      [](const Expect& x) {
        DS::Deformable_superquadric_parameters p;
        p.resolution_u = 2;
        call(x, [&] { Dsq d(Superquadric(), p); });
      });
  add(t, dsq, "Deformable_superquadric_3", Kind::huge, "a resolution of 10^6 x 10^6 nodes",
      invalid_argument({"Deformable_superquadric_3", "resolution"}), [](const Expect& x) {
        DS::Deformable_superquadric_parameters p;
        p.resolution_u = 1000000;
        p.resolution_v = 1000000;
        call(x, [&] { Dsq d(Superquadric(), p); });
      });
  add(t, dsq, "Deformable_superquadric_3::set_data", Kind::empty, "no point", invalid_argument({"Deformable_superquadric_3::set_data", "at least one"}),
      [](const Expect& x) {
        Dsq d;
        call(x, [&] { d.set_data(std::vector<P3>{}); });
      });
  add(t, dsq, "Deformable_superquadric_3::set_data", Kind::nan, "a NaN point", invalid_argument({"Deformable_superquadric_3::set_data", "not finite"}),
      [](const Expect& x) {
        Dsq d;
        call(x, [&] { d.set_data(with_first_x(sphere_points(20), nan_value)); });
      });
  add(t, dsq, "Deformable_superquadric_3::step", Kind::empty, "no data", invalid_argument({"Deformable_superquadric_3::step", "no data"}),
      [](const Expect& x) {
        Dsq d;
        call(x, [&] { d.step(); });
      });
  add(t, dsq, "Deformable_superquadric_3::run", Kind::single, "one data point", valid(), [](const Expect& x) {
    Dsq d;
    d.set_data(std::vector<P3>{P3(2, 0, 0)});
    call(x, [&] {
      d.run(20);
      Mesh m;
      d.mesh(m);
      require_valid(m);
    });
  });
  add(t, dsq, "fit_deformable_superquadric", Kind::single, "9 points", invalid_argument({"fit_deformable_superquadric", "at least 10"}),
      [](const Expect& x) { call(x, [] { DS::fit_deformable_superquadric(sphere_points(9)); }); });
  add(t, dsq, "fit_deformable_superquadric", Kind::nan, "a NaN point", invalid_argument({"fit_deformable_superquadric", "not finite"}),
      [](const Expect& x) { call(x, [] { DS::fit_deformable_superquadric(with_first_x(sphere_points(30), nan_value)); }); });
  add(t, dsq, "fit_deformable_superquadric", Kind::collinear, "points on a line", invalid_argument({"fit_deformable_superquadric", "line"}),
      [](const Expect& x) { call(x, [] { DS::fit_deformable_superquadric(line_points(30)); }); });
  add(t, dsq, "fit_deformable_superquadric", Kind::coplanar, "points on a plane", invalid_argument({"fit_deformable_superquadric", "plane"}),
      [](const Expect& x) { call(x, [] { DS::fit_deformable_superquadric(plane_points(6)); }); });
  add(t, dsq, "fit_deformable_superquadric", Kind::duplicate, "30 copies of a point", invalid_argument({"fit_deformable_superquadric", "equal"}),
      [](const Expect& x) { call(x, [] { DS::fit_deformable_superquadric(repeated(P3(1, 1, 1), 30)); }); });
  add(t, dsq, "fit_deformable_superquadric", Kind::zero_iterations, "number_of_iterations 0", invalid_argument({"fit_deformable_superquadric", "number_of_iterations"}),
      [](const Expect& x) {
        DS::Superquadric_fit_parameters p;
        p.number_of_iterations = 0;
        call(x, [&] { DS::fit_deformable_superquadric(sphere_points(30), p); });
      });
  for(const double s : {1e12, 1e-12})
    add(t, dsq, "fit_deformable_superquadric", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12", valid(),
        [s](const Expect& x) {
          DS::Superquadric_fit_parameters p;
          p.number_of_iterations = 20;
          call(x, [&] {
            const auto fit = DS::fit_deformable_superquadric(sphere_points(100, s), p);
            REQUIRE(std::isfinite(fit.rms_distance));
            REQUIRE(fit.rms_distance < 0.2 * s);
          });
        });

  // ---- dynamic_nurbs.h
  const std::string dn = "dynamic_nurbs.h";
  add(t, dn, "Dynamic_nurbs_3", Kind::empty, "no patch", invalid_argument({"Dynamic_nurbs_3", "at least one patch"}),
      [](const Expect& x) { call(x, [] { Nurbs n(std::vector<Surface>{}); }); });
  add(t, dn, "Dynamic_nurbs_3", Kind::nonpositive_weight, "mass_density 0", invalid_argument({"Dynamic_nurbs_3", "mass_density"}),
      [](const Expect& x) {
        DS::Dynamic_nurbs_parameters p;
        p.mass_density = 0;
        call(x, [&] { Nurbs n(flat_patch(), p); });
      });
  add(t, dn, "Dynamic_nurbs_3", Kind::nan_parameter, "time_step NaN", invalid_argument({"Dynamic_nurbs_3", "time_step"}), [](const Expect& x) {
    DS::Dynamic_nurbs_parameters p;
    p.time_step = nan_value;
    call(x, [&] { Nurbs n(flat_patch(), p); });
  });
  add(t, dn, "Dynamic_nurbs_3::run", Kind::zero_iterations, "maximum_number_of_iterations 0", valid(), [](const Expect& x) {
    DS::Dynamic_nurbs_parameters p;
    p.maximum_number_of_iterations = 0;
    Nurbs n(flat_patch(), p);
    n.add_point_load(0, 0.5, 0.5, V3(0, 0, 1));
    const Eigen::VectorXd before = n.generalized_coordinates();
    call(x, [&] { REQUIRE(n.run().steps == 0); });
    REQUIRE(n.generalized_coordinates() == before);
  });
  add(t, dn, "Dynamic_nurbs_3::set_generalized_coordinates", Kind::out_of_range, "a vector of the wrong size", invalid_argument({"expected 48"}),
      [](const Expect& x) {
        Nurbs n(flat_patch());
        call(x, [&] { n.set_generalized_coordinates(Eigen::VectorXd::Zero(3)); });
      });
  add(t, dn, "Dynamic_nurbs_3::set_generalized_coordinates", Kind::nan, "a NaN coordinate", invalid_argument({"set_generalized_coordinates", "not finite"}),
      [](const Expect& x) {
        Nurbs n(flat_patch());
        Eigen::VectorXd q = n.generalized_coordinates();
        q(4) = nan_value;
        const Eigen::VectorXd before = n.generalized_coordinates();
        call(x, [&] { n.set_generalized_coordinates(q); });
        REQUIRE(n.generalized_coordinates() == before);
      });
  add(t, dn, "Dynamic_nurbs_3::set_potential_field", Kind::nan_parameter, "weight NaN", invalid_argument({"not finite"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    auto bowl = DS::make_implicit_field<K>([](const P3& p) { return p.z(); });
    call(x, [&] { n.set_potential_field(bowl, nan_value); });
  });
  add(t, dn, "Dynamic_nurbs_3::add_point_load", Kind::nan, "a NaN force", invalid_argument({"not finite"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    call(x, [&] { n.add_point_load(0, 0.5, 0.5, V3(nan_value, 0, 0)); });
  });
  add(t, dn, "Dynamic_nurbs_3::add_spring", Kind::negative_size, "stiffness -1", invalid_argument({"stiffness"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    call(x, [&] { n.add_spring(0, 0.5, 0.5, P3(0, 0, 0), -1); });
  });
  add(t, dn, "Dynamic_nurbs_3::add_spring", Kind::nan_parameter, "u = NaN", invalid_argument({"not in the domain"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    call(x, [&] { n.add_spring(0, nan_value, 0.5, P3(0, 0, 0), 1); });
  });
  add(t, dn, "Dynamic_nurbs_3::fix_control_point", Kind::out_of_range, "no patch 1", invalid_argument({"no patch 1"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    call(x, [&] { n.fix_control_point(1, 0, 0); });
  });
  add(t, dn, "Dynamic_nurbs_3::fix_surface_point", Kind::out_of_range, "u outside the domain", invalid_argument({"not in the domain"}),
      [](const Expect& x) {
        Nurbs n(flat_patch());
        call(x, [&] { n.fix_surface_point(0, 4.5, 0.5); });
      });
  add(t, dn, "Dynamic_nurbs_3::join", Kind::duplicate, "a patch joined to itself", invalid_argument({"itself"}), [](const Expect& x) {
    Nurbs n(std::vector<Surface>{flat_patch(), flat_patch()});
    call(x, [&] { n.join(0, DS::Patch_side::U_MAX, 0, DS::Patch_side::U_MAX); });
  });
  add(t, dn, "Dynamic_nurbs_3::static_solution", Kind::empty, "nothing fixed: a singular stiffness", runtime_error({"singular"}),
      [](const Expect& x) {
        Nurbs n(flat_patch());
        call(x, [&] { n.static_solution(); });
      });
  add(t, dn, "Dynamic_nurbs_3::step", Kind::nan, "a force field that is NaN", runtime_error({"Dynamic_nurbs_3", "not finite"}), [](const Expect& x) {
    Nurbs n(flat_patch());
    n.set_force_field([](const P3&, const V3&) { return V3(nan_value, 0, 0); });
    const Eigen::VectorXd before = n.generalized_coordinates();
    call(x, [&] { n.step(); });
    REQUIRE(n.generalized_coordinates() == before);
  });
  add(t, dn, "fit_dynamic_nurbs", Kind::single, "fewer points than control points", invalid_argument({"fit_dynamic_nurbs", "only 10 points"}),
      [](const Expect& x) {
        std::vector<P3> pts = scaled(plane_points(4), 3);
        pts.resize(10);
        call(x, [&] { DS::fit_dynamic_nurbs(pts, flat_patch()); });
      });
  add(t, dn, "fit_dynamic_nurbs", Kind::nan, "a NaN point", invalid_argument({"fit_dynamic_nurbs", "point 0 is not finite"}),
      [](const Expect& x) { call(x, [] { DS::fit_dynamic_nurbs(with_first_x(scaled(plane_points(8), 3), nan_value), flat_patch()); }); });
  add(t, dn, "fit_dynamic_nurbs", Kind::duplicate, "64 copies of a point", valid(), [](const Expect& x) {
    call(x, [] {
      const auto r = DS::fit_dynamic_nurbs(repeated(P3(1, 1, 1), 64), flat_patch());
      REQUIRE(is_finite(r.surface.point(1.5, 1.5)));
    });
  });
  add(t, dn, "fit_dynamic_nurbs", Kind::huge, "points at 1e12 off the patch", valid(), [](const Expect& x) {
    std::vector<P3> pts = scaled(plane_points(8), 3);
    for(auto& p : pts)
      p = P3(p.x(), p.y(), 1e12);
    call(x, [&] {
      const auto r = DS::fit_dynamic_nurbs(pts, flat_patch());
      REQUIRE(r.surface.point(1.5, 1.5).z() == Approx(1e12));
    });
  });

  // ---- probabilistic_fitting.h
  const std::string pf = "probabilistic_fitting.h";
  add(t, pf, "Gaussian_prior", Kind::out_of_range, "a precision of the wrong size", invalid_argument({"Gaussian_prior"}), [](const Expect& x) {
    call(x, [] { DS::Gaussian_prior g(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(3, 3)); });
  });
  add(t, pf, "Gaussian_prior", Kind::nan, "a NaN mean", invalid_argument({"Gaussian_prior", "finite"}), [](const Expect& x) {
    Eigen::VectorXd m = Eigen::VectorXd::Zero(2);
    m(1) = nan_value;
    call(x, [&] { DS::Gaussian_prior g(m, Eigen::MatrixXd::Identity(2, 2)); });
  });
  add(t, pf, "Gaussian_prior", Kind::nonpositive_weight, "a negative eigenvalue", invalid_argument({"Gaussian_prior", "positive semi-definite"}),
      [](const Expect& x) { call(x, [] { DS::Gaussian_prior g(Eigen::VectorXd::Zero(2), -Eigen::MatrixXd::Identity(2, 2)); }); });
  add(t, pf, "Gaussian_prior::isotropic", Kind::nan_parameter, "a = NaN", invalid_argument({"Gaussian_prior"}),
      [](const Expect& x) { call(x, [] { DS::Gaussian_prior::isotropic(Eigen::VectorXd::Zero(2), nan_value); }); });
  add(t, pf, "Gaussian_prior::set_mean", Kind::out_of_range, "a mean of the wrong size", invalid_argument({"Gaussian_prior"}), [](const Expect& x) {
    DS::Gaussian_prior g = DS::Gaussian_prior::isotropic(Eigen::VectorXd::Zero(2), 1);
    call(x, [&] { g.set_mean(Eigen::VectorXd::Zero(5)); });
    REQUIRE(g.mean().size() == 2);
  });
  add(t, pf, "map_fit", Kind::nonpositive_weight, "sensor_noise_variance 0", invalid_argument({"map_fit", "sensor_noise_variance"}),
      [](const Expect& x) {
        const DS::Linear_gaussian_model model(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(2));
        DS::Map_fit_parameters p;
        p.sensor_noise_variance = 0;
        call(x, [&] { DS::map_fit(model, p); });
      });
  add(t, pf, "map_fit", Kind::out_of_range, "a start of the wrong size", invalid_argument({"map_fit", "start"}), [](const Expect& x) {
    const DS::Linear_gaussian_model model(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(2));
    call(x, [&] { DS::map_fit(model, Eigen::VectorXd::Zero(3)); });
  });
  add(t, pf, "map_fit", Kind::empty, "a parameter that nothing determines", runtime_error({"map_fit", "singular"}), [](const Expect& x) {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(2, 2);
    g(0, 0) = 1;
    g(1, 0) = 1;
    const DS::Linear_gaussian_model model(g, Eigen::VectorXd::Ones(2));
    call(x, [&] { DS::map_fit(model); });
  });
  add(t, pf, "map_fit", Kind::zero_iterations, "maximum_number_of_iterations 0", valid(), [](const Expect& x) {
    const DS::Linear_gaussian_model model(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(2));
    DS::Map_fit_parameters p;
    p.maximum_number_of_iterations = 0;
    call(x, [&] {
      const DS::Map_fit_result r = DS::map_fit(model, p);
      REQUIRE(r.iterations == 0);
      REQUIRE(r.estimate.allFinite());
    });
  });
  add(t, pf, "chi_square_quantile", Kind::out_of_range, "probability 1", invalid_argument({"chi_square_quantile"}),
      [](const Expect& x) { call(x, [] { DS::chi_square_quantile(1.0, 2); }); });
  add(t, pf, "chi_square_quantile", Kind::zero_iterations, "0 degrees of freedom", invalid_argument({"chi_square_quantile"}),
      [](const Expect& x) { call(x, [] { DS::chi_square_quantile(0.5, 0); }); });
  add(t, pf, "Kalman_filter", Kind::nonpositive_weight, "a covariance that is not positive definite", invalid_argument({"Kalman_filter"}),
      [](const Expect& x) { call(x, [] { DS::Kalman_filter k(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Zero(2, 2)); }); });
  add(t, pf, "Kalman_filter", Kind::empty, "no parameter", invalid_argument({"Kalman_filter"}),
      [](const Expect& x) { call(x, [] { DS::Kalman_filter k{Eigen::VectorXd(), Eigen::MatrixXd()}; }); });
  add(t, pf, "Kalman_filter::predict", Kind::negative_size, "dt = -1", invalid_argument({"Kalman_filter::predict", "dt"}), [](const Expect& x) {
    DS::Kalman_filter k(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
    call(x, [&] { k.predict(-1); });
  });
  add(t, pf, "Kalman_filter::predict", Kind::huge, "dt = 1e200", runtime_error({"Kalman_filter::predict", "overflowed"}), [](const Expect& x) {
    DS::Kalman_filter k(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
    const Eigen::VectorXd before = k.state();
    call(x, [&] { k.predict(1e200); });
    REQUIRE(k.state() == before);
  });
  add(t, pf, "Kalman_filter::update", Kind::nan, "a NaN measurement", invalid_argument({"Kalman_filter::update", "finite"}), [](const Expect& x) {
    DS::Kalman_filter k(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
    Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
    z(0) = nan_value;
    call(x, [&] { k.update(z, Eigen::MatrixXd::Identity(2, 2)); });
    REQUIRE(k.state().allFinite());
  });
  add(t, pf, "Kalman_filter::set_process_noise", Kind::negative_size, "a negative noise", invalid_argument({"Kalman_filter::set_process_noise"}),
      [](const Expect& x) {
        DS::Kalman_filter k(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
        call(x, [&] { k.set_process_noise(-Eigen::VectorXd::Ones(2)); });
      });
  add(t, pf, "Linear_gaussian_model", Kind::nonpositive_weight, "a weight of 0", invalid_argument({"Linear_gaussian_model", "weight"}),
      [](const Expect& x) {
        call(x, [] { DS::Linear_gaussian_model m(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(2), Eigen::VectorXd::Zero(2)); });
      });
  add(t, pf, "Linear_gaussian_model", Kind::out_of_range, "observations of the wrong size", invalid_argument({"Linear_gaussian_model"}),
      [](const Expect& x) { call(x, [] { DS::Linear_gaussian_model m(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(3)); }); });
  add(t, pf, "Disc_model_2", Kind::collinear, "points on a line", invalid_argument({"Disc_model_2", "collinear"}), [](const Expect& x) {
    call(x, [] { DS::Disc_model_2<K> m(std::vector<P2>{P2(0, 0), P2(1, 1), P2(2, 2), P2(3, 3)}); });
  });
  add(t, pf, "Disc_model_2", Kind::single, "two points", invalid_argument({"Disc_model_2"}), [](const Expect& x) {
    call(x, [] { DS::Disc_model_2<K> m(std::vector<P2>{P2(0, 0), P2(1, 1)}); });
  });
  add(t, pf, "Disc_model_2", Kind::nan, "a NaN point", invalid_argument({"Disc_model_2", "finite"}), [](const Expect& x) {
    call(x, [] { DS::Disc_model_2<K> m(std::vector<P2>{P2(0, 0), P2(1, 0), P2(nan_value, 1)}); });
  });
  add(t, pf, "Disc_model_2", Kind::huge, "a circle of radius 1e12, fitted", valid(), [](const Expect& x) {
    call(x, [] {
      const DS::Disc_model_2<K> m(circle_2(P2(1e12, 0), 1e12, 20));
      const auto r = DS::map_fit(m);
      REQUIRE(r.estimate(2) == Approx(1e12));
    });
  });
  add(t, pf, "disc_edge_points", Kind::negative_size, "radius -1", invalid_argument({"disc_edge_points", "radius"}), [](const Expect& x) {
    call(x, [] { DS::disc_edge_points(disc_image(32), P2(16, 16), -1, 4); });
  });
  add(t, pf, "disc_edge_points", Kind::zero_iterations, "2 rays", invalid_argument({"disc_edge_points", "rays"}), [](const Expect& x) {
    call(x, [] { DS::disc_edge_points(disc_image(32), P2(16, 16), 8, 4, 2); });
  });
  add(t, pf, "disc_edge_points", Kind::nan, "a NaN centre", invalid_argument({"disc_edge_points"}), [](const Expect& x) {
    call(x, [] { DS::disc_edge_points(disc_image(32), P2(nan_value, 16), 8, 4); });
  });
  add(t, pf, "disc_edge_points", Kind::single, "a flat image (no edge)", valid(), [](const Expect& x) {
    const Image2 flat({16, 16}, {1, 1}, P2(0, 0), std::vector<double>(256, 1.0));
    call(x, [&] { REQUIRE(DS::disc_edge_points(flat, P2(8, 8), 4, 2, 16, 0.25, 0.1).empty()); });
  });
  add(t, pf, "Contour_model_2", Kind::empty, "no edge point", invalid_argument({"Contour_model_2", "edge point"}), [](const Expect& x) {
    call(x, [] { DS::Contour_model_2<K> m(circle_2(P2(0, 0), 1, 8), std::vector<P2>{}, 1, 1); });
  });
  add(t, pf, "Contour_model_2", Kind::negative_size, "alpha -1", invalid_argument({"Contour_model_2", "alpha"}), [](const Expect& x) {
    call(x, [] { DS::Contour_model_2<K> m(circle_2(P2(0, 0), 1, 8), circle_2(P2(0, 0), 1.1, 8), -1, 1); });
  });
  add(t, pf, "Contour_model_2::set_initial_contour", Kind::nan, "a NaN coordinate", invalid_argument({"Contour_model_2"}), [](const Expect& x) {
    DS::Contour_model_2<K> m(circle_2(P2(0, 0), 1, 8), circle_2(P2(0, 0), 1.1, 8), 1, 1);
    Eigen::VectorXd u = m.initial_parameters();
    u(3) = nan_value;
    call(x, [&] { m.set_initial_contour(u); });
    REQUIRE(m.initial_parameters().allFinite());
  });
  add(t, pf, "Dynamic_nurbs_model_3", Kind::empty, "no observation", invalid_argument({"Dynamic_nurbs_model_3", "observation"}), [](const Expect& x) {
    const Nurbs n(flat_patch());
    call(x, [&] { DS::Dynamic_nurbs_model_3<Nurbs> m(n, {}); });
  });
  add(t, pf, "Dynamic_nurbs_model_3", Kind::out_of_range, "an observation outside the domain", invalid_argument({"Dynamic_nurbs_model_3", "observation 0", "not in the domain"}),
      [](const Expect& x) {
        const Nurbs n(flat_patch());
        call(x, [&] { DS::Dynamic_nurbs_model_3<Nurbs> m(n, {DS::Dynamic_nurbs_model_3<Nurbs>::Observation{0, 7.0, 0.5, P3(0, 0, 0)}}); });
      });
  add(t, pf, "Superquadric_model_3", Kind::single, "5 points", invalid_argument({"Superquadric_model_3", "14"}), [](const Expect& x) {
    call(x, [] { DS::Superquadric_model_3<Superquadric> m(Superquadric(), std::vector<P3>(5, P3(0, 0, 0))); });
  });
  add(t, pf, "Superquadric_model_3", Kind::nan, "a NaN point", invalid_argument({"Superquadric_model_3", "finite"}), [](const Expect& x) {
    call(x, [] { DS::Superquadric_model_3<Superquadric> m(Superquadric(), with_first_x(sphere_points(30), nan_value)); });
  });

  // ---- oriented_particles.h
  const std::string op = "oriented_particles.h";
  add(t, op, "Lennard_jones_potential", Kind::nonpositive_weight, "A = 0", invalid_argument({"Lennard_jones_potential", "'A'"}),
      [](const Expect& x) { call(x, [] { DS::Lennard_jones_potential p(0, 1, 12, 6); }); });
  add(t, op, "Lennard_jones_potential", Kind::out_of_range, "n <= m", invalid_argument({"Lennard_jones_potential", "exceed"}),
      [](const Expect& x) { call(x, [] { DS::Lennard_jones_potential p(1, 1, 6, 6); }); });
  add(t, op, "Lennard_jones_potential::from_minimum", Kind::nan_parameter, "spacing NaN", invalid_argument({"Lennard_jones_potential", "spacing"}),
      [](const Expect& x) { call(x, [] { DS::Lennard_jones_potential::from_minimum(nan_value, 1); }); });
  add(t, op, "Oriented_particle_system_3", Kind::nonpositive_weight, "mass 0", invalid_argument({"Oriented_particle_system_3", "mass"}),
      [](const Expect& x) {
        DS::Oriented_particle_parameters p;
        p.mass = 0;
        call(x, [&] { Particles s(p); });
      });
  add(t, op, "Oriented_particle_system_3", Kind::out_of_range, "cutoff below taper_start", invalid_argument({"Oriented_particle_system_3", "taper_start"}),
      [](const Expect& x) {
        DS::Oriented_particle_parameters p;
        p.cutoff = 1.2;
        call(x, [&] { Particles s(p); });
      });
  add(t, op, "Oriented_particle_system_3", Kind::zero_iterations, "growth_period 0", invalid_argument({"Oriented_particle_system_3", "growth_period"}),
      [](const Expect& x) {
        DS::Oriented_particle_parameters p;
        p.growth_period = 0;
        call(x, [&] { Particles s(p); });
      });
  add(t, op, "Oriented_particle_system_3::add_particle", Kind::nan, "a NaN position", invalid_argument({"add_particle", "not finite"}),
      [](const Expect& x) {
        Particles s;
        call(x, [&] { s.add_particle(P3(nan_value, 0, 0), V3(0, 0, 1)); });
        REQUIRE(s.number_of_particles() == 0);
      });
  add(t, op, "Oriented_particle_system_3::add_particle", Kind::empty, "a null normal", invalid_argument({"add_particle", "null"}),
      [](const Expect& x) {
        Particles s;
        call(x, [&] { s.add_particle(P3(0, 0, 0), V3(0, 0, 0)); });
      });
  add(t, op, "Oriented_particle_system_3::add_particles", Kind::nan, "a NaN point among others", invalid_argument({"add_particles", "not finite"}),
      [](const Expect& x) {
        Particles s;
        call(x, [&] { s.add_particles(with_first_x(sphere_points(10), nan_value)); });
        REQUIRE(s.number_of_particles() == 0);
      });
  add(t, op, "Oriented_particle_system_3::set_position", Kind::out_of_range, "no particle 3", valid(), [](const Expect& x) {
    // documented: an index out of range throws std::out_of_range
    Particles s;
    call(x, [&] { REQUIRE_THROWS_AS(s.set_position(3, P3(0, 0, 0)), std::out_of_range); });
  });
  add(t, op, "Oriented_particle_system_3::set_normal", Kind::nan, "a NaN normal", invalid_argument({"set_normal"}), [](const Expect& x) {
    Particles s;
    s.add_particle(P3(0, 0, 0), V3(0, 0, 1));
    call(x, [&] { s.set_normal(0, V3(nan_value, 0, 0)); });
    REQUIRE(s.normal(0) == V3(0, 0, 1));
  });
  add(t, op, "Oriented_particle_system_3::set_data", Kind::nan_parameter, "iso NaN", invalid_argument({"set_data", "iso"}), [](const Expect& x) {
    Particles s;
    auto f = DS::make_implicit_field<K>([](const P3& p) { return p.z(); });
    call(x, [&] { s.set_data(f, nan_value); });
  });
  add(t, op, "Oriented_particle_system_3::add_spring", Kind::nonpositive_weight, "stiffness 0", invalid_argument({"add_spring", "stiffness"}),
      [](const Expect& x) {
        Particles s;
        s.add_particle(P3(0, 0, 0), V3(0, 0, 1));
        call(x, [&] { s.add_spring(0, P3(1, 0, 0), 0); });
      });
  add(t, op, "Oriented_particle_system_3::add_tool", Kind::negative_size, "radius -1", invalid_argument({"add_tool", "radius"}), [](const Expect& x) {
    Particles s;
    call(x, [&] { s.add_tool(P3(0, 0, 0), P3(1, 0, 0), -1, 1); });
  });
  add(t, op, "Oriented_particle_system_3::step", Kind::empty, "no particle", valid(), [](const Expect& x) {
    Particles s;
    call(x, [&] {
      s.step();
      REQUIRE(s.number_of_particles() == 0);
    });
  });
  add(t, op, "Oriented_particle_system_3::step", Kind::nan, "an external force that is NaN", runtime_error({"Oriented_particle_system_3::step", "not finite"}),
      [](const Expect& x) {
        Particles s;
        s.add_particles(sphere_points(10));
        s.set_external_force([](std::size_t, const P3&, const V3&) { return V3(nan_value, 0, 0); });
        const P3 before = s.position(0);
        call(x, [&] { s.step(); });
        REQUIRE(s.position(0) == before);
      });
  add(t, op, "Oriented_particle_system_3::run", Kind::duplicate, "particles at one point", valid(), [](const Expect& x) {
    Particles s;
    for(int i = 0; i < 5; ++i)
      s.add_particle(P3(0, 0, 0), V3(0, 0, 1));
    call(x, [&] {
      s.run(10);
      for(std::size_t i = 0; i < s.number_of_particles(); ++i)
        REQUIRE(is_finite(s.position(i)));
    });
  });
  add(t, op, "Oriented_particle_system_3::triangulate", Kind::single, "one particle", valid(), [](const Expect& x) {
    Particles s;
    s.add_particle(P3(0, 0, 0), V3(0, 0, 1));
    Mesh m;
    mesh_call(x, m, [&] { s.triangulate(m); });
    REQUIRE(m.number_of_faces() == 0);
  });
  add(t, op, "fit_oriented_particles", Kind::single, "two points", invalid_argument({"fit_oriented_particles", "3 points"}), [](const Expect& x) {
    const std::vector<P3> pts{P3(0, 0, 0), P3(1, 0, 0)};
    Mesh m;
    points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m); });
  });
  add(t, op, "fit_oriented_particles", Kind::nan, "a NaN point", invalid_argument({"fit_oriented_particles", "not finite"}), [](const Expect& x) {
    const std::vector<P3> pts = with_first_x(sphere_points(50), nan_value);
    Mesh m;
    points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m); });
  });
  add(t, op, "fit_oriented_particles", Kind::collinear, "points on a line", invalid_argument({"fit_oriented_particles", "line"}), [](const Expect& x) {
    const std::vector<P3> pts = line_points(30);
    Mesh m;
    points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m); });
  });
  add(t, op, "fit_oriented_particles", Kind::duplicate, "30 copies of a point", invalid_argument({"fit_oriented_particles"}), [](const Expect& x) {
    const std::vector<P3> pts = repeated(P3(1, 1, 1), 30);
    Mesh m;
    points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m); });
  });
  add(t, op, "fit_oriented_particles", Kind::coplanar, "a flat grid of points", valid(), [](const Expect& x) {
    const std::vector<P3> pts = plane_points(8);
    Mesh m;
    points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m, CGAL::parameters::number_of_iterations(20)); });
    for(auto v : m.vertices())
      REQUIRE(std::abs(m.point(v).z()) < 0.2);
  });
  for(const double s : {1e12, 1e-12})
    add(t, op, "fit_oriented_particles", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12", valid(),
        [s](const Expect& x) {
          const std::vector<P3> pts = sphere_points(150, s);
          Mesh m;
          points_call(x, pts, m, [&] { DS::fit_oriented_particles<CGAL::Sequential_tag>(pts, m, CGAL::parameters::number_of_iterations(20)); });
          for(auto v : m.vertices())
            REQUIRE(std::sqrt(CGAL::squared_distance(m.point(v), P3(0, 0, 0))) == Approx(s).epsilon(0.3));
        });
}

void add_sketch_cases(Table& t)
{
  const std::string sk = "sketch_inflation.h";
  using Strokes = std::vector<std::vector<P2> >;
  using Plane = DS::Sketch_plane_3<K>;
  // inflate_sketch on `strokes` adds to a mesh that already holds a tetrahedron: unchanged on an error
  auto inflate = [](const Strokes& strokes, auto np) {
    return [strokes, np](const Expect& x) {
      Mesh m = tetrahedron(1, P3(10, 10, 10));
      mesh_call(x, m, [&] { DS::inflate_sketch<CGAL::Sequential_tag>(strokes, Plane(), m, np); });
    };
  };
  const auto none = CGAL::parameters::default_values();
  const Strokes disc{stroke_circle(0, 0, 1)};
  add(t, sk, "inflate_sketch", Kind::empty, "no stroke", invalid_argument({"inflate_sketch", "empty"}), inflate(Strokes{}, none));
  add(t, sk, "inflate_sketch", Kind::single, "a stroke of one point", invalid_argument({"inflate_sketch", "stroke 0", "fewer than 3"}),
      inflate(Strokes{{P2(0, 0)}}, none));
  {
    Strokes s = disc;
    s[0][5] = P2(nan_value, 0);
    add(t, sk, "inflate_sketch", Kind::nan, "a NaN stroke point", invalid_argument({"inflate_sketch", "non-finite", "point 5"}),
        inflate(s, none));
    s[0][5] = P2(0, inf_value);
    add(t, sk, "inflate_sketch", Kind::infinite, "an infinite stroke point", invalid_argument({"inflate_sketch", "non-finite"}),
        inflate(s, none));
  }
  add(t, sk, "inflate_sketch", Kind::duplicate, "a stroke of one point repeated",
      invalid_argument({"inflate_sketch", "fewer than 3 distinct points"}), inflate(Strokes{{P2(1, 1), P2(1, 1), P2(1, 1), P2(1, 1)}}, none));
  add(t, sk, "inflate_sketch", Kind::collinear, "a stroke on a line", invalid_argument({"inflate_sketch", "degenerate"}),
      inflate(Strokes{{P2(0, 0), P2(1, 0), P2(2, 0)}}, none));
  add(t, sk, "inflate_sketch", Kind::degenerate_face, "two equal strokes (no region)", invalid_argument({"inflate_sketch", "no region"}),
      inflate(Strokes{disc[0], disc[0]}, none));
  add(t, sk, "inflate_sketch", Kind::out_of_range, "a stroke that is not closed", invalid_argument({"inflate_sketch", "not closed"}),
      [](const Expect& x) {
        std::vector<P2> arc;
        for(int k = 0; k <= 40; ++k)
          arc.emplace_back(std::cos(CGAL_PI * k / 40), std::sin(CGAL_PI * k / 40));
        Mesh m = tetrahedron(1, P3(10, 10, 10));
        mesh_call(x, m, [&] { DS::inflate_sketch<CGAL::Sequential_tag>(Strokes{arc}, Plane(), m); });
      });
  add(t, sk, "inflate_sketch", Kind::nonpositive_weight, "thickness 0", invalid_argument({"inflate_sketch", "thickness"}),
      inflate(disc, DSP::thickness(0.0)));
  add(t, sk, "inflate_sketch", Kind::negative_size, "target_edge_length -1", invalid_argument({"inflate_sketch", "target_edge_length"}),
      inflate(disc, DSP::target_edge_length(-1.0)));
  add(t, sk, "inflate_sketch", Kind::zero_iterations, "number_of_iterations 0", invalid_argument({"inflate_sketch", "number_of_iterations"}),
      inflate(disc, CGAL::parameters::number_of_iterations(0)));
  add(t, sk, "inflate_sketch", Kind::nan_parameter, "velocity NaN", invalid_argument({"inflate_sketch", "velocity"}),
      inflate(disc, DSP::velocity(nan_value)));
  add(t, sk, "inflate_sketch", Kind::out_of_range, "cfl_number 1.5", invalid_argument({"inflate_sketch", "cfl_number"}),
      inflate(disc, DSP::cfl_number(1.5)));
  add(t, sk, "inflate_sketch", Kind::out_of_range, "a target edge too long for the region", invalid_argument({"inflate_sketch", "too thin"}),
      inflate(disc, DSP::target_edge_length(0.6)));
  // far from the origin, and small: the same closed surface, moved or scaled
  for(const double s : {1e12, 1e-12}) {
    const bool far = s > 1;
    add(t, sk, "inflate_sketch", far ? Kind::huge : Kind::tiny, far ? "a circle of radius 1e6 at 1e12" : "a circle of radius 1e-12",
        valid(), [s, far](const Expect& x) {
          const Strokes strokes{far ? stroke_circle(s, 0, 1e6) : stroke_circle(0, 0, s)};
          const double r = far ? 1e6 : s;
          Mesh m;
          mesh_call(x, m, [&] {
            DS::inflate_sketch<CGAL::Sequential_tag>(strokes, Plane(), m, DSP::target_edge_length(r / 4));
          });
          REQUIRE(CGAL::is_closed(m));
          for(auto v : m.vertices())
            REQUIRE(std::sqrt(CGAL::squared_distance(m.point(v), P3(far ? s : 0, 0, 0))) == Approx(r).epsilon(0.05));
        });
  }
  add(t, sk, "Sketch_plane_3", Kind::nan, "a NaN origin", invalid_argument({"Sketch_plane_3"}), [](const Expect& x) {
    call(x, [] { Plane(P3(nan_value, 0, 0), V3(1, 0, 0), V3(0, 1, 0)); });
  });
  add(t, sk, "Sketch_plane_3", Kind::collinear, "two parallel axes", invalid_argument({"Sketch_plane_3", "orthonormal"}), [](const Expect& x) {
    call(x, [] { Plane(P3(0, 0, 0), V3(1, 0, 0), V3(1, 0, 0)); });
  });
  add(t, sk, "Sketch_field_3", Kind::empty, "no stroke", invalid_argument({"Sketch_field_3", "empty"}), [](const Expect& x) {
    call(x, [] { DS::Sketch_field_3<K>(Strokes{}, Plane()); });
  });
  add(t, sk, "Sketch_field_3", Kind::negative_size, "grid_spacing -1", invalid_argument({"Sketch_field_3", "grid_spacing"}),
      [](const Expect& x) { call(x, [] { DS::Sketch_field_3<K>(Strokes{stroke_circle(0, 0, 1)}, Plane(), DSP::grid_spacing(-1.0)); }); });
  add(t, sk, "make_sketch_speed", Kind::nonpositive_weight, "transition width 0", invalid_argument({"make_sketch_speed"}),
      [](const Expect& x) {
        const DS::Sketch_field_3<K> f(Strokes{stroke_circle(0, 0, 1)}, Plane());
        call(x, [&] { DS::make_sketch_speed(f, 1.0, 0.01, 0.0); });
      });
  // a negative minimum radius is no minimum: the seed of the disc
  add(t, sk, "sketch_seed_spheres", Kind::negative_size, "minimum radius -1", valid(), [](const Expect& x) {
    const DS::Sketch_field_3<K> f(Strokes{stroke_circle(0, 0, 1)}, Plane());
    std::vector<K::Sphere_3> seeds;
    call(x, [&] { seeds = DS::sketch_seed_spheres(f, -1.0); });
    REQUIRE(seeds.size() == 1);
    REQUIRE(std::sqrt(CGAL::to_double(seeds[0].squared_radius())) == Approx(0.5).epsilon(0.02));
  });
}

void add_scalar_field_cases(Table& t)
{
  const std::string sf = "scalar_field_deformation.h";
  using Blobs = DS::Gaussian_blobs_3<K>;
  const auto bump = [] {
    Blobs b;
    b.add_blob(P3(1, 0, 0), 1, 0.3);
    return b;
  };
  // deform_by_scalar_field on the mesh `m` under one bump: unchanged on an error
  auto deform = [bump](Mesh (*make)(), auto np) {
    return [bump, make, np](const Expect& x) {
      Mesh m = make();
      mesh_call(x, m, [&] { DS::deform_by_scalar_field<CGAL::Sequential_tag>(m, bump(), np); });
    };
  };
  Mesh (*unit)() = [] { return sphere(2); };
  const auto t01 = DSP::evolution_time(0.1);
  add(t, sf, "deform_by_scalar_field", Kind::empty, "an empty mesh", invalid_argument({"deform_by_scalar_field", "empty"}),
      deform([] { return Mesh(); }, t01));
  add(t, sf, "deform_by_scalar_field", Kind::non_manifold, "an open mesh", invalid_argument({"deform_by_scalar_field", "closed"}),
      deform([] { return sheet(4); }, t01));
  add(t, sf, "deform_by_scalar_field", Kind::nan, "a NaN vertex", invalid_argument({"deform_by_scalar_field", "finite"}),
      deform([] { return with_first_x(sphere(2), nan_value); }, t01));
  add(t, sf, "deform_by_scalar_field", Kind::infinite, "an infinite vertex", invalid_argument({"deform_by_scalar_field", "finite"}),
      deform([] { return with_first_x(sphere(2), inf_value); }, t01));
  add(t, sf, "deform_by_scalar_field", Kind::non_triangle, "a cube of quads", invalid_argument({"deform_by_scalar_field", "triangle"}),
      deform([] { return cube_of_quads(); }, t01));
  add(t, sf, "deform_by_scalar_field", Kind::out_of_range, "no evolution_time", invalid_argument({"deform_by_scalar_field", "evolution_time"}),
      deform(unit, CGAL::parameters::default_values()));
  add(t, sf, "deform_by_scalar_field", Kind::nonpositive_weight, "evolution_time 0", invalid_argument({"deform_by_scalar_field", "evolution_time"}),
      deform(unit, DSP::evolution_time(0.0)));
  add(t, sf, "deform_by_scalar_field", Kind::nan_parameter, "evolution_time NaN", invalid_argument({"deform_by_scalar_field", "evolution_time"}),
      deform(unit, DSP::evolution_time(nan_value)));
  add(t, sf, "deform_by_scalar_field", Kind::negative_size, "target_edge_length -1",
      invalid_argument({"deform_by_scalar_field", "target_edge_length"}), deform(unit, DSP::evolution_time(0.1, DSP::target_edge_length(-1.0))));
  add(t, sf, "deform_by_scalar_field", Kind::out_of_range, "cfl_number 1.5", invalid_argument({"deform_by_scalar_field", "cfl_number"}),
      deform(unit, DSP::evolution_time(0.1, DSP::cfl_number(1.5))));
  add(t, sf, "deform_by_scalar_field", Kind::zero_iterations, "number_of_iterations 0",
      invalid_argument({"deform_by_scalar_field", "number_of_iterations"}),
      deform(unit, DSP::evolution_time(0.1, CGAL::parameters::number_of_iterations(0u))));
  add(t, sf, "deform_by_scalar_field", Kind::disconnected, "two spheres", valid(), [bump](const Expect& x) {
    Mesh m = two_spheres();
    mesh_call(x, m, [&] { DS::deform_by_scalar_field<CGAL::Sequential_tag>(m, bump(), DSP::evolution_time(0.05)); });
    REQUIRE(CGAL::is_closed(m));
  });
  add(t, sf, "deform_by_scalar_field", Kind::nan, "a field that is NaN", invalid_argument({"deform_by_scalar_field", "not finite"}),
      [](const Expect& x) {
        Mesh m = sphere(2);
        struct Nan_field
        {
          double value(const P3&) const { return nan_value; }
          V3 gradient(const P3&) const { return V3(0, 0, 0); }
        };
        mesh_call(x, m, [&] { DS::deform_by_scalar_field<CGAL::Sequential_tag>(m, Nan_field(), DSP::evolution_time(0.1)); });
      });
  add(t, sf, "Gaussian_blobs_3::add_blob", Kind::nonpositive_weight, "width 0", invalid_argument({"add_blob", "width"}), [](const Expect& x) {
    Blobs b;
    call(x, [&] { b.add_blob(P3(0, 0, 0), 1, 0); });
    REQUIRE(b.number_of_blobs() == 0);
  });
  add(t, sf, "Gaussian_blobs_3::add_blob", Kind::infinite, "an infinite centre", invalid_argument({"add_blob", "centre"}), [](const Expect& x) {
    Blobs b;
    call(x, [&] { b.add_blob(P3(inf_value, 0, 0), 1, 1); });
  });
  add(t, sf, "Gaussian_blobs_3::add_tube", Kind::single, "a polyline of one point", invalid_argument({"add_tube", "two points"}),
      [](const Expect& x) {
        Blobs b;
        call(x, [&] { b.add_tube(std::vector<P3>{P3(0, 0, 0)}, 1, 1); });
      });
  add(t, sf, "Gaussian_blobs_3::add_tube", Kind::duplicate, "a polyline of one repeated point", invalid_argument({"add_tube", "zero length"}),
      [](const Expect& x) {
        Blobs b;
        call(x, [&] { b.add_tube(std::vector<P3>{P3(1, 1, 1), P3(1, 1, 1)}, 1, 1); });
      });
  add(t, sf, "Gaussian_blobs_3::add_tube", Kind::huge, "a polyline 1e12 widths long", invalid_argument({"add_tube", "widths long"}),
      [](const Expect& x) {
        Blobs b;
        call(x, [&] { b.add_tube(std::vector<P3>{P3(0, 0, 0), P3(1e12, 0, 0)}, 1, 1); });
      });
  add(t, sf, "Painted_surface_field_3", Kind::empty, "an empty reference", invalid_argument({"Painted_surface_field_3", "empty"}),
      [](const Expect& x) {
        Mesh m;
        auto paint = m.add_property_map<vertex_descriptor, double>("v:paint", 0.0).first;
        call(x, [&] { DS::Painted_surface_field_3<Mesh, decltype(paint)>(m, paint); });
      });
  add(t, sf, "Painted_surface_field_3", Kind::nan, "a NaN painted value", invalid_argument({"Painted_surface_field_3", "not finite"}),
      [](const Expect& x) {
        Mesh m = sphere(1);
        auto paint = m.add_property_map<vertex_descriptor, double>("v:paint", 0.0).first;
        paint[*m.vertices().begin()] = nan_value;
        call(x, [&] { DS::Painted_surface_field_3<Mesh, decltype(paint)>(m, paint); });
      });
  add(t, sf, "Painted_surface_field_3", Kind::negative_size, "transition_width -1",
      invalid_argument({"Painted_surface_field_3", "transition_width"}), [](const Expect& x) {
        Mesh m = sphere(1);
        auto paint = m.add_property_map<vertex_descriptor, double>("v:paint", 1.0).first;
        call(x, [&] { DS::Painted_surface_field_3<Mesh, decltype(paint)>(m, paint, DSP::transition_width(-1.0)); });
      });
  add(t, sf, "make_scalar_field_speed", Kind::negative_size, "curvature weight -0.1", invalid_argument({"curvature_weight"}),
      [bump](const Expect& x) { call(x, [&] { DS::make_scalar_field_speed(bump(), 1.0, -0.1); }); });
  add(t, sf, "make_scalar_field_speed", Kind::infinite, "an infinite scale", invalid_argument({"scale"}),
      [bump](const Expect& x) { call(x, [&] { DS::make_scalar_field_speed(bump(), inf_value); }); });
  add(t, sf, "Shape_design_3", Kind::non_manifold, "an open mesh", invalid_argument({"Shape_design_3", "closed"}), [](const Expect& x) {
    Mesh m = sheet(4);
    mesh_call(x, m, [&] { DS::Shape_design_3<Mesh, CGAL::Sequential_tag> d(m); });
  });
  add(t, sf, "Shape_design_3", Kind::zero_iterations, "number_of_iterations 0", invalid_argument({"Shape_design_3", "number_of_iterations"}),
      [](const Expect& x) {
        Mesh m = sphere(2);
        mesh_call(x, m, [&] { DS::Shape_design_3<Mesh, CGAL::Sequential_tag> d(m, CGAL::parameters::number_of_iterations(0u)); });
      });
  add(t, sf, "Shape_design_3::apply", Kind::nonpositive_weight, "time 0", invalid_argument({"evolution_time"}), [bump](const Expect& x) {
    Mesh m = sphere(2);
    DS::Shape_design_3<Mesh, CGAL::Sequential_tag> d(m);
    mesh_call(x, m, [&] { d.apply(bump(), 0.0); });
    REQUIRE(d.history().empty());
  });
}

} // namespace ds_bad_input
