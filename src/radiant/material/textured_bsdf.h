#pragma once
// A material's BSDF at one surface point: its textured parameters looked up there. The BSDF
// models stay plain values; a textured material hands out a copy with the looked-up values.

#include <vector>

#include "radiant/material/material.h"
#include "radiant/material/texture.h"

namespace radiant {

// Whether the model has a main colour that a texture can give: the reflectance of Lambert,
// Oren-Nayar, Glossy and Mirror, the kd of Phong and Blinn, Plastic's diffuse, Lunar's
// single-scattering albedo and Principled's base colour. Conductors and dielectrics take their colour from optics.
bool has_reflectance(const Bsdf& bsdf);
// Sets that colour (nothing for a model without one), or reads it (white for none).
void set_reflectance(Bsdf& bsdf, Rgb value);
Rgb reflectance_of(const Bsdf& bsdf);
// The other textured parameters (textured_bsdf.cpp says which models have them); setting one
// a model lacks does nothing.
bool has_specular(const Bsdf& bsdf);
bool has_roughness(const Bsdf& bsdf);
bool has_exponent(const Bsdf& bsdf);
bool has_metallic(const Bsdf& bsdf);
void set_specular(Bsdf& bsdf, Rgb value);
void set_roughness(Bsdf& bsdf, float alpha);
void set_exponent(Bsdf& bsdf, float exponent);
void set_metallic(Bsdf& bsdf, float metallic);

inline bool is_textured(const Material& m) { return m.maps.any_parameter(); }

// m.bsdf with its textured parameters looked up at uv, over the footprint; `vertex_colour`,
// the mesh's colour there (null: the mesh has none), for a material that takes it.
Bsdf bsdf_at(const Material& m, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint,
             const Rgb* vertex_colour = nullptr);

}  // namespace radiant
