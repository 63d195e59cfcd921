#pragma once
// A named material: one BSDF model (tagged union, so hot loops dispatch without virtual
// calls) and whether it reflects from both faces.

#include <string>
#include <variant>

#include "radiant/material/lambert.h"
#include "radiant/material/phong.h"

namespace radiant {

using Bsdf = std::variant<Lambert, Phong>;

struct Material {
  std::string name;
  Bsdf bsdf = Lambert{};
  // Opaque BRDFs are two-sided by default: seen from the back, the surface reflects as if
  // its normal were flipped. One-sided surfaces are black from behind.
  bool two_sided = true;
};

inline Rgb eval(const Bsdf& bsdf, Vec3 wo, Vec3 wi) {
  return std::visit([&](const auto& m) { return m.eval(wo, wi); }, bsdf);
}
inline float pdf(const Bsdf& bsdf, Vec3 wo, Vec3 wi) {
  return std::visit([&](const auto& m) { return m.pdf(wo, wi); }, bsdf);
}
inline BsdfSample sample(const Bsdf& bsdf, Vec3 wo, Vec2 u) {
  return std::visit([&](const auto& m) { return m.sample(wo, u); }, bsdf);
}

}  // namespace radiant

namespace radiant {

// What a material reflects of uniform incident radiance, for the ambient term: the albedo of
// a Lambertian surface; kd + ks for Phong (exact at normal incidence).
inline Rgb ambient_reflectance(const Bsdf& bsdf) {
  if (const auto* l = std::get_if<Lambert>(&bsdf)) return l->albedo;
  const auto& p = std::get<Phong>(bsdf);
  return p.kd + p.ks;
}

}  // namespace radiant
