// Interactive shape design by scalar-field free-form deformation: a scripted sequence of edits of
// a closed mesh, each the intelligent flow ds/dt = F n under a user's scalar field for a given time,
//   F = s f(p) + c H,  f = sum_i a_i exp(-|p - c_i|^2 / (2 s_i^2)),
// so the surface rises where f > 0 and sinks where f < 0, and parts that grow into each other merge:
//   1. a bump: one blob of amplitude +R and width 0.3 R at the vertex of largest x, for the time T;
//   2. a dent: one blob of amplitude -R and width 0.3 R at the vertex of smallest x, for the time T;
//   3. a handle: a tube of blobs (amplitude R, width 0.12 R) along an arc over the top vertex, in
//      the plane x-z through it, from a point of the surface on one side to one on the other; two
//      fingers grow from its ends and merge over the top (genus + 1), for 1.15 times the time that
//      the fingers take to cover half the arc.
// R is half the largest side of the mesh's bounding box (1 for the default unit sphere).
//
//   design_shape [in.off|sphere] [out.off] [--time T] [--edge-length E] [--curvature-weight C] [--picture FILE]
//
// Default (or the input name `sphere`): a unit sphere of 2562 vertices; any closed mesh otherwise
// (e.g. data/meshes/elephant.off). Writes each edit (out_edit1.off, ...) and the final shape (out.off,
// default design_shape.off); --picture draws the shape before and after each edit, side by side,
// seen from the side (+y). The summary: bump_height and dent_depth measured along the normal at the
// blob's centre, against a t (bump_expected) and the rise of the point under the centre moving at
// a exp(-h^2 / (2 w^2)) (bump_predicted); seconds: the edits alone.
#include "example_clouds.h"
#include "example_images.h"
#include "example_rays.h"
#include "example_support.h"

#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/scalar_field_deformation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

// the signed distance along the unit vector n from c to the nearest crossing of the line c + l n
// with the faces of m; NaN if none
double crossing_along(const Mesh& m, const Point& c, const Vector& n)
{
  double best = std::numeric_limits<double>::quiet_NaN();
  for(double l : ds_example::line_crossings(m, c, n))
    if(!(std::abs(l) >= std::abs(best)))
      best = l;
  return best;
}

VD extreme_vertex(const Mesh& m, const Vector& direction)
{
  VD best;
  double top = -std::numeric_limits<double>::infinity();
  for(VD v : m.vertices())
    if((m.point(v) - CGAL::ORIGIN) * direction > top) {
      top = (m.point(v) - CGAL::ORIGIN) * direction;
      best = v;
    }
  return best;
}

// the distance down from `p` (along -z) to the first crossing with the faces of m; NaN if none
double crossing_from_above(const Mesh& m, const Point& p)
{
  for(double l : ds_example::line_crossings(m, p, Vector(0, 0, -1)))
    if(l >= 0)
      return l;
  return std::numeric_limits<double>::quiet_NaN();
}

