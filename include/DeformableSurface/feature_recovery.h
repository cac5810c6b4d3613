// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_FEATURE_RECOVERY_H
#define CGAL_DEFORMABLE_SURFACE_FEATURE_RECOVERY_H

/// \file feature_recovery.h
/// Recovery of the sharp edges and corners that a smooth deformation or a smooth reconstruction
/// rounded off: the mesh is cut along the intersection lines of the planes found around them.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/subdivision_hosts.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceSubdivision
  What `recover_sharp_features()` did.
*/
struct Feature_recovery_report
{
  std::size_t feature_vertices = 0;   ///< vertices with two or three planes around them (near a sharp edge or a corner)
  std::size_t corners = 0;            ///< vertices moved onto a corner (the meeting point of three planes)
  std::size_t snapped_vertices = 0;   ///< vertices moved onto a sharp edge
  std::size_t inserted_vertices = 0;  ///< vertices inserted on a sharp edge (edges across it split there)
  std::size_t flattened_vertices = 0; ///< vertices near a sharp edge moved onto the plane of their side
  std::size_t collapsed_edges = 0;    ///< short edges of a sharp edge collapsed
  std::size_t sharp_edges = 0;        ///< edges of the result on a sharp edge (both ends on it, dihedral angle above the threshold)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Feature_plane
{
  Eigen::Vector3d n; // unit normal
  double d = 0;      // n . x = d on the plane
  double distance(const Eigen::Vector3d& x) const { return n.dot(x) - d; }
};

// The planes around a vertex: one (a smooth region), two (a sharp edge) or three (a corner).
struct Feature_model
{
  int count = 0;
  std::array<Feature_plane, 3> planes;

  // whether a unit triangle normal n fits the planes: close to one of them, and within the cone of
  // their normals (a folded triangle near a corner can be close to one plane but face away from another)
  bool faces_along(const Eigen::Vector3d& n) const
  {
    double agree = -1;
    for(int i = 0; i < count; ++i)
      agree = (std::max)(agree, planes[i].n.dot(n));
    if(!(agree > 0.5))
      return false;
    for(int k = 0; k < count; ++k) {
      double lowest = 1;
      for(int j = 0; j < count; ++j)
        lowest = (std::min)(lowest, planes[j].n.dot(planes[k].n));
      if(planes[k].n.dot(n) < lowest - 0.3)
        return false;
    }
    return true;
  }

  int side(const Eigen::Vector3d& x) const
  {
    int best = 0;
    for(int i = 1; i < count; ++i)
      if(std::abs(planes[i].distance(x)) < std::abs(planes[best].distance(x)))
        best = i;
    return best;
  }
};

// The point of the intersection line of the planes a and b closest to x.
inline Eigen::Vector3d closest_on_line(const Feature_plane& a, const Feature_plane& b, const Eigen::Vector3d& x)
{
  const double c = a.n.dot(b.n), det = 1 - c * c;
  const double ra = a.distance(x), rb = b.distance(x);
  const double la = (ra - c * rb) / det, lb = (rb - c * ra) / det;
  return x - la * a.n - lb * b.n;
}

// The meeting point of the three planes of m, false when they do not meet at one point.
inline bool corner_point(const Feature_model& m, Eigen::Vector3d& x)
{
  Eigen::Matrix3d n;
  Eigen::Vector3d d;
  for(int i = 0; i < 3; ++i) {
    n.row(i) = m.planes[i].n.transpose();
    d[i] = m.planes[i].d;
  }
  if(std::abs(n.determinant()) < 0.2)
    return false;
  x = n.inverse() * d;
  return true;
}

// The point of the line of the planes i and j of m closest to x; around a corner, the line stops
// at the corner: a point beyond it (on the other side of the third plane than x) goes to the corner.
inline Eigen::Vector3d onto_line(const Feature_model& m, int i, int j, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d y = closest_on_line(m.planes[i], m.planes[j], x);
  Eigen::Vector3d corner;
  if(m.count == 3) {
    const int k = 3 - i - j;
    if(m.planes[k].distance(y) * m.planes[k].distance(x) < 0 && corner_point(m, corner))
      return corner;
  }
  return y;
}

// The projection of x onto the plane i of m; a projection beyond another plane (on its other side
// than x) goes to their line instead.
inline Eigen::Vector3d onto_plane(const Feature_model& m, int i, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d y = x - m.planes[i].distance(x) * m.planes[i].n;
  for(int k = 0; k < m.count; ++k)
    if(k != i && m.planes[k].distance(y) * m.planes[k].distance(x) < 0)
      return onto_line(m, i, k, x);
  return y;
}

// Finds the planes around a vertex from its flat faces (those whose normal agrees with the normals
// of their neighbours: the faces of a rounded edge are not flat, nor are those of a curved region):
// their normals are clustered (mean shift with a window of half the feature angle, the largest
// cluster first), and the clusters that are coplanar, large, and at least the feature angle apart
// make the planes.
class Feature_model_builder
{
public:
  struct Face_sample
  {
    Eigen::Vector3d n, c; // unit normal, centroid
    double area;
    bool flat;
  };

