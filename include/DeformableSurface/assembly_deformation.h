// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_ASSEMBLY_DEFORMATION_H
#define CGAL_DEFORMABLE_SURFACE_ASSEMBLY_DEFORMATION_H

/// \file assembly_deformation.h
/// Curvature-preserving deformation of assembly meshes (Masuda, Ogawa): disconnected parts joined
/// by links, rigid form features, non-manifold shells as sheets sharing their junction vertices.

#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/lagrangian_system.h>
#include <DeformableSurface/internal/union_find.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/property_map.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {

/*!
  \ingroup PkgDeformableSurfaceAssembly
  A vertex of an assembly: the index of its part and the vertex in that part.
*/
template <class VertexDescriptor>
struct Part_vertex
{
  std::size_t part = 0;  ///< the index of the part in the assembly
  VertexDescriptor vertex; ///< the vertex of that part
};

/*!
  \ingroup PkgDeformableSurfaceAssembly
  What the deformation of an assembly did.
*/
struct Assembly_deformation_report
{
  std::size_t moved_vertices = 0;        ///< vertices of the parts that a constraint reaches
  std::size_t free_parts = 0;            ///< connected groups of parts (through links and junctions) without any constraint: left where they are
  double largest_displacement = 0;       ///< the longest move of a vertex
};

/*!
  \ingroup PkgDeformableSurfaceAssembly

  Curvature-preserving deformation of assembled shell meshes for CAE analysis (Masuda, Ogawa,
  IDETC/CIE 2007, on Masuda, Yoshioka, Furukawa 2006).

  The assembly is a range of parts, each a triangle mesh; parts need not touch. Each vertex keeps
  its mean-curvature normal `delta_i = L(p_i)` (the cotangent Laplacian of its fan of faces,
  `L(p_i) = 1/2 sum_j (cot a_ij + cot b_ij)(p_i - p_j)`, that is `2 A_i` times the mean-curvature
  normal of equation 1 of the paper, `A_i` the Voronoi area: the rows are weighted by the areas,
  which keeps the least squares well conditioned on graded meshes) up to a rotation `R_i`. The
  deformation solves two sparse least-squares problems with the same matrix, factorized once in
  `preprocess()`:
  - rotations: one quaternion logarithm `r_i` per vertex (`R_i = exp(r_i)`), from `L(r_i) = 0`, with
    `r_j = c_j` (the handles' rotation, 0 on fixed vertices) weighted by `w`;
  - positions: `min sum |L(p_i) - R_i delta_i|^2 + w sum |p_j - u_j|^2` over the fixed and handle
    vertices, plus the links.

  Constraints:
  - **Form features** (`add_form_feature()`: holes, bosses) move rigidly: their vertices share one
    rotation and their positions are `t + R (p_i0 - p_ref0)` with one unknown `t`, so that their
    shape is kept exactly, not in the least-squares sense of the paper's equation 4.
  - **Links** between disconnected parts (`add_link()`, `add_links_in_region()`): a vertex `i` and a
    point of another part, a vertex, a point `t p_j + (1 - t) p_k` of an edge or a barycentric point of
    a face: `(p_i - q) - R_i delta_iq = 0` and `r_i - r_q = 0` (equations 11 to 13), weighted by
    `link_weight`; `delta_iq` is the original offset, which turns with the part.
  - **Non-manifold shells**: the package keeps a non-manifold surface as manifold sheets whose
    junction vertices coincide (a polygon soup repaired by `CGAL::Polygon_mesh_processing::
    orient_polygon_soup()` is such a mesh). Coincident vertices (exactly equal positions, within a
    part or across parts) are welded: they are one unknown position and one rotation, while each
    keeps the Laplacian of its own fan (equations 14 and 15): the faces around a rib's junction are
    several fans sharing a rotation, so the angles between the sheets are kept.

  A group of parts that no fixed or handle vertex reaches (through links and junctions) does not
  move. After `preprocess()`, `set_handle_transformation()` and `deform()` cost back-substitutions
  only (the three coordinates solved together).

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces and an internal vertex point map
  (read at construction, written by `deform()`).
*/
template <class TriangleMesh>
class Assembly_deformation_3
{
public:
  /// \name Types
  /// @{

