// Segmentation of a 3D image by a level set moved by the geodesic active contour (the weighted
// minimal surface flow F = g (v + H) - grad g . n, g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)).
//
//   level_set_segmentation_3 [in.inr|.inr.gz] [out.off] [--seed x,y,z,r]... [--iterations N] [--tolerance T]
//                            [--sigma S] [--velocity V] [--lambda L] [--threads N] [--picture FILE]
//
// Seeds are balls in world units (millimetres for a medical image); they grow until the front is
// stationary on the edges of the image (or for N steps), merging where they meet. The surface is
// extracted by marching cubes as a closed manifold mesh. Default: CGAL's liver.inr.gz, four seeds
// inside the liver.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Image = DS::Image_field_3<K>;
using Speed = DS::Weighted_minimal_surface_speed<Image>;

namespace {

K::Sphere_3 parse_seed(const std::string& text)
{
  const std::vector<double> v = ds_example::parse_numbers(text, 4, "seed", "x,y,z,r");
  return K::Sphere_3(Point(v[0], v[1], v[2]), v[3] * v[3]);
}

// The slice of the image through `center` (normal z), gray, with the front's crossing of the slice
// in red (the sign changes of phi between neighbouring voxels of the slice).
template <class LevelSet>
void write_slice_picture(const std::string& path, const Image& image, const LevelSet& ls, const Point& center)
{
  const auto& d = image.dimensions();
  const long k = std::clamp(std::lround((center.z() - image.origin().z()) / image.spacing()[2]), 0L, long(d[2]) - 1);
  double lo = 1e300, hi = -1e300;
  for(double v : image.voxels()) {
    lo = (std::min)(lo, v);
    hi = (std::max)(hi, v);
  }
  std::vector<unsigned char> rgb(3 * d[0] * d[1]);
  for(std::size_t j = 0; j < d[1]; ++j)
    for(std::size_t i = 0; i < d[0]; ++i) {
      const double v = hi > lo ? (image.voxel(i, j, std::size_t(k)) - lo) / (hi - lo) : 0;
      for(int c = 0; c < 3; ++c)
        rgb[3 * (i + d[0] * j) + std::size_t(c)] = static_cast<unsigned char>(40 + 160 * v);
      const bool inside = ls.value(i, j, std::size_t(k)) < 0;
      const bool edge = (i + 1 < d[0] && (ls.value(i + 1, j, std::size_t(k)) < 0) != inside) ||
                        (j + 1 < d[1] && (ls.value(i, j + 1, std::size_t(k)) < 0) != inside);
      if(edge) {
        rgb[3 * (i + d[0] * j)] = 255;
        rgb[3 * (i + d[0] * j) + 1] = 40;
        rgb[3 * (i + d[0] * j) + 2] = 40;
      }
    }
  ds_example::write_png(path, d[0], d[1], rgb);
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "level_set_segmentation_3", "[in.inr|.inr.gz] [out.off] [options]",
    {{"seed", "x,y,z,r", "a seed ball in world units (repeatable; default four inside the liver)", ""},
     {"iterations", "N", "steps (0: until the front is stationary)", "0"},
     {"tolerance", "T", "the front is stationary when it moves less than T voxels per step (RMS)", "0.005"},
     {"sigma", "S", "the Gaussian smoothing of the image before its gradient, world units", "1"},
     {"velocity", "V", "the balloon velocity v of F = g (v + H) - grad g . n", "1"},
     {"lambda", "L", "the edge-stopping contrast of g = 1 / (1 + |grad I|^2 / L^2)", "10"},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"},
     {"picture", "FILE", "write the image slice through the first seed with the front (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string default_input = ds_example::default_data("images/liver.inr.gz");
    const std::string input = cl.positional(0, default_input);
    const std::string output = cl.positional(1, "level_set_3.off");
    std::vector<K::Sphere_3> seeds;
    for(const std::string& s : cl.get_all("seed"))
      seeds.push_back(parse_seed(s));
    if(seeds.empty()) {
      if(input != default_input)
        throw std::invalid_argument("give a --seed inside the object to segment");
      // four balls of 8 mm inside the liver, far apart (the front has less far to go)
      for(const Point& c : {Point(75.3, 100, 121.3), Point(225.3, 52.5, 129.3), Point(141.3, 37.6, 92),
                            Point(82.1, 185.8, 134.7)})
        seeds.push_back(K::Sphere_3(c, 8 * 8));
    }
    const unsigned iterations = cl.get_as<unsigned>("iterations");
    const double tolerance = cl.get_as<double>("tolerance");
    const double sigma = cl.get_as<double>("sigma"), velocity = cl.get_as<double>("velocity"),
                 lambda = cl.get_as<double>("lambda");
    const int threads = cl.get_as<int>("threads");
    const ds_example::Thread_limit limit(threads);

    const Image image = Image::read(input);
    const auto& d = image.dimensions();
    std::cerr << "read " << input << ": " << d[0] << " x " << d[1] << " x " << d[2] << " voxels\n";

    ds_example::Timer timer;
    Speed speed(velocity, image.edge_stopping(sigma, lambda));
    DS::Progress_bar_visitor progress(std::cerr, "level set");
    const auto np = DS::parameters::convergence_tolerance(tolerance).number_of_iterations(iterations).visitor(std::ref(progress));
    Mesh mesh;
    DS::Level_set_status status;
    double seconds = 0;
    auto run = [&](auto tag) {
      DS::Level_set_3<K, Speed, std::reference_wrapper<DS::Progress_bar_visitor>, decltype(tag)> ls(image, speed, np);
      ls.initialize_from_spheres(seeds);
      status = ls.run();
      ls.extract_surface(mesh);
      seconds = timer.seconds();
      if(cl.has("picture")) {
        write_slice_picture(cl.get("picture"), image, ls, seeds.front().center());
        std::cerr << "wrote " << cl.get("picture") << '\n';
      }
    };
    if(threads == 1)
      run(CGAL::Sequential_tag());
    else
      run(CGAL::Parallel_if_available_tag());

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    const DS::Mesh_topology t = DS::mesh_topology(mesh);
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("genus", t.genus);
    ds_example::summary("iterations", status.iterations);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("time", status.time);
    ds_example::summary("band", status.band_size);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "level_set_segmentation_3: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
