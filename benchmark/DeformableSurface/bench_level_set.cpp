// Level-set segmentation: the package's geodesic active contour (DS::Level_set_2/3 with
// DS::Weighted_minimal_surface_speed) against ITK's GeodesicActiveContourLevelSetImageFilter and
// scikit-image's morphological_geodesic_active_contour, on the same synthetic images, the same
// edge-stopping field g, the same seed and the same weights: time per iteration, time to
// convergence, and the agreement of the segmented regions, in one table.
//
//   bench_level_set [--cases a,b,...] [--iterations N] [--sigma S] [--lambda L] [--balloon V]
//                   [--repeat N] [--csv FILE] [--export DIR] [--peers DIR]
//
// --export DIR writes, for each case, the field g the package computes as DIR/<case>.g.f64 (raw
// float64, x-fastest) and one line "<case> <dims> <center> <radius> <seed radius>" per case in
// DIR/cases.txt, and exits: the peers read them (scripts/bench_level_set.sh), so that every method
// segments the same g. --peers DIR adds the rows of DIR/<case>.<method>.summary (key=value lines
// printed by a peer) with the mask DIR/<case>.<method>.mask (raw uint8, 1 inside, x-fastest).
// Without --peers the table holds the package's rows only.
//
// Cases (world units = voxels: spacing 1, origin 0; the image is an anti-aliased indicator,
// I = clamp(0.5 - (|x - c| - R), 0, 1), and the true region is the samples with |x - c| < R):
//   disk         a disk of radius 60 in a 256^2 image, centered; seed a disk of radius 5 at c
//   ball         a ball of radius 38 in a 128^3 image, centered; seed a ball of radius 5 at c
//   ball_padded  the same ball at the same place in a 256^3 image (the ball fills one octant): the
//                same segmentation on 8 times the voxels, to see whether a step costs with the
//                front or with the grid
//
// g = 1 / (1 + |grad(G_sigma * I)|^2 / lambda^2) (Image_field::edge_stopping), the speed
// F = g (v + H) - grad g . n with the balloon v. Figures, per method:
//   iterations          steps of the run to convergence
//   ms_per_iteration    the mean step of a run of --iterations steps from the seed
//   ms_per_it_converge  the mean step of the run to convergence (the front is larger on average)
//   setup_s             what the run to convergence spends before its first step (the package:
//                       the level set's construction and initialize_from_spheres; ITK: the
//                       initial level set, the speed and advection images and the sparse field)
//   total_s             setup_s plus the steps to convergence (g itself is an input: not counted)
//   dice_vs_truth       2 |A n T| / (|A| + |T|) of the segmented samples A (phi < 0) and the true T
//   dice_vs_itk         the same against ITK's region of the same case
// The package's convergence is its own default (RMS change of phi at the front under 1e-3 cells
// per step for 10 steps); each peer's is its own (see scripts/bench_level_set.sh).
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/level_set.h>
#include <DeformableSurface/speed_functions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace fs = std::filesystem;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

constexpr double no_value = std::numeric_limits<double>::quiet_NaN();
using Mask = std::vector<std::uint8_t>;

struct Case
{
  std::string name;
  int dimension;                   // 2 or 3
  std::array<std::size_t, 3> dims; // dims[2] = 1 in 2D
  std::array<double, 3> center;
  double radius, seed_radius;

  std::size_t size() const { return dims[0] * dims[1] * dims[2]; }
  // calls f(linear index, squared distance to the center) for every sample, x-fastest
  template <class F>
  void for_each_sample(const F& f) const
  {
    std::size_t l = 0;
    for(std::size_t k = 0; k < dims[2]; ++k)
      for(std::size_t j = 0; j < dims[1]; ++j)
        for(std::size_t i = 0; i < dims[0]; ++i, ++l) {
          const double x = double(i) - center[0], y = double(j) - center[1];
          const double z = dimension == 3 ? double(k) - center[2] : 0.0;
          f(l, x * x + y * y + z * z);
        }
  }
  std::vector<double> image() const
  {
    std::vector<double> v(size());
    for_each_sample([&](std::size_t l, double d2) { v[l] = std::clamp(0.5 - (std::sqrt(d2) - radius), 0.0, 1.0); });
    return v;
  }
  Mask truth() const
  {
    Mask m(size());
    for_each_sample([&](std::size_t l, double d2) { m[l] = d2 < radius * radius; });
    return m;
  }
};

