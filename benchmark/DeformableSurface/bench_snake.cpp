// Snakes: the package's Active_contour_2 against scikit-image's active_contour, the same snake on
// the same images: the same initial contour of 400 points, alpha, beta, gamma, w_edge, sigma, and
// 2500 iterations with no early stop (convergence 0 on both sides), a point moving at most one
// pixel per step. Time (the Gaussian blur included on both sides) and the mean distance between
// the two results, in one table.
//
//   bench_snake [--cases a,b,...] [--repeat N] [--csv FILE] [--export DIR] [--peers DIR]
//
// --export DIR writes, for each case, the image scaled to [0, 1] as DIR/<case>.f64 (raw float64,
// x-fastest) and one line "<case> <nx>,<ny> <cx>,<cy>,<r> <points> <alpha> <beta> <gamma> <w_edge>
// <sigma> <iterations>" per case in DIR/cases.txt, and exits: scikit-image's peer reads them
// (scripts/bench_snake.sh). --peers DIR adds the rows of DIR/<case>.<method>.summary (key=value
// lines, seconds= and blur_seconds=) with the contour DIR/<case>.<method>.txt ("x y" per line).
//
// Cases (pixel (x, y) = (column, row), spacing 1):
//   disc       a disc of radius 60 about (128, 128) in a 256^2 image (anti-aliased indicator
//              clamp(0.5 - (|x - c| - 60), 0, 1)); the initial circle of radius 80 about the centre.
//              The true edge is the circle of radius 60: max_edge_error and mean_edge_error are the
//              largest and the mean | |x - c| - 60 | over the points of a result.
//   astronaut  scikit-image's astronaut (luma), the circle (220, 100, 100) of scikit-image's
//              active_contour example about her face
//   camera     scikit-image's cameraman, a circle (256, 230, 180) about him
// Weights (scikit-image's example): alpha 0.015, beta 10, gamma 0.001, w_edge 1, sigma 3.
//
// The edge functional is the gradient magnitude on both sides (scikit-image's is its Sobel filter,
// whose magnitude is sqrt(2) times the gradient's: the package's w_edge is sqrt(2) times the peer's,
// so both snakes feel the same force). Rows:
//   package           Active_contour_2 with its default oscillation damping
//   package_undamped  the same with oscillation_damping(false): scikit-image's scheme
//   skimage           gaussian() + active_contour() (Debian's python3-skimage, /usr/bin/python3)
// speedup_vs_skimage is the peer's seconds over the row's; mean_distance_to_skimage the mean, over
// the points of the row's result, of their distance to the peer's closed polyline.
#include "../../examples/DeformableSurface/example_images.h"
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/image_field_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace DS = CGAL::Deformable_surface;
namespace fs = std::filesystem;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Image = DS::Image_field_2<K>;
constexpr double no_value = std::numeric_limits<double>::quiet_NaN();

struct Case
{
  std::string name;
  std::size_t nx = 0, ny = 0;
  std::vector<double> unit; // [0, 1], x-fastest
  double cx = 0, cy = 0, r = 0;
  double true_radius = 0; // > 0: the disc's edge
  std::size_t points = 400;
  double alpha = 0.015, beta = 10, gamma = 0.001, w_edge = 1, sigma = 3;
  unsigned iterations = 2500;

  std::vector<Point> initial() const
  {
    std::vector<Point> c;
    for(std::size_t k = 0; k < points; ++k) {
      const double t = 2 * CGAL_PI * double(k) / double(points);
      c.emplace_back(cx + r * std::cos(t), cy + r * std::sin(t));
    }
    return c;
  }
};

Case picture_case(const std::string& name, double cx, double cy, double r)
{
  const ds_example::Gray_image im = ds_example::read_gray_image(ds_example::default_data("images/" + name + ".png"));
  Case c;
  c.name = name;
  c.nx = im.width;
  c.ny = im.height;
  for(double v : im.pixels)
    c.unit.push_back(v / 255);
  c.cx = cx, c.cy = cy, c.r = r;
  return c;
}

