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
  // The frame whose x axis is `tangent` made orthogonal to n (Gram-Schmidt): anisotropic
  // BSDFs line their roughness up with it. Any frame where the tangent is (nearly) along n.
  static Frame from_normal_tangent(Vec3 n, Vec3 tangent) {
    const Vec3 s = tangent - n * dot(n, tangent);
    const float len2 = dot(s, s);
    if (!(len2 > 1e-12f * dot(tangent, tangent))) return from_normal(n);
    const Vec3 x = s * (1 / std::sqrt(len2));
    return {x, cross(n, x), n};
  }
  Vec3 to_local(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3 to_world(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace radiant
