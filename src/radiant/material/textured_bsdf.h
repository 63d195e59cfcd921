#pragma once
// A material's BSDF at one surface point: its textured parameters looked up there. The BSDF
// models stay plain values; a textured material hands out a copy with the looked-up colour.

#include <vector>

#include "radiant/material/material.h"
#include "radiant/material/texture.h"

namespace radiant {

// Whether the model has a main colour that a texture can give: the reflectance of Lambert,
// Oren-Nayar, Glossy and Mirror, the kd of Phong and Blinn, Plastic's diffuse and Lunar's
// single-scattering albedo. Conductors and dielectrics take their colour from optics.
bool has_reflectance(const Bsdf& bsdf);
// Sets that colour (nothing for a model without one).
void set_reflectance(Bsdf& bsdf, Rgb value);

inline bool is_textured(const Material& m) { return m.reflectance_texture >= 0; }

// m.bsdf with its textured parameters looked up at uv, over the footprint.
inline Bsdf bsdf_at(const Material& m, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint) {
  Bsdf b = m.bsdf;
  if (m.reflectance_texture >= 0)
    set_reflectance(b, eval_texture(textures[std::size_t(m.reflectance_texture)], uv, footprint));
  return b;
}

}  // namespace radiant
