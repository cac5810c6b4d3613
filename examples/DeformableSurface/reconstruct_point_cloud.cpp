// Surface reconstruction from an unorganized point cloud by the tangential flow (2.5D active contour).
//
//   reconstruct_point_cloud [in.xyz|.ply|.off] [out.off] [--neighbors K] [--velocity V] [--threads N]
//                           [--refine LEVELS] [--refine-mode auto|global|adaptive] [--seeds N]
//                           [--edge-length L] [--random-seed S]
//
// Seeds grow over the points along their local tangent planes until every point is flowed over;
// each object of the data becomes one component. No normals are needed. Open surfaces keep their
// borders; sheets that meet another surface are attached to it, and the output is the welded,
// possibly non-manifold surface (counted as written). Default: CGAL's kitten.
#include "example_clouds.h"
#include "example_support.h"

#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "reconstruct_point_cloud", "[in.xyz|.ply|.off] [out.off] [options]",
    {{"neighbors", "K", "nearest points of a local tangent plane", "10"},
     {"velocity", "V", "the constant v of F = (v + k) g, in units of 1 / edge length", "8"},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"},
     {"refine", "LEVELS", "levels of detail after the initial shape", "0"},
     {"refine-mode", "MODE", "auto, global (piecewise-smooth Loop) or adaptive (fitting error)", "auto"},
     {"seeds", "N", "seeds growing at once", "1"},
     {"edge-length", "L", "target edge length, in units of the average point spacing", "2"},
     {"random-seed", "S", "seed of the random choice of seed points", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("points_3/kitten.xyz"));
    const std::string output = cl.positional(1, "reconstruction.off");
    const std::size_t k = cl.get_as<std::size_t>("neighbors");
    const double velocity = cl.get_as<double>("velocity");
    const int threads = cl.get_as<int>("threads");
    const ds_example::Thread_limit limit(threads); // (for the whole run)
    const unsigned levels = cl.get_as<unsigned>("refine");
    const std::string mode_name = cl.get("refine-mode");
    const std::size_t seeds = cl.get_as<std::size_t>("seeds");
    const double edge_factor = cl.get_as<double>("edge-length");
    const unsigned random_seed = cl.get_as<unsigned>("random-seed");
    DS::Refinement_mode mode = DS::Refinement_mode::AUTOMATIC;
    if(mode_name == "global")
      mode = DS::Refinement_mode::GLOBAL;
    else if(mode_name == "adaptive")
      mode = DS::Refinement_mode::ADAPTIVE;
    else if(mode_name != "auto")
      throw std::invalid_argument("unknown --refine-mode '" + mode_name + "' (auto, global, adaptive)");
    if(!(edge_factor > 0) || !(velocity > 0))
      throw std::invalid_argument("--edge-length and --velocity must be positive");

    const std::vector<Point> points = ds_example::read_point_cloud<Point>(input);
    std::cerr << "read " << points.size() << " points from " << input << '\n';

    // the edge length and the velocity are given relative to the point spacing
    const double spacing =
      CGAL::to_double(DS::Point_set_field_3<K, CGAL::Sequential_tag>(points, DS::parameters::number_of_neighbors(k))
                        .average_spacing(6));
    const double L = edge_factor * spacing;
    const auto np = DS::parameters::number_of_neighbors(
                      k, DS::parameters::target_edge_length(
                           L, DS::parameters::velocity(
                                velocity / L, DS::parameters::number_of_seeds(
                                                seeds, DS::parameters::number_of_refinement_levels(
                                                         levels, DS::parameters::refinement_mode(mode))))))
                      .random_seed(random_seed);
    Mesh mesh;
    std::vector<DS::Junction_curve<Mesh::Vertex_index> > junctions;
    DS::Progress_bar_visitor progress(std::cerr, "tangential flow");
    ds_example::Timer timer;
    auto run = [&](auto tag) {
      DS::Tangential_flow_reconstruction_3<Mesh, decltype(tag)> flow(points, mesh, np);
      const DS::Tangential_flow_status result = flow.run(std::ref(progress));
      junctions = flow.junctions();
      return result;
    };
    const DS::Tangential_flow_status status =
      threads == 1 ? run(CGAL::Sequential_tag()) : run(CGAL::Parallel_if_available_tag());
    const double seconds = timer.seconds();

    // the sheets welded along their junctions: the true, possibly non-manifold, surface
    if(!DS::write_nonmanifold_soup(output, mesh, junctions))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    const DS::Soup_topology topology = DS::welded_topology(mesh, junctions);
    ds_example::summary("points", points.size());
    ds_example::summary("vertices", topology.vertices);
    ds_example::summary("faces", topology.faces);
    ds_example::summary("components", topology.components);
    ds_example::summary("boundary_loops", topology.boundary_loops);
    ds_example::summary("nonmanifold_edges", topology.nonmanifold_edges);
    ds_example::summary("euler_characteristic", topology.euler_characteristic);
    if(topology.nonmanifold_edges == 0) // (a genus for manifold surfaces only)
      ds_example::summary("genus", (2 * long(topology.components) - topology.euler_characteristic - long(topology.boundary_loops)) / 2);
    ds_example::summary("junction_curves", junctions.size());
    ds_example::summary("unvisited_points", status.unvisited_points);
    ds_example::summary("iterations", status.iterations);
    ds_example::summary("seeds", status.seeds);
    ds_example::summary("stitches", status.stitches + status.post_stitches);
    ds_example::summary("filled_holes", status.filled_holes);
    ds_example::summary("refinement_levels", status.refinement_levels);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "reconstruct_point_cloud: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