  Feature_model_builder(double feature_angle_degrees, double planarity)
    : cos_window_(std::cos(0.5 * feature_angle_degrees * M_PI / 180)),
      cos_feature_(std::cos(feature_angle_degrees * M_PI / 180)), planarity_(planarity)
  {
  }

  Feature_model operator()(const std::vector<Face_sample>& faces)
  {
    Feature_model model;
    double total = 0;
    for(const auto& f : faces)
      total += f.area;
    if(faces.empty() || !(total > 0))
      return model;
    free_.resize(faces.size());
    for(std::size_t i = 0; i < faces.size(); ++i)
      free_[i] = faces[i].flat;
    auto member = [&](std::size_t j, const Eigen::Vector3d& n) { return free_[j] && n.dot(faces[j].n) >= cos_window_; };
    double clustered = 0;
    int count = 0;
    for(; count < 3; ++count) {
      // the seed: the free face with the most free area within the window of its normal
      std::size_t seed = faces.size();
      double best = 0;
      for(std::size_t i = 0; i < faces.size(); ++i) {
        if(!free_[i])
          continue;
        double a = 0;
        for(std::size_t j = 0; j < faces.size(); ++j)
          if(member(j, faces[i].n))
            a += faces[j].area;
        if(a > best) {
          best = a;
          seed = i;
        }
      }
      if(seed == faces.size() || best < min_fraction * total)
        break;
      Eigen::Vector3d mean = faces[seed].n;
      for(int it = 0; it < 5; ++it) {
        Eigen::Vector3d s = Eigen::Vector3d::Zero();
        for(std::size_t j = 0; j < faces.size(); ++j)
          if(member(j, mean))
            s += faces[j].area * faces[j].n;
        if(!(s.norm() > 0))
          break;
        mean = s.normalized();
      }
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      double a = 0;
      for(std::size_t j = 0; j < faces.size(); ++j)
        if(member(j, mean)) {
          c += faces[j].area * faces[j].c;
          a += faces[j].area;
        }
      if(a < min_fraction * total)
        break;
      c /= a;
      bool coplanar = true;
      for(std::size_t j = 0; j < faces.size(); ++j)
        if(member(j, mean)) {
          free_[j] = 0;
          coplanar = coplanar && std::abs(mean.dot(faces[j].c - c)) <= planarity_;
        }
      bool distinct = true;
      for(int k = 0; k < count; ++k)
        distinct = distinct && model.planes[k].n.dot(mean) <= cos_feature_ && model.planes[k].n.dot(mean) >= max_opposition;
      if(!coplanar || !distinct)
        break;
      model.planes[count].n = mean;
      model.planes[count].d = mean.dot(c);
      clustered += a;
    }
    // a sharp edge leaves little area between its planes (a smooth bend spreads the normals)
    if(count >= 2 && clustered < min_clustered * total)
      count = 1;
    model.count = count;
    return model;
  }

  static constexpr double min_fraction = 0.05;   // of the area around the vertex, for a plane
  static constexpr double min_clustered = 0.15;  // of the area around the vertex, on the planes (the rest is rounded)
  static constexpr double max_opposition = -0.8; // planes closer to opposite (a thin plate) do not make an edge

private:
  double cos_window_, cos_feature_, planarity_;
  std::vector<char> free_;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDeformableSurfaceSubdivision

  Recovers the sharp edges and corners of the triangle mesh `tm` that a smoothing deformation
  rounded off (a surface flow regularized by its mean curvature, a marching-cubes or a Poisson
  surface): the feature-aware step of the levels-of-detail toolkit.

