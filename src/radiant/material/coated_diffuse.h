#pragma once
// pbrt-v4's "coateddiffuse": a dielectric coat (IOR eta, GGX roughness, smooth at 0) over a
// Lambertian base of `reflectance`, with a slab of medium between them (layered.h), and all
// the light that bounces between coat and base kept: unlike Plastic, a white base under a
// clear coat (thickness -> 0, or a non-absorbing medium) reflects everything.
// Parameters as pbrt-v4 names them, after its remapping (docs/draft_coated.md):
//   reflectance 0.5, roughness (GGX alpha) 0, thickness 0.01, eta 1.5, albedo 0, g 0,
//   maxdepth 10, nsamples 1.

#include <algorithm>
#include <cstdint>
#include <limits>

#include "radiant/material/lambert.h"
#include "radiant/material/layered.h"

namespace radiant {

struct CoatedDiffuse : LayeredModel<CoatedDiffuse> {
  Rgb reflectance{0.5f};
  float roughness = 0;       // the coat's GGX alpha (anisotropy: alpha_u, alpha_v here)
  float thickness = 0.01f;   // in mean free paths of the medium
  float eta = 1.5f;          // the coat's IOR over the outside's
  Rgb medium_albedo{0};      // pbrt's "albedo": 0 absorbs, 1 scatters without loss
  float g = 0;               // Henyey-Greenstein asymmetry, -1..1
  std::uint8_t max_depth = 10;
  std::uint8_t samples = 1;  // walks per eval() / pdf()

  Layered<Lambert> layers() const {
    return {{eta, roughness}, Lambert{reflectance}, std::max(thickness, std::numeric_limits<float>::min()),
            medium_albedo, g, max_depth, std::max<int>(1, samples)};
  }
};

}  // namespace radiant
