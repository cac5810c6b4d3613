// Segmentation of a 2D image by a level set moved by the geodesic active contour (the weighted
// minimal surface flow F = g (v + k) - grad g . n, g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2)).
//
//   level_set_segmentation_2 [in.png|.pgm] [out.polylines.txt] [--seed x,y,r]... [--iterations N]
//                            [--sigma S] [--velocity V] [--lambda L] [--threads N] [--picture FILE]
//
// Pixel (i, j) is at (i, j), j downwards as in the file. With seeds (disks in pixels), the front
// grows from them (v > 0); without, it starts along the border of the image and shrinks (v < 0)
// onto the objects, splitting into one contour per object. Writes the closed contours in CGAL's
// polylines format (one line per contour: the number of points, then x y 0 for each, the first
// repeated at the end). Default: scikit-image's coins, copied into data/images by the setup script.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Image = DS::Image_field_2<K>;
using Speed = DS::Weighted_minimal_surface_speed<Image>;

namespace {

K::Circle_2 parse_seed(const std::string& text)
{
  const std::vector<double> v = ds_example::parse_numbers(text, 3, "seed", "x,y,r");
  return K::Circle_2(Point(v[0], v[1]), v[2] * v[2]);
}


} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "level_set_segmentation_2", "[in.png|.pgm] [out.polylines.txt] [options]",
    {{"seed", "x,y,r", "a seed disk in pixels (repeatable; none: start along the image border)", ""},
     {"iterations", "N", "steps (0: until the front is stationary)", "0"},
     {"sigma", "S", "the Gaussian smoothing of the image before its gradient, pixels", "1.5"},
     {"velocity", "V", "the balloon velocity v (default 0.3 with seeds, -0.3 from the border)", ""},
     {"lambda", "L", "the edge-stopping contrast of g = 1 / (1 + |grad I|^2 / L^2)", "4"},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"},
     {"picture", "FILE", "write the image with the contours (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("images/coins.png"));
    const std::string output = cl.positional(1, "level_set_2.polylines.txt");
    std::vector<K::Circle_2> seeds;
    for(const std::string& s : cl.get_all("seed"))
      seeds.push_back(parse_seed(s));
    const double velocity = cl.has("velocity") ? cl.get_as<double>("velocity") : (seeds.empty() ? -0.3 : 0.3);
    const unsigned iterations = cl.get_as<unsigned>("iterations");
    const double sigma = cl.get_as<double>("sigma"), lambda = cl.get_as<double>("lambda");
    const int threads = cl.get_as<int>("threads");
    const ds_example::Thread_limit limit(threads);

    const ds_example::Gray_image picture = ds_example::read_gray_image(input);
    std::cerr << "read " << input << ": " << picture.width << " x " << picture.height << " pixels\n";
    const Image image({picture.width, picture.height}, {1, 1}, Point(0, 0), picture.pixels);

    ds_example::Timer timer;
    Speed speed(velocity, image.edge_stopping(sigma, lambda));
    DS::Progress_bar_visitor progress(std::cerr, "level set");
    const auto np = CGAL::parameters::number_of_iterations(iterations).visitor(std::ref(progress));
    std::vector<std::vector<Point> > contours;
    DS::Level_set_status status;
    auto run = [&](auto tag) {
      DS::Level_set_2<K, Speed, std::reference_wrapper<DS::Progress_bar_visitor>, decltype(tag)> ls(image, speed, np);
      if(seeds.empty()) {
        // the region inside a 2-pixel margin of the image's border
        const double w = double(picture.width - 1), h = double(picture.height - 1);
        ls.initialize_from_function([&](const Point& p) {
          return 2 - (std::min)((std::min)(p.x(), w - p.x()), (std::min)(p.y(), h - p.y()));
        });
      } else {
        ls.initialize_from_circles(seeds);
      }
      status = ls.run();
      ls.extract_contours(contours);
    };
    if(threads == 1)
      run(CGAL::Sequential_tag());
    else
      run(CGAL::Parallel_if_available_tag());
    const double seconds = timer.seconds();

    ds_example::write_closed_polylines(output, contours);
    std::size_t vertices = 0;
    for(const auto& poly : contours)
      vertices += poly.size();
    std::cerr << "wrote " << output << '\n';
    if(cl.has("picture")) {
      ds_example::write_contours_picture(cl.get("picture"), picture, contours);
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }
    ds_example::summary("vertices", vertices);
    ds_example::summary("faces", 0); // (contours: vertices and segments only)
    ds_example::summary("segments", vertices);
    ds_example::summary("components", contours.size());
    ds_example::summary("iterations", status.iterations);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("time", status.time);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "level_set_segmentation_2: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