  1. **Planes.** A face is flat when its normal is within a sixteenth of the `sharpness_angle` of
     its neighbours' normals (the faces of a rounded edge are not, nor are those of a curved
     region). Around every vertex, the normals of the flat faces within `neighbor_radius`
     (connected to the vertex, centroid in the ball) are clustered by mean shift (a window of half
     the `sharpness_angle`, the largest cluster first); two or three clusters that are coplanar
     (within 5% of a mean edge length), each at least 5% of the area around the vertex, together
     at least 15% of it, and whose normals are at least the `sharpness_angle` apart (and not nearly
     opposite: the two sides of a thin plate), are the planes of a sharp edge or a corner there.
  2. **Snapping.** A vertex within a mean edge length of the meeting point of three planes moves
     onto it (the closest first, one per ring); a corner that no vertex could take gets a new
     vertex, in the face nearest to it around a vertex within two edge lengths. A vertex within
     3/10 of a mean edge length of the line of two planes moves onto the line; every other vertex
     with planes moves onto the plane of its side (its nearest plane), when within half a mean edge
     length of it. A line stops at a corner and a plane at a line, so nothing is pushed past a
     corner.
  3. **Cutting.** An edge whose ends are on two sides crosses their line where it is as far from
     one plane as from the other. A crossing within a fifth of the edge from an end moves that end
     onto the line; the others are inserted on their edges, the two crossing points of each face
     are joined by an edge, the rest of the face is triangulated by the best fan from a crossing
     point, and then all crossing points move onto the line at once. So every triangle cut by the
     line has the piece of the line as an edge: the sharp edge is a chain of mesh edges.
  4. **Quality.** Edges of a line shorter than 0.35 mean edge length collapse to their midpoint;
     then, three times, the points of a line slide along it and the vertices of a plane (whose
     neighbours all lie on it) slide in it, to the centroid of their neighbours: the shape does
     not change.

  No move is made that would make a triangle degenerate or fold it (its normal must be close to a
  plane of the vertex and within the cone of their normals). The regions without two planes are
  left as they are, so a smooth surface is unchanged.

