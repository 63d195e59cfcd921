// The samplers: stratification of the Owen-scrambled Sobol points, and determinism.

#include "radiant/render/trace/sampler.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace radiant::trace;

TEST(Sobol, EveryPrefixOfPowerOfTwoPointsIsStratifiedInEveryDimensionPair) {
  // A (0,2)-sequence: 256 points fill each cell of a 16 x 16 grid exactly once, and also each
  // of the 256 x 1 and 1 x 256 strips; Owen scrambling keeps this for every pair and pixel.
  for (int pixel = 0; pixel < 3; ++pixel)
    for (int pair = 0; pair < 5; ++pair) {
      std::set<int> grid, columns, rows;
      for (std::uint32_t i = 0; i < 256; ++i) {
        PixelSampler s(pixel, 7 * pixel, i, 42, SamplerKind::kSobol);
        radiant::Vec2 u;
        for (int d = 0; d <= pair; ++d) u = s.get_2d();
        ASSERT_GE(u.x, 0.0f);
        ASSERT_LT(u.x, 1.0f);
        grid.insert(int(u.x * 16) * 16 + int(u.y * 16));
        columns.insert(int(u.x * 256));
        rows.insert(int(u.y * 256));
      }
      EXPECT_EQ(grid.size(), 256u) << "pixel " << pixel << " pair " << pair;
      EXPECT_EQ(columns.size(), 256u);
      EXPECT_EQ(rows.size(), 256u);
    }
}

TEST(Sobol, FastPathsEqualTheDefinition) {
  // owen_sobol_2d skips reversals that cancel and reads dimension 1 from reversed tables; it
  // must equal the plain construction: Owen-scramble the index, then each Sobol coordinate.
  auto dimension1 = [](std::uint32_t index) {  // the Pascal matrix mod 2, bit by bit
    std::uint32_t r = 0, v = 1u << 31;
    for (int k = 0; k < 32; ++k, v ^= v >> 1)
      if ((index >> k) & 1u) r ^= v;
    return r;
  };
  radiant::Rng rng(3, 5);
  for (int n = 0; n < 100000; ++n) {
    const std::uint32_t index = rng.next_u32(), pixel_seed = rng.next_u32(), pair = rng.next_u32() % 64;
    const PairSeeds seeds = pair_seeds(pixel_seed, pair);
    float x, y;
    owen_sobol_2d(reverse_bits(index), seeds, x, y);
    const std::uint32_t i = owen_scramble(index, seeds.shuffle);
    ASSERT_EQ(x, to_unit_float(owen_scramble(sobol_dimension0(i), seeds.x)));
    ASSERT_EQ(y, to_unit_float(owen_scramble(dimension1(i), seeds.y)));
    ASSERT_EQ(owen_sobol_1d(reverse_bits(index), seeds), x);
  }
}

TEST(Sobol, DimensionPairsAndPixelsAreDecorrelated) {
  // Without per-pair index shuffling, pair 0 and pair 1 would repeat the same points.
  int same_pairs = 0, same_pixels = 0;
  for (std::uint32_t i = 0; i < 64; ++i) {
    PixelSampler a(3, 4, i, 1, SamplerKind::kSobol);
    const radiant::Vec2 p0 = a.get_2d(), p1 = a.get_2d();
    same_pairs += p0 == p1;
    PixelSampler b(4, 4, i, 1, SamplerKind::kSobol);
    same_pixels += b.get_2d() == p0;
  }
  EXPECT_EQ(same_pairs, 0);
  EXPECT_EQ(same_pixels, 0);
}

TEST(Independent, IsDeterministicPerPixelSampleAndUniform) {
  PixelSampler a(10, 20, 3, 9), b(10, 20, 3, 9);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.get_1d(), b.get_1d());
  // Mean and variance of many streams' first numbers: 1/2 and 1/12.
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const float u = PixelSampler(i % 100, i / 100, 0, 1).get_1d();
    sum += u;
    sum2 += double(u) * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.003);
}
