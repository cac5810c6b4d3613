// Copyright (c) 2026 DeformableSurface contributors.
// The bad-input table's cases of the operators and the mesh tools (see test_bad_input.h).

#include "test_bad_input.h"

namespace ds_bad_input {

void add_operator_cases(Table& t)
{
  // ---- differential_operators.h
  const std::string dop = "differential_operators.h";
  add(t, dop, "vertex_curvature", Kind::single, "an isolated vertex", valid(), [](const Expect& x) {
    Mesh m;
    const auto v = m.add_vertex(P3(1, 2, 3));
    call(x, [&] {
      const auto c = DS::vertex_curvature(v, m);
      REQUIRE(c.normal == CGAL::NULL_VECTOR);
      REQUIRE(c.area == 0);
      REQUIRE(c.mean_curvature == 0);
    });
  });
  add(t, dop, "vertex_curvature", Kind::nan, "a NaN neighbour", invalid_argument({"vertex_curvature", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(sphere(1), nan_value);
        const auto v = m.source(m.halfedge(*m.vertices().begin())); // a neighbour of the NaN vertex
        call(x, [&] { DS::vertex_curvature(v, m); });
      });
  add(t, dop, "vertex_curvature", Kind::infinite, "an infinite vertex", invalid_argument({"vertex_curvature", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(sphere(1), inf_value);
        call(x, [&] { DS::vertex_curvature(*m.vertices().begin(), m); });
      });
  for(const double s : {1e12, 1e-12})
    add(t, dop, "vertex_curvature", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12",
        valid(), [s](const Expect& x) {
          const Mesh unit = sphere(2), m = sphere(2, s);
          const auto v = *m.vertices().begin();
          call(x, [&] {
            const auto c = DS::vertex_curvature(v, m), c1 = DS::vertex_curvature(v, unit);
            REQUIRE(c.mean_curvature * s == Approx(c1.mean_curvature));
            REQUIRE(c.gaussian_curvature * s * s == Approx(c1.gaussian_curvature));
            REQUIRE(c.area / (s * s) == Approx(c1.area));
            REQUIRE(c.normal.x() == Approx(c1.normal.x()).margin(1e-9));
          });
        });
  add(t, dop, "vertex_curvature", Kind::degenerate_face, "a face of zero area", valid(), [](const Expect& x) {
    const Mesh m = with_degenerate_face(sphere(1));
    call(x, [&] { require_finite_curvatures(m); });
  });
  add(t, dop, "vertex_curvature", Kind::degenerate_face, "all faces of zero area", valid(), [](const Expect& x) {
    Mesh m;
    const auto a = m.add_vertex(P3(0, 0, 0)), b = m.add_vertex(P3(1, 0, 0)), c = m.add_vertex(P3(2, 0, 0));
    m.add_face(a, b, c);
    call(x, [&] {
      const auto k = DS::vertex_curvature(b, m);
      REQUIRE(k.normal == CGAL::NULL_VECTOR);
      REQUIRE(k.area == 0);
    });
  });
  add(t, dop, "vertex_curvature", Kind::non_triangle, "a vertex of a quad mesh",
      invalid_argument({"vertex_curvature", "not a triangle"}), [](const Expect& x) {
        const Mesh m = cube_of_quads();
        call(x, [&] { DS::vertex_curvature(*m.vertices().begin(), m); });
      });
  add(t, dop, "vertex_curvature", Kind::non_manifold, "the vertex of a bowtie", valid(), [](const Expect& x) {
    const Mesh m = bowtie();
    call(x, [&] {
      const auto c = DS::vertex_curvature(*m.vertices().begin(), m);
      REQUIRE(is_finite(c.normal));
      REQUIRE(c.mean_curvature == Approx(0).margin(1e-12)); // flat
    });
  });
  add(t, dop, "vertex_normal", Kind::single, "an isolated vertex", valid(), [](const Expect& x) {
    Mesh m;
    const auto v = m.add_vertex(P3(0, 0, 0));
    call(x, [&] { REQUIRE(DS::vertex_normal(v, m) == CGAL::NULL_VECTOR); });
  });
  add(t, dop, "mean_curvature_normal", Kind::nan, "a NaN vertex", invalid_argument({"vertex_curvature", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(tetrahedron(), nan_value);
        call(x, [&] { DS::mean_curvature_normal(*m.vertices().begin(), m); });
      });
  add(t, dop, "mean_curvature", Kind::disconnected, "a vertex of one of two spheres", valid(), [](const Expect& x) {
    const Mesh m = two_spheres();
    call(x, [&] { REQUIRE(DS::mean_curvature(*m.vertices().begin(), m) < 0); });
  });
  add(t, dop, "gaussian_curvature", Kind::non_triangle, "a vertex of a quad mesh",
      invalid_argument({"vertex_curvature", "not a triangle"}), [](const Expect& x) {
        const Mesh m = cube_of_quads();
        call(x, [&] { DS::gaussian_curvature(*m.vertices().begin(), m); });
      });
  add(t, dop, "mixed_voronoi_area", Kind::tiny, "a sheet of side 1e-12", valid(), [](const Expect& x) {
    const Mesh m = sheet(3, 1e-12);
    call(x, [&] {
      double area = 0;
      for(auto v : m.vertices())
        area += DS::mixed_voronoi_area(v, m);
      REQUIRE(area == Approx(1e-24));
    });
  });

  // ---- boundary_operators.h
  const std::string bop = "boundary_operators.h";
  add(t, bop, "boundary_vertex_frame", Kind::non_manifold, "an interior halfedge",
      invalid_argument({"boundary_vertex_frame", "not a border halfedge"}), [](const Expect& x) {
        const Mesh m = sheet(3);
        const auto h = m.opposite(first_border_halfedge(m));
        call(x, [&] { DS::boundary_vertex_frame(h, m); });
      });
  add(t, bop, "boundary_vertex_frame", Kind::empty, "the null halfedge", invalid_argument({"boundary_vertex_frame", "not a border halfedge"}),
      [](const Expect& x) {
        const Mesh m = sheet(3);
        call(x, [&] { DS::boundary_vertex_frame(Mesh::null_halfedge(), m); });
      });
  add(t, bop, "boundary_vertex_frame", Kind::collinear, "a straight border", valid(), [](const Expect& x) {
    const Mesh m = sheet(3);
    call(x, [&] {
      for(auto h : m.halfedges())
        if(m.is_border(h)) {
          const auto f = DS::boundary_vertex_frame(h, m);
          REQUIRE(is_finite(f.tangential_normal));
          REQUIRE(std::isfinite(f.tangential_curvature));
        }
    });
  });
  add(t, bop, "boundary_vertex_frame", Kind::single, "a single triangle", valid(), [](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 0, 0)), m.add_vertex(P3(0, 1, 0)));
    call(x, [&] {
      const auto f = DS::boundary_vertex_frame(first_border_halfedge(m), m);
      REQUIRE(f.tangential_normal.squared_length() == Approx(1));
      REQUIRE(f.tangential_curvature < 0); // convex
    });
  });
  add(t, bop, "boundary_vertex_frame", Kind::nan, "a NaN border vertex", invalid_argument({"boundary_vertex_frame", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(sheet(3), nan_value);
        const auto h = m.halfedge(*m.vertices().begin()); // vertex 0 is a corner: its halfedge is a border one
        REQUIRE(m.is_border(h));
        call(x, [&] { DS::boundary_vertex_frame(h, m); });
      });
  add(t, bop, "boundary_vertex_frame", Kind::degenerate_face, "a zero-length border edge", valid(), [](const Expect& x) {
    Mesh m = sheet(3);
    const auto h = first_border_halfedge(m);
    m.point(m.target(h)) = m.point(m.source(h));
    call(x, [&] {
      const auto f = DS::boundary_vertex_frame(h, m);
      REQUIRE(is_finite(f.tangential_normal));
      REQUIRE(f.tangential_curvature == 0);
    });
  });
  add(t, bop, "tangential_normal", Kind::huge, "a border at 1e12", valid(), [](const Expect& x) {
    const Mesh m = sheet(3, 1e12), unit = sheet(3);
    call(x, [&] {
      const auto h = first_border_halfedge(m);
      REQUIRE(DS::tangential_normal(h, m).x() == Approx(DS::tangential_normal(first_border_halfedge(unit), unit).x()));
    });
  });
  add(t, bop, "tangential_curvature", Kind::tiny, "a triangle of side 1e-12", valid(), [](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1e-12, 0, 0)), m.add_vertex(P3(0, 1e-12, 0)));
    call(x, [&] {
      const double k = DS::tangential_curvature(first_border_halfedge(m), m);
      REQUIRE(std::isfinite(k));
      REQUIRE(std::abs(k) > 1e11);
    });
  });

  // ---- mesh_topology.h
  const std::string mt = "mesh_topology.h";
  add(t, mt, "mesh_topology", Kind::empty, "an empty mesh", valid(), [](const Expect& x) {
    const Mesh m;
    call(x, [&] {
      const auto topo = DS::mesh_topology(m);
      REQUIRE(topo.vertices == 0);
      REQUIRE(topo.components == 0);
      REQUIRE(topo.genus == 0);
    });
  });
  add(t, mt, "mesh_topology", Kind::single, "isolated vertices only", valid(), [](const Expect& x) {
    Mesh m;
    m.add_vertex(P3(0, 0, 0));
    m.add_vertex(P3(1, 0, 0));
    call(x, [&] {
      const auto topo = DS::mesh_topology(m);
      REQUIRE(topo.vertices == 0);
      REQUIRE(topo.components == 0);
    });
  });
  add(t, mt, "mesh_topology", Kind::disconnected, "two spheres", valid(), [](const Expect& x) {
    const Mesh m = two_spheres();
    call(x, [&] {
      const auto topo = DS::mesh_topology(m);
      REQUIRE(topo.components == 2);
      REQUIRE(topo.euler_characteristic == 4);
      REQUIRE(topo.genus == 0);
      REQUIRE(topo.is_closed());
    });
  });
  add(t, mt, "mesh_topology", Kind::non_manifold, "a bowtie", valid(), [](const Expect& x) {
    const Mesh m = bowtie();
    call(x, [&] {
      const auto topo = DS::mesh_topology(m);
      REQUIRE(topo.vertices == 5);
      REQUIRE(topo.faces == 2);
      REQUIRE(topo.components == 1);
      REQUIRE(!topo.is_closed());
    });
  });
  add(t, mt, "mesh_topology", Kind::non_triangle, "a cube of quads", valid(), [](const Expect& x) {
    const Mesh m = cube_of_quads();
    call(x, [&] {
      const auto topo = DS::mesh_topology(m);
      REQUIRE(topo.euler_characteristic == 2);
      REQUIRE(topo.genus == 0);
    });
  });

  // ---- topological_distance.h
  const std::string td = "topological_distance.h";
  add(t, td, "topological_distances", Kind::empty, "no source", valid(), [](const Expect& x) {
    const Mesh m = sheet(3);
    std::vector<double> d(m.number_of_vertices(), -1);
    call(x, [&] {
      REQUIRE(DS::topological_distances(m, std::vector<vertex_descriptor>{}, boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m))) == 0);
    });
    for(double v : d)
      REQUIRE(std::isinf(v));
  });
  add(t, td, "topological_distances", Kind::disconnected, "a source on one of two spheres", valid(), [](const Expect& x) {
    const Mesh m = two_spheres();
    std::vector<double> d(m.number_of_vertices(), -1);
    call(x, [&] {
      DS::topological_distances(m, std::vector<vertex_descriptor>{*m.vertices().begin()},
                                boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
    });
    std::size_t unreached = 0;
    for(double v : d)
      unreached += std::isinf(v) ? 1 : 0;
    REQUIRE(unreached == m.number_of_vertices() / 2);
  });
  add(t, td, "topological_distances", Kind::out_of_range, "a source that is not a vertex",
      invalid_argument({"topological_distances", "not a vertex"}), [](const Expect& x) {
        const Mesh m = sheet(3);
        std::vector<double> d(m.number_of_vertices(), -1);
        call(x, [&] {
          DS::topological_distances(m, std::vector<vertex_descriptor>{vertex_descriptor(1000)},
                                    boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
        });
      });
  add(t, td, "topological_distances", Kind::nan, "a NaN vertex", invalid_argument({"topological_distances", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(sheet(3), nan_value);
        std::vector<double> d(m.number_of_vertices(), -1);
        call(x, [&] {
          DS::topological_distances(m, std::vector<vertex_descriptor>{vertex_descriptor(8)},
                                    boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
        });
      });
  add(t, td, "topological_distances", Kind::huge, "a sheet of side 1e12", valid(), [](const Expect& x) {
    const Mesh m = sheet(3, 1e12);
    std::vector<double> d(m.number_of_vertices(), -1);
    call(x, [&] {
      const double largest = DS::topological_distances(m, std::vector<vertex_descriptor>{vertex_descriptor(0)},
                                                       boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
      REQUIRE(largest == Approx(std::sqrt(2.0) * 1e12));
    });
  });
  add(t, td, "topological_distances", Kind::duplicate, "the same source twice", valid(), [](const Expect& x) {
    const Mesh m = sheet(3);
    std::vector<double> d(m.number_of_vertices(), -1);
    call(x, [&] {
      const double largest = DS::topological_distances(m, std::vector<vertex_descriptor>{vertex_descriptor(0), vertex_descriptor(0)},
                                                       boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
      REQUIRE(largest == Approx(std::sqrt(2.0)));
    });
  });

  // ---- mesh_segmentation.h
  const std::string ms = "mesh_segmentation.h";
  using Patch_map = Mesh::Property_map<face_descriptor, std::size_t>;
  add(t, ms, "marker_controlled_segmentation", Kind::empty, "no marker", invalid_argument({"marker_controlled_segmentation", "no marker"}),
      [](const Expect& x) {
        Mesh m = sphere(1);
        Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
        call(x, [&] { DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{}, patch); });
        for(auto f : m.faces())
          REQUIRE(patch[f] == 7);
      });
  add(t, ms, "marker_controlled_segmentation", Kind::duplicate, "a marker twice", invalid_argument({"marker_controlled_segmentation", "repeats"}),
      [](const Expect& x) {
        Mesh m = sphere(1);
        Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
        call(x, [&] { DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{vertex_descriptor(0), vertex_descriptor(0)}, patch); });
      });
  add(t, ms, "marker_controlled_segmentation", Kind::single, "an isolated marker vertex",
      invalid_argument({"marker_controlled_segmentation", "isolated"}), [](const Expect& x) {
        Mesh m = sphere(1);
        const auto lone = m.add_vertex(P3(5, 5, 5));
        Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
        call(x, [&] { DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{lone}, patch); });
      });
  add(t, ms, "marker_controlled_segmentation", Kind::out_of_range, "a marker that is not a vertex",
      invalid_argument({"marker_controlled_segmentation", "not a vertex"}), [](const Expect& x) {
        Mesh m = sphere(1);
        Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
        call(x, [&] { DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{vertex_descriptor(100000)}, patch); });
      });
  add(t, ms, "marker_controlled_segmentation", Kind::disconnected, "one marker on two spheres", valid(), [](const Expect& x) {
    Mesh m = two_spheres();
    Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
    DS::Segmentation_report r;
    call(x, [&] { r = DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{vertex_descriptor(0)}, patch); });
    REQUIRE(r.faces_per_region.size() == 1);
    REQUIRE(r.faces_per_region[0] == m.number_of_faces() / 2);
    REQUIRE(r.unreached_faces == m.number_of_faces() / 2);
  });
  add(t, ms, "marker_controlled_segmentation", Kind::nan, "a NaN vertex", invalid_argument({"marker_controlled_segmentation", "not finite"}),
      [](const Expect& x) {
        Mesh m = with_first_x(sphere(1), nan_value);
        Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
        call(x, [&] { DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{vertex_descriptor(3)}, patch); });
      });
  add(t, ms, "marker_controlled_segmentation", Kind::non_triangle, "a cube of quads", valid(), [](const Expect& x) {
    Mesh m = cube_of_quads();
    Patch_map patch = m.add_property_map<face_descriptor, std::size_t>("f:patch", 7).first;
    DS::Segmentation_report r;
    call(x, [&] { r = DS::marker_controlled_segmentation(m, std::vector<vertex_descriptor>{vertex_descriptor(0), vertex_descriptor(7)}, patch); });
    REQUIRE(r.faces_per_region[0] + r.faces_per_region[1] == 6);
  });
}

