// Curvature-preserving deformation of an assembly of shells (Masuda, Ogawa): the vertices in the
// --fixed box stay, those in the --handle box follow a rigid motion, every vertex keeps its
// mean-curvature normal up to a rotation that is interpolated from the handles; disconnected
// parts closer than --link-distance are linked, non-manifold junctions (coincident vertices of
// the sheets) keep the angles between their sheets, holes are form features that move rigidly.
//
//   deform_assembly [in.off|.ply|.stl] [out.off] [--fixed BOX] [--handle BOX] [--translate dx,dy,dz]
//                   [--rotate ax,ay,az,degrees] [--link-distance D] [--picture FILE]
//
// Boxes are xmin,ymin,zmin,xmax,ymax,zmax relative to the input's bounding box (0..1 per axis).
// Default (or the input name `generated`): a generated shell assembly, a plate with a hole and a rib standing on it (a
// non-manifold junction), and a second plate above the rib with a gap (linked to it), its right
// end lifted and turned. An input file is read as a polygon soup (non-manifold edges and vertices
// are split into sheets by CGAL's orient_polygon_soup; the coincident vertices are welded back).
// Writes the deformed assembly as one polygon soup, the coincident vertices shared.
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/assembly_deformation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;
using Deformation = DS::Assembly_deformation_3<Mesh>;

namespace {

// a grid sheet: origin o, sides a and b along u and v, without the faces whose centre is within
// `hole` of `hole_centre` (no hole when 0)
Mesh sheet(const Point& o, const Vector& a, const Vector& b, int nu, int nv, const Point& hole_centre = CGAL::ORIGIN,
           double hole = 0)
{
  Mesh m;
  std::vector<VD> v;
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i <= nu; ++i)
      v.push_back(m.add_vertex(o + (double(i) / nu) * a + (double(j) / nv) * b));
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const auto at = [&](int ii, int jj) { return v[std::size_t(ii + (nu + 1) * jj)]; };
      const Point c = o + ((i + 0.5) / nu) * a + ((j + 0.5) / nv) * b;
      if(hole > 0 && std::sqrt(CGAL::squared_distance(c, hole_centre)) < hole)
        continue;
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  // drop the vertices the hole left alone
  std::vector<VD> lonely;
  for(VD w : vertices(m))
    if(m.is_isolated(w))
      lonely.push_back(w);
  for(VD w : lonely)
    m.remove_vertex(w);
  m.collect_garbage();
  return m;
}

std::vector<double> parse_box(const std::string& text, const std::string& option)
{
  const std::vector<double> b = ds_example::parse_numbers(text, 6, option, "xmin,ymin,zmin,xmax,ymax,zmax");
  for(int k = 0; k < 3; ++k)
    if(!(b[std::size_t(k)] <= b[std::size_t(k + 3)]))
      throw std::invalid_argument("--" + option + ": each minimum must be at most its maximum");
  return b;
}

