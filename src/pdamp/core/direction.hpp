#pragma once
// Unit vectors from user input, safe for any finite components.
//   u = s / |s|,  s = a 2^-e,  e the binary exponent of max(|a_x|, |a_y|, |a_z|)
// Scaling by a power of two is exact, so |s|^2 lies in [0.25, 3) and neither overflows (a =
// [1e200, 0, 1e200]) nor underflows (a = [5e-324, 0, 0]); where |a|^2 is representable the result
// is bitwise that of normalized(a) (the scale cancels exactly).
#include <algorithm>
#include <cmath>

#include "pdamp/core/vec3.hpp"

namespace pdamp {

// The unit vector along `a`; the zero vector for a zero or non-finite `a`.
inline Vec3 unit_direction(const Vec3& a) {
  const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  if (!(m > 0.0) || !std::isfinite(m)) return Vec3{};
  int e = 0;
  (void)std::frexp(m, &e);
  const Vec3 s{std::ldexp(a.x, -e), std::ldexp(a.y, -e), std::ldexp(a.z, -e)};
  return s / norm(s);
}

}  // namespace pdamp
