// The curvature-preserving deformation (Assembly_deformation_3) against CGAL's
// Surface_mesh_deformation (SRE_ARAP, 5 iterations) on the same mesh, fixed and handle regions
// and handle move: preprocess time (the factorization), the time of one handle move after it, and
// how well each keeps the shape: the relative change of the mean-curvature normals' lengths
// (|L p'| against |L p|, rotation-invariant), and the distance of the handles from their targets.
// Meshes: CGAL's elephant, armadillo and bunny00, and bunny00 Loop-subdivided once (~150k vertices).
// The fixed region is the lowest tenth along the longest axis, the handles the highest tenth,
// moved by 30 degrees about the second axis and 10% of the diagonal along it.
//
//   bench_deformation [--meshes FILE,FILE,...] [--subdivided FILE] [--repeat R] [--csv FILE]
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/assembly_deformation.h>
#include <DeformableSurface/internal/lagrangian_system.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

// |L p_i| per vertex, L the package's cotangent Laplacian (the rows the deformation keeps)
std::vector<double> curvature_normal_lengths(const Mesh& m)
{
  DS::internal::Coords x(Eigen::Index(num_vertices(m)), 3);
  for(VD v : vertices(m))
    x.row(Eigen::Index(v)) << m.point(v).x(), m.point(v).y(), m.point(v).z();
  std::vector<std::array<std::size_t, 3> > triangles;
  for(auto f : faces(m)) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(VD v : vertices_around_face(halfedge(f, m), m))
      t[std::size_t(k++)] = std::size_t(v);
    triangles.push_back(t);
  }
  const DS::internal::Coords lx = DS::internal::mesh_laplacian(x, triangles, true, "bench_deformation").second * x;
  std::vector<double> out;
  for(Eigen::Index i = 0; i < lx.rows(); ++i)
    out.push_back(lx.row(i).norm());
  return out;
}

