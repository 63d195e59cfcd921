// The Beckmann distribution (material/beckmann.h) against its defining integrals, computed
// by brute force: projected D integrates to 1, and Smith's Lambda makes the visible
// microfacet area equal the macro surface's projected area, for every direction.

#include "radiant/material/beckmann.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sphere_integration.h"

namespace radiant {
namespace {

// Over the microfacet normals, fine enough for alpha 0.2.
template <class G>
double over_normals(G&& g) {
  return test::integrate_over_normals(g, 4000, 256);
}

TEST(Beckmann, ProjectedNormalsIntegrateToOne) {
  for (const float alpha : {0.2f, 0.5f, 1.0f}) {
    const Beckmann b{alpha};
    EXPECT_NEAR(over_normals([&](Vec3 h) { return double(b.D(h)) * h.z; }), 1, 2e-3) << alpha;
  }
}

// G1(wo) integral of max(0, wo.h) D(h) dh = cos theta_o: what makes Lambda Smith's.
TEST(Beckmann, SmithMaskingConservesTheProjectedArea) {
  for (const float alpha : {0.2f, 0.5f, 1.0f})
    for (const float theta : {0.0f, 40.0f, 70.0f, 85.0f}) {
      const Beckmann b{alpha};
      const Vec3 wo = test::direction_at(theta);
      const double visible = b.G1(wo) * over_normals([&](Vec3 h) { return double(b.D(h)) * std::max(0.0f, dot(wo, h)); });
      EXPECT_NEAR(visible, wo.z, 3e-3) << alpha << " at " << theta;
    }
}

}  // namespace
}  // namespace radiant
