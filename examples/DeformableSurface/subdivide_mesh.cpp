// Uniform subdivision with sharp features.
//
//   subdivide_mesh [in.off|.ply|.obj] [out.off] [--scheme loop|butterfly|catmull-clark] [--levels N]
//                  [--sharp-angle DEG]
//
// Edges whose dihedral angle deviates from flat by more than --sharp-angle are tagged sharp (0 tags
// none; the border is always sharp), and stay sharp through the levels. Default: CGAL's fandisk.
#include "example_clouds.h"
#include "example_support.h"

#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/subdivision.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <functional>
#include <fstream>
#include <iostream>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  ds_example::Command_line cl("subdivide_mesh", "[in.off|.ply|.obj] [out.off] [options]",
                              {{"scheme", "NAME", "loop (piecewise smooth), butterfly or catmull-clark", "loop"},
                               {"levels", "N", "subdivision levels", "2"},
                               {"sharp-angle", "DEG", "dihedral angle above which an edge is sharp (0: none)", "40"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("meshes/fandisk.off"));
    const std::string output = cl.positional(1, "subdivided.off");
    const std::string scheme = cl.get("scheme");
    const unsigned levels = cl.get_as<unsigned>("levels");
    const double angle = cl.get_as<double>("sharp-angle");
    if(scheme != "loop" && scheme != "butterfly" && scheme != "catmull-clark")
      throw std::invalid_argument("unknown --scheme '" + scheme + "' (loop, butterfly, catmull-clark)");

    if(!std::ifstream(input))
      throw std::runtime_error("cannot open '" + input + "'");
    Mesh mesh;
    if(!ds_example::read_mesh(input, mesh) || mesh.is_empty())
      throw std::runtime_error("cannot read a polygon mesh from '" + input + "'");
    std::cerr << "read " << mesh.number_of_faces() << " faces from " << input << '\n';

    ds_example::Timer timer;
    auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    std::size_t sharp_edges = 0;
    if(angle > 0 && CGAL::is_triangle_mesh(mesh))
      sharp_edges = DS::sharp_edges_by_dihedral_angle(mesh, angle, sharp);
    DS::Progress_bar_visitor progress(std::cerr, scheme);
    const auto np = CGAL::parameters::number_of_iterations(levels).edge_is_constrained_map(sharp).visitor(std::ref(progress));
    if(scheme == "loop")
      DS::piecewise_smooth_loop_subdivision(mesh, np);
    else if(scheme == "butterfly")
      DS::modified_butterfly_subdivision(mesh, np);
    else
      DS::crease_catmull_clark_subdivision(mesh, np);
    const double seconds = timer.seconds();

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    std::size_t sharp_after = 0;
    for(auto e : mesh.edges())
      sharp_after += sharp[e] ? 1 : 0;
    ds_example::summary("scheme", scheme);
    ds_example::summary("levels", levels);
    ds_example::summary("input_sharp_edges", sharp_edges);
    ds_example::summary("sharp_edges", sharp_after);
    const DS::Mesh_topology topology = DS::mesh_topology(mesh);
    ds_example::summary("vertices", topology.vertices);
    ds_example::summary("faces", topology.faces);
    ds_example::summary("components", topology.components);
    ds_example::summary("boundary_loops", topology.boundary_loops);
    ds_example::summary("genus", topology.genus);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "subdivide_mesh: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
