// Rubber sweepers (Li, Ge, Wang): a mesh pulled along a trajectory curve like a rubber band. The
// handle is the vertex closest to --handle; the trajectory is the cubic spline from the handle
// through the points of --path; every vertex moves to T(v) = P(H) + F(H) L(v), H = (1 - G)^alpha,
// G the topological distance from the handle over its largest value (or D / (D + B) with the
// boundary constraint).
//
//   rubber_sweeper [in.off] [out.off] [--handle x,y,z] [--path "x,y,z;x,y,z;..."] [--alpha A]
//                  [--boundary-constraint] [--frames N] [--picture FILE] [--sphere]
//                  [--alphas A,B,...] [--max-edge E] [--frenet] [--smooth] [--euclidean]
//                  [--threads N]
//
// Default: CGAL's hand.off, its thumb bent up over the fist (alpha = 4, as the paper's fingers).
// --sphere: the paper's Figure 5 instead, a unit sphere pulled from its top along a bent path,
// once per index factor of --alphas (default 0.7,1,3,7), out_a<alpha>.off each. --frames N writes
// the animation S(s), s = 0 .. 1, as out_frame_000.off ... --max-edge E refines adaptively
// (modified butterfly on the undeformed mesh) until no deformed edge is longer than E; the new
// vertices come after the input's, which keep their order. The summary: vertices=, handle_error=
// (the distance from the handle to the end of the path), distance_seconds= (the distances and
// parameters), deform_seconds= (one deformation pass).
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/rubber_sweeper.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

std::vector<Point> parse_path(const std::string& text)
{
  std::vector<Point> out;
  std::stringstream ss(text);
  std::string item;
  while(std::getline(ss, item, ';')) {
    if(item.find_first_not_of(" \t") == std::string::npos)
      continue;
    const std::vector<double> v = ds_example::parse_numbers(item, 3, "path", "x,y,z;x,y,z;...");
    out.emplace_back(v[0], v[1], v[2]);
  }
  if(out.empty())
    throw std::invalid_argument("--path needs at least one point x,y,z");
  return out;
}

std::vector<double> parse_list(const std::string& text, const std::string& option)
{
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while(std::getline(ss, item, ',')) {
    std::istringstream is(item);
    double x;
    if(!(is >> x) || !(is >> std::ws).eof())
      throw std::invalid_argument("--" + option + " needs numbers separated by commas (got '" + text + "')");
    out.push_back(x);
  }
  if(out.empty())
    throw std::invalid_argument("--" + option + " needs at least one number");
  return out;
}

std::string stem(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos ? path : path.substr(0, dot);
}

