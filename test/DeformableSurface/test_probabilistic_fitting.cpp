#include <DeformableSurface/probabilistic_fitting.h>

#include <DeformableSurface/active_contour_2.h>
#include <DeformableSurface/deformable_superquadric.h>
#include <DeformableSurface/dynamic_nurbs.h>
#include <DeformableSurface/image_field_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = K::Point_2;

namespace {

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / (1e-300 + b.cwiseAbs().maxCoeff());
}

// n points on the circle (cx, cy, r) at evenly spaced angles, moved along the radius by N(0, sigma^2)
std::vector<Point_2> noisy_circle(double cx, double cy, double r, std::size_t n, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Point_2> p;
  for(std::size_t k = 0; k < n; ++k) {
    const double a = 2 * CGAL_PI * (double(k) + 0.5) / double(n), rho = r + noise(rng);
    p.emplace_back(cx + rho * std::cos(a), cy + rho * std::sin(a));
  }
  return p;
}

// a bright anti-aliased disc on a dark background with Gaussian pixel noise
DS::Image_field_2<K> disc_image(std::size_t w, std::size_t h, double cx, double cy, double r, double noise, std::mt19937& rng)
{
  std::normal_distribution<double> n(0, noise);
  std::vector<double> v(w * h);
  for(std::size_t j = 0; j < h; ++j)
    for(std::size_t i = 0; i < w; ++i) {
      const double d = std::hypot(double(i) - cx, double(j) - cy);
      v[i + w * j] = std::clamp(r - d + 0.5, 0., 1.) + n(rng);
    }
  return DS::Image_field_2<K>({w, h}, {1., 1.}, Point_2(0, 0), std::move(v));
}

template <class E, class F>
std::string message_of(F f)
{
  try {
    f();
  } catch(const E& e) {
    return e.what();
  }
  return "(no exception)";
}

} // namespace

TEST_CASE("chi-square quantiles", "[probabilistic_fitting]")
{
  // dof 1 and 2 at the 95% bounds (exact: 9.8207e-4, 5.02389; 0.0506356, 7.37776)
  CHECK(DS::chi_square_quantile(0.025, 1) == Approx(0.000982069117175).epsilon(1e-9));
  CHECK(DS::chi_square_quantile(0.975, 1) == Approx(5.02388618731489).epsilon(1e-9));
  CHECK(DS::chi_square_quantile(0.025, 2) == Approx(0.0506356159685797).epsilon(1e-9));
  CHECK(DS::chi_square_quantile(0.975, 2) == Approx(7.37775890822789).epsilon(1e-9));
  CHECK(DS::chi_square_quantile(0.95, 1) == Approx(3.841458821).epsilon(1e-8));
  CHECK(DS::chi_square_quantile(0.025, 3) == Approx(0.2157952826).epsilon(1e-8));
  CHECK(DS::chi_square_quantile(0.975, 3) == Approx(9.348403604).epsilon(1e-8));
  CHECK(DS::chi_square_quantile(0.5, 10) == Approx(9.341817766).epsilon(1e-8));
}