std::vector<Case> all_cases()
{
  return {{"disk", 2, {256, 256, 1}, {127.5, 127.5, 0}, 60, 5},
          {"ball", 3, {128, 128, 128}, {63.5, 63.5, 63.5}, 38, 5},
          {"ball_padded", 3, {256, 256, 256}, {63.5, 63.5, 63.5}, 38, 5}};
}

struct Settings
{
  unsigned iterations; // of the timing run
  double sigma, lambda, balloon;
  unsigned repeat;
};

// One row of the table.
struct Result
{
  std::string method;
  std::size_t iterations = 0;
  double seconds_per_iteration = no_value, seconds_per_iteration_converge = no_value, setup_seconds = no_value, total_seconds = no_value;
  std::string converged = "-";
  Mask mask;
  std::string notes;
};

double dice(const Mask& a, const Mask& b)
{
  if(a.size() != b.size())
    return no_value;
  std::size_t both = 0, na = 0, nb = 0;
  for(std::size_t l = 0; l < a.size(); ++l) {
    na += a[l] != 0;
    nb += b[l] != 0;
    both += (a[l] != 0) && (b[l] != 0);
  }
  return na + nb > 0 ? 2.0 * double(both) / double(na + nb) : no_value;
}

// The image, level set and seed types of dimension D.
template <int D>
struct Types;
template <>
struct Types<2>
{
  using Image = DS::Image_field_2<K>;
  using Speed = DS::Weighted_minimal_surface_speed<Image>;
  using Level_set = DS::Level_set_2<K, Speed>;
  static Image image(const Case& c, std::vector<double> v)
  {
    return Image({c.dims[0], c.dims[1]}, {1, 1}, K::Point_2(0, 0), std::move(v));
  }
  static const std::vector<double>& samples(const Image& g) { return g.pixels(); }
  static void seed(Level_set& ls, const Case& c)
  {
    ls.initialize_from_circles(
      std::vector<K::Circle_2>{K::Circle_2(K::Point_2(c.center[0], c.center[1]), c.seed_radius * c.seed_radius)});
  }
};
template <>
struct Types<3>
{
  using Image = DS::Image_field_3<K>;
  using Speed = DS::Weighted_minimal_surface_speed<Image>;
  using Level_set = DS::Level_set_3<K, Speed>;
  static Image image(const Case& c, std::vector<double> v)
  {
    return Image(c.dims, {1, 1, 1}, K::Point_3(0, 0, 0), std::move(v));
  }
  static const std::vector<double>& samples(const Image& g) { return g.voxels(); }
  static void seed(Level_set& ls, const Case& c)
  {
    ls.initialize_from_spheres(std::vector<K::Sphere_3>{
      K::Sphere_3(K::Point_3(c.center[0], c.center[1], c.center[2]), c.seed_radius * c.seed_radius)});
  }
};

template <int D>
typename Types<D>::Image edge_stopping(const Case& c, const Settings& s)
{
  return Types<D>::image(c, c.image()).edge_stopping(s.sigma, s.lambda);
}

// The package: a run of `s.iterations` steps for the time per step, then a run to convergence
// from scratch (construction, seed, steps) for the total; the best of `s.repeat` of each.
template <int D>
Result run_package(const Case& c, const Settings& s)
{
  using T = Types<D>;
  const typename T::Image g = edge_stopping<D>(c, s);
  Result r;
  r.method = "ds_level_set";
  for(unsigned round = 0; round < s.repeat; ++round) {
    {
      typename T::Speed speed(s.balloon, g); // (the copy of g outside the timing: g is the input)
      typename T::Level_set ls(g, std::move(speed), CGAL::parameters::number_of_iterations(s.iterations));
      T::seed(ls, c);
      const DS::Level_set_status st = ls.run();
      const double per_iteration = st.seconds / double(std::max<std::size_t>(st.iterations, 1));
      if(!(per_iteration >= r.seconds_per_iteration)) // (NaN the first time)
        r.seconds_per_iteration = per_iteration;
    }
    typename T::Speed speed(s.balloon, g);
    const double t0 = ds_bench::now_seconds();
    typename T::Level_set ls(g, std::move(speed), CGAL::parameters::number_of_iterations(0));
    T::seed(ls, c);
    const DS::Level_set_status st = ls.run();
    const double total = ds_bench::now_seconds() - t0;
    if(!(total >= r.total_seconds)) { // (NaN the first time)
      r.total_seconds = total;
      r.setup_seconds = total - st.seconds;
      r.iterations = st.iterations;
      r.seconds_per_iteration_converge = st.seconds / double(std::max<std::size_t>(st.iterations, 1));
      r.converged = st.converged ? "yes" : "no";
      r.mask.resize(c.size());
      const std::vector<double>& phi = ls.values();
      std::size_t inside = 0;
      for(std::size_t l = 0; l < phi.size(); ++l)
        inside += r.mask[l] = phi[l] < 0;
      r.notes = "reinitializations=" + std::to_string(st.reinitializations) + " band=" + std::to_string(st.band_size) +
                " region_voxels=" + std::to_string(inside) + (st.vanished ? " vanished" : "");
    }
  }
  return r;
}

