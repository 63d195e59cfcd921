#pragma once

#include <cstdint>

#include "radiant/math/ray.h"

namespace radiant::trace {

// Where a ray met the scene: mesh and triangle, with the barycentric weights of vertices 1
// and 2 (vertex 0 has 1 - u - v), and the triangle's geometric normal as the traversal found
// it: (p1 - p0) x (p2 - p0) up to rounding, not unit length.
struct Hit {
  float t = 0;
  std::uint32_t mesh = 0, face = 0;
  float u = 0, v = 0;
  Vec3 ng;
};

}  // namespace radiant::trace