TEST_CASE("on a linear-Gaussian problem the MAP estimate and covariance are the closed-form posterior", "[probabilistic_fitting]")
{
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  const Eigen::Index m = 30, n = 5;
  Eigen::MatrixXd design(m, n);
  Eigen::VectorXd y(m), w(m), u0(n);
  for(Eigen::Index i = 0; i < m; ++i) {
    for(Eigen::Index j = 0; j < n; ++j)
      design(i, j) = g(rng);
    y(i) = g(rng) * 3;
    w(i) = 0.5 + std::abs(g(rng));
  }
  for(Eigen::Index j = 0; j < n; ++j)
    u0(j) = g(rng);
  Eigen::MatrixXd b(n, n);
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = 0; j < n; ++j)
      b(i, j) = g(rng);
  const Eigen::MatrixXd a = b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const DS::Linear_gaussian_model model(design, y, w, DS::Gaussian_prior(u0, a));

  for(const double s2 : {0.3, 4.0})
    for(const double lambda : {0., 2., 50.}) {
      DS::Map_fit_parameters prm;
      prm.sensor_noise_variance = s2;
      prm.prior_weight = lambda;
      const DS::Map_fit_result fit = DS::map_fit(model, prm);
      const Eigen::MatrixXd h = design.transpose() * w.asDiagonal() * design / s2 + lambda * a;
      const Eigen::VectorXd mean = h.ldlt().solve(design.transpose() * w.asDiagonal() * y / s2 + lambda * a * u0);
      const Eigen::MatrixXd cov = h.inverse();
      CHECK(fit.converged);
      CHECK(relative_difference(fit.estimate, mean) < 1e-9);
      CHECK(relative_difference(fit.covariance, cov) < 1e-9);
      CHECK(relative_difference(fit.standard_deviations, cov.diagonal().cwiseSqrt()) < 1e-9);
      const Eigen::VectorXd r = w.cwiseSqrt().cwiseProduct(design * mean - y);
      CHECK(fit.data_energy == Approx(0.5 * r.squaredNorm() / s2).epsilon(1e-10));
      CHECK(fit.prior_energy == Approx(0.5 * lambda * (mean - u0).dot(a * (mean - u0))).epsilon(1e-9).margin(1e-12));
      CHECK(fit.energy == Approx(fit.data_energy + fit.prior_energy).epsilon(1e-12));
      CHECK(fit.number_of_residuals == std::size_t(m));
    }
}

TEST_CASE("the posterior covariance shrinks as 1/n with n data points", "[probabilistic_fitting]")
{
  const double sigma = 0.4;
  std::vector<double> var_x, var_r;
  const std::vector<std::size_t> counts = {25, 100, 400, 1600};
  for(const std::size_t n : counts) {
    const DS::Disc_model_2<K> model(noisy_circle(40, 30, 12, n, sigma, unsigned(n)));
    DS::Map_fit_parameters prm;
    prm.sensor_noise_variance = sigma * sigma;
    prm.prior_weight = 0;
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    REQUIRE(fit.converged);
    CHECK(std::abs(fit.estimate(2) - 12) < 5 * fit.standard_deviations(2));
    var_x.push_back(fit.covariance(0, 0));
    var_r.push_back(fit.covariance(2, 2));
    // evenly spaced angles: J^T J ~ diag(n/2, n/2, n), so var(c_x) = 2 sigma^2 / n, var(rho) = sigma^2 / n
    CHECK(var_x.back() * double(n) / (2 * sigma * sigma) == Approx(1).epsilon(0.05));
    CHECK(var_r.back() * double(n) / (sigma * sigma) == Approx(1).epsilon(0.05));
    // the residual variance estimates sigma^2
    CHECK(fit.residual_variance / (sigma * sigma) == Approx(1).epsilon(n < 100 ? 0.5 : 0.2));
  }
  for(std::size_t k = 1; k < counts.size(); ++k) {
    CHECK(var_x[k - 1] / var_x[k] == Approx(4).epsilon(0.08));
    CHECK(var_r[k - 1] / var_r[k] == Approx(4).epsilon(0.08));
  }
}

TEST_CASE("a strong prior pulls the fit toward the prior mean", "[probabilistic_fitting]")
{
  const std::vector<Point_2> points = noisy_circle(50, 50, 20, 60, 0.5, 3);
  const Eigen::Vector3d prior_mean(44, 57, 15);
  DS::Disc_model_2<K> model(points, Eigen::Vector3d(50, 50, 20), DS::Gaussian_prior::isotropic(prior_mean, 1.0));
  double previous = HUGE_VAL;
  Eigen::VectorXd ml;
  for(const double lambda : {0., 0.1, 1., 10., 100., 1e4, 1e7}) {
    DS::Map_fit_parameters prm;
    prm.sensor_noise_variance = 0.25;
    prm.prior_weight = lambda;
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    REQUIRE(fit.converged);
    const double distance = (fit.estimate - prior_mean).norm();
    CHECK(distance < previous); // strictly closer with every heavier prior
    previous = distance;
    if(lambda == 0) {
      ml = fit.estimate;
      CHECK((ml - Eigen::Vector3d(50, 50, 20)).norm() < 0.5);
    }
    if(lambda == 1e7) {
      CHECK(distance < 1e-3);
      // the posterior is then the prior: covariance 1 / lambda
      CHECK(fit.covariance(0, 0) * lambda == Approx(1).epsilon(1e-3));
    }
  }
}

