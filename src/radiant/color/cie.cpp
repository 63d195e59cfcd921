#include "radiant/color/cie.h"

#include <cmath>

namespace radiant {
namespace {

// One lobe of the fit: a Gaussian with different widths below and above its peak.
double lobe(double lambda, double mean, double sigma_below, double sigma_above) {
  const double t = (lambda - mean) / (lambda < mean ? sigma_below : sigma_above);
  return std::exp(-0.5 * t * t);
}

}  // namespace

Vec3 cie_1931_fit(double l) {
  const double x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
                   0.065 * lobe(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
  return {float(x), float(y), float(z)};
}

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

}  // namespace radiant
