#pragma once
// Warps from the unit square to directions, with their densities (solid-angle measure).

#include <algorithm>
#include <cmath>

#include "radiant/math/turns.h"
#include "radiant/math/vec.h"

namespace radiant {

// Uniform on the unit disk by Shirley and Chiu's concentric map, which keeps strata of the
// square compact on the disk (a lens sampled by a stratified sequence stays stratified);
// pdf = 1 / pi per unit area.
inline Vec2 sample_concentric_disk(Vec2 u) {
  const float a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return {0, 0};
  // Square rings to disk rings: r is the ring, the angle runs along the ring's side.
  const bool wide = std::abs(a) > std::abs(b);
  const float r = wide ? a : b;
  const float turns = wide ? 0.125f * (b / a) : 0.25f - 0.125f * (a / b);
  const SinCos phi = sincos_turns(turns);
  return {r * phi.cos, r * phi.sin};
}

// Cosine-weighted hemisphere around +z (Malley's method); pdf = cos(theta) / pi.
inline Vec3 sample_cosine_hemisphere(Vec2 u) {
  const float r = std::sqrt(u.x);
  const SinCos phi = sincos_turns(u.y);
  return {r * phi.cos, r * phi.sin, std::sqrt(std::max(0.0f, 1 - u.x))};
}
inline float cosine_hemisphere_pdf(float cos_theta) { return cos_theta > 0 ? cos_theta * kInvPi : 0; }

// Power-cosine lobe around +z: pdf = (n + 1) / (2 pi) cos^n(theta).
inline Vec3 sample_power_cosine(Vec2 u, float n) {
  const float cos_theta = std::pow(u.x, 1 / (n + 1));
  const float sin_theta = std::sqrt(std::max(0.0f, 1 - cos_theta * cos_theta));
  const SinCos phi = sincos_turns(u.y);
  return {sin_theta * phi.cos, sin_theta * phi.sin, cos_theta};
}
inline float power_cosine_pdf(float cos_theta, float n) {
  // cos_theta at most 1: a hair past it (rounding) to a huge power would overflow.
  return cos_theta > 0 ? (n + 1) * (0.5f * kInvPi) * std::pow(std::min(cos_theta, 1.0f), n) : 0;
}

// Power heuristic (beta = 2) for multiple importance sampling (Veach 1997): the weight of a
// sample drawn with density pdf_a when pdf_b could also have drawn it.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0 ? a / (a + b) : 0;
}

}  // namespace radiant
