#pragma once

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

}  // namespace radiant
