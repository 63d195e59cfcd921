// Black-body colours for pbrt's "blackbody" spectra: luminance 1, and agreement with an
// independent integration against the tabulated CIE 1931 observer.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "radiant/import/pbrt/blackbody.h"

namespace radiant {
namespace {

struct CmfRow {
  double nm, x, y, z;
};

// The CIE's CSV: "nm,x,y,z" per line, CRLF line endings, no header.
std::vector<CmfRow> read_cie_1931() {
  std::ifstream in(std::string(RADIANT_THIRD_PARTY_DATA) + "/cie/CIE_xyz_1931_2deg.csv");
  std::vector<CmfRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream s(line);
    CmfRow r{};
    if (s >> r.nm >> r.x >> r.y >> r.z) rows.push_back(r);
  }
  return rows;
}

// Planck's law in SI units: 2 h c^2 / l^5 / (exp(h c / (l k T)) - 1).
double planck_si(double nm, double kelvin) {
  const double h = 6.62607015e-34, c = 2.99792458e8, k = 1.380649e-23, l = nm * 1e-9;
  return 2 * h * c * c / std::pow(l, 5) / (std::exp(h * c / (l * k * kelvin)) - 1);
}

TEST(PbrtBlackbody, HasLuminanceOne) {
  for (double t : {2000.0, 2700.0, 4000.0, 6500.0, 10000.0}) {  // all inside the sRGB gamut
    const Rgb c = pbrt_blackbody_rgb(t);
    EXPECT_NEAR(c.luminance(), 1.0, 2e-3) << t;
  }
}

TEST(PbrtBlackbody, AgreesWithTabulatedObserver) {
  const auto cmf = read_cie_1931();
  ASSERT_GE(cmf.size(), 400u) << "missing test data: the CIE 1931 table";
  for (double t : {2700.0, 4000.0, 6500.0, 10000.0}) {
    double X = 0, Y = 0, Z = 0;
    for (const CmfRow& r : cmf) {
      const double b = planck_si(r.nm, t);
      X += b * r.x;
      Y += b * r.y;
      Z += b * r.z;
    }
    X /= Y;
    Z /= Y;
    // IEC 61966-2-1 XYZ -> linear sRGB.
    const double r = 3.2406 * X - 1.5372 - 0.4986 * Z;
    const double g = -0.9689 * X + 1.8758 + 0.0415 * Z;
    const double b = 0.0557 * X - 0.2040 + 1.0570 * Z;
    const Rgb c = pbrt_blackbody_rgb(t);
    // The analytic observer is within a few percent of the tables; the colours within 1.5%.
    EXPECT_NEAR(c.r, r, 0.015 * std::max(1.0, r)) << t;
    EXPECT_NEAR(c.g, g, 0.015 * std::max(1.0, g)) << t;
    EXPECT_NEAR(c.b, b, 0.015 * std::max(1.0, b)) << t;
  }
}

TEST(PbrtBlackbody, WarmerIsRedder) {
  // 6504 K is close to D65, sRGB's white; cooler bodies are red, hotter ones blue.
  const Rgb d65ish = pbrt_blackbody_rgb(6504);
  EXPECT_NEAR(d65ish.r / d65ish.b, 1.0, 0.1);
  const Rgb warm = pbrt_blackbody_rgb(2700), hot = pbrt_blackbody_rgb(10000);
  EXPECT_GT(warm.r, warm.g);
  EXPECT_GT(warm.g, warm.b);
  EXPECT_LT(hot.r, hot.b);
}

}  // namespace
}  // namespace radiant
