// ITK's peer of bench_level_set: GeodesicActiveContourLevelSetImageFilter (sparse field) on the
// edge-stopping field g that bench_level_set --export wrote, from a seed ball, with the weights of
// the package's F = g (v + H) - grad g . n. Prints key=value lines and writes the segmented region
// (output < 0) as raw uint8, x-fastest.
//
//   itk_gac --g FILE --dims NX,NY[,NZ] --center X,Y[,Z] --radius R --seed-radius R0
//           [--iterations N] [--max-rms E] [--stationary-steps S] [--max-iterations M]
//           [--propagation V] [--curvature C] [--advection A] [--repeat R] [--mask FILE]
//
// Two runs: N steps from the seed for the time per step (MaximumRMSError 0: exactly N), then a run
// to convergence for the total: until ITK's RMS change of the active layer falls under E
// (MaximumRMSError), or the region (output < 0) has not changed for S steps (checked every 10
// steps, timed with them), at most M steps. The second test is what stops it: once the front has
// stopped, the sparse field's layers keep jittering and the RMS change stays near 0.02 (3D) to 0.05
// (2D), against 0.2 while the front moves, so no E both holds off until the front has settled and
// is ever reached (at E = 0.05 ITK stops ~0.3 voxel short of the region it settles in).
// --repeat R: each run R times, the fastest kept (one run's time varies on a shared machine).
// The image has spacing 1 and origin 0; --radius is the true region's (|x - c| < R), for dice=.
//
// Like with like:
// - g is the package's, read from the file, so ITK's feature image is the same field; DerivativeSigma
//   is 0 so that its advection -grad g is the central differences of g (ITK's default is a Gaussian
//   derivative of sigma 1 on top of g's own smoothing), as the package's.
// - Signs: ITK's update is d phi/dt = C k |grad phi| - V g |grad phi| - A (-grad g) . grad phi with phi
//   negative inside: a positive PropagationScaling expands the front (checked: the region grows
//   from the seed to the ball), as the package's v > 0.
// - ITK's curvature k = div(grad phi / |grad phi|) is the sum of the principal curvatures (2/r on a
//   sphere), the package's H their mean in 3D (k in 2D): the default CurvatureScaling is 1/2 in 3D
//   and 1 in 2D, so that both weigh the same curvature term.
// - The initial level set is the signed distance |x - c| - R0 of the seed ball, computed here (in
//   setup_seconds).
#include <itkGeodesicActiveContourLevelSetImageFilter.h>
#include <itkImage.h>
#include <itkImageRegionIteratorWithIndex.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<double> numbers(const std::string& s)
{
  std::vector<double> v;
  std::istringstream is(s);
  std::string part;
  while(std::getline(is, part, ','))
    v.push_back(std::stod(part));
  return v;
}

struct Options
{
  std::string g_path, mask_path;
  std::vector<double> dims, center;
  double radius = 0, seed_radius = 0;
  unsigned iterations = 50, max_iterations = 10000;
  unsigned stationary_steps = 50, repeat = 1;
  double max_rms = 0.002, propagation = 1, curvature = -1 /* by dimension */, advection = 1;
};

// One run's figures: the steps done and the times of the first and last IterationEvent.
struct Run
{
  unsigned iterations = 0;
  bool stationary = false;
  double start = 0, first_step = 0, last_step = 0, end = 0, rms_change = 0;
  std::vector<std::uint8_t> mask;
};

// A fingerprint of the region output < 0: its size and the sum of its indices.
template <class Image>
std::pair<std::size_t, std::size_t> region_key(const Image* phi)
{
  const std::size_t n = phi->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* v = phi->GetBufferPointer();
  std::size_t count = 0, sum = 0;
  for(std::size_t l = 0; l < n; ++l)
    if(v[l] < 0) {
      ++count;
      sum += l;
    }
  return {count, sum};
}

