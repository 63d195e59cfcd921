#include "radiant/scene/camera.h"

#include "radiant/scene/camera_rays.h"

namespace radiant {

Mat4 Camera::view_projection(float aspect) const {
  return perspective(vfov, aspect, near, far) * world_to_camera().matrix();
}

Vec2 Camera::project_to_raster(Vec3 world, int width, int height) const {
  const Vec4 clip = view_projection(float(width) / float(height)) * Vec4(world.x, world.y, world.z, 1);
  const float nx = clip.x / clip.w, ny = clip.y / clip.w;
  return {(nx + 1) * 0.5f * float(width), (1 - ny) * 0.5f * float(height)};
}

// One ray generator for everything: the renderers use CameraRays directly, once per render.
Vec3 Camera::ray_direction(float px, float py, int width, int height) const {
  return CameraRays(*this, width, height).ray(px, py).direction;
}

}  // namespace radiant
