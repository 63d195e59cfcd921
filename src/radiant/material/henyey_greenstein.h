#pragma once
// The Henyey-Greenstein phase function of a scattering medium, written for propagation
// directions: w_in the direction light travels before the scattering event, w_out after it,
// cos theta = w_in . w_out, so g > 0 scatters forward and g = 0 is isotropic:
//   p(cos theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^(3/2))
// (pbrt-v4 writes the same function of the reversed incoming direction, hence its + 2g.)
// Sampled exactly by inverting its CDF in cos theta, so a sample's weight is 1.

#include <algorithm>
#include <cmath>

#include "radiant/math/frame.h"
#include "radiant/math/turns.h"
#include "radiant/math/vec.h"

namespace radiant {

struct HenyeyGreenstein {
  float g = 0;

  float pdf(Vec3 w_in, Vec3 w_out) const {
    const float d = 1 + g * g - 2 * g * dot(w_in, w_out);
    return (1 - g * g) / (4 * kPi * d * std::sqrt(std::max(d, 1e-12f)));
  }

  Vec3 sample(Vec3 w_in, Vec2 u) const {
    float cos_theta;
    if (std::abs(g) < 1e-3f) {
      cos_theta = 1 - 2 * u.x;
    } else {
      const float s = (1 - g * g) / (1 - g + 2 * g * u.x);
      cos_theta = (1 + g * g - s * s) / (2 * g);
    }
    cos_theta = std::clamp(cos_theta, -1.0f, 1.0f);
    const float sin_theta = std::sqrt(std::max(0.0f, 1 - cos_theta * cos_theta));
    const SinCos phi = sincos_turns(u.y);
    return Frame::from_normal(w_in).to_world({sin_theta * phi.cos, sin_theta * phi.sin, cos_theta});
  }
};

}  // namespace radiant