TEST_CASE("a Kalman filter tracks a constant-velocity disc through noisy images, consistently", "[probabilistic_fitting]")
{
  const std::size_t frames = 30, w = 160, h = 120;
  const Eigen::Vector3d start(30, 35, 14), velocity(3.2, 1.5, 0.25); // centre x, centre y, radius per frame
  std::mt19937 rng(11);
  const double lo = DS::chi_square_quantile(0.025, 3), hi = DS::chi_square_quantile(0.975, 3);
  std::size_t consistent = 0, checked = 0;
  double worst_late_error = 0, worst_fit_error = 0, mean_nis = 0;
  std::unique_ptr<DS::Kalman_filter> filter;
  Eigen::Vector3d guess = start + Eigen::Vector3d(2, -1.5, 1); // a rough first guess
  for(std::size_t f = 0; f < frames; ++f) {
    const Eigen::Vector3d truth = start + double(f) * velocity;
    const DS::Image_field_2<K> image = disc_image(w, h, truth(0), truth(1), truth(2), 0.15, rng);
    if(filter) {
      filter->predict(1);
      guess = filter->shape();
    }
    // edge points near the predicted circle, the MAP fit with the sensor noise estimated by a first pass
    const auto edges = DS::disc_edge_points(image, Point_2(guess(0), guess(1)), guess(2), 5.0, 72);
    const DS::Disc_model_2<K> model(edges, guess);
    DS::Map_fit_parameters prm;
    prm.prior_weight = 0;
    const double s2 = DS::map_fit(model, prm).residual_variance;
    prm.sensor_noise_variance = s2;
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    REQUIRE(fit.converged);
    worst_fit_error = (std::max)(worst_fit_error, (fit.estimate.head<2>() - truth.head<2>()).norm());
    if(!filter) {
      DS::Kalman_filter_parameters kp;
      kp.dynamics = DS::Kalman_dynamics::CONSTANT_VELOCITY;
      kp.process_noise = 1e-4;
      kp.initial_velocity_variance = 25;
      filter.reset(new DS::Kalman_filter(fit.estimate, fit.covariance, kp));
      continue;
    }
    const double nis = filter->update(fit.estimate, fit.covariance);
    CHECK(nis == Approx(filter->normalized_innovation_squared()));
    CHECK(filter->innovation().size() == 3);
    ++checked;
    mean_nis += nis;
    if(nis >= lo && nis <= hi)
      ++consistent;
    const double error = (filter->shape().head<2>() - truth.head<2>()).norm();
    if(f >= 10)
      worst_late_error = (std::max)(worst_late_error, error);
  }
  mean_nis /= double(checked);
  INFO("worst position error of the filter after 10 frames " << worst_late_error << ", of the fits " << worst_fit_error
                                                             << ", mean NIS " << mean_nis << ", consistent " << consistent
                                                             << " / " << checked);
  CHECK(worst_late_error < 0.5);
  CHECK(double(consistent) >= 0.9 * double(checked));
  CHECK(mean_nis > 1.5); // chi-square with 3 degrees of freedom: mean 3
  CHECK(mean_nis < 5);
  // the filter learned the velocity
  CHECK((filter->velocity() - velocity).norm() < 0.1);
  CHECK(filter->shape_standard_deviations()(0) < 0.2);
}

