#pragma once
// The coated-model configurations the layered tests run over (coated_test.cpp,
// coated_energy_test.cpp), as one variant so that a test loops over both models.

#include <string>
#include <variant>
#include <vector>

#include "radiant/material/coated_conductor.h"
#include "radiant/material/coated_diffuse.h"

namespace radiant::test {

using Coated = std::variant<CoatedDiffuse, CoatedConductor>;

inline Rgb eval(const Coated& c, Vec3 wo, Vec3 wi) { return std::visit([&](const auto& m) { return m.eval(wo, wi); }, c); }
inline float pdf(const Coated& c, Vec3 wo, Vec3 wi) { return std::visit([&](const auto& m) { return m.pdf(wo, wi); }, c); }
inline BsdfSample sample(const Coated& c, Vec3 wo, float u_lobe, Vec2 u) {
  return std::visit([&](const auto& m) { return m.sample(wo, u_lobe, u); }, c);
}
inline std::uint8_t flags(const Coated& c) { return std::visit([](const auto& m) { return m.flags(); }, c); }

// Anything with sample() and pdf(), for chi_square_test.
struct CoatedView {
  const Coated& model;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const { return test::sample(model, wo, u_lobe, u); }
  float pdf(Vec3 wo, Vec3 wi) const { return test::pdf(model, wo, wi); }
};

inline CoatedDiffuse coated_diffuse(float alpha, Rgb reflectance = Rgb(0.8f), float thickness = 0.01f, Rgb medium = Rgb(0),
                                    float g = 0) {
  CoatedDiffuse c;
  c.reflectance = reflectance;
  c.roughness = alpha;
  c.thickness = thickness;
  c.medium_albedo = medium;
  c.g = g;
  return c;
}
inline CoatedConductor coated_metal(float coat_alpha, float metal_alpha, float thickness = 0.01f, Rgb medium = Rgb(0),
                                    float g = 0) {
  CoatedConductor c;
  c.conductor.roughness = metal_alpha;
  c.interface_roughness = coat_alpha;
  c.thickness = thickness;
  c.medium_albedo = medium;
  c.g = g;
  return c;
}

struct CoatedCase {
  std::string name;
  Coated model;
};

// From sharp to broad lobes and every way out of the slab: a smooth coat (a delta
// reflection, the base's lobe refracted out), rough coats down to alpha 0.05, scattering
// media, and a mirror base under a smooth coat with a medium (only chains of delta events
// lead out of it after a scattering event).
inline std::vector<CoatedCase> coated_cases() {
  return {
      {"diffuse, smooth coat", coated_diffuse(0)},
      {"diffuse, coat 0.05", coated_diffuse(0.05f)},
      {"diffuse, coat 0.3", coated_diffuse(0.3f, {0.9f, 0.4f, 0.1f})},
      {"diffuse, smooth coat, medium", coated_diffuse(0, Rgb(0.5f), 0.5f, Rgb(0.8f), 0.6f)},
      {"diffuse, coat 0.2, medium", coated_diffuse(0.2f, Rgb(0.7f), 0.3f, {0.9f, 0.6f, 0.3f}, -0.3f)},
      {"metal 0.3, smooth coat", coated_metal(0, 0.3f)},
      {"metal 0.05, coat 0.05", coated_metal(0.05f, 0.05f)},
      {"smooth metal, coat 0.2", coated_metal(0.2f, 0)},
      {"smooth metal, smooth coat, medium", coated_metal(0, 0, 0.4f, Rgb(0.9f), 0.3f)},
      {"metal 0.2, coat 0.4, medium", coated_metal(0.4f, 0.2f, 0.2f, Rgb(0.5f), 0.8f)},
  };
}

}  // namespace radiant::test
