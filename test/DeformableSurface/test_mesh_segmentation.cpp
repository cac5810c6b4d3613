#include <DeformableSurface/mesh_segmentation.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;
using FD = Mesh::Face_index;

namespace {

// A closed surface of revolution around z, z in [-2, 2], radius r(z) with a narrow neck at z = z0:
// the neck is a ring of concave (valley) edges.
Mesh dumbbell(double z0, int rings = 60, int m = 32)
{
  Mesh out;
  auto r = [&](double z) {
    const double base = std::sqrt(std::max(0.0, 4 - z * z)) * 0.5;
    return base * (1 - 0.6 * std::exp(-(z - z0) * (z - z0) / 0.02));
  };
  const VD south = out.add_vertex(Point(0, 0, -2)), north = out.add_vertex(Point(0, 0, 2));
  std::vector<std::vector<VD> > ring;
  for(int i = 1; i < rings; ++i) {
    const double z = -2 + 4.0 * i / rings;
    std::vector<VD> row;
    for(int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * j / m;
      row.push_back(out.add_vertex(Point(r(z) * std::cos(a), r(z) * std::sin(a), z)));
    }
    ring.push_back(row);
  }
  for(int j = 0; j < m; ++j) {
    const int k = (j + 1) % m;
    out.add_face(south, ring.front()[std::size_t(k)], ring.front()[std::size_t(j)]);
    out.add_face(north, ring.back()[std::size_t(j)], ring.back()[std::size_t(k)]);
    for(std::size_t i = 0; i + 1 < ring.size(); ++i) {
      out.add_face(ring[i][std::size_t(j)], ring[i][std::size_t(k)], ring[i + 1][std::size_t(k)]);
      out.add_face(ring[i][std::size_t(j)], ring[i + 1][std::size_t(k)], ring[i + 1][std::size_t(j)]);
    }
  }
  return out;
}

double face_z(const Mesh& m, FD f)
{
  double z = 0;
  for(VD v : vertices_around_face(halfedge(f, m), m))
    z += m.point(v).z() / 3;
  return z;
}

} // namespace

TEST_CASE("two markers split a dumbbell at its concave neck, not half way between them", "[mesh_segmentation]")
{
  for(double z0 : {-0.7, 0.5}) {
    Mesh m = dumbbell(z0);
    REQUIRE(CGAL::is_valid_polygon_mesh(m));
    auto patch = m.add_property_map<FD, int>("f:patch", -1).first;
    const std::vector<VD> markers{VD(0), VD(1)}; // the poles
    const DS::Segmentation_report r = DS::marker_controlled_segmentation(m, markers, patch);
    CHECK(r.unreached_faces == 0);
    REQUIRE(r.faces_per_region.size() == 2);
    CHECK(r.faces_per_region[0] + r.faces_per_region[1] == num_faces(m));
    // every face below the neck belongs to the south marker, every face above to the north one
    std::size_t wrong = 0;
    for(FD f : faces(m)) {
      const double z = face_z(m, f);
      if(std::abs(z - z0) < 0.1)
        continue;
      wrong += (get(patch, f) == (z < z0 ? 0 : 1)) ? 0 : 1;
    }
    CHECK(wrong == 0);
    // each region is connected: flooding grows regions face by face
    for(int label : {0, 1}) {
      std::vector<FD> stack;
      std::vector<char> seen(num_faces(m), 0);
      for(FD f : faces(m))
        if(get(patch, f) == label) {
          stack.push_back(f);
          seen[std::size_t(f)] = 1;
          break;
        }
      std::size_t count = 0;
      while(!stack.empty()) {
        const FD f = stack.back();
        stack.pop_back();
        ++count;
        for(auto h : halfedges_around_face(halfedge(f, m), m)) {
          const FD g = face(opposite(h, m), m);
          if(g != Mesh::null_face() && get(patch, g) == label && !seen[std::size_t(g)]) {
            seen[std::size_t(g)] = 1;
            stack.push_back(g);
          }
        }
      }
      CHECK(count == r.faces_per_region[std::size_t(label)]);
    }
  }
}

TEST_CASE("on a convex surface the regions meet half way; bad markers are refused", "[mesh_segmentation]")
{
  Mesh m = ds_test::icosphere<K>(3);
  VD a = *vertices(m).begin(), b = a;
  for(VD v : vertices(m)) {
    if(m.point(v).z() > m.point(a).z())
      a = v;
    if(m.point(v).z() < m.point(b).z())
      b = v;
  }
  auto patch = m.add_property_map<FD, std::size_t>("f:patch", 7).first;
  const auto r = DS::marker_controlled_segmentation(m, std::vector<VD>{a, b}, patch);
  CHECK(r.faces_per_region[0] == Approx(double(num_faces(m)) / 2).epsilon(0.1));
  for(FD f : faces(m))
    if(std::abs(face_z(m, f)) > 0.3)
      CHECK(get(patch, f) == (face_z(m, f) > 0 ? 0u : 1u));

  CHECK_THROWS_WITH(DS::marker_controlled_segmentation(m, std::vector<VD>{}, patch),
                    Catch::Contains("no marker"));
  CHECK_THROWS_WITH(DS::marker_controlled_segmentation(m, std::vector<VD>{a, a}, patch),
                    Catch::Contains("repeats"));
  const VD lone = m.add_vertex(Point(3, 3, 3));
  CHECK_THROWS_WITH(DS::marker_controlled_segmentation(m, std::vector<VD>{lone}, patch),
                    Catch::Contains("isolated"));
}
