// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_DEFORMING_SURFACE_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_DEFORMING_SURFACE_H

// The closed triangle mesh of an explicit deformable surface (the intelligent flow, the
// intelligent balloon) and what every such model does to it besides moving its vertices: the
// relaxation that keeps its edges near a target length where it moved, the detection of two
// sheets about to meet and the merge or split by a local change of its signed distance and a
// re-extraction, and the removal of components below the resolution.

#include <DeformableSurface/differential_operators.h>
#include <DeformableSurface/internal/checks.h>
#include <DeformableSurface/internal/marching.h>
#include <DeformableSurface/internal/mesh_signed_distance.h>
#include <DeformableSurface/internal/parallel.h>
#include <DeformableSurface/internal/spatial_hash.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/named_parameters.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

template <class TriangleMesh, class ConcurrencyTag>
class Deforming_surface_3
{
public:
  using Vertex_point_map = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type;
  using Geom_traits = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using Vector_3 = typename Geom_traits::Vector_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;

  // the relaxation's shortest edge, in target edge lengths
  static constexpr double min_edge_ratio = 0.6;

  struct Collision
  {
    Point_3 where;
    bool merge;
  };

  Deforming_surface_3(TriangleMesh& tm, const char* where) : tm_(tm), vpm_(get(CGAL::vertex_point, tm)), where_(where) {}

  // the target edge length and the collision distance
  void set_lengths(double h, double delta)
  {
    h_ = h;
    delta_ = delta;
  }

  static double inf() { return std::numeric_limits<double>::infinity(); }

  // The checks of the models' meshes: not empty, a closed triangle mesh, finite, enclosing a
  // positive volume; then its mean edge length (the default target).
  double checked_mean_edge_length() const
  {
    if(faces(tm_).empty())
      throw_invalid_argument(where_, "the mesh is empty");
    if(!CGAL::is_triangle_mesh(tm_) || !CGAL::is_closed(tm_))
      throw_invalid_argument(where_, "the mesh must be a closed triangle mesh");
    for(auto v : vertices(tm_))
      if(!is_finite_point_3(get(vpm_, v)))
        throw_invalid_argument(where_, "the mesh has a non-finite vertex coordinate");
    if(!(CGAL::to_double(CGAL::Polygon_mesh_processing::volume(tm_)) > 0))
      throw_invalid_argument(where_, "the mesh must enclose a positive volume (faces oriented outward)");
    double mean = 0;
    std::size_t ne = 0;
    for(auto e : edges(tm_)) {
      mean += edge_length(halfedge(e, tm_));
      ++ne;
    }
    return mean / double(ne);
  }

  // The box that the vertices cannot leave: checked non-empty, with the mesh inside.
  void set_domain(const CGAL::Bbox_3& domain)
  {
    if(!(domain.xmin() <= domain.xmax() && domain.ymin() <= domain.ymax() && domain.zmin() <= domain.zmax()))
      throw_invalid_argument(where_, "parameter 'domain' must be a non-empty box");
    domain_ = domain;
    for(auto v : vertices(tm_))
      if(!(clamped(get(vpm_, v)) == get(vpm_, v)))
        throw_invalid_argument(where_, "the mesh must lie inside the domain (a seed outside the image?)");
  }

  // `p` moved into the domain
  Point_3 clamped(const Point_3& p) const
  {
    return Point_3(std::clamp(CGAL::to_double(p.x()), domain_.xmin(), domain_.xmax()),
                   std::clamp(CGAL::to_double(p.y()), domain_.ymin(), domain_.ymax()),
                   std::clamp(CGAL::to_double(p.z()), domain_.zmin(), domain_.zmax()));
  }

  // the outward unit normals of the vertices `vs`
  std::vector<Vector_3> vertex_normals(const std::vector<vertex_descriptor>& vs) const
  {
    std::vector<Vector_3> ns(vs.size());
    internal::parallel_for<ConcurrencyTag>(vs.size(), [&](std::size_t i) {
      bool boundary = false;
      ns[i] = internal::one_ring_curvature<Geom_traits>(vs[i], tm_, vpm_, &boundary).normal;
    }, 256);
    return ns;
  }

  double edge_length(halfedge_descriptor hd) const
  {
    return internal::vector_length(get(vpm_, target(hd, tm_)) - get(vpm_, source(hd, tm_)));
  }

