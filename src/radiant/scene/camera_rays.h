#pragma once
// Primary rays of the shared pinhole camera, with its frame computed once per render rather
// than per ray (Camera::ray_direction is this, for one ray), so ray-traced and rasterized
// images line up pixel for pixel.

#include <cmath>

#include "radiant/scene/camera.h"
#include "radiant/math/ray.h"

namespace radiant {

class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height)
      : origin_(camera.position), width_(float(width)), height_(float(height)) {
    const Transform to_world = camera.world_to_camera().inverse();
    const float tan_half = std::tan(camera.vfov / 2);
    right_ = to_world.vector({1, 0, 0}) * (tan_half * width_ / height_);
    up_ = to_world.vector({0, 1, 0}) * tan_half;
    forward_ = to_world.vector({0, 0, -1});
  }

  // The ray through continuous raster position (px, py); (0, 0) is the top-left corner.
  Ray ray(float px, float py) const {
    const float cx = 2 * px / width_ - 1, cy = 1 - 2 * py / height_;
    return {origin_, normalize(forward_ + right_ * cx + up_ * cy)};
  }

 private:
  Vec3 origin_, right_, up_, forward_;
  float width_, height_;
};

}  // namespace radiant
