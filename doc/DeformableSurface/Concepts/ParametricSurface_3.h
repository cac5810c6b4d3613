/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

A parametric surface `s(u, v)` over a rectangular domain, as `tessellate_parametric_surface()`
reads it. A direction is periodic when the surface closes along it (`s(u_min, v) = s(u_max, v)`);
a domain side where the surface collapses to a point (a pole) needs nothing special: the
tessellation detects it. The functions must not change shared state. Here a sphere of radius `r`,
as a model written by hand:
\code
struct Sphere
{
  using Point_3 = K::Point_3;
  double r = 1;
  std::pair<double, double> domain_u() const { return {0, 2 * CGAL_PI}; }
  std::pair<double, double> domain_v() const { return {-CGAL_PI / 2, CGAL_PI / 2}; }
  bool is_periodic_u() const { return true; }
  bool is_periodic_v() const { return false; }
  Point_3 point(double u, double v) const
  { return Point_3(r * std::cos(v) * std::cos(u), r * std::cos(v) * std::sin(u), r * std::sin(v)); }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Tensor_product_surface_3`
\cgalHasModel `CGAL::Deformable_surface::Superquadric_3`
\cgalHasModel `CGAL::Deformable_surface::Deformable_superquadric_3`
\cgalHasModel `CGAL::Deformable_surface::Swept_surface_3`
\cgalHasModel `CGAL::Deformable_surface::Ellipsoid_3`
*/
class ParametricSurface_3
{
public:
  /// The point type.
  typedef unspecified_type Point_3;
  /// The domain `[u_min, u_max]` (`u_min < u_max`).
  std::pair<double, double> domain_u() const;
  /// The domain `[v_min, v_max]` (`v_min < v_max`).
  std::pair<double, double> domain_v() const;
  /// Whether the surface closes along `u`.
  bool is_periodic_u() const;
  /// Whether the surface closes along `v`.
  bool is_periodic_v() const;
  /// `s(u, v)` for `(u, v)` in the domain.
  Point_3 point(double u, double v) const;
};
