#include <DeformableSurface/assembly_deformation.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;
using Deformation = DS::Assembly_deformation_3<Mesh>;
using PV = Deformation::Vertex;

namespace {

// a rectangle sheet [x0, x0 + a] x [y0, y0 + b] at height z, or (vertical) in the plane x = x0 when
// `vertical`: then its second direction is z
Mesh sheet(double x0, double y0, double z, double a, double b, int nu, int nv, bool vertical = false)
{
  Mesh m;
  std::vector<VD> v;
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i <= nu; ++i) {
      const double u = a * i / nu, w = b * j / nv;
      v.push_back(vertical ? m.add_vertex(Point(x0, y0 + u, z + w)) : m.add_vertex(Point(x0 + u, y0 + w, z)));
    }
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const auto at = [&](int ii, int jj) { return v[std::size_t(ii + (nu + 1) * jj)]; };
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

double dist(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

} // namespace

TEST_CASE("no motion leaves the mesh; a rigid motion of all handles moves it rigidly", "[assembly_deformation]")
{
  Mesh m = ds_test::icosphere<K>(3);
  const std::vector<Point> before = ds_test::positions(m);
  {
    Deformation d(m);
    d.insert_fixed_vertices_if([](const Point& p) { return p.z() < -0.6; });
    d.insert_handle_vertices_if([](const Point& p) { return p.z() > 0.6; });
    REQUIRE(d.preprocess());
    d.deform();
    for(VD v : vertices(m))
      REQUIRE(dist(m.point(v), before[std::size_t(v)]) < 1e-9);
  }
  {
    Deformation d(m);
    std::vector<PV> all;
    for(VD v : vertices(m))
      if(m.point(v).z() > 0.5 || m.point(v).x() > 0.7)
        all.push_back(PV{0, v});
    d.insert_handle_vertices(all);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    d.set_handle_transformation(q, Vector(0.3, -0.2, 0.5), Point(0.1, 0, 0));
    d.deform();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    for(VD v : vertices(m)) {
      const Eigen::Vector3d p0(before[std::size_t(v)].x() - 0.1, before[std::size_t(v)].y(), before[std::size_t(v)].z());
      const Eigen::Vector3d e = R * p0 + Eigen::Vector3d(0.1 + 0.3, -0.2, 0.5);
      REQUIRE(dist(m.point(v), Point(e.x(), e.y(), e.z())) < 1e-9);
    }
  }
}

TEST_CASE("a form feature keeps its shape exactly; a second move needs no refactorization", "[assembly_deformation]")
{
  Mesh m = sheet(0, 0, 0, 2, 1, 40, 20);
  std::vector<PV> feature;
  for(VD v : vertices(m))
    if(dist(m.point(v), Point(1, 0.5, 0)) < 0.2)
      feature.push_back(PV{0, v});
  REQUIRE(feature.size() > 10);
  Deformation d(m);
  d.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05; });
  d.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95; });
  d.add_form_feature(feature);
  REQUIRE(d.preprocess());
  const std::vector<Point> before = ds_test::positions(m);
  d.set_handle_transformation(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())), Vector(0, 0, 0.6));
  d.deform();
  CHECK(d.number_of_factorizations() == 1);
  for(const PV& a : feature)
    for(const PV& b : feature)
      REQUIRE(std::abs(dist(m.point(a.vertex), m.point(b.vertex)) - dist(before[std::size_t(a.vertex)], before[std::size_t(b.vertex)])) < 1e-9);
  // the surface did bend there: the feature moved up
  CHECK(m.point(feature.front().vertex).z() > 0.1);
  // a second move: back-substitutions only, and the same result as a fresh deformation
  d.set_handle_transformation(Vector(0, 0.3, -0.4));
  d.deform();
  CHECK(d.number_of_factorizations() == 1);
  CHECK(m.point(VD(40)).y() == Approx(0.3).margin(0.02)); // the handle corner (2, 0) followed
  Mesh fresh = sheet(0, 0, 0, 2, 1, 40, 20);
  Deformation e(fresh);
  e.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05; });
  e.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95; });
  e.add_form_feature(feature);
  e.set_handle_transformation(Vector(0, 0.3, -0.4));
  e.deform();
  for(VD v : vertices(m))
    REQUIRE(dist(m.point(v), fresh.point(v)) < 1e-12);
}