TEST_CASE("a Kalman filter with the true noise is consistent on simulated edge points", "[probabilistic_fitting]")
{
  const double sigma = 0.5;
  const std::size_t frames = 60;
  const double lo = DS::chi_square_quantile(0.025, 3), hi = DS::chi_square_quantile(0.975, 3);
  for(const DS::Kalman_dynamics dynamics : {DS::Kalman_dynamics::CONSTANT_VELOCITY, DS::Kalman_dynamics::CONSTANT_POSITION}) {
    const bool cv = dynamics == DS::Kalman_dynamics::CONSTANT_VELOCITY;
    const Eigen::Vector3d velocity = cv ? Eigen::Vector3d(1.0, -0.5, 0.1) : Eigen::Vector3d::Zero();
    std::unique_ptr<DS::Kalman_filter> filter;
    std::size_t consistent = 0, checked = 0;
    double late_error = 0;
    for(std::size_t f = 0; f < frames; ++f) {
      const Eigen::Vector3d truth = Eigen::Vector3d(10, 80, 20) + double(f) * velocity;
      const DS::Disc_model_2<K> model(noisy_circle(truth(0), truth(1), truth(2), 40, sigma, unsigned(100 + f)));
      DS::Map_fit_parameters prm;
      prm.sensor_noise_variance = sigma * sigma;
      prm.prior_weight = 0;
      const DS::Map_fit_result fit = DS::map_fit(model, prm);
      if(!filter) {
        DS::Kalman_filter_parameters kp;
        kp.dynamics = dynamics;
        kp.process_noise = 1e-6;
        kp.initial_velocity_variance = 4;
        filter.reset(new DS::Kalman_filter(fit.estimate, fit.covariance, kp));
        CHECK(filter->dimension() == (cv ? 6 : 3));
        continue;
      }
      filter->predict(1);
      const double nis = filter->update(fit.estimate, fit.covariance);
      ++checked;
      consistent += nis >= lo && nis <= hi ? 1 : 0;
      if(f >= 10)
        late_error = (std::max)(late_error, (filter->shape().head<2>() - truth.head<2>()).norm());
    }
    INFO((cv ? "constant velocity" : "constant position") << ": consistent " << consistent << " / " << checked);
    CHECK(double(consistent) >= 0.9 * double(checked));
    CHECK(late_error < 0.5);
  }
}

TEST_CASE("a constant-position filter cannot follow a moving disc: its NIS says so", "[probabilistic_fitting]")
{
  // the test of consistency can fail: a random walk with tiny process noise on a moving disc
  const double sigma = 0.5;
  const double hi = DS::chi_square_quantile(0.975, 3);
  std::unique_ptr<DS::Kalman_filter> filter;
  std::size_t outside = 0;
  for(std::size_t f = 0; f < 20; ++f) {
    const DS::Disc_model_2<K> model(noisy_circle(10 + 2.0 * double(f), 50, 20, 40, sigma, unsigned(300 + f)));
    DS::Map_fit_parameters prm;
    prm.sensor_noise_variance = sigma * sigma;
    prm.prior_weight = 0;
    const DS::Map_fit_result fit = DS::map_fit(model, prm);
    if(!filter) {
      DS::Kalman_filter_parameters kp;
      kp.dynamics = DS::Kalman_dynamics::CONSTANT_POSITION;
      kp.process_noise = 1e-6;
      filter.reset(new DS::Kalman_filter(fit.estimate, fit.covariance, kp));
      continue;
    }
    filter->predict(1);
    outside += filter->update(fit.estimate, fit.covariance) > hi ? 1 : 0;
  }
  CHECK(outside >= 15);
}

