// Estimates the normal of points on the plane z = 0 through the installed package.
#include <DeformableSurface/point_set_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  std::vector<K::Point_3> points;
  for(int i = 0; i < 10; ++i)
    for(int j = 0; j < 10; ++j)
      points.emplace_back(i, j, 0);
  DS::Point_set_field_3<K> field(points);
  const auto plane = field.tangent_plane(K::Point_3(4.5, 4.5, 1));
  std::cout << "normal_error=" << (std::abs(std::abs(plane.normal.z()) - 1) < 1e-12 ? 0 : 1) << std::endl;
  return 0;
}
