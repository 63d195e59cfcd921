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
