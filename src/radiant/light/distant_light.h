#pragma once
// A source "at infinity": parallel light from one direction with irradiance E_perp on a
// surface facing it; E = E_perp cos(theta). Only the direction matters, not the position.

#include <limits>

#include "radiant/light/light_sample.h"
#include "radiant/geometry/scene_bounds.h"

namespace radiant {

struct DistantLight {
  Vec3 direction{0, -1, 0};  // unit; the direction the light travels
  Rgb irradiance{1};         // E_perp, W/m^2 per channel
  SceneBounds bounds;        // set at scene load; only power() uses it

  DistantLight() = default;
  // Bounds are usually filled in later (fit_lights_to_scene), so they may be left out.
  DistantLight(Vec3 direction_, Rgb irradiance_, SceneBounds bounds_ = {})
      : direction(direction_), irradiance(irradiance_), bounds(bounds_) {}

  LightSample sample_li(Vec3 /*receiver*/, Vec3 /*receiver_normal*/ = {}, Vec2 /*u*/ = {}) const {
    return {irradiance, -direction, std::numeric_limits<float>::infinity(), 1, true};
  }
  // The flux through the scene's bounding disk: E_perp pi r^2.
  Rgb power() const { return irradiance * bounds.cross_section(); }
  bool is_delta() const { return true; }
};

}  // namespace radiant