  /// The part type.
  using Triangle_mesh = TriangleMesh;
  /// The point type.
  using Point_3 = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  /// The kernel of the points.
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  /// The vector type.
  using Vector_3 = typename Geom_traits::Vector_3;
  /// The vertex type of a part.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// The face type of a part.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// A vertex of the assembly.
  using Vertex = Part_vertex<vertex_descriptor>;
  /// @}

  /*!
    Prepares the deformation of the parts `parts` (a range of `TriangleMesh`, kept by reference;
    their positions are written by `deform()`).

    \cgalNamedParamsBegin
      \cgalParamNBegin{constraint_weight}
        \cgalParamDescription{`w`, the weight of the fixed and handle positions and rotations}
        \cgalParamType{`double`, positive}
        \cgalParamDefault{10}
      \cgalParamNEnd
      \cgalParamNBegin{link_weight}
        \cgalParamDescription{the weight of the links between parts}
        \cgalParamType{`double`, positive}
        \cgalParamDefault{10}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if there is no part, a part is not a triangle mesh, has a
    non-finite coordinate or a degenerate face (nothing is changed).
  */
  template <class PartRange, class NamedParameters = parameters::Default_named_parameters>
  explicit Assembly_deformation_3(PartRange& parts, const NamedParameters& np = parameters::default_values())
  {
    for(TriangleMesh& tm : parts)
      parts_.push_back(&tm);
    init(np);
  }

