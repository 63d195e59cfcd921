#pragma once

#include <cmath>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"

namespace radiant {

// What a light sends towards a receiving point.
// For delta lights (point, distant) `value` is the irradiance on a surface normal to wi
// (I / r^2, or E_perp) and pdf is 1; for lights with extent it is the incident radiance
// and pdf is the solid-angle density of wi. Either way the reflected radiance estimate is
// f(wo, wi) * value * |cos theta_i| / pdf.
struct LightSample {
  Rgb value;
  Vec3 wi;            // unit direction from the receiver towards the light
  float distance = 0; // to the sampled point on the light; infinity for distant lights
  float pdf = 0;
  bool is_delta = false;
  bool valid() const { return pdf > 0; }
};

// What a point source at `position` sends to `receiver`: irradiance normal to wi of
// I profile(w) / r^2, w the unit direction from the light to the receiver.
template <class Profile>
LightSample point_source_sample(Vec3 position, Rgb intensity, Vec3 receiver, Profile&& profile) {
  const Vec3 d = position - receiver;
  const float r2 = length_squared(d);
  if (r2 == 0) return {};
  const float r = std::sqrt(r2);
  const Vec3 wi = d / r;
  return {intensity * (profile(-wi) / r2), wi, r, 1, true};
}

}  // namespace radiant