TEST_CASE("a link carries a disconnected part along; an unlinked part stays", "[assembly_deformation]")
{
  std::vector<Mesh> parts{sheet(0, 0, 0, 2, 1, 20, 10), sheet(0, 0, 0.1, 2, 1, 20, 10), sheet(0, 0, -0.5, 2, 1, 20, 10)};
  const std::vector<Point> floating = ds_test::positions(parts[2]);
  Deformation d(parts);
  d.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05 && p.z() == 0; });
  d.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95 && p.z() == 0; });
  // the upper sheet is linked to the lower one near the handle, by the automatic detection
  std::vector<PV> region;
  for(VD v : vertices(parts[1]))
    if(parts[1].point(v).x() > 1.0)
      region.push_back(PV{1, v});
  const std::size_t links = d.add_links_in_region(region, 0.15);
  CHECK(links > 10);
  CHECK(links < region.size()); // one-ring neighbours of linked vertices are skipped
  {
    // the detection uses the original positions, also after a deformation
    std::vector<Mesh> copy{parts[0], parts[1], parts[2]};
    Deformation c(copy);
    c.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05 && p.z() == 0; });
    c.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95 && p.z() == 0; });
    c.set_handle_transformation(Vector(0, 0, 5));
    c.deform();
    std::vector<PV> region1;
    for(VD v : vertices(copy[1]))
      if(copy[1].point(v).x() > 1.0)
        region1.push_back(PV{1, v});
    CHECK(c.add_links_in_region(region1, 0.15) == links);
  }
  const double angle = 0.6;
  d.set_handle_transformation(Eigen::Quaterniond(Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY())), Vector(0, 0, 0.8));
  const DS::Assembly_deformation_report r = d.deform();
  CHECK(r.free_parts == 1);
  // the unlinked sheet did not move
  for(VD v : vertices(parts[2]))
    REQUIRE(parts[2].point(v) == floating[std::size_t(v)]);
  // the upper sheet followed: at the far end it stays about 0.1 from the lower sheet, along the
  // lower sheet's turned normal (the link offset rotated with it)
  const VD far_low(20 + 21 * 5), far_up(20 + 21 * 5);
  const Point a = parts[0].point(far_low), b = parts[1].point(far_up);
  CHECK(dist(a, b) == Approx(0.1).epsilon(0.1));
  const Vector n(-std::sin(angle), 0, std::cos(angle)); // the lower sheet's normal turned about y by -angle
  CHECK(((b - a) / std::sqrt((b - a).squared_length())) * n > 0.95);
  CHECK(b.z() > 0.5);
}

TEST_CASE("a T-shaped non-manifold shell keeps the angle between its sheets", "[assembly_deformation]")
{
  // a base plate and a rib standing on its middle line x = 1: the junction vertices coincide
  std::vector<Mesh> parts{sheet(0, 0, 0, 2, 1, 40, 20), sheet(1, 0, 0, 1, 0.4, 20, 8, true)};
  Deformation d(parts);
  CHECK(d.number_of_welded_vertices() == d.number_of_vertices() - 21);
  d.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05; });
  d.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95; });
  d.set_handle_transformation(Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY())), Vector(0, 0, 0.5));
  d.deform();
  // along the junction: the rib's direction (junction to the vertex above) against the base's normal
  double worst = 0;
  for(int i = 2; i <= 18; ++i) {
    const auto at = [](int k) { return VD(Mesh::size_type(k)); };
    const VD on_rib = at(i), above = at(i + 21);
    const VD base = at(20 + 41 * i), next_x = at(21 + 41 * i), next_y = at(20 + 41 * (i + 1));
    const Vector up = parts[1].point(above) - parts[1].point(on_rib);
    const Vector n = CGAL::cross_product(parts[0].point(next_x) - parts[0].point(base), parts[0].point(next_y) - parts[0].point(base));
    REQUIRE(dist(parts[1].point(on_rib), parts[0].point(base)) < 1e-9); // still welded
    const double cosine = up * n / std::sqrt(up.squared_length() * n.squared_length());
    worst = std::max(worst, std::acos(std::min(1.0, cosine)) * 180 / M_PI);
  }
  CHECK(worst < 2.0);
  // and the plate did bend
  CHECK(parts[0].point(VD(40)).z() > 0.3);
}

