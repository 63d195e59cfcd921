#pragma once
// Turning a Mitsuba <spectrum value="400:0.343, 404:0.445, ..."/> into Radiant's linear Rec.709
// RGB. The spectrum is piecewise linear between its samples and constant beyond the first and
// last (a reflectance measured over 400-700 nm does not turn black at 701 nm). It is weighted
// by the CIE 1931 observer (the analytic multi-lobe fit of Wyman, Sloan and Shirley 2013) and
// by an illuminant w, converted XYZ -> linear sRGB, and divided channel by channel by the RGB
// of w itself, so that a flat spectrum maps to exactly its value in every channel:
//   rgb_c = (M XYZ[s w])_c / (M XYZ[w])_c
// Reflectances are seen under daylight (w: a 6504 K black body, close to D65, sRGB's white);
// emission under equal energy (w = 1).

#include <utility>
#include <vector>

#include "radiant/color/cie.h"
#include "radiant/color/rgb.h"

namespace radiant {

struct SpectrumSample {
  float wavelength_nm;
  float value;
};

enum class SpectrumUse { kReflectance, kEmission };

// Samples must be in increasing wavelength order and not empty.
Rgb spectrum_to_rgb(const std::vector<SpectrumSample>& samples, SpectrumUse use);

}  // namespace radiant
