#pragma once
// The rasterizer's point sources as arrays (structure of arrays), for the fast path of the
// commonest case: a Lambertian surface lit by point sources only (an area light's samples, a
// lamp), eight sources at a time in AVX2 where the processor has it (chosen at run time), else
// four in SSE2. What it computes is what shade() computes for any
// BSDF, rho / pi sum_i I_i profile_i(w_i) max(0, n.w_i) / r_i^2 V_i, with the sum taken per
// source weight first and the colour after (equal to the general path to float rounding;
// tests/render/raster/shading_test.cpp).

#include <cstddef>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/light/delta_lights.h"
#include "radiant/math/vec.h"

namespace radiant::raster {

class ShadowMaps;

struct PointLightBatch {
  // Per source, padded with sources of no intensity to a multiple of eight.
  std::vector<float> x, y, z;        // position
  std::vector<float> ax, ay, az;     // cosine axis (one- or two-sided), or 0
  std::vector<float> two_sided;      // 1 for |axis . w|, 0 for max(0, axis . w)
  std::vector<float> isotropic;      // 1: no axis
  std::vector<float> r, g, b;        // intensity
  std::size_t count = 0;             // the real sources

  // The batch of `lights` if it holds point sources only (else an empty one: count 0 and
  // usable() false).
  static PointLightBatch of(const DeltaLights& lights);
  bool usable() const { return count > 0; }
};

// The reflected radiance of a Lambertian surface of reflectance rho at p (shading normal ns,
// unit, facing the viewer; geometric normal ng for the shadow lookups), lit by the batch,
// shadowed by `shadows` if given (its sources numbered as the batch's).
Rgb lambert_point_lights(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& batch, const ShadowMaps* shadows);

namespace detail {
// The two widths, for the tests: lambert_point_lights picks one. The AVX2 one only where
// has_avx2() (point_light_batch_avx2.cpp).
Rgb lambert_point_lights_sse(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& batch, const ShadowMaps* shadows);
Rgb lambert_point_lights_avx2(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& batch, const ShadowMaps* shadows);
bool has_avx2();
}  // namespace detail

}  // namespace radiant::raster
