// sincos_turns against double-precision sin and cos.

#include "radiant/math/turns.h"

#include <gtest/gtest.h>

#include <cmath>

using radiant::sincos_turns;

TEST(SinCosTurns, MatchesDoublePrecisionOverTheSamplersRange) {
  // Every 2^-22 of a turn in [0, 1): what the warps get from 24-bit uniform numbers.
  double worst = 0;
  for (int i = 0; i < (1 << 22); ++i) {
    const float u = float(i) * 0x1p-22f;
    const auto sc = sincos_turns(u);
    const double phi = 2 * M_PI * double(u);
    worst = std::max({worst, std::abs(sc.sin - std::sin(phi)), std::abs(sc.cos - std::cos(phi))});
  }
  // libm's float sincos is within ~6e-8 here; a lost quadrant or a wrong sign would be ~1,
  // a missing polynomial term ~3e-7 (sine) or ~2.5e-6 (cosine).
  EXPECT_LT(worst, 2.5e-7);
}

TEST(SinCosTurns, QuadrantsSignsAndNegativeTurns) {
  for (float u : {0.0f, 0.125f, 0.25f, 0.375f, 0.5f, 0.625f, 0.75f, 0.875f, 0.999f, -0.3f, -0.875f, 1.25f, 7.6f}) {
    const auto sc = sincos_turns(u);
    const double phi = 2 * M_PI * double(u);
    EXPECT_NEAR(sc.sin, std::sin(phi), 1e-6) << u;
    EXPECT_NEAR(sc.cos, std::cos(phi), 1e-6) << u;
    EXPECT_NEAR(sc.sin * sc.sin + sc.cos * sc.cos, 1.0f, 1e-6f) << u;
  }
}
