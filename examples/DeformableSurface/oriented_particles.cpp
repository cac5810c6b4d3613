// Oriented particles (Szeliski, Tonnesen): particles with a position and a normal, held together
// by a Lennard-Jones potential and by the co-planarity and co-circularity potentials, spread over
// a point set, grow into its uncovered parts, and are triangulated from their tangent-plane
// neighbourhoods.
//
//   oriented_particles [in.xyz|.ply|.off] [out.off] [--particles N] [--iterations N] [--fold]
//                      [--particle-file FILE.ply] [--picture FILE] [--threads N]
//
// Default: CGAL's kitten.xyz; the particles fit the points (their normals, when the file has
// them, give the start orientations) and the triangulated particle surface is written (for a
// closed object such as the kitten, one closed mesh). --fold shows a flat sheet of particles
// folded in two instead: its left end held by springs, its right half pulled by springs along a
// half turn around a rod-shaped tool (3000 steps unless --iterations says otherwise).
// --particle-file writes the particles with their normals (PLY), which scripts/render.py draws
// as axes or discs (--particles axes|discs).
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/oriented_particles.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Point_with_normal = std::pair<Point, Vector>;
using System = DS::Oriented_particle_system_3<K>;

namespace {

// the points of `input`, with their normals when the file has them (all null otherwise)
std::vector<Point_with_normal> read_points_with_normals(const std::string& input)
{
  std::vector<Point_with_normal> out;
  if(ds_example::extension(input) == "off") {
    for(const Point& p : ds_example::read_point_cloud<Point>(input))
      out.emplace_back(p, CGAL::NULL_VECTOR);
    return out;
  }
  if(!std::ifstream(input))
    throw std::runtime_error("cannot open '" + input + "'");
  CGAL::IO::read_points(input, std::back_inserter(out),
                        CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                          .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  if(out.empty())
    throw std::runtime_error("cannot read points from '" + input + "'");
  return out;
}

// a sheet of particles on a hexagonal lattice over [0, 1] x [0, 0.6], folded in two over a
// rod-shaped tool under the line x = 0.5: springs hold its left end and pull every particle of its
// right half along a half turn about the rod, so the sheet wraps around the tool; then triangulated
std::vector<Point_with_normal> fold_sheet(std::size_t iterations, std::size_t& steps, Mesh& mesh,
                                          DS::Particle_triangulation& triangulation)
{
  const double h = 1.0 / 30;
  DS::Oriented_particle_parameters prm;
  prm.potential = DS::Lennard_jones_potential::from_minimum(h, 1);
  // light damping: the fold is a slow, soft mode next to the stiff pair bonds, and the default
  // damping (set from the stiffest mode) would make it crawl
  prm.damping = 0.02;
  System sheet(prm);
  for(int j = 0; std::sqrt(3.0) / 2 * h * j <= 0.6; ++j)
    for(int i = 0; h * (i + 0.5 * (j % 2)) <= 1.0; ++i)
      sheet.add_particle(Point(h * (i + 0.5 * (j % 2)), std::sqrt(3.0) / 2 * h * j, 0), Vector(0, 0, 1));
  const double rod = 0.08, axis_z = -(rod + 0.5 * h); // the tool's radius and the height of its axis
  const double k = 1000;                               // the springs' stiffness
  std::vector<std::size_t> springs;
  std::vector<Point> start;
  for(std::size_t i = 0; i < sheet.number_of_particles(); ++i) {
    const double x = CGAL::to_double(sheet.position(i).x());
    if(x < 0.1 || x > 0.5) {
      springs.push_back(sheet.add_spring(i, sheet.position(i), k));
      start.push_back(sheet.position(i));
    }
  }
  sheet.add_tool(Point(0.5, -0.3, axis_z), Point(0.5, 0.9, axis_z), rod, 1e5);
  const double pi = 3.14159265358979323846;
  const double turn = 165 * pi / 180;
  DS::Progress_bar_visitor progress(std::cerr, "folding");
  steps = 0;
  for(std::size_t it = 0; it < iterations; ++it) {
    // the right end turns about the rod during the first 80% of the steps, with a smooth start
    // and stop (the flap's inertia would tear it from a sudden pull), then rests
    const double t = std::min(1.0, double(it + 1) / (0.8 * double(iterations)));
    const double angle = turn * t * t * (3 - 2 * t);
    for(std::size_t s = 0; s < springs.size(); ++s) {
      const Point& p = start[s];
      const double x = CGAL::to_double(p.x());
      if(x < 0.5)
        continue;
      // the sheet from the fold line: wound on the rod over the angle, then straight along the tangent
      const double r = rod + 0.5 * h, arc = x - 0.5;
      const double a = std::min(angle, arc / r), rest = arc - a * r;
      const double bx = 0.5 + r * std::sin(a), bz = axis_z + r * std::cos(a);
      sheet.set_spring_anchor(springs[s], Point(bx + rest * std::cos(a), p.y(), bz - rest * std::sin(a)));
    }
    const DS::Oriented_particle_step r = sheet.step();
    ++steps;
    DS::Step_report report;
    report.iteration = steps;
    report.maximum_iterations = iterations;
    report.active = sheet.number_of_particles();
    report.energy = r.potential_energy;
    progress(report);
  }
  DS::Step_report last;
  last.iteration = steps;
  last.maximum_iterations = iterations;
  last.active = sheet.number_of_particles();
  progress.on_finish(last);
  triangulation = sheet.triangulate(mesh);
  std::vector<Point_with_normal> out;
  for(std::size_t i = 0; i < sheet.number_of_particles(); ++i)
    out.emplace_back(sheet.position(i), sheet.normal(i));
  return out;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "oriented_particles", "[in.xyz|.ply|.off] [out.off] [options]",
    {{"particles", "N", "about how many particles cover the points", "2000"},
     {"iterations", "N", "the most steps of the dynamics (--fold: 3000)", "400"},
     {"fold", "", "fold a sheet of particles with springs and a tool instead of fitting points", ""},
     {"particle-file", "FILE", "write the particles with their normals (PLY)", ""},
     {"picture", "FILE", "write a picture of the triangulated particle surface (PNG)", ""},
     {"threads", "N", "the most threads (0: all cores)", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const ds_example::Thread_limit threads(cl.get_as<int>("threads"));
    const long particles_wanted = cl.get_as<long>("particles");
    const long iterations = cl.has("fold") && !cl.has("iterations") ? 3000 : cl.get_as<long>("iterations");
    if(particles_wanted < 3)
      throw std::invalid_argument("--particles must be at least 3");
    if(iterations < 1)
      throw std::invalid_argument("--iterations must be at least 1");
    const std::string output = cl.positional(1, "oriented_particles.off");

    Mesh mesh;
    std::vector<Point_with_normal> particles;
    std::size_t steps = 0;
    double seconds = 0;
    DS::Particle_triangulation triangulation;
    if(cl.has("fold")) {
      std::cerr << "a flat sheet of particles folded by springs and a tool\n";
      ds_example::Timer timer;
      particles = fold_sheet(std::size_t(iterations), steps, mesh, triangulation);
      seconds = timer.seconds();
    } else {
      const std::string input = cl.positional(0, ds_example::default_data("points_3/kitten.xyz"));
      const std::vector<Point_with_normal> points = read_points_with_normals(input);
      bool has_normals = true;
      for(const auto& pn : points)
        has_normals = has_normals && pn.second.squared_length() > 0;
      std::cerr << "read " << input << ": " << points.size() << " points" << (has_normals ? " with normals" : "") << '\n';
      DS::Progress_bar_visitor progress(std::cerr, "particles");
      ds_example::Timer timer;
      DS::Oriented_particle_fit fit;
      const auto common = DS::parameters::number_of_particles(
        std::size_t(particles_wanted), DS::parameters::particle_output(std::back_inserter(particles)));
      if(has_normals)
        fit = DS::fit_oriented_particles(points, mesh,
                                         common.number_of_iterations(std::size_t(iterations))
                                           .point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                           .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())
                                           .visitor(std::ref(progress)));
      else
        fit = DS::fit_oriented_particles(points, mesh,
                                         common.number_of_iterations(std::size_t(iterations))
                                           .point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                           .visitor(std::ref(progress)));
      seconds = timer.seconds();
      steps = fit.run.steps;
      triangulation = fit.triangulation;
      std::cerr << "spacing " << fit.spacing << ", " << fit.run.added << " particles added, " << fit.run.removed
                << " removed, " << (fit.run.converged ? "converged" : "not converged") << '\n';
    }
    std::cerr << "triangulation: " << triangulation.unanimous_faces << " unanimous, " << triangulation.majority_faces
              << " majority, " << triangulation.gap_faces << " gap faces, " << triangulation.holes_filled
              << " holes filled\n";

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    if(cl.has("particle-file")) {
      std::ofstream os(cl.get("particle-file"));
      if(!os || !CGAL::IO::write_PLY(os, particles,
                                     CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                       .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())
                                       .stream_precision(17)))
        throw std::runtime_error("cannot write '" + cl.get("particle-file") + "'");
    }
    if(cl.has("picture")) {
      ds_example::Mesh_picture picture(20, -60, 800, 700);
      for(auto f : faces(mesh)) {
        std::vector<std::array<double, 3> > c;
        for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
          c.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
        picture.add_triangle(c[0], c[1], c[2], {225, 200, 120});
      }
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }
    const DS::Mesh_topology& t = triangulation.topology;
    ds_example::summary("particles", particles.size());
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("boundary_loops", t.boundary_loops);
    ds_example::summary("genus", t.genus);
    ds_example::summary("steps", steps);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "oriented_particles: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
