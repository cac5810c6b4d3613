// Probabilistic deformable models: each frame of an image sequence is fitted by maximum a
// posteriori (the fit's posterior covariance is its uncertainty), and a Kalman filter over the
// shape parameters takes the fit as its measurement.
//
//   track_shape [disc|silhouette] [--frames N] [--noise SIGMA] [--process-noise Q] [--mesh FILE]
//               [--points N] [--picture FILE]
//
// disc (default): a generated sequence of 200 x 150 images of a bright disc that translates and
// grows, with Gaussian pixel noise of SIGMA; in each frame the edge points (the largest gradient of
// the image smoothed by one pixel) along 72 rays from the
// predicted centre feed the disc model (centre, radius); its MAP fit (the sensor variance
// estimated from a first pass) and covariance update a constant-velocity Kalman filter.
// silhouette: CGAL's bunny (or --mesh FILE) rotates about its vertical axis by 3 degrees a frame
// and is projected orthographically into a binary image (pixel noise SIGMA, thresholded); a closed
// contour of N points with the snake's internal energy as its prior is fitted to the silhouette's
// border pixels and filtered with a constant-position Kalman filter.
// Per-frame lines give the estimates and their standard deviations; the summary the errors (disc)
// or the distances to the silhouette (silhouette) and the mean normalized innovation squared.
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/image_field_2.h>
#include <DeformableSurface/probabilistic_fitting.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Colour = std::array<unsigned char, 3>;

namespace {

// an RGB picture of a gray image, magnified `scale` times, to draw tracks on in pixel coordinates
struct Canvas
{
  std::size_t width, height;
  double scale;
  std::vector<unsigned char> rgb;