  /// The deformation of one mesh (which may have several components, each a part of the assembly).
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Assembly_deformation_3(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
  {
    parts_.push_back(&tm);
    init(np);
  }

  /// \name Constraints
  /// @{

  /// Fixes the vertices `range` (of `Vertex`) where they are.
  template <class VertexRange>
  void insert_fixed_vertices(const VertexRange& range)
  {
    for(const Vertex& v : range)
      set_role(global_of(v, "insert_fixed_vertices"), FIXED);
  }
  /// Makes the vertices `range` handles, which follow `set_handle_transformation()`.
  template <class VertexRange>
  void insert_handle_vertices(const VertexRange& range)
  {
    for(const Vertex& v : range)
      set_role(global_of(v, "insert_handle_vertices"), HANDLE);
  }
  /// Fixes every vertex (of any part) whose original position satisfies `predicate`; returns how many.
  template <class Predicate>
  std::size_t insert_fixed_vertices_if(const Predicate& predicate)
  {
    return insert_if(predicate, FIXED);
  }
  /// Makes a handle of every vertex whose original position satisfies `predicate`; returns how many.
  template <class Predicate>
  std::size_t insert_handle_vertices_if(const Predicate& predicate)
  {
    return insert_if(predicate, HANDLE);
  }

  /*!
    Makes the vertices `range` (of `Vertex`) a form feature that moves rigidly.
    \throws std::invalid_argument if a vertex is already in another form feature.
  */
  template <class VertexRange>
  std::size_t add_form_feature(const VertexRange& range)
  {
    std::vector<std::size_t> g;
    for(const Vertex& v : range) {
      const std::size_t i = global_of(v, "add_form_feature");
      if(feature_[i] != none_)
        internal::throw_invalid_argument("add_form_feature", "a vertex is already in a form feature");
      g.push_back(i);
    }
    if(g.empty())
      internal::throw_invalid_argument("add_form_feature", "the feature has no vertex");
    for(std::size_t i : g)
      feature_[i] = features_;
    stale();
    return features_++;
  }

  /*!
    Links the vertex `a` to the point `sum_k weights[k] targets[k]` of another part (one target: a
    vertex; two: an edge, `t` and `1 - t`; three: a face, barycentric coordinates).
    \throws std::invalid_argument if the weights do not sum to 1, a target is `a` itself, or the
    number of targets is not 1 to 3.
  */
  void add_link(const Vertex& a, const std::vector<Vertex>& targets, const std::vector<double>& weights)
  {
    const char* where = "add_link";
    if(targets.empty() || targets.size() > 3 || targets.size() != weights.size())
      internal::throw_invalid_argument(where, "a link goes to a vertex, an edge or a face: 1 to 3 targets with as many weights");
    Link l;
    l.a = global_of(a, where);
    double sum = 0;
    for(std::size_t k = 0; k < targets.size(); ++k) {
      const std::size_t t = global_of(targets[k], where);
      if(t == l.a || weld_[t] == weld_[l.a])
        internal::throw_invalid_argument(where, "a vertex cannot be linked to itself (or to a coincident copy of it)");
      if(!(weights[k] >= 0 && weights[k] <= 1))
        internal::throw_invalid_argument(where, "a weight of a link must be in [0, 1]");
      l.targets.push_back(t);
      l.weights.push_back(weights[k]);
      sum += weights[k];
    }
    if(std::abs(sum - 1) > 1e-9)
      internal::throw_invalid_argument(where, "the weights of a link must sum to 1");
    links_.push_back(l);
    stale();
  }
  /// Links two vertices.
  void add_link(const Vertex& a, const Vertex& b) { add_link(a, std::vector<Vertex>{b}, std::vector<double>{1.0}); }

  /*!
    The automatic links of section 3.1: every vertex of `region` (a range of `Vertex`) whose closest
    point on another part (or another connected component of its part) is nearer than `distance`
    is linked to that point (a vertex, an edge or a
    face point, by where the closest point falls), except the vertices in the one-ring of a vertex
    already linked, so that the link zone does not become rigid. Returns the number of links added.
  */
  template <class VertexRange>
  std::size_t add_links_in_region(const VertexRange& region, double distance)
  {
    internal::check_positive(distance, "add_links_in_region", "distance");
    std::vector<std::size_t> chosen;
    for(const Vertex& v : region) // every vertex checked before anything changes
      chosen.push_back(global_of(v, "add_links_in_region"));
    stale();
    build_trees();
    std::vector<char> blocked(p0_.size(), 0);
    for(const Link& l : links_)
      block_link(l, blocked);
    std::size_t added = 0;
    for(const std::size_t i : chosen) {
      if(blocked[i])
        continue;
      double best = distance;
      Link link;
      for(std::size_t c = 0; c < trees_.size(); ++c) {
        if(c == component_[i] || trees_[c]->empty())
          continue;
        const auto hit = trees_[c]->closest_point_and_primitive(to_point(p0_[i]));
        const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(hit.first, to_point(p0_[i]))));
        if(d < best) {
          best = d;
          link = face_link(i, component_part_[c], hit.second, hit.first);
        }
      }
      // no link to a coincident copy of the vertex (a junction of a non-manifold shell)
      bool welded = false;
      for(std::size_t t : link.targets)
        welded = welded || weld_[t] == weld_[i];
      if(link.targets.empty() || welded)
        continue;
      block_link(link, blocked);
      links_.push_back(std::move(link));
      ++added;
    }
    return added;
  }
  /// The number of links.
  std::size_t number_of_links() const { return links_.size(); }
  /// @}

  /// \name Deformation
  /// @{

  /*!
    Builds and factorizes the matrix (once for the rotations and the positions).
    \returns `false` if the factorization failed (a singular system).
    \throws std::invalid_argument if no vertex is fixed or a handle.
  */
  bool preprocess()
  {
    build_system();
    return factorized_;
  }

  /*!
    The handles move by the rotation `rotation` about `center` followed by the translation
    `translation`: `u_j = center + R (p_j0 - center) + translation`, and their rotation is `R`.
  */
  void set_handle_transformation(const Eigen::Quaterniond& rotation, const Vector_3& translation, const Point_3& center)
  {
    if(!(std::abs(rotation.norm() - 1) < 1e-6))
      internal::throw_invalid_argument("set_handle_transformation", "the rotation is not a unit quaternion");
    const Eigen::Vector3d t(CGAL::to_double(translation.x()), CGAL::to_double(translation.y()), CGAL::to_double(translation.z()));
    const Eigen::Vector3d c(CGAL::to_double(center.x()), CGAL::to_double(center.y()), CGAL::to_double(center.z()));
    if(!t.allFinite() || !c.allFinite())
      internal::throw_invalid_argument("set_handle_transformation", "the translation or the center is not finite");
    rotation_ = rotation.normalized();
    translation_ = t;
    center_ = c;
  }
  /// The rotation about the centroid of the handles, then the translation.
  void set_handle_transformation(const Eigen::Quaterniond& rotation, const Vector_3& translation)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for(std::size_t i = 0; i < p0_.size(); ++i)
      if(role_[i] == HANDLE) {
        c += p0_[i];
        ++n;
      }
    if(n > 0)
      c /= double(n);
    set_handle_transformation(rotation, translation, Point_3(c.x(), c.y(), c.z()));
  }
  /// A translation of the handles.
  void set_handle_transformation(const Vector_3& translation)
  {
    set_handle_transformation(Eigen::Quaterniond::Identity(), translation);
  }

  /*!
    Solves for the rotations, then the positions, and writes the positions of the parts (calls
    `preprocess()` first if needed).
    \throws std::runtime_error if the system is singular.
  */
  Assembly_deformation_report deform()
  {
    if(!built_)
      build_system();
    if(!factorized_)
      throw std::runtime_error("Assembly_deformation_3::deform: the system is singular (its factorization failed)");
    const Eigen::Index n = Eigen::Index(unknowns_);
    // rotations: the quaternion logarithm of the handles' rotation; 0 on fixed vertices
    Eigen::Quaterniond q = rotation_;
    if(q.w() < 0)
      q.coeffs() = -q.coeffs();
    const Eigen::Vector3d imag(q.x(), q.y(), q.z());
    const double s = imag.norm();
    const Eigen::Vector3d c = s > 0 ? Eigen::Vector3d(std::atan2(s, q.w()) / s * imag) : Eigen::Vector3d::Zero();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(Eigen::Index(rows_), 3);
    for(const auto& [row, g] : constraint_rows_)
      if(role_[g] == HANDLE)
        b.row(Eigen::Index(row)) = sqrt_w_ * c.transpose();
    const Eigen::MatrixXd r = solver_.solve(At_ * b);
    // the rotation of each unknown, and of each vertex
    std::vector<Eigen::Matrix3d> R(unknowns_);
    for(Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Vector3d v = r.row(k).transpose();
      const double a = v.norm();
      const Eigen::Quaterniond e = a > 0 ? Eigen::Quaterniond(std::cos(a), std::sin(a) / a * v.x(), std::sin(a) / a * v.y(),
                                                              std::sin(a) / a * v.z())
                                         : Eigen::Quaterniond::Identity();
      R[std::size_t(k)] = e.toRotationMatrix();
    }
    auto rot = [&](std::size_t g) -> const Eigen::Matrix3d& { return R[unknown_[g]]; };
    auto offset = [&](std::size_t g) -> Eigen::Vector3d { return rot(g) * rigid_offset_[g]; };

    // positions
    b.setZero();
    for(const Fan_row& f : fan_rows_) {
      Eigen::Vector3d rhs = rot(f.center) * delta_[f.row];
      rhs -= f.sum * offset(f.center);
      for(const auto& [g, w] : f.neighbours)
        rhs += w * offset(g);
      b.row(Eigen::Index(f.row)) = rhs.transpose();
    }
    const Eigen::Matrix3d Rh = rotation_.toRotationMatrix();
    for(const auto& [row, g] : constraint_rows_) {
      const Eigen::Vector3d u = role_[g] == HANDLE ? Eigen::Vector3d(center_ + Rh * (p0_[g] - center_) + translation_) : p0_[g];
      b.row(Eigen::Index(row)) = (sqrt_w_ * (u - offset(g))).transpose();
    }
    for(std::size_t k = 0; k < links_.size(); ++k) {
      const Link& l = links_[k];
      if(link_row_[k] == none_) // a link of a part that no constraint reaches
        continue;
      Eigen::Vector3d rhs = rot(l.a) * l.offset - offset(l.a);
      for(std::size_t t = 0; t < l.targets.size(); ++t)
        rhs += l.weights[t] * offset(l.targets[t]);
      b.row(Eigen::Index(link_row_[k])) = (sqrt_link_ * rhs).transpose();
    }
    const Eigen::MatrixXd x = solver_.solve(At_ * b);

    Assembly_deformation_report report;
    report.free_parts = free_groups_;
    for(std::size_t g = 0; g < p0_.size(); ++g) {
      Eigen::Vector3d p = p0_[g];
      if(unknown_[g] != none_) {
        p = x.row(Eigen::Index(unknown_[g])).transpose() + offset(g);
        ++report.moved_vertices;
        report.largest_displacement = (std::max)(report.largest_displacement, (p - p0_[g]).norm());
      }
      put(vpms_[owner_[g].part], owner_[g].vertex, Point_3(p.x(), p.y(), p.z()));
    }
    return report;
  }

  /// Puts the original positions back.
  void reset()
  {
    for(std::size_t g = 0; g < p0_.size(); ++g)
      put(vpms_[owner_[g].part], owner_[g].vertex, to_point(p0_[g]));
  }
  /// @}

  /// \name Access
  /// @{

  /// How many times the matrix was factorized (a new handle transformation does not factorize).
  std::size_t number_of_factorizations() const { return factorizations_; }
  /// The number of vertices of the assembly (over all parts).
  std::size_t number_of_vertices() const { return p0_.size(); }
  /// The number of distinct positions after welding the coincident vertices.
  std::size_t number_of_welded_vertices() const { return welded_; }
  /// The original position of `v`.
  Point_3 original_position(const Vertex& v) const { return to_point(p0_[global_of(v, "original_position")]); }
  /// @}