void add_mesh_tool_cases(Table& t)
{
  // ---- subdivision.h
  const std::string sd = "subdivision.h";
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::empty, "an empty mesh", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
    REQUIRE(m.is_empty());
  });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::non_triangle, "a cube of quads",
      invalid_argument({"piecewise_smooth_loop_subdivision", "not a triangle mesh"}), [](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
      });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::nan, "a NaN vertex",
      invalid_argument({"piecewise_smooth_loop_subdivision", "not finite"}), [](const Expect& x) {
        Mesh m = with_first_x(sphere(0), nan_value);
        mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
      });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::zero_iterations, "number_of_iterations 0", valid(), [](const Expect& x) {
    Mesh m = sphere(0);
    const Mesh_snapshot before(m);
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(0)); });
    REQUIRE(before.same_as(m));
  });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::degenerate_face, "a face of zero area", valid(), [](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(0));
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
    REQUIRE(m.number_of_faces() == 80);
  });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::non_manifold, "a bowtie", valid(), [](const Expect& x) {
    Mesh m = bowtie();
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
    REQUIRE(m.number_of_faces() == 8);
  });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::huge, "an icosahedron of radius 1e12", valid(), [](const Expect& x) {
    Mesh m = sphere(0, 1e12), unit = sphere(0);
    DS::piecewise_smooth_loop_subdivision(unit);
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
    REQUIRE(m.point(vertex_descriptor(20)).x() == Approx(1e12 * unit.point(vertex_descriptor(20)).x()));
  });
  add(t, sd, "piecewise_smooth_loop_subdivision", Kind::disconnected, "two spheres", valid(), [](const Expect& x) {
    Mesh m = two_spheres();
    mesh_call(x, m, [&] { DS::piecewise_smooth_loop_subdivision(m); });
    REQUIRE(DS::mesh_topology(m).components == 2);
  });
  add(t, sd, "modified_butterfly_subdivision", Kind::non_triangle, "a cube of quads",
      invalid_argument({"modified_butterfly_subdivision", "not a triangle mesh"}), [](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::modified_butterfly_subdivision(m); });
      });
  add(t, sd, "modified_butterfly_subdivision", Kind::infinite, "an infinite vertex",
      invalid_argument({"modified_butterfly_subdivision", "not finite"}), [](const Expect& x) {
        Mesh m = with_first_x(sphere(0), inf_value);
        mesh_call(x, m, [&] { DS::modified_butterfly_subdivision(m); });
      });
  add(t, sd, "modified_butterfly_subdivision", Kind::single, "a single triangle", valid(), [](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 0, 0)), m.add_vertex(P3(0, 1, 0)));
    mesh_call(x, m, [&] { DS::modified_butterfly_subdivision(m); });
    REQUIRE(m.number_of_faces() == 4);
    for(auto v : m.vertices())
      REQUIRE(m.point(v).z() == 0); // planes are reproduced
  });
  add(t, sd, "modified_butterfly_subdivision", Kind::tiny, "a sheet of side 1e-12", valid(), [](const Expect& x) {
    Mesh m = sheet(3, 1e-12);
    mesh_call(x, m, [&] { DS::modified_butterfly_subdivision(m); });
    for(auto v : m.vertices())
      REQUIRE(m.point(v).z() == 0);
  });
  add(t, sd, "crease_catmull_clark_subdivision", Kind::empty, "an empty mesh", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::crease_catmull_clark_subdivision(m); });
  });
  add(t, sd, "crease_catmull_clark_subdivision", Kind::nan, "a NaN vertex",
      invalid_argument({"crease_catmull_clark_subdivision", "not finite"}), [](const Expect& x) {
        Mesh m = with_first_x(cube_of_quads(), nan_value);
        mesh_call(x, m, [&] { DS::crease_catmull_clark_subdivision(m); });
      });
  add(t, sd, "crease_catmull_clark_subdivision", Kind::non_triangle, "a cube of quads (its input)", valid(), [](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { DS::crease_catmull_clark_subdivision(m); });
    REQUIRE(m.number_of_faces() == 24);
  });
  add(t, sd, "crease_catmull_clark_subdivision", Kind::zero_iterations, "number_of_iterations 0", valid(), [](const Expect& x) {
    Mesh m = cube_of_quads();
    mesh_call(x, m, [&] { DS::crease_catmull_clark_subdivision(m, CGAL::parameters::number_of_iterations(0)); });
    REQUIRE(m.number_of_faces() == 6);
  });
  add(t, sd, "sharp_edges_by_dihedral_angle", Kind::out_of_range, "angle 200",
      invalid_argument({"sharp_edges_by_dihedral_angle", "angle_degrees"}), [](const Expect& x) {
        Mesh m = sphere(0);
        auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
        call(x, [&] { DS::sharp_edges_by_dihedral_angle(m, 200, sharp); });
      });
  add(t, sd, "sharp_edges_by_dihedral_angle", Kind::nan_parameter, "angle NaN",
      invalid_argument({"sharp_edges_by_dihedral_angle", "angle_degrees"}), [](const Expect& x) {
        Mesh m = sphere(0);
        auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
        call(x, [&] { DS::sharp_edges_by_dihedral_angle(m, nan_value, sharp); });
      });
  add(t, sd, "sharp_edges_by_dihedral_angle", Kind::degenerate_face, "a face of zero area", valid(), [](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(0));
    auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    call(x, [&] { REQUIRE(DS::sharp_edges_by_dihedral_angle(m, 30, sharp) <= m.number_of_edges()); });
  });
  add(t, sd, "sharp_edges_by_dihedral_angle", Kind::nan, "a NaN vertex", invalid_argument({"sharp_edges_by_dihedral_angle", "not finite"}),
      [](const Expect& x) {
        Mesh m = with_first_x(sphere(0), nan_value);
        auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
        call(x, [&] { DS::sharp_edges_by_dihedral_angle(m, 30, sharp); });
      });

  // ---- adaptive_refinement.h
  const std::string ar = "adaptive_refinement.h";
  auto zero = [](const P3&) { return 0.0; };
  add(t, ar, "refine_faces", Kind::empty, "no face", valid(), [](const Expect& x) {
    Mesh m = sheet(3);
    const Mesh_snapshot before(m);
    mesh_call(x, m, [&] { DS::refine_faces(m, std::vector<face_descriptor>{}); });
    REQUIRE(before.same_as(m));
  });
  add(t, ar, "refine_faces", Kind::non_triangle, "a cube of quads", invalid_argument({"refine_faces", "not a triangle mesh"}),
      [](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::refine_faces(m, all_faces(m)); });
      });
  add(t, ar, "refine_faces", Kind::nan, "a NaN vertex", invalid_argument({"refine_faces", "not finite"}), [](const Expect& x) {
    Mesh m = with_first_x(sheet(3), nan_value);
    mesh_call(x, m, [&] { DS::refine_faces(m, all_faces(m)); });
  });
  add(t, ar, "refine_faces", Kind::duplicate, "a face twice", valid(), [](const Expect& x) {
    Mesh m = sheet(3);
    const auto f = *m.faces().begin();
    mesh_call(x, m, [&] { DS::refine_faces(m, std::vector<face_descriptor>{f, f}); });
    REQUIRE(m.number_of_faces() > 8);
  });
  add(t, ar, "refine_faces", Kind::degenerate_face, "a face of zero area", valid(), [](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 0, 0)), m.add_vertex(P3(2, 0, 0)));
    mesh_call(x, m, [&] { DS::refine_faces(m, all_faces(m)); });
  });
  add(t, ar, "fitting_error", Kind::nan, "a distance that is NaN", valid(), [](const Expect& x) {
    const Mesh m = sheet(3);
    call(x, [&] {
      const auto e = DS::fitting_error(*m.faces().begin(), m, [](const P3&) { return nan_value; });
      REQUIRE(std::isnan(e.mean)); // documented: the mean and variance of the distances
    });
  });
  add(t, ar, "fitting_error", Kind::degenerate_face, "a face of zero area", valid(), [zero](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 0, 0)), m.add_vertex(P3(2, 0, 0)));
    call(x, [&] {
      const auto e = DS::fitting_error(*m.faces().begin(), m, zero);
      REQUIRE(e.mean == 0);
      REQUIRE(e.variance == 0);
    });
  });
  add(t, ar, "refine_by_fitting_error", Kind::negative_size, "variance_threshold -1",
      invalid_argument({"refine_by_fitting_error", "variance_threshold"}), [zero](const Expect& x) {
        Mesh m = sheet(3);
        mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, zero, DSP::variance_threshold(-1.0)); });
      });
  add(t, ar, "refine_by_fitting_error", Kind::nan_parameter, "variance_threshold NaN",
      invalid_argument({"refine_by_fitting_error", "variance_threshold"}), [zero](const Expect& x) {
        Mesh m = sheet(3);
        mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, zero, DSP::variance_threshold(nan_value)); });
      });
  add(t, ar, "refine_by_fitting_error", Kind::out_of_range, "global_fraction 2",
      invalid_argument({"refine_by_fitting_error", "global_fraction"}), [zero](const Expect& x) {
        Mesh m = sheet(3);
        mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, zero, DSP::global_fraction(2.0)); });
      });
  add(t, ar, "refine_by_fitting_error", Kind::zero_iterations, "number_of_iterations 0", valid(), [](const Expect& x) {
    Mesh m = sheet(3);
    const Mesh_snapshot before(m);
    auto far = [](const P3&) { return 1.0; };
    mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, far, CGAL::parameters::number_of_iterations(0)); });
    REQUIRE(before.same_as(m));
  });
  add(t, ar, "refine_by_fitting_error", Kind::nan, "a distance that is NaN everywhere", valid(), [](const Expect& x) {
    // a face whose error is not finite is not above the threshold: nothing is refined
    Mesh m = sheet(3);
    const Mesh_snapshot before(m);
    auto nan_distance = [](const P3&) { return nan_value; };
    mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, nan_distance, CGAL::parameters::number_of_iterations(2)); });
    REQUIRE(before.same_as(m));
  });
  add(t, ar, "refine_by_fitting_error", Kind::non_triangle, "a cube of quads",
      invalid_argument({"refine_by_fitting_error", "not a triangle mesh"}), [zero](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::refine_by_fitting_error(m, zero); });
      });

  // ---- mesh_relaxation.h
  const std::string mr = "mesh_relaxation.h";
  add(t, mr, "relax_mesh_region", Kind::negative_size, "maximum_edge_length -1",
      invalid_argument({"relax_mesh_region", "maximum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(4);
        mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m), DSP::maximum_edge_length(-1.0)); });
      });
  add(t, mr, "relax_mesh_region", Kind::nan_parameter, "maximum_edge_length NaN",
      invalid_argument({"relax_mesh_region", "maximum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(4);
        mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m), DSP::maximum_edge_length(nan_value)); });
      });
  add(t, mr, "relax_mesh_region", Kind::nan_parameter, "minimum_edge_length NaN",
      invalid_argument({"relax_mesh_region", "minimum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(4);
        mesh_call(x, m, [&] {
          DS::relax_mesh_region(m, all_faces(m), DSP::minimum_edge_length(nan_value, DSP::maximum_edge_length(1.0)));
        });
      });
  add(t, mr, "relax_mesh_region", Kind::out_of_range, "minimum above half the maximum",
      invalid_argument({"relax_mesh_region", "minimum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(4);
        mesh_call(x, m, [&] {
          DS::relax_mesh_region(m, all_faces(m), DSP::minimum_edge_length(0.6, DSP::maximum_edge_length(1.0)));
        });
      });
  add(t, mr, "relax_mesh_region", Kind::non_triangle, "a cube of quads", invalid_argument({"relax_mesh_region", "not a triangle mesh"}),
      [](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m)); });
      });
  add(t, mr, "relax_mesh_region", Kind::empty, "no face", valid(), [](const Expect& x) {
    Mesh m = sheet(4);
    const Mesh_snapshot before(m);
    mesh_call(x, m, [&] { DS::relax_mesh_region(m, std::vector<face_descriptor>{}); });
    REQUIRE(before.same_as(m));
  });
  add(t, mr, "relax_mesh_region", Kind::nan, "a NaN vertex", invalid_argument({"relax_mesh_region", "not finite"}), [](const Expect& x) {
    Mesh m = with_first_x(sheet(4), nan_value);
    mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m), DSP::maximum_edge_length(0.2)); });
  });
  add(t, mr, "relax_mesh_region", Kind::degenerate_face, "faces of zero area", valid(), [](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(2));
    mesh_call(x, m, [&] {
      DS::relax_mesh_region(m, all_faces(m), DSP::maximum_edge_length(0.5, DSP::minimum_edge_length(0.1)));
    });
  });
  for(const double s : {1e12, 1e-12})
    add(t, mr, "relax_mesh_region", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a sphere of radius 1e12" : "a sphere of radius 1e-12",
        valid(), [s](const Expect& x) {
          Mesh unit = sphere(1), m = sphere(1, s);
          auto np = DSP::maximum_edge_length(0.3 * s, DSP::minimum_edge_length(0.1 * s));
          DS::relax_mesh_region(unit, all_faces(unit), DSP::maximum_edge_length(0.3, DSP::minimum_edge_length(0.1)));
          mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m), np); });
          REQUIRE(m.number_of_faces() == unit.number_of_faces());
        });

  // ---- nonmanifold_junctions.h
  const std::string nm = "nonmanifold_junctions.h";
  using Polygons = std::vector<std::vector<std::size_t> >;
  using Junction = DS::Junction_curve<vertex_descriptor>;
  add(t, nm, "polygon_soup_topology", Kind::empty, "no polygon", valid(), [](const Expect& x) {
    call(x, [] {
      const auto topo = DS::polygon_soup_topology(Polygons{});
      REQUIRE(topo.faces == 0);
      REQUIRE(topo.components == 0);
    });
  });
  add(t, nm, "polygon_soup_topology", Kind::degenerate_face, "a polygon with a repeated index",
      invalid_argument({"polygon_soup_topology", "polygon 0", "fewer than 3 distinct"}),
      [](const Expect& x) { call(x, [] { DS::polygon_soup_topology(Polygons{{0, 1, 1}}); }); });
  add(t, nm, "polygon_soup_topology", Kind::single, "a polygon of two indices", invalid_argument({"polygon_soup_topology", "fewer than 3"}),
      [](const Expect& x) { call(x, [] { DS::polygon_soup_topology(Polygons{{0, 1}}); }); });
  add(t, nm, "polygon_soup_topology", Kind::non_manifold, "three triangles on an edge", valid(), [](const Expect& x) {
    call(x, [] {
      const auto topo = DS::polygon_soup_topology(three_triangles_on_an_edge());
      REQUIRE(topo.nonmanifold_edges == 1);
      REQUIRE(topo.components == 1);
    });
  });
  add(t, nm, "polygon_soup_topology", Kind::duplicate, "the same triangle twice", valid(), [](const Expect& x) {
    call(x, [] {
      const auto topo = DS::polygon_soup_topology(Polygons{{0, 1, 2}, {0, 1, 2}});
      REQUIRE(topo.edges == 3);
      REQUIRE(topo.boundary_edges == 0);
    });
  });
  add(t, nm, "weld_junctions", Kind::out_of_range, "chains of different lengths",
      invalid_argument({"weld_junctions", "3 sheet vertices and 2 model vertices"}), [](const Expect& x) {
        const Mesh m = sheet(3);
        std::vector<Junction> j(1);
        j[0].sheet = {vertex_descriptor(0), vertex_descriptor(1), vertex_descriptor(2)};
        j[0].model = {vertex_descriptor(6), vertex_descriptor(7)};
        std::vector<P3> pts{P3(0, 0, 0)};
        Polygons polys{{0, 0, 0}};
        call(x, [&] { DS::weld_junctions(m, j, pts, polys); });
        REQUIRE(pts.size() == 1);
        REQUIRE(polys.size() == 1);
      });
  add(t, nm, "weld_junctions", Kind::out_of_range, "a junction vertex that is not in the mesh", valid(), [](const Expect& x) {
    // documented: junction pairs with a vertex that is no longer in the mesh are left out
    const Mesh m = sheet(3);
    std::vector<Junction> j(1);
    j[0].sheet = {vertex_descriptor(0)};
    j[0].model = {vertex_descriptor(500)};
    std::vector<P3> pts;
    Polygons polys;
    call(x, [&] { DS::weld_junctions(m, j, pts, polys); });
    REQUIRE(pts.size() == 9);
    REQUIRE(polys.size() == 8);
  });
  add(t, nm, "weld_junctions", Kind::empty, "an empty mesh", valid(), [](const Expect& x) {
    const Mesh m;
    std::vector<P3> pts{P3(1, 1, 1)};
    Polygons polys{{0, 1, 2}};
    call(x, [&] { DS::weld_junctions(m, std::vector<Junction>{}, pts, polys); });
    REQUIRE(pts.empty());
    REQUIRE(polys.empty());
  });
  add(t, nm, "welded_topology", Kind::disconnected, "two sheets welded along an edge", valid(), [](const Expect& x) {
    Mesh m = sheet(2);
    const Mesh other = sheet(2);
    CGAL::copy_face_graph(other, m);
    std::vector<Junction> j(1);
    j[0].sheet = {vertex_descriptor(4), vertex_descriptor(5)};
    j[0].model = {vertex_descriptor(0), vertex_descriptor(1)};
    call(x, [&] {
      const auto topo = DS::welded_topology(m, j);
      REQUIRE(topo.components == 1);
      REQUIRE(topo.vertices == 6);
    });
  });
  add(t, nm, "write_nonmanifold_soup", Kind::bad_file, "an unwritable path", valid(), [](const Expect& x) {
    const Mesh m = sheet(2);
    call(x, [&] { REQUIRE(!DS::write_nonmanifold_soup("/nonexistent/dir/out.off", m, std::vector<Junction>{})); });
  });
  add(t, nm, "write_nonmanifold_soup", Kind::nan, "a NaN vertex", invalid_argument({"write_nonmanifold_soup()", "not finite"}),
      [](const Expect& x) {
        const Mesh m = with_first_x(sheet(2), nan_value);
        const std::string path = temporary_file("nan_soup.off", "");
        call(x, [&] { DS::write_nonmanifold_soup(path, m, std::vector<Junction>{}); });
      });

  // ---- feature_recovery.h
  const std::string fr = "feature_recovery.h";
  add(t, fr, "recover_sharp_features", Kind::non_triangle, "a cube of quads",
      invalid_argument({"recover_sharp_features", "not a triangle mesh"}), [](const Expect& x) {
        Mesh m = cube_of_quads();
        mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
      });
  add(t, fr, "recover_sharp_features", Kind::out_of_range, "sharpness_angle 5",
      invalid_argument({"recover_sharp_features", "sharpness_angle"}), [](const Expect& x) {
        Mesh m = sphere(1);
        mesh_call(x, m, [&] { DS::recover_sharp_features(m, CGAL::parameters::sharpness_angle(5)); });
      });
  add(t, fr, "recover_sharp_features", Kind::nan_parameter, "sharpness_angle NaN",
      invalid_argument({"recover_sharp_features", "sharpness_angle"}), [](const Expect& x) {
        Mesh m = sphere(1);
        mesh_call(x, m, [&] { DS::recover_sharp_features(m, CGAL::parameters::sharpness_angle(nan_value)); });
      });
  add(t, fr, "recover_sharp_features", Kind::negative_size, "neighbor_radius -1",
      invalid_argument({"recover_sharp_features", "neighbor_radius"}), [](const Expect& x) {
        Mesh m = sphere(1);
        mesh_call(x, m, [&] { DS::recover_sharp_features(m, CGAL::parameters::neighbor_radius(-1)); });
      });
  add(t, fr, "recover_sharp_features", Kind::empty, "an empty mesh", valid(), [](const Expect& x) {
    Mesh m;
    mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
  });
  add(t, fr, "recover_sharp_features", Kind::nan, "a NaN vertex", invalid_argument({"recover_sharp_features", "not finite"}),
      [](const Expect& x) {
        Mesh m = with_first_x(sphere(1), nan_value);
        mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
      });
  add(t, fr, "recover_sharp_features", Kind::degenerate_face, "a face of zero area", valid(), [](const Expect& x) {
    Mesh m = with_degenerate_face(sphere(2));
    mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
  });
  add(t, fr, "recover_sharp_features", Kind::single, "a single triangle", valid(), [](const Expect& x) {
    Mesh m;
    m.add_face(m.add_vertex(P3(0, 0, 0)), m.add_vertex(P3(1, 0, 0)), m.add_vertex(P3(0, 1, 0)));
    const Mesh_snapshot before(m);
    mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
    REQUIRE(before.same_as(m));
  });
  for(const double s : {1e12, 1e-12})
    add(t, fr, "recover_sharp_features", s > 1 ? Kind::huge : Kind::tiny, s > 1 ? "a cube of side 1e12" : "a cube of side 1e-12",
        valid(), [s](const Expect& x) {
          Mesh m;
          CGAL::make_hexahedron(P3(0, 0, 0), P3(s, 0, 0), P3(s, s, 0), P3(0, s, 0), P3(0, s, s), P3(0, 0, s), P3(s, 0, s), P3(s, s, s), m);
          CGAL::Polygon_mesh_processing::triangulate_faces(m);
          DS::piecewise_smooth_loop_subdivision(m, CGAL::parameters::number_of_iterations(2));
          mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
        });
  add(t, fr, "recover_sharp_features", Kind::disconnected, "two spheres", valid(), [](const Expect& x) {
    Mesh m = two_spheres();
    mesh_call(x, m, [&] { DS::recover_sharp_features(m); });
    REQUIRE(DS::mesh_topology(m).components == 2);
  });

  // ---- visitor.h
  const std::string vi = "visitor.h";
  add(t, vi, "Progress_bar_visitor", Kind::negative_size, "a negative interval", valid(), [](const Expect& x) {
    std::ostringstream os;
    call(x, [&] {
      DS::Progress_bar_visitor bar(os, "run", -1);
      DS::Step_report r;
      r.iteration = 1;
      r.maximum_iterations = 2;
      REQUIRE(bar(r));
      REQUIRE(bar.number_of_prints() == 1);
    });
  });
  add(t, vi, "Progress_bar_visitor", Kind::nan_parameter, "a NaN interval and a NaN energy", valid(), [](const Expect& x) {
    std::ostringstream os;
    call(x, [&] {
      DS::Progress_bar_visitor bar(os, "run", nan_value);
      DS::Step_report r;
      r.iteration = 5;
      r.maximum_iterations = 2; // past the end
      REQUIRE(bar(r));
      bar.on_finish(r);
      REQUIRE(os.str().find("100%") != std::string::npos);
    });
  });
  add(t, vi, "Progress_bar_visitor", Kind::zero_iterations, "a run without maximum", valid(), [](const Expect& x) {
    std::ostringstream os;
    call(x, [&] {
      DS::Progress_bar_visitor bar(os);
      DS::Step_report r;
      r.iteration = 3;
      bar.on_finish(r);
      REQUIRE(os.str().find("step 3") != std::string::npos);
    });
  });

  // ---- named_parameters.h: a bad value is rejected by the function that reads it
  add(t, "named_parameters.h", "parameters::target_edge_length", Kind::nan_parameter, "NaN read by relax_mesh_region",
      invalid_argument({"relax_mesh_region", "maximum_edge_length"}), [](const Expect& x) {
        Mesh m = sheet(3);
        const auto np = DSP::maximum_edge_length(nan_value, DSP::target_edge_length(nan_value));
        mesh_call(x, m, [&] { DS::relax_mesh_region(m, all_faces(m), np); });
      });
}

} // namespace ds_bad_input
