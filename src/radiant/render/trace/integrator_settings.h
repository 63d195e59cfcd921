#pragma once
// What the ray tracer's light transport is asked to do.

#include "radiant/color/rgb.h"

namespace radiant::trace {

enum class IntegratorKind { kWhitted, kDirect, kPath };

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::kPath;
  int max_depth = 64;           // path: bounces (1 = direct light only); whitted/direct: specular recursion depth
  int roulette_depth = 2;       // path: Russian roulette from this bounce on
  Rgb ambient{0};               // whitted only
  int light_samples = 16;       // whitted: point sources per area, line or sky light
  // The camera's ray cone, whose width at a hit is the footprint textures are filtered over:
  // width at the camera plus spread (radians) per unit of distance along the path. Zero: point
  // lookups.
  struct Cone {
    float width = 0, spread = 0;
  } cone;
  // Textures seen through the cone are filtered stochastically (one probe of the filter per
  // lookup, geometry/surface_uv.h), which many samples per pixel average out.
  bool stochastic_filtering = false;
};

}  // namespace radiant::trace
