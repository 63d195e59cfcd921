#pragma once
// Pixel reconstruction filters, applied by importance sampling: each sample's offset from the
// pixel centre is drawn with the filter's density and the sample counts with weight 1. (All
// three filters are positive, so this is exact and keeps every pixel an unweighted mean.)

#include <cmath>

#include "radiant/math/vec.h"

namespace radiant::trace {

// kPoint samples pixel centres only: no anti-aliasing, but rays identical to the rasterizer's
// sample positions, for exact comparisons between the two renderers.
enum class FilterKind { kPoint, kBox, kTent, kGaussian };

// Offset from the pixel centre, in pixels, for a uniform sample u in [0,1)^2.
//   box: uniform over the pixel (radius 1/2); tent: radius 1; Gaussian: sigma 0.5, cut at 1.5.
inline Vec2 filter_offset(FilterKind kind, Vec2 u) {
  switch (kind) {
    case FilterKind::kPoint:
      return {0, 0};
    case FilterKind::kBox:
      return {u.x - 0.5f, u.y - 0.5f};
    case FilterKind::kTent: {
      auto tent = [](float v) {  // inverse CDF of the triangle on [-1, 1]
        return v < 0.5f ? std::sqrt(2 * v) - 1 : 1 - std::sqrt(2 - 2 * v);
      };
      return {tent(u.x), tent(u.y)};
    }
    case FilterKind::kGaussian: {
      // Inverse of the radial CDF 1 - exp(-r^2 / (2 sigma^2)), truncated at r = 3 sigma.
      const float sigma = 0.5f, cut = 1 - std::exp(-4.5f);
      const float r = sigma * std::sqrt(-2 * std::log(1 - u.x * cut));
      const float phi = 2 * kPi * u.y;
      return {r * std::cos(phi), r * std::sin(phi)};
    }
  }
  return {};
}

}  // namespace radiant::trace
