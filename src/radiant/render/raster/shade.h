#pragma once
// Reflected radiance at a surface point lit by point and distant sources, evaluated with the
// material's own BSDF in its local frame: the same BSDF objects the ray tracer uses.

#include "radiant/light/delta_lights.h"
#include "radiant/material/material.h"

namespace radiant::raster {

struct SurfacePoint {
  Vec3 position;
  Vec3 shading_normal;    // unit
  Vec3 geometric_normal;  // unit, decides which face is seen and lit
  Vec3 tangent{0, 0, 0};  // dpdu, for anisotropic BSDFs (zero: any frame)
};

class ShadowMaps;
struct PointLightBatch;

// Radiance leaving the point towards `to_eye` (unit, world); shadowed by `shadows` when given.
// `points`: `lights` as a PointLightBatch, if they are all point sources: a Lambertian BSDF
// then takes the batch's SIMD path (the same radiance to float rounding).
Rgb shade(const Bsdf& bsdf, bool two_sided, const SurfacePoint& sp, Vec3 to_eye, const DeltaLights& lights,
          Rgb ambient, const ShadowMaps* shadows = nullptr, const PointLightBatch* points = nullptr);

}  // namespace radiant::raster
