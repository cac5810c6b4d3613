#include <DeformableSurface/named_parameters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <cstddef>

namespace DS = CGAL::Deformable_surface;

namespace {
// reads the package's parameter and one of CGAL's from the same pack
template <class NP>
std::pair<std::size_t, unsigned> read(const NP& np)
{
  using DS::parameters::choose_parameter;
  using DS::parameters::get_parameter;
  return {choose_parameter(get_parameter(np, DS::internal_np::number_of_neighbors), std::size_t(5)),
          choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1u)};
}
} // namespace

TEST_CASE("the package's named parameters mix with CGAL's", "[named_parameters]")
{
  CHECK(read(DS::parameters::default_values()) == std::make_pair(std::size_t(5), 1u));
  CHECK(read(DS::parameters::number_of_neighbors(std::size_t(9))) == std::make_pair(std::size_t(9), 1u));
  // CGAL's parameters chained after ours
  CHECK(read(DS::parameters::number_of_neighbors(std::size_t(7)).number_of_iterations(3u)) ==
        std::make_pair(std::size_t(7), 3u));
  // ours appended to a pack of CGAL's
  CHECK(read(DS::parameters::number_of_neighbors(std::size_t(8), CGAL::parameters::number_of_iterations(4u))) ==
        std::make_pair(std::size_t(8), 4u));
  CHECK(read(CGAL::parameters::number_of_iterations(2u)) == std::make_pair(std::size_t(5), 2u));
}
