// Line sources: PHYSICS.md, E = (I_l / d)(sin phi2 - sin phi1); an infinite line gives 2 I_l / d.

#include <gtest/gtest.h>

#include <cmath>

#include "light_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

namespace {

// A segment along x from -half to +half at height d above the receiver at the origin facing +y.
LineLight segment(float half, float d, float intensity = 1) {
  return {{-half, d, 0}, {half, d, 0}, Rgb(intensity)};
}

double closed_form(double half, double d, double intensity = 1) {
  const double s = half / std::sqrt(half * half + d * d);
  return intensity / d * 2 * s;
}

}  // namespace

TEST(LineLight, SegmentSeenFromTheFootOfThePerpendicular) {
  // I_l = d = 1, half-length 1: E = sqrt(2) = 1.41421.
  const LineLight line = segment(1, 1);
  const double e = estimate_irradiance(line, {0, 0, 0}, {0, 1, 0}, 1 << 16);
  EXPECT_NEAR(e, 1.41421, 2e-3);
}

TEST(LineLight, MonteCarloEstimateConvergesAsSamplesGrow) {
  // Off-centre receiver, tilted normal: the closed form is (I_l/d) integral of cos over phi.
  const LineLight line{{-0.5f, 1, 0}, {2, 1, 0}, Rgb(3)};
  const Vec3 normal = normalize(Vec3(0.4f, 1, 0));
  double exact = 0;  // midpoint rule along the line, 1e6 pieces
  for (int i = 0; i < 1000000; ++i) {
    const Vec3 p{-0.5f + 2.5f * float(i + 0.5) / 1e6f, 1, 0};
    const double r2 = length_squared(p);
    exact += 3 * std::max(0.0, double(dot(p, normal)) / std::sqrt(r2)) / r2 * 2.5e-6;
  }
  double previous = 1e9;
  for (int n : {16, 256, 4096, 65536}) {
    const double err = rms_error(line, {0, 0, 0}, normal, n, exact);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous, 2e-3 * exact);
}

TEST(LineLight, LongSegmentTendsToTwoIOverDAndFallsAsOneOverD) {
  // The estimator I_l (phi1 - phi0) cos(phi) / d has sigma ~ 1 per sample: 2^20 samples.
  constexpr int n = 1 << 20;
  for (float half : {10.0f, 100.0f, 1000.0f})
    EXPECT_NEAR(estimate_irradiance(segment(half, 1), {0, 0, 0}, {0, 1, 0}, n), closed_form(half, 1), 3e-3);
  EXPECT_NEAR(estimate_irradiance(segment(1000, 1), {0, 0, 0}, {0, 1, 0}, n), 2, 3e-3);
  // E(d) / E(2d) -> 2, not 4.
  const double e1 = estimate_irradiance(segment(1000, 1), {0, 0, 0}, {0, 1, 0}, n);
  const double e2 = estimate_irradiance(segment(1000, 2), {0, 0, 0}, {0, 1, 0}, n);
  EXPECT_NEAR(e1 / e2, 2, 0.01);
}

TEST(LineLight, PointsAlongItConvergeToTheLine) {
  const LineLight line = segment(1, 1);
  double previous = 1e9;
  for (int n : {1, 4, 16, 64}) {
    DeltaLights lights;
    lights.points = points_along(line, n);
    const double err = std::abs(irradiance_from(lights, {0, 0, 0}, {0, 1, 0}) - std::sqrt(2.0));
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(LineLight, SampledPointsFollowTheClaimedDensityAlongTheLine) {
  // Chi-square in 1D over the line parameter t; expected counts integrate pdf_along.
  const LineLight line{{-1, 0.3f, 0}, {3, 0.3f, 0}, Rgb(1)};
  const Vec3 receiver{0, 0, 0};
  const int bins = 40, n = 100000;
  std::vector<double> observed(bins, 0), expected(bins, 0);
  Rng rng(11, 3);
  for (int i = 0; i < n; ++i) {
    const LightSample s = line.sample_li(receiver, {0, 1, 0}, rng.next_vec2());
    ASSERT_TRUE(s.valid());
    const Vec3 p = receiver + s.wi * s.distance;
    const double t = (p.x + 1) / 4;
    observed[std::size_t(std::clamp(int(t * bins), 0, bins - 1))] += 1;
    // The value must be I_l / (r^2 p(l)): the estimator and the density agree.
    if (i < 100) {
      ASSERT_NEAR(s.value.r, 1 / (s.distance * s.distance * line.pdf_along(receiver, p)), 1e-3 * s.value.r);
    }
  }
  for (int b = 0; b < bins; ++b)
    for (int k = 0; k < 64; ++k) {
      const float x = -1 + 4 * (float(b) + (float(k) + 0.5f) / 64) / float(bins);
      expected[std::size_t(b)] += line.pdf_along(receiver, {x, 0.3f, 0}) * (4.0 / bins / 64) * n;
    }
  EXPECT_GT(chi_square_p_value(observed, expected), 0.01);
}

TEST(LineLight, PowerIsFourPiIlLength) {
  const LineLight line{{0, 0, 0}, {0, 3, 4}, Rgb(2)};
  EXPECT_NEAR(line.power().r, 4 * M_PI * 2 * 5, 1e-3);
}
