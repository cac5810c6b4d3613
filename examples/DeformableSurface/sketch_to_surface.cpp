// Shape from a rough sketch: closed strokes drawn in the plane z = 0 (seen along z) inflate into a
// closed surface by the intelligent flow. A seed at the deepest point of each sketched region grows
// by F = v clamp(-phi / w, -1, 1) + c H, phi the distance-like field of the solid |z| <= h(-d)
// (d the signed distance to the strokes in the plane, negative inside by the even-odd rule,
// h = t sqrt(delta (2 D - delta)) the thickness profile: t = 1 makes a circle a sphere).
//
//   sketch_to_surface [strokes.txt|generated] [out.off] [--thickness T] [--edge-length E] [--iterations N]
//                     [--picture FILE] [--threads N]
//
// The strokes file: one closed stroke per line, `x1 y1 x2 y2 ...` (plane coordinates: the world's x
// and y); empty lines and lines starting with '#' are skipped. A stroke is closed from its last point
// to its first when they are at most two of its longest segments apart (a polygon may be given by its
// corners); a stroke inside another is a hole. Default (or `generated`): a rounded five-armed star
// and a circle beside it. The summary's silhouette_error is the largest planar distance to the
// strokes of the ends of the contour edges (the edges between a face seen from the front and one seen
// from the back, whose projection is the outline of the surface), over the largest inner distance D
// of the regions (the radius of a circle); silhouette_mean_error is their mean.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/sketch_inflation.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = K::Point_2;
using Point_3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Stroke = std::vector<Point_2>;

