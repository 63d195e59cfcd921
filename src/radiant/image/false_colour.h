#pragma once
// False colour: a scalar per pixel shown as a colour ramp, for reading luminance and errors at
// a glance (radiant compare --difference, the viewer's teaching views).

#include "radiant/color/rgb.h"
#include "radiant/image/film.h"

namespace radiant {

// Blue (0) through cyan, green (0.5) and yellow to red (1); t is clamped to [0, 1], NaN is 0.
Rgb false_colour(float t);

// Each pixel's luminance on a logarithmic ramp: `lo` and below blue, `hi` and above red
// (lo, hi > 0); black pixels blue.
Film false_colour_luminance(const Film& film, float lo, float hi);

// |luminance(a) - luminance(b)| per pixel, scaled by the largest in the image (all blue when
// the images agree). Same size required (std::invalid_argument).
Film false_colour_difference(const Film& a, const Film& b);

}  // namespace radiant
