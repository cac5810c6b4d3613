// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_SPATIAL_HASH_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_SPATIAL_HASH_H

// A uniform grid over moving elements, rebuilt in O(n log n) by one sort: the collision detection
// of the fronts rebuilds it once per step, which is cheaper than updating a tree as vertices move.

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

template <class Id>
class Spatial_hash_3
{
public:
  // Forgets every element; `cell` is the side of a grid cell (positive).
  void clear(double cell)
  {
    cell_ = cell;
    entries_.clear();
    cells_.clear();
    sorted_ = true;
  }

  template <class Point>
  void insert(const Point& p, const Id& id)
  {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    entries_.push_back(Entry{key(coord(x), coord(y), coord(z)), id, x, y, z});
    sorted_ = false;
  }

  std::size_t size() const { return entries_.size(); }

  // Calls `f(id, squared_distance)` for every element within distance `r` of `q`.
  template <class Point, class Function>
  void for_each_near(const Point& q, double r, const Function& f)
  {
    if(!sorted_) {
      std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
      // the range of each occupied cell: one hash look-up per cell visited by a query
      cells_.clear();
      cells_.reserve(entries_.size());
      for(std::size_t i = 0; i < entries_.size();) {
        std::size_t j = i;
        while(j < entries_.size() && entries_[j].key == entries_[i].key)
          ++j;
        cells_.emplace(entries_[i].key, std::make_pair(i, j));
        i = j;
      }
      sorted_ = true;
    }
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y()), z = CGAL::to_double(q.z());
    const double r2 = r * r;
    for(std::int64_t i = coord(x - r); i <= coord(x + r); ++i)
      for(std::int64_t j = coord(y - r); j <= coord(y + r); ++j)
        for(std::int64_t k = coord(z - r); k <= coord(z + r); ++k) {
          const auto cell = cells_.find(key(i, j, k));
          if(cell == cells_.end())
            continue;
          for(auto it = entries_.begin() + cell->second.first, end = entries_.begin() + cell->second.second; it != end; ++it) {
            const double dx = it->x - x, dy = it->y - y, dz = it->z - z;
            const double d2 = dx * dx + dy * dy + dz * dz;
            if(d2 <= r2)
              f(it->id, d2);
          }
        }
  }

private:
  struct Entry
  {
    std::uint64_t key;
    Id id;
    double x, y, z;
  };
  std::int64_t coord(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return ((std::uint64_t(i) & m) << 42) | ((std::uint64_t(j) & m) << 21) | (std::uint64_t(k) & m);
  }

  double cell_ = 1;
  std::vector<Entry> entries_;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t> > cells_;
  bool sorted_ = true;
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