TEST_CASE("bad input gets a clear error", "[assembly_deformation]")
{
  Mesh m = sheet(0, 0, 0, 1, 1, 4, 4);
  Deformation d(m);
  CHECK_THROWS_WITH(d.preprocess(), Catch::Contains("no vertex is fixed or a handle"));
  CHECK_THROWS_AS(d.deform(), std::invalid_argument);
  CHECK_THROWS_WITH(d.insert_handle_vertices(std::vector<PV>{PV{0, VD(1000)}}), Catch::Contains("not a vertex of part 0"));
  CHECK_THROWS_WITH(d.insert_handle_vertices(std::vector<PV>{PV{3, VD(0)}}), Catch::Contains("no part 3"));
  CHECK_THROWS_WITH(d.add_link(PV{0, VD(0)}, PV{0, VD(0)}), Catch::Contains("itself"));
  CHECK_THROWS_WITH(d.add_link(PV{0, VD(0)}, {PV{0, VD(1)}, PV{0, VD(2)}}, {0.5, 0.6}), Catch::Contains("sum to 1"));
  CHECK_THROWS_WITH(d.add_link(PV{0, VD(0)}, {PV{0, VD(1)}, PV{0, VD(2)}}, {1.5, -0.5}), Catch::Contains("[0, 1]"));
  CHECK_THROWS_WITH(d.add_form_feature(std::vector<PV>{}), Catch::Contains("no vertex"));
  d.add_form_feature(std::vector<PV>{PV{0, VD(0)}, PV{0, VD(1)}});
  CHECK_THROWS_WITH(d.add_form_feature(std::vector<PV>{PV{0, VD(1)}}), Catch::Contains("already in a form feature"));
  CHECK_THROWS_WITH(d.set_handle_transformation(Eigen::Quaterniond(2, 0, 0, 0), Vector(0, 0, 0)), Catch::Contains("unit quaternion"));

  std::vector<Mesh> none;
  CHECK_THROWS_WITH(Deformation(none), Catch::Contains("no part"));
  Mesh bad = m;
  bad.point(VD(3)) = Point(std::nan(""), 0, 0);
  CHECK_THROWS_WITH(Deformation(bad), Catch::Contains("non-finite"));

  // a system that cannot be solved: a zero-area face (its cotangent weights are infinite) is refused
  // when the deformation is built, before anything changes
  Mesh flat;
  const VD a = flat.add_vertex(Point(0, 0, 0)), b = flat.add_vertex(Point(1, 0, 0)), c = flat.add_vertex(Point(2, 0, 0)),
           e = flat.add_vertex(Point(0, 1, 0));
  flat.add_face(a, b, c);
  flat.add_face(a, c, e);
  CHECK_THROWS_WITH(Deformation(flat), Catch::Contains("degenerate face"));
  // a part that no constraint reaches is left alone, and said so
  std::vector<Mesh> two{sheet(0, 0, 0, 1, 1, 2, 2), sheet(0, 0, 1, 1, 1, 2, 2)};
  Deformation t(two);
  t.insert_handle_vertices(std::vector<PV>{PV{0, VD(0)}});
  t.set_handle_transformation(Vector(0, 0, 1));
  const auto r = t.deform();
  CHECK(r.free_parts == 1);
  CHECK(r.moved_vertices == 9);
  CHECK(two[1].point(VD(0)) == Point(0, 0, 1));
  // a link inside a free group: the group stays free, the link is not solved
  std::vector<Mesh> three{sheet(0, 0, 0, 1, 1, 2, 2), sheet(0, 0, 1, 1, 1, 2, 2), sheet(0, 0, 2, 1, 1, 2, 2)};
  Deformation u(three);
  u.insert_handle_vertices(std::vector<PV>{PV{0, VD(0)}});
  u.add_link(PV{1, VD(0)}, PV{2, VD(0)});
  u.set_handle_transformation(Vector(0, 0, 1));
  CHECK(u.deform().free_parts == 1);
  CHECK(three[2].point(VD(0)) == Point(0, 0, 2));
  // a region with a bad vertex adds no link and leaves the deformation usable
  CHECK_THROWS_WITH(u.add_links_in_region(std::vector<PV>{PV{1, VD(0)}, PV{1, VD(100000)}}, 2.0), Catch::Contains("not a vertex"));
  CHECK(u.number_of_links() == 1);
  u.deform();
}

