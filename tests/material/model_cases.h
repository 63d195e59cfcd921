#pragma once
// The non-delta model configurations that the property tests (reciprocity, white furnace,
// sampling consistency, chi-square) run over: every model, from sharp to broad. "White" ones
// have the largest parameters the scene loader accepts, so they must not exceed albedo 1.

#include <string>
#include <vector>

#include "radiant/material/conductor_ior.h"
#include "radiant/material/material.h"

namespace radiant::test {

struct ModelCase {
  std::string name;
  Bsdf bsdf;
  bool energy_bounded = true;  // Hapke's opposition surge is not (see lunar.h)
  int chi_square_sub = 12;     // the chi-square test's integration cells per bin and axis (sharp lobes need more)
};

inline std::vector<ModelCase> non_delta_cases() {
  const ConductorIor gold = kConductorIors[0], copper = kConductorIors[1];
  return {
      {"lambert", Lambert{Rgb(1)}},
      {"lambert_coloured", Lambert{{0.8f, 0.3f, 0.1f}}},
      {"phong_n1", Phong{Rgb(0), Rgb(1), 1}},
      {"phong_n10_mixed", Phong{Rgb(0.4f), Rgb(0.6f), 10}},
      {"phong_n60", Phong{Rgb(0.2f), Rgb(0.8f), 60}},
      {"blinn_n4", Blinn{Rgb(0), Rgb(1), 4}},
      {"blinn_n40_mixed", Blinn{Rgb(0.5f), Rgb(0.5f), 40}},
      {"glossy_0.1", Glossy{Rgb(1), 0.1f}},
      {"glossy_0.4", Glossy{Rgb(1), 0.4f}},
      {"glossy_1", Glossy{Rgb(1), 1.0f}},
      {"plastic_smooth", Plastic{Rgb(1), 0, 1.5f}},
      {"plastic_rough_0.1", Plastic{Rgb(1), 0.1f, 1.5f}},
      {"plastic_rough_0.6", Plastic{{0.9f, 0.5f, 0.1f}, 0.6f, 1.5f}},
      {"plastic_rough_ior2.5", Plastic{Rgb(1), 0.3f, 2.5f}},
      // Mitsuba's plastics: white bodies return more than they receive in its smooth model
      // (its Fdr fit, coated_plastic_test.cpp), so 0.9 there.
      {"mitsuba_plastic_smooth", mitsuba_plastic(Rgb(0.9f), 1.5f)},
      {"mitsuba_roughplastic_ggx_0.2", mitsuba_rough_plastic(Rgb(1), 0.2f, 1.5f, false)},
      {"mitsuba_roughplastic_beckmann_0.5_nonlinear", mitsuba_rough_plastic({0.9f, 0.5f, 0.1f}, 0.5f, 1.6f, true, true)},
      // Principled's diffuse is not reduced by its specular: a white base exceeds 1 (principled_test.cpp).
      {"principled_default", Principled{}, false},
      {"principled_metal_anisotropic_coat", Principled{{0.9f, 0.6f, 0.3f}, 0.5f, 0.6f, 0.5f, 0, 1.5f, 0.3f, 0.5f, 0.5f, 0.5f, 0.5f, 0},
       false, 40},
      {"gold_0.15", Conductor{gold.eta, gold.k, 0.15f}},
      {"copper_0.5", Conductor{copper.eta, copper.k, 0.5f}},
      {"gold_beckmann_0.1", Conductor{gold.eta, gold.k, 0.1f, true}},
      {"copper_beckmann_0.5", Conductor{copper.eta, copper.k, 0.5f, true}},
      {"gold_anisotropic_0.05x0.4", Conductor{gold.eta, gold.k, 0.05f, false, 0.4f}, true, 40},
      {"copper_beckmann_anisotropic_0.4x0.08", Conductor{copper.eta, copper.k, 0.4f, true, 0.08f}},
      {"oren_nayar_20", OrenNayar{Rgb(1), radians(20)}},
      {"oren_nayar_60", OrenNayar{Rgb(1), radians(60)}},
      {"lommel_seeliger", Lunar{Rgb(1)}},
      {"hapke_no_surge", Lunar{Rgb(1), true, 0.0f, 0.06f}},
      {"hapke_surge", Lunar{Rgb(0.6f), true, 1.0f, 0.1f}, false},
  };
}

}  // namespace radiant::test