  \tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadWritePropertyMap`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{sharpness_angle}
      \cgalParamDescription{the smallest angle, in degrees, between the normals of two planes meeting
        at a sharp edge (between 10 and 150)}
      \cgalParamType{`double`}
      \cgalParamDefault{40}
    \cgalParamNEnd
    \cgalParamNBegin{neighbor_radius}
      \cgalParamDescription{the radius of the neighbourhood in which the planes are found}
      \cgalParamType{`double`}
      \cgalParamDefault{3 times the mean edge length}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{output: the edges of the result on a sharp edge are set to `true`
        (to be kept by the relaxation and the subdivision); the others are left as they are}
      \cgalParamType{a model of `ReadWritePropertyMap` from edges to `bool`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws std::invalid_argument if `tm` is not a triangle mesh, a vertex has a coordinate that is not
  finite, or a parameter is out of range (`tm` is unchanged).
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Feature_recovery_report recover_sharp_features(TriangleMesh& tm,
                                               const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Vec = Eigen::Vector3d;
  const char* where = "recover_sharp_features";

  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tm));
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  auto constrained = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained), internal::No_edge_tags());

  Feature_recovery_report report;
  if(!CGAL::is_triangle_mesh(tm))
    internal::throw_invalid_argument(where, "the mesh is not a triangle mesh");
  for(vertex_descriptor v : vertices(tm))
    if(!internal::is_finite_point_3(get(vpm, v)))
      internal::throw_invalid_argument(where, "a vertex has a coordinate that is not finite");
  const double angle = double(choose_parameter(get_parameter(np, CGAL::internal_np::sharpness_angle), 40.0));
  if(!(angle >= 10 && angle <= 150))
    internal::throw_invalid_argument(where, "parameter 'sharpness_angle' must be between 10 and 150 degrees");
  if(faces(tm).empty())
    return report;

  auto to_vec = [](const Point& p) { return Vec(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); };
  auto pos = [&](vertex_descriptor v) { return to_vec(get(vpm, v)); };
  auto to_point = [](const Vec& x) { return Point(x[0], x[1], x[2]); };
  double mean_edge = 0;
  std::size_t ne = 0;
  for(auto e : edges(tm)) {
    mean_edge += (pos(source(e, tm)) - pos(target(e, tm))).norm();
    ++ne;
  }
  mean_edge /= double(ne);
  const double radius = double(choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), 3 * mean_edge));
  internal::check_positive(radius, where, "neighbor_radius");
  if(!(mean_edge > 0))
    return report;

  // 1. the planes around every vertex
  auto face_id = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  std::vector<face_descriptor> face_list;
  std::vector<typename internal::Feature_model_builder::Face_sample> samples;
  for(auto f : faces(tm)) {
    put(face_id, f, face_list.size());
    face_list.push_back(f);
    const halfedge_descriptor h = halfedge(f, tm);
    const Vec a = pos(source(h, tm)), b = pos(target(h, tm)), c = pos(target(next(h, tm), tm));
    const Vec cr = (b - a).cross(c - a);
    const double n = cr.norm();
    samples.push_back({n > 0 ? Vec(cr / n) : Vec(0, 0, 0), (a + b + c) / 3, 0.5 * n, false});
  }
  // a flat face: its normal within a sixteenth of the sharpness angle of its neighbours'
  const double cos_flat = std::cos(angle / 16 * M_PI / 180);
  for(std::size_t i = 0; i < face_list.size(); ++i) {
    bool flat = samples[i].area > 0;
    for(auto g : CGAL::halfedges_around_face(halfedge(face_list[i], tm), tm)) {
      const auto o = opposite(g, tm);
      flat = flat && (is_border(o, tm) || samples[i].n.dot(samples[get(face_id, face(o, tm))].n) >= cos_flat);
    }
    samples[i].flat = flat;
  }
  auto vertex_model = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  std::vector<internal::Feature_model> models;
  {
    internal::Feature_model_builder build(angle, 0.05 * mean_edge);
    std::vector<std::size_t> stamp(face_list.size(), std::size_t(-1));
    std::vector<std::size_t> region;
    std::vector<typename internal::Feature_model_builder::Face_sample> around;
    std::size_t vi = 0;
    for(auto v : vertices(tm)) {
      put(vertex_model, v, -1);
      ++vi;
      if(halfedge(v, tm) == GT::null_halfedge())
        continue;
      const Vec p = pos(v);
      region.clear();
      for(auto f : CGAL::faces_around_target(halfedge(v, tm), tm))
        if(f != GT::null_face() && stamp[get(face_id, f)] != vi) {
          stamp[get(face_id, f)] = vi;
          region.push_back(get(face_id, f));
        }
      for(std::size_t k = 0; k < region.size(); ++k) {
        const face_descriptor f = face_list[region[k]];
        for(auto g : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
          const auto o = opposite(g, tm);
          if(is_border(o, tm))
            continue;
          const std::size_t j = get(face_id, face(o, tm));
          if(stamp[j] != vi && (samples[j].c - p).norm() <= radius) {
            stamp[j] = vi;
            region.push_back(j);
          }
        }
      }
      // smooth (all normals within the window of the first): nothing to cluster
      bool spread = false;
      for(std::size_t j : region)
        spread = spread || samples[j].n.dot(samples[region.front()].n) < std::cos(0.5 * angle * M_PI / 180);
      if(!spread)
        continue;
      around.clear();
      for(std::size_t j : region)
        around.push_back(samples[j]);
      const internal::Feature_model m = build(around);
      if(m.count >= 2) {
        put(vertex_model, v, int(models.size()));
        models.push_back(m);
      }
    }
  }
  report.feature_vertices = models.size();
  if(models.empty())
    return report;

  // the state of a vertex: free, on a sharp edge (between planes a and b of its model), or a corner
  auto on_feature = get(CGAL::dynamic_vertex_property_t<char>(), tm);
  for(auto v : vertices(tm))
    put(on_feature, v, 0);

  // whether v can move to x: no triangle around it degenerates or folds. (A triangle cut by a line
  // turns from the rounded part to one of the planes, so its normal is checked against the planes
  // of the model of v rather than against its old normal.)
  auto valid_at = [&](vertex_descriptor v, const Vec& x, const Vec& old) {
    const int id = get(vertex_model, v);
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      if(is_border(h, tm))
        continue;
      const Vec a = pos(source(h, tm)), b = pos(target(next(h, tm), tm));
      const Vec before = (old - a).cross(b - a), after = (x - a).cross(b - a); // (a, v, b) is a face
      const double n = after.norm();
      if(!(n > 1e-3 * mean_edge * mean_edge))
        return false;
      if(id >= 0 ? !models[id].faces_along(after / n) : !(before.dot(after) > 0.5 * before.norm() * n))
        return false;
    }
    return true;
  };
  auto try_move = [&](vertex_descriptor v, const Vec& x) {
    if(!valid_at(v, x, pos(v)))
      return false;
    put(vpm, v, to_point(x));
    return true;
  };

  // 2. corners, then vertices close to a line
  {
    std::vector<std::pair<double, vertex_descriptor>> candidates;
    for(auto v : vertices(tm)) {
      const int id = get(vertex_model, v);
      Vec x;
      if(id >= 0 && models[id].count == 3 && internal::corner_point(models[id], x) &&
         (x - pos(v)).norm() <= 2 * mean_edge)
        candidates.emplace_back((x - pos(v)).norm(), v);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for(const auto& c : candidates) {
      bool free_ring = true;
      for(auto w : CGAL::vertices_around_target(c.second, tm))
        free_ring = free_ring && get(on_feature, w) != 2;
      Vec x;
      internal::corner_point(models[get(vertex_model, c.second)], x);
      if(free_ring && c.first <= mean_edge && try_move(c.second, x)) {
        put(on_feature, c.second, 2);
        ++report.corners;
      }
    }
    // a corner that no vertex could take (it is cut off by more than an edge): a new vertex there,
    // in the face of the candidate that is nearest to it
    std::vector<Vec> taken;
    for(auto v : vertices(tm))
      if(get(on_feature, v) == 2)
        taken.push_back(pos(v));
    for(const auto& c : candidates) {
      Vec x;
      internal::corner_point(models[get(vertex_model, c.second)], x);
      bool free_corner = true;
      for(const Vec& t : taken)
        free_corner = free_corner && (t - x).norm() > mean_edge;
      if(!free_corner)
        continue;
      face_descriptor best = GT::null_face();
      double nearest = std::numeric_limits<double>::infinity();
      for(auto f : CGAL::faces_around_target(halfedge(c.second, tm), tm)) {
        if(f == GT::null_face())
          continue;
        Vec centroid = Vec::Zero();
        for(auto w : CGAL::vertices_around_face(halfedge(f, tm), tm))
          centroid += pos(w) / 3;
        if((centroid - x).norm() < nearest) {
          nearest = (centroid - x).norm();
          best = f;
        }
      }
      if(best == GT::null_face())
        continue;
      // (the triangles to the corner span its lines until the lines are cut: they need only not
      // turn over the face)
      bool valid = true;
      {
        const halfedge_descriptor g0 = halfedge(best, tm);
        const Vec a0 = pos(source(g0, tm)), b0 = pos(target(g0, tm)), c0 = pos(target(next(g0, tm), tm));
        const Vec face_normal = (b0 - a0).cross(c0 - a0);
        for(auto g : CGAL::halfedges_around_face(g0, tm)) {
          const Vec a = pos(source(g, tm)), b = pos(target(g, tm));
          const Vec n = (b - a).cross(x - a);
          valid = valid && n.norm() > 1e-3 * mean_edge * mean_edge && n.dot(face_normal) > 0;
        }
      }
      if(!valid)
        continue;
      const vertex_descriptor cv = target(CGAL::Euler::add_center_vertex(halfedge(best, tm), tm), tm);
      put(vpm, cv, to_point(x));
      put(vertex_model, cv, get(vertex_model, c.second));
      put(on_feature, cv, 2);
      taken.push_back(x);
      ++report.corners;
    }
  }
  // the line nearest to x among the lines of m through its plane `side`
  auto nearest_line = [&](const internal::Feature_model& m, const Vec& x, int& other) {
    const int side = m.side(x);
    double best = std::numeric_limits<double>::infinity();
    Vec y = x;
    for(int j = 0; j < m.count; ++j) {
      if(j == side)
        continue;
      const Vec z = internal::onto_line(m, side, j, x);
      if((z - x).norm() < best) {
        best = (z - x).norm();
        y = z;
        other = j;
      }
    }
    return y;
  };
  for(auto v : vertices(tm)) {
    const int id = get(vertex_model, v);
    if(id < 0 || get(on_feature, v))
      continue;
    int other = 0;
    const Vec y = nearest_line(models[id], pos(v), other);
    if((y - pos(v)).norm() <= 0.3 * mean_edge && try_move(v, y)) {
      put(on_feature, v, 1);
      ++report.snapped_vertices;
    }
  }

  // the other vertices near a line onto the plane of their side (so that the edges across the
  // line pass close to it)
  for(auto v : vertices(tm)) {
    const int id = get(vertex_model, v);
    if(id < 0 || get(on_feature, v))
      continue;
    const internal::Feature_model& m = models[id];
    const Vec p = pos(v);
    const internal::Feature_plane& plane = m.planes[m.side(p)];
    if(std::abs(plane.distance(p)) <= 0.5 * mean_edge && try_move(v, internal::onto_plane(m, m.side(p), p)))
      ++report.flattened_vertices;
  }

  // 3. the edges across a line are cut where they cross it: the crossing points are inserted on
  // the edges (a crossing near an end moves that end onto the line instead), the two crossing
  // points of a face are joined, the rest of the face is triangulated, and only then do the
  // crossing points move onto the line, so that every triangle cut by the line has the piece of
  // the line as an edge.
  struct Crossing
  {
    edge_descriptor e;
    double t;
    Vec target;
  };
  const double cos_half = std::cos(0.5 * angle * M_PI / 180);
  auto crossings = [&]() {
    std::vector<Crossing> out;
    for(edge_descriptor e : edges(tm)) {
      const halfedge_descriptor h = halfedge(e, tm);
      const vertex_descriptor a = source(h, tm), b = target(h, tm);
      const int ia = get(vertex_model, a), ib = get(vertex_model, b);
      if(get(on_feature, a) || get(on_feature, b) || ia < 0 || ib < 0)
        continue;
      // each end on the side of its nearest plane, in its own model; the planes of the crossing
      // from the model of the first end
      const internal::Feature_model& m = models[ia];
      const Vec pa = pos(a), pb = pos(b);
      const Vec nb = models[ib].planes[models[ib].side(pb)].n;
      const int sa = m.side(pa);
      int sb = 0;
      for(int i = 1; i < m.count; ++i)
        if(m.planes[i].n.dot(nb) > m.planes[sb].n.dot(nb))
          sb = i;
      if(sa == sb || m.planes[sb].n.dot(nb) < cos_half)
        continue;
      // where |d_sa| = |d_sb| along the edge
      const double ga = std::abs(m.planes[sa].distance(pa)) - std::abs(m.planes[sb].distance(pa));
      const double gb = std::abs(m.planes[sa].distance(pb)) - std::abs(m.planes[sb].distance(pb));
      const double t = (ga - gb) != 0 ? std::clamp(ga / (ga - gb), 0.0, 1.0) : 0.5;
      const Vec x = pa + t * (pb - pa);
      const Vec y = internal::onto_line(m, sa, sb, x);
      if((y - x).norm() <= mean_edge) // else the line does not pass near the edge
        out.push_back({e, t, y});
    }
    return out;
  };
  for(const Crossing& c : crossings()) {
    if(c.t >= 0.2 && c.t <= 0.8)
      continue;
    const halfedge_descriptor h = halfedge(c.e, tm);
    const vertex_descriptor end = c.t < 0.2 ? source(h, tm) : target(h, tm);
    if(!get(on_feature, end) && (c.target - pos(end)).norm() <= 0.5 * mean_edge && try_move(end, c.target)) {
      put(on_feature, end, 1);
      ++report.snapped_vertices;
    }
  }
  std::vector<std::pair<vertex_descriptor, Vec>> inserted;
  std::vector<face_descriptor> cut_faces;
  for(const Crossing& c : crossings()) {
    // (an end that could not move: the crossing point stays clear of it)
    const halfedge_descriptor h = halfedge(c.e, tm);
    const Vec x = pos(source(h, tm)) + std::clamp(c.t, 0.2, 0.8) * (pos(target(h, tm)) - pos(source(h, tm)));
    const int id = get(vertex_model, source(h, tm));
    const halfedge_descriptor hv = CGAL::Euler::split_edge(h, tm); // target(hv): the new vertex, between source(h) and target(h)
    const vertex_descriptor nv = target(hv, tm);
    put(vpm, nv, to_point(x));
    put(vertex_model, nv, id);
    put(on_feature, nv, 3); // to move onto the line
    inserted.emplace_back(nv, c.target);
    for(auto g : {hv, opposite(hv, tm)})
      if(!is_border(g, tm))
        cut_faces.push_back(face(g, tm));
  }
  std::sort(cut_faces.begin(), cut_faces.end());
  cut_faces.erase(std::unique(cut_faces.begin(), cut_faces.end()), cut_faces.end());
  std::vector<halfedge_descriptor> pieces, ring;
  for(face_descriptor f : cut_faces) {
    // join the points of the line on the boundary of f (two, or three around a corner)
    ring.clear();
    for(auto g : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(get(on_feature, target(g, tm)))
        ring.push_back(g);
    pieces.clear();
    if(ring.size() == 2) {
      if(next(ring[0], tm) != ring[1] && next(ring[1], tm) != ring[0])
        pieces.push_back(CGAL::Euler::split_face(ring[0], ring[1], tm));
    } else if(ring.size() >= 3) {
      const halfedge_descriptor c = CGAL::Euler::add_center_vertex(halfedge(f, tm), tm);
      Vec centre = Vec::Zero();
      for(auto g : ring)
        centre += pos(target(g, tm));
      const vertex_descriptor cv = target(c, tm);
      put(vpm, cv, to_point(centre / double(ring.size())));
      put(vertex_model, cv, get(vertex_model, target(ring[0], tm)));
      put(on_feature, cv, 0);
      // onto the corner, or the line, of its model
      Vec corner;
      const int id = get(vertex_model, cv);
      if(id >= 0 && models[id].count == 3 && internal::corner_point(models[id], corner))
        inserted.emplace_back(cv, corner);
      else if(id >= 0)
        inserted.emplace_back(cv, internal::onto_line(models[id], 0, 1, pos(cv)));
    }
    // triangulate what is left by a fan from a point of the line (the points inserted on an edge
    // are still on it, so a diagonal between the two ends of that edge would be flat), the one
    // whose fan has the largest smallest angle
    std::vector<face_descriptor> todo{f};
    for(auto g : pieces)
      todo.push_back(face(opposite(g, tm), tm));
    auto angle_at = [](const Vec& o, const Vec& u, const Vec& w) {
      return std::atan2((u - o).cross(w - o).norm(), (u - o).dot(w - o));
    };
    for(face_descriptor g : todo) {
      std::vector<halfedge_descriptor> loop;
      for(auto k : CGAL::halfedges_around_face(halfedge(g, tm), tm))
        loop.push_back(k);
      if(loop.size() <= 3)
        continue;
      halfedge_descriptor apex = GT::null_halfedge();
      double best = -1;
      for(std::size_t i = 0; i < loop.size(); ++i) {
        if(!get(on_feature, target(loop[i], tm)))
          continue;
        // the fan from target(loop[i]): triangles (target(loop[i]), target(loop[i + k]), target(loop[i + k + 1]))
        const Vec o = pos(target(loop[i], tm));
        double q = M_PI;
        for(std::size_t k = 1; k + 1 < loop.size(); ++k) {
          const Vec u = pos(target(loop[(i + k) % loop.size()], tm)), w = pos(target(loop[(i + k + 1) % loop.size()], tm));
          q = (std::min)({q, angle_at(o, u, w), angle_at(u, w, o), angle_at(w, o, u)});
        }
        if(q > best) {
          best = q;
          apex = loop[i];
        }
      }
      if(apex == GT::null_halfedge())
        apex = loop.front();
      // cut off the triangles of the fan one by one
      // (split_face(apex, h) joins target(apex) to target(h); the triangle falls on the other side
      // of the new edge and apex stays on the boundary of the rest)
      for(std::size_t k = 3; k < loop.size(); ++k)
        CGAL::Euler::split_face(apex, next(next(apex, tm), tm), tm);
    }
  }
  // the crossing points move onto the line together (a triangle between two of them folds until
  // both have moved); those whose triangles are then invalid go back, until none is
  {
    std::vector<Vec> old(inserted.size());
    for(std::size_t i = 0; i < inserted.size(); ++i) {
      old[i] = pos(inserted[i].first);
      put(vpm, inserted[i].first, to_point(inserted[i].second));
      put(on_feature, inserted[i].first, 1);
    }
    std::vector<char> moved(inserted.size(), 1);
    for(bool changed = true; changed;) {
      changed = false;
      for(std::size_t i = 0; i < inserted.size(); ++i) {
        const vertex_descriptor v = inserted[i].first;
        if(moved[i] && !valid_at(v, pos(v), old[i])) {
          put(vpm, v, to_point(old[i]));
          put(on_feature, v, 0);
          moved[i] = 0;
          changed = true;
        }
      }
    }
    for(char m : moved)
      report.inserted_vertices += std::size_t(m);
  }

  // 4. mesh quality near the lines, without changing the shape: short edges of a line collapse to
  // their midpoint (on the line), then the points of a line slide along it and the vertices of a
  // plane (whose neighbours all lie on it) slide in it, to the centroid of their neighbours
  auto faces_valid_with = [&](vertex_descriptor a, vertex_descriptor b, const Vec& x) {
    // the faces around a and b but those of the edge (a, b), with a and b at x
    for(vertex_descriptor u : {a, b})
      for(auto h : CGAL::halfedges_around_target(halfedge(u, tm), tm)) {
        if(is_border(h, tm))
          continue;
        const vertex_descriptor p = source(h, tm), q = target(next(h, tm), tm);
        if(p == a || p == b || q == a || q == b)
          continue;
        const Vec n = (x - pos(p)).cross(pos(q) - pos(p));
        if(!(n.norm() > 1e-3 * mean_edge * mean_edge))
          return false;
        const int id = get(vertex_model, u);
        if(id < 0 || !models[id].faces_along(n / n.norm()))
          return false;
      }
    return true;
  };
  {
    // the short edges of the lines, as pairs of vertices: a collapse removes one vertex, whose
    // other pairs are then passed over
    std::vector<std::pair<vertex_descriptor, vertex_descriptor> > short_edges;
    for(edge_descriptor e : edges(tm)) {
      const halfedge_descriptor h = halfedge(e, tm);
      const vertex_descriptor a = source(h, tm), b = target(h, tm);
      if(get(on_feature, a) == 1 && get(on_feature, b) == 1 && !is_border_edge(h, tm) &&
         (pos(a) - pos(b)).norm() < 0.35 * mean_edge)
        short_edges.emplace_back(a, b);
    }
    auto removed = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
    for(auto v : vertices(tm))
      put(removed, v, false);
    for(const auto& [a, b] : short_edges) {
      if(get(removed, a) || get(removed, b))
        continue;
      const auto found = halfedge(a, b, tm);
      if(!found.second || is_border_edge(found.first, tm))
        continue;
      const edge_descriptor e = edge(found.first, tm);
      const Vec pa = pos(a), pb = pos(b);
      const Vec mid = 0.5 * (pa + pb);
      if((pa - pb).norm() >= 0.35 * mean_edge || !CGAL::Euler::does_satisfy_link_condition(e, tm) ||
         !faces_valid_with(a, b, mid))
        continue;
      const vertex_descriptor kept = CGAL::Euler::collapse_edge(e, tm);
      put(removed, kept == a ? b : a, true);
      put(vpm, kept, to_point(mid));
      put(on_feature, kept, 1);
      ++report.collapsed_edges;
    }
  }
  for(int round = 0; round < 3; ++round)
    for(auto v : vertices(tm)) {
      const int id = get(vertex_model, v);
      const char state = get(on_feature, v);
      if(id < 0 || state == 2 || is_border(v, tm))
        continue;
      const internal::Feature_model& m = models[id];
      Vec centroid = Vec::Zero();
      std::size_t n = 0, on_line = 0;
      Vec line_mid = Vec::Zero();
      bool in_plane = true;
      const internal::Feature_plane& plane = m.planes[m.side(pos(v))];
      for(auto w : CGAL::vertices_around_target(v, tm)) {
        centroid += pos(w);
        ++n;
        in_plane = in_plane && std::abs(plane.distance(pos(w))) <= 0.02 * mean_edge;
        if(state == 1 && get(on_feature, w)) {
          line_mid += pos(w);
          ++on_line;
        }
      }
      if(state == 0 && in_plane && std::abs(plane.distance(pos(v))) <= 0.02 * mean_edge) {
        centroid /= double(n);
        try_move(v, internal::onto_plane(m, m.side(pos(v)), centroid));
      } else if(state == 1 && on_line == 2 && m.count >= 2) {
        int other = 0;
        const Vec y = nearest_line(m, pos(v), other);
        if((y - pos(v)).norm() <= 1e-3 * mean_edge)
          try_move(v, internal::onto_line(m, m.side(pos(v)), other, 0.5 * line_mid));
      }
    }

  // the sharp edges of the result
  const double cos_sharp = std::cos(0.5 * angle * M_PI / 180);
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm);
    if(!get(on_feature, source(h, tm)) || !get(on_feature, target(h, tm)) || is_border_edge(h, tm))
      continue;
    auto normal = [&](halfedge_descriptor g) {
      const Vec a = pos(source(g, tm)), b = pos(target(g, tm)), c = pos(target(next(g, tm), tm));
      return Vec((b - a).cross(c - a).normalized());
    };
    if(normal(h).dot(normal(opposite(h, tm))) < cos_sharp) {
      internal::set_tag(constrained, e, true);
      ++report.sharp_edges;
    }
  }
  return report;
}

} // namespace Deformable_surface
} // namespace CGAL

#endif
