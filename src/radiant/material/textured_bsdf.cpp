#include "radiant/material/textured_bsdf.h"

namespace radiant {

namespace {

// The model's main colour, or null.
template <class B>
Rgb* reflectance_of(B& b) {
  if constexpr (requires { b.reflectance; }) return &b.reflectance;
  else if constexpr (requires { b.kd; }) return &b.kd;
  else if constexpr (requires { b.diffuse; }) return &b.diffuse;
  else if constexpr (requires { b.single_scattering_albedo; }) return &b.single_scattering_albedo;
  else return nullptr;
}

}  // namespace

bool has_reflectance(const Bsdf& bsdf) {
  Bsdf copy = bsdf;
  return switch_visit([](auto& b) { return reflectance_of(b) != nullptr; }, copy);
}

void set_reflectance(Bsdf& bsdf, Rgb value) {
  switch_visit(
      [&](auto& b) {
        if (Rgb* r = reflectance_of(b)) *r = value;
      },
      bsdf);
}

}  // namespace radiant
