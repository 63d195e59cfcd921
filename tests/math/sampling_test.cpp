// Warps of math/sampling.h that no material or light test covers.

#include "radiant/math/sampling.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "radiant/math/rng.h"
#include "support/chi_square_distribution.h"

namespace radiant {
namespace {

// Uniform on the disk: 8 rings of equal area times 16 sectors, chi-square against equal counts.
TEST(ConcentricDisk, IsUniformOnTheUnitDisk) {
  constexpr int kRings = 8, kSectors = 16, kSamples = 256000;
  std::array<int, kRings * kSectors> counts{};
  Rng rng(7);
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 p = sample_concentric_disk(rng.next_vec2());
    const float r2 = p.x * p.x + p.y * p.y;
    ASSERT_LE(r2, 1 + 1e-6f);
    const int ring = std::min(kRings - 1, int(r2 * kRings));
    const double phi = std::atan2(double(p.y), double(p.x)) + kPi;
    const int sector = std::min(kSectors - 1, int(phi / (2 * kPi) * kSectors));
    ++counts[std::size_t(ring * kSectors + sector)];
  }
  const double expected = double(kSamples) / counts.size();
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_GT(test::chi_square_p_value(chi2, int(counts.size()) - 1), 1e-3) << "chi2 " << chi2;
}

TEST(ConcentricDisk, MapsTheSquaresCentreAndEdgesWhereItShould) {
  EXPECT_EQ(sample_concentric_disk({0.5f, 0.5f}), Vec2(0, 0));
  const Vec2 right = sample_concentric_disk({1, 0.5f}), top = sample_concentric_disk({0.5f, 1});
  EXPECT_NEAR(right.x, 1, 1e-6f);
  EXPECT_NEAR(right.y, 0, 1e-6f);
  EXPECT_NEAR(top.x, 0, 1e-6f);
  EXPECT_NEAR(top.y, 1, 1e-6f);
  const Vec2 corner = sample_concentric_disk({1, 1});  // the square's corner: the disk's rim at 45 degrees
  EXPECT_NEAR(corner.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(corner.y, std::sqrt(0.5f), 1e-6f);
}

}  // namespace
}  // namespace radiant
