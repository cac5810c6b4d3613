// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_SHAPE_TRACKING_H
#define CGAL_DEFORMABLE_SURFACE_SHAPE_TRACKING_H

/// \file shape_tracking.h
/// Shape tracking with the intelligent flow: the surface of a moving, deforming object through a
/// sequence of 3D images, each frame's surface starting from the previous one, the vertices kept
/// in correspondence from frame to frame while the topology does not change.

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/named_parameters.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceModels
  What `Surface_tracker_3::track()` did on one frame.
*/
struct Tracked_frame
{
  std::size_t frame = 0;             ///< the index of the frame (0 for the first one tracked)
  std::size_t steps = 0;             ///< steps of the flow on this frame
  std::size_t topology_changes = 0;  ///< merges and splits of the surface on this frame (re-extractions)
  std::size_t vertices = 0;          ///< vertices of the surface at the end of the frame
  std::size_t faces = 0;             ///< faces of the surface at the end of the frame
  bool correspondence = false;       ///< the surface has the vertices and faces of the previous frame's surface (same descriptors, same connectivity): vertex `v` of this frame is vertex `v` of the previous one, moved
  bool converged = false;            ///< the flow became stationary on this frame
  bool cancelled = false;            ///< a visitor stopped the flow
  std::array<double, 3> prediction = {{0, 0, 0}}; ///< the translation applied to the surface before the flow (see `motion_prediction`)
  std::array<double, 3> motion = {{0, 0, 0}};     ///< the displacement of the area centroid of the surface from the previous frame's surface
  double seconds = 0;                ///< wall-clock seconds of the frame
};

/*!
  \ingroup PkgDeformableSurfaceModels
  What `track_surface()` did: one report per frame.
*/
struct Shape_tracking_status
{
  std::vector<Tracked_frame> frames; ///< the frames tracked, in order
  std::size_t frames_with_correspondence = 0; ///< how many of them kept the vertex correspondence with the frame before
  bool cancelled = false;            ///< a visitor stopped the sequence
  double seconds = 0;                ///< wall-clock seconds of the whole sequence
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Shape tracking with the intelligent flow: the closed triangle mesh `tm` follows a moving,
  deforming object through a sequence of frames. `track()` evolves the surface of the previous
  frame by `Intelligent_flow_3` under the speed of the new frame (for a 3D image, the speed of
  `make_image_surface_speed()`: a region term that grows the surface where the image is above
  `iso` and shrinks it below, and the weighted minimal surface flow that pulls it into the image's
  edges), until the surface is stationary.

