// Copyright (c) 2026 DeformableSurface contributors.
// Private helpers: argument checks that throw with a message naming the parameter.
#ifndef CGAL_DEFORMABLE_SURFACE_INTERNAL_CHECKS_H
#define CGAL_DEFORMABLE_SURFACE_INTERNAL_CHECKS_H

#include <CGAL/number_utils.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Deformable_surface {
namespace internal {

/// Throws `std::invalid_argument("<where>: <what>")`.
[[noreturn]] inline void throw_invalid_argument(const std::string& where, const std::string& what)
{
  throw std::invalid_argument(where + ": " + what);
}

template <class FT>
bool is_finite_number(const FT& x)
{
  return std::isfinite(CGAL::to_double(x));
}

template <class Point>
bool is_finite_point_3(const Point& p)
{
  return is_finite_number(p.x()) && is_finite_number(p.y()) && is_finite_number(p.z());
}

/// Throws unless `x` is finite and `x > 0`.
template <class FT>
void check_positive(const FT& x, const char* where, const char* name)
{
  if(!(is_finite_number(x) && CGAL::to_double(x) > 0)) {
    std::ostringstream os;
    os << "parameter '" << name << "' must be a positive finite number (got " << CGAL::to_double(x) << ")";
    throw_invalid_argument(where, os.str());
  }
}

/// Throws unless `x` is finite and `x >= 0`.
template <class FT>
void check_non_negative(const FT& x, const char* where, const char* name)
{
  if(!(is_finite_number(x) && CGAL::to_double(x) >= 0)) {
    std::ostringstream os;
    os << "parameter '" << name << "' must be a non-negative finite number (got " << CGAL::to_double(x) << ")";
    throw_invalid_argument(where, os.str());
  }
}

} // namespace internal
} // namespace Deformable_surface
} // namespace CGAL

#endif