TEST_CASE("bad input gets a clear error", "[probabilistic_fitting]")
{
  const DS::Disc_model_2<K> disc(noisy_circle(0, 0, 5, 20, 0.1, 1));
  DS::Map_fit_parameters prm;
  prm.sensor_noise_variance = 0;
  CHECK(message_of<std::invalid_argument>([&] { DS::map_fit(disc, prm); }) ==
        "map_fit: parameter 'sensor_noise_variance' must be a positive finite number (got 0)");
  prm.sensor_noise_variance = -2;
  CHECK(message_of<std::invalid_argument>([&] { DS::map_fit(disc, prm); }) ==
        "map_fit: parameter 'sensor_noise_variance' must be a positive finite number (got -2)");
  prm.sensor_noise_variance = 1;
  prm.prior_weight = -1;
  CHECK(message_of<std::invalid_argument>([&] { DS::map_fit(disc, prm); }) ==
        "map_fit: parameter 'prior_weight' must be a non-negative finite number (got -1)");
  prm.prior_weight = 1;
  CHECK(message_of<std::invalid_argument>([&] { DS::map_fit(disc, Eigen::Vector3d(0, std::nan(""), 1), prm); }) ==
        "map_fit: the start: entry 1 is not finite");
  CHECK(message_of<std::invalid_argument>([&] { DS::map_fit(disc, Eigen::Vector2d(0, 1), prm); }) ==
        "map_fit: the start has 2 parameters, the model 3");

  // parameter 2 appears in no residual and has no prior: the Hessian is singular
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(6, 3);
  g.col(0).setOnes();
  g.col(1) = Eigen::VectorXd::LinSpaced(6, 0, 1);
  const DS::Linear_gaussian_model singular(g, Eigen::VectorXd::LinSpaced(6, 1, 2));
  const std::string what = message_of<std::runtime_error>([&] { DS::map_fit(singular); });
  CHECK(what.rfind("map_fit: the Gauss-Newton Hessian is singular", 0) == 0);
  CHECK(what.find("parameter 2 is determined by neither the data nor the prior") != std::string::npos);
  // a prior on it makes the problem well posed
  const DS::Linear_gaussian_model regular(g, Eigen::VectorXd::LinSpaced(6, 1, 2), Eigen::VectorXd(),
                                          DS::Gaussian_prior::isotropic(Eigen::Vector3d::Zero(), 1e-3));
  CHECK_NOTHROW(DS::map_fit(regular));

  CHECK(message_of<std::invalid_argument>([&] { DS::Gaussian_prior(Eigen::Vector2d(0, 0), (Eigen::Matrix2d() << 1, 2, 0, 1).finished()); }) ==
        "Gaussian_prior: the precision is not symmetric");
  CHECK(message_of<std::invalid_argument>([&] { DS::Gaussian_prior(Eigen::Vector2d(0, 0), (Eigen::Matrix2d() << 1, 0, 0, -1).finished()); }) ==
        "Gaussian_prior: the precision is not positive semi-definite");
  CHECK(message_of<std::invalid_argument>([&] { DS::Disc_model_2<K>(std::vector<Point_2>{Point_2(0, 0), Point_2(1, 0)}); }) ==
        "Disc_model_2: a disc needs at least 3 edge points (got 2)");

  DS::Kalman_filter_parameters kp;
  kp.process_noise = -1;
  CHECK(message_of<std::invalid_argument>([&] { DS::Kalman_filter(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kp); }) ==
        "Kalman_filter: parameter 'process_noise' must be a non-negative finite number (got -1)");
  CHECK(message_of<std::invalid_argument>([&] { DS::Kalman_filter(Eigen::Vector3d::Zero(), -Eigen::Matrix3d::Identity()); }) ==
        "Kalman_filter: the initial covariance is not symmetric positive definite");
  DS::Kalman_filter filter(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  CHECK(message_of<std::invalid_argument>([&] { filter.update(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()); }) ==
        "Kalman_filter::update: the measurement covariance is not symmetric positive definite");
  CHECK(message_of<std::invalid_argument>([&] { filter.update(Eigen::Vector2d::Zero(), Eigen::Matrix3d::Identity()); }) ==
        "Kalman_filter::update: the measurement has 2 entries, expected 3");
  CHECK(message_of<std::invalid_argument>([&] { filter.predict(-1); }) ==
        "Kalman_filter::predict: parameter 'dt' must be a non-negative finite number (got -1)");
  CHECK(filter.number_of_updates() == 0); // nothing happened
  CHECK(filter.state() == Eigen::VectorXd(Eigen::Vector3d::Zero()));
  // an enormous time step overflows the covariance: an error, not a NaN state later
  DS::Kalman_filter_parameters cv;
  cv.dynamics = DS::Kalman_dynamics::CONSTANT_VELOCITY;
  cv.process_noise = 1;
  DS::Kalman_filter moving(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), cv);
  CHECK_THROWS_WITH(moving.predict(1e200), Catch::Contains("overflowed"));
  // collinear edge points do not make a disc
  const std::vector<Point_2> line{Point_2(0, 0), Point_2(1, 0), Point_2(2, 0), Point_2(3, 0)};
  CHECK_THROWS_WITH(DS::Disc_model_2<K>(line), Catch::Contains("collinear"));
}