std::string format_number(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

void write_mesh(const std::string& path, const Mesh& m)
{
  if(!CGAL::IO::write_polygon_mesh(path, m, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write '" + path + "'");
  std::cerr << "wrote " << path << '\n';
}

// the meshes side by side (along the view's right), each with its trajectory in red
void write_picture(const std::string& path, const std::vector<Mesh>& meshes, const std::vector<Point>& trajectory,
                   double elevation, double azimuth)
{
  ds_example::Mesh_picture picture(elevation, azimuth, 500 * meshes.size(), 500);
  const double a = azimuth * M_PI / 180;
  const std::array<double, 3> right{-std::sin(a), std::cos(a), 0};
  CGAL::Bbox_3 box;
  for(const Mesh& m : meshes)
    for(VD v : vertices(m))
      box += m.point(v).bbox();
  for(const Point& p : trajectory)
    box += p.bbox();
  const double step = 1.1 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
  for(std::size_t k = 0; k < meshes.size(); ++k) {
    const double o = step * double(k);
    auto at = [&](const Point& p) {
      return std::array<double, 3>{p.x() + o * right[0], p.y() + o * right[1], p.z() + o * right[2]};
    };
    for(auto f : faces(meshes[k])) {
      std::vector<std::array<double, 3> > c;
      for(VD v : vertices_around_face(halfedge(f, meshes[k]), meshes[k]))
        c.push_back(at(meshes[k].point(v)));
      for(std::size_t i = 1; i + 1 < c.size(); ++i)
        picture.add_triangle(c[0], c[i], c[i + 1], {225, 200, 120});
    }
    std::vector<std::array<double, 3> > line;
    for(const Point& p : trajectory)
      line.push_back(at(p));
    picture.add_polyline(line, {220, 30, 30});
  }
  picture.write(path);
  std::cerr << "wrote " << path << '\n';
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "rubber_sweeper", "[in.off] [out.off] [options]",
    {{"handle", "x,y,z", "the handle: the vertex closest to this point (default: the thumb's tip, or the sphere's top)", ""},
     {"path", "\"x,y,z;...\"", "the points after the handle that the trajectory goes through", ""},
     {"alpha", "A", "the index factor: the larger, the more local", "4"},
     {"alphas", "A,B,...", "with --sphere: one deformation per index factor", "0.7,1,3,7"},
     {"boundary-constraint", "", "the border of an open mesh stays", ""},
     {"frames", "N", "write the animation as N meshes out_frame_000.off ...", "0"},
     {"picture", "FILE", "write a picture of the result with the trajectory (PNG)", ""},
     {"sphere", "", "the paper's Figure 5: a sphere pulled with each index factor of --alphas", ""},
     {"max-edge", "E", "adaptive subdivision until no deformed edge is longer than E (0: none)", "0"},
     {"frenet", "", "carry the Frenet frame instead of the rotation-minimizing frame", ""},
     {"smooth", "", "the smooth sweeping function instead of the paper's power function", ""},
     {"euclidean", "", "Euclidean instead of topological distances", ""},
     {"threads", "N", "the most threads (0: all cores)", "0"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const bool sphere = cl.has("sphere");
    if(sphere && cl.number_of_positionals() > 1)
      throw std::invalid_argument("--sphere takes no input mesh: give only out.off");
    const std::string input = sphere ? std::string() : cl.positional(0, ds_example::default_data("meshes/hand.off"));
    const std::string output = cl.positional(sphere ? 0 : 1, sphere ? "rubber_sweeper_sphere.off" : "rubber_sweeper.off");
    const ds_example::Thread_limit threads(cl.get_as<int>("threads"));
    const int frames = cl.get_as<int>("frames");
    if(frames < 0 || frames == 1)
      throw std::invalid_argument("--frames must be 0 or at least 2");
    const double max_edge = cl.get_as<double>("max-edge");
    if(!(max_edge >= 0))
      throw std::invalid_argument("--max-edge must be at least 0");

    Mesh mesh;
    if(sphere) {
      CGAL::make_icosahedron(mesh, Point(0, 0, 0), 1.0);
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
      for(VD v : vertices(mesh))
        mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN) / std::sqrt((mesh.point(v) - CGAL::ORIGIN).squared_length());
    } else if(!ds_example::read_mesh(input, mesh) || mesh.is_empty()) {
      throw std::runtime_error("cannot read a mesh from '" + input + "'");
    }
    std::cerr << (sphere ? std::string("sphere") : "read " + input) << ": " << num_vertices(mesh) << " vertices, "
              << num_faces(mesh) << " faces\n";

    const bool hand = !sphere && input.size() >= 8 && input.compare(input.size() - 8, 8, "hand.off") == 0;
    Point handle_point = sphere ? Point(0, 0, 1) : Point(0.06, -0.4, 0.16); // the thumb's tip of hand.off
    if(cl.has("handle")) {
      const std::vector<double> h = ds_example::parse_numbers(cl.get("handle"), 3, "handle", "x,y,z");
      handle_point = Point(h[0], h[1], h[2]);
    } else if(!sphere && !hand) {
      throw std::invalid_argument("give --handle x,y,z (and --path) for a mesh other than the default one");
    }
    std::vector<Point> after = sphere ? std::vector<Point>{Point(0.3, 0, 1.5), Point(0.9, 0, 1.9)}
                                      : std::vector<Point>{Point(0.1, -0.5, 0.32), Point(0.1, -0.38, 0.5)};
    if(cl.has("path"))
      after = parse_path(cl.get("path"));
    else if(!sphere && !hand)
      throw std::invalid_argument("give --path \"x,y,z;...\" for a mesh other than the default one");

    const auto np = DS::parameters::distance_metric(
                      cl.has("euclidean") ? DS::Distance_metric::EUCLIDEAN : DS::Distance_metric::TOPOLOGICAL,
                      DS::parameters::boundary_constraint(
                        cl.has("boundary-constraint"),
                        DS::parameters::sweeping_function(cl.has("smooth") ? DS::Sweeping_function::SMOOTH
                                                                           : DS::Sweeping_function::POWER)));
    const std::vector<double> alphas = sphere ? parse_list(cl.get("alphas"), "alphas")
                                              : std::vector<double>{cl.get_as<double>("alpha")};
    const Mesh original = mesh;
    DS::Rubber_sweeper_deformation_3<Mesh> sweeper(mesh, np);
    const VD h = sweeper.closest_vertex(handle_point);
    std::vector<Point> through{mesh.point(h)};
    through.insert(through.end(), after.begin(), after.end());
    const DS::Cubic_spline_trajectory_3<K> trajectory(through);
    std::vector<Point> drawn;
    for(int i = 0; i <= 100; ++i)
      drawn.push_back(trajectory.point(i / 100.0));
    std::cerr << "handle: vertex " << std::size_t(h) << " at " << mesh.point(h) << "; trajectory through "
              << through.size() << " points\n";

    const std::size_t handle = sweeper.add_handle(
      h, trajectory,
      DS::parameters::index_factor(alphas.front(),
                                   DS::parameters::moving_frame(cl.has("frenet") ? DS::Moving_frame::FRENET
                                                                                 : DS::Moving_frame::ROTATION_MINIMIZING)));
    ds_example::Timer distance_timer;
    if(!sweeper.preprocess())
      std::cerr << "warning: the handle reaches no other vertex\n";
    const double distance_seconds = distance_timer.seconds();

    std::vector<Mesh> results;
    double deform_seconds = 0, handle_error = 0;
    DS::Rubber_sweep_report report;
    DS::Rubber_sweep_refinement_report refinement;
    for(double alpha : alphas) {
      sweeper.set_index_factor(handle, alpha);
      sweeper.preprocess();
      ds_example::Timer deform_timer;
      report = sweeper.deform(1);
      deform_seconds = deform_timer.seconds();
      if(max_edge > 0)
        refinement = sweeper.refine(max_edge);
      handle_error = std::max(handle_error, std::sqrt(CGAL::squared_distance(mesh.point(h), through.back())));
      std::cerr << "alpha " << alpha << ": " << report.moved_vertices << " vertices moved, the longest move "
                << report.largest_displacement << "\n";
      results.push_back(mesh);
    }

    if(sphere) {
      for(std::size_t k = 0; k < alphas.size(); ++k)
        write_mesh(stem(output) + "_a" + format_number(alphas[k]) + ".off", results[k]);
    }
    write_mesh(output, results.back());
    if(frames > 0) {
      for(int f = 0; f < frames; ++f) {
        sweeper.deform(double(f) / double(frames - 1));
        char name[32];
        std::snprintf(name, sizeof(name), "_frame_%03d.off", f);
        write_mesh(stem(output) + name, mesh);
      }
    }
    if(cl.has("picture")) {
      std::vector<Mesh> shown;
      if(!sphere)
        shown.push_back(original);
      shown.insert(shown.end(), results.begin(), results.end());
      write_picture(cl.get("picture"), shown, drawn, sphere ? 10 : 5, sphere ? -90 : 5);
    }
    ds_example::summary("vertices", num_vertices(results.back()));
    ds_example::summary("faces", num_faces(results.back()));
    ds_example::summary("moved_vertices", report.moved_vertices);
    ds_example::summary("largest_displacement", report.largest_displacement);
    ds_example::summary("new_vertices", refinement.new_vertices);
    ds_example::summary("handle_error", handle_error);
    ds_example::summary("distance_seconds", distance_seconds);
    ds_example::summary("deform_seconds", deform_seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "rubber_sweeper: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
