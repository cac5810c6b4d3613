// Copyright (c) 2026 DeformableSurface contributors.
// Fuzz target: a 3D image file (.inr, as the examples read them through Image_field_3::read),
// then its values, gradients and the automatic seeds. An image read must have finite voxels, and
// its field finite values inside its box.
#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/intelligent_flow.h>

#include "fuzz_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Image = DS::Image_field_3<K>;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > 65536)
    return 0;
  const std::string path = ds_fuzz::scratch_file(data, size, ".inr");
  ds_fuzz::documented([&] {
    const Image image = Image::read(path);
    for(double v : image.voxels())
      ds_fuzz::require(std::isfinite(v), "a non-finite voxel");
    const CGAL::Bbox_3 b = image.bbox();
    const K::Point_3 c((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2);
    ds_fuzz::require(std::isfinite(CGAL::to_double(image.value(c))), "a non-finite value");
    const auto g = image.gradient(c);
    ds_fuzz::require(std::isfinite(g.x()) && std::isfinite(g.y()) && std::isfinite(g.z()), "a non-finite gradient");
    const auto range = std::minmax_element(image.voxels().begin(), image.voxels().end());
    DS::automatic_seed_spheres(image, (*range.first + *range.second) / 2, std::numeric_limits<double>::infinity());
  });
  return 0;
}