// --- peers ---------------------------------------------------------------------------------

// DIR/<case>.<method>.summary with DIR/<case>.<method>.mask, sorted by method.
std::vector<Result> load_peers(const std::string& dir, const Case& c)
{
  std::vector<Result> results;
  if(!fs::is_directory(dir))
    throw std::runtime_error("--peers: '" + dir + "' is not a directory");
  std::vector<fs::path> files;
  for(const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if(entry.path().extension() == ".summary" && f.rfind(c.name + ".", 0) == 0)
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for(const fs::path& f : files) {
    Result r;
    r.method = f.stem().string().substr(c.name.size() + 1);
    const auto kv = ds_bench::read_summary(f.string());
    r.iterations = std::size_t(std::max(0.0, ds_bench::summary_number(kv, "iterations")));
    r.seconds_per_iteration = ds_bench::summary_number(kv, "seconds_per_iteration");
    r.seconds_per_iteration_converge = ds_bench::summary_number(kv, "seconds_per_iteration_converge");
    r.setup_seconds = ds_bench::summary_number(kv, "setup_seconds");
    r.total_seconds = ds_bench::summary_number(kv, "total_seconds");
    if(kv.count("converged"))
      r.converged = kv.at("converged");
    if(kv.count("notes"))
      r.notes = kv.at("notes");
    fs::path mask_path = f;
    mask_path.replace_extension(".mask");
    std::ifstream in(mask_path, std::ios::binary);
    Mask m(c.size());
    if(!in.read(reinterpret_cast<char*>(m.data()), std::streamsize(m.size())))
      r.notes += (r.notes.empty() ? "" : " ") + std::string("no_mask");
    else
      r.mask = std::move(m);
    results.push_back(std::move(r));
  }
  return results;
}

void export_case(const Case& c, const Settings& s, const std::string& dir)
{
  const std::vector<double> g =
    c.dimension == 2 ? Types<2>::samples(edge_stopping<2>(c, s)) : Types<3>::samples(edge_stopping<3>(c, s));
  const std::string path = dir + "/" + c.name + ".g.f64";
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(g.data()), std::streamsize(g.size() * sizeof(double)));
  if(!out)
    throw std::runtime_error("cannot write '" + path + "'");
  std::cerr << "wrote " << path << "\n";
}

std::string joined(const double* v, int n)
{
  std::ostringstream os;
  os.precision(17);
  for(int a = 0; a < n; ++a)
    os << (a ? "," : "") << v[a];
  return os.str();
}

std::string cell(double v, int digits) { return std::isfinite(v) ? ds_bench::fixed(v, digits) : std::string("-"); }

} // namespace

