#pragma once
// The display-side operators a writer applies to linear radiance before encoding it.
// Pure functions on purpose: tests check them directly, and the PNG writer is their only policy.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "radiant/color/rgb.h"

namespace radiant {

// Photographic exposure: each stop doubles (positive) or halves (negative) the linear value.
inline float exposure_scale(float stops) { return std::exp2(stops); }

inline Rgb apply_exposure(Rgb linear, float stops) { return linear * exposure_scale(stops); }

// Clamps to the displayable range [0,1]. NaN maps to 0 so it can never leak into a byte.
inline float clamp_unit(float v) { return v > 0 ? std::min(v, 1.0f) : 0.0f; }

inline Rgb clamp_unit(Rgb c) { return {clamp_unit(c.r), clamp_unit(c.g), clamp_unit(c.b)}; }

// How scene-linear radiance (after exposure) becomes display-linear values in [0, 1], which
// 8-bit formats then encode as sRGB. Linear formats (EXR, PFM) are written untouched.
//   kClamp: each channel clamped to [0, 1]; 1 and above are white, as before.
//   kAcesFitted: the ACES reference rendering and sRGB output transforms as Stephen Hill
//     fitted them (a rational curve between two 3 x 3 matrices, sRGB in and out): highlights
//     roll off towards white instead of clipping, saturated bright colours desaturate. It maps
//     0 to 0 and keeps greys grey; scene 0.18 becomes display 0.106 (sRGB 0.36, one stop
//     darker than the clamp's 0.18), so a scene exposed for the clamp may want +1 stop.
enum class ToneCurve { kClamp, kAcesFitted };

Rgb tone_map(Rgb scene_linear, ToneCurve curve);
// "clamp" and "aces"; nullopt for any other name.
std::optional<ToneCurve> tone_curve_named(std::string_view name);
const char* tone_curve_name(ToneCurve curve);

}  // namespace radiant
