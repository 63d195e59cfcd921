#include "radiant/import/mitsuba/spectrum.h"

#include <cmath>

namespace radiant {

namespace {

// Piecewise-linear interpolation, constant beyond the ends.
double evaluate(const std::vector<SpectrumSample>& s, double lambda) {
  if (lambda <= s.front().wavelength_nm) return s.front().value;
  if (lambda >= s.back().wavelength_nm) return s.back().value;
  std::size_t i = 1;
  while (s[i].wavelength_nm < lambda) ++i;
  const double l0 = s[i - 1].wavelength_nm, l1 = s[i].wavelength_nm;
  const double t = l1 > l0 ? (lambda - l0) / (l1 - l0) : 1;
  return s[i - 1].value + t * (s[i].value - s[i - 1].value);
}

constexpr double kDaylightKelvin = 6504;

}  // namespace

Rgb spectrum_to_rgb(const std::vector<SpectrumSample>& samples, SpectrumUse use) {
  double sx = 0, sy = 0, sz = 0, wx = 0, wy = 0, wz = 0;
  // The scale of w cancels in the ratio; normalise it to be near 1 for float-safe sums.
  const double w_scale = use == SpectrumUse::kReflectance ? 1 / blackbody(560, kDaylightKelvin) : 1;
  for (int nm = kCieFirstNm; nm <= kCieLastNm; ++nm) {
    const Vec3 cmf = cie_1931_fit(nm);
    const double w = use == SpectrumUse::kReflectance ? blackbody(nm, kDaylightKelvin) * w_scale : 1;
    const double s = evaluate(samples, nm) * w;
    sx += s * cmf.x, sy += s * cmf.y, sz += s * cmf.z;
    wx += w * cmf.x, wy += w * cmf.y, wz += w * cmf.z;
  }
  const Rgb num = xyz_to_linear_srgb({float(sx), float(sy), float(sz)});
  const Rgb den = xyz_to_linear_srgb({float(wx), float(wy), float(wz)});
  return {num.r / den.r, num.g / den.g, num.b / den.b};
}

}  // namespace radiant
