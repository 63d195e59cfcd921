#include "radiant/material/surface_detail.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

float channel_mean(Rgb c) { return (c.r + c.g + c.b) / 3; }

Vec3 normalized_or(Vec3 v, Vec3 fallback) {
  const float len = length(v);
  return len > 0 && std::isfinite(len) ? v * (1 / len) : fallback;
}

// The bump map's finite-difference step along one uv axis: half the footprint's extent on it
// (pbrt's choice), or a fixed small step for point lookups.
float difference_step(float major, float minor) {
  const float step = 0.5f * (std::abs(major) + std::abs(minor));
  return step > 0 ? step : 0.0005f;
}

}  // namespace

Vec3 normal_mapped(Vec3 ns, const UvTangents& tangents, Rgb colour, bool bitangent_from_uv) {
  const Vec3 t = normalized_or(tangents.dpdu - ns * dot(ns, tangents.dpdu), Vec3(0, 0, 0));
  if (t == Vec3(0, 0, 0)) return ns;
  Vec3 b = cross(ns, t);
  if (bitangent_from_uv && dot(b, tangents.dpdv) < 0) b = -b;
  const Vec3 local{2 * colour.r - 1, 2 * colour.g - 1, 2 * colour.b - 1};
  if (local.x == 0 && local.y == 0 && local.z > 0) return ns;  // exactly, not renormalised
  return normalized_or(t * local.x + b * local.y + ns * local.z, ns);
}

Vec3 bumped(Vec3 ns, const UvTangents& tangents, float dhdu, float dhdv) {
  const Vec3 du = tangents.dpdu + ns * dhdu, dv = tangents.dpdv + ns * dhdv;
  const Vec3 n = normalized_or(cross(du, dv), ns);
  return dot(n, ns) < 0 ? -n : n;
}

Vec3 detail_normal(const Material& m, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint,
                   Vec3 ns, const UvTangents& tangents) {
  const TextureSlots& s = m.maps;
  if (s.normal >= 0)
    ns = normal_mapped(ns, tangents, eval_texture(textures[std::size_t(s.normal)], uv, footprint), s.bitangent_from_uv);
  if (s.bump >= 0) {
    const Texture& height = textures[std::size_t(s.bump)];
    const float du = difference_step(footprint.major.x, footprint.minor.x);
    const float dv = difference_step(footprint.major.y, footprint.minor.y);
    const float h = channel_mean(eval_texture(height, uv, footprint));
    const float hu = channel_mean(eval_texture(height, {uv.x + du, uv.y}, footprint));
    const float hv = channel_mean(eval_texture(height, {uv.x, uv.y + dv}, footprint));
    ns = bumped(ns, tangents, s.bump_scale * (hu - h) / du, s.bump_scale * (hv - h) / dv);
  }
  return ns;
}

Vec3 keep_reflection_above(Vec3 ns, Vec3 ng, Vec3 wo) {
  if (dot(wo, ng) < 0) return -keep_reflection_above(-ns, -ng, wo);
  const float cos_g = dot(wo, ng);
  if (!(cos_g > 0)) return ns;
  const float threshold = std::min(0.01f, 0.9f * cos_g);
  auto valid = [&](Vec3 n) { return dot(wo, n) > 0 && dot(reflect(wo, n), ng) >= threshold; };
  if (valid(ns)) return ns;
  // ng itself is valid (its mirror direction rises as high as wo): bisect between the two,
  // keeping the end that is valid.
  float bad = 0, good = 1;
  for (int i = 0; i < 16; ++i) {
    const float mid = (bad + good) / 2;
    (valid(normalized_or(lerp(mid, ns, ng), ng)) ? good : bad) = mid;
  }
  return normalized_or(lerp(good, ns, ng), ng);
}

}  // namespace radiant