TEST_CASE("the contour model's prior is the snake's internal energy, and its fit lands on the edge", "[probabilistic_fitting]")
{
  const double alpha = 0.3, beta = 0.7;
  std::vector<Point_2> contour;
  for(int i = 0; i < 40; ++i) {
    const double a = 2 * CGAL_PI * i / 40;
    contour.emplace_back(50 + 18 * std::cos(a) + 2 * std::cos(3 * a), 50 + 15 * std::sin(a));
  }
  const DS::Image_field_2<K> flat({100, 100}, {1., 1.}, Point_2(0, 0), std::vector<double>(100 * 100, 0.));
  for(const DS::Contour_ends ends : {DS::Contour_ends::CLOSED, DS::Contour_ends::FREE_FREE}) {
    const DS::Active_contour_2<K> snake(contour, flat,
                                        DS::parameters::rigidity_weight(beta, DS::parameters::tension_weight(alpha, DS::parameters::contour_ends(ends))));
    const std::vector<Point_2> edges = noisy_circle(50, 50, 20, 400, 0.0, 1);
    const auto model = DS::Contour_model_2<K>::from_snake(snake, edges, alpha, beta);
    CHECK(model.is_closed() == (ends == DS::Contour_ends::CLOSED));
    Eigen::VectorXd gradient;
    Eigen::MatrixXd hessian;
    CHECK(model.prior(model.initial_parameters(), gradient, hessian) == Approx(snake.energy()).epsilon(1e-10));
  }
  // a closed contour fitted to the edge points of a circle of radius 20 (rest shape: the start, so
  // the prior is a deformation energy that does not shrink the contour)
  const std::vector<Point_2> edges = noisy_circle(50, 50, 20, 400, 0.2, 5);
  DS::Contour_model_2<K> model(contour, edges, alpha, beta, true);
  model.set_rest_shape(model.initial_parameters());
  DS::Map_fit_parameters prm;
  prm.sensor_noise_variance = 0.04;
  prm.prior_weight = 0.05;
  prm.maximum_number_of_iterations = 200;
  prm.tolerance = 1e-9;
  const DS::Map_fit_result fit = DS::map_fit(model, prm);
  const std::vector<Point_2> fitted = model.points(fit.estimate);
  double worst = 0, mean = 0, normal_sd = 0, tangential_sd = 0;
  for(std::size_t i = 0; i < fitted.size(); ++i) {
    const double e = std::abs(std::hypot(fitted[i].x() - 50, fitted[i].y() - 50) - 20);
    worst = (std::max)(worst, e);
    mean += e / double(fitted.size());
    // the posterior standard deviations across and along the contour
    const Point_2& a = fitted[(i + fitted.size() - 1) % fitted.size()];
    const Point_2& b = fitted[(i + 1) % fitted.size()];
    const Eigen::Vector2d t = Eigen::Vector2d(b.x() - a.x(), b.y() - a.y()).normalized(), n(t.y(), -t.x());
    const Eigen::Matrix2d c = fit.covariance.block<2, 2>(Eigen::Index(2 * i), Eigen::Index(2 * i));
    normal_sd = (std::max)(normal_sd, std::sqrt(n.dot(c * n)));
    tangential_sd += std::sqrt(t.dot(c * t)) / double(fitted.size());
  }
  INFO("radial error mean " << mean << " worst " << worst << "; largest normal sd " << normal_sd << ", mean tangential sd " << tangential_sd);
  CHECK(fit.converged);
  CHECK(mean < 0.2); // the edge points scatter by 0.2
  CHECK(worst < 0.8);
  CHECK(fit.standard_deviations.size() == 80);
  CHECK(normal_sd < 0.21); // about the 0.2 of the data alone: the prior adds little across the edge
  CHECK(tangential_sd > 2 * normal_sd); // the data say nothing along the edge: only the prior holds the points there
}