// one soup of all the parts, coincident points shared
void write_soup(const std::string& path, const std::vector<Mesh>& parts)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::map<Point, std::size_t> index;
  for(const Mesh& m : parts)
    for(auto f : faces(m)) {
      std::vector<std::size_t> poly;
      for(VD v : vertices_around_face(halfedge(f, m), m)) {
        const auto it = index.emplace(m.point(v), points.size());
        if(it.second)
          points.push_back(m.point(v));
        poly.push_back(it.first->second);
      }
      polygons.push_back(poly);
    }
  if(!CGAL::IO::write_polygon_soup(path, points, polygons, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write '" + path + "'");
  std::cerr << "wrote " << path << '\n';
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "deform_assembly", "[in.off|.ply|.stl|generated] [out.off] [options]",
    {{"fixed", "BOX", "the fixed vertices, relative to the bounding box", "0,0,0,0.05,1,1"},
     {"handle", "BOX", "the handle vertices, relative to the bounding box", "0.95,0,0,1,1,1"},
     {"translate", "dx,dy,dz", "the handles' translation, in bounding-box diagonals", "0,0,0.25"},
     {"rotate", "ax,ay,az,degrees", "the handles' rotation about their centroid", "0,1,0,-30"},
     {"link-distance", "D", "link the parts closer than D bounding-box diagonals (0: no link)", "0.05"},
     {"picture", "FILE", "write a picture of the original and the deformed assembly (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string output = cl.positional(1, "deform_assembly.off");
    std::vector<Mesh> parts;
    std::vector<std::size_t> hole_part; // the parts whose hole rims are form features
    std::vector<Point> hole_centre;
    double hole_radius = 0;
    if(cl.number_of_positionals() == 0 || cl.positional(0, "") == "generated") {
      // a plate with a hole, a rib on its line x = 1 (the junction), a plate above the rib
      parts.push_back(sheet(Point(0, 0, 0), Vector(2, 0, 0), Vector(0, 1, 0), 40, 20, Point(0.5, 0.5, 0), 0.15));
      parts.push_back(sheet(Point(1, 0, 0), Vector(0, 1, 0), Vector(0, 0, 0.4), 20, 8));
      parts.push_back(sheet(Point(0.6, 0, 0.44), Vector(1.4, 0, 0), Vector(0, 1, 0), 28, 20));
      hole_part.push_back(0);
      hole_centre.push_back(Point(0.5, 0.5, 0));
      hole_radius = 0.25;
      std::cerr << "a generated assembly: a plate with a hole, a rib (non-manifold junction), a plate above\n";
    } else {
      const std::string input = cl.positional(0, "");
      std::vector<Point> points;
      std::vector<std::vector<std::size_t> > polygons;
      if(!ds_example::read_soup(input, points, polygons) || polygons.empty())
        throw std::runtime_error("cannot read a polygon soup from '" + input + "'");
      PMP::orient_polygon_soup(points, polygons); // splits non-manifold edges and vertices into sheets
      Mesh m;
      PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
      parts.push_back(std::move(m));
      std::cerr << "read " << input << ": " << points.size() << " points, " << polygons.size() << " polygons\n";
    }
    const std::vector<Mesh> original = parts;

    CGAL::Bbox_3 box;
    for(const Mesh& m : parts)
      for(VD v : vertices(m))
        box += m.point(v).bbox();
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    auto in_box = [&](const std::vector<double>& b) {
      return [&box, b](const Point& p) {
        for(int k = 0; k < 3; ++k) {
          const double lo = box.min(k), size = box.max(k) - box.min(k);
          const double x = size > 0 ? (p[k] - lo) / size : 0.5;
          if(x < b[std::size_t(k)] - 1e-12 || x > b[std::size_t(k + 3)] + 1e-12)
            return false;
        }
        return true;
      };
    };
    const std::vector<double> t = ds_example::parse_numbers(cl.get("translate"), 3, "translate", "dx,dy,dz");
    const std::vector<double> r = ds_example::parse_numbers(cl.get("rotate"), 4, "rotate", "ax,ay,az,degrees");
    const Eigen::Vector3d axis(r[0], r[1], r[2]);
    if(!(axis.norm() > 0))
      throw std::invalid_argument("--rotate needs a non-zero axis");
    const double link_distance = cl.get_as<double>("link-distance");
    if(!(link_distance >= 0))
      throw std::invalid_argument("--link-distance must be at least 0");

    ds_example::Timer preprocess_timer;
    Deformation deformation(parts);
    const std::size_t fixed = deformation.insert_fixed_vertices_if(in_box(parse_box(cl.get("fixed"), "fixed")));
    const std::size_t handles = deformation.insert_handle_vertices_if(in_box(parse_box(cl.get("handle"), "handle")));
    std::size_t features = 0;
    for(std::size_t k = 0; k < hole_part.size(); ++k) {
      std::vector<Deformation::Vertex> rim;
      for(VD v : vertices(parts[hole_part[k]]))
        if(std::sqrt(CGAL::squared_distance(parts[hole_part[k]].point(v), hole_centre[k])) < hole_radius)
          rim.push_back(Deformation::Vertex{hole_part[k], v});
      deformation.add_form_feature(rim);
      ++features;
    }
    std::size_t links = 0;
    if(link_distance > 0) {
      std::vector<Deformation::Vertex> all;
      for(std::size_t p = 0; p < parts.size(); ++p)
        for(VD v : vertices(parts[p]))
          all.push_back(Deformation::Vertex{p, v});
      links = deformation.add_links_in_region(all, link_distance * diagonal);
    }
    std::cerr << fixed << " fixed vertices, " << handles << " handles, " << features << " form features, " << links
              << " links, " << deformation.number_of_vertices() - deformation.number_of_welded_vertices()
              << " junction vertices welded\n";
    if(!deformation.preprocess())
      throw std::runtime_error("the system is singular");
    const double preprocess_seconds = preprocess_timer.seconds();

    ds_example::Timer solve_timer;
    deformation.set_handle_transformation(Eigen::Quaterniond(Eigen::AngleAxisd(r[3] * M_PI / 180, axis.normalized())),
                                          Vector(t[0] * diagonal, t[1] * diagonal, t[2] * diagonal));
    const DS::Assembly_deformation_report report = deformation.deform();
    const double solve_seconds = solve_timer.seconds();

    write_soup(output, parts);
    if(cl.has("picture")) {
      ds_example::Mesh_picture picture(25, -60, 1000, 500);
      const double shift = 1.1 * (box.ymax() - box.ymin() + box.xmax() - box.xmin());
      for(int k = 0; k < 2; ++k)
        for(std::size_t p = 0; p < parts.size(); ++p) {
          const Mesh& m = k ? parts[p] : original[p];
          const std::array<unsigned char, 3> colour = p % 3 == 0 ? std::array<unsigned char, 3>{225, 200, 120}
                                                    : p % 3 == 1 ? std::array<unsigned char, 3>{130, 180, 230}
                                                                 : std::array<unsigned char, 3>{150, 210, 140};
          for(auto f : faces(m)) {
            std::vector<std::array<double, 3> > c;
            for(VD v : vertices_around_face(halfedge(f, m), m))
              c.push_back({m.point(v).x() + k * shift * 0.5, m.point(v).y() - k * shift * 0.87, m.point(v).z()});
            picture.add_triangle(c[0], c[1], c[2], colour);
          }
        }
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }
    ds_example::summary("vertices", deformation.number_of_vertices());
    std::size_t part_count = parts.size(); // an input file: its connected components
    if(parts.size() == 1) {
      auto component = parts[0].add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
      part_count = PMP::connected_components(parts[0], component);
    }
    ds_example::summary("parts", part_count);
    ds_example::summary("fixed_vertices", fixed);
    ds_example::summary("handle_vertices", handles);
    ds_example::summary("form_features", features);
    ds_example::summary("links", links);
    ds_example::summary("free_parts", report.free_parts);
    ds_example::summary("largest_displacement", report.largest_displacement);
    ds_example::summary("preprocess_seconds", preprocess_seconds);
    ds_example::summary("solve_seconds", solve_seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "deform_assembly: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
