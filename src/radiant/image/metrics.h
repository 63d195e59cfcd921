#pragma once
// Image comparison: how far a render is from a reference. All sums are in double precision over
// every channel of every pixel; NaN or infinity in either image propagates into the result rather
// than being hidden. Images of different sizes, and empty images, throw std::invalid_argument.

#include "radiant/color/rgb.h"
#include "radiant/image/film.h"

namespace radiant {

// sqrt( 1/(3N) * sum over pixels and channels of (a - b)^2 ).
double rmse(const Film& a, const Film& b);

// 1/(3N) * sum over pixels and channels of |test - reference| / (|reference| + epsilon).
// The error relative to the reference's brightness, so dark and bright regions weigh alike;
// epsilon keeps black reference pixels from dividing by zero (pbrt/Mitsuba-style relative error).
double mean_relative_error(const Film& test, const Film& reference, double epsilon = 1e-2);

// 10 * log10(peak^2 / MSE) in decibels; +infinity for identical images.
double psnr(const Film& a, const Film& b, double peak = 1);

// Mean Rec.709 luminance over all pixels.
double mean_luminance(const Film& film);

// A rectangle of pixels: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Mean colour of the pixels in `rect`, which must be non-empty and inside the film
// (std::invalid_argument otherwise).
Rgb region_mean(const Film& film, const PixelRect& rect);

}  // namespace radiant
