#pragma once
// The display-side operators a writer applies to linear radiance before encoding it.
// Pure functions on purpose: tests check them directly, and the PNG writer is their only policy.

#include <algorithm>
#include <cmath>

#include "radiant/color/rgb.h"

namespace radiant {

// Photographic exposure: each stop doubles (positive) or halves (negative) the linear value.
inline float exposure_scale(float stops) { return std::exp2(stops); }

inline Rgb apply_exposure(Rgb linear, float stops) { return linear * exposure_scale(stops); }

// Clamps to the displayable range [0,1]. NaN maps to 0 so it can never leak into a byte.
inline float clamp_unit(float v) { return v > 0 ? std::min(v, 1.0f) : 0.0f; }

inline Rgb clamp_unit(Rgb c) { return {clamp_unit(c.r), clamp_unit(c.g), clamp_unit(c.b)}; }

}  // namespace radiant