private:
  enum Role : unsigned char { FREE = 0, FIXED = 1, HANDLE = 2 };
  static constexpr std::size_t none_ = std::numeric_limits<std::size_t>::max();

  struct Link
  {
    std::size_t a = 0;
    std::vector<std::size_t> targets;
    std::vector<double> weights;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // p_a0 - q0
  };
  struct Fan_row
  {
    std::size_t row = 0, center = 0;
    double sum = 0;
    std::vector<std::pair<std::size_t, double> > neighbours;
  };
  // the original positions of a part's vertices, for the trees of the automatic links
  struct Original_point_map
  {
    using key_type = vertex_descriptor;
    using value_type = Point_3;
    using reference = Point_3;
    using category = boost::readable_property_map_tag;
    const std::vector<Eigen::Vector3d>* p0 = nullptr;
    const std::map<vertex_descriptor, std::size_t>* index = nullptr;
    friend Point_3 get(const Original_point_map& m, vertex_descriptor v)
    {
      const Eigen::Vector3d& p = (*m.p0)[m.index->at(v)];
      return Point_3(p.x(), p.y(), p.z());
    }
  };
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Geom_traits, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Original_point_map> > >;

  template <class NamedParameters>
  void init(const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const char* where = "Assembly_deformation_3";
    if(parts_.empty())
      internal::throw_invalid_argument(where, "the assembly has no part");
    const double w = choose_parameter(get_parameter(np, internal_np::constraint_weight), 10.0);
    const double wl = choose_parameter(get_parameter(np, internal_np::link_weight), 10.0);
    internal::check_positive(w, where, "constraint_weight");
    internal::check_positive(wl, where, "link_weight");
    sqrt_w_ = std::sqrt(w);
    sqrt_link_ = std::sqrt(wl);
    for(std::size_t p = 0; p < parts_.size(); ++p) {
      TriangleMesh& tm = *parts_[p];
      if(!CGAL::is_triangle_mesh(tm))
        internal::throw_invalid_argument(where, "part " + std::to_string(p) + " is not a triangle mesh");
      vpms_.push_back(get(CGAL::vertex_point, tm));
      std::map<vertex_descriptor, std::size_t> index;
      for(vertex_descriptor v : vertices(tm)) {
        const auto& q = get(vpms_.back(), v);
        const Eigen::Vector3d e(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
        if(!e.allFinite())
          internal::throw_invalid_argument(where, "part " + std::to_string(p) + " has a non-finite coordinate");
        index.emplace(v, p0_.size());
        p0_.push_back(e);
        owner_.push_back(Vertex{p, v});
      }
      index_.push_back(std::move(index));
    }
    if(p0_.empty())
      internal::throw_invalid_argument(where, "the assembly has no vertex");
    role_.assign(p0_.size(), FREE);
    feature_.assign(p0_.size(), none_);
    // the fans: the cotangent Laplacian of each vertex over the faces of its own part (the
    // package's mesh_laplacian(): L_ij = -(cot a_ij + cot b_ij) / 2)
    std::vector<std::array<std::size_t, 3> > triangles;
    for(std::size_t p = 0; p < parts_.size(); ++p) {
      const TriangleMesh& tm = *parts_[p];
      for(auto f : faces(tm)) {
        std::array<std::size_t, 3> g;
        int k = 0;
        for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
          g[std::size_t(k++)] = index_[p].at(v);
        const Eigen::Vector3d e1 = p0_[g[1]] - p0_[g[0]], e2 = p0_[g[2]] - p0_[g[0]];
        if(!(e1.cross(e2).norm() > 1e-12 * e1.norm() * e2.norm())) // an angle below 1e-12 (or a zero side)
          internal::throw_invalid_argument(where, "part " + std::to_string(p) + " has a degenerate face");
        triangles.push_back(g);
      }
    }
    internal::Coords x(Eigen::Index(p0_.size()), 3);
    for(std::size_t g = 0; g < p0_.size(); ++g)
      x.row(Eigen::Index(g)) = p0_[g].transpose();
    laplacian_ = internal::mesh_laplacian(x, triangles, true, where).second;
    // weld the coincident vertices (junctions of non-manifold shells)
    std::map<std::array<double, 3>, std::size_t> first;
    weld_.resize(p0_.size());
    welded_ = 0;
    for(std::size_t g = 0; g < p0_.size(); ++g) {
      const auto key = std::array<double, 3>{p0_[g].x(), p0_[g].y(), p0_[g].z()};
      const auto it = first.emplace(key, g);
      weld_[g] = it.first->second;
      welded_ += it.second ? 1 : 0;
    }
  }

  std::size_t global_of(const Vertex& v, const char* where) const
  {
    if(v.part >= parts_.size())
      internal::throw_invalid_argument(where, "no part " + std::to_string(v.part));
    const auto it = index_[v.part].find(v.vertex);
    if(it == index_[v.part].end())
      internal::throw_invalid_argument(where, "the vertex is not a vertex of part " + std::to_string(v.part));
    return it->second;
  }

  void set_role(std::size_t g, Role r)
  {
    role_[g] = r;
    stale();
  }

  template <class Predicate>
  std::size_t insert_if(const Predicate& predicate, Role r)
  {
    std::size_t n = 0;
    for(std::size_t g = 0; g < p0_.size(); ++g)
      if(predicate(to_point(p0_[g]))) {
        role_[g] = r;
        ++n;
      }
    stale();
    return n;
  }

  void stale()
  {
    built_ = false;
    factorized_ = false;
  }

  static Point_3 to_point(const Eigen::Vector3d& p) { return Point_3(p.x(), p.y(), p.z()); }

  // one tree per connected component of each part (the parts of an assembly given as one mesh)
  void build_trees()
  {
    if(!trees_.empty())
      return;
    component_.assign(p0_.size(), none_);
    weld_members_.assign(p0_.size(), {});
    for(std::size_t g = 0; g < p0_.size(); ++g)
      weld_members_[weld_[g]].push_back(g);
    std::vector<std::vector<face_descriptor> > component_faces;
    for(std::size_t p = 0; p < parts_.size(); ++p) {
      const TriangleMesh& tm = *parts_[p];
      for(auto f0 : faces(tm)) {
        const std::size_t g0 = index_[p].at(target(halfedge(f0, tm), tm));
        if(component_[g0] != none_)
          continue;
        const std::size_t c = component_faces.size();
        component_faces.emplace_back();
        component_part_.push_back(p);
        std::vector<std::size_t> stack{g0};
        component_[g0] = c;
        while(!stack.empty()) {
          const std::size_t g = stack.back();
          stack.pop_back();
          auto visit = [&](std::size_t w) {
            if(component_[w] == none_) {
              component_[w] = c;
              stack.push_back(w);
            }
          };
          for_each_neighbour(g, [&](std::size_t j, double) { visit(j); });
          for(std::size_t w : weld_members_[weld_[g]]) // the sheets of a junction are one component
            visit(w);
        }
      }
      for(auto f : faces(tm))
        component_faces[component_[index_[p].at(target(halfedge(f, tm), tm))]].push_back(f);
    }
    for(std::size_t c = 0; c < component_faces.size(); ++c) {
      const std::size_t p = component_part_[c];
      trees_.emplace_back(std::make_unique<Tree>(component_faces[c].begin(), component_faces[c].end(), *parts_[p],
                                                 Original_point_map{&p0_, &index_[p]}));
      trees_.back()->accelerate_distance_queries();
    }
  }

  // f(j, w) for each neighbour j of g in its fan, w = (cot a_gj + cot b_gj) / 2
  template <class F>
  void for_each_neighbour(std::size_t g, const F& f) const
  {
    for(Eigen::SparseMatrix<double>::InnerIterator it(laplacian_, Eigen::Index(g)); it; ++it)
      if(std::size_t(it.row()) != g)
        f(std::size_t(it.row()), -it.value());
  }

  // the one-rings (and their welded copies) of both ends of a link are not linked again
  void block_ring(std::size_t g, std::vector<char>& blocked) const
  {
    for(std::size_t w : weld_members_[weld_[g]]) {
      blocked[w] = 1;
      for_each_neighbour(w, [&](std::size_t j, double) {
        for(std::size_t x : weld_members_[weld_[j]])
          blocked[x] = 1;
      });
    }
  }
  void block_link(const Link& l, std::vector<char>& blocked) const
  {
    block_ring(l.a, blocked);
    for(std::size_t t : l.targets)
      block_ring(t, blocked);
  }

  template <class Face>
  Link face_link(std::size_t i, std::size_t p, Face f, const Point_3& closest) const
  {
    const TriangleMesh& tm = *parts_[p];
    std::array<std::size_t, 3> g;
    int k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      g[std::size_t(k++)] = index_[p].at(v);
    // barycentric coordinates of the closest point
    const Eigen::Vector3d q(CGAL::to_double(closest.x()), CGAL::to_double(closest.y()), CGAL::to_double(closest.z()));
    const Eigen::Vector3d a = p0_[g[0]], b = p0_[g[1]], c = p0_[g[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area = n.squaredNorm();
    double l[3] = {(c - b).cross(q - b).dot(n) / area, (a - c).cross(q - c).dot(n) / area, 0};
    l[2] = 1 - l[0] - l[1];
    Link link;
    link.a = i;
    const double eps = 1e-6;
    for(int t = 0; t < 3; ++t)
      if(l[t] > eps) {
        link.targets.push_back(g[std::size_t(t)]);
        link.weights.push_back(l[t]);
      }
    double sum = 0;
    for(double w : link.weights)
      sum += w;
    for(double& w : link.weights)
      w /= sum;
    return link;
  }

  void build_system()
  {
    const char* where = "Assembly_deformation_3::preprocess";
    const std::size_t n = p0_.size();
    // the unknowns: classes of welded and form-feature vertices
    internal::Union_find uf(n);
    for(std::size_t g = 0; g < n; ++g)
      uf.unite(g, weld_[g]);
    std::vector<std::size_t> feature_rep(features_, none_);
    for(std::size_t g = 0; g < n; ++g)
      if(feature_[g] != none_) {
        if(feature_rep[feature_[g]] == none_)
          feature_rep[feature_[g]] = g;
        uf.unite(g, feature_rep[feature_[g]]);
      }
    // groups that a constraint reaches (through fans, welds, features and links)
    internal::Union_find groups(n);
    for(std::size_t g = 0; g < n; ++g) {
      groups.unite(g, uf.find(g));
      for_each_neighbour(g, [&](std::size_t j, double) { groups.unite(g, j); });
    }
    for(const Link& l : links_)
      for(std::size_t t : l.targets)
        groups.unite(l.a, t);
    std::vector<char> constrained(n, 0);
    bool any = false;
    for(std::size_t g = 0; g < n; ++g)
      if(role_[g] != FREE) {
        constrained[groups.find(g)] = 1;
        any = true;
      }
    if(!any)
      internal::throw_invalid_argument(where, "no vertex is fixed or a handle: the deformation is not determined");
    std::vector<char> seen_group(n, 0);
    free_groups_ = 0;
    for(std::size_t g = 0; g < n; ++g)
      if(!seen_group[groups.find(g)]) {
        seen_group[groups.find(g)] = 1;
        free_groups_ += constrained[groups.find(g)] ? 0 : 1;
      }

    unknown_.assign(n, none_);
    unknowns_ = 0;
    std::vector<std::size_t> of_class(n, none_);
    for(std::size_t g = 0; g < n; ++g) {
      if(!constrained[groups.find(g)])
        continue;
      const std::size_t c = uf.find(g);
      if(of_class[c] == none_)
        of_class[c] = unknowns_++;
      unknown_[g] = of_class[c];
    }
    // rigid offsets: p_g = x + R (p_g0 - p_ref0), the reference the first vertex of the class
    rigid_offset_.assign(n, Eigen::Vector3d::Zero());
    std::vector<std::size_t> ref(unknowns_, none_);
    for(std::size_t g = 0; g < n; ++g)
      if(unknown_[g] != none_) {
        if(ref[unknown_[g]] == none_)
          ref[unknown_[g]] = g;
        rigid_offset_[g] = p0_[g] - p0_[ref[unknown_[g]]];
      }

    // the rows: fans, constraints, links
    std::vector<Eigen::Triplet<double> > t;
    fan_rows_.clear();
    constraint_rows_.clear();
    link_row_.assign(links_.size(), none_);
    delta_.clear();
    std::size_t row = 0;
    for(std::size_t g = 0; g < n; ++g) {
      if(unknown_[g] == none_)
        continue;
      Fan_row f;
      f.row = row;
      f.center = g;
      Eigen::Vector3d delta = Eigen::Vector3d::Zero();
      std::map<std::size_t, double> coef;
      for_each_neighbour(g, [&](std::size_t j, double w) {
        f.sum += w;
        f.neighbours.emplace_back(j, w);
        delta += w * (p0_[g] - p0_[j]);
        coef[unknown_[g]] += w;
        coef[unknown_[j]] -= w;
      });
      if(f.neighbours.empty()) // a vertex without faces has no fan
        continue;
      for(const auto& [k, w] : coef)
        if(w != 0)
          t.emplace_back(Eigen::Index(row), Eigen::Index(k), w);
      delta_.push_back(delta);
      fan_rows_.push_back(std::move(f));
      ++row;
    }
    for(std::size_t g = 0; g < n; ++g)
      if(unknown_[g] != none_ && role_[g] != FREE) {
        t.emplace_back(Eigen::Index(row), Eigen::Index(unknown_[g]), sqrt_w_);
        constraint_rows_.emplace_back(row++, g);
      }
    for(std::size_t k = 0; k < links_.size(); ++k) {
      Link& l = links_[k];
      if(unknown_[l.a] == none_)
        continue;
      std::map<std::size_t, double> coef;
      coef[unknown_[l.a]] += sqrt_link_;
      Eigen::Vector3d q0 = Eigen::Vector3d::Zero();
      for(std::size_t s = 0; s < l.targets.size(); ++s) {
        coef[unknown_[l.targets[s]]] -= sqrt_link_ * l.weights[s];
        q0 += l.weights[s] * p0_[l.targets[s]];
      }
      l.offset = p0_[l.a] - q0;
      for(const auto& [c, w] : coef)
        if(w != 0)
          t.emplace_back(Eigen::Index(row), Eigen::Index(c), w);
      link_row_[k] = row++;
    }
    rows_ = row;
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(rows_), static_cast<Eigen::Index>(unknowns_));
    A.setFromTriplets(t.begin(), t.end());
    At_ = A.transpose();
    const Eigen::SparseMatrix<double> AtA = At_ * A;
    solver_.compute(AtA);
    ++factorizations_;
    factorized_ = solver_.info() == Eigen::Success;
    if(factorized_) {
      // a numerically singular system (a zero pivot) factorizes with a tiny or negative diagonal
      const auto& d = solver_.vectorD();
      const double largest = d.cwiseAbs().maxCoeff();
      factorized_ = d.minCoeff() > 1e-12 * largest;
    }
    built_ = true;
  }

  std::vector<TriangleMesh*> parts_;
  std::vector<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type> vpms_;
  std::vector<std::map<vertex_descriptor, std::size_t> > index_;
  std::vector<Vertex> owner_;
  std::vector<Eigen::Vector3d> p0_;
  Eigen::SparseMatrix<double> laplacian_; // the fans' cotangent Laplacian (symmetric), over all parts
  std::vector<std::size_t> weld_;
  std::size_t welded_ = 0;
  std::vector<unsigned char> role_;
  std::vector<std::size_t> feature_;
  std::size_t features_ = 0;
  std::vector<Link> links_;
  std::vector<std::unique_ptr<Tree> > trees_;
  std::vector<std::size_t> component_, component_part_;
  std::vector<std::vector<std::size_t> > weld_members_;

  // the system
  bool built_ = false, factorized_ = false;
  std::size_t factorizations_ = 0, unknowns_ = 0, rows_ = 0, free_groups_ = 0;
  std::vector<std::size_t> unknown_;
  std::vector<Eigen::Vector3d> rigid_offset_, delta_;
  std::vector<Fan_row> fan_rows_;
  std::vector<std::pair<std::size_t, std::size_t> > constraint_rows_;
  std::vector<std::size_t> link_row_;
  Eigen::SparseMatrix<double> At_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver_;
  double sqrt_w_ = 1, sqrt_link_ = 1;
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero(), center_ = Eigen::Vector3d::Zero();
};

} // namespace Deformable_surface
} // namespace CGAL

#endif