TEST_CASE("vertex, edge and face links carry a part rigidly under a rigid motion", "[assembly_deformation]")
{
  // part 1 floats above part 0, offset so that its vertices are above edges and faces of part 0
  std::vector<Mesh> parts{sheet(0, 0, 0, 1, 1, 4, 4), sheet(0.05, 0.1, 0.2, 1, 1, 4, 4)};
  const std::vector<Point> before1 = ds_test::positions(parts[1]);
  const std::vector<Point> before0 = ds_test::positions(parts[0]);
  Deformation d(parts);
  std::vector<PV> all0;
  for(VD v : vertices(parts[0]))
    all0.push_back(PV{0, v});
  d.insert_handle_vertices(all0);
  d.add_link(PV{1, VD(0)}, PV{0, VD(0)});                                                      // vertex
  d.add_link(PV{1, VD(4)}, {PV{0, VD(3)}, PV{0, VD(4)}}, {0.3, 0.7});                          // edge
  d.add_link(PV{1, VD(24)}, {PV{0, VD(18)}, PV{0, VD(19)}, PV{0, VD(24)}}, {0.2, 0.3, 0.5});   // face
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -1, 0.2).normalized()));
  d.set_handle_transformation(q, Vector(1, 2, 3), Point(0, 0, 0));
  const auto r = d.deform();
  CHECK(r.free_parts == 0);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  auto moved = [&](const Point& p) {
    const Eigen::Vector3d e = R * Eigen::Vector3d(p.x(), p.y(), p.z()) + Eigen::Vector3d(1, 2, 3);
    return Point(e.x(), e.y(), e.z());
  };
  for(VD v : vertices(parts[1]))
    REQUIRE(dist(parts[1].point(v), moved(before1[std::size_t(v)])) < 1e-9);
  for(VD v : vertices(parts[0]))
    REQUIRE(dist(parts[0].point(v), moved(before0[std::size_t(v)])) < 1e-9);
}

TEST_CASE("a T-shaped shell read as a polygon soup: the junction is recovered and its angle kept", "[assembly_deformation]")
{
  // the soup: the plate and the rib share the points of the junction line (edges of three faces)
  const Mesh plate = sheet(0, 0, 0, 2, 1, 40, 20), rib = sheet(1, 0, 0, 1, 0.4, 20, 8, true);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::map<Point, std::size_t> index;
  for(const Mesh* m : {&plate, &rib})
    for(auto f : faces(*m)) {
      std::vector<std::size_t> poly;
      for(VD v : vertices_around_face(halfedge(f, *m), *m)) {
        const auto it = index.emplace(m->point(v), points.size());
        if(it.second)
          points.push_back(m->point(v));
        poly.push_back(it.first->second);
      }
      polygons.push_back(poly);
    }
  CHECK_FALSE(CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons)); // it had to split the junction
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  Deformation d(m);
  CHECK(d.number_of_vertices() > d.number_of_welded_vertices()); // the split junction is welded back
  d.insert_fixed_vertices_if([](const Point& p) { return p.x() < 0.05; });
  d.insert_handle_vertices_if([](const Point& p) { return p.x() > 1.95; });
  d.set_handle_transformation(Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY())), Vector(0, 0, 0.5));
  d.deform();
  // the rib's vertices just above the junction against the plate's normal there
  double worst = 0;
  std::size_t measured = 0;
  for(VD v : vertices(m)) {
    const Point p0 = d.original_position(PV{0, v});
    if(std::abs(p0.x() - 1) > 1e-9 || std::abs(p0.z() - 0.05) > 1e-9 || p0.y() < 0.1 || p0.y() > 0.9)
      continue;
    // the rib vertex (1, y, 0.05) and, below it, the junction and the plate vertices next to it
    VD below = v, right = v, ahead = v;
    for(VD w : vertices(m)) {
      const Point q = d.original_position(PV{0, w});
      if(dist(q, Point(1, p0.y(), 0)) < 1e-9)
        below = w;
      if(dist(q, Point(1.05, p0.y(), 0)) < 1e-9)
        right = w;
      if(dist(q, Point(1, p0.y() + 0.05, 0)) < 1e-9)
        ahead = w;
    }
    const Vector up = m.point(v) - m.point(below);
    const Vector n = CGAL::cross_product(m.point(right) - m.point(below), m.point(ahead) - m.point(below));
    const double cosine = up * n / std::sqrt(up.squared_length() * n.squared_length());
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(cosine))) * 180 / M_PI);
    ++measured;
  }
  CHECK(measured == 17);
  CHECK(worst < 2.0);
}
