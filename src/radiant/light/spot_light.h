#pragma once
// A point source that shines into a cone: intensity I (W/sr) inside the inner half-angle,
// easing to zero at the outer half-angle along a smoothstep in cos(angle), so the edge of
// the pool of light is soft and has no kink.

#include <algorithm>
#include <cmath>

#include "radiant/light/light_pattern.h"
#include "radiant/light/light_sample.h"

namespace radiant {

struct SpotLight {
  Vec3 position;
  Vec3 direction{0, -1, 0};  // unit; the cone's axis, the way the light shines
  Rgb intensity;             // W/sr per channel, on the axis
  float cos_inner = 1;       // full intensity inside this cone (cosine of the half-angle)
  float cos_outer = 0;       // zero outside this one; cos_outer < cos_inner
  LightPattern pattern = {};  // an image it casts, if any

  // 1 inside the inner cone, 0 outside the outer one, a smoothstep in cos(angle) between.
  float falloff(Vec3 w_from_light) const {
    const float c = dot(direction, w_from_light);
    if (c >= cos_inner) return 1;
    if (c <= cos_outer) return 0;
    const float t = (c - cos_outer) / (cos_inner - cos_outer);
    return t * t * (3 - 2 * t);
  }

  LightSample sample_li(Vec3 receiver, Vec3 /*receiver_normal*/ = {}, Vec2 /*u*/ = {}) const {
    if (!pattern) return point_source_sample(position, intensity, receiver, [&](Vec3 w) { return falloff(w); });
    return point_source_sample(position, intensity, receiver, [&](Vec3 w) {
      const float f = falloff(w);
      return f > 0 ? pattern.at(w, direction) * f : Rgb(0);
    });
  }

  // 2 pi I times the integral of the falloff over cos: 1 - cos_inner for the full cone,
  // plus half the smoothstep band (a smoothstep averages 1/2 over its interval). With a
  // pattern: a projector's from its image (light_pattern.h); a spot's scaled by the image's
  // mean (exact for a constant one; power only weighs lights against each other).
  Rgb power() const {
    if (pattern && pattern.dark_outside && cos_inner <= -1) return intensity * pattern.projected_power_factor();
    const Rgb cone = intensity * (2 * kPi * ((1 - cos_inner) + 0.5f * (cos_inner - cos_outer)));
    return pattern ? cone * texture_mean(*pattern.image) : cone;
  }
  bool is_delta() const { return true; }
};

}  // namespace radiant