Case make_case(const std::string& name)
{
  if(name == "disc") {
    Case c;
    c.name = name;
    c.nx = c.ny = 256;
    for(std::size_t j = 0; j < c.ny; ++j)
      for(std::size_t i = 0; i < c.nx; ++i)
        c.unit.push_back(std::clamp(0.5 - (std::hypot(double(i) - 128, double(j) - 128) - 60), 0., 1.));
    c.cx = c.cy = 128, c.r = 80, c.true_radius = 60;
    return c;
  }
  if(name == "astronaut")
    return picture_case(name, 220, 100, 100);
  if(name == "camera")
    return picture_case(name, 256, 230, 180);
  throw std::invalid_argument("unknown case '" + name + "' (known: disc, astronaut, camera)");
}

struct Result
{
  std::string method;
  std::vector<Point> contour;
  double seconds = no_value, blur_seconds = no_value;
  std::size_t iterations = 0;
};

// the fastest of `repeat` runs: blur + image energy + snake
Result run_package(const Case& c, bool damping, unsigned repeat)
{
  Result best;
  best.method = damping ? "package" : "package_undamped";
  for(unsigned k = 0; k < repeat; ++k) {
    const double t0 = ds_bench::now_seconds();
    const Image image({c.nx, c.ny}, {1, 1}, Point(0, 0), c.unit);
    const Image potential = DS::snake_image_potential(
      image, DS::parameters::edge_functional(DS::Edge_functional::GRADIENT_MAGNITUDE,
                                             DS::parameters::smoothing_sigma(c.sigma, DS::parameters::edge_weight(std::sqrt(2.) * c.w_edge))));
    const double t1 = ds_bench::now_seconds();
    DS::Active_contour_2<K> snake(
      c.initial(), potential,
      DS::parameters::oscillation_damping(
        damping,
        DS::parameters::maximum_move(
          1., DS::parameters::convergence_tolerance(
                0., DS::parameters::viscosity(c.gamma, DS::parameters::rigidity_weight(c.beta, DS::parameters::tension_weight(c.alpha))))))
        .number_of_iterations(c.iterations));
    const DS::Active_contour_status s = snake.run();
    const double t2 = ds_bench::now_seconds();
    if(k == 0 || t2 - t0 < best.seconds) {
      best.seconds = t2 - t0;
      best.blur_seconds = t1 - t0;
      best.contour = snake.points();
      best.iterations = s.steps;
    }
  }
  return best;
}

std::vector<Result> load_peers(const std::string& dir, const Case& c)
{
  std::vector<Result> results;
  if(!fs::is_directory(dir))
    throw std::runtime_error("--peers: '" + dir + "' is not a directory");
  for(const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if(entry.path().extension() != ".summary" || f.rfind(c.name + ".", 0) != 0)
      continue;
    Result r;
    r.method = entry.path().stem().string().substr(c.name.size() + 1);
    const auto kv = ds_bench::read_summary(entry.path().string());
    r.seconds = ds_bench::summary_number(kv, "seconds");
    r.blur_seconds = ds_bench::summary_number(kv, "blur_seconds");
    r.iterations = std::size_t(std::max(0., ds_bench::summary_number(kv, "iterations")));
    fs::path txt = entry.path();
    txt.replace_extension(".txt");
    std::ifstream in(txt);
    double x, y;
    while(in >> x >> y)
      r.contour.emplace_back(x, y);
    results.push_back(std::move(r));
  }
  std::sort(results.begin(), results.end(), [](const Result& a, const Result& b) { return a.method < b.method; });
  return results;
}

// the mean distance of the points of a to the closed polyline b
double mean_distance(const std::vector<Point>& a, const std::vector<Point>& b)
{
  if(a.empty() || b.size() < 2)
    return no_value;
  double sum = 0;
  for(const Point& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t s = 0; s < b.size(); ++s)
      best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(p, K::Segment_2(b[s], b[(s + 1) % b.size()]))));
    sum += std::sqrt(best);
  }
  return sum / double(a.size());
}

std::string cell(double v, int digits) { return std::isfinite(v) ? ds_bench::fixed(v, digits) : std::string("-"); }

} // namespace

