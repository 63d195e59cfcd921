#include "radiant/scene/mitsuba_spectrum.h"

#include <cmath>

namespace radiant {

namespace {

// One lobe of the fit: a Gaussian with different widths below and above its peak.
double lobe(double lambda, double mean, double sigma_below, double sigma_above) {
  const double t = (lambda - mean) / (lambda < mean ? sigma_below : sigma_above);
  return std::exp(-0.5 * t * t);
}

Vec3 cie_fit(double l) {
  const double x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
                   0.065 * lobe(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
  return {float(x), float(y), float(z)};
}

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

constexpr int kFirstNm = 360, kLastNm = 830;  // the CIE tables' range
constexpr double kDaylightKelvin = 6504;

}  // namespace

Vec3 cie_1931_fit(float wavelength_nm) { return cie_fit(wavelength_nm); }

Rgb xyz_to_linear_srgb(Vec3 c) {
  return {3.2404542f * c.x - 1.5371385f * c.y - 0.4985314f * c.z,
          -0.9692660f * c.x + 1.8760108f * c.y + 0.0415560f * c.z,
          0.0556434f * c.x - 0.2040259f * c.y + 1.0572252f * c.z};
}

double blackbody(double wavelength_nm, double kelvin) {
  constexpr double h = 6.62607015e-34, c = 2.99792458e8, k = 1.380649e-23;
  const double l = wavelength_nm * 1e-9;
  return 2 * h * c * c / (l * l * l * l * l) / std::expm1(h * c / (l * k * kelvin));
}

Rgb spectrum_to_rgb(const std::vector<SpectrumSample>& samples, SpectrumUse use) {
  double sx = 0, sy = 0, sz = 0, wx = 0, wy = 0, wz = 0;
  // The scale of w cancels in the ratio; normalise it to be near 1 for float-safe sums.
  const double w_scale = use == SpectrumUse::kReflectance ? 1 / blackbody(560, kDaylightKelvin) : 1;
  for (int nm = kFirstNm; nm <= kLastNm; ++nm) {
    const Vec3 cmf = cie_fit(nm);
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
