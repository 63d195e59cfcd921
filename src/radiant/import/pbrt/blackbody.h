#pragma once
// pbrt-v4's "blackbody" spectra as RGB. pbrt normalises a light's spectrum to a luminance of 1
// (its scale is divided by the spectrum's photometric integral), so what reaches an sRGB film
// is the black body's colour at luminance 1, times the light's scale.

#include "radiant/color/rgb.h"

namespace radiant {

// Linear sRGB of a black body at `kelvin` (> 0), scaled to luminance (CIE Y) 1. Planck's law
// weighted by the CIE 1931 observer (the multi-lobe fit of Wyman, Sloan and Shirley 2013,
// within 1.5% of the tabulated observer's colours) over 360-830 nm, then XYZ -> linear
// sRGB. Colours outside the sRGB gamut (below about 1900 K) lose their negative channel.
Rgb pbrt_blackbody_rgb(double kelvin);

}  // namespace radiant
