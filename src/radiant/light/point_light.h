#pragma once
// A nearby point source of intensity I (W/sr): irradiance I cos(theta) / r^2.
// Optionally its intensity follows a cosine about an axis (I(w) = I max(0, axis.w), or
// |axis.w| when two-sided): the far field of a small flat emitter, which is how the
// rasterizer approximates area lights.

#include <cmath>
#include <optional>

#include "radiant/light/light_sample.h"

namespace radiant {

struct PointLight {
  Vec3 position;
  Rgb intensity;  // W/sr per channel, along the axis if there is one
  std::optional<Vec3> cosine_axis;  // unit; absent = isotropic
  bool two_sided = false;           // only with cosine_axis

  // A delta light: the receiver normal and u are not needed.
  LightSample sample_li(Vec3 receiver, Vec3 /*receiver_normal*/ = {}, Vec2 /*u*/ = {}) const {
    return point_source_sample(position, intensity, receiver, [&](Vec3 w) {
      if (!cosine_axis) return 1.0f;
      const float c = dot(*cosine_axis, w);  // cosine at the light, towards the receiver
      return two_sided ? std::abs(c) : std::max(0.0f, c);
    });
  }

  // Radiant flux: 4 pi I isotropic; pi I one-sided cosine, 2 pi I two-sided.
  Rgb power() const {
    if (!cosine_axis) return intensity * (4 * kPi);
    return intensity * (two_sided ? 2 * kPi : kPi);
  }
  bool is_delta() const { return true; }
};

}  // namespace radiant
