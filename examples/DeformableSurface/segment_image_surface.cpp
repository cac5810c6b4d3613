// Extraction of the surface of a 3D image by the intelligent flow: seed spheres grow (or a box
// shrinks) by the weighted minimal surface flow with a region balloon,
//   F = g H - grad g . n + v r(I),  g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2),
// r(I) = clamp((I - iso) / w, -1, 1), so the surface stops on the iso-surface I = iso, merging and
// splitting on the way.
//
//   segment_image_surface [in.inr|.inr.gz] [out.off] [--iso VALUE] [--seed x,y,z]... [--sigma S]
//                         [--velocity V] [--lambda L] [--width W] [--edge-length E] [--shrink]
//                         [--iterations N] [--tolerance T] [--fitting-tolerance T]
//                         [--refinement-levels N] [--sharp-angle DEG] [--semi-implicit] [--threads N]
//
// Seeds are points in world units, each the center of a small ball; without seeds, one ball goes in
// each connected region of voxels above the iso-value (automatic seeds). Default: CGAL's
// skull_2.9.inr at iso-value 2.9. At the end, the faces farther than the fitting tolerance from the
// iso-surface (RMS over the face) are refined and their vertices projected onto it, up to N levels
// (Intelligent_flow_3::refine(), with Image_field_3::iso_surface_distance), and the edges where flat
// parts of the surface meet at more than DEG degrees are made sharp again (recover_sharp_features();
// the curvature term rounds them).
#include "example_support.h"

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Image = DS::Image_field_3<K>;