  double shortest_edge() const
  {
    double l = inf();
    for(auto e : edges(tm_))
      l = (std::min)(l, edge_length(halfedge(e, tm_)));
    return l;
  }

  // Pairs of vertices closer than the collision distance that belong to two sheets: their normals
  // face each other (dot product below -0.2), or they are at an angle (below 0.2) and more than
  // four edges apart on the mesh; and they approach each other (by their displacements `move`
  // in the step). `normal` are the outward unit normals of the vertices before the step.
  void detect_collisions(const std::vector<Vector_3>& normal, const std::vector<Vector_3>& move)
  {
    collisions_.clear();
    hash_.clear(delta_);
    for(std::size_t i = 0; i < verts_.size(); ++i)
      hash_.insert(get(vpm_, verts_[i]), i);
    if(!verts_.empty()) // buckets the hash before the parallel queries
      hash_.for_each_near(get(vpm_, verts_[0]), 0, [](std::size_t, double) {});
    // each vertex keeps its closest colliding partner (one collision per vertex marks the place)
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    partner_.assign(verts_.size(), none);
    internal::parallel_for<ConcurrencyTag>(verts_.size(), [&](std::size_t i) {
      const Point_3 p = get(vpm_, verts_[i]);
      std::vector<vertex_descriptor> ring;
      bool ring_done = false;
      double best = inf();
      hash_.for_each_near(p, delta_, [&](std::size_t j, double d2) {
        if(j <= i || d2 > best || (d2 == best && j > partner_[i]))
          return;
        const double dot = CGAL::to_double(normal[i] * normal[j]);
        if(dot > 0.2)
          return;
        if(dot > -0.2) {
          if(!ring_done) {
            ring = rings(verts_[i], 4);
            ring_done = true;
          }
          if(std::binary_search(ring.begin(), ring.end(), verts_[j]))
            return;
        }
        const Point_3 q = get(vpm_, verts_[j]);
        // only sheets that approach each other collide: by a hundredth of an edge in this step at
        // least (sheets at rest next to each other, the two sides of a thin plate, stay apart)
        const double closing = CGAL::to_double((move[i] - move[j]) * (q - p));
        if(closing <= 0.01 * h_ * internal::vector_length(q - p))
          return;
        best = d2;
        partner_[i] = j;
      });
    }, 256);
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      if(partner_[i] == none)
        continue;
      const Point_3 p = get(vpm_, verts_[i]), q = get(vpm_, verts_[partner_[i]]);
      // the region between the two sheets is outside when each lies in front of the other
      collisions_.push_back(Collision{CGAL::midpoint(p, q), CGAL::to_double((q - p) * normal[i]) > 0});
    }
  }

  // the vertices at most k edges from v, sorted
  std::vector<vertex_descriptor> rings(vertex_descriptor v, int k) const
  {
    std::vector<vertex_descriptor> all(1, v), frontier(1, v), next;
    for(int r = 0; r < k; ++r) {
      next.clear();
      for(vertex_descriptor u : frontier)
        for(vertex_descriptor w : CGAL::vertices_around_target(halfedge(u, tm_), tm_))
          if(std::find(all.begin(), all.end(), w) == all.end()) {
            all.push_back(w);
            next.push_back(w);
          }
      frontier.swap(next);
    }
    std::sort(all.begin(), all.end());
    return all;
  }

  // The thin regions between the sheets that collide change side: near each collision, the samples
  // of `phi` (on `grid`) between the two sheets are made inside for a merge, outside for a split.
  void change_near_collisions(const internal::Grid_frame_3& grid, std::vector<double>& phi, std::size_t& merges,
                              std::size_t& splits) const
  {
    const double s = grid.spacing[0];
    const double reach = delta_ + s;
    for(const Collision& c : collisions_) {
      const double x[3] = {CGAL::to_double(c.where.x()), CGAL::to_double(c.where.y()), CGAL::to_double(c.where.z())};
      const std::array<double, 3> lo{{x[0] - reach, x[1] - reach, x[2] - reach}};
      const std::array<double, 3> hi{{x[0] + reach, x[1] + reach, x[2] + reach}};
      grid.for_each_sample(lo, hi, 0, [&](std::size_t l) {
        const auto pos = grid.position(l);
        const double d2 = (pos[0] - x[0]) * (pos[0] - x[0]) + (pos[1] - x[1]) * (pos[1] - x[1]) +
                          (pos[2] - x[2]) * (pos[2] - x[2]);
        if(d2 > reach * reach)
          return;
        if(c.merge && phi[l] >= 0 && phi[l] <= delta_)
          phi[l] = -0.25 * s;
        else if(!c.merge && phi[l] < 0 && phi[l] >= -delta_)
          phi[l] = 0.25 * s;
      });
      (c.merge ? merges : splits) += 1;
    }
  }

  // The surface from its signed distance, changed near the collisions, by marching cubes: inside
  // boxes around the collisions only, stitched to the rest of the mesh (`re_extract_locally()`),
  // or, when the stitching fails, over the whole mesh.
  // The caller's evolution restarts its convergence count.
  void re_extract()
  {
    std::size_t merges = 0, splits = 0;
    if(re_extract_locally(merges, splits)) {
      ++local_re_extractions_;
    } else {
      merges = splits = 0;
      re_extract_globally(merges, splits);
    }
    merges_ += merges > 0 ? 1 : 0;
    splits_ += splits > 0 ? 1 : 0;
    ++re_extractions_;
    // a marching-cubes surface has many edges far shorter than the target (vertices near a grid
    // point); one relaxation leaves many of them, whose collapses would stretch a neighbour's edge
    // too long until the smoothing has evened the spacing, and a short edge shortens the time step
    // (the rounds stop when the shortest edge shortens it by half at most). After a local
    // re-extraction, the new vertices carry a drift that makes the first round relax their faces.
    for(int round = 0; round < 6; ++round)
      if(relax(3, drift_.size() == verts_.size() ? 0.02 * h_ : 0.0).collapses == 0 || shortest_edge() >= 0.45 * h_)
        break;
  }

  void re_extract_globally(std::size_t& merges, std::size_t& splits)
  {
    const double s = h_;
    CGAL::Bbox_3 box;
    for(auto v : vertices(tm_))
      box += get(vpm_, v).bbox();
    internal::Grid_frame_3 grid;
    const double margin = 2 * s;
    const double lo[3] = {box.xmin() - margin, box.ymin() - margin, box.zmin() - margin};
    const double hi[3] = {box.xmax() + margin, box.ymax() + margin, box.zmax() + margin};
    for(int a = 0; a < 3; ++a) {
      grid.spacing[a] = s;
      grid.origin[a] = lo[a];
      grid.dims[a] = std::size_t(std::ceil((hi[a] - lo[a]) / s)) + 1;
    }
    const double far = 4 * s;
    std::vector<double> phi = internal::mesh_signed_distance<Geom_traits, ConcurrencyTag>(grid, tm_, vpm_, far, where_);
    change_near_collisions(grid, phi, merges, splits);
    TriangleMesh fresh;
    internal::marching_cubes_mesh(grid, phi, far, fresh);
    CGAL::clear(tm_);
    CGAL::copy_face_graph(fresh, tm_);
    vpm_ = get(CGAL::vertex_point, tm_);
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.clear();
  }

  // An axis-aligned box.
  struct Box
  {
    std::array<double, 3> lo, hi;
    bool contains(const Point_3& p) const
    {
      const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      for(int a = 0; a < 3; ++a)
        if(!(c[a] > lo[a] && c[a] < hi[a]))
          return false;
      return true;
    }
    Box grown(double d) const
    {
      Box b = *this;
      for(int a = 0; a < 3; ++a) {
        b.lo[a] -= d;
        b.hi[a] += d;
      }
      return b;
    }
    bool overlaps(const Box& b) const
    {
      for(int a = 0; a < 3; ++a)
        if(b.lo[a] > hi[a] || lo[a] > b.hi[a])
          return false;
      return true;
    }
    double volume() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
  };

  // The local re-extraction. The collisions are grouped into boxes (a box around each collision,
  // reaching a target edge and a half beyond the changed samples; boxes closer than two edges
  // merged). In each box, the signed distance of the mesh is sampled and changed near the
  // collisions, and the marching-cubes triangles inside the box make the new patch. The mesh loses
  // its faces around the vertices within half an edge beyond the box, so that a band about an edge
  // wide separates each boundary loop of the hole from a boundary loop of the patch, which follows
  // it (the signed distance is unchanged near the box's sides); the two loops of each pair are
  // joined by the strip of triangles of least total rung length (as in contour stitching). The result is
  // checked (a closed, manifold mesh without self-intersection near the boxes); the function
  // returns false, the mesh untouched, when a check fails or the loops do not pair up, and the
  // caller re-extracts the whole surface.
  bool re_extract_locally(std::size_t& merges, std::size_t& splits)
  {
    // a loop that does not follow its partner (a sheet crossing a side of a box at a grazing angle)
    // is often fixed by a larger box
    for(int attempt = 0; attempt < 3; ++attempt) {
      merges = splits = 0;
      if(re_extract_in_boxes(2.0 * attempt * h_, merges, splits))
        return true;
    }
    return false;
  }

  // Removes the triangles around the vertices of a triangle soup (a part of a manifold one) whose
  // triangles form more than one fan.
  static void drop_pinches(std::size_t size, std::vector<std::array<std::size_t, 3> >& triangles)
  {
    std::vector<std::vector<std::size_t> > around(size);
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(std::size_t v : triangles[t])
        around[v].push_back(t);
    std::vector<bool> pinched(size, false);
    std::vector<std::size_t> fan;
    for(std::size_t v = 0; v < size; ++v) {
      const auto& ts = around[v];
      if(ts.size() < 2)
        continue;
      // the triangles reached from the first one through the edges at v (two triangles around v
      // share such an edge when they share another vertex)
      std::vector<bool> reached(ts.size(), false);
      reached[0] = true;
      fan.assign(1, 0);
      while(!fan.empty()) {
        const std::size_t i = fan.back();
        fan.pop_back();
        for(std::size_t j = 0; j < ts.size(); ++j) {
          if(reached[j])
            continue;
          bool shared = false;
          for(std::size_t a : triangles[ts[i]])
            for(std::size_t b : triangles[ts[j]])
              shared = shared || (a == b && a != v);
          if(shared) {
            reached[j] = true;
            fan.push_back(j);
          }
        }
      }
      pinched[v] = std::find(reached.begin(), reached.end(), false) != reached.end();
    }
    triangles.erase(std::remove_if(triangles.begin(), triangles.end(),
                                   [&](const std::array<std::size_t, 3>& t) {
                                     return pinched[t[0]] || pinched[t[1]] || pinched[t[2]];
                                   }),
                    triangles.end());
  }

  // The local re-extraction in boxes grown by `extra`.
  bool re_extract_in_boxes(double extra, std::size_t& merges, std::size_t& splits)
  {
    const double s = h_;
    const double core = delta_ + s + 1.5 * s + extra; // the changed samples' reach, and an edge and a half
    std::vector<Box> boxes;
    for(const Collision& c : collisions_) {
      const double x[3] = {CGAL::to_double(c.where.x()), CGAL::to_double(c.where.y()), CGAL::to_double(c.where.z())};
      boxes.push_back(Box{{x[0] - core, x[1] - core, x[2] - core}, {x[0] + core, x[1] + core, x[2] + core}});
    }
    // boxes closer than two edges (plus the half edge that each hole reaches beyond its box) merge
    for(bool merged = true; merged;) {
      merged = false;
      for(std::size_t i = 0; i < boxes.size(); ++i)
        for(std::size_t j = i + 1; j < boxes.size(); ++j)
          if(boxes[i].grown(1.5 * s).overlaps(boxes[j].grown(1.5 * s))) {
            for(int a = 0; a < 3; ++a) {
              boxes[i].lo[a] = (std::min)(boxes[i].lo[a], boxes[j].lo[a]);
              boxes[i].hi[a] = (std::max)(boxes[i].hi[a], boxes[j].hi[a]);
            }
            boxes.erase(boxes.begin() + std::ptrdiff_t(j));
            merged = true;
            --j;
          }
    }
    // boxes that cover most of the surface: the whole surface is re-extracted
    CGAL::Bbox_3 all;
    for(auto v : vertices(tm_))
      all += get(vpm_, v).bbox();
    double covered = 0;
    for(const Box& b : boxes)
      covered += b.volume();
    if(boxes.empty() || covered > 0.25 * (all.xmax() - all.xmin()) * (all.ymax() - all.ymin()) * (all.zmax() - all.zmin()))
      return false;

    // the patches: the marching-cubes triangles with their three vertices inside a box
    const double far = 4 * s;
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3> > triangles;
    {
      const internal::Mesh_signed_distance_3<Geom_traits, TriangleMesh, Vertex_point_map> distance(tm_, vpm_, where_);
      for(const Box& b : boxes) {
        internal::Grid_frame_3 grid;
        for(int a = 0; a < 3; ++a) {
          grid.spacing[a] = s;
          grid.origin[a] = b.lo[a] - s;
          grid.dims[a] = std::size_t(std::ceil((b.hi[a] - b.lo[a]) / s)) + 3;
        }
        std::vector<double> phi = distance.template sample<ConcurrencyTag>(grid, far);
        change_near_collisions(grid, phi, merges, splits);
        std::vector<std::array<double, 3> > coords;
        std::vector<std::array<std::size_t, 3> > cells;
        internal::marching_cubes(grid.dims, grid.spacing, grid.origin, phi, far, coords, cells);
        std::vector<std::size_t> index(coords.size(), std::numeric_limits<std::size_t>::max());
        for(const auto& t : cells) {
          bool inside = true;
          for(std::size_t w : t)
            inside = inside && b.contains(Point_3(coords[w][0], coords[w][1], coords[w][2]));
          if(!inside)
            continue;
          std::array<std::size_t, 3> u;
          for(int k = 0; k < 3; ++k) {
            std::size_t& id = index[t[std::size_t(k)]];
            if(id == std::numeric_limits<std::size_t>::max()) {
              const auto& c = coords[t[std::size_t(k)]];
              id = points.size();
              points.emplace_back(c[0], c[1], c[2]);
            }
            u[std::size_t(k)] = id;
          }
          triangles.push_back(u);
        }
      }
    }
    // a vertex of the patch's rim where two fans of triangles touch is not manifold: the triangles
    // around it go (the rim moves inwards there)
    for(int round = 0; round < 4 && !CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles); ++round)
      drop_pinches(points.size(), triangles);
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles))
      return false;

    // the mesh without its faces near the boxes, with the patches
    TriangleMesh work;
    auto drift = get(CGAL::dynamic_vertex_property_t<double>(), work);
    {
      std::vector<std::pair<vertex_descriptor, vertex_descriptor> > copied;
      CGAL::copy_face_graph(tm_, work, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(copied)));
      auto old_drift = get(CGAL::dynamic_vertex_property_t<double>(), tm_);
      for(std::size_t i = 0; i < verts_.size() && drift_.size() == verts_.size(); ++i)
        put(old_drift, verts_[i], drift_[i]);
      for(const auto& p : copied)
        put(drift, p.second, drift_.size() == verts_.size() ? get(old_drift, p.first) : 0.0);
    }
    auto wpm = get(CGAL::vertex_point, work);
    // the faces with a vertex within `d` of a box
    auto faces_near_boxes = [&](double d) {
      std::vector<face_descriptor> out;
      for(auto f : faces(work)) {
        bool near = false;
        for(auto v : CGAL::vertices_around_face(halfedge(f, work), work))
          for(const Box& b : boxes)
            near = near || b.grown(d).contains(get(wpm, v));
        if(near)
          out.push_back(f);
      }
      return out;
    };
    for(face_descriptor f : faces_near_boxes(0.5 * s))
      CGAL::Euler::remove_face(halfedge(f, work), work);
    // the boundary loops, each as its border halfedges in order
    auto loops_of = [&](auto&& keep) {
      std::vector<std::vector<halfedge_descriptor> > loops;
      auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), work);
      for(halfedge_descriptor hd : halfedges(work)) {
        if(!CGAL::is_border(hd, work) || get(seen, hd) || !keep(hd))
          continue;
        std::vector<halfedge_descriptor> loop;
        for(halfedge_descriptor g = hd; !get(seen, g); g = next(g, work)) {
          put(seen, g, true);
          loop.push_back(g);
        }
        loops.push_back(std::move(loop));
      }
      return loops;
    };
    // a vertex on two boundary loops of the hole (a pinch) cannot be stitched
    auto borders = get(CGAL::dynamic_vertex_property_t<int>(), work);
    for(halfedge_descriptor hd : halfedges(work))
      if(CGAL::is_border(hd, work)) {
        const vertex_descriptor v = target(hd, work);
        put(borders, v, get(borders, v) + 1);
        if(get(borders, v) > 1)
          return false;
      }
    const auto holes = loops_of([](halfedge_descriptor) { return true; });
    auto fresh = get(CGAL::dynamic_vertex_property_t<bool>(), work);
    {
      TriangleMesh patch;
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, patch);
      std::vector<std::pair<vertex_descriptor, vertex_descriptor> > copied;
      CGAL::copy_face_graph(patch, work, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(copied)));
      for(const auto& p : copied)
        put(fresh, p.second, true);
    }
    const auto rims = loops_of([&](halfedge_descriptor hd) { return get(fresh, target(hd, work)); });
    if(holes.size() != rims.size())
      return false;
    // each hole with the patch loop nearest to it on average, one to one
    auto nearest_distance = [&](const Point_3& p, const std::vector<halfedge_descriptor>& loop) {
      double best = inf();
      for(halfedge_descriptor g : loop)
        best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(p, get(wpm, source(g, work)))));
      return std::sqrt(best);
    };
    std::vector<std::size_t> rim_of(holes.size());
    std::vector<bool> taken(rims.size(), false);
    for(std::size_t i = 0; i < holes.size(); ++i) {
      double best = inf();
      std::size_t arg = rims.size();
      for(std::size_t j = 0; j < rims.size(); ++j) {
        double sum = 0;
        for(halfedge_descriptor g : holes[i])
          sum += nearest_distance(get(wpm, source(g, work)), rims[j]);
        const double mean = sum / double(holes[i].size());
        if(mean < best) {
          best = mean;
          arg = j;
        }
      }
      if(arg == rims.size() || taken[arg] || best > 3 * s)
        return false;
      taken[arg] = true;
      rim_of[i] = arg;
    }
    // the strips: along the hole's border, and back along the patch's
    std::vector<face_descriptor> strip;
    for(std::size_t i = 0; i < holes.size(); ++i) {
      std::vector<vertex_descriptor> a, b;
      for(halfedge_descriptor g : holes[i])
        a.push_back(source(g, work));
      for(halfedge_descriptor g : rims[rim_of[i]])
        b.push_back(source(g, work));
      const std::size_t m = a.size(), n = b.size();
      std::size_t j0 = 0;
      double best = inf();
      for(std::size_t j = 0; j < n; ++j) {
        const double d = CGAL::to_double(CGAL::squared_distance(get(wpm, a[0]), get(wpm, b[j])));
        if(d < best) {
          best = d;
          j0 = j;
        }
      }
      auto A = [&](std::size_t k) { return a[k % m]; };
      auto C = [&](std::size_t k) { return b[(j0 + n - k % n) % n]; };
      auto length = [&](vertex_descriptor u, vertex_descriptor v) {
        return CGAL::to_double(CGAL::squared_distance(get(wpm, u), get(wpm, v)));
      };
      // the strip of least total rung length (dynamic programming over the pairs of positions)
      const std::size_t w = n + 1;
      std::vector<double> cost((m + 1) * w, inf());
      std::vector<char> from((m + 1) * w, 0);
      cost[0] = 0;
      for(std::size_t p = 0; p <= m; ++p)
        for(std::size_t q = 0; q <= n; ++q) {
          const double c = cost[p * w + q];
          if(p < m && c + std::sqrt(length(A(p + 1), C(q))) < cost[(p + 1) * w + q]) {
            cost[(p + 1) * w + q] = c + std::sqrt(length(A(p + 1), C(q)));
            from[(p + 1) * w + q] = 'a';
          }
          if(q < n && c + std::sqrt(length(A(p), C(q + 1))) < cost[p * w + q + 1]) {
            cost[p * w + q + 1] = c + std::sqrt(length(A(p), C(q + 1)));
            from[p * w + q + 1] = 'c';
          }
        }
      std::vector<std::array<vertex_descriptor, 3> > band;
      for(std::size_t p = m, q = n; p > 0 || q > 0;) {
        if(from[p * w + q] == 'a') {
          --p;
          band.push_back({A(p), A(p + 1), C(q)});
        } else {
          --q;
          band.push_back({C(q + 1), C(q), A(p)});
        }
      }
      for(auto t = band.rbegin(); t != band.rend(); ++t) {
        if(!CGAL::Euler::can_add_face(*t, work))
          return false;
        const face_descriptor f = CGAL::Euler::add_face(*t, work);
        if(f == boost::graph_traits<TriangleMesh>::null_face())
          return false;
        strip.push_back(f);
      }
    }
    if(!CGAL::is_closed(work) || !CGAL::is_valid_polygon_mesh(work))
      return false;
    // no self-intersection near the boxes
    if(CGAL::Polygon_mesh_processing::does_self_intersect<ConcurrencyTag>(faces_near_boxes(2.5 * s), work))
      return false;
    // the new vertices, and those of the strips, are relaxed first
    for(face_descriptor f : strip)
      for(auto v : CGAL::vertices_around_face(halfedge(f, work), work))
        put(fresh, v, true);
    for(auto v : vertices(work))
      if(get(fresh, v))
        put(drift, v, h_);
    std::vector<std::pair<vertex_descriptor, vertex_descriptor> > copied;
    CGAL::clear(tm_);
    CGAL::copy_face_graph(work, tm_, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(copied)));
    vpm_ = get(CGAL::vertex_point, tm_);
    auto new_drift = get(CGAL::dynamic_vertex_property_t<double>(), tm_);
    for(const auto& pr : copied)
      put(new_drift, pr.second, get(drift, pr.first));
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.resize(verts_.size());
    for(std::size_t i = 0; i < verts_.size(); ++i)
      drift_[i] = get(new_drift, verts_[i]);
    return true;
  }

  // Removes the components smaller than a target edge that have an edge shorter than 0.3 target
  // edges: below the model's resolution, and the relaxation cannot collapse them (a tetrahedron of
  // a marching-cubes bubble around one grid sample); left, they would shrink under their curvature
  // and bound the time step of the whole surface.
  void remove_specks()
  {
    constexpr std::size_t most = 64; // the most vertices of a speck
    std::vector<vertex_descriptor> gone;
    auto seen = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    for(auto e : edges(tm_)) {
      const halfedge_descriptor hd = halfedge(e, tm_);
      if(edge_length(hd) >= 0.3 * h_ || get(seen, target(hd, tm_)))
        continue;
      // the component, unless it has more than `most` vertices
      std::vector<vertex_descriptor> part(1, target(hd, tm_));
      put(seen, part[0], true);
      CGAL::Bbox_3 box = get(vpm_, part[0]).bbox();
      for(std::size_t i = 0; i < part.size() && part.size() <= most; ++i)
        for(vertex_descriptor w : CGAL::vertices_around_target(halfedge(part[i], tm_), tm_))
          if(!get(seen, w)) {
            put(seen, w, true);
            part.push_back(w);
            box += get(vpm_, w).bbox();
          }
      const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                        CGAL::square(box.zmax() - box.zmin()));
      if(part.size() <= most && diagonal < h_)
        gone.insert(gone.end(), part.begin(), part.end());
    }
    if(gone.empty())
      return;
    auto doomed = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    std::vector<face_descriptor> fs;
    for(vertex_descriptor v : gone) {
      put(doomed, v, true);
      for(face_descriptor f : CGAL::faces_around_target(halfedge(v, tm_), tm_))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          fs.push_back(f);
    }
    std::sort(fs.begin(), fs.end());
    fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
    std::vector<vertex_descriptor> vs;
    std::vector<double> ds;
    const bool with_drift = drift_.size() == verts_.size();
    for(std::size_t i = 0; i < verts_.size(); ++i)
      if(!get(doomed, verts_[i])) {
        vs.push_back(verts_[i]);
        if(with_drift)
          ds.push_back(drift_[i]);
      }
    for(face_descriptor f : fs)
      CGAL::Euler::remove_face(halfedge(f, tm_), tm_);
    verts_.swap(vs);
    if(with_drift)
      drift_.swap(ds);
    ++removed_specks_;
  }

  // Relaxes the mesh. A split vertex goes on the curve through the edge's ends that the
  // ends' normals define (the midpoint moved by (n_b - n_a) . (b - a) / 8 along the mean normal,
  // the sagitta on a sphere), so that the splits of a growing surface do not flatten it.
  //
  // With a positive `threshold`, only the faces around the vertices that moved by `threshold`
  // since they were last relaxed (their drift) and the faces of the edges shorter than the
  // relaxation's minimum are relaxed; with 0, the whole mesh. Without `remesh`, the connectivity
  // stays (no split, collapse or flip: the tangential smoothing only).
  Relaxation_report relax(unsigned smoothing, double threshold = 0, bool remesh = true)
  {
    if(faces(tm_).empty())
      return Relaxation_report();
    // the drift of the vertices outside the region, through the changes of the relaxation
    auto drift = get(CGAL::dynamic_vertex_property_t<double>(), tm_);
    auto in_region = get(CGAL::dynamic_vertex_property_t<bool>(), tm_);
    std::vector<face_descriptor> region;
    std::vector<vertex_descriptor> vs;
    const bool partial = threshold > 0 && drift_.size() == verts_.size();
    if(partial) {
      for(std::size_t i = 0; i < verts_.size(); ++i)
        put(drift, verts_[i], drift_[i]);
      for(auto f : faces(tm_)) {
        // the faces around the vertices that moved, and the faces of the short edges (which
        // shorten the time step of the whole surface), wherever they are
        bool moved = false;
        for(auto g : CGAL::halfedges_around_face(halfedge(f, tm_), tm_))
          moved = moved || get(drift, target(g, tm_)) >= threshold || edge_length(g) < min_edge_ratio * h_;
        if(!moved)
          continue;
        region.push_back(f);
        for(auto v : CGAL::vertices_around_face(halfedge(f, tm_), tm_))
          if(!get(in_region, v)) {
            put(in_region, v, true);
            vs.push_back(v);
          }
      }
      for(vertex_descriptor v : vs)
        put(drift, v, 0.0);
    } else {
      region.assign(faces(tm_).begin(), faces(tm_).end());
      vs.assign(vertices(tm_).begin(), vertices(tm_).end());
    }
    auto normals = get(CGAL::dynamic_vertex_property_t<Vector_3>(), tm_);
    const std::vector<Vector_3> ns = vertex_normals(vs);
    for(std::size_t i = 0; i < vs.size(); ++i)
      put(normals, vs[i], ns[i]);
    auto on_split = [&](vertex_descriptor v, vertex_descriptor a, vertex_descriptor b) {
      const Vector_3 na = get(normals, a), nb = get(normals, b);
      Vector_3 n = na + nb;
      const double l = internal::vector_length(n);
      n = l > 0 ? n / l : na;
      const double bulge = CGAL::to_double((nb - na) * (get(vpm_, b) - get(vpm_, a))) / 8;
      put(vpm_, v, get(vpm_, v) + bulge * n);
      put(normals, v, n);
    };
    const Relaxation_report report = !remesh
      ? relax_mesh_region(tm_, region, CGAL::parameters::number_of_relaxation_steps(smoothing).do_flip(false))
      : relax_mesh_region(tm_, region,
                      parameters::maximum_edge_length(4.0 / 3.0 * h_,
                      parameters::minimum_edge_length(min_edge_ratio * h_,
                      parameters::maximum_length_after_collapse(2.0 * h_,
                      parameters::edge_split_visitor(std::ref(on_split),
                      CGAL::parameters::number_of_relaxation_steps(smoothing))))));
    verts_.assign(vertices(tm_).begin(), vertices(tm_).end());
    drift_.assign(verts_.size(), 0.0);
    if(partial)
      for(std::size_t i = 0; i < verts_.size(); ++i)
        drift_[i] = get(drift, verts_[i]);
    return report;
  }

  TriangleMesh& tm_;
  Vertex_point_map vpm_;
  const char* where_;
  double h_ = 1, delta_ = 1.5;
  CGAL::Bbox_3 domain_ = CGAL::Bbox_3(-inf(), -inf(), -inf(), inf(), inf(), inf());
  std::vector<vertex_descriptor> verts_;
  std::vector<double> drift_; // how far each vertex of verts_ moved since it was last relaxed
  std::vector<Collision> collisions_;
  std::vector<std::size_t> partner_;
  Spatial_hash_3<std::size_t> hash_;
  std::size_t merges_ = 0, splits_ = 0, re_extractions_ = 0, local_re_extractions_ = 0, removed_specks_ = 0;
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
