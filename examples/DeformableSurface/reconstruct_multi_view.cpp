// Multiple-view reconstruction by the intelligent flow: a textured shape is rendered from N
// calibrated cameras (the package's renderer: a z-buffer, a solid texture of waves), then a box
// around its visual hull shrinks onto it by the weighted minimal surface flow of the
// photo-consistency of the views, F = g (H - v) - dg/dn, coarse to fine (Multi_view_reconstruction_3).
//
//   reconstruct_multi_view [sphere|torus|FILE.off] [out.off] [--views N] [--size PIXELS] [--levels N]
//                          [--edge-length E] [--iterations N] [--sigma S] [--picture FILE] [--threads N]
//
// The shapes: a sphere of radius 1, a torus of radii 1 and 0.4 (default), or a CGAL mesh read from
// FILE (data/meshes/bunny00.off, elephant.off, ...), centred and scaled so that the half of its
// bounding box's largest side is 1. The size of a shape is the half of its bounding box's largest
// side (1 for the sphere, 1.4 for the torus); lengths are relative to it. The cameras look at the
// centre from 7 sizes away with a field of view of 24 degrees: from the vertices of an icosahedron
// (turned so that none is at a pole) for 12 views, else from N points of a Fibonacci spiral.
// mean_distance and max_distance are the mean and largest distances of the vertices of the
// reconstruction to the rendered shape (an AABB tree of its triangles), over its size.
// The flow's splits cut into the parts of a shape thinner than about a coarsest edge length (the
// bunny's ears, the elephant's legs at the default edge length and 2 levels): run such shapes with
// --levels 1 and more --iterations.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/multi_view_reconstruction.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Camera = DS::Pinhole_camera_3<K>;
using View = DS::Calibrated_view_3<K>;
using Colour = DS::Rgb_image::Colour;

namespace {

// the solid texture: three waves per channel along nine fixed directions (wavelengths 0.45 to 0.8)
Colour waves(const Point& p)
{
  static const double d[9][3] = {{0.8, 0.6, 0},   {0, 0.6, 0.8},  {-0.6, 0, 0.8},
                                 {0.577, -0.577, 0.577}, {0.6, 0, 0.8}, {0, 0.8, -0.6},
                                 {0.8, 0, -0.6},  {-0.577, 0.577, 0.577}, {0.6, 0.8, 0}};
  Colour c;
  for(int ch = 0; ch < 3; ++ch) {
    double v = 0.5;
    for(int k = 0; k < 3; ++k) {
      const double* u = d[3 * k + ch];
      v += 0.15 * std::sin(10 * (0.8 + 0.3 * k) * (u[0] * p.x() + u[1] * p.y() + u[2] * p.z()) + 1.7 * ch + 2.3 * k);
    }
    c[std::size_t(ch)] = v;
  }
  return c;
}

Mesh sphere_mesh()
{
  Mesh m;
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(4));
  for(auto v : m.vertices())
    m.point(v) = CGAL::ORIGIN + (m.point(v) - CGAL::ORIGIN) / std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length());
  return m;
}

