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
  // Along m(t) = ns + t (ng - ns) the mirror direction's height over the surface is
  // 2 (wo.m)(m.ng) / |m|^2 - cos_g, so the boundary of the valid normals is the root of the
  // quadratic g(t) = 2 (wo.m)(m.ng) - (cos_g + threshold) |m|^2. g(0) < 0 (ns is not valid),
  // g(1) = cos_g - threshold > 0 (ng is), so one root lies between, beyond the one of wo.m
  // (g is negative there): the least turn that makes ns valid.
  const Vec3 d = ng - ns;
  const float a0 = dot(wo, ns), a1 = dot(wo, d), b0 = dot(ns, ng), b1 = dot(d, ng);
  const float k = cos_g + threshold;
  const float q2 = 2 * a1 * b1 - k * dot(d, d), q1 = 2 * (a0 * b1 + a1 * b0) - 2 * k * dot(ns, d),
              q0 = 2 * a0 * b0 - k * dot(ns, ns);
  float t = -1;
  if (std::abs(q2) < 1e-6f * (std::abs(q1) + std::abs(q0))) {
    if (q1 != 0) t = -q0 / q1;
  } else {
    const float s = std::sqrt(std::max(0.0f, q1 * q1 - 4 * q2 * q0));
    const float q = -0.5f * (q1 + std::copysign(s, q1));
    const float r1 = q / q2, r2 = q != 0 ? q0 / q : -1;
    t = (r1 >= 0 && r1 <= 1) ? r1 : r2;
  }
  // A hair past the root, so that rounding leaves it valid.
  if (t >= 0 && t <= 1) {
    const float past = std::min(1.0f, t + 1e-5f);
    const Vec3 n = normalized_or(lerp(past, ns, ng), ng);
    if (valid(n)) return n;
  }
  // Rounding defeated the closed form (nearly parallel normals): bisect, keeping the valid end.
  float bad = 0, good = 1;
  for (int i = 0; i < 24; ++i) {
    const float mid = (bad + good) / 2;
    (valid(normalized_or(lerp(mid, ns, ng), ng)) ? good : bad) = mid;
  }
  return normalized_or(lerp(good, ns, ng), ng);
}

}  // namespace radiant
