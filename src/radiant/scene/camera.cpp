#include "radiant/scene/camera.h"

#include <cmath>

namespace radiant {

Mat4 Camera::view_projection(float aspect) const {
  return perspective(vfov, aspect, near, far) * world_to_camera().matrix();
}

Vec2 Camera::project_to_raster(Vec3 world, int width, int height) const {
  const Vec4 clip = view_projection(float(width) / float(height)) * Vec4(world.x, world.y, world.z, 1);
  const float nx = clip.x / clip.w, ny = clip.y / clip.w;
  return {(nx + 1) * 0.5f * float(width), (1 - ny) * 0.5f * float(height)};
}

Vec3 Camera::ray_direction(float px, float py, int width, int height) const {
  const float tan_half = std::tan(vfov / 2);
  const float aspect = float(width) / float(height);
  const float cx = (2 * px / float(width) - 1) * tan_half * aspect;
  const float cy = (1 - 2 * py / float(height)) * tan_half;
  return normalize(world_to_camera().inverse().vector(Vec3(cx, cy, -1)));
}

}  // namespace radiant
