#include "radiant/material/textured_bsdf.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

// The model's main colour, or null.
template <class B>
Rgb* reflectance_of(B& b) {
  if constexpr (requires { b.reflectance; }) return &b.reflectance;
  else if constexpr (requires { b.kd; }) return &b.kd;
  else if constexpr (requires { b.diffuse; }) return &b.diffuse;
  else if constexpr (requires { b.single_scattering_albedo; }) return &b.single_scattering_albedo;
  else if constexpr (requires { b.base_color; }) return &b.base_color;
  else return nullptr;
}
template <class B>
Rgb* specular_of(B& b) {
  if constexpr (requires { b.ks; }) return &b.ks;
  else return nullptr;
}
// Glossy, Plastic and Conductor: the GGX alpha; Principled's perceptual roughness.
template <class B>
float* roughness_of(B& b) {
  if constexpr (requires { b.roughness; }) return &b.roughness;
  else return nullptr;
}
template <class B>
float* metallic_of(B& b) {
  if constexpr (requires { b.metallic; }) return &b.metallic;
  else return nullptr;
}
template <class B>
float* exponent_of(B& b) {
  if constexpr (requires { b.exponent; }) return &b.exponent;
  else return nullptr;
}

template <class Get>
bool has(const Bsdf& bsdf, Get get) {
  Bsdf copy = bsdf;
  return switch_visit([&](auto& b) { return get(b) != nullptr; }, copy);
}
template <class Get, class T>
void set(Bsdf& bsdf, Get get, T value) {
  switch_visit(
      [&](auto& b) {
        if (auto* p = get(b)) *p = value;
      },
      bsdf);
}

constexpr auto kReflectance = [](auto& b) { return reflectance_of(b); };
constexpr auto kSpecular = [](auto& b) { return specular_of(b); };
constexpr auto kRoughness = [](auto& b) { return roughness_of(b); };
constexpr auto kExponent = [](auto& b) { return exponent_of(b); };
constexpr auto kMetallic = [](auto& b) { return metallic_of(b); };

float channel_mean(Rgb c) { return (c.r + c.g + c.b) / 3; }

}  // namespace

bool has_reflectance(const Bsdf& bsdf) { return has(bsdf, kReflectance); }
bool has_specular(const Bsdf& bsdf) { return has(bsdf, kSpecular); }
bool has_roughness(const Bsdf& bsdf) { return has(bsdf, kRoughness); }
bool has_exponent(const Bsdf& bsdf) { return has(bsdf, kExponent); }
bool has_metallic(const Bsdf& bsdf) { return has(bsdf, kMetallic); }
void set_reflectance(Bsdf& bsdf, Rgb value) { set(bsdf, kReflectance, value); }
Rgb reflectance_of(const Bsdf& bsdf) {
  Bsdf copy = bsdf;
  return switch_visit(
      [](auto& b) {
        const Rgb* r = reflectance_of(b);
        return r ? *r : Rgb(1);
      },
      copy);
}
void set_specular(Bsdf& bsdf, Rgb value) { set(bsdf, kSpecular, value); }
void set_roughness(Bsdf& bsdf, float alpha) { set(bsdf, kRoughness, std::clamp(alpha, 0.0f, 1.0f)); }
void set_metallic(Bsdf& bsdf, float metallic) { set(bsdf, kMetallic, std::clamp(metallic, 0.0f, 1.0f)); }
void set_exponent(Bsdf& bsdf, float exponent) { set(bsdf, kExponent, std::max(exponent, 0.0f)); }

Bsdf bsdf_at(const Material& m, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint,
             const Rgb* vertex_colour) {
  Bsdf b = m.bsdf;
  auto look_up = [&](int slot) { return eval_texture(textures[std::size_t(slot)], uv, footprint); };
  const TextureSlots& s = m.maps;
  // Reflectances beyond [0, 1] would make energy (pbrt clamps them likewise).
  auto unit = [](Rgb c) { return Rgb(std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)); };
  if (s.reflectance >= 0 || (s.vertex_colors && vertex_colour)) {
    Rgb main = s.reflectance >= 0 ? look_up(s.reflectance) : Rgb(1);
    if (s.vertex_colors && vertex_colour) main = main * *vertex_colour;
    set_reflectance(b, unit(main));
  }
  if (s.specular >= 0) set_specular(b, unit(look_up(s.specular)));
  if (s.roughness >= 0) {
    set_roughness(b, alpha_of(s.roughness_map, channel_mean(look_up(s.roughness))));
  }
  if (s.metallic >= 0) set_metallic(b, channel_mean(look_up(s.metallic)));
  if (s.exponent >= 0) set_exponent(b, channel_mean(look_up(s.exponent)));
  return b;
}

}  // namespace radiant
