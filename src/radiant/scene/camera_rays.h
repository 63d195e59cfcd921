#pragma once
// Primary rays of the shared camera, with its frame computed once per render rather than per
// ray (Camera::ray_direction is this, for one ray), so ray-traced and rasterized images line
// up pixel for pixel.

#include <cmath>

#include "radiant/math/ray.h"
#include "radiant/math/sampling.h"
#include "radiant/scene/camera.h"

namespace radiant {

class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height)
      : origin_(camera.position), width_(float(width)), height_(float(height)), orthographic_(camera.orthographic()),
        lens_radius_(camera.lens_radius), focus_(camera.focal_plane_distance()) {
    const Transform to_world = camera.world_to_camera().inverse();
    // Half the view's height: at unit distance for a perspective view, in scene units for an
    // orthographic one.
    const float half = orthographic_ ? camera.ortho_height / 2 : std::tan(camera.vfov / 2);
    right_ = to_world.vector({1, 0, 0}) * (half * width_ / height_);
    up_ = to_world.vector({0, 1, 0}) * half;
    forward_ = to_world.vector({0, 0, -1});
    unit_right_ = normalize(right_);
    unit_up_ = normalize(up_);
  }

  bool has_lens() const { return lens_radius_ > 0; }

  // The ray through continuous raster position (px, py); (0, 0) is the top-left corner. With a
  // lens, the ray through its centre.
  Ray ray(float px, float py) const {
    const float cx = 2 * px / width_ - 1, cy = 1 - 2 * py / height_;
    if (orthographic_) return {origin_ + right_ * cx + up_ * cy, forward_};
    return {origin_, normalize(forward_ + right_ * cx + up_ * cy)};
  }

  // The ray through (px, py) from the lens point that `lens` (in [0,1)^2) picks uniformly on
  // the lens disk: every such ray meets the pinhole ray on the plane in focus.
  Ray ray(float px, float py, Vec2 lens) const {
    const Ray pinhole = ray(px, py);
    if (!has_lens()) return pinhole;
    const Vec3 focus = pinhole.origin + pinhole.direction * (focus_ / dot(pinhole.direction, forward_));
    const Vec2 d = sample_concentric_disk(lens) * lens_radius_;
    const Vec3 start = pinhole.origin + unit_right_ * d.x + unit_up_ * d.y;
    return {start, normalize(focus - start)};
  }

 private:
  Vec3 origin_, right_, up_, forward_, unit_right_, unit_up_;
  float width_, height_;
  bool orthographic_;
  float lens_radius_, focus_;
};

}  // namespace radiant
