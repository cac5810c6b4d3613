/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

A probabilistic deformable model, as `map_fit()` reads it: shape parameters `u` (an
`Eigen::VectorXd` of fixed size), a sensor model given by weighted residuals `r(u)` with their
Jacobian, so that the data energy is `P(u) = |r(u)|^2 / (2 sigma^2)` (`p(I | u) = exp(-P(u)) / Z_I`,
`sigma^2` the sensor noise variance of `Map_fit_parameters`), and a Gibbs prior
`p(u) = exp(-lambda S0(u)) / Z_s` given by its energy `S0` at unit weight, its gradient and its
Hessian (or a Gauss-Newton approximation of it; for the Gaussian prior
`S0(u) = 1/2 (u - u0)^T A (u - u0)`, the precision `A`). A model without a prior returns 0 and zeros
(`Gaussian_prior`'s default does). The number of residuals may change with `u` (matches found
again); the functions must not change shared state visible to the caller. Here a line
`y = a x + b` through points, with a Gaussian prior on its slope:
\code
struct Line_model
{
  std::vector<std::pair<double, double> > points;
  double slope_precision = 1; // p(a) ~ exp(-1/2 slope_precision a^2)
  std::size_t number_of_parameters() const { return 2; }
  Eigen::VectorXd initial_parameters() const { return Eigen::Vector2d(0, 0); }
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& j) const
  {
    r.resize(points.size());
    j.resize(points.size(), 2);
    for(std::size_t k = 0; k < points.size(); ++k) {
      r(k) = u(0) * points[k].first + u(1) - points[k].second;
      j.row(k) << points[k].first, 1;
    }
  }
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& g, Eigen::MatrixXd& h) const
  {
    g = Eigen::Vector2d(slope_precision * u(0), 0);
    h = Eigen::Matrix2d::Zero();
    h(0, 0) = slope_precision;
    return 0.5 * slope_precision * u(0) * u(0);
  }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Linear_gaussian_model`
\cgalHasModel `CGAL::Deformable_surface::Disc_model_2`
\cgalHasModel `CGAL::Deformable_surface::Contour_model_2`
\cgalHasModel `CGAL::Deformable_surface::Dynamic_nurbs_model_3`
*/
class ProbabilisticModel
{
public:
  /// The number `n` of shape parameters.
  std::size_t number_of_parameters() const;
  /// Where the fit starts (`n` values).
  Eigen::VectorXd initial_parameters() const;
  /// The weighted residuals `r(u)` (`m` values) and their Jacobian `dr/du` (`m x n`).
  void residuals(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd& jacobian) const;
  /// The prior energy `S0(u)` at unit weight; sets its gradient (`n`) and (Gauss-Newton) Hessian (`n x n`, symmetric positive semi-definite).
  double prior(const Eigen::VectorXd& u, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const;
};
