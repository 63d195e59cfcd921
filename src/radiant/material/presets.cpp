#include "radiant/material/presets.h"

#include <array>

#include "radiant/material/conductor_ior.h"

namespace radiant {
namespace {

Conductor metal(std::string_view name, float roughness) {
  const ConductorIor ior = *find_conductor_ior(name);
  return {ior.eta, ior.k, roughness};
}

constexpr std::array<std::string_view, 9> kNames{
    "mirror", "styrofoam", "construction_paper", "plastic", "gold",
    "copper", "silver",    "aluminium",          "glass"};

}  // namespace

std::span<const std::string_view> material_preset_names() { return kNames; }

std::optional<Bsdf> material_preset(std::string_view name) {
  // A silvered mirror reflects about 90% (protected silver, back-surface glass loses a bit).
  if (name == "mirror") return Mirror{Rgb(0.9f)};
  // Expanded polystyrene: white, matte, one of the highest diffuse albedos of common things.
  if (name == "styrofoam") return Lambert{Rgb(0.9f)};
  // Dyed paper fibres: saturated colour, rough-matte (a little back-scatter).
  if (name == "construction_paper") return OrenNayar{{0.60f, 0.10f, 0.08f}, radians(20)};
  // Coloured polymer: blue body, white highlight from the IOR 1.5 surface, lightly rough.
  if (name == "plastic") return Plastic{{0.05f, 0.15f, 0.55f}, 0.08f, 1.5f};
  // Polished metals; lightly rough so point lights show a highlight, not only a glint.
  if (name == "gold") return metal("gold", 0.2f);
  if (name == "copper") return metal("copper", 0.15f);
  if (name == "silver") return metal("silver", 0.06f);
  if (name == "aluminium") return metal("aluminium", 0.2f);
  if (name == "glass") return Dielectric{1.5f};
  return std::nullopt;
}

}  // namespace radiant
