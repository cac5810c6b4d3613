// D-NURBS (Terzopoulos, Qin): a bicubic NURBS patch fitted to the points of an open surface by
// springs from every point to its closest point of the patch.
//
//   fit_dynamic_nurbs [in.off|.ply|.xyz] [out.off] [--points N] [--control N] [--degree D]
//                     [--smoothing S] [--iterations N] [--dynamics] [--resolution N]
//                     [--picture FILE]
//
// Default: CGAL's nefertiti.off (an open face scan), N points sampled on its faces (uniformly by
// area, seeded). The patch starts as the plane of the points (their principal axes), over the
// rectangle that holds their projections, with N x N control points; then every iteration finds
// the closest points and takes the rest state of the patch under the springs (the fit). With
// --dynamics the patch instead moves by its Lagrangian dynamics (mass, damping, stretching and
// bending, the data springs found again at every step) until it comes to rest: slower, the same
// kind of result, and what an interactive session would show. The patch is written as a triangle
// mesh (--resolution cells a side); the summary gives the distances of the points to the patch.
#include "example_clouds.h"
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/dynamic_nurbs.h>
#include <DeformableSurface/mesh_topology.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Surface = DS::Tensor_product_surface_3<K>;

namespace {

// the plane of the points as a flat patch of degree p with n x n control points (at the Greville
// abscissae, so the patch is the plane with the identity parametrization over the rectangle)
// `view` gets the plane's normal, towards the side of the farthest point (a face's nose)
Surface plane_patch(const std::vector<Point>& points, int p, std::size_t n, Eigen::Vector3d& view)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Point& q : points)
    c += Eigen::Vector3d(q.x(), q.y(), q.z());
  c /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const Point& q : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(q.x(), q.y(), q.z()) - c;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
  const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  view = eigen.eigenvectors().col(0);
  double farthest = 0;
  for(const Point& q : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(q.x(), q.y(), q.z()) - c;
    if(std::abs(d.dot(view)) > std::abs(farthest))
      farthest = d.dot(view);
    const double x[2] = {d.dot(e1), d.dot(e2)};
    for(int k = 0; k < 2; ++k) {
      lo[k] = (std::min)(lo[k], x[k]);
      hi[k] = (std::max)(hi[k], x[k]);
    }
  }
  const DS::B_spline_basis basis = DS::B_spline_basis::uniform(p, n, DS::Knot_vector_type::CLAMPED);
  const std::vector<double> greville = basis.greville_abscissae();
  if(farthest < 0)
    view = -view;
  std::vector<Point> control;
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d x =
        c + (lo[0] + (hi[0] - lo[0]) * greville[i]) * e1 + (lo[1] + (hi[1] - lo[1]) * greville[j]) * e2;
      control.emplace_back(x.x(), x.y(), x.z());
    }
  return Surface(basis, basis, control);
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "fit_dynamic_nurbs", "[in.off|.ply|.xyz] [out.off] [options]",
    {{"points", "N", "the points sampled on a mesh (a point file is read as is, every k-th above N)", "3000"},
     {"control", "N", "N x N control points", "12"},
     {"degree", "D", "the degree in u and v", "3"},
     {"smoothing", "S", "the weight of the stretching energy per point (keeps control points without data in place)", "1e-5"},
     {"iterations", "N", "the most iterations of the fit (or steps of the dynamics)", "100"},
     {"dynamics", "", "move the patch by its dynamics instead of taking rest states", ""},
     {"resolution", "N", "the cells of the output mesh along u and v", "80"},
     {"picture", "FILE", "write a picture of the patch, its control net and the points (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const long n = cl.get_as<long>("points"), control = cl.get_as<long>("control"), degree = cl.get_as<long>("degree");
    const long iterations = cl.get_as<long>("iterations"), resolution = cl.get_as<long>("resolution");
    const double smoothing = cl.get_as<double>("smoothing");
    if(n < 1)
      throw std::invalid_argument("--points must be at least 1");
    if(degree < 1 || degree > 7)
      throw std::invalid_argument("--degree must be in [1, 7]");
    if(control < degree + 1)
      throw std::invalid_argument("--control must be at least the degree + 1 (" + std::to_string(degree + 1) + ")");
    if(iterations < 1)
      throw std::invalid_argument("--iterations must be at least 1");
    if(resolution < 1)
      throw std::invalid_argument("--resolution must be at least 1");
    const std::string input = cl.positional(0, ds_example::default_data("meshes/nefertiti.off"));
    const std::string output = cl.positional(1, "fit_dynamic_nurbs.off");
    const std::vector<Point> points = ds_example::read_or_sample_points<Point>(input, std::size_t(n));
    std::cerr << "input " << input << ": " << points.size() << " points\n";
    const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));

    Eigen::Vector3d view;
    const Surface initial = plane_patch(points, int(degree), std::size_t(control), view);
    ds_example::Timer timer;
    Surface fitted = initial;
    std::size_t steps = 0;
    double rms = 0, worst = 0;
    bool converged = false;
    if(!cl.has("dynamics")) {
      DS::Dynamic_nurbs_fitting_parameters options;
      options.smoothing = smoothing;
      options.maximum_number_of_iterations = std::size_t(iterations);
      const auto fit = DS::fit_dynamic_nurbs(points, initial, options);
      fitted = fit.surface;
      steps = fit.iterations;
      rms = fit.rms_distance;
      worst = fit.max_distance;
      converged = fit.converged;
    } else {
      // springs of stiffness 1 per point; the patch's energy weighted as in the fit; critically
      // damped enough to come to rest in a few dozen steps of dt = 1
      DS::Dynamic_nurbs_parameters prm;
      prm.stretching_u = prm.stretching_v = smoothing * double(points.size());
      prm.mass_density = 1;
      prm.damping = 2 * std::sqrt(double(points.size()));
      prm.time_step = 1;
      prm.maximum_number_of_iterations = std::size_t(iterations);
      prm.convergence_tolerance = 1e-6 * diagonal;
      DS::Dynamic_nurbs_3<K> model(initial, prm);
      model.set_data_points(points, 1.0, 0.01);
      DS::Progress_bar_visitor progress(std::cerr, "dynamics");
      const auto status = model.run(progress);
      model.update_closest_points();
      double sum = 0;
      for(double d : model.data_squared_distances()) {
        sum += d;
        worst = (std::max)(worst, d);
      }
      rms = std::sqrt(sum / double(points.size()));
      worst = std::sqrt(worst);
      fitted = model.surface();
      steps = status.steps;
      converged = status.settled;
    }
    const double seconds = timer.seconds();

    Mesh mesh;
    fitted.tessellate(mesh, std::size_t(resolution), std::size_t(resolution));
    if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write '" + output + "'");
    if(cl.has("picture")) {
      // the patch in tan, its control net in blue, the points as small red markers
      // seen from the side the points bulge to, a little from above
      const double elevation = std::asin(std::clamp(view.z(), -1., 1.)) * 180 / CGAL_PI + 15;
      const double azimuth = std::atan2(view.y(), view.x()) * 180 / CGAL_PI + 20;
      ds_example::Mesh_picture picture(elevation, azimuth, 800, 800);
      picture.add_mesh(mesh, {225, 200, 120});
      const std::size_t nc = std::size_t(control);
      for(int dir = 0; dir < 2; ++dir)
        for(std::size_t a = 0; a < nc; ++a) {
          std::vector<std::array<double, 3> > line;
          for(std::size_t b = 0; b < nc; ++b) {
            const Point& c = dir == 0 ? fitted.control_point(b, a) : fitted.control_point(a, b);
            line.push_back({c.x(), c.y(), c.z()});
          }
          picture.add_polyline(line, {40, 70, 200});
        }
      for(const Point& p : points)
        picture.add_marker({p.x(), p.y(), p.z()}, 0.002 * diagonal, {210, 40, 40});
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << '\n';
    }

    const DS::Mesh_topology topology = DS::mesh_topology(mesh);
    ds_example::summary("points", points.size());
    ds_example::summary("control_points", control * control);
    ds_example::summary("degree", degree);
    ds_example::summary("mode", cl.has("dynamics") ? "dynamics" : "fit");
    ds_example::summary("vertices", num_vertices(mesh));
    ds_example::summary("faces", num_faces(mesh));
    ds_example::summary("boundary_loops", topology.boundary_loops);
    ds_example::summary("rms_distance", rms);
    ds_example::summary("max_distance", worst);
    ds_example::summary("rms_relative", rms / diagonal);
    ds_example::summary("iterations", steps);
    ds_example::summary("converged", converged ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "fit_dynamic_nurbs: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
