#pragma once
// A deterministic estimate of the directional albedo, for models without a closed form:
// the mean of sample().value over a fixed low-discrepancy point set (Hammersley in u, the
// base-3 radical inverse in u_lobe). Importance sampling makes it accurate for sharp lobes
// too; being deterministic, the same material always gets the same ambient term.
// The last answer is memoised per thread: the rasterizer's ambient term asks the same
// question (this material, normal incidence) for every pixel of an object. A hit needs the
// model's bytes and wo to be identical, so it always returns what the estimate would.

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "radiant/material/bsdf.h"

namespace radiant {

inline float radical_inverse_base2(std::uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
  i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
  i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
  i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
  return static_cast<float>(i) * 0x1p-32f;
}

inline float radical_inverse_base3(std::uint32_t i) {
  float inv_base = 1.0f / 3, f = inv_base, r = 0;
  for (; i > 0; i /= 3, f *= inv_base) r += f * static_cast<float>(i % 3);
  return r;
}

inline constexpr int kAlbedoEstimateSamples = 256;

template <class Model>
Rgb estimate_albedo_uncached(const Model& model, Vec3 wo, int samples = kAlbedoEstimateSamples) {
  Rgb sum(0);
  for (int i = 0; i < samples; ++i) {
    const auto k = static_cast<std::uint32_t>(i);
    const Vec2 u{(static_cast<float>(i) + 0.5f) / static_cast<float>(samples), radical_inverse_base2(k)};
    const BsdfSample s = model.sample(wo, radical_inverse_base3(k), u);
    if (s.valid()) sum += s.value;
  }
  return sum / static_cast<float>(samples);
}

template <class Model>
Rgb estimate_albedo(const Model& model, Vec3 wo) {
  static_assert(std::is_trivially_copyable_v<Model>);
  struct Memo {
    Model model;
    Vec3 wo;
    Rgb value;
    bool valid = false;
  };
  thread_local Memo last{};
  if (last.valid && last.wo == wo && std::memcmp(&last.model, &model, sizeof(Model)) == 0) return last.value;
  const Rgb value = estimate_albedo_uncached(model, wo);
  std::memcpy(&last.model, &model, sizeof(Model));
  last.wo = wo;
  last.value = value;
  last.valid = true;
  return value;
}

}  // namespace radiant