Mesh torus_mesh(double R, double r, int n, int m)
{
  Mesh t;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double a = 2 * CGAL_PI * i / n, b = 2 * CGAL_PI * j / m;
      v.push_back(t.add_vertex(Point((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const auto a = v[std::size_t(i * m + j)], b = v[std::size_t(((i + 1) % n) * m + j)],
                 c = v[std::size_t(((i + 1) % n) * m + (j + 1) % m)], d = v[std::size_t(i * m + (j + 1) % m)];
      t.add_face(a, b, c);
      t.add_face(a, c, d);
    }
  return t;
}

// a mesh read from a file, triangulated, centred at its box's centre and scaled to size 1
Mesh read_shape(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty())
    throw std::invalid_argument("cannot read a mesh from '" + path + "'");
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  const double half = 0.5 * (std::max)({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
  if(!(half > 0) || !std::isfinite(half))
    throw std::invalid_argument("the mesh in '" + path + "' is flat or not finite");
  const Vector c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
  for(auto v : m.vertices())
    m.point(v) = CGAL::ORIGIN + ((m.point(v) - CGAL::ORIGIN) - c) / half;
  return m;
}

// the unit directions of the cameras: an icosahedron's vertices for 12, else a Fibonacci spiral
std::vector<Vector> camera_directions(std::size_t n)
{
  std::vector<Vector> out;
  if(n == 12) {
    const double t = (1 + std::sqrt(5.0)) / 2, ax = 0.35, az = 0.2;
    const double v[12][3] = {{0, 1, t}, {0, -1, t}, {0, 1, -t}, {0, -1, -t}, {1, t, 0},  {-1, t, 0},
                             {1, -t, 0}, {-1, -t, 0}, {t, 0, 1}, {-t, 0, 1}, {t, 0, -1}, {-t, 0, -1}};
    for(const auto& c : v) {
      const double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      const double x = c[0] / l, y = c[1] / l, z = c[2] / l;
      const double y2 = std::cos(ax) * y - std::sin(ax) * z, z2 = std::sin(ax) * y + std::cos(ax) * z;
      out.emplace_back(std::cos(az) * x - std::sin(az) * y2, std::sin(az) * x + std::cos(az) * y2, z2);
    }
    return out;
  }
  for(std::size_t k = 0; k < n; ++k) {
    const double z = 1 - (2.0 * double(k) + 1) / double(n), a = 2.399963229728653 * double(k) + 0.1;
    const double r = std::sqrt(1 - z * z);
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return out;
}

// a colour from blue (error 0) to red (error at least `scale`)
std::array<unsigned char, 3> error_colour(double error, double scale)
{
  const double t = std::clamp(error / scale, 0.0, 1.0);
  return {static_cast<unsigned char>(70 + 150 * t), static_cast<unsigned char>(130 - 70 * t),
          static_cast<unsigned char>(220 - 170 * t)};
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "reconstruct_multi_view", "[sphere|torus|FILE.off] [out.off] [options]",
    {{"views", "N", "the number of views (cameras around the shape)", "12"},
     {"size", "PIXELS", "the width and height of the images", "128"},
     {"levels", "N", "the resolution levels (coarse to fine)", "2"},
     {"edge-length", "E", "the finest target edge length, relative to the shape's size", "0.07"},
     {"iterations", "N", "the most steps of each level", "300"},
     {"sigma", "S", "the colour deviation at which the views stop agreeing (colours in [0, 1])", "0.05"},
     {"picture", "FILE", "write a PNG of three input views and the reconstruction", ""},
     {"threads", "N", "threads (1: sequential; 0: all cores)", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string shape = cl.positional(0, "torus");
    const std::string output = cl.positional(1, "multi_view.off");
    const int views_asked = cl.get_as<int>("views"), pixels = cl.get_as<int>("size");
    const unsigned levels = cl.get_as<unsigned>("levels"), iterations = cl.get_as<unsigned>("iterations");
    const double edge = cl.get_as<double>("edge-length"), sigma = cl.get_as<double>("sigma");
    const ds_example::Thread_limit limit(cl.get_as<int>("threads"));
    if(views_asked < 1 || pixels < 1)
      throw std::invalid_argument("--views and --size must be positive");
    if(!(edge > 0))
      throw std::invalid_argument("--edge-length must be positive");

    const Mesh truth = shape == "sphere" ? sphere_mesh() : shape == "torus" ? torus_mesh(1, 0.4, 96, 40) : read_shape(shape);
    const CGAL::Bbox_3 tb = CGAL::Polygon_mesh_processing::bbox(truth);
    const double size = 0.5 * (std::max)({tb.xmax() - tb.xmin(), tb.ymax() - tb.ymin(), tb.zmax() - tb.zmin()});
    std::cerr << "shape " << shape << ": " << truth.number_of_faces() << " triangles, size " << size << '\n';

    // the input: the views of the textured shape
    ds_example::Timer render_timer;
    std::vector<View> views;
    for(const Vector& d : camera_directions(std::size_t(views_asked))) {
      const Camera c = Camera::look_at(CGAL::ORIGIN + 7 * size * d, Point(0, 0, 0), Vector(0, 0, 1), 24, std::size_t(pixels),
                                       std::size_t(pixels));
      views.emplace_back(c, DS::render_view(truth, waves, c, Colour{{0.2, 0.2, 0.2}}).image);
    }
    const double render_seconds = render_timer.seconds();
    std::cerr << "rendered " << views.size() << " views of " << pixels << " x " << pixels << " pixels\n";

    // the reconstruction, from the box of the visual hull
    ds_example::Timer timer;
    DS::Progress_bar_visitor progress(std::cerr, "multi-view reconstruction");
    Mesh mesh;
    const DS::Multi_view_reconstruction_status status = DS::reconstruct_from_views(
      views, mesh,
      DS::parameters::target_edge_length(edge * size, DS::parameters::number_of_resolution_levels(levels,
      DS::parameters::colour_sigma(sigma, CGAL::parameters::number_of_iterations(iterations).visitor(std::ref(progress))))));
    const double seconds = timer.seconds();
    mesh.collect_garbage();

    // the distances to the rendered shape
    using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;
    const Tree tree(faces(truth).first, faces(truth).second, truth);
    double mean = 0, worst = 0;
    std::vector<double> error(mesh.number_of_vertices(), 0.0);
    for(auto v : mesh.vertices()) {
      const double d = std::sqrt(CGAL::to_double(tree.squared_distance(mesh.point(v)))) / size;
      error[std::size_t(v)] = d;
      mean += d;
      worst = (std::max)(worst, d);
    }
    mean /= double((std::max)(std::size_t(1), std::size_t(mesh.number_of_vertices())));

    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    if(cl.has("picture")) {
      // three input views side by side (their pixels as squares facing the viewer), and the
      // reconstruction coloured by its distance to the shape (blue 0, red 2% of the size and more)
      const double elevation = 25, azimuth = 35;
      ds_example::Mesh_picture picture(elevation, azimuth, 1600, 400);
      const double e = elevation * CGAL_PI / 180, a = azimuth * CGAL_PI / 180;
      const std::array<double, 3> right{{-std::sin(a), std::cos(a), 0}},
        up{{-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)}};
      const double panel = 2.4 * size, pixel = panel / double(pixels);
      for(std::size_t k = 0; k < 3 && k < views.size(); ++k) {
        const DS::Rgb_image& im = views[k * views.size() / 3].image;
        const double left = -panel * (3.9 - 1.1 * double(k)), top = 0.5 * panel;
        const auto at = [&](double x, double y) {
          return std::array<double, 3>{{x * right[0] + y * up[0], x * right[1] + y * up[1], x * right[2] + y * up[2]}};
        };
        for(std::size_t j = 0; j < im.height(); ++j)
          for(std::size_t i = 0; i < im.width(); ++i) {
            const Colour& c = im.colour(i, j);
            const std::array<unsigned char, 3> rgb{{static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
                                                    static_cast<unsigned char>(255 * c[2])}};
            const double x0 = left + pixel * double(i), y0 = top - pixel * double(j);
            picture.add_triangle(at(x0, y0), at(x0 + pixel, y0), at(x0 + pixel, y0 - pixel), rgb);
            picture.add_triangle(at(x0, y0), at(x0 + pixel, y0 - pixel), at(x0, y0 - pixel), rgb);
          }
      }
      for(auto f : mesh.faces()) {
        std::vector<std::array<double, 3> > c;
        double err = 0;
        for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
          const Point& p = mesh.point(v);
          c.push_back({{p.x(), p.y(), p.z()}});
          err += error[std::size_t(v)] / 3;
        }
        picture.add_triangle(c[0], c[1], c[2], error_colour(err, 0.02));
      }
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }

    const DS::Mesh_topology t = DS::mesh_topology(mesh);
    ds_example::summary("views", views.size());
    ds_example::summary("pixels", pixels);
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("genus", t.genus);
    ds_example::summary("levels", status.levels);
    ds_example::summary("steps", status.steps);
    ds_example::summary("splits", status.splits);
    ds_example::summary("merges", status.merges);
    ds_example::summary("converged", status.converged ? 1 : 0);
    ds_example::summary("mean_distance", mean);
    ds_example::summary("max_distance", worst);
    ds_example::summary("render_seconds", render_seconds);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "reconstruct_multi_view: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