namespace {

// the default sketch: a rounded star r = 0.8 (1 + 0.3 cos 5a) and a circle of radius 0.5 beside it
std::vector<Stroke> default_strokes()
{
  Stroke star, circle;
  for(int k = 0; k < 300; ++k) {
    const double a = 2 * CGAL_PI * k / 300, r = 0.8 * (1 + 0.3 * std::cos(5 * a + CGAL_PI / 2));
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  for(int k = 0; k < 120; ++k) {
    const double a = 2 * CGAL_PI * k / 120;
    circle.emplace_back(2.1 + 0.5 * std::cos(a), -0.2 + 0.5 * std::sin(a));
  }
  return {star, circle};
}

std::vector<Stroke> read_strokes(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
    throw std::runtime_error("cannot open '" + path + "'");
  std::vector<Stroke> strokes;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream is(line);
    is >> std::ws;
    if(is.eof() || is.peek() == '#')
      continue;
    std::vector<double> v;
    for(std::string token; is >> token;) {
      std::istringstream ts(token);
      double x;
      if(!(ts >> x) || !(ts >> std::ws).eof())
        throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": '" + token + "' is not a number");
      v.push_back(x);
    }
    if(v.size() % 2 != 0)
      throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": an odd number of coordinates");
    Stroke s;
    for(std::size_t i = 0; i < v.size(); i += 2)
      s.emplace_back(v[i], v[i + 1]);
    strokes.push_back(s);
  }
  return strokes;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "sketch_to_surface", "[strokes.txt|generated] [out.off] [options]",
    {{"thickness", "T", "the thickness factor t of the profile h = t sqrt(delta (2 D - delta)) (1: a circle becomes a sphere)", "1"},
     {"edge-length", "E", "the target edge length (0: a fortieth of the sketch's size, less for thin regions)", "0"},
     {"iterations", "N", "the most steps of the flow", "10000"},
     {"picture", "FILE", "write the strokes and the surface, seen slightly from the side, as a PNG", ""},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, "generated");
    const std::string output = cl.positional(1, "sketch_surface.off");
    const double thickness = cl.get_as<double>("thickness"), edge = cl.get_as<double>("edge-length");
    const unsigned iterations = cl.get_as<unsigned>("iterations");
    const ds_example::Thread_limit limit(cl.get_as<int>("threads"));
    if(!(thickness > 0) || !(edge >= 0))
      throw std::invalid_argument("--thickness must be positive and --edge-length not negative");
    const bool generated = input == "generated";
    const std::vector<Stroke> strokes = generated ? default_strokes() : read_strokes(input);

    const DS::Sketch_plane_3<K> plane; // the plane z = 0, seen along z
    ds_example::Timer timer;
    Mesh mesh;
    DS::Progress_bar_visitor progress(std::cerr, "sketch inflation");
    // an edge length of 0 is the default
    const auto np = DS::parameters::thickness(thickness, DS::parameters::target_edge_length(edge,
                      CGAL::parameters::number_of_iterations(iterations).visitor(std::ref(progress))));
    const DS::Sketch_inflation_status status = DS::inflate_sketch(strokes, plane, mesh, np);
    const double seconds = timer.seconds();
    mesh.collect_garbage();

    // the silhouette: the ends of the contour edges (between a face seen from the front and a face
    // seen from the back) against the strokes
    const DS::Sketch_field_3<K> field(strokes, plane, DS::parameters::thickness(thickness));
    double largest_depth = 0;
    for(const auto& r : field.regions())
      largest_depth = (std::max)(largest_depth, r.inner_distance);
    double worst = 0, sum = 0;
    std::size_t contour = 0;
    for(auto e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      if(mesh.is_border(e))
        continue;
      const double a = CGAL::Polygon_mesh_processing::compute_face_normal(mesh.face(h), mesh) * plane.view_direction();
      const double b = CGAL::Polygon_mesh_processing::compute_face_normal(mesh.face(mesh.opposite(h)), mesh) * plane.view_direction();
      if(!(a * b < 0))
        continue;
      for(auto v : {mesh.source(h), mesh.target(h)}) {
        const double d = std::abs(field.planar_distance(plane.to_plane(mesh.point(v))));
        worst = (std::max)(worst, d);
        sum += d;
        ++contour;
      }
    }

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    if(cl.has("picture")) {
      // the surface seen slightly from the side, above the strokes drawn on a sheet beneath it
      const double elevation = 40, azimuth = -60, e = elevation * CGAL_PI / 180, a = azimuth * CGAL_PI / 180;
      ds_example::Mesh_picture picture(elevation, azimuth, 900, 900);
      picture.add_mesh(mesh, {225, 200, 120});
      // the sheet low enough for the strokes to show below the surface: the strokes' extent along
      // the picture's vertical (-sin e cos a, -sin e sin a, cos e), over cos e
      double low = 1e300, high = -1e300;
      for(const auto& s : field.strokes())
        for(const Point_2& q : s) {
          const double up = -std::sin(e) * (std::cos(a) * q.x() + std::sin(a) * q.y());
          low = (std::min)(low, up);
          high = (std::max)(high, up);
        }
      const double floor = -((high - low) / std::cos(e) + largest_depth * thickness + 0.15 * field.size());
      for(const auto& s : field.strokes()) {
        std::vector<ds_example::Mesh_picture::P3> line;
        for(std::size_t k = 0; k <= s.size(); ++k) {
          const Point_3 p = plane.to_3(s[k % s.size()], floor);
          line.push_back({p.x(), p.y(), p.z()});
        }
        picture.add_polyline(line, {200, 30, 30});
      }
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }

    const DS::Mesh_topology t = DS::mesh_topology(mesh);
    ds_example::summary("strokes", status.strokes);
    ds_example::summary("regions", status.regions);
    ds_example::summary("seeds", status.seeds);
    ds_example::summary("components", t.components);
    ds_example::summary("genus", t.genus);
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("target_edge_length", status.target_edge_length);
    ds_example::summary("silhouette_error", largest_depth > 0 ? worst / largest_depth : 0);
    ds_example::summary("silhouette_mean_error", contour > 0 && largest_depth > 0 ? sum / double(contour) / largest_depth : 0);
    ds_example::summary("steps", status.steps);
    ds_example::summary("merges", status.merges);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "sketch_to_surface: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
