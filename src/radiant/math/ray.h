#pragma once

#include <limits>

#include "radiant/math/vec.h"

namespace radiant {

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit
  float t_max = std::numeric_limits<float>::infinity();
  Vec3 at(float t) const { return origin + direction * t; }
};

}  // namespace radiant
