#pragma once
// The pinhole camera, defined once for every renderer: the rasterizer takes its
// view-projection matrix, the ray tracer its primary rays, and both meet pixel for pixel.

#include <limits>

#include "radiant/math/transform.h"

namespace radiant {

struct Camera {
  Vec3 position{0, 0, 5};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  float vfov = radians(40);  // vertical field of view, radians
  float near = 0.01f;        // view-space clipping distances
  float far = std::numeric_limits<float>::infinity();

  Transform world_to_camera() const { return Transform::look_at(position, look_at, up); }
  // Clip-space transform for an image of the given aspect (width / height).
  Mat4 view_projection(float aspect) const;

  // Continuous raster coordinates (pixel (0,0) top-left, centres at +0.5) of a world point
  // in front of the camera; the point must be in front (view z < 0).
  Vec2 project_to_raster(Vec3 world, int width, int height) const;
  // Unit world-space direction of the ray through continuous raster position (px, py).
  Vec3 ray_direction(float px, float py, int width, int height) const;
};

}  // namespace radiant