double shape_change(const std::vector<double>& before, const Mesh& after)
{
  const std::vector<double> now = curvature_normal_lengths(after);
  double diff = 0, base = 0;
  for(std::size_t i = 0; i < now.size(); ++i) {
    diff += std::abs(now[i] - before[i]);
    base += before[i];
  }
  return diff / base;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string d = ds_example::default_data("meshes/");
  ds_example::Command_line cl(
    "bench_deformation", "[options]",
    {{"meshes", "FILE,...", "closed triangle meshes", d + "elephant.off," + d + "armadillo.off," + d + "bunny00.off"},
     {"subdivided", "FILE", "a mesh Loop-subdivided once for the largest row (empty: none)", d + "bunny00.off"},
     {"repeat", "R", "handle moves timed (the best is kept)", "3"},
     {"csv", "FILE", "write the table as CSV", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const int repeat = cl.get_as<int>("repeat");
    std::vector<std::pair<std::string, Mesh> > cases;
    {
      std::stringstream ss(cl.get("meshes"));
      std::string path;
      while(std::getline(ss, path, ',')) {
        Mesh m;
        if(!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty() || !CGAL::is_triangle_mesh(m))
          throw std::runtime_error("cannot read a triangle mesh from '" + path + "'");
        cases.emplace_back(path.substr(path.find_last_of('/') + 1), std::move(m));
      }
      if(!cl.get("subdivided").empty()) {
        Mesh m;
        if(!CGAL::IO::read_polygon_mesh(cl.get("subdivided"), m) || m.is_empty())
          throw std::runtime_error("cannot read '" + cl.get("subdivided") + "'");
        CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
        const std::string p = cl.get("subdivided");
        cases.emplace_back(p.substr(p.find_last_of('/') + 1) + " L1", std::move(m));
      }
    }

    ds_bench::Table table({"mesh", "vertices", "method", "preprocess_s", "move_s", "move_ratio_to_arap",
                           "curvature_normal_change", "handle_error"});
    for(auto& [name, input] : cases) {
      std::cerr << name << ": " << num_vertices(input) << " vertices\n";
      // the regions and the move
      CGAL::Bbox_3 box;
      for(VD v : vertices(input))
        box += input.point(v).bbox();
      std::array<int, 3> axes{0, 1, 2};
      std::sort(axes.begin(), axes.end(), [&](int a, int b) { return box.max(a) - box.min(a) > box.max(b) - box.min(b); });
      const int up = axes[0], side = axes[1];
      const double lo = box.min(up), len = box.max(up) - box.min(up);
      const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                        CGAL::square(box.zmax() - box.zmin()));
      std::vector<VD> fixed, handles;
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for(VD v : vertices(input)) {
        const double h = (input.point(v)[up] - lo) / len;
        if(h < 0.1)
          fixed.push_back(v);
        else if(h > 0.9) {
          handles.push_back(v);
          centre += Eigen::Vector3d(input.point(v).x(), input.point(v).y(), input.point(v).z());
        }
      }
      centre /= double(handles.size());
      Eigen::Vector3d axis = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();
      axis[side] = 1;
      shift[side] = 0.1 * diagonal;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(30 * M_PI / 180, axis));
      const Eigen::Matrix3d R = q.toRotationMatrix();
      std::vector<Point> target;
      for(VD v : handles) {
        const Eigen::Vector3d p(input.point(v).x(), input.point(v).y(), input.point(v).z());
        const Eigen::Vector3d u = centre + R * (p - centre) + shift;
        target.emplace_back(u.x(), u.y(), u.z());
      }
      auto handle_error = [&](const Mesh& m) {
        double e = 0;
        for(std::size_t k = 0; k < handles.size(); ++k)
          e = std::max(e, std::sqrt(CGAL::squared_distance(m.point(handles[k]), target[k])));
        return e / diagonal;
      };
      const std::vector<double> before = curvature_normal_lengths(input);

      // CGAL's SRE-ARAP
      Mesh arap_mesh = input;
      double t0 = ds_bench::now_seconds();
      CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP> arap(arap_mesh);
      arap.insert_roi_vertices(vertices(arap_mesh).begin(), vertices(arap_mesh).end());
      arap.insert_control_vertices(fixed.begin(), fixed.end());
      arap.insert_control_vertices(handles.begin(), handles.end());
      const bool arap_ok = arap.preprocess();
      const double arap_pre = ds_bench::now_seconds() - t0;
      double arap_move = std::numeric_limits<double>::infinity();
      for(int r = 0; r < repeat; ++r) {
        arap.reset();
        t0 = ds_bench::now_seconds();
        for(std::size_t k = 0; k < handles.size(); ++k)
          arap.set_target_position(handles[k], target[k]);
        arap.deform(5, 0);
        arap_move = std::min(arap_move, ds_bench::now_seconds() - t0);
      }

      // the curvature-preserving deformation
      Mesh ds_mesh = input;
      t0 = ds_bench::now_seconds();
      DS::Assembly_deformation_3<Mesh> ours(ds_mesh);
      std::vector<DS::Assembly_deformation_3<Mesh>::Vertex> f, h;
      for(VD v : fixed)
        f.push_back({0, v});
      for(VD v : handles)
        h.push_back({0, v});
      ours.insert_fixed_vertices(f);
      ours.insert_handle_vertices(h);
      const bool ours_ok = ours.preprocess();
      const double ours_pre = ds_bench::now_seconds() - t0;
      double ours_move = std::numeric_limits<double>::infinity();
      for(int r = 0; r < repeat; ++r) {
        t0 = ds_bench::now_seconds();
        ours.set_handle_transformation(q, K::Vector_3(shift.x(), shift.y(), shift.z()), Point(centre.x(), centre.y(), centre.z()));
        ours.deform();
        ours_move = std::min(ours_move, ds_bench::now_seconds() - t0);
      }

      table.add(name, num_vertices(input), "CGAL::Surface_mesh_deformation SRE_ARAP x5", arap_ok ? ds_bench::fixed(arap_pre, 3) : "failed",
                ds_bench::fixed(arap_move, 3), "1", ds_bench::fixed(shape_change(before, arap_mesh), 4),
                ds_bench::fixed(handle_error(arap_mesh), 4));
      table.add(name, num_vertices(input), "DS::Assembly_deformation_3", ours_ok ? ds_bench::fixed(ours_pre, 3) : "failed",
                ds_bench::fixed(ours_move, 3), ds_bench::fixed(ours_move / arap_move, 3),
                ds_bench::fixed(shape_change(before, ds_mesh), 4), ds_bench::fixed(handle_error(ds_mesh), 4));
    }
    table.print(std::cout, "curvature-preserving deformation against SRE-ARAP: same regions, same move (best of " +
                             std::to_string(repeat) + " moves); curvature_normal_change = mean ||L p'| - |L p|| / mean |L p|, "
                             "handle_error in diagonals");
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_deformation: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
