// Lagrangian dynamics of a mesh: its base fixed, a spring pulls its tip aside; the mesh swings
// about its new rest shape and settles there (M u_tt + D u_t + K u = f, implicit steps).
//
//   dynamic_surface [in.off] [out.off] [--pull F] [--stiffness K] [--damping G] [--rigidity W]
//                   [--time-step DT] [--iterations N] [--scheme newmark|euler]
//                   [--subdivision L] [--trace FILE]
//
// The up axis is the longest side of the mesh's bounding box: the vertices in its lowest tenth
// are fixed, the spring's end is the highest vertex, and its anchor is that vertex's rest position
// moved by F times the box's height along the box's second longest side. With --subdivision L
// the mesh is the control mesh of a dynamic Loop subdivision surface sampled L levels deep: the
// spring pulls the limit surface and the control points move. --trace writes "time displacement"
// per step (the distance of the pulled point from its rest position). Writes the settled mesh
// (with --subdivision: its limit surface). Default: CGAL's cactus.
#include "example_clouds.h"
#include "example_support.h"

#include <DeformableSurface/dynamic_subdivision_surface.h>
#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

// records the displacement of the pulled point per step (its largest and its last)
struct Tracer
{
  std::function<double()> displacement;
  std::vector<std::pair<double, double> > trace;
  double largest = 0;
  bool operator()(const DS::Step_report& r)
  {
    const double d = displacement();
    trace.emplace_back(r.time, d);
    largest = (std::max)(largest, d);
    return true;
  }
};

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "dynamic_surface", "[in.off] [out.off] [options]",
    {{"pull", "F", "the spring's anchor offset, in heights of the mesh", "0.3"},
     {"stiffness", "K", "the spring constant k of k |x - a|^2, per unit area of the mesh", "20"},
     {"damping", "G", "the damping per unit mass", "0.2"},
     {"rigidity", "W", "the thin-plate weight w2 (the membrane's w1 is 1)", "0.1"},
     {"time-step", "DT", "the time step", "0.05"},
     {"iterations", "N", "the most steps", "4000"},
     {"scheme", "S", "euler (backward Euler) or newmark (which keeps the fast modes ringing longer)", "euler"},
     {"subdivision", "L", "0: the mesh itself; 1 to 5: a dynamic Loop surface of that many levels", "0"},
     {"trace", "FILE", "write \"time displacement\" per step", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("meshes/cactus.off"));
    const std::string output = cl.positional(1, "dynamic_surface.off");
    const std::string scheme = cl.get("scheme");
    if(scheme != "newmark" && scheme != "euler")
      throw std::invalid_argument("--scheme must be 'newmark' or 'euler'");
    const unsigned levels = cl.get_as<unsigned>("subdivision");
    if(levels > 5)
      throw std::invalid_argument("--subdivision must be between 0 and 5");

    Mesh mesh;
    if(!ds_example::read_mesh(input, mesh) || mesh.is_empty())
      throw std::runtime_error("cannot read a mesh from '" + input + "'");
    std::cerr << "read " << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

    // the up axis, the fixed base, the pulled tip and the anchor
    CGAL::Bbox_3 box;
    for(VD v : vertices(mesh))
      box += mesh.point(v).bbox();
    std::array<int, 3> axes{0, 1, 2};
    std::sort(axes.begin(), axes.end(), [&](int a, int b) { return box.max(a) - box.min(a) > box.max(b) - box.min(b); });
    const int up = axes[0], side = axes[1];
    const double height = box.max(up) - box.min(up);
    auto fixed = mesh.add_property_map<VD, bool>("v:fixed", false).first;
    VD tip = *vertices(mesh).begin();
    std::size_t fixed_count = 0;
    for(VD v : vertices(mesh)) {
      const double h = CGAL::to_double(mesh.point(v).cartesian(up));
      fixed[v] = h < box.min(up) + 0.1 * height;
      fixed_count += fixed[v];
      if(h > CGAL::to_double(mesh.point(tip).cartesian(up)))
        tip = v;
    }
    std::array<double, 3> offset{0, 0, 0};
    offset[std::size_t(side)] = cl.get_as<double>("pull") * height;
    const Point rest_tip = mesh.point(tip);
    const Point anchor = rest_tip + Vector(offset[0], offset[1], offset[2]);

    double area = 0;
    for(auto f : faces(mesh)) {
      const auto h = halfedge(f, mesh);
      area += std::sqrt(CGAL::to_double(CGAL::squared_area(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                                                           mesh.point(target(next(h, mesh), mesh)))));
    }
    const double k = cl.get_as<double>("stiffness") * area;
    const auto np = DS::parameters::time_step(
                      cl.get_as<double>("time-step"),
                      DS::parameters::time_integration(
                        scheme == "newmark" ? DS::Time_integration::NEWMARK : DS::Time_integration::BACKWARD_EULER,
                        DS::parameters::rigidity_weight(cl.get_as<double>("rigidity"),
                                                        DS::parameters::viscosity(cl.get_as<double>("damping"),
                                                                                  DS::parameters::number_of_subdivision_levels(std::max(levels, 1u))))))
                      .vertex_is_constrained_map(fixed)
                      .number_of_iterations(cl.get_as<unsigned>("iterations"));

    ds_example::Timer timer;
    DS::Progress_bar_visitor progress(std::cerr, "dynamics");
    Tracer tracer;
    DS::Lagrangian_dynamics_status status;
    double static_error = 0, final_displacement = 0;
    Mesh result;
    if(levels == 0) {
      DS::Lagrangian_dynamics_3<Mesh> dynamics(mesh, np);
      dynamics.add_anchor_spring(tip, anchor, k);
      const std::vector<Point> target = dynamics.static_solution();
      tracer.displacement = [&] { return std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(tip), rest_tip))); };
      status = dynamics.run([&](const DS::Step_report& r) { return tracer(r) && progress(r); });
      std::size_t i = 0;
      for(VD v : vertices(mesh))
        static_error = (std::max)(static_error, std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(v), target[i++]))));
      result = mesh;
    } else {
      DS::Dynamic_subdivision_surface_3<Mesh> surface(mesh, np);
      const std::size_t grabbed = surface.nearest_limit_point(rest_tip);
      const Point rest_point = surface.limit_points()[grabbed];
      surface.add_limit_spring(grabbed, rest_point + Vector(offset[0], offset[1], offset[2]), k);
      const std::vector<Point> target = surface.static_solution();
      tracer.displacement = [&] {
        return std::sqrt(CGAL::to_double(CGAL::squared_distance(surface.limit_points()[grabbed], rest_point)));
      };
      status = surface.run([&](const DS::Step_report& r) { return tracer(r) && progress(r); });
      std::size_t i = 0;
      for(VD v : vertices(mesh))
        static_error = (std::max)(static_error, std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(v), target[i++]))));
      surface.limit_mesh(result);
    }
    progress.on_finish(DS::Step_report());
    const double seconds = timer.seconds();
    final_displacement = tracer.trace.empty() ? 0 : tracer.trace.back().second;

    if(!CGAL::IO::write_polygon_mesh(output, result, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';
    if(cl.has("trace")) {
      std::ofstream trace(cl.get("trace"));
      trace << std::setprecision(17);
      for(const auto& [t, d] : tracer.trace)
        trace << t << ' ' << d << '\n';
      if(!trace)
        throw std::runtime_error("cannot write '" + cl.get("trace") + "'");
      std::cerr << "wrote " << cl.get("trace") << '\n';
    }
    ds_example::summary("vertices", num_vertices(result));
    ds_example::summary("faces", num_faces(result));
    ds_example::summary("fixed_vertices", fixed_count);
    ds_example::summary("steps", status.steps);
    ds_example::summary("settled", status.settled ? 1 : 0);
    ds_example::summary("largest_displacement", tracer.largest);
    ds_example::summary("final_displacement", final_displacement);
    ds_example::summary("overshoot", final_displacement > 0 ? tracer.largest / final_displacement - 1 : 0.);
    ds_example::summary("static_error", static_error);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "dynamic_surface: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