TEST_CASE("the D-NURBS model: control points as parameters, the stiffness as the prior precision", "[probabilistic_fitting]")
{
  using K3 = CGAL::Simple_cartesian<double>;
  using Surface = DS::Tensor_product_surface_3<K3>;
  using Nurbs = DS::Dynamic_nurbs_3<K3>;
  using Model = DS::Dynamic_nurbs_model_3<Nurbs>;
  const DS::B_spline_basis basis = DS::B_spline_basis::uniform(3, 5, DS::Knot_vector_type::CLAMPED);
  std::vector<K3::Point_3> flat, bumpy;
  for(int j = 0; j < 5; ++j)
    for(int i = 0; i < 5; ++i) {
      flat.emplace_back(i * 0.25, j * 0.25, 0);
      bumpy.emplace_back(i * 0.25, j * 0.25, 0.2 * std::sin(1.3 * i + 0.7 * j));
    }
  const Surface target(basis, basis, bumpy);
  DS::Dynamic_nurbs_parameters dp;
  dp.stretching_u = dp.stretching_v = 1;
  dp.bending_uu = dp.bending_vv = 0.1;
  Nurbs nurbs(Surface(basis, basis, flat), dp);
  std::vector<Model::Observation> data;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> uniform(0, 1);
  for(int k = 0; k < 200; ++k) {
    const double u = uniform(rng), v = uniform(rng);
    data.push_back(Model::Observation{0, u, v, target.point(u, v)});
  }
  const Model model(nurbs, data);
  REQUIRE(model.number_of_parameters() == 75);

  // no prior: the observations of the same bases give the target's control points back
  DS::Map_fit_parameters prm;
  prm.prior_weight = 0;
  prm.sensor_noise_variance = 1e-4;
  const DS::Map_fit_result exact = DS::map_fit(model, prm);
  const Eigen::VectorXd truth = Nurbs(target, dp).generalized_coordinates();
  CHECK((exact.estimate - truth).cwiseAbs().maxCoeff() < 1e-9);

  // with the stiffness prior the estimate is the closed-form posterior of the linear model
  prm.prior_weight = 0.5;
  const DS::Map_fit_result fit = DS::map_fit(model, prm);
  Eigen::MatrixXd j(3 * data.size(), 75);
  Eigen::VectorXd x(3 * data.size());
  for(std::size_t k = 0; k < data.size(); ++k) {
    j.middleRows(Eigen::Index(3 * k), 3) = Eigen::MatrixXd(nurbs.jacobian(0, data[k].u, data[k].v));
    x.segment<3>(Eigen::Index(3 * k)) << data[k].point.x(), data[k].point.y(), data[k].point.z();
  }
  const Eigen::MatrixXd stiffness(nurbs.stiffness_matrix());
  const Eigen::MatrixXd h = j.transpose() * j / prm.sensor_noise_variance + prm.prior_weight * stiffness;
  const Eigen::VectorXd mean = h.ldlt().solve(j.transpose() * x / prm.sensor_noise_variance);
  CHECK(relative_difference(fit.estimate, mean) < 1e-9);
  CHECK(relative_difference(fit.covariance, Eigen::MatrixXd(h.inverse())) < 1e-9);
  CHECK(fit.prior_energy == Approx(prm.prior_weight * 0.5 * mean.dot(stiffness * mean)).epsilon(1e-9));
  // the prior (the stretching energy) flattens the bumps: the fit is farther from the data
  CHECK(fit.data_energy > exact.data_energy);
  const Nurbs fitted = model.nurbs(fit.estimate);
  CHECK(fitted.generalized_coordinates().size() == 75);
}

