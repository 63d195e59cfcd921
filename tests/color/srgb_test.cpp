// The table-driven sRGB byte encoder gives srgb_encode_8bit's byte for every float it is asked:
// across [0, 1] on a fine grid, at each step's threshold and a float either side, and at the
// edges (negative, NaN, 1 and above).

#include "radiant/color/srgb.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

using namespace radiant;

TEST(Srgb, TheFastByteIsTheExactOneEverywhere) {
  int compared = 0;
  for (int i = 0; i <= 1 << 20; ++i) {
    const float x = float(i) / float(1 << 20);
    ASSERT_EQ(srgb_encode_8bit_fast(x), srgb_encode_8bit(x)) << x;
    ++compared;
  }
  // Around every step: bisect to it, then a few floats either side.
  for (int k = 1; k <= 255; ++k) {
    std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (srgb_encode_8bit(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
    }
    for (std::uint32_t b = hi - 3; b <= hi + 3; ++b) {
      const float x = std::bit_cast<float>(b);
      ASSERT_EQ(srgb_encode_8bit_fast(x), srgb_encode_8bit(x)) << "step " << k << ", " << x;
    }
  }
  for (const float x : {-1.0f, -0.0f, 0.0f, 1.0f, 1.5f, std::numeric_limits<float>::infinity(), std::nanf("")})
    EXPECT_EQ(srgb_encode_8bit_fast(x), srgb_encode_8bit(x)) << x;
  EXPECT_EQ(srgb_encode_8bit_fast(0.5f), 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 rounds up
  EXPECT_GT(compared, 1000000);
}
