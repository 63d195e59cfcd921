#include "radiant/image/tonemap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace radiant;

TEST(Tonemap, EachStopDoublesTheValue) {
  const Rgb c{0.1f, 0.5f, 2.0f};
  EXPECT_EQ(apply_exposure(c, 0), c);
  EXPECT_EQ(apply_exposure(c, 1), c * 2.0f);
  EXPECT_EQ(apply_exposure(c, 3), c * 8.0f);
  EXPECT_EQ(apply_exposure(c, -2), c * 0.25f);
  EXPECT_NEAR(exposure_scale(0.5f), std::sqrt(2.0f), 1e-6);
}

TEST(Tonemap, ClampKeepsTheUnitRangeAndZeroesNaN) {
  EXPECT_EQ(clamp_unit(Rgb(-0.5f, 0.25f, 7.0f)), Rgb(0.0f, 0.25f, 1.0f));
  EXPECT_EQ(clamp_unit(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_EQ(clamp_unit(std::numeric_limits<float>::infinity()), 1.0f);
}

// The ACES fit's fixed points: black stays black, greys stay grey, the curve rises strictly
// with the input, mid grey and 1 land where the published rational curve puts them
// ((x (x + 0.0245786) - 0.000090537) / (x (0.983729 x + 0.432951) + 0.238081): 0.18 -> 0.1056,
// 1 -> 0.6191), it never exceeds 1, and it reaches white only at 25.7 (where the curve
// crosses 1), 4.7 stops above the clamp's white.
TEST(Tonemap, AcesFittedKeepsBlackAndGreyAndRollsOffBelowOne) {
  const auto aces = [](float v) { return tone_map(Rgb(v), ToneCurve::kAcesFitted); };
  EXPECT_EQ(aces(0).r, 0.0f);
  EXPECT_EQ(aces(-1).g, 0.0f);
  EXPECT_NEAR(aces(0.18f).g, 0.1056f, 5e-4f);
  float last = 0;
  for (float v = 0.01f; v < 64; v *= 1.05f) {
    const Rgb c = aces(v);
    EXPECT_NEAR(c.r, c.g, 1e-4f) << v;  // grey in, grey out
    EXPECT_NEAR(c.b, c.g, 1e-4f) << v;
    EXPECT_LE(c.g, 1.0f) << v;
    if (c.g < 1) {
      EXPECT_GT(c.g, last) << "not rising at " << v;
    }
    last = c.g;
  }
  EXPECT_NEAR(aces(1).g, 0.6191f, 1e-3f);
  EXPECT_LT(aces(25).g, 1.0f);
  EXPECT_GT(aces(25).g, 0.999f);
  EXPECT_EQ(aces(26).g, 1.0f);
  // A bright saturated colour desaturates instead of clipping to pure primaries.
  const Rgb red = tone_map(Rgb(8, 0.5f, 0.5f), ToneCurve::kAcesFitted);
  EXPECT_GT(red.r, red.g);
  EXPECT_GT(red.g, 0.05f);
  EXPECT_EQ(tone_map(Rgb(std::nanf(""), 0.5f, 0.5f), ToneCurve::kAcesFitted).r, 0.0f);
}

TEST(Tonemap, CurvesByName) {
  EXPECT_EQ(tone_curve_named("clamp"), ToneCurve::kClamp);
  EXPECT_EQ(tone_curve_named("aces"), ToneCurve::kAcesFitted);
  EXPECT_FALSE(tone_curve_named("agx"));
  for (const ToneCurve c : {ToneCurve::kClamp, ToneCurve::kAcesFitted}) EXPECT_EQ(tone_curve_named(tone_curve_name(c)), c);
  EXPECT_EQ(tone_map(Rgb(2, 0.5f, -1), ToneCurve::kClamp), Rgb(1, 0.5f, 0));
}
