/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

The trajectory curve `P(t)`, `t` in `[0, 1]`, of a rubber sweeper
(`CGAL::Deformable_surface::Rubber_sweeper_deformation_3`): the handle starts at `P(0)` and
ends at `P(1)`. The sweeper samples the curve once per trajectory to build its moving frame, then
evaluates it per vertex, so the functions must be cheap and must not change shared state (they are
called concurrently with the `Parallel_tag`). The derivative must not vanish (the tangent of the
frame); the second derivative is used by the Frenet frame. Here a helix of radius 1 and pitch 2,
as a model written by hand:
\code
struct Helix
{
  K::Point_3 point(double t) const { return K::Point_3(std::cos(6 * t), std::sin(6 * t), 2 * t); }
  K::Vector_3 derivative(double t) const { return K::Vector_3(-6 * std::sin(6 * t), 6 * std::cos(6 * t), 2); }
  K::Vector_3 second_derivative(double t) const { return K::Vector_3(-36 * std::cos(6 * t), -36 * std::sin(6 * t), 0); }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Cubic_spline_trajectory_3`
\cgalHasModel `CGAL::Deformable_surface::Parametric_trajectory_3`
\cgalHasModel `CGAL::Deformable_surface::B_spline_trajectory_3`
*/
class SweepTrajectory
{
public:
  /// `P(t)`.
  Kernel::Point_3 point(double t) const;
  /// `P'(t)` (non-zero).
  Kernel::Vector_3 derivative(double t) const;
  /// `P''(t)`.
  Kernel::Vector_3 second_derivative(double t) const;
};
