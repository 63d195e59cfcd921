#pragma once
// Which material a composite (Material::parts) stands for at a surface point: one part, picked
// with its probability, for the ray tracer; every part with its weight, for the renderers that
// blend. Composites nest; a chain deeper than kMaxCompositeDepth (a cycle a loader let through)
// ends at the composite itself, whose default BSDF then shades.

#include <algorithm>
#include <vector>

#include "radiant/material/material.h"
#include "radiant/material/texture.h"

namespace radiant {

inline constexpr int kMaxCompositeDepth = 16;

// A blend's weight of part b at uv.
inline float blend_weight(const MaterialParts& p, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint) {
  if (p.weight_texture < 0) return std::clamp(p.weight, 0.0f, 1.0f);
  const Rgb t = eval_texture(textures[std::size_t(p.weight_texture)], uv, footprint);
  const float w = (t.r + t.g + t.b) / 3;
  return w > 0 ? std::min(w, 1.0f) : 0.0f;  // NaN -> 0
}

// The part a composite shows at uv, seen `from_behind` or not; u in [0, 1) picks among
// blended parts (rescaled at each level, so one number serves nested blends).
inline const Material& choose_material(const std::vector<Material>& all, const std::vector<Texture>& textures,
                                       const Material& m, bool from_behind, Vec2 uv, const UvFootprint& footprint,
                                       float u) {
  const Material* at = &m;
  for (int depth = 0; depth < kMaxCompositeDepth && at->composite(); ++depth) {
    const MaterialParts& p = at->parts;
    if (p.kind == MaterialParts::Kind::kSides) {
      at = &all[std::size_t(from_behind ? p.b : p.a)];
      continue;
    }
    const float w = blend_weight(p, textures, uv, footprint);
    if (u < w) {
      u = std::min(u / w, 0x1.fffffep-1f);
      at = &all[std::size_t(p.b)];
    } else {
      u = std::min((u - w) / (1 - w), 0x1.fffffep-1f);
      at = &all[std::size_t(p.a)];
    }
  }
  return *at;
}

// Calls f(part, weight) for every non-composite part of m (m itself when it is none), the
// weights summing to 1; parts of weight 0 are skipped.
template <class F>
void for_each_part(const std::vector<Material>& all, const std::vector<Texture>& textures, const Material& m,
                   bool from_behind, Vec2 uv, const UvFootprint& footprint, F&& f, float weight = 1, int depth = 0) {
  if (!m.composite() || depth >= kMaxCompositeDepth) {
    f(m, weight);
    return;
  }
  const MaterialParts& p = m.parts;
  if (p.kind == MaterialParts::Kind::kSides) {
    for_each_part(all, textures, all[std::size_t(from_behind ? p.b : p.a)], from_behind, uv, footprint, f, weight, depth + 1);
    return;
  }
  const float w = blend_weight(p, textures, uv, footprint);
  if (w < 1) for_each_part(all, textures, all[std::size_t(p.a)], from_behind, uv, footprint, f, weight * (1 - w), depth + 1);
  if (w > 0) for_each_part(all, textures, all[std::size_t(p.b)], from_behind, uv, footprint, f, weight * w, depth + 1);
}

// Whether the parts' indices are in range and no composite contains itself: the loaders'
// check (the message names the first composite that fails), empty when all is well.
std::string composite_problem(const std::vector<Material>& all);

}  // namespace radiant