  With `keep_connectivity` (the default), the flow only smooths the surface tangentially (no edge
  split, collapse or flip): while the topology does not change, every frame's surface has the
  vertices and faces of the first one, and a vertex's positions over the frames are its
  trajectory (for `CGAL::Surface_mesh`, vertex `i` of every frame's mesh is the same point of the
  object's surface, moved). When the object merges or splits, the flow re-extracts the surface
  near the collision; that frame loses the correspondence (`Tracked_frame::correspondence`), and
  the new mesh is the reference of the frames after it. The smoothing keeps the vertices evenly
  spread over a surface that translates, rotates or deforms moderately; a surface that grows or
  shrinks a lot (by half its size or more) keeps its vertex count, so its edges grow or shrink
  with it.

  With `motion_prediction` (the default), each frame starts from the previous surface translated
  by the motion of its area centroid over the frame before (a constant-velocity prediction,
  skipped when it would leave the frame's domain), and when the flow moved the centroid by more
  than a quarter target edge length away from the prediction (the first frame, a change of
  motion), the frame is run once more from the previous surface translated by the measured
  motion. The normal flow moves a vertex along its normal only (a translating sphere's vertices
  on its sides do not follow the translation, and pile up behind it over many frames); the
  translation makes them follow the object, so that a vertex's trajectory is the motion of a
  point of the object's surface for a translating object, and the flow only corrects the shape.
  It also lets the object move by more than the flow's collision distance from frame to frame. A
  rotation is not predicted: the vertices of a rotating object slide on its surface.

  \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` property map
          (tested with `CGAL::Surface_mesh`).
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag`, passed to `Intelligent_flow_3`; the result does not
          depend on it.
*/
template <class TriangleMesh, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Surface_tracker_3
{
public:
  /// \name Types
  /// @{

  using Triangle_mesh = TriangleMesh; ///< the mesh type
  /// The mesh's point type.
  using Point_3 = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  /// The kernel of the mesh's points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  /// The kernel's vector type.
  using Vector_3 = typename Geom_traits::Vector_3;
  /// @}

  /// \name Creation
  /// @{

  /*!
    Prepares the tracking of the surface `tm` (kept by reference: `track()` moves it to each
    frame), the object's surface in the frame before the first one tracked (or an estimate of it:
    the segmentation of the first frame, a seed inside the object of the first frame).

    \cgalNamedParamsBegin
      \cgalParamNBegin{target_edge_length}
        \cgalParamDescription{the target edge length of the flow (see `Intelligent_flow_3`), kept for
          every frame}
        \cgalParamType{`double`}
        \cgalParamDefault{the mean edge length of `tm`}
      \cgalParamNEnd
      \cgalParamNBegin{keep_connectivity}
        \cgalParamDescription{whether the flow keeps the vertices and faces (tangential smoothing
          only, see `Intelligent_flow_3`), so that the frames' surfaces correspond vertex to vertex}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{motion_prediction}
        \cgalParamDescription{whether each frame starts from the previous surface translated by the
          motion of the frame before, and is run again from the measured translation when it moved
          away from the prediction (see the class description)}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{topology_changes}
        \cgalParamDescription{whether the surface merges and splits as the object does}
        \cgalParamType{`bool`}
        \cgalParamDefault{`true`}
      \cgalParamNEnd
      \cgalParamNBegin{number_of_iterations}
        \cgalParamDescription{the most steps of the flow on one frame}
        \cgalParamType{`unsigned int`}
        \cgalParamDefault{1000}
      \cgalParamNEnd
      \cgalParamNBegin{convergence_tolerance}
        \cgalParamDescription{the front change under which the flow of a frame is stationary (see
          `Intelligent_flow_3`)}
        \cgalParamType{`double`}
        \cgalParamDefault{`1e-3`}
      \cgalParamNEnd
      \cgalParamNBegin{cfl_number}
        \cgalParamDescription{the fraction of the stable time step of the flow}
        \cgalParamType{`double`}
        \cgalParamDefault{0.25}
      \cgalParamNEnd
      \cgalParamNBegin{velocity}
        \cgalParamDescription{the speed `v` of the region term of an image frame (world units per
          unit time), see `make_image_surface_speed()`}
        \cgalParamType{`double`}
        \cgalParamDefault{1}
      \cgalParamNEnd
      \cgalParamNBegin{smoothing_sigma}
        \cgalParamDescription{the Gaussian smoothing of an image frame before its edge-stopping
          function, in world units}
        \cgalParamType{`double`}
        \cgalParamDefault{the smallest voxel side of the frame}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument when `tm` is empty, not a closed triangle mesh, has a non-finite
    coordinate or encloses a negative volume, or a parameter is out of range (`tm` is unchanged).
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Surface_tracker_3(TriangleMesh& tm, const NamedParameters& np = parameters::default_values()) : tm_(tm)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    h_ = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), 0.0));
    if(!(h_ >= 0) || !std::isfinite(h_) || (h_ == 0 && !parameters::is_default_parameter<NamedParameters, internal_np::target_edge_length_t>::value))
      internal::throw_invalid_argument(where_, "parameter 'target_edge_length' must be positive");
    keep_ = bool(choose_parameter(get_parameter(np, internal_np::keep_connectivity), true));
    predict_ = bool(choose_parameter(get_parameter(np, internal_np::motion_prediction), true));
    topology_ = bool(choose_parameter(get_parameter(np, internal_np::topology_changes), true));
    iterations_ = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1000u));
    if(iterations_ == 0)
      internal::throw_invalid_argument(where_, "parameter 'number_of_iterations' must be positive");
    tolerance_ = double(choose_parameter(get_parameter(np, internal_np::convergence_tolerance), 1e-3));
    internal::check_non_negative(tolerance_, where_, "convergence_tolerance");
    cfl_ = double(choose_parameter(get_parameter(np, internal_np::cfl_number), 0.25));
    if(!(cfl_ > 0 && cfl_ <= 1))
      internal::throw_invalid_argument(where_, "parameter 'cfl_number' must be in (0, 1]");
    velocity_ = double(choose_parameter(get_parameter(np, internal_np::velocity), 1.0));
    internal::check_positive(velocity_, where_, "velocity");
    sigma_ = double(choose_parameter(get_parameter(np, internal_np::smoothing_sigma), 0.0));
    if(!(sigma_ >= 0) || !std::isfinite(sigma_) || (sigma_ == 0 && !parameters::is_default_parameter<NamedParameters, internal_np::smoothing_sigma_t>::value))
      internal::throw_invalid_argument(where_, "parameter 'smoothing_sigma' must be positive");
    // the flow checks the mesh (closed, triangles, finite, outward) without changing it
    try {
      Intelligent_flow_3<TriangleMesh, Constant_speed, ConcurrencyTag> check(tm_, Constant_speed(0), flow_parameters());
      h_ = check.target_edge_length();
    } catch(const std::invalid_argument& e) {
      const std::string what = e.what();
      const std::size_t colon = what.find(": ");
      internal::throw_invalid_argument(where_, colon == std::string::npos ? what : what.substr(colon + 2));
    }
    centroid_ = area_centroid();
  }
  /// @}

  /// \name Tracking
  /// @{

  /*!
    Moves the surface to the frame whose speed is `speed` (a model of `SpeedFunction`, see
    `Intelligent_flow_3`), the vertices kept in `domain`: the motion prediction, then
    `Intelligent_flow_3::run()` with `visitor` until the surface is stationary. `track()` calls
    it for an image.

    \throws std::invalid_argument when the surface leaves `domain` before the flow (the mesh is
    unchanged), and what `Intelligent_flow_3::step()` throws.
  */
  template <class SpeedFunction, class Visitor = Default_visitor>
  Tracked_frame track_speed(const SpeedFunction& speed, const CGAL::Bbox_3& domain = unbounded(), Visitor&& visitor = Visitor())
  {
    const auto start = std::chrono::steady_clock::now();
    Tracked_frame report;
    report.frame = frames_.size();
    if(!inside(bbox_of_mesh(), domain))
      internal::throw_invalid_argument(where_, "the surface of the previous frame is not inside the frame's domain");
    const std::vector<vertex_descriptor> before(vertices(tm_).begin(), vertices(tm_).end());
    const std::vector<face_descriptor> faces_before(faces(tm_).begin(), faces(tm_).end());
    const std::array<double, 3> previous = centroid_;
    auto vpm = get(CGAL::vertex_point, tm_);
    std::vector<Point_3> positions;
    positions.reserve(before.size());
    CGAL::Bbox_3 b;
    for(vertex_descriptor v : before) {
      positions.push_back(get(vpm, v));
      b += positions.back().bbox();
    }
    // the previous surface moved by `m`, when that stays in the domain
    auto start_from = [&](const std::array<double, 3>& m) {
      const bool fits = inside(CGAL::Bbox_3(b.xmin() + m[0], b.ymin() + m[1], b.zmin() + m[2], b.xmax() + m[0],
                                            b.ymax() + m[1], b.zmax() + m[2]), domain);
      const Vector_3 t(m[0], m[1], m[2]);
      for(std::size_t i = 0; i < before.size(); ++i)
        put(vpm, before[i], fits ? positions[i] + t : positions[i]);
      report.prediction = fits ? m : std::array<double, 3>{{0, 0, 0}};
    };
    if(predict_ && !frames_.empty())
      start_from(frames_.back().motion);
    for(int run = 0;; ++run) {
      Intelligent_flow_3<TriangleMesh, SpeedFunction, ConcurrencyTag> flow(tm_, speed, flow_parameters(domain));
      const Intelligent_flow_status s = flow.run(visitor);
      report.steps += s.steps;
      report.topology_changes += s.re_extractions;
      report.converged = s.converged;
      report.cancelled = s.cancelled;
      const std::vector<vertex_descriptor> after(vertices(tm_).begin(), vertices(tm_).end());
      const std::vector<face_descriptor> faces_after(faces(tm_).begin(), faces(tm_).end());
      report.correspondence = s.re_extractions == 0 && s.removed_specks == 0 && !s.vanished && before == after &&
                              faces_before == faces_after;
      centroid_ = area_centroid();
      double off = 0;
      for(std::size_t a = 0; a < 3; ++a) {
        report.motion[a] = centroid_[a] - previous[a];
        off += CGAL::square(report.motion[a] - report.prediction[a]);
      }
      // the normal flow moves the vertices along the normals only: when the object moved away from
      // the prediction, the frame is run again from the previous surface moved by the measured
      // motion, so that the vertices follow the object's translation
      if(!predict_ || run > 0 || s.cancelled || !report.correspondence || !(std::sqrt(off) > 0.25 * h_))
        break;
      start_from(report.motion);
    }
    report.vertices = std::size_t(vertices(tm_).size());
    report.faces = std::size_t(faces(tm_).size());
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    frames_.push_back(report);
    return report;
  }

  /*!
    Moves the surface to the image `frame`: `track_speed()` with the speed
    `make_image_surface_speed(frame, iso, velocity, smoothing_sigma)` in the image's bounding box.

    \throws std::invalid_argument when `iso` is not finite, the image is constant, or the surface is
    not inside the image's bounding box (the mesh is unchanged).
  */
  template <class GeomTraits, class Visitor = Default_visitor>
  Tracked_frame track(const Image_field_3<GeomTraits>& frame, double iso, Visitor&& visitor = Visitor())
  {
    if(!std::isfinite(iso))
      internal::throw_invalid_argument(where_, "parameter 'iso' must be finite");
    const auto& sp = frame.spacing();
    const double sigma = sigma_ > 0 ? sigma_ : (std::min)({sp[0], sp[1], sp[2]});
    return track_speed(make_image_surface_speed(frame, iso, velocity_, sigma), frame.bbox(), visitor);
  }
  /// @}

  /// \name Access
  /// @{

  /// The tracked mesh.
  const TriangleMesh& mesh() const { return tm_; }
  /// The reports of the frames tracked so far.
  const std::vector<Tracked_frame>& frames() const { return frames_; }
  /// The target edge length of the flow.
  double target_edge_length() const { return h_; }
  /// @}

private:
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  static constexpr const char* where_ = "Surface_tracker_3";

  static CGAL::Bbox_3 unbounded()
  {
    const double inf = std::numeric_limits<double>::infinity();
    return CGAL::Bbox_3(-inf, -inf, -inf, inf, inf, inf);
  }
  static bool inside(const CGAL::Bbox_3& b, const CGAL::Bbox_3& domain)
  {
    return b.xmin() >= domain.xmin() && b.ymin() >= domain.ymin() && b.zmin() >= domain.zmin() &&
           b.xmax() <= domain.xmax() && b.ymax() <= domain.ymax() && b.zmax() <= domain.zmax();
  }
  CGAL::Bbox_3 bbox_of_mesh() const
  {
    CGAL::Bbox_3 b;
    for(auto v : vertices(tm_))
      b += get(CGAL::vertex_point, tm_, v).bbox();
    return b;
  }
  // the centroid of the surface, its triangles weighted by their areas
  std::array<double, 3> area_centroid() const
  {
    std::array<double, 3> c = {{0, 0, 0}};
    double area = 0;
    for(auto f : faces(tm_)) {
      const auto h = halfedge(f, tm_);
      const Point_3& a = get(CGAL::vertex_point, tm_, source(h, tm_));
      const Point_3& b = get(CGAL::vertex_point, tm_, target(h, tm_));
      const Point_3& d = get(CGAL::vertex_point, tm_, target(next(h, tm_), tm_));
      const double w = std::sqrt(CGAL::to_double(CGAL::cross_product(b - a, d - a).squared_length())) / 2;
      c[0] += w * CGAL::to_double(a.x() + b.x() + d.x()) / 3;
      c[1] += w * CGAL::to_double(a.y() + b.y() + d.y()) / 3;
      c[2] += w * CGAL::to_double(a.z() + b.z() + d.z()) / 3;
      area += w;
    }
    if(area > 0)
      for(double& x : c)
        x /= area;
    return c;
  }
  auto flow_parameters(const CGAL::Bbox_3& domain = unbounded()) const
  {
    auto np = parameters::domain(domain, parameters::keep_connectivity(keep_,
              parameters::topology_changes(topology_,
              parameters::convergence_tolerance(tolerance_,
              parameters::cfl_number(cfl_, CGAL::parameters::number_of_iterations(iterations_).sharpness_angle(0.0))))));
    return h_ > 0 ? parameters::target_edge_length(h_, np) : parameters::target_edge_length(mean_edge_length(), np);
  }
  double mean_edge_length() const
  {
    double sum = 0;
    std::size_t n = 0;
    for(auto e : edges(tm_)) {
      const auto h = halfedge(e, tm_);
      sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(CGAL::vertex_point, tm_, source(h, tm_)),
                                                              get(CGAL::vertex_point, tm_, target(h, tm_)))));
      ++n;
    }
    return n > 0 ? sum / double(n) : 0.0;
  }

