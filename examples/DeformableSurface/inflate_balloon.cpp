// Surface reconstruction by the intelligent balloon: seed balls inside the object inflate by
// descending the per-vertex cost C = a0 D + a1 B + a2 V + a3 A (deformation potential, boundary,
// curvature and angular constraints) until they meet the data's boundary, merging on the way, then
// refine by global Loop subdivision, each level fitted to the data again.
//
//   inflate_balloon [in.inr|.inr.gz|.xyz|.ply|.off] [out.off] [--iso VALUE] [--seed x,y,z]...
//                   [--levels N] [--threads N] [--edge-length E] [--samples N] [--iterations N]
//
// --levels: the levels of global subdivision (default 1 for range data, 0 for an image, whose
// iso-surface the balloon follows at the voxel size already).
//
// Volumetric data (an image, default CGAL's liver.inr.gz at iso-value 127): the region I > iso.
// Range data: points (.xyz, .ply), or points sampled on the faces of a mesh (.off, e.g. CGAL's
// bunny00.off). Seeds are points in world units; without seeds, one ball goes in each region above
// the iso-value of an image, or in each region enclosed by the points (automatic_seed_spheres()).
// out.off holds the finest level; out_L0.off, out_L1.off, ... each level.
#include "example_clouds.h"
#include "example_support.h"

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/intelligent_balloon.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <string>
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