TEST_CASE("the superquadric model: MAP fit of the global parameters with their uncertainty", "[probabilistic_fitting]")
{
  using Superquadric = DS::Superquadric_3<K>;
  using Point_3 = K::Point_3;
  DS::Superquadric_parameters truth;
  truth.a1 = 1.2;
  truth.a2 = 0.8;
  truth.a3 = 1.6;
  truth.e1 = 0.5;
  truth.e2 = 0.8;
  truth.center = {{1, -2, 0.5}};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  truth.rotation = {{q.w(), q.x(), q.y(), q.z()}};
  const Superquadric sq(truth);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  std::normal_distribution<double> noise(0, 0.01);
  auto sample = [&](std::size_t n) {
    std::vector<Point_3> pts;
    for(std::size_t k = 0; k < n; ++k) {
      const Point_3 p = sq.point(3.14159 * U(rng), 1.5 * U(rng));
      pts.emplace_back(p.x() + noise(rng), p.y() + noise(rng), p.z() + noise(rng));
    }
    return pts;
  };
  // the start: the truth perturbed
  DS::Superquadric_parameters start = truth;
  start.center = {{1.05, -1.95, 0.45}};
  start.a1 = 1.1;
  start.a3 = 1.7;
  start.e1 = 0.7;
  start.e2 = 1.0;
  DS::Map_fit_parameters prm;
  prm.sensor_noise_variance = 1e-4;
  prm.prior_weight = 0;
  const std::vector<Point_3> points = sample(800);
  const DS::Superquadric_model_3<Superquadric> model(Superquadric(start), points);
  const DS::Map_fit_result fit = DS::map_fit(model, prm);
  CHECK(fit.converged);
  const Superquadric found = model.superquadric(fit.estimate);
  CHECK(found.parameters().e1 == Approx(0.5).epsilon(0.02));
  CHECK(found.parameters().e2 == Approx(0.8).epsilon(0.02));
  CHECK(found.semi_axis(0) == Approx(1.2).epsilon(0.01));
  CHECK(found.semi_axis(2) == Approx(1.6).epsilon(0.01));
  CHECK(std::abs(fit.estimate(0) - 1) < 0.01);
  // the noise is about what the residuals say, and the uncertainty of the squareness is small
  // but not zero; with four times the points it halves
  CHECK(fit.residual_variance == Approx(1e-4).epsilon(0.5));
  const double sd800 = fit.standard_deviations(9);
  CHECK(sd800 > 0);
  CHECK(sd800 < 0.02);
  const DS::Superquadric_model_3<Superquadric> more(Superquadric(start), sample(3200));
  const DS::Map_fit_result fit4 = DS::map_fit(more, prm);
  CHECK(fit4.standard_deviations(9) == Approx(sd800 / 2).epsilon(0.25));
  // a strong prior around the start keeps the fit there
  DS::Superquadric_model_3<Superquadric> held(Superquadric(start), points);
  held.set_prior(DS::Gaussian_prior::isotropic(held.initial_parameters(), 1.0));
  prm.prior_weight = 1e9;
  const DS::Map_fit_result stiff = DS::map_fit(held, prm);
  CHECK((stiff.estimate - held.initial_parameters()).cwiseAbs().maxCoeff() < 1e-3);
  CHECK_THROWS_WITH(DS::Superquadric_model_3<Superquadric>(Superquadric(start), std::vector<Point_3>(5, Point_3(0, 0, 0))),
                    Catch::Contains("at least 14 points"));
}
