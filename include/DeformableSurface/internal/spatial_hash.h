// Copyright (c) 2026 DeformableSurface contributors.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_SPATIAL_HASH_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_SPATIAL_HASH_H

// A uniform grid over moving elements, rebuilt in linear time by a counting sort into hashed
// buckets: the collision detection of the fronts rebuilds it once per step, which is cheaper than
// updating a tree as vertices move.

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstdint>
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
    bucketed_up_to_date_ = false;
  }

  template <class Point>
  void insert(const Point& p, const Id& id)
  {
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    entries_.push_back(Entry{key(coord(x), coord(y), coord(z)), id, x, y, z});
    bucketed_up_to_date_ = false;
  }

  std::size_t size() const { return entries_.size(); }

  // Sorts the elements into their cells now, so that queries from several threads only read.
  void prepare() const
  {
    if(!bucketed_up_to_date_)
      bucket();
  }

  // Calls `f(id, squared_distance)` for every element within distance `r` of `q` (the first query
  // after an insertion sorts the elements into their cells: not from several threads at once).
  template <class Point, class Function>
  void for_each_near(const Point& q, double r, const Function& f) const
  {
    if(!bucketed_up_to_date_)
      bucket();
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y()), z = CGAL::to_double(q.z());
    const double r2 = r * r;
    for(std::int64_t i = coord(x - r); i <= coord(x + r); ++i)
      for(std::int64_t j = coord(y - r); j <= coord(y + r); ++j)
        for(std::int64_t k = coord(z - r); k <= coord(z + r); ++k) {
          const std::uint64_t c = key(i, j, k);
          const std::size_t b = slot(c);
          for(std::size_t e = start_[b]; e < start_[b + 1]; ++e) {
            const Entry& it = bucketed_[e];
            if(it.key != c) // another cell of the same bucket
              continue;
            const double dx = it.x - x, dy = it.y - y, dz = it.z - z;
            const double d2 = dx * dx + dy * dy + dz * dz;
            if(d2 <= r2)
              f(it.id, d2);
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

  std::size_t slot(std::uint64_t c) const { return static_cast<std::size_t>((c * 0x9E3779B97F4A7C15ull) >> shift_); }

  // a counting sort of the entries by hashed cell (linear time: the grid is rebuilt every step)
  void bucket() const
  {
    shift_ = 63;
    std::size_t buckets = 2;
    while(buckets < 2 * entries_.size()) {
      buckets *= 2;
      --shift_;
    }
    start_.assign(buckets + 1, 0);
    for(const Entry& e : entries_)
      ++start_[slot(e.key) + 1];
    for(std::size_t b = 0; b < buckets; ++b)
      start_[b + 1] += start_[b];
    bucketed_.resize(entries_.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for(const Entry& e : entries_)
      bucketed_[fill_[slot(e.key)]++] = e;
    bucketed_up_to_date_ = true;
  }

  double cell_ = 1;
  std::vector<Entry> entries_;
  // the cells, sorted on demand by the first query after an insertion
  mutable std::vector<Entry> bucketed_;
  mutable std::vector<std::size_t> start_ = std::vector<std::size_t>(3, 0), fill_; // (fill_: kept to reuse its storage)
  mutable int shift_ = 63;
  mutable bool bucketed_up_to_date_ = true;
};

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
