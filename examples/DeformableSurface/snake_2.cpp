// A snake (Kass, Witkin, Terzopoulos) locks onto the edge of an object in a 2D picture.
//
//   snake_2 [in.png|.pgm] [out.txt] [--circle cx,cy,r] [--points N] [--alpha A] [--beta B]
//           [--gamma G] [--w-line W] [--w-edge W] [--sigma S] [--iterations N] [--convergence C]
//           [--edge magnitude|squared] [--damping 0|1] [--picture FILE]
//
// As scikit-image's active_contour: pixel (x = column, y = row) is at (x, y); the intensities are
// scaled to [0, 1] (by 255, or 65535 for a 16-bit PGM), the image is blurred by a Gaussian of
// --sigma pixels before the image energy, a point moves at most one pixel per step, and
// --convergence 0 runs all the iterations. The initial contour is a circle of --points points
// (counterclockwise in the picture). Writes the contour as one "x y" line per point. Default: the
// astronaut of scikit-image (copied into data/images by the setup script) with the circle of
// scikit-image's example about her face.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Image = DS::Image_field_2<K>;

namespace {

// The image in gray, the initial circle in blue and the snake in red.
void write_picture(const std::string& path, const ds_example::Gray_image& im, const std::vector<Point>& start,
                   const std::vector<Point>& snake)
{
  std::vector<unsigned char> rgb = ds_example::gray_to_rgb(im);
  ds_example::draw_closed_polylines(rgb, im.width, im.height, std::vector<std::vector<Point> >{start}, {60, 120, 255});
  ds_example::draw_closed_polylines(rgb, im.width, im.height, std::vector<std::vector<Point> >{snake}, {255, 30, 30});
  ds_example::write_png(path, im.width, im.height, rgb);
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "snake_2", "[in.png|.pgm] [out.txt] [options]",
    {{"circle", "cx,cy,r", "the initial circle, pixels", "220,100,100"},
     {"points", "N", "points of the initial circle", "400"},
     {"alpha", "A", "the membrane (tension) weight", "0.015"},
     {"beta", "B", "the thin-plate (rigidity) weight", "10"},
     {"gamma", "G", "the viscosity (the inverse of the step size)", "0.001"},
     {"w-line", "W", "the weight of E_line = I (> 0: drawn to dark; scikit-image's w_line is its opposite)", "0"},
     {"w-edge", "W", "the weight of E_edge (> 0: drawn to edges)", "1"},
     {"sigma", "S", "the Gaussian blur before the image energy, pixels", "3"},
     {"iterations", "N", "the most steps", "2500"},
     {"convergence", "C", "stop when no point moved by more than C (|dx| + |dy|); 0: run all the steps", "0.1"},
     {"edge", "F", "E_edge = -|grad I| (magnitude, as scikit-image) or -|grad I|^2 (squared, as Kass et al.)", "magnitude"},
     {"damping", "0|1", "shrink the longest move of a point that oscillates across an edge", "1"},
     {"picture", "FILE", "write the image with the initial circle and the snake (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("images/astronaut.png"));
    const std::string output = cl.positional(1, "snake_2.txt");
    const std::vector<double> circle = ds_example::parse_numbers(cl.get("circle"), 3, "circle", "cx,cy,r");
    const int points = cl.get_as<int>("points");
    if(points < 3)
      throw std::invalid_argument("--points must be at least 3");
    if(!(circle[2] > 0))
      throw std::invalid_argument("--circle: the radius must be positive");
    const std::string edge = cl.get("edge");
    if(edge != "magnitude" && edge != "squared")
      throw std::invalid_argument("--edge must be 'magnitude' or 'squared'");
    const int damping = cl.get_as<int>("damping");
    const unsigned iterations = cl.get_as<unsigned>("iterations");

    ds_example::Gray_image picture = ds_example::read_gray_image(input);
    std::cerr << "read " << input << ": " << picture.width << " x " << picture.height << " pixels\n";
    const double top = *std::max_element(picture.pixels.begin(), picture.pixels.end());
    const double scale = top > 255 ? 65535 : 255;
    std::vector<double> unit(picture.pixels.size());
    std::transform(picture.pixels.begin(), picture.pixels.end(), unit.begin(), [&](double v) { return v / scale; });

    std::vector<Point> start;
    for(int k = 0; k < points; ++k) {
      const double t = 2 * CGAL_PI * double(k) / double(points);
      start.emplace_back(circle[0] + circle[2] * std::cos(t), circle[1] + circle[2] * std::sin(t));
    }

    ds_example::Timer timer;
    const Image image({picture.width, picture.height}, {1, 1}, Point(0, 0), std::move(unit));
    const Image potential = DS::snake_image_potential(
      image, DS::parameters::edge_functional(
               edge == "squared" ? DS::Edge_functional::SQUARED_GRADIENT : DS::Edge_functional::GRADIENT_MAGNITUDE,
               DS::parameters::smoothing_sigma(cl.get_as<double>("sigma"),
                                               DS::parameters::edge_weight(cl.get_as<double>("w-edge"),
                                                                           DS::parameters::line_weight(cl.get_as<double>("w-line"))))));
    const auto np = DS::parameters::oscillation_damping(
                      damping != 0,
                      DS::parameters::maximum_move(
                        1., DS::parameters::convergence_tolerance(
                              cl.get_as<double>("convergence"),
                              DS::parameters::viscosity(
                                cl.get_as<double>("gamma"),
                                DS::parameters::rigidity_weight(cl.get_as<double>("beta"),
                                                                DS::parameters::tension_weight(cl.get_as<double>("alpha")))))))
                      .number_of_iterations(iterations);
    DS::Active_contour_2<K> snake(start, potential, np);
    DS::Progress_bar_visitor progress(std::cerr, "snake");
    const DS::Active_contour_status status = snake.run(std::ref(progress));
    const double seconds = timer.seconds();
    const std::vector<Point> result = snake.points();

    std::ofstream out(output);
    out << std::setprecision(17);
    for(const Point& p : result)
      out << p.x() << ' ' << p.y() << '\n';
    if(!out)
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    if(cl.has("picture")) {
      write_picture(cl.get("picture"), picture, start, result);
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }
    double mean_move = 0, length = 0;
    for(std::size_t k = 0; k < result.size(); ++k) {
      mean_move += std::sqrt(CGAL::to_double(CGAL::squared_distance(result[k], start[k]))) / double(result.size());
      length += std::sqrt(CGAL::to_double(CGAL::squared_distance(result[k], result[(k + 1) % result.size()])));
    }
    ds_example::summary("points", result.size());
    ds_example::summary("iterations", status.steps);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("last_move", status.last_move);
    ds_example::summary("mean_displacement", mean_move);
    ds_example::summary("length", length);
    ds_example::summary("energy", status.energy);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "snake_2: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