// `until_stationary`: also stop once the region is stationary for `o.stationary_steps` steps.
template <unsigned D>
Run run_gac(const Options& o, const typename itk::Image<float, D>::Pointer& g, unsigned iterations, double max_rms,
            bool until_stationary)
{
  using Image = itk::Image<float, D>;
  using Filter = itk::GeodesicActiveContourLevelSetImageFilter<Image, Image>;
  Run run;
  run.start = now_seconds();

  // the signed distance of the seed ball
  auto phi0 = Image::New();
  phi0->CopyInformation(g);
  phi0->SetRegions(g->GetLargestPossibleRegion());
  phi0->Allocate();
  for(itk::ImageRegionIteratorWithIndex<Image> it(phi0, phi0->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it) {
    double d2 = 0;
    for(unsigned a = 0; a < D; ++a)
      d2 += (double(it.GetIndex()[a]) - o.center[a]) * (double(it.GetIndex()[a]) - o.center[a]);
    it.Set(float(std::sqrt(d2) - o.seed_radius));
  }

  auto filter = Filter::New();
  filter->SetInput(phi0);
  filter->SetFeatureImage(g);
  filter->SetPropagationScaling(o.propagation);
  filter->SetCurvatureScaling(o.curvature >= 0 ? o.curvature : (D == 3 ? 0.5 : 1.0));
  filter->SetAdvectionScaling(o.advection);
  filter->SetDerivativeSigma(0);
  filter->SetMaximumRMSError(max_rms);
  filter->SetNumberOfIterations(iterations);
  constexpr unsigned check_every = 10;
  std::pair<std::size_t, std::size_t> last_key;
  unsigned unchanged_steps = 0;
  filter->AddObserver(itk::IterationEvent(), [&](const itk::EventObject&) {
    const auto done = unsigned(filter->GetElapsedIterations());
    if(until_stationary && done % check_every == 0) {
      // (the sparse field keeps the sign of phi right on the whole output during the run)
      const auto key = region_key(filter->GetOutput());
      unchanged_steps = key == last_key ? unchanged_steps + check_every : 0;
      last_key = key;
      if(unchanged_steps >= o.stationary_steps) {
        run.stationary = true;
        filter->SetNumberOfIterations(done); // Halt() stops the loop before the next step
      }
    }
    const double t = now_seconds();
    if(done <= 1)
      run.first_step = t;
    run.last_step = t;
  });
  filter->Update();
  run.end = now_seconds();
  run.iterations = unsigned(filter->GetElapsedIterations());
  run.rms_change = filter->GetRMSChange();

  const Image* out = filter->GetOutput();
  const std::size_t n = out->GetLargestPossibleRegion().GetNumberOfPixels();
  run.mask.resize(n);
  const float* phi = out->GetBufferPointer();
  for(std::size_t l = 0; l < n; ++l)
    run.mask[l] = phi[l] < 0;
  return run;
}

template <unsigned D>
int run(const Options& o)
{
  using Image = itk::Image<float, D>;
  typename Image::SizeType size;
  std::size_t n = 1;
  for(unsigned a = 0; a < D; ++a) {
    size[a] = itk::SizeValueType(o.dims[a]);
    n *= size[a];
  }
  // g, the input (not timed)
  std::vector<double> values(n);
  std::ifstream in(o.g_path, std::ios::binary);
  if(!in.read(reinterpret_cast<char*>(values.data()), std::streamsize(n * sizeof(double))))
    throw std::runtime_error("cannot read " + std::to_string(n) + " doubles from '" + o.g_path + "'");
  auto g = Image::New();
  g->SetRegions(typename Image::RegionType(size));
  g->Allocate();
  std::copy(values.begin(), values.end(), g->GetBufferPointer()); // ITK's buffer is x-fastest too

  const auto per_step = [](const Run& r) {
    return r.iterations > 1 ? (r.last_step - r.first_step) / double(r.iterations - 1) : r.end - r.start;
  };
  Run timing = run_gac<D>(o, g, o.iterations, 0.0, false);
  Run full = run_gac<D>(o, g, o.max_iterations, o.max_rms, true);
  for(unsigned i = 1; i < o.repeat; ++i) {
    Run t = run_gac<D>(o, g, o.iterations, 0.0, false);
    if(per_step(t) < per_step(timing))
      timing = std::move(t);
    Run f = run_gac<D>(o, g, o.max_iterations, o.max_rms, true);
    if(f.end - f.start < full.end - full.start)
      full = std::move(f);
  }

  // the true region and the Dice of the segmented one
  std::size_t inside = 0, truth = 0, both = 0, seed = 0;
  for(std::size_t l = 0; l < n; ++l) {
    std::size_t rest = l;
    double d2 = 0;
    for(unsigned a = 0; a < D; ++a) {
      const double x = double(rest % size[a]) - o.center[a];
      rest /= size[a];
      d2 += x * x;
    }
    const bool t = d2 < o.radius * o.radius;
    inside += full.mask[l];
    truth += t;
    both += t && full.mask[l];
    seed += d2 < o.seed_radius * o.seed_radius;
  }
  if(!o.mask_path.empty()) {
    std::ofstream out(o.mask_path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(full.mask.data()), std::streamsize(n));
    if(!out)
      throw std::runtime_error("cannot write '" + o.mask_path + "'");
  }
  std::cout << "iterations=" << full.iterations << "\n"
            << "seconds_per_iteration=" << per_step(timing) << "\n"
            << "seconds_per_iteration_converge=" << per_step(full) << "\n"
            << "setup_seconds=" << (full.first_step - full.start) - per_step(full) << "\n"
            << "total_seconds=" << full.end - full.start << "\n"
            << "converged=" << (full.stationary ? "yes (stationary)" : full.iterations < o.max_iterations ? "yes (rms)" : "no")
            << "\n"
            << "dice=" << 2.0 * double(both) / double(inside + truth) << "\n"
            << "notes=rms_change=" << full.rms_change << " region_voxels=" << inside << "\n";
  if(inside <= seed)
    std::cerr << "itk_gac: the region did not grow from the seed: check the sign of the propagation\n";
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    Options o;
    std::map<std::string, std::string> args;
    for(int i = 1; i + 1 < argc; i += 2) {
      const std::string key = argv[i];
      if(key.rfind("--", 0) != 0)
        throw std::invalid_argument("unexpected argument '" + key + "'");
      args[key.substr(2)] = argv[i + 1];
    }
    if(argc % 2 == 0)
      throw std::invalid_argument("every option needs a value");
    for(const auto& [key, value] : args) {
      if(key == "g")
        o.g_path = value;
      else if(key == "mask")
        o.mask_path = value;
      else if(key == "dims")
        o.dims = numbers(value);
      else if(key == "center")
        o.center = numbers(value);
      else if(key == "radius")
        o.radius = std::stod(value);
      else if(key == "seed-radius")
        o.seed_radius = std::stod(value);
      else if(key == "iterations")
        o.iterations = unsigned(std::stoul(value));
      else if(key == "max-iterations")
        o.max_iterations = unsigned(std::stoul(value));
      else if(key == "repeat")
        o.repeat = unsigned(std::max(1ul, std::stoul(value)));
      else if(key == "stationary-steps")
        o.stationary_steps = unsigned(std::stoul(value));
      else if(key == "max-rms")
        o.max_rms = std::stod(value);
      else if(key == "propagation")
        o.propagation = std::stod(value);
      else if(key == "curvature")
        o.curvature = std::stod(value);
      else if(key == "advection")
        o.advection = std::stod(value);
      else
        throw std::invalid_argument("unknown option '--" + key + "'");
    }
    if(o.g_path.empty() || o.dims.size() != o.center.size() || !(o.dims.size() == 2 || o.dims.size() == 3) ||
       !(o.seed_radius > 0) || o.iterations < 2)
      throw std::invalid_argument("usage: itk_gac --g FILE --dims NX,NY[,NZ] --center X,Y[,Z] --radius R "
                                  "--seed-radius R0 [--iterations N>=2] [--max-rms E] [--stationary-steps S] [--max-iterations M] "
                                  "[--propagation V] [--curvature C] [--advection A] [--repeat R] [--mask FILE]");
    return o.dims.size() == 2 ? run<2>(o) : run<3>(o);
  } catch(const std::exception& e) {
    std::cerr << "itk_gac: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
