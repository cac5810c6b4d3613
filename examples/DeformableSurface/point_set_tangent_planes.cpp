// Local tangent planes of an unorganized point set, by PCA of the k nearest points.
//
//   point_set_tangent_planes [in.xyz|.ply|.off] [out.xyz] [--neighbors K]
//
// Writes one "x y z nx ny nz" line per input point, in input order (the normals are unoriented),
// and ends with a key=value summary on stdout.
#include "example_support.h"

#include <DeformableSurface/point_set_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<K::Point_3>;

int main(int argc, char** argv)
{
  ds_example::Command_line cl("point_set_tangent_planes", "[in.xyz|.ply|.off] [out.xyz] [options]",
                              {{"neighbors", "K", "number of nearest points of a tangent plane", "5"}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string input = cl.positional(0, ds_example::default_data("points_3/kitten.xyz"));
    const std::string output = cl.positional(1, "tangent_planes.xyz");
    const std::size_t k = cl.get_as<std::size_t>("neighbors");

    if(!std::ifstream(input))
      throw std::runtime_error("cannot open '" + input + "'");
    Point_set points;
    if(!CGAL::IO::read_point_set(input, points) || points.empty())
      throw std::runtime_error("cannot read points from '" + input + "'");
    std::cerr << "read " << points.size() << " points from " << input << '\n';

    ds_example::Timer timer;
    DS::Point_set_field_3<K> field(points, DS::parameters::number_of_neighbors(k, CGAL::parameters::point_map(points.point_map())));
    const auto planes = field.tangent_planes();
    const double seconds = timer.seconds();

    double mean_abs_cos = -1;
    if(points.has_normal_map()) {
      double sum = 0;
      std::size_t i = 0;
      for(auto it = points.begin(); it != points.end(); ++it, ++i) {
        const K::Vector_3& n = points.normal(*it);
        const double l = std::sqrt(n.squared_length());
        sum += l > 0 ? std::abs(planes[i].normal * n) / l : 0;
      }
      mean_abs_cos = sum / double(points.size());
    }

    std::ofstream out(output);
    if(!out)
      throw std::runtime_error("cannot write '" + output + "'");
    out.precision(17);
    std::size_t i = 0;
    for(auto it = points.begin(); it != points.end(); ++it, ++i) {
      const auto& p = points.point(*it);
      const auto& n = planes[i].normal;
      out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
    }
    if(!out)
      throw std::runtime_error("cannot write '" + output + "'");
    std::cerr << "wrote " << output << '\n';

    ds_example::summary("points", points.size());
    ds_example::summary("neighbors", field.number_of_neighbors());
    if(mean_abs_cos >= 0)
      ds_example::summary("mean_abs_cos", mean_abs_cos);
    ds_example::summary("output", output);
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "point_set_tangent_planes: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