  Canvas(const std::vector<double>& gray, std::size_t w, std::size_t h, double s, double lo, double hi)
    : width(std::size_t(double(w) * s)), height(std::size_t(double(h) * s)), scale(s), rgb(3 * width * height)
  {
    for(std::size_t j = 0; j < height; ++j)
      for(std::size_t i = 0; i < width; ++i) {
        const double v = gray[std::size_t(double(i) / s) + w * std::size_t(double(j) / s)];
        const auto c = static_cast<unsigned char>(std::clamp(40 + 150 * (v - lo) / (hi - lo), 0., 255.));
        for(int k = 0; k < 3; ++k)
          rgb[3 * (i + width * j) + std::size_t(k)] = c;
      }
  }
  // pixel (i, j) of the image sits at the centre of its magnified square
  void segment(double x0, double y0, double x1, double y1, const Colour& c)
  {
    ds_example::draw_segment(rgb, width, height, (x0 + 0.5) * scale, (y0 + 0.5) * scale, (x1 + 0.5) * scale,
                             (y1 + 0.5) * scale, c);
  }
  void polyline(const std::vector<std::array<double, 2> >& p, bool closed, const Colour& c)
  {
    for(std::size_t k = 0; k + (closed ? 0 : 1) < p.size(); ++k)
      segment(p[k][0], p[k][1], p[(k + 1) % p.size()][0], p[(k + 1) % p.size()][1], c);
  }
  void circle(double cx, double cy, double r, const Colour& c)
  {
    std::vector<std::array<double, 2> > p;
    for(int k = 0; k < 96; ++k)
      p.push_back({cx + r * std::cos(2 * CGAL_PI * k / 96), cy + r * std::sin(2 * CGAL_PI * k / 96)});
    polyline(p, true, c);
  }
  void cross(double x, double y, double r, const Colour& c)
  {
    segment(x - r, y, x + r, y, c);
    segment(x, y - r, x, y + r, c);
  }
  void write(const std::string& path) const { ds_example::write_png(path, width, height, rgb); }
};

int track_disc(const ds_example::Command_line& cl, std::size_t frames, double noise, double q)
{
  const std::size_t w = 200, h = 150;
  // the whole track is the same whatever the number of frames
  const Eigen::Vector3d start(40, 50, 15), end(160, 95, 24);
  const Eigen::Vector3d velocity = frames > 1 ? Eigen::Vector3d((end - start) / double(frames - 1)) : Eigen::Vector3d::Zero();
  std::mt19937 rng(20260314);
  std::normal_distribution<double> pixel_noise(0, noise);
  auto render = [&](const Eigen::Vector3d& d) {
    std::vector<double> v(w * h);
    for(std::size_t j = 0; j < h; ++j)
      for(std::size_t i = 0; i < w; ++i)
        v[i + w * j] = std::clamp(d(2) - std::hypot(double(i) - d(0), double(j) - d(1)) + 0.5, 0., 1.) +
                       (noise > 0 ? pixel_noise(rng) : 0.);
    return v;
  };
  std::vector<std::vector<double> > images;
  std::vector<Eigen::Vector3d> truth;
  for(std::size_t f = 0; f < frames; ++f) {
    truth.push_back(start + double(f) * velocity);
    images.push_back(render(truth.back()));
  }
  std::cerr << "disc: " << frames << " frames of " << w << " x " << h << " pixels, pixel noise " << noise << '\n';

  ds_example::Timer timer;
  const double lo = DS::chi_square_quantile(0.025, 3), hi = DS::chi_square_quantile(0.975, 3);
  std::unique_ptr<DS::Kalman_filter> filter;
  Eigen::Vector3d guess = start + Eigen::Vector3d(3, -2, 2); // a rough first guess
  std::vector<Eigen::Vector3d> fits, filtered;
  double fit_sum = 0, fit_max = 0, filter_sum = 0, filter_max = 0, nis_sum = 0;
  std::size_t nis_count = 0, consistent = 0;
  std::printf("frame  true(x y r)            fit(x y r) +- sd                          filter(x y r) +- sd                       nis\n");
  for(std::size_t f = 0; f < frames; ++f) {
    // the sensor: the image smoothed by a Gaussian of one pixel, its gradients along rays
    const DS::Image_field_2<K> image =
      DS::Image_field_2<K>({w, h}, {1., 1.}, Point_2(0, 0), images[f]).gaussian_smoothed(1.0);
    double band = 6; // the search band around the predicted circle: 3 predicted standard deviations
    if(filter) {
      filter->predict(1);
      guess = filter->shape();
      const Eigen::Vector3d sd = filter->shape_standard_deviations();
      band = std::clamp(3 * (std::max)({sd(0), sd(1), sd(2)}) + 2, 4., 0.9 * (std::max)(guess(2), 2.));
    }
    const auto edges = DS::disc_edge_points(image, Point_2(guess(0), guess(1)), (std::max)(guess(2), 2.), band, 72);
    const DS::Disc_model_2<K> model(edges, guess);
    DS::Map_fit_parameters prm;
    prm.prior_weight = 0; // the prediction enters through the filter, not twice
    prm.sensor_noise_variance = (std::max)(1e-6, DS::map_fit(model, prm).residual_variance);
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    double nis = 0;
    if(!filter) {
      DS::Kalman_filter_parameters kp;
      kp.dynamics = DS::Kalman_dynamics::CONSTANT_VELOCITY;
      kp.process_noise = q;
      kp.initial_velocity_variance = 100; // up to 20 pixels a frame (2 sd)
      filter.reset(new DS::Kalman_filter(fit.estimate, fit.covariance, kp));
    } else {
      nis = filter->update(fit.estimate, fit.covariance);
      nis_sum += nis;
      ++nis_count;
      consistent += nis >= lo && nis <= hi ? 1 : 0;
    }
    const Eigen::Vector3d x = filter->shape(), sx = filter->shape_standard_deviations();
    const double fe = (fit.estimate.head<2>() - truth[f].head<2>()).norm(), ke = (x.head<2>() - truth[f].head<2>()).norm();
    fit_sum += fe;
    fit_max = (std::max)(fit_max, fe);
    filter_sum += ke;
    filter_max = (std::max)(filter_max, ke);
    fits.push_back(fit.estimate);
    filtered.push_back(x);
    const Eigen::VectorXd& s = fit.standard_deviations;
    std::printf("%5zu  %6.2f %6.2f %5.2f   %6.2f %6.2f %5.2f +- %5.3f %5.3f %5.3f   %6.2f %6.2f %5.2f +- %5.3f %5.3f %5.3f   %s\n",
                f, truth[f](0), truth[f](1), truth[f](2), fit.estimate(0), fit.estimate(1), fit.estimate(2), s(0), s(1), s(2), x(0),
                x(1), x(2), sx(0), sx(1), sx(2), f == 0 ? "-" : std::to_string(nis).c_str());
  }
  const double seconds = timer.seconds();

  if(cl.has("picture")) {
    // the last frame; the true track (blue), the fitted centres (red crosses), the filter's track
    // (green) with its disc every 5 frames, and its last disc (yellow)
    Canvas canvas(images.back(), w, h, 3, -0.3, 1.3);
    std::vector<std::array<double, 2> > true_track, filter_track;
    for(std::size_t f = 0; f < frames; ++f) {
      true_track.push_back({truth[f](0), truth[f](1)});
      filter_track.push_back({filtered[f](0), filtered[f](1)});
      if(f % 5 == 0 && f + 1 < frames)
        canvas.circle(filtered[f](0), filtered[f](1), filtered[f](2), {60, 160, 60});
    }
    canvas.polyline(true_track, false, {60, 90, 255});
    canvas.polyline(filter_track, false, {40, 230, 40});
    for(const Eigen::Vector3d& e : fits)
      canvas.cross(e(0), e(1), 1.0, {240, 40, 40});
    canvas.circle(filtered.back()(0), filtered.back()(1), filtered.back()(2), {255, 230, 0});
    canvas.write(cl.get("picture"));
    std::cerr << "wrote " << cl.get("picture") << '\n';
  }
  ds_example::summary("mode", "disc");
  ds_example::summary("frames", frames);
  ds_example::summary("noise", noise);
  ds_example::summary("fit_mean_error", fit_sum / double(frames));
  ds_example::summary("fit_max_error", fit_max);
  ds_example::summary("filter_mean_error", filter_sum / double(frames));
  ds_example::summary("filter_max_error", filter_max);
  ds_example::summary("filter_final_error", (filtered.back().head<2>() - truth.back().head<2>()).norm());
  ds_example::summary("filter_final_radius_error", std::abs(filtered.back()(2) - truth.back()(2)));
  ds_example::summary("mean_nis", nis_count ? nis_sum / double(nis_count) : 0.);
  ds_example::summary("nis_consistent", nis_count ? double(consistent) / double(nis_count) : 1.);
  ds_example::summary("seconds", seconds);
  return EXIT_SUCCESS;
}

// the silhouette of the mesh turned by `angle` about its vertical (y) axis, orthographic along z,
// in a w x h binary image (y up in the mesh, down in the image)
std::vector<double> silhouette(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<std::size_t, 3> >& faces,
                               double angle, std::size_t w, std::size_t h, double scale)
{
  std::vector<double> img(w * h, 0.);
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Eigen::Vector2d> p(v.size());
  for(std::size_t k = 0; k < v.size(); ++k)
    p[k] = Eigen::Vector2d(0.5 * double(w) + scale * (c * v[k].x() + s * v[k].z()), 0.5 * double(h) - scale * v[k].y());
  for(const auto& f : faces) {
    const Eigen::Vector2d &a = p[f[0]], &b = p[f[1]], &d = p[f[2]];
    const double area = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
    if(area == 0)
      continue;
    const long i0 = (std::max)(0L, long(std::floor((std::min)({a.x(), b.x(), d.x()})))),
               i1 = (std::min)(long(w) - 1, long(std::ceil((std::max)({a.x(), b.x(), d.x()}))));
    const long j0 = (std::max)(0L, long(std::floor((std::min)({a.y(), b.y(), d.y()})))),
               j1 = (std::min)(long(h) - 1, long(std::ceil((std::max)({a.y(), b.y(), d.y()}))));
    for(long j = j0; j <= j1; ++j)
      for(long i = i0; i <= i1; ++i) {
        const Eigen::Vector2d x{double(i), double(j)};
        auto edge = [&](const Eigen::Vector2d& e0, const Eigen::Vector2d& e1) {
          return ((e1 - e0).x() * (x - e0).y() - (e1 - e0).y() * (x - e0).x()) / area;
        };
        if(edge(a, b) >= 0 && edge(b, d) >= 0 && edge(d, a) >= 0)
          img[std::size_t(i) + w * std::size_t(j)] = 1;
      }
  }
  return img;
}

int track_silhouette(const ds_example::Command_line& cl, std::size_t frames, double noise, double q)
{
  const std::string path = cl.has("mesh") ? cl.get("mesh") : ds_example::default_data("meshes/bunny00.off");
  Mesh mesh;
  if(!ds_example::read_mesh(path, mesh) || num_vertices(mesh) == 0)
    throw std::runtime_error("cannot read the mesh '" + path + "'");
  const std::size_t n = cl.get_as<std::size_t>("points");
  if(n < 8)
    throw std::invalid_argument("--points must be at least 8");
  // centred on its bounding box, scaled so that its largest extent is 70% of the image
  std::vector<Eigen::Vector3d> v;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for(const auto vd : vertices(mesh)) {
    const Point_3& p = mesh.point(vd);
    v.emplace_back(p.x(), p.y(), p.z());
    lo = lo.cwiseMin(v.back());
    hi = hi.cwiseMax(v.back());
  }
  for(Eigen::Vector3d& x : v)
    x -= 0.5 * (lo + hi);
  std::vector<std::array<std::size_t, 3> > faces;
  for(const auto fd : CGAL::faces(mesh)) {
    std::vector<std::size_t> ids;
    for(const auto vd : CGAL::vertices_around_face(halfedge(fd, mesh), mesh))
      ids.push_back(std::size_t(vd));
    for(std::size_t k = 1; k + 1 < ids.size(); ++k)
      faces.push_back({ids[0], ids[k], ids[k + 1]});
  }
  const std::size_t w = 200, h = 200;
  const double scale = 0.7 * double(w) / (hi - lo).norm() * std::sqrt(2.);
  std::cerr << "silhouette: " << path << " (" << v.size() << " vertices), " << frames << " frames of " << w << " x " << h
            << " pixels, 3 degrees a frame\n";
  std::mt19937 rng(7);
  std::normal_distribution<double> pixel_noise(0, noise);
  std::vector<std::vector<double> > images;
  for(std::size_t f = 0; f < frames; ++f) {
    std::vector<double> img = silhouette(v, faces, double(f) * 3 * CGAL_PI / 180, w, h, scale);
    if(noise > 0)
      for(double& x : img)
        x = x + pixel_noise(rng) > 0.5 ? 1. : 0.;
    images.push_back(std::move(img));
  }

  ds_example::Timer timer;
  // the border pixels of the silhouette after a 3 x 3 majority filter (which removes the noise's speckles)
  auto border = [&](const std::vector<double>& raw) {
    std::vector<double> img(raw.size(), 0.);
    for(std::size_t j = 1; j + 1 < h; ++j)
      for(std::size_t i = 1; i + 1 < w; ++i) {
        int count = 0;
        for(int dj = -1; dj <= 1; ++dj)
          for(int di = -1; di <= 1; ++di)
            count += raw[std::size_t(long(i) + di) + w * std::size_t(long(j) + dj)] > 0.5 ? 1 : 0;
        img[i + w * j] = count >= 5 ? 1. : 0.;
      }
    std::vector<Point_2> b;
    for(std::size_t j = 1; j + 1 < h; ++j)
      for(std::size_t i = 1; i + 1 < w; ++i)
        if(img[i + w * j] > 0.5 && (img[i - 1 + w * j] < 0.5 || img[i + 1 + w * j] < 0.5 || img[i + w * (j - 1)] < 0.5 ||
                                    img[i + w * (j + 1)] < 0.5))
          b.emplace_back(double(i), double(j));
    return b;
  };
  const double alpha = 0.05, beta = 0.5;
  DS::Map_fit_parameters prm;
  prm.sensor_noise_variance = 0.25; // border pixels: half a pixel
  prm.prior_weight = 1;
  prm.maximum_number_of_iterations = 300;
  prm.tolerance = 1e-8;
  // frame 0: the classic snake (rest shape 0) from a star-shaped outline of the silhouette
  std::vector<Point_2> b0 = border(images[0]);
  if(b0.size() < 3)
    throw std::runtime_error("the silhouette of the first frame is empty");
  // the outermost border pixel along each of n rays from the centroid starts the contour
  double cx = 0, cy = 0;
  for(const Point_2& p : b0) {
    cx += p.x() / double(b0.size());
    cy += p.y() / double(b0.size());
  }
  std::vector<double> reach(n, 0.);
  for(const Point_2& p : b0) {
    double a = std::atan2(p.y() - cy, p.x() - cx);
    if(a < 0)
      a += 2 * CGAL_PI;
    const std::size_t k = std::size_t(std::lround(a * double(n) / (2 * CGAL_PI))) % n;
    reach[k] = (std::max)(reach[k], std::hypot(p.x() - cx, p.y() - cy));
  }
  Eigen::VectorXd contour(2 * n);
  for(std::size_t k = 0; k < n; ++k) {
    double r = reach[k];
    for(std::size_t d = 1; r == 0 && d < n; ++d) // a ray that met no border pixel takes its neighbours'
      r = (std::max)(reach[(k + d) % n], reach[(k + n - d) % n]);
    const double a = 2 * CGAL_PI * double(k) / double(n);
    contour(Eigen::Index(2 * k)) = cx + r * std::cos(a);
    contour(Eigen::Index(2 * k + 1)) = cy + r * std::sin(a);
  }
  std::unique_ptr<DS::Kalman_filter> filter;
  std::vector<std::vector<std::array<double, 2> > > tracks;
  double distance_sum = 0, distance_max = 0, nis_sum = 0;
  std::size_t nis_count = 0;
  std::printf("frame  angle  centroid(x y) +- sd        area   normal_sd  tangential_sd  mean_distance  nis/dof\n");
  for(std::size_t f = 0; f < frames; ++f) {
    const std::vector<Point_2> edges = border(images[f]);
    if(edges.size() < 3)
      throw std::runtime_error("the silhouette of frame " + std::to_string(f) + " is empty");
    Eigen::VectorXd startu = contour;
    if(filter) {
      filter->predict(1);
      startu = filter->shape();
    }
    std::vector<Point_2> start_points;
    for(std::size_t k = 0; k < n; ++k)
      start_points.emplace_back(startu(Eigen::Index(2 * k)), startu(Eigen::Index(2 * k + 1)));
    DS::Contour_model_2<K> model(start_points, edges, alpha, beta, true, f == 0 ? HUGE_VAL : 12.0);
    if(f > 0) // later frames: a deformation energy from the last filtered contour, which does not shrink
      model.set_rest_shape(contour);
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    double nis = 0;
    if(!filter) {
      DS::Kalman_filter_parameters kp;
      kp.dynamics = DS::Kalman_dynamics::CONSTANT_POSITION;
      kp.process_noise = q;
      filter.reset(new DS::Kalman_filter(fit.estimate, fit.covariance, kp));
    } else {
      nis = filter->update(fit.estimate, fit.covariance) / double(2 * n);
      nis_sum += nis;
      ++nis_count;
    }
    contour = filter->shape();
    const Eigen::MatrixXd c = filter->shape_covariance();
    // the centroid, its standard deviations, the area, the uncertainty across and along the contour
    Eigen::VectorXd avg_x = Eigen::VectorXd::Zero(2 * Eigen::Index(n)), avg_y = avg_x;
    double area = 0, normal_sd = 0, tangential_sd = 0, mean_distance = 0;
    std::vector<std::array<double, 2> > track;
    for(std::size_t k = 0; k < n; ++k) {
      const Eigen::Index i = Eigen::Index(k), a = Eigen::Index((k + n - 1) % n), b = Eigen::Index((k + 1) % n);
      avg_x(2 * i) = avg_y(2 * i + 1) = 1. / double(n);
      const Eigen::Vector2d x = contour.segment<2>(2 * i), next = contour.segment<2>(2 * b);
      area += 0.5 * (x.x() * next.y() - next.x() * x.y());
      const Eigen::Vector2d t = (next - contour.segment<2>(2 * a)).normalized(), nn(t.y(), -t.x());
      const Eigen::Matrix2d ck = c.block<2, 2>(2 * i, 2 * i);
      normal_sd += std::sqrt(nn.dot(ck * nn)) / double(n);
      tangential_sd += std::sqrt(t.dot(ck * t)) / double(n);
      double best = HUGE_VAL;
      for(const Point_2& e : edges)
        best = (std::min)(best, std::hypot(e.x() - x.x(), e.y() - x.y()));
      mean_distance += best / double(n);
      track.push_back({x.x(), x.y()});
    }
    tracks.push_back(track);
    distance_sum += mean_distance;
    distance_max = (std::max)(distance_max, mean_distance);
    std::printf("%5zu  %5.1f  %6.2f %6.2f +- %5.3f %5.3f  %7.1f  %9.3f  %13.3f  %13.3f  %s\n", f, 3.0 * double(f),
                avg_x.dot(contour), avg_y.dot(contour), std::sqrt(avg_x.dot(c * avg_x)), std::sqrt(avg_y.dot(c * avg_y)),
                std::abs(area), normal_sd, tangential_sd, mean_distance, f == 0 ? "-" : std::to_string(nis).c_str());
  }
  const double seconds = timer.seconds();
  if(cl.has("picture")) {
    // the last silhouette; the contour every 5 frames (green) and the last one (red)
    Canvas canvas(images.back(), w, h, 3, 0, 1);
    for(std::size_t f = 0; f + 1 < frames; f += 5)
      canvas.polyline(tracks[f], true, {60, 170, 60});
    canvas.polyline(tracks.back(), true, {240, 40, 40});
    canvas.write(cl.get("picture"));
    std::cerr << "wrote " << cl.get("picture") << '\n';
  }
  ds_example::summary("mode", "silhouette");
  ds_example::summary("frames", frames);
  ds_example::summary("points", n);
  ds_example::summary("noise", noise);
  ds_example::summary("mean_distance", distance_sum / double(frames));
  ds_example::summary("max_mean_distance", distance_max);
  ds_example::summary("mean_nis_per_dof", nis_count ? nis_sum / double(nis_count) : 0.);
  ds_example::summary("seconds", seconds);
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "track_shape", "[disc|silhouette] [options]",
    {{"frames", "N", "the frames of the sequence", "30"},
     {"noise", "SIGMA", "the standard deviation of the pixel noise (images in [0, 1])", "0.15"},
     {"process-noise", "Q", "the Kalman filter's process noise (disc: on the acceleration; silhouette: on the velocity)", ""},
     {"mesh", "FILE", "silhouette: the mesh that rotates", "data/meshes/bunny00.off"},
     {"points", "N", "silhouette: the points of the contour", "80"},
     {"picture", "FILE", "write a picture of the track (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string mode = cl.positional(0, "disc");
    if(cl.number_of_positionals() > 1)
      throw std::invalid_argument("one mode only (disc or silhouette)");
    const long frames = cl.get_as<long>("frames");
    const double noise = cl.get_as<double>("noise");
    if(frames < 2)
      throw std::invalid_argument("--frames must be at least 2");
    if(!(noise >= 0) || !std::isfinite(noise))
      throw std::invalid_argument("--noise must be a non-negative number");
    const bool disc = mode == "disc";
    if(!disc && mode != "silhouette")
      throw std::invalid_argument("unknown mode '" + mode + "' (disc or silhouette)");
    const double q = cl.has("process-noise") ? cl.get_as<double>("process-noise") : (disc ? 1e-3 : 1.0);
    if(!(q >= 0) || !std::isfinite(q))
      throw std::invalid_argument("--process-noise must be a non-negative number");
    return disc ? track_disc(cl, std::size_t(frames), noise, q) : track_silhouette(cl, std::size_t(frames), noise, q);
  } catch(const std::exception& e) {
    std::cerr << "track_shape: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
