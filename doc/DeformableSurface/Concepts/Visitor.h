/*!
\ingroup PkgDeformableSurfaceConcepts
\cgalConcept

An observer of a run: every engine calls it after each step with a
`CGAL::Deformable_surface::Step_report` and stops when it returns `false`. The hooks
`on_topology_change()` and `on_finish()` are optional: an engine calls them only when the visitor
has them (detected at compile time), so a lambda-like struct with `operator()` alone is a visitor.

A minimal model, which stops a run after 100 steps and counts the topology changes:
\code
struct Stop_after_100
{
  int changes = 0;
  bool operator()(const DS::Step_report& r) { return r.iteration < 100; }
  void on_topology_change(const DS::Step_report&) { ++changes; }
};
\endcode

\cgalHasModel `CGAL::Deformable_surface::Default_visitor`
\cgalHasModel `CGAL::Deformable_surface::Progress_bar_visitor`
*/
class Visitor
{
public:
  /// Called after each step; returns `false` to stop the run (the model is left valid).
  bool operator()(const CGAL::Deformable_surface::Step_report& report);
  /// Optional: called when the topology of the model changed during the last step.
  void on_topology_change(const CGAL::Deformable_surface::Step_report& report);
  /// Optional: called once when the run ends, for whatever reason.
  void on_finish(const CGAL::Deformable_surface::Step_report& report);
};
