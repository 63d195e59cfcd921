#include "radiant/scene/camera.h"

#include <cmath>

#include "radiant/scene/camera_rays.h"

namespace radiant {

namespace {

// OpenGL-style orthographic projection to clip space (w = 1): view x in [-half_w, half_w] and
// y in [-half_h, half_h] to [-1, 1], view depth [near, far] linearly to z_ndc [-1, 1].
Mat4 orthographic_projection(float half_w, float half_h, float near, float far) {
  Mat4 p;
  p.m[0][0] = 1 / half_w;
  p.m[1][1] = 1 / half_h;
  p.m[2][2] = -2 / (far - near);
  p.m[2][3] = -(far + near) / (far - near);
  p.m[3][3] = 1;
  return p;
}

}  // namespace

Mat4 Camera::view_projection(float aspect, float far_bound) const {
  if (!orthographic()) return perspective(vfov, aspect, near, far) * world_to_camera().matrix();
  const float depth = std::isfinite(far) ? far : far_bound;
  const float far_plane = std::isfinite(depth) && depth > near ? depth : near + 1;
  return orthographic_projection(ortho_height / 2 * aspect, ortho_height / 2, near, far_plane) * world_to_camera().matrix();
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
