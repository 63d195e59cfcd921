#pragma once
// A source "at infinity": parallel light from one direction with irradiance E_perp on a
// surface facing it; E = E_perp cos(theta). Only the direction matters, not the position.

#include <limits>

#include "radiant/light/light_sample.h"

namespace radiant {

struct DistantLight {
  Vec3 direction{0, -1, 0};  // unit; the direction the light travels
  Rgb irradiance{1};         // E_perp, W/m^2 per channel

  LightSample sample_li(Vec3 /*receiver*/) const {
    return {irradiance, -direction, std::numeric_limits<float>::infinity(), 1, true};
  }
};

}  // namespace radiant
