#pragma once
// pbrt-v4's "coatedconductor": a dielectric coat (IOR interface_eta, GGX roughness, smooth at
// 0) over a metal (Conductor: complex IOR, its own roughness), with a slab of medium between
// them (layered.h). `conductor` holds the metal's IOR relative to the outside, as a scene
// gives it; under the coat the metal meets the coat's medium, so the base sees
// eta / interface_eta and k / interface_eta (pbrt-v4 divides the same way).
// Parameters as pbrt-v4 names them, after its remapping (docs/draft_coated.md):
//   interface.eta 1.5, interface.roughness 0, thickness 0.01, albedo 0, g 0,
//   conductor.eta / conductor.k copper (or "reflectance", see from_reflectance),
//   conductor.roughness 0, maxdepth 10, nsamples 1.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "radiant/material/conductor.h"
#include "radiant/material/layered.h"

namespace radiant {

struct CoatedConductor : LayeredModel<CoatedConductor> {
  Conductor conductor{kConductorIors[1].eta, kConductorIors[1].k, 0};  // copper, pbrt's default
  float interface_eta = 1.5f;
  float interface_roughness = 0;  // the coat's GGX alpha (anisotropy: alpha_u, alpha_v here)
  float thickness = 0.01f;        // in mean free paths of the medium
  Rgb medium_albedo{0};           // pbrt's "albedo"
  float g = 0;
  std::uint8_t max_depth = 10;
  std::uint8_t samples = 1;

  // pbrt-v4's "reflectance" in place of conductor.eta / conductor.k: the IOR 1 + i k whose
  // normal-incidence reflectance (k^2 / (4 + k^2)) is r, i.e. k = 2 sqrt(r) / sqrt(1 - r)
  // (r kept below 1, where k would be infinite).
  static Conductor from_reflectance(Rgb r, float roughness) {
    auto k_of = [](float c) {
      const float x = std::clamp(c, 0.0f, 0.9999f);
      return 2 * std::sqrt(x) / std::sqrt(1 - x);
    };
    return {Rgb(1), {k_of(r.r), k_of(r.g), k_of(r.b)}, roughness};
  }

  Layered<Conductor> layers() const {
    Conductor base = conductor;
    base.eta = conductor.eta / interface_eta;
    base.k = conductor.k / interface_eta;
    return {{interface_eta, interface_roughness}, base, std::max(thickness, std::numeric_limits<float>::min()),
            medium_albedo, g, max_depth, std::max<int>(1, samples)};
  }
};

}  // namespace radiant
