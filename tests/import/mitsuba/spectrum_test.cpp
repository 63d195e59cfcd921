// Spectrum -> RGB for Mitsuba <spectrum> values, against the CIE's tabulated observer and D65
// (tests/data/third_party), which the converter itself does not use.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/mitsuba/spectrum.h"

namespace radiant {
namespace {

const std::string kCie = std::string(RADIANT_THIRD_PARTY_DATA) + "/cie/";

// "lambda,a,b,c" rows (CRLF) -> lambda -> values.
std::map<int, std::vector<double>> read_csv(const std::string& path) {
  std::map<int, std::vector<double>> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream s(line);
    double lambda = 0;
    if (!(s >> lambda)) continue;
    std::vector<double> values;
    for (double v; s >> v;) values.push_back(v);
    out[int(std::lround(lambda))] = values;
  }
  return out;
}

TEST(MitsubaSpectrum, FlatSpectraMapToTheirValue) {
  for (SpectrumUse use : {SpectrumUse::kReflectance, SpectrumUse::kEmission}) {
    const Rgb c = spectrum_to_rgb({{400, 0.78f}, {500, 0.78f}, {600, 0.78f}, {700, 0.78f}}, use);
    EXPECT_NEAR(c.r, 0.78f, 1e-5f);
    EXPECT_NEAR(c.g, 0.78f, 1e-5f);
    EXPECT_NEAR(c.b, 0.78f, 1e-5f);
  }
}

TEST(MitsubaSpectrum, FitFollowsTheCieTable) {
  const std::string path = kCie + "CIE_xyz_1931_2deg.csv";
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data: " << path;
  const auto table = read_csv(path);
  ASSERT_GT(table.size(), 400u);
  double worst = 0;
  for (const auto& [nm, xyz] : table) {
    const Vec3 fit = cie_1931_fit(float(nm));
    worst = std::max({worst, std::abs(fit.x - xyz[0]), std::abs(fit.y - xyz[1]), std::abs(fit.z - xyz[2])});
  }
  EXPECT_LT(worst, 0.05);  // the fit's published accuracy, on functions that peak near 1.8
}

// The Cornell red wall's measured reflectance, converted with the tabulated observer and D65
// (rgb = M XYZ[s D65] / M XYZ[D65] channel by channel), against the converter's fit and black body.
TEST(MitsubaSpectrum, CornellRedAgreesWithTabulatedCieAndD65) {
  const std::string xyz_path = kCie + "CIE_xyz_1931_2deg.csv", d65_path = kCie + "CIE_std_illum_D65.csv";
  ASSERT_TRUE(std::filesystem::exists(xyz_path) && std::filesystem::exists(d65_path)) << "missing test data: " << kCie;
  const auto xyz = read_csv(xyz_path), d65 = read_csv(d65_path);
  std::vector<SpectrumSample> red;
  const float values[] = {0.04f, 0.046f, 0.048f, 0.053f, 0.049f, 0.05f, 0.053f, 0.055f, 0.057f, 0.056f, 0.059f,
                          0.057f, 0.061f, 0.061f, 0.06f, 0.062f, 0.062f, 0.062f, 0.061f, 0.062f, 0.06f, 0.059f,
                          0.057f, 0.058f, 0.058f, 0.058f, 0.056f, 0.055f, 0.056f, 0.059f, 0.057f, 0.055f, 0.059f,
                          0.059f, 0.058f, 0.059f, 0.061f, 0.061f, 0.063f, 0.063f, 0.067f, 0.068f, 0.072f, 0.08f,
                          0.09f, 0.099f, 0.124f, 0.154f, 0.192f, 0.255f, 0.287f, 0.349f, 0.402f, 0.443f, 0.487f,
                          0.513f, 0.558f, 0.584f, 0.62f, 0.606f, 0.609f, 0.651f, 0.612f, 0.61f, 0.65f, 0.638f,
                          0.627f, 0.62f, 0.63f, 0.628f, 0.642f, 0.639f, 0.657f, 0.639f, 0.635f, 0.642f};
  for (int i = 0; i < 76; ++i) red.push_back({400.0f + 4.0f * float(i), values[i]});
  auto value_at = [&](int nm) {  // linear between samples, constant beyond
    if (nm <= 400) return double(values[0]);
    if (nm >= 700) return double(values[75]);
    const int i = (nm - 400) / 4;
    const double t = (nm - 400 - 4 * i) / 4.0;
    return values[i] + t * (values[i + 1] - values[i]);
  };
  double s[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  for (const auto& [nm, cmf] : xyz) {
    const double illum = d65.at(nm)[0];
    for (int c = 0; c < 3; ++c) {
      s[c] += value_at(nm) * illum * cmf[std::size_t(c)];
      w[c] += illum * cmf[std::size_t(c)];
    }
  }
  const Rgb num = xyz_to_linear_srgb({float(s[0]), float(s[1]), float(s[2])});
  const Rgb den = xyz_to_linear_srgb({float(w[0]), float(w[1]), float(w[2])});
  const Rgb expected{num.r / den.r, num.g / den.g, num.b / den.b};
  const Rgb got = spectrum_to_rgb(red, SpectrumUse::kReflectance);
  // The analytic observer and the black body stand in for the tables: 0.013 apart in red.
  EXPECT_NEAR(got.r, expected.r, 0.02f);
  EXPECT_NEAR(got.g, expected.g, 0.02f);
  EXPECT_NEAR(got.b, expected.b, 0.02f);
  EXPECT_GT(got.r, 0.4f);  // it is red
  EXPECT_LT(got.g, 0.1f);
}

TEST(MitsubaSpectrum, SpectralCornellBoxLoads) {
  const std::string path = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-mitsuba-cbox/cbox.xml";
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data: " << path;
  const Scene s = load_mitsuba_file(path);
  for (const Material& m : s.materials)
    if (m.name == "light") {
      const Rgb r = std::get<Lambert>(m.bsdf).reflectance;  // a flat 0.78
      EXPECT_NEAR(r.r, 0.78f, 1e-5f);
      EXPECT_NEAR(r.b, 0.78f, 1e-5f);
    }
  ASSERT_EQ(s.lights.size(), 1u);
}

}  // namespace
}  // namespace radiant
