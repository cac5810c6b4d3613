// Open and non-manifold surfaces by the tangential flow (Duan, Yang, Qin, section 3).
//
//   reconstruct_open_and_nonmanifold [output-directory] [--saturn in.xyz] [--sheet in.xyz]
//                                    [--threads N] [--random-seed S]
//
// Two clouds, generated unless given: "Saturn", a sphere with a flat ring meeting it along its
// equator, and an open wavy sheet with a round hole. The ring's front stops at the sphere and is
// attached to it along a junction curve; the sheet's fronts stop at its border and at the hole.
// Writes saturn.off (welded: non-manifold edges along the equator) and sheet_with_hole.off, and a
// key=value summary per surface.
#include "example_clouds.h"
#include "example_support.h"

#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

// reconstructs `points`, writes the welded surface to `output` and prints its summary, each key
// prefixed by `name`
void reconstruct(const std::string& name, const std::vector<Point>& points, const std::string& output, unsigned random_seed)
{
  std::cerr << name << ": " << points.size() << " points\n";
  Mesh mesh;
  DS::Progress_bar_visitor progress(std::cerr, name);
  ds_example::Timer timer;
  DS::Tangential_flow_reconstruction_3<Mesh> flow(points, mesh, CGAL::parameters::random_seed(random_seed));
  const DS::Tangential_flow_status status = flow.run(std::ref(progress));
  const double seconds = timer.seconds();
  if(!DS::write_nonmanifold_soup(output, mesh, flow.junctions()))
    throw std::runtime_error("cannot write '" + output + "'");
  std::cerr << "wrote " << output << '\n';
  const DS::Soup_topology topology = DS::welded_topology(mesh, flow.junctions());
  ds_example::summary(name + "_points", points.size());
  ds_example::summary(name + "_vertices", topology.vertices);
  ds_example::summary(name + "_faces", topology.faces);
  ds_example::summary(name + "_components", topology.components);
  ds_example::summary(name + "_boundary_loops", topology.boundary_loops);
  ds_example::summary(name + "_nonmanifold_edges", topology.nonmanifold_edges);
  ds_example::summary(name + "_junction_curves", flow.junctions().size());
  ds_example::summary(name + "_euler_characteristic", topology.euler_characteristic);
  ds_example::summary(name + "_unvisited_points", status.unvisited_points);
  ds_example::summary(name + "_seconds", seconds);
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl("reconstruct_open_and_nonmanifold", "[output-directory] [options]",
                              {{"saturn", "FILE", "the non-manifold cloud (default: generated, 12,480 points)", ""},
                               {"sheet", "FILE", "the open cloud (default: generated, 6,000 points)", ""},
                               {"threads", "N", "threads (1: sequential; 0: all cores)", "0"},
                               {"random-seed", "S", "seed of the random choice of seed points", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string directory = cl.positional(0, ".");
    const int threads = cl.get_as<int>("threads");
    const ds_example::Thread_limit limit(threads); // (for the whole run)
    const unsigned random_seed = cl.get_as<unsigned>("random-seed");
    const std::vector<Point> saturn =
      cl.get("saturn").empty() ? ds_example::saturn_cloud<Point>() : ds_example::read_point_cloud<Point>(cl.get("saturn"));
    const std::vector<Point> sheet = cl.get("sheet").empty() ? ds_example::sheet_with_hole_cloud<Point>()
                                                             : ds_example::read_point_cloud<Point>(cl.get("sheet"));
    reconstruct("saturn", saturn, directory + "/saturn.off", random_seed);
    reconstruct("sheet", sheet, directory + "/sheet_with_hole.off", random_seed);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "reconstruct_open_and_nonmanifold: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
