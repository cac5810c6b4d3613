/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

The scalar normal speed `F` of a front: every model moves its front by `F` along the outward
normal (`F > 0` grows it). The same object drives an explicit surface (mean curvature `H`), a
boundary front in a tangent plane (tangential curvature `k`) and a level set (normal and curvature
from `phi`), through a `CGAL::Deformable_surface::Front_point` (a
`CGAL::Deformable_surface::Front_point_2` for a planar front).

A model may also split itself into the terms a grid scheme discretizes differently,
`F = propagation + curvature_weight * curvature + advection * normal`, by a member `terms(q)`
returning `CGAL::Deformable_surface::Speed_terms`; a level set then upwinds the propagation and the
advection and takes the curvature with central differences. Without it, a level set linearizes `F`
in the curvature. A model whose `terms(q)` reads `q.position` only (not the normal, the curvature
or the time) may say so with `static constexpr bool terms_depend_on_position_only = true;`: a level
set then evaluates them once per band sample until it rebuilds its band.

Any callable with this signature is a model, a lambda too:
\code
auto speed = [](const DS::Front_point<K>& q) { return 1.0 + 0.2 * q.curvature; };
\endcode

\cgalHasModel `CGAL::Deformable_surface::Constant_speed`
\cgalHasModel `CGAL::Deformable_surface::Curvature_speed`
\cgalHasModel `CGAL::Deformable_surface::Stopped_curvature_speed`
\cgalHasModel `CGAL::Deformable_surface::Weighted_minimal_surface_speed`
\cgalHasModel `CGAL::Deformable_surface::Region_speed`
\cgalHasModel `CGAL::Deformable_surface::Sum_speed`
\cgalHasModel `CGAL::Deformable_surface::Product_speed`
\cgalHasModel `CGAL::Deformable_surface::Scalar_field_speed`
\cgalHasModel `CGAL::Deformable_surface::Photo_consistency_speed`
*/
class SpeedFunction
{
public:
  /// The speed at the front point `q` (finite).
  double operator()(const CGAL::Deformable_surface::Front_point<Kernel>& q) const;
  /// Optional: the terms of `F` at `q`, whose sum is `operator()(q)`.
  CGAL::Deformable_surface::Speed_terms<Kernel::Vector_3> terms(const CGAL::Deformable_surface::Front_point<Kernel>& q) const;
};
