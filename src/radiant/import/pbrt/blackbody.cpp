#include "radiant/import/pbrt/blackbody.h"

#include <algorithm>
#include <cmath>

#include "radiant/color/cie.h"

namespace radiant {

Rgb pbrt_blackbody_rgb(double kelvin) {
  double X = 0, Y = 0, Z = 0;
  // Planck's radiance in W sr^-1 m^-3 is ~1e13 at visible wavelengths for a few thousand
  // kelvin; its scale cancels when Y is normalised.
  for (int nm = kCieFirstNm; nm <= kCieLastNm; ++nm) {
    const Vec3 cmf = cie_1931_fit(nm);
    const double b = blackbody(nm, kelvin);
    X += b * cmf.x;
    Y += b * cmf.y;
    Z += b * cmf.z;
  }
  if (!(Y > 0) || !std::isfinite(Y)) return Rgb(1);  // beyond what doubles resolve: call it white
  X /= Y;
  Z /= Y;
  Y = 1;
  const Rgb rgb = xyz_to_linear_srgb({float(X), float(Y), float(Z)});
  // Very hot or cold bodies fall outside the sRGB gamut; the negative part cannot be emitted.
  return {std::max(rgb.r, 0.0f), std::max(rgb.g, 0.0f), std::max(rgb.b, 0.0f)};
}

}  // namespace radiant