namespace {

Point parse_point(const std::string& text)
{
  const std::vector<double> v = ds_example::parse_numbers(text, 3, "seed", "x,y,z");
  return Point(v[0], v[1], v[2]);
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "segment_image_surface", "[in.inr|.inr.gz] [out.off] [options]",
    {{"iso", "VALUE", "the iso-value of the surface (the region is I >= VALUE)", "2.9"},
     {"seed", "x,y,z", "a seed point in world units (repeatable; default: one per region above the iso-value)", ""},
     {"sigma", "S", "the Gaussian smoothing of the image before its gradient, in voxels", "1"},
     {"velocity", "V", "the balloon velocity v of the region term, in voxels per unit time", "1"},
     {"lambda", "L", "the edge-stopping contrast of g, in intensity units per voxel (0: a tenth of the range)", "0"},
     {"width", "W", "the ramp width w of the region term, intensity units (0: an eighth of the range)", "0"},
     {"edge-length", "E", "the target edge length, in voxels", "1"},
     {"shrink", "", "start from a box around the image and shrink onto the surface, instead of seeds", ""},
     {"iterations", "N", "the most steps", "10000"},
     {"tolerance", "T", "stationary when the vertices move less than T target edges per step (RMS)", "0.01"},
     {"fitting-tolerance", "T", "at the end, refine the faces farther than T voxels (RMS) from the iso-surface", "0.1"},
     {"refinement-levels", "N", "the most levels of that refinement (0: none)", "2"},
     {"sharp-angle", "DEG", "recover the sharp edges of more than DEG degrees at the end (0: none)", "40"},
     {"semi-implicit", "", "integrate the curvature term implicitly (no curvature bound on the time step)", ""},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("images/skull_2.9.inr"));
    const std::string output = cl.positional(1, "image_surface.off");
    const double iso = cl.get_as<double>("iso");
    const double lambda = cl.get_as<double>("lambda"), width = cl.get_as<double>("width");
    const double sigma = cl.get_as<double>("sigma"), velocity = cl.get_as<double>("velocity"),
                 edge = cl.get_as<double>("edge-length");
    const unsigned iterations = cl.get_as<unsigned>("iterations");
    const double tolerance = cl.get_as<double>("tolerance");
    const double sharpness = cl.get_as<double>("sharp-angle");
    const double fitting = cl.get_as<double>("fitting-tolerance");
    const unsigned levels = cl.get_as<unsigned>("refinement-levels");
    const ds_example::Thread_limit limit(cl.get_as<int>("threads"));
    if(!(edge > 0) || !(sigma > 0) || !(lambda >= 0) || !(width >= 0) || !(fitting > 0))
      throw std::invalid_argument("--edge-length, --sigma and --fitting-tolerance must be positive, --lambda and --width not negative");

    const Image image = Image::read(input);
    const auto& d = image.dimensions();
    const double voxel = (std::min)({image.spacing()[0], image.spacing()[1], image.spacing()[2]});
    std::cerr << "read " << input << ": " << d[0] << " x " << d[1] << " x " << d[2] << " voxels of " << voxel << '\n';
    const auto range = std::minmax_element(image.voxels().begin(), image.voxels().end());
    if(!(iso > *range.first && iso < *range.second))
      throw std::invalid_argument("--iso " + std::to_string(iso) + " is outside the image's range");
    const CGAL::Bbox_3 domain = image.bbox();

    ds_example::Timer timer;
    const double h = edge * voxel;
    Mesh mesh;
    std::size_t seeds = 0;
    if(cl.has("shrink")) {
      const double m = h;
      DS::add_seed_box(mesh, CGAL::Bbox_3(domain.xmin() + m, domain.ymin() + m, domain.zmin() + m, domain.xmax() - m,
                                          domain.ymax() - m, domain.zmax() - m), h);
    } else {
      std::vector<K::Sphere_3> balls;
      for(const std::string& s : cl.get_all("seed")) {
        const Point p = parse_point(s);
        if(!image.contains(p))
          throw std::invalid_argument("the seed " + s + " is outside the image");
        balls.emplace_back(p, CGAL::square((std::max)(h, 2 * voxel)));
      }
      if(balls.empty())
        balls = DS::automatic_seed_spheres(image, iso, std::numeric_limits<double>::infinity());
      if(balls.empty())
        throw std::invalid_argument("no voxel above the iso-value: no seed");
      for(const auto& b : balls) {
        std::cerr << "seed at " << b.center() << ", radius " << std::sqrt(b.squared_radius()) << '\n';
        DS::add_seed_sphere(mesh, b.center(), std::sqrt(b.squared_radius()), h);
      }
      seeds = balls.size();
      std::cerr << seeds << " seed" << (seeds == 1 ? "" : "s") << '\n';
    }

    const auto speed = DS::make_image_surface_speed(image, iso, velocity * voxel, sigma * voxel, width, lambda / voxel);
    DS::Progress_bar_visitor progress(std::cerr, "intelligent flow");
    const auto np = DS::parameters::target_edge_length(h, DS::parameters::domain(domain, DS::parameters::convergence_tolerance(tolerance, CGAL::parameters::number_of_iterations(iterations))))
                      .sharpness_angle(sharpness);
    const auto distance = [&](const Point& p) { return image.iso_surface_distance(p, iso); };
    const auto np_fit = DS::parameters::fitting_distance(distance, DS::parameters::fitting_tolerance(fitting * voxel,
                          DS::parameters::number_of_refinement_levels(levels, np)));
    const auto np_semi = DS::parameters::semi_implicit(cl.has("semi-implicit"), np_fit);
    DS::Intelligent_flow_status status;
    auto run = [&](auto tag) {
      DS::Intelligent_flow_3<Mesh, std::decay_t<decltype(speed)>, decltype(tag)> flow(mesh, speed, np_semi);
      status = flow.run(std::ref(progress));
    };
    if(cl.get_as<int>("threads") == 1)
      run(CGAL::Sequential_tag());
    else
      run(CGAL::Parallel_if_available_tag());
    const double seconds = timer.seconds();
    mesh.collect_garbage();

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    const DS::Mesh_topology t = DS::mesh_topology(mesh);
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("genus", t.genus);
    ds_example::summary("steps", status.steps);
    ds_example::summary("seeds", seeds);
    ds_example::summary("merges", status.merges);
    ds_example::summary("splits", status.splits);
    ds_example::summary("re_extractions", status.re_extractions);
    ds_example::summary("local_re_extractions", status.local_re_extractions);
    ds_example::summary("refinement_levels", status.refinement_levels);
    ds_example::summary("refined_faces", status.refined_faces);
    ds_example::summary("sharp_edges", status.sharp_edges);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("time", status.time);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "segment_image_surface: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
