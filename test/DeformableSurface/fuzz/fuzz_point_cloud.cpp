// Copyright (c) 2026 DeformableSurface contributors.
// Fuzz target: point sets made of the input's bytes (three floats a point, so NaN, infinite,
// huge, tiny and coincident coordinates come up) through the point-set field and the tangential
// flow reconstruction. Each must give a documented error that leaves the output mesh as it was,
// or finite tangent planes and a valid mesh.
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>

#include "fuzz_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<Point> points;
  while(size >= 12 && points.size() < 300) {
    const float x = ds_fuzz::take<float>(data, size), y = ds_fuzz::take<float>(data, size), z = ds_fuzz::take<float>(data, size);
    points.emplace_back(x, y, z);
  }
  ds_fuzz::documented([&] {
    const DS::Point_set_field_3<K> field(points);
    const auto plane = field.tangent_plane(points.front());
    ds_fuzz::require(std::isfinite(plane.normal.x()) && std::isfinite(plane.normal.y()) && std::isfinite(plane.normal.z()),
                     "a non-finite tangent plane");
  });
  Mesh mesh;
  if(ds_fuzz::documented([&] { DS::reconstruct_by_tangential_flow(points, mesh, CGAL::parameters::number_of_iterations(60u)); })) {
    ds_fuzz::require(CGAL::is_valid_polygon_mesh(mesh), "an invalid reconstruction");
    for(const Point& p : mesh.points())
      ds_fuzz::require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "a non-finite vertex");
  } else {
    ds_fuzz::require(mesh.is_empty(), "a failed reconstruction changed the mesh");
  }
  return 0;
}
