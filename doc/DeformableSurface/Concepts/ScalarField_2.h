/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

The 2D counterpart of `ScalarField_3`: a scalar field over the plane in world coordinates, for the
2D models (snakes, 2D level sets).

A minimal model:
\code
struct Disc_distance
{
  typedef K::FT FT; typedef K::Point_2 Point_2; typedef K::Vector_2 Vector_2;
  FT value(const Point_2& p) const { return CGAL::sqrt((p - CGAL::ORIGIN).squared_length()) - 1; }
  Vector_2 gradient(const Point_2& p) const { return (p - CGAL::ORIGIN) / CGAL::sqrt((p - CGAL::ORIGIN).squared_length()); }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Image_field_2`
\cgalHasModel `CGAL::Deformable_surface::Implicit_field_2`
*/
class ScalarField_2
{
public:
  /// The number type.
  typedef unspecified_type FT;
  /// The point type.
  typedef unspecified_type Point_2;
  /// The vector type.
  typedef unspecified_type Vector_2;

  /// The value of the field at `p`, defined everywhere.
  FT value(const Point_2& p) const;
  /// The gradient of the field at `p`, in world units.
  Vector_2 gradient(const Point_2& p) const;
};
