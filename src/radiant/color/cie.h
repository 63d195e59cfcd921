#pragma once
// Colour science shared by everything that turns spectra into Radiant's linear Rec.709 RGB
// (Mitsuba's sampled spectra, pbrt's blackbody lights).

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"

namespace radiant {

// The CIE 1931 2-degree colour matching functions (x-bar, y-bar, z-bar) at a wavelength: the
// analytic multi-lobe fit of Wyman, Sloan and Shirley (2013), within a few percent of the tables.
Vec3 cie_1931_fit(double wavelength_nm);

// Linear sRGB (Rec.709 primaries, D65 white) of CIE XYZ.
Rgb xyz_to_linear_srgb(Vec3 xyz);

// Planck's spectral radiance of a black body, W sr^-1 m^-3.
double blackbody(double wavelength_nm, double kelvin);

// The range of wavelengths the CIE tables cover, in nm; sums over it run in 1 nm steps.
inline constexpr int kCieFirstNm = 360, kCieLastNm = 830;

}  // namespace radiant
