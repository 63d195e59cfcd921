#pragma once
// The sky: a hemisphere of radiance at infinity above the horizon (the plane through the
// receiver normal to `up`); nothing arrives from below it. Two models:
//   uniform:  L(theta) = L_z
//   overcast: L(theta) = L_z (1 + 2 cos theta) / 3   (the CIE standard overcast sky: the
//             zenith is three times as bright as the horizon)
// theta measured from `up`. Directions are sampled cosine-weighted about the receiver's
// normal, which makes the irradiance of a horizontal surface under the uniform sky exact
// with a single sample.

#include <limits>
#include <vector>

#include "radiant/light/distant_light.h"
#include "radiant/light/light_sample.h"
#include "radiant/geometry/scene_bounds.h"

namespace radiant {

enum class SkyModel { kUniform, kOvercast };

struct SkyLight {
  Rgb zenith_radiance{1};  // L_z, W sr^-1 m^-2 per channel
  SkyModel model = SkyModel::kUniform;
  Vec3 up{0, 1, 0};        // unit
  SceneBounds bounds;      // set at scene load; only power() uses it

  // Radiance arriving from world direction w (pointing away from the receiver, into the sky).
  Rgb le(Vec3 w) const {
    const float c = dot(w, up);
    if (c <= 0) return Rgb(0);
    return model == SkyModel::kUniform ? zenith_radiance : zenith_radiance * ((1 + 2 * c) / 3);
  }

  // Cosine-weighted about receiver_normal (about `up` if that is the zero vector). Directions
  // below the horizon come back with black value and their true pdf.
  LightSample sample_li(Vec3 receiver, Vec3 receiver_normal, Vec2 u) const;
  float pdf_li(Vec3 receiver, Vec3 receiver_normal, Vec3 wi) const;

  // pi r^2 times the radiance integrated over the sky's solid angle: 2 pi L_z (uniform),
  // 4 pi / 3 L_z (overcast).
  Rgb power() const;
  bool is_delta() const { return false; }

  // The sky as n distant sources (rasterizer): one per cell of equal solid angle, each with
  // the irradiance L(w) dw its cell sends.
  std::vector<DistantLight> as_distant_lights(int n) const;
};

}  // namespace radiant
