// A topology-adaptive snake (T-snake, McInerney and Terzopoulos): one contour started along the
// border of a picture shrinks onto the objects and splits into one contour per object.
//
//   tsnake_2 [in.png|.pgm] [out.polylines.txt] [--threshold T] [--dark] [--circle cx,cy,r]
//            [--grid H] [--sigma S] [--alpha A] [--beta B] [--gamma G] [--balloon K]
//            [--iterations N] [--picture FILE]
//
// Pixel (x = column, y = row) is at (x, y); intensities are scaled to [0, 1]. The pressure is
// McInerney's inflation: +K inside the objects (I >= T, or I <= T with --dark) and -K outside, the
// threshold T by default Otsu's of the picture; the image energy is E_edge = -|grad(G_sigma * I)|.
// The initial contour is the rectangle 3 grid cells inside the picture's border, or --circle.
// Writes the closed contours in CGAL's polylines format (one line per contour: the number of
// points, then x y 0 for each, the first repeated at the end). Default: scikit-image's coins.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/topology_adaptive_snake_2.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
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

// Otsu's threshold of values in [0, 1] (256 bins): the one that maximizes the between-class variance
double otsu_threshold(const std::vector<double>& v)
{
  std::array<double, 256> hist{};
  for(double x : v)
    hist[std::size_t(std::clamp(x, 0., 1.) * 255 + 0.5)] += 1;
  double total = 0, sum = 0;
  for(std::size_t b = 0; b < 256; ++b)
    total += hist[b], sum += double(b) * hist[b];
  double w0 = 0, sum0 = 0, best = -1, threshold = 0.5;
  for(std::size_t b = 0; b < 255; ++b) {
    w0 += hist[b];
    sum0 += double(b) * hist[b];
    const double w1 = total - w0;
    if(w0 == 0 || w1 == 0)
      continue;
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if(between > best) {
      best = between;
      threshold = (double(b) + 0.5) / 255;
    }
  }
  return threshold;
}


} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "tsnake_2", "[in.png|.pgm] [out.polylines.txt] [options]",
    {{"threshold", "T", "the intensity (in [0, 1]) from which a pixel is in an object (default: Otsu's)", ""},
     {"dark", "", "the objects are darker than the threshold", ""},
     {"circle", "cx,cy,r", "start from this circle (pixels) instead of the picture's border", ""},
     {"grid", "H", "the cell size of the simplicial grid, pixels", "2"},
     {"sigma", "S", "the Gaussian blur before the image energy, pixels", "1"},
     {"alpha", "A", "the membrane (tension) weight", "0.05"},
     {"beta", "B", "the thin-plate (rigidity) weight", "0.05"},
     {"gamma", "G", "the viscosity (the inverse of the step size)", "1"},
     {"balloon", "K", "the pressure", "0.3"},
     {"iterations", "N", "the most steps", "5000"},
     {"picture", "FILE", "write the image with the contours (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("images/coins.png"));
    const std::string output = cl.positional(1, "tsnake_2.polylines.txt");
    const double grid = cl.get_as<double>("grid");
    if(!(grid > 0))
      throw std::invalid_argument("--grid must be positive");

    const ds_example::Gray_image picture = ds_example::read_gray_image(input);
    std::cerr << "read " << input << ": " << picture.width << " x " << picture.height << " pixels\n";
    if(double(picture.width) < 8 * grid || double(picture.height) < 8 * grid)
      throw std::invalid_argument("the picture is smaller than 8 grid cells");
    const double top = *std::max_element(picture.pixels.begin(), picture.pixels.end());
    std::vector<double> unit(picture.pixels.size());
    std::transform(picture.pixels.begin(), picture.pixels.end(), unit.begin(),
                   [&](double v) { return v / (top > 255 ? 65535 : 255); });
    const double threshold = cl.has("threshold") ? cl.get_as<double>("threshold") : otsu_threshold(unit);

    const double w = double(picture.width - 1), h = double(picture.height - 1);
    std::vector<Point> start;
    if(cl.has("circle")) {
      const std::vector<double> c = ds_example::parse_numbers(cl.get("circle"), 3, "circle", "cx,cy,r");
      const int n = std::max(12, int(2 * CGAL_PI * c[2] / grid));
      for(int k = 0; k < n; ++k)
        start.emplace_back(c[0] + c[2] * std::cos(2 * CGAL_PI * k / n), c[1] + c[2] * std::sin(2 * CGAL_PI * k / n));
    } else {
      const double m = 3 * grid;
      const Point corners[4] = {Point(m, m), Point(w - m, m), Point(w - m, h - m), Point(m, h - m)};
      for(int side = 0; side < 4; ++side) {
        const Point a = corners[side], b = corners[(side + 1) % 4];
        const int n = std::max(2, int(std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))) / grid));
        for(int k = 0; k < n; ++k)
          start.push_back(a + (b - a) * (double(k) / n));
      }
    }

    ds_example::Timer timer;
    const Image image({picture.width, picture.height}, {1, 1}, Point(0, 0), std::move(unit));
    const Image potential = DS::snake_image_potential(
      image, DS::parameters::edge_functional(DS::Edge_functional::GRADIENT_MAGNITUDE,
                                             DS::parameters::smoothing_sigma(cl.get_as<double>("sigma"))));
    DS::Topology_adaptive_snake_2<K> snake(
      std::vector<std::vector<Point> >{start}, potential,
      DS::parameters::domain(
        CGAL::Bbox_2(0, 0, w, h),
        DS::parameters::grid_spacing(
          grid, DS::parameters::balloon_weight(
                  cl.get_as<double>("balloon"),
                  DS::parameters::viscosity(
                    cl.get_as<double>("gamma"),
                    DS::parameters::rigidity_weight(cl.get_as<double>("beta"), DS::parameters::tension_weight(cl.get_as<double>("alpha")))))))
        .number_of_iterations(cl.get_as<unsigned>("iterations")));
    snake.set_balloon_modulation(DS::Image_threshold_inflation<K>(image, threshold, cl.has("dark")));
    DS::Progress_bar_visitor progress(std::cerr, "t-snake");
    const DS::Topology_adaptive_snake_status status = snake.run(std::ref(progress));
    const double seconds = timer.seconds();
    const std::vector<std::vector<Point> > contours = snake.contours();

    ds_example::write_closed_polylines(output, contours);
    std::cerr << "wrote " << output << '\n';
    if(cl.has("picture")) {
      ds_example::write_contours_picture(cl.get("picture"), picture, contours);
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }
    ds_example::summary("threshold", threshold);
    ds_example::summary("components", status.contours);
    ds_example::summary("points", status.points);
    ds_example::summary("iterations", status.steps);
    ds_example::summary("reparameterizations", status.reparameterizations);
    ds_example::summary("topology_changes", status.topology_changes);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "tsnake_2: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
