#include "radiant/scene/pbrt_blackbody.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

// A Gaussian lobe with different widths left and right of its peak.
double lobe(double nm, double peak, double left, double right) {
  const double t = (nm - peak) / (nm < peak ? left : right);
  return std::exp(-0.5 * t * t);
}

// CIE 1931 2-degree colour matching functions, Wyman, Sloan and Shirley's multi-lobe fit.
void observer(double nm, double& x, double& y, double& z) {
  x = 1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) - 0.065 * lobe(nm, 501.1, 20.4, 26.2);
  y = 0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1);
  z = 1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8);
}

// Planck's law up to a constant factor (it cancels in the normalisation): 1 / (l^5 (e^(c2/lT) - 1)).
double planck(double nm, double kelvin) {
  constexpr double kC2 = 1.438776877e7;  // second radiation constant h c / k, in nm K
  const double l = nm * 1e-3;            // micrometres keep l^5 in a comfortable range
  return 1 / (l * l * l * l * l * std::expm1(kC2 / (nm * kelvin)));
}

}  // namespace

Rgb pbrt_blackbody_rgb(double kelvin) {
  double X = 0, Y = 0, Z = 0;
  for (int nm = 360; nm <= 830; ++nm) {
    double x = 0, y = 0, z = 0;
    observer(nm, x, y, z);
    const double b = planck(nm, kelvin);
    X += b * x;
    Y += b * y;
    Z += b * z;
  }
  if (!(Y > 0) || !std::isfinite(Y)) return Rgb(1);  // beyond what doubles resolve: call it white
  X /= Y;
  Z /= Y;
  Y = 1;
  // XYZ -> linear sRGB (Rec.709 primaries, D65 white).
  const double r = 3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z;
  const double g = -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z;
  const double b = 0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z;
  // Very hot or cold bodies fall outside the sRGB gamut; the negative part cannot be emitted.
  return {static_cast<float>(std::max(r, 0.0)), static_cast<float>(std::max(g, 0.0)),
          static_cast<float>(std::max(b, 0.0))};
}

}  // namespace radiant