  TriangleMesh& tm_;
  double h_ = 0, tolerance_ = 1e-3, cfl_ = 0.25, velocity_ = 1, sigma_ = 0;
  unsigned iterations_ = 1000;
  bool keep_ = true, predict_ = true, topology_ = true;
  std::array<double, 3> centroid_ = {{0, 0, 0}};
  std::vector<Tracked_frame> frames_;
};

/*!
  \ingroup PkgDeformableSurfaceModels

  Tracks the surface of an object through the 3D images `frames` (a range of `Image_field_3`):
  `Surface_tracker_3::track()` on each frame in turn, a copy of the mesh after each frame put to
  `out` (an output iterator of `TriangleMesh`).

  When `tm` is empty, the first frame is segmented first: a seed ball in each component of its
  voxels above `iso` (`automatic_seed_spheres()`), grown by `evolve_surface()` with the
  `target_edge_length` (default: two voxel sides of the first frame) and the full relaxation; the
  first frame's report then has no correspondence. Otherwise `tm` is the surface before the first
  frame. The named parameters are those of `Surface_tracker_3`, and:

  \tparam ConcurrencyTag the concurrency tag of the flows (`Surface_tracker_3`, `evolve_surface()`);
  the result does not depend on it.

  \cgalNamedParamsBegin
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called after every step of the flow of the segmentation (when `tm` is
        empty) and of every frame; returning `false` stops the sequence there (during the
        segmentation: `tm` is the surface segmented so far, and no frame is tracked)}
      \cgalParamType{a model of `Visitor`}
      \cgalParamDefault{`Default_visitor`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument when `frames` is empty, `iso` is not finite, `tm` is empty and the
  first frame has no voxel above `iso`, or what `Surface_tracker_3` throws (`tm` is unchanged
  when the error is found before the first frame).
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class ImageRange, class TriangleMesh, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
Shape_tracking_status track_surface(const ImageRange& frames, double iso, TriangleMesh& tm, OutputIterator out,
                                    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  constexpr const char* where = "track_surface";
  const auto start = std::chrono::steady_clock::now();
  if(std::begin(frames) == std::end(frames))
    internal::throw_invalid_argument(where, "there are no frames");
  if(!std::isfinite(iso))
    internal::throw_invalid_argument(where, "parameter 'iso' must be finite");
  auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Default_visitor());
  Shape_tracking_status status;
  bool segmented = false, go_on = true;
  // the caller's visitor, and whether it asked to stop
  auto stop_aware = [&](const Step_report& r) {
    go_on = internal::visit_step(visitor, r);
    return go_on;
  };
  if(is_empty(tm)) {
    const auto& first = *std::begin(frames);
    const auto& sp = first.spacing();
    const double voxel = (std::min)({sp[0], sp[1], sp[2]});
    const double h = double(choose_parameter(get_parameter(np, internal_np::target_edge_length), 2 * voxel));
    internal::check_positive(h, where, "target_edge_length");
    const auto seeds = automatic_seed_spheres(first, iso, std::numeric_limits<double>::infinity());
    if(seeds.empty())
      internal::throw_invalid_argument(where, "the first frame has no voxel above 'iso' to segment");
    TriangleMesh seeded;
    for(const auto& s : seeds)
      add_seed_sphere(seeded, s.center(), std::sqrt(CGAL::to_double(s.squared_radius())), (std::min)(h, std::sqrt(CGAL::to_double(s.squared_radius()))));
    const double v = double(choose_parameter(get_parameter(np, internal_np::velocity), 1.0));
    internal::check_positive(v, where, "velocity");
    evolve_surface<ConcurrencyTag>(seeded, make_image_surface_speed(first, iso, v, voxel),
                                   parameters::target_edge_length(h, parameters::domain(first.bbox(),
                                     CGAL::parameters::sharpness_angle(0.0).visitor(std::ref(stop_aware)))));
    // a compact copy (a surface mesh keeps the elements that the flow removed)
    TriangleMesh compact;
    CGAL::copy_face_graph(seeded, compact);
    tm = compact;
    segmented = true;
    if(!go_on) {
      status.cancelled = true;
      status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return status;
    }
  }
  Surface_tracker_3<TriangleMesh, ConcurrencyTag> tracker(tm, np);
  bool first = true;
  for(const auto& frame : frames) {
    Tracked_frame f = tracker.track(frame, iso, stop_aware);
    if(first && segmented)
      f.correspondence = false;
    first = false;
    status.frames_with_correspondence += f.correspondence ? 1 : 0;
    status.frames.push_back(f);
    *out++ = tm;
    if(!go_on) {
      status.cancelled = true;
      break;
    }
  }
  status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
