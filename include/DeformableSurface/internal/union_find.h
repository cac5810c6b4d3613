// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: a union-find over [0, n) with path halving.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_UNION_FIND_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_UNION_FIND_H

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
