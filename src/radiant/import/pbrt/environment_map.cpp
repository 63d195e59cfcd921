#include "radiant/import/pbrt/environment_map.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace radiant {

Vec2 equal_area_square_of(Vec3 d) {
  const float x = std::abs(d.x), y = std::abs(d.y), z = std::abs(d.z);
  const float r = std::sqrt(std::max(0.0f, 1 - z));  // the distance from the square's centre
  const float a = std::max(x, y), b = std::min(x, y);
  float phi = a == 0 ? 0 : std::atan(b / a) * (2 / kPi);  // the angle in the octant, in [0, 1]
  if (x < y) phi = 1 - phi;
  float v = phi * r, u = r - v;
  if (d.z < 0) {  // the lower hemisphere folds out over the corners
    std::swap(u, v);
    u = 1 - u;
    v = 1 - v;
  }
  u = std::copysign(u, d.x);
  v = std::copysign(v, d.y);
  return {0.5f * (u + 1), 0.5f * (v + 1)};
}

Vec3 equal_area_direction_of(Vec2 uv) {
  const float u = 2 * uv.x - 1, v = 2 * uv.y - 1, up = std::abs(u), vp = std::abs(v);
  const float signed_distance = 1 - (up + vp), d = std::abs(signed_distance), r = 1 - d;
  const float phi = (r == 0 ? 1 : (vp - up) / r + 1) * kPi / 4;
  const float z = std::copysign(1 - r * r, signed_distance);
  const float cos_phi = std::copysign(std::cos(phi), u), sin_phi = std::copysign(std::sin(phi), v);
  const float s = r * std::sqrt(std::max(0.0f, 2 - r * r));
  return {cos_phi * s, sin_phi * s, z};
}

namespace {

// Bilinear between texel centres; beyond the border, the equal-area square's own wrap:
// across an edge the square continues mirrored (pbrt's octahedral wrap), approximated here by
// clamping, which differs only within half a texel of the edges.
Rgb bilinear(const Film& f, Vec2 uv) {
  const float x = uv.x * float(f.width()) - 0.5f, y = uv.y * float(f.height()) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto at = [&](int i, int j) { return f.at(std::clamp(i, 0, f.width() - 1), std::clamp(j, 0, f.height() - 1)); };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) + (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

}  // namespace

Vec2 pbrt_v3_lat_long_of(Vec3 d) {
  float phi = std::atan2(d.y, d.x);
  if (phi < 0) phi += 2 * kPi;
  return {phi / (2 * kPi), std::acos(std::clamp(d.z, -1.0f, 1.0f)) / kPi};
}

namespace {

// Bilinear in a latitude-longitude map: u wraps around, v clamps at the poles.
Rgb wrapped_bilinear(const Film& f, Vec2 uv) {
  const float x = uv.x * float(f.width()) - 0.5f, y = uv.y * float(f.height()) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto at = [&](int i, int j) {
    const int w = f.width();
    return f.at(((i % w) + w) % w, std::clamp(j, 0, f.height() - 1));
  };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) + (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

// Radiant's latitude-longitude map (environment_light.h), h rows, each pixel `look_up` of
// its centre's direction in the light's frame.
template <class LookUp>
Film resampled(int h, const Transform& light_from_world, LookUp&& look_up) {
  const int w = 2 * h;
  Film out(w, h);
  tbb::parallel_for(0, h, [&](int j) {
    for (int i = 0; i < w; ++i) {
      // environment_light.h: t = pi v, p = 2 pi (u - 1/2), w = (sin t sin p, cos t, -sin t cos p).
      const float t = kPi * (float(j) + 0.5f) / float(h), p = 2 * kPi * ((float(i) + 0.5f) / float(w) - 0.5f);
      const Vec3 world{std::sin(t) * std::sin(p), std::cos(t), -std::sin(t) * std::cos(p)};
      out.at(i, j) = look_up(normalize(light_from_world.vector(world)));
    }
  });
  return out;
}

}  // namespace

Film lat_long_from_pbrt_v3(const Film& map, const Transform& light_from_world) {
  return resampled(std::max(64, map.height()), light_from_world,
                   [&](Vec3 local) { return wrapped_bilinear(map, pbrt_v3_lat_long_of(local)); });
}

Film lat_long_from_equal_area(const Film& square, const Transform& light_from_world) {
  return resampled(std::max(1, square.height()), light_from_world,
                   [&](Vec3 local) { return bilinear(square, equal_area_square_of(local)); });
}

}  // namespace radiant
