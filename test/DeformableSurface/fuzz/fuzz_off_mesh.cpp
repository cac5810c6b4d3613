// Copyright (c) 2026 DeformableSurface contributors.
// Fuzz target: an OFF file read as the examples read meshes (ds_example::read_mesh), then
// the deformation entry points on it: the topology, the relaxation, a subdivision level, the sharp
// features, and a few steps of the intelligent flow. Each must give a documented error that leaves
// the mesh as it was, or a valid mesh with finite coordinates.
#include <DeformableSurface/feature_recovery.h>
#include <DeformableSurface/intelligent_flow.h>
#include <DeformableSurface/mesh_relaxation.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/speed_functions.h>
#include <DeformableSurface/subdivision.h>

#include "../../../examples/DeformableSurface/example_clouds.h"
#include "fuzz_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

std::vector<K::Point_3> points_of(const Mesh& m) { return std::vector<K::Point_3>(m.points().begin(), m.points().end()); }

bool sound(const Mesh& m)
{
  if(!CGAL::is_valid_polygon_mesh(m))
    return false;
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return false;
  }
  return true;
}

// runs `f` on a copy of `input`: a documented error leaves the copy as it was, a result is sound
template <class F>
void check(const Mesh& input, F&& f, const char* what)
{
  Mesh m = input;
  const std::vector<K::Point_3> before = points_of(m);
  const std::size_t faces = m.number_of_faces();
  if(ds_fuzz::documented([&] { f(m); })) {
    if(!sound(m))
      ds_fuzz::garbage(what);
  } else if(points_of(m) != before || m.number_of_faces() != faces) {
    ds_fuzz::garbage(what);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > 4096)
    return 0;
  Mesh mesh;
  const std::string path = ds_fuzz::scratch_file(data, size, ".off");
  if(!ds_fuzz::documented([&] {
       if(!ds_example::read_mesh(path, mesh))
         throw std::runtime_error("unreadable");
     }))
    return 0;
  // the entry points check their input; a mesh this small keeps every run short
  if(mesh.number_of_vertices() > 400 || !CGAL::is_valid_polygon_mesh(mesh))
    return 0;
  DS::mesh_topology(mesh);
  check(mesh, [](Mesh& m) { DS::relax_mesh_region(m, faces(m), DS::parameters::maximum_edge_length(1.0, DS::parameters::minimum_edge_length(0.3, CGAL::parameters::number_of_relaxation_steps(2u)))); }, "relax_mesh_region");
  check(mesh, [](Mesh& m) { DS::piecewise_smooth_loop_subdivision(m); }, "piecewise_smooth_loop_subdivision");
  check(mesh, [](Mesh& m) { DS::recover_sharp_features(m); }, "recover_sharp_features");
  // the flow's constructor checks the mesh (unchanged on error); a step that fails leaves the
  // mesh as the step before left it
  check(mesh, [](Mesh& m) { DS::Intelligent_flow_3<Mesh, DS::Constant_speed, CGAL::Sequential_tag> flow(m, DS::Constant_speed(0.1)); },
        "Intelligent_flow_3");
  Mesh m = mesh;
  ds_fuzz::documented([&] {
    DS::Intelligent_flow_3<Mesh, DS::Constant_speed, CGAL::Sequential_tag> flow(m, DS::Constant_speed(0.1));
    for(int i = 0; i < 3; ++i)
      flow.step();
  });
  ds_fuzz::require(sound(m), "Intelligent_flow_3::step");
  return 0;
}
