// The texture pyramid (image/mipmap.h): its levels, lookups and wrap modes.

#include "radiant/image/mipmap.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace radiant {
namespace {

// A width x height image whose red channel is x + 10 y at texel centres (x + 0.5, y + 0.5).
Film gradient(int width, int height) {
  Film f(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) f.at(x, y) = Rgb(float(x) + 10 * float(y), 1, 0);
  return f;
}

TEST(MipMap, LevelsHalveDownToOneTexelWhoseValueIsTheMean) {
  const MipMap m(gradient(8, 4));
  ASSERT_EQ(m.levels(), 4);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(m.width(1), 4);
  EXPECT_EQ(m.height(1), 2);
  EXPECT_EQ(m.width(3), 1);
  EXPECT_FLOAT_EQ(m.mean().r, 3.5f + 10 * 1.5f);  // the mean of x + 10 y
  const MipMap odd(gradient(5, 3));
  EXPECT_EQ(odd.levels(), 4);  // 5x3, 3x2, 2x1, 1x1
}

TEST(MipMap, BilinearReproducesALinearGradientExactly) {
  const MipMap m(gradient(16, 8));
  for (float s : {0.05f, 0.3f, 0.51f, 0.9f})
    for (float t : {0.1f, 0.5f, 0.85f}) {
      // Inside the texel centres, the interpolation of a linear function is that function.
      const float x = s * 16 - 0.5f, y = t * 8 - 0.5f;
      EXPECT_NEAR(m.bilinear(0, {s, t}, TextureWrap::kClamp).r, x + 10 * y, 1e-4f) << s << ", " << t;
    }
}

TEST(MipMap, WrapModesAtTheBorders) {
  const MipMap m(gradient(4, 4));
  const Vec2 left_of_image{-0.1f, 0.1f};  // texel x = -1 (0.4 texels left), row 0
  EXPECT_EQ(m.nearest(0, left_of_image, TextureWrap::kRepeat).r, 3);  // the last column
  EXPECT_EQ(m.nearest(0, left_of_image, TextureWrap::kMirror).r, 0);  // reflected: the first
  EXPECT_EQ(m.nearest(0, left_of_image, TextureWrap::kClamp).r, 0);
  EXPECT_EQ(m.nearest(0, {1.3f, 0.1f}, TextureWrap::kRepeat).r, 1);  // x = 5.2: column 1
  EXPECT_EQ(m.nearest(0, {1.3f, 0.1f}, TextureWrap::kMirror).r, 2);  // 4..7 run backwards: 5 -> 2
  EXPECT_EQ(m.nearest(0, {1.3f, 0.1f}, TextureWrap::kClamp).r, 3);
  // Far beyond the image and non-finite coordinates stay in range.
  EXPECT_EQ(m.nearest(0, {1e30f, 0.1f}, TextureWrap::kClamp).r, 3);
  EXPECT_GE(m.nearest(0, {-1e30f, 0.1f}, TextureWrap::kRepeat).r, 0);
  EXPECT_EQ(m.bilinear(0, {std::numeric_limits<float>::quiet_NaN(), 0.1f}, TextureWrap::kRepeat).g, 1);
}

TEST(MipMap, TrilinearTakesTheLevelOfTheFootprint) {
  const MipMap m(gradient(16, 16));
  // A footprint of one texel is the finest level; of the whole image, its mean.
  EXPECT_EQ(m.trilinear({0.5f, 0.5f}, 1.0f / 16, TextureWrap::kRepeat), m.bilinear(0, {0.5f, 0.5f}, TextureWrap::kRepeat));
  EXPECT_NEAR(m.trilinear({0.3f, 0.7f}, 1.0f, TextureWrap::kRepeat).r, m.mean().r, 1e-4f);
  EXPECT_NEAR(m.trilinear({0.3f, 0.7f}, 4.0f, TextureWrap::kRepeat).r, m.mean().r, 1e-4f);
  // Halfway (in log2) between levels 1 and 2: the average of their lookups.
  const float w = std::exp2(1.5f) / 16;
  const Rgb expected = (m.bilinear(1, {0.4f, 0.4f}, TextureWrap::kRepeat) + m.bilinear(2, {0.4f, 0.4f}, TextureWrap::kRepeat)) * 0.5f;
  EXPECT_NEAR(m.trilinear({0.4f, 0.4f}, w, TextureWrap::kRepeat).r, expected.r, 1e-4f);
}


// Stochastic filtering: over uniform choices, one probe per lookup averages to the
// deterministic mean of the probes and levels, whatever their number and blend.
TEST(MipMap, StochasticProbesAverageToTheFilteredLookup) {
  Film noise(64, 32);
  std::uint64_t state = 12345;
  for (Rgb& p : noise.pixels()) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    p = Rgb(float(state >> 40) * 0x1p-24f, 0.5f, 1);
  }
  const MipMap m(noise);
  for (const int n : {1, 3, 8})
    for (const float width : {0.005f, 0.03f, 0.07f}) {  // below a texel, and blends of levels 1-2 and 2-3
      const Vec2 first{0.31f, 0.42f}, step{0.011f, -0.004f};
      const Rgb exact = m.trilinear_probes(first, step, n, width, TextureWrap::kRepeat);
      const int choices = 4096;
      double sum = 0;
      for (int k = 0; k < choices; ++k)
        sum += m.trilinear_probes(first, step, n, width, TextureWrap::kRepeat, (float(k) + 0.5f) / choices).r;
      EXPECT_NEAR(sum / choices, exact.r, 2e-4) << "n " << n << " width " << width;
    }
}

}  // namespace
}  // namespace radiant
