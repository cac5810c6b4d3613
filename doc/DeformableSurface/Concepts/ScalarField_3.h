/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

A scalar field over 3D space, in world coordinates: what drives a model through an image or an
implicit function (the speed of a front, the stopping function `g`, a distance to the data).

A minimal model:
\code
struct Sphere_distance
{
  typedef K::FT FT; typedef K::Point_3 Point_3; typedef K::Vector_3 Vector_3;
  FT value(const Point_3& p) const { return CGAL::sqrt((p - CGAL::ORIGIN).squared_length()) - 1; }
  Vector_3 gradient(const Point_3& p) const { return (p - CGAL::ORIGIN) / CGAL::sqrt((p - CGAL::ORIGIN).squared_length()); }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Image_field_3`
\cgalHasModel `CGAL::Deformable_surface::Implicit_field_3`
\cgalHasModel `CGAL::Deformable_surface::Quadric_3`
\cgalHasModel `CGAL::Deformable_surface::Gaussian_blobs_3`
\cgalHasModel `CGAL::Deformable_surface::Painted_surface_field_3`
\cgalHasModel `CGAL::Deformable_surface::Sketch_field_3`
*/
class ScalarField_3
{
public:
  /// The number type.
  typedef unspecified_type FT;
  /// The point type.
  typedef unspecified_type Point_3;
  /// The vector type.
  typedef unspecified_type Vector_3;

  /// The value of the field at `p`, defined everywhere (outside the data too).
  FT value(const Point_3& p) const;
  /// The gradient of the field at `p`, in world units.
  Vector_3 gradient(const Point_3& p) const;
};