// the arc of the circle through a, apex and b, from a through apex to b, in `n` pieces
std::vector<Point> arc_through(const Point& a, const Point& apex, const Point& b, int n)
{
  const Point o = CGAL::circumcenter(a, apex, b);
  const Vector u = a - o, w0 = apex - o;
  const double r = std::sqrt(u.squared_length());
  const Vector e1 = u / r, normal = CGAL::cross_product(u, w0);
  Vector e2 = CGAL::cross_product(normal, e1);
  e2 = e2 / std::sqrt(e2.squared_length());
  const auto angle = [&](const Point& p) {
    double t = std::atan2((p - o) * e2, (p - o) * e1);
    return t < 0 ? t + 2 * CGAL_PI : t;
  };
  // from a (angle 0) the way that passes the apex before b
  double to = angle(b);
  if(to < angle(apex))
    to -= 2 * CGAL_PI;
  std::vector<Point> arc;
  for(int i = 0; i <= n; ++i) {
    const double t = to * double(i) / double(n);
    arc.push_back(o + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  return arc;
}

// the rise h(t) of a surface point under the centre of a blob of amplitude a and width w that
// starts on it, moving along the normal at a exp(-h^2 / (2 w^2)) (RK4): a t to first order
double predicted_rise(double a, double w, double t)
{
  const auto f = [&](double h) { return a * std::exp(-h * h / (2 * w * w)); };
  const int n = 1000;
  const double dt = t / n;
  double h = 0;
  for(int i = 0; i < n; ++i) {
    const double k1 = f(h), k2 = f(h + dt / 2 * k1), k3 = f(h + dt / 2 * k2), k4 = f(h + dt * k3);
    h += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return h;
}

void write_mesh(const std::string& path, Mesh m)
{
  m.collect_garbage();
  if(!CGAL::IO::write_polygon_mesh(path, m, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write '" + path + "'");
  std::cerr << "wrote " << path << '\n';
}

// the meshes side by side along the view's right, seen from +y (elevation 15 degrees)
void write_picture(const std::string& path, const std::vector<Mesh>& meshes)
{
  const double elevation = 15, azimuth = 90;
  ds_example::Mesh_picture picture(elevation, azimuth, 450 * meshes.size(), 450);
  const double a = azimuth * CGAL_PI / 180;
  const std::array<double, 3> right{-std::sin(a), std::cos(a), 0};
  CGAL::Bbox_3 box;
  for(const Mesh& m : meshes)
    for(VD v : m.vertices())
      box += m.point(v).bbox();
  const double step = 1.05 * (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  for(std::size_t k = 0; k < meshes.size(); ++k) {
    const double o = step * double(k);
    for(auto f : meshes[k].faces()) {
      std::vector<std::array<double, 3> > c;
      for(VD v : CGAL::vertices_around_face(meshes[k].halfedge(f), meshes[k])) {
        const Point& p = meshes[k].point(v);
        c.push_back({p.x() + o * right[0], p.y() + o * right[1], p.z() + o * right[2]});
      }
      for(std::size_t i = 1; i + 1 < c.size(); ++i)
        picture.add_triangle(c[0], c[i], c[i + 1], {225, 200, 120});
    }
  }
  picture.write(path);
  std::cerr << "wrote " << path << '\n';
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "design_shape", "[in.off|sphere] [out.off] [options]",
    {{"time", "T", "the time of the bump and of the dent (their height and depth are about R T)", "0.2"},
     {"edge-length", "E", "the target edge length of every edit (0: the mean edge length of the input)", "0"},
     {"curvature-weight", "C", "the smoothing weight c of F = s f + c H", "0"},
     {"picture", "FILE", "draw the shape before and after each edit (PNG)", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, "sphere");
    const std::string output = cl.positional(1, "design_shape.off");
    const double time = cl.get_as<double>("time");
    const double edge = cl.get_as<double>("edge-length");
    const double c = cl.get_as<double>("curvature-weight");
    if(!(time > 0) || !std::isfinite(time))
      throw std::invalid_argument("--time must be a positive number");
    if(!(edge >= 0) || !std::isfinite(edge))
      throw std::invalid_argument("--edge-length must not be negative");

    Mesh mesh;
    if(input == "sphere") {
      DS::add_seed_sphere(mesh, Point(0, 0, 0), 1, 0.08);
      std::cerr << "a unit sphere: " << mesh.number_of_vertices() << " vertices\n";
    } else {
      if(!ds_example::read_mesh(input, mesh) || mesh.is_empty())
        throw std::invalid_argument("cannot read a mesh from '" + input + "'");
    }
    const CGAL::Bbox_3 box = PMP::bbox(mesh);
    const double R = 0.5 * (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});

    const long input_genus = DS::mesh_topology(mesh).genus;
    std::vector<Mesh> stages{mesh};
    // the session checks the mesh (closed, outward) and takes its mean edge length unless given one
    std::unique_ptr<DS::Shape_design_3<Mesh> > session;
    if(edge > 0)
      session.reset(new DS::Shape_design_3<Mesh>(mesh, DS::parameters::curvature_weight(c, DS::parameters::target_edge_length(edge))));
    else
      session.reset(new DS::Shape_design_3<Mesh>(mesh, DS::parameters::curvature_weight(c)));
    DS::Shape_design_3<Mesh>& design = *session;
    if(input != "sphere")
      std::cerr << "read " << input << ": " << mesh.number_of_vertices() << " vertices\n";

    const auto report = [](const DS::Scalar_field_deformation_status& s) {
      std::cerr << "  " << s.steps << " steps (the last of " << s.last_time_step << "), " << s.replans << " replans, " << s.merges << " merges, " << s.splits << " splits, genus " << s.genus
                << ", " << s.vertices << " vertices, smallest angle " << s.minimum_angle << " degrees\n";
    };
    // 1. a bump, measured along the normal at its centre
    const VD right = extreme_vertex(mesh, Vector(1, 0, 0));
    const Point bump_centre = mesh.point(right);
    const Vector bump_normal = PMP::compute_vertex_normal(right, mesh);
    DS::Gaussian_blobs_3<K> bump;
    bump.add_blob(bump_centre, R, 0.3 * R);
    std::cerr << "edit 1: a bump at " << bump_centre << '\n';
    report(design.apply(bump, time));
    const double bump_height = crossing_along(mesh, bump_centre, bump_normal);
    stages.push_back(mesh);

    // 2. a dent
    const VD left = extreme_vertex(mesh, Vector(-1, 0, 0));
    const Point dent_centre = mesh.point(left);
    const Vector dent_normal = PMP::compute_vertex_normal(left, mesh);
    DS::Gaussian_blobs_3<K> dent;
    dent.add_blob(dent_centre, -R, 0.3 * R);
    std::cerr << "edit 2: a dent at " << dent_centre << '\n';
    report(design.apply(dent, time));
    const double dent_depth = -crossing_along(mesh, dent_centre, dent_normal);
    stages.push_back(mesh);

    // 3. a handle over the top: an arc in the x-z plane through the top vertex, 0.6 R above it,
    // between the points of the surface seen from above at 0.57 R on either side (on a sphere of
    // radius R: the circle of radius 0.6 R about the top), or closer to the top
    const Point top = mesh.point(extreme_vertex(mesh, Vector(0, 0, 1)));
    const double rho = 0.6 * R, dx = std::sqrt(rho * rho - std::pow(rho * rho / (2 * R), 2));
    // (nearer the top where there is no surface that far out)
    const auto below = [&](double x) {
      for(double f = 1; f > 0.1; f -= 0.15) {
        const Point high(top.x() + f * x, top.y(), top.z() + R);
        const double d = crossing_from_above(mesh, high);
        if(std::isfinite(d) && d > 0)
          return high + Vector(0, 0, -d);
      }
      throw std::invalid_argument("no surface under the ends of the handle's arc");
    };
    const Point a = below(-dx), b = below(dx);
    const std::vector<Point> arc = arc_through(a, top + Vector(0, 0, rho), b, 80);
    double length = 0;
    for(std::size_t i = 1; i < arc.size(); ++i)
      length += std::sqrt(CGAL::squared_distance(arc[i - 1], arc[i]));
    DS::Gaussian_blobs_3<K> tube;
    tube.add_tube(arc, R, 0.12 * R);
    const double handle_time = 1.15 * (length / 2) / R;
    std::cerr << "edit 3: a handle from " << a << " to " << b << " (arc of length " << length << ", time " << handle_time << ")\n";
    report(design.apply(tube, handle_time));
    stages.push_back(mesh);

    double seconds = 0;
    std::size_t steps = 0, merges = 0;
    for(const auto& s : design.history()) {
      seconds += s.seconds;
      steps += s.steps;
      merges += s.merges;
    }
    const DS::Mesh_topology t = DS::mesh_topology(mesh);
    const DS::Triangle_angle_quality q = DS::triangle_angle_quality(mesh);
    const bool self_intersecting = PMP::does_self_intersect(mesh);

    const std::string stem = output.size() > 4 && ds_example::extension(output) == "off" ? output.substr(0, output.size() - 4) : output;
    for(std::size_t k = 1; k < stages.size(); ++k)
      write_mesh(stem + "_edit" + std::to_string(k) + ".off", stages[k]);
    write_mesh(output, mesh);
    if(cl.has("picture"))
      write_picture(cl.get("picture"), stages);

    ds_example::summary("edits", design.number_of_edits());
    ds_example::summary("vertices", t.vertices);
    ds_example::summary("faces", t.faces);
    ds_example::summary("components", t.components);
    ds_example::summary("input_genus", input_genus);
    ds_example::summary("genus", t.genus);
    ds_example::summary("merges", merges);
    ds_example::summary("steps", steps);
    ds_example::summary("bump_height", bump_height);
    ds_example::summary("bump_expected", R * time);
    ds_example::summary("bump_predicted", predicted_rise(R, 0.3 * R, time));
    ds_example::summary("dent_depth", dent_depth);
    ds_example::summary("min_angle", q.minimum_angle);
    ds_example::summary("small_angle_fraction", q.small_angle_fraction);
    ds_example::summary("self_intersecting", self_intersecting ? 1 : 0);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "design_shape: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
