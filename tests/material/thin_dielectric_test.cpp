// A thin sheet of glass (material/thin_dielectric.h): the closed form of its reflectance
// against the bounces summed one by one, energy, symmetry, and its two delta lobes.

#include "radiant/material/thin_dielectric.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

// Light entering the sheet bounces between its faces: each arrival at a face transmits T and
// returns R. Reflected: R (first face), then T R T, T R R R T, ...; summed bounce by bounce.
float reflected_by_bounces(float r) {
  const float t = 1 - r;
  double sum = r, inside = t;  // the light inside, heading to the far face
  for (int k = 0; k < 2000; ++k) {
    inside *= r;          // returned by the far face
    sum += inside * t;    // leaves through the near face
    inside *= r;          // returned by the near face, heads to the far face again
  }
  return float(sum);
}

TEST(ThinDielectric, ReflectsTheSumOfItsInternalBounces) {
  const ThinDielectric sheet{1.5f};
  for (const float theta : {0.0f, 30.0f, 60.0f, 80.0f, 89.0f}) {
    const Vec3 wo = test::direction_at(theta);
    const float r = fresnel_dielectric(wo.z, 1.5f);
    EXPECT_NEAR(sheet.reflected(wo.z), reflected_by_bounces(r), 1e-5f) << theta;
    EXPECT_GT(sheet.reflected(wo.z), r) << theta;  // more than one face reflects
  }
  // At normal incidence, IOR 1.5: R = 0.04, R' = 2R / (1 + R) = 0.0769.
  EXPECT_NEAR(sheet.reflected(1), 2 * 0.04f / 1.04f, 1e-5f);
}

// Reflected and transmitted light add to all of it, the same from either side; the
// transmitted ray keeps its direction.
TEST(ThinDielectric, LosesNothingAndLooksTheSameFromBothSides) {
  const ThinDielectric sheet{1.33f};
  Rng rng(4);
  for (const float theta : {10.0f, 50.0f, 85.0f}) {
    const Vec3 wo = test::direction_at(theta, 30), back{wo.x, wo.y, -wo.z};
    EXPECT_FLOAT_EQ(sheet.reflected(wo.z), sheet.reflected(back.z));
    int reflections = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const BsdfSample s = sheet.sample(wo, rng.next_float(), rng.next_vec2());
      ASSERT_TRUE(s.valid());
      ASSERT_EQ(s.value, Rgb(1));
      if (s.wi.z > 0) {
        ++reflections;
        ASSERT_EQ(s.wi, mirror_about_normal(wo));
      } else {
        ASSERT_EQ(s.wi, -wo);
      }
    }
    EXPECT_NEAR(double(reflections) / n, sheet.reflected(wo.z), 0.005) << theta;
    EXPECT_EQ(sheet.albedo(wo), Rgb(1));
  }
}

}  // namespace
}  // namespace radiant