std::string level_path(const std::string& output, unsigned level)
{
  const std::size_t dot = output.find_last_of('.');
  const std::size_t slash = output.find_last_of('/');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = has_extension ? output.substr(0, dot) : output;
  return stem + "_L" + std::to_string(level) + (has_extension ? output.substr(dot) : std::string(".off"));
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "inflate_balloon", "[in.inr|.inr.gz|.xyz|.ply|.off] [out.off] [options]",
    {{"iso", "VALUE", "the iso-value of an image (the object is I > VALUE)", "127"},
     {"seed", "x,y,z", "a seed point in world units (repeatable; default: automatic seeds)", ""},
     {"levels", "N", "levels of global subdivision after the balloon stops, at most 4 (default: 1 for range data, 0 for an image)", ""},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"},
     {"edge-length", "E", "the target edge length: in voxels for an image (default 3), in percent of the bounding-box diagonal for points (default 2)", ""},
     {"samples", "N", "points sampled on the faces of an .off mesh", "20000"},
     {"iterations", "N", "the most steps at each level", "5000"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("images/liver.inr.gz"));
    const std::string output = cl.positional(1, "balloon.off");
    const double iso = cl.get_as<double>("iso");
    const std::string ext = ds_example::extension(input);
    const bool volume = ext == "inr" || ext == "gz";
    // an image's iso-surface is resolved at the voxel size already (a segmented image's is a
    // staircase, which a finer level would follow)
    const unsigned levels = cl.get("levels").empty() ? (volume ? 0u : 1u) : cl.get_as<unsigned>("levels");
    const int threads = cl.get_as<int>("threads");
    const double edge = cl.get("edge-length").empty() ? (volume ? 3.0 : 2.0) : cl.get_as<double>("edge-length");
    const std::size_t samples = cl.get_as<std::size_t>("samples");
    const unsigned iterations = cl.get_as<unsigned>("iterations");
    const ds_example::Thread_limit limit(threads);
    if(!(edge > 0))
      throw std::invalid_argument("--edge-length must be positive");
    if(levels > 4)
      throw std::invalid_argument("--levels must be at most 4");
    if(iterations == 0)
      throw std::invalid_argument("--iterations must be positive");
    std::vector<Mesh> meshes;
    DS::Intelligent_balloon_status status;
    std::size_t seeds = 0, points = 0;
    double seconds = 0;
    // runs the balloon from `mesh`'s seeds under `cost`, keeping each level
    auto inflate = [&](Mesh& mesh, const auto& cost, const auto& np, ds_example::Timer& timer) {
      DS::Progress_bar_visitor progress(std::cerr, "intelligent balloon");
      auto run = [&](auto tag) {
        DS::Intelligent_balloon_3<Mesh, std::decay_t<decltype(cost)>, decltype(tag)> balloon(mesh, cost, np);
        balloon.run(std::ref(progress));
        meshes.push_back(mesh);
        for(unsigned l = 0; l < levels; ++l) {
          balloon.subdivide(std::ref(progress));
          meshes.push_back(mesh);
        }
        status = balloon.status();
      };
      if(threads == 1)
        run(CGAL::Sequential_tag());
      else
        run(CGAL::Parallel_if_available_tag());
      seconds = timer.seconds();
    };
    auto add_seeds = [&](Mesh& mesh, std::vector<K::Sphere_3> balls, double h) {
      if(balls.empty())
        throw std::invalid_argument("no seed: give one with --seed x,y,z");
      for(const auto& b : balls) {
        std::cerr << "seed at " << b.center() << ", radius " << std::sqrt(b.squared_radius()) << '\n';
        DS::add_seed_sphere(mesh, b.center(), std::sqrt(b.squared_radius()), h);
      }
      seeds = balls.size();
    };

    if(volume) {
      const Image image = Image::read(input);
      const auto& d = image.dimensions();
      const double voxel = (std::min)({image.spacing()[0], image.spacing()[1], image.spacing()[2]});
      std::cerr << "read " << input << ": " << d[0] << " x " << d[1] << " x " << d[2] << " voxels of " << voxel << '\n';
      const auto range = std::minmax_element(image.voxels().begin(), image.voxels().end());
      if(!(iso > *range.first && iso < *range.second))
        throw std::invalid_argument("--iso " + std::to_string(iso) + " is outside the image's range");
      ds_example::Timer timer;
      const double h = edge * voxel;
      std::vector<K::Sphere_3> balls;
      for(const std::string& s : cl.get_all("seed")) {
        const Point p = parse_point(s);
        if(!image.contains(p))
          throw std::invalid_argument("the seed " + s + " is outside the image");
        balls.emplace_back(p, CGAL::square((std::max)(h, 2 * voxel)));
      }
      if(balls.empty())
        balls = DS::automatic_seed_spheres(image, iso, std::numeric_limits<double>::infinity());
      Mesh mesh;
      add_seeds(mesh, balls, h);
      const auto cost = DS::make_image_balloon_cost(image, iso);
      inflate(mesh, cost,
              DS::parameters::target_edge_length(h, DS::parameters::domain(image.bbox(), CGAL::parameters::number_of_iterations(iterations))),
              timer);
    } else {
      std::vector<Point> pts;
      if(ext == "off") {
        Mesh source;
        if(!ds_example::read_mesh(input, source) || source.is_empty())
          throw std::runtime_error("cannot read a mesh from '" + input + "'");
        pts = ds_example::sample_mesh_faces(source, samples);
        std::cerr << "sampled " << pts.size() << " points on " << input << '\n';
      } else {
        pts = ds_example::read_point_cloud<Point>(input);
        std::cerr << "read " << pts.size() << " points from " << input << '\n';
      }
      points = pts.size();
      ds_example::Timer timer;
      const DS::Point_set_field_3<K> field(pts, DS::parameters::number_of_neighbors(8));
      CGAL::Bbox_3 box;
      for(const Point& p : pts)
        box += p.bbox();
      const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                        CGAL::square(box.zmax() - box.zmin()));
      const double h = edge / 100 * diagonal;
      std::vector<K::Sphere_3> balls;
      for(const std::string& s : cl.get_all("seed"))
        balls.emplace_back(parse_point(s), CGAL::square(2 * h));
      if(balls.empty())
        balls = DS::automatic_seed_spheres(field);
      Mesh mesh;
      add_seeds(mesh, balls, h);
      const auto cost = DS::make_point_set_balloon_cost(field);
      // the box that the balloon cannot leave: where the data has a hole, it leaks out and stops there
      const double m = 0.05 * diagonal;
      const CGAL::Bbox_3 domain(box.xmin() - m, box.ymin() - m, box.zmin() - m, box.xmax() + m, box.ymax() + m, box.zmax() + m);
      inflate(mesh, cost,
              DS::parameters::target_edge_length(h, DS::parameters::domain(domain, CGAL::parameters::number_of_iterations(iterations))),
              timer);
    }

    for(unsigned l = 0; l < meshes.size(); ++l) {
      meshes[l].collect_garbage();
      const std::string path = level_path(output, l);
      if(!CGAL::IO::write_polygon_mesh(path, meshes[l], CGAL::parameters::stream_precision(17)))
        throw std::runtime_error("cannot write '" + path + "'");
      std::cerr << "wrote " << path << '\n';
    }
    Mesh& finest = meshes.back();
    if(!CGAL::IO::write_polygon_mesh(output, finest, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    const DS::Mesh_topology t = DS::mesh_topology(finest);
    if(points > 0)
      ds_example::summary("points", points);
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("genus", t.genus);
    ds_example::summary("seeds", seeds);
    ds_example::summary("steps", status.steps);
    ds_example::summary("levels", status.subdivision_levels);
    ds_example::summary("merges", status.merges);
    ds_example::summary("splits", status.splits);
    ds_example::summary("re_extractions", status.re_extractions);
    ds_example::summary("stressed_edges", status.stressed_edges);
    ds_example::summary("subdivided_faces", status.subdivided_faces);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "inflate_balloon: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
