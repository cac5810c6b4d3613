// Copyright (c) 2026 DeformableSurface contributors.
// Private helper: a loop over [0, n) that runs in parallel under CGAL::Parallel_tag with TBB.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_PARALLEL_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_PARALLEL_H

#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Deformable_surface {
namespace internal {

template <class ConcurrencyTag>
constexpr bool is_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  return false;
#endif
}

/// Calls `f(i)` for every `i` in `[0, n)`; in parallel (TBB) when `ConcurrencyTag` is
/// `CGAL::Parallel_tag` and TBB is linked. `f` must not depend on the order of the calls.
template <class ConcurrencyTag, class Function>
void parallel_for(std::size_t n, const Function& f, std::size_t grain = 16)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(is_parallel<ConcurrencyTag>()) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i)
        f(i);
    });
    return;
  }
#endif
  (void)grain;
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
