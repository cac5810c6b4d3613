// Deformable superquadrics (Terzopoulos, Metaxas): a superquadric with tapering and bending, posed
// by a rotation and a translation, fitted to points by its first-order Lagrangian dynamics (data
// springs to the closest model points), optionally with local displacements on a grid over (u, v).
//
//   fit_superquadric [in.off|.ply|.xyz|box|cylinder] [out.off] [--points N] [--local]
//                    [--iterations N] [--points-file FILE.xyz] [--picture FILE]
//
// Default: CGAL's pig.off, sampled to N points (uniformly by area, seeded). A point file is read as
// is (every k-th point when it has more than N). `box` and `cylinder` generate N points on a posed
// box (half sizes 1, 0.7, 0.45) or closed cylinder (radius 0.5, half height 0.9). The fitted model
// (with its local displacements under --local) is written as a closed triangle mesh; the
// summary gives its parameters: the semi-axes size_x = a a1, ..., the squareness e1 (latitude, the
// profile along the model's z axis) and e2 (longitude, the cross-section), the tapering t1 t2,
// the bending b, and the distances of the points to the model.
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/deformable_superquadric.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {
constexpr double pi = 3.14159265358979323846;

// the pose of the generated shapes
Eigen::Matrix3d generated_rotation() { return Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix(); }

Point posed(const Eigen::Vector3d& x)
{
  const Eigen::Vector3d y = generated_rotation() * x + Eigen::Vector3d(1, 2, -1);
  return Point(y.x(), y.y(), y.z());
}

std::vector<Point> box_points(std::size_t n)
{
  const Eigen::Vector3d h(1, 0.7, 0.45);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1), A(0, 1);
  const double area[3] = {h.y() * h.z(), h.x() * h.z(), h.x() * h.y()};
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i) {
    const double pick = A(rng) * (area[0] + area[1] + area[2]);
    const int axis = pick < area[0] ? 0 : (pick < area[0] + area[1] ? 1 : 2);
    Eigen::Vector3d x(U(rng) * h.x(), U(rng) * h.y(), U(rng) * h.z());
    x[axis] = (A(rng) < 0.5 ? -1 : 1) * h[axis];
    out.push_back(posed(x));
  }
  return out;
}

std::vector<Point> cylinder_points(std::size_t n)
{
  const double r = 0.5, h = 0.9, side = 2 * pi * r * 2 * h, cap = pi * r * r;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> A(0, 1);
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i) {
    const double t = 2 * pi * A(rng);
    if(A(rng) * (side + 2 * cap) < side) {
      out.push_back(posed(Eigen::Vector3d(r * std::cos(t), r * std::sin(t), h * (2 * A(rng) - 1))));
    } else {
      const double rho = r * std::sqrt(A(rng));
      out.push_back(posed(Eigen::Vector3d(rho * std::cos(t), rho * std::sin(t), A(rng) < 0.5 ? -h : h)));
    }
  }
  return out;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "fit_superquadric", "[in.off|.ply|.xyz|box|cylinder] [out.off] [options]",
    {{"points", "N", "the points sampled on a mesh or generated (box, cylinder)", "2000"},
     {"local", "", "then fit the local displacements too (a 32 x 16 grid)", ""},
     {"iterations", "N", "the most steps of each stage of the dynamics", "100"},
     {"points-file", "FILE", "write the data points (XYZ)", ""},
     {"picture", "FILE", "write a picture of the fitted model and the points (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const long n = cl.get_as<long>("points");
    const long iterations = cl.get_as<long>("iterations");
    if(n < 10)
      throw std::invalid_argument("--points must be at least 10");
    if(iterations < 1)
      throw std::invalid_argument("--iterations must be at least 1");
    const std::string input = cl.positional(0, ds_example::default_data("meshes/pig.off"));
    const std::string output = cl.positional(1, "fit_superquadric.off");
    std::vector<Point> points;
    if(input == "box")
      points = box_points(std::size_t(n));
    else if(input == "cylinder")
      points = cylinder_points(std::size_t(n));
    else
      points = ds_example::read_or_sample_points<Point>(input, std::size_t(n));
    std::cerr << "input " << input << ": " << points.size() << " points\n";

    DS::Superquadric_fit_parameters prm;
    prm.number_of_iterations = std::size_t(iterations);
    prm.local_deformation = cl.has("local");
    ds_example::Timer timer;
    const DS::Superquadric_fit<K> fit = DS::fit_deformable_superquadric(points, prm);
    const double seconds = timer.seconds();
    std::cerr << "global stage: " << fit.global_iterations << " steps, rms distance " << fit.global_rms_distance << '\n';
    if(prm.local_deformation)
      std::cerr << "global and local stage: " << fit.local_iterations << " steps, rms distance " << fit.rms_distance << '\n';

    Mesh mesh;
    if(prm.local_deformation)
      fit.model.mesh(mesh);
    else
      fit.superquadric.tessellate(mesh, 96, 48);
    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    if(cl.has("points-file")) {
      std::ofstream os(cl.get("points-file"));
      os << std::setprecision(17);
      for(const Point& p : points)
        os << p << '\n';
      if(!os)
        throw std::runtime_error("cannot write '" + cl.get("points-file") + "'");
    }
    if(cl.has("picture")) {
      // the model in tan, every data point as a small red octahedron
      ds_example::Mesh_picture picture(20, -60, 800, 700);
      picture.add_mesh(mesh, {225, 200, 120});
      const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
      const double s = 0.006 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                         CGAL::square(box.zmax() - box.zmin()));
      for(const Point& p : points)
        picture.add_marker({p.x(), p.y(), p.z()}, s, {210, 40, 40});
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }

    const DS::Superquadric_parameters& p = fit.superquadric.parameters();
    ds_example::summary("points", points.size());
    ds_example::summary("a", p.a);
    ds_example::summary("a1", p.a1);
    ds_example::summary("a2", p.a2);
    ds_example::summary("a3", p.a3);
    ds_example::summary("size_x", fit.superquadric.semi_axis(0));
    ds_example::summary("size_y", fit.superquadric.semi_axis(1));
    ds_example::summary("size_z", fit.superquadric.semi_axis(2));
    ds_example::summary("e1", p.e1);
    ds_example::summary("e2", p.e2);
    ds_example::summary("t1", p.t1);
    ds_example::summary("t2", p.t2);
    ds_example::summary("b", p.b);
    std::ostringstream center;
    center << std::setprecision(17) << p.center[0] << ',' << p.center[1] << ',' << p.center[2];
    ds_example::summary("center", center.str());
    ds_example::summary("local", prm.local_deformation ? 1 : 0);
    ds_example::summary("vertices", num_vertices(mesh));
    ds_example::summary("faces", num_faces(mesh));
    ds_example::summary("closed", CGAL::is_closed(mesh) ? 1 : 0);
    ds_example::summary("global_rms_distance", fit.global_rms_distance);
    ds_example::summary("rms_distance", fit.rms_distance);
    ds_example::summary("max_distance", fit.max_distance);
    ds_example::summary("iterations", fit.iterations);
    ds_example::summary("converged", fit.converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "fit_superquadric: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