int main(int argc, char** argv)
{
  const std::string all_names = "disc,astronaut,camera";
  ds_example::Command_line cl(
    "bench_snake", "[options]",
    {{"cases", "LIST", "comma-separated cases among " + all_names, all_names},
     {"repeat", "N", "runs of the package; the fastest is reported", "3"},
     {"csv", "FILE", "write the table as CSV", ""},
     {"export", "DIR", "write the images and the cases for the peer into DIR and exit", ""},
     {"peers", "DIR", "add the peers' rows from DIR/<case>.<method>.summary|.txt", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    if(cl.number_of_positionals() > 0)
      throw std::invalid_argument("unexpected argument '" + cl.positional(0, "") + "' (see --help)");
    const unsigned repeat = cl.get_as<unsigned>("repeat");
    if(repeat == 0)
      throw std::invalid_argument("--repeat must be positive");
    std::vector<Case> cases;
    for(const std::string& name : ds_bench::split(cl.get("cases"), ','))
      cases.push_back(make_case(name));

    if(!cl.get("export").empty()) {
      const std::string dir = cl.get("export");
      fs::create_directories(dir);
      std::ofstream list(dir + "/cases.txt");
      list << std::setprecision(17);
      for(const Case& c : cases) {
        std::ofstream raw(dir + "/" + c.name + ".f64", std::ios::binary);
        raw.write(reinterpret_cast<const char*>(c.unit.data()), std::streamsize(c.unit.size() * sizeof(double)));
        if(!raw)
          throw std::runtime_error("cannot write '" + dir + "/" + c.name + ".f64'");
        list << c.name << ' ' << c.nx << ',' << c.ny << ' ' << c.cx << ',' << c.cy << ',' << c.r << ' ' << c.points << ' '
             << c.alpha << ' ' << c.beta << ' ' << c.gamma << ' ' << c.w_edge << ' ' << c.sigma << ' ' << c.iterations
             << '\n';
      }
      if(!list)
        throw std::runtime_error("cannot write '" + dir + "/cases.txt'");
      return EXIT_SUCCESS;
    }

    ds_bench::Table table({"case", "method", "points", "iterations", "seconds", "blur_seconds", "speedup_vs_skimage",
                           "mean_distance_to_skimage", "max_edge_error", "mean_edge_error"});
    for(const Case& c : cases) {
      std::cerr << "case " << c.name << "\n";
      std::vector<Result> results{run_package(c, true, repeat), run_package(c, false, repeat)};
      if(!cl.get("peers").empty())
        for(Result& r : load_peers(cl.get("peers"), c))
          results.push_back(std::move(r));
      const Result* peer = nullptr;
      for(const Result& r : results)
        if(r.method == "skimage" && !r.contour.empty())
          peer = &r;
      for(const Result& r : results) {
        double worst = no_value, mean = no_value;
        if(c.true_radius > 0 && !r.contour.empty()) {
          worst = 0, mean = 0;
          for(const Point& p : r.contour) {
            const double e = std::abs(std::hypot(CGAL::to_double(p.x()) - c.cx, CGAL::to_double(p.y()) - c.cy) - c.true_radius);
            worst = (std::max)(worst, e);
            mean += e / double(r.contour.size());
          }
        }
        std::cerr << "  " << r.method << ": " << cell(r.seconds, 3) << " s\n";
        table.add(c.name, r.method, r.contour.size(), r.iterations, cell(r.seconds, 4), cell(r.blur_seconds, 4),
                  cell(peer ? peer->seconds / r.seconds : no_value, 1),
                  cell(peer && &r != peer ? mean_distance(r.contour, peer->contour) : no_value, 3), cell(worst, 3),
                  cell(mean, 3));
      }
    }
    table.print(std::cout, "Snake, 400 points, alpha=0.015 beta=10 gamma=0.001 w_edge=1 sigma=3, 2500 iterations (no early stop)");
    std::cout << std::flush;
    table.write_csv_if_asked(cl.get("csv"));
  } catch(const std::exception& e) {
    std::cerr << "bench_snake: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
