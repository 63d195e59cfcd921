#include "radiant/import/pbrt/camera.h"

#include <cmath>
#include <stdexcept>

namespace radiant {

float pbrt_vertical_fov(double fov_degrees, int width, int height) {
  const double half = fov_degrees * (3.14159265358979323846 / 360);
  if (width >= height) return static_cast<float>(2 * half);  // the shorter side is vertical
  // The fov spans the width; the height is longer by height / width in tangent.
  return static_cast<float>(2 * std::atan(std::tan(half) * double(height) / double(width)));
}

PbrtCameraMapping pbrt_camera(const Transform& camera_from_world, double fov_degrees, int width, int height) {
  const Transform world_from_camera = camera_from_world.inverse();
  const Vec3 position = world_from_camera.point({0, 0, 0});
  const Vec3 right = world_from_camera.vector({1, 0, 0});
  const Vec3 up = world_from_camera.vector({0, 1, 0});
  const Vec3 forward = world_from_camera.vector({0, 0, 1});
  const bool usable = is_finite(position) && is_finite(right) && is_finite(up) && is_finite(forward) &&
                      length_squared(right) > 0 && length_squared(up) > 0 && length_squared(forward) > 0 &&
                      length_squared(cross(normalize(forward), normalize(up))) > 1e-10f;
  if (!usable) throw std::invalid_argument("the camera transform has no usable view direction");

  PbrtCameraMapping out;
  out.camera.position = position;
  out.camera.look_at = position + normalize(forward);
  out.camera.up = normalize(up);
  out.camera.vfov = pbrt_vertical_fov(fov_degrees, width, height);
  if (!camera_from_world.swaps_handedness()) {
    // Reflection through the plane through `position` with normal n: p - 2 ((p - position).n) n.
    const Vec3 n = normalize(right);
    Mat4 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m.m[i][j] = (i == j ? 1.0f : 0.0f) - 2 * n[i] * n[j];
      m.m[i][3] = 2 * dot(position, n) * n[i];
    }
    out.mirror = Transform(m, m);  // a reflection is its own inverse
  }
  return out;
}

}  // namespace radiant
