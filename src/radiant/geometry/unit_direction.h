#pragma once
// Normalising directions read from files. normalize() divides by the length, whose square
// overflows float beyond about 1e19 and underflows below about 1e-19; a file may well say
// [1e20, 0, 0] or [0, 1e-30, 0] for a direction, so loaders use unit_direction() instead.

#include <algorithm>
#include <cmath>

#include "radiant/math/vec.h"

namespace radiant {

// v scaled to unit length, for any finite v but zero, or (0, 0, 0) for a zero or non-finite v,
// which the caller refuses.
inline Vec3 unit_direction(Vec3 v) {
  const float largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(largest > 0) || !std::isfinite(largest)) return {0, 0, 0};
  const Vec3 scaled = v / largest;  // the largest component is now +-1: squared length in [1, 3]
  return scaled / length(scaled);
}

// The unit normal of the triangle p0 p1 p2 (counter-clockwise front), even where the cross
// product of its edges would overflow or underflow; (0, 0, 0) if it has no area.
inline Vec3 unit_triangle_normal(Vec3 p0, Vec3 p1, Vec3 p2) {
  const Vec3 e1 = unit_direction(p1 - p0), e2 = unit_direction(p2 - p0);
  return unit_direction(cross(e1, e2));
}

}  // namespace radiant
