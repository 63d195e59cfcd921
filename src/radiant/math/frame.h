#pragma once
// Orthonormal frame around a unit normal: the local shading frame of the BSDFs (z = normal).

#include "radiant/math/vec.h"

namespace radiant {

struct Frame {
  Vec3 s, t, n;

  // Branchless construction (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
  static Frame from_normal(Vec3 n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return {Vec3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x), Vec3(b, sign + n.y * n.y * a, -n.y), n};
  }
  Vec3 to_local(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3 to_world(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace radiant
