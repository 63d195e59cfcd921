#include "radiant/live/orbit.h"

#include <algorithm>
#include <cmath>

namespace radiant::live {
namespace {

// v turned by `angle` about the unit axis (Rodrigues).
Vec3 rotate(Vec3 v, Vec3 axis, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1 - c));
}

}  // namespace

Camera orbit(const Camera& camera, float yaw, float pitch) {
  Camera c = camera;
  const Vec3 up = normalize(camera.up);
  Vec3 offset = camera.position - camera.look_at;  // from the point to the eye
  const float distance = length(offset);
  if (!(distance > 0)) return c;
  offset = rotate(offset, up, yaw);
  // Keep the eye at least 1 degree from the up axis on either side.
  const float elevation = std::asin(std::clamp(dot(offset / distance, up), -1.0f, 1.0f));
  const float limit = radians(89.0f);
  const float turned = std::clamp(elevation + pitch, -limit, limit) - elevation;
  const Vec3 right = normalize(cross(up, offset));
  if (std::isfinite(right.x)) offset = rotate(offset, right, -turned);
  c.position = camera.look_at + offset;
  return c;
}

Camera dolly(const Camera& camera, float factor) {
  Camera c = camera;
  const Vec3 offset = camera.position - camera.look_at;
  const Vec3 moved = offset * std::max(1e-3f, 1 - factor);
  // Not nearer than floats can tell eye and point apart (the view would be undefined).
  const Vec3 p = camera.look_at;
  if (length(moved) < 1e-4f * (1 + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}))) return c;
  c.position = camera.look_at + moved;
  return c;
}

Camera pan(const Camera& camera, float right, float up) {
  Camera c = camera;
  const Vec3 forward = camera.look_at - camera.position;
  const float distance = length(forward);
  if (!(distance > 0)) return c;
  const Vec3 r = normalize(cross(forward, camera.up)), u = normalize(cross(r, forward));
  const Vec3 move = (r * right + u * up) * distance;
  c.position = camera.position + move;
  c.look_at = camera.look_at + move;
  return c;
}

}  // namespace radiant::live