int main(int argc, char** argv)
{
  const std::string all_names = "disk,ball,ball_padded";
  ds_example::Command_line cl(
    "bench_level_set", "[options]",
    {{"cases", "LIST", "comma-separated cases among " + all_names, all_names},
     {"iterations", "N", "steps of the timing run", "50"},
     {"sigma", "S", "the Gaussian of g, in voxels", "1"},
     {"lambda", "L", "the gradient scale of g", "0.05"},
     {"balloon", "V", "the balloon velocity v", "1"},
     {"repeat", "N", "runs of the package; the fastest is reported", "1"},
     {"csv", "FILE", "write the table as CSV", ""},
     {"export", "DIR", "write g and the cases for the peers into DIR and exit", ""},
     {"peers", "DIR", "add the peers' rows from DIR/<case>.<method>.summary|.mask", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    if(cl.number_of_positionals() > 0)
      throw std::invalid_argument("unexpected argument '" + cl.positional(0, "") + "' (see --help)");
    Settings s{cl.get_as<unsigned>("iterations"), cl.get_as<double>("sigma"), cl.get_as<double>("lambda"),
               cl.get_as<double>("balloon"), cl.get_as<unsigned>("repeat")};
    if(s.iterations == 0 || s.repeat == 0)
      throw std::invalid_argument("--iterations and --repeat must be positive");

    std::vector<Case> cases;
    const std::vector<Case> known = all_cases();
    for(const std::string& name : ds_bench::split(cl.get("cases"), ',')) {
      const auto it = std::find_if(known.begin(), known.end(), [&](const Case& c) { return c.name == name; });
      if(it == known.end())
        throw std::invalid_argument("unknown case '" + name + "' (known: " + all_names + ")");
      cases.push_back(*it);
    }

    if(!cl.get("export").empty()) {
      const std::string dir = cl.get("export");
      fs::create_directories(dir);
      std::ofstream list(dir + "/cases.txt");
      for(const Case& c : cases) {
        export_case(c, s, dir);
        const double dims[3] = {double(c.dims[0]), double(c.dims[1]), double(c.dims[2])};
        list << c.name << ' ' << joined(dims, c.dimension) << ' ' << joined(c.center.data(), c.dimension) << ' '
             << c.radius << ' ' << c.seed_radius << '\n';
      }
      if(!list)
        throw std::runtime_error("cannot write '" + dir + "/cases.txt'");
      return EXIT_SUCCESS;
    }

    ds_bench::Table table({"case", "method", "iterations", "ms_per_iteration", "ms_per_it_converge", "setup_s",
                           "total_s", "converged", "dice_vs_truth", "dice_vs_itk", "notes"});
    // ms per iteration by case and method, for the padded / unpadded ratios
    std::map<std::string, std::map<std::string, std::pair<double, double> > > per_iteration;
    for(const Case& c : cases) {
      std::cerr << "case " << c.name << "\n";
      std::vector<Result> results;
      results.push_back(c.dimension == 2 ? run_package<2>(c, s) : run_package<3>(c, s));
      if(!cl.get("peers").empty())
        for(Result& r : load_peers(cl.get("peers"), c))
          results.push_back(std::move(r));
      const Mask truth = c.truth();
      const Result* itk = nullptr;
      for(const Result& r : results)
        if(r.method == "itk_gac" && !r.mask.empty())
          itk = &r;
      for(const Result& r : results) {
        std::cerr << "  " << r.method << ": " << r.iterations << " iterations, " << cell(r.total_seconds, 3) << " s\n";
        table.add(c.name, r.method, r.iterations, cell(1e3 * r.seconds_per_iteration, 2),
                  cell(1e3 * r.seconds_per_iteration_converge, 2), cell(r.setup_seconds, 3), cell(r.total_seconds, 3),
                  r.converged, cell(r.mask.empty() ? no_value : dice(r.mask, truth), 4),
                  cell(itk && !r.mask.empty() ? dice(r.mask, itk->mask) : no_value, 4), r.notes.empty() ? "-" : r.notes);
        per_iteration[r.method][c.name] = {r.seconds_per_iteration, r.seconds_per_iteration_converge};
      }
    }
    std::ostringstream title;
    title << "GAC segmentation, sigma=" << s.sigma << " lambda=" << s.lambda << " v=" << s.balloon
          << " (ms_per_iteration over the first " << s.iterations << " steps)";
    table.print(std::cout, title.str());

    // does a step cost with the front or with the grid? (same ball, 8x the voxels)
    ds_bench::Table ratio({"method", "ms_per_iteration_ratio", "ms_per_it_converge_ratio"});
    bool any_ratio = false;
    for(const auto& [method, by_case] : per_iteration)
      if(by_case.count("ball") && by_case.count("ball_padded")) {
        const auto &a = by_case.at("ball"), &b = by_case.at("ball_padded");
        ratio.add(method, cell(b.first / a.first, 3), cell(b.second / a.second, 3));
        any_ratio = true;
      }
    if(any_ratio)
      ratio.print(std::cout, "ball_padded (256^3) / ball (128^3), time per iteration");
    std::cout << std::flush;
    table.write_csv_if_asked(cl.get("csv"));
  } catch(const std::exception& e) {
    std::cerr << "bench_level_set: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
