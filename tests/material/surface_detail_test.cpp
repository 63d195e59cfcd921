// Normal and bump maps against their closed forms, and the shading-normal safety rule.

#include "radiant/material/surface_detail.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/geometry/shapes.h"
#include "radiant/math/rng.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const UvTangents kFlat{{2, 0, 0}, {0, 2, 0}};  // a 2 x 2 quad in the z = 0 plane, u along x
constexpr Vec3 kUp{0, 0, 1};

TEST(NormalMap, MidColourDecodesToTheUnperturbedNormalExactly) {
  EXPECT_EQ(normal_mapped(kUp, kFlat, Rgb(0.5f, 0.5f, 1)), kUp);
  const Vec3 tilted = normalize(Vec3(1, 2, 3));
  EXPECT_EQ(normal_mapped(tilted, {{1, 0, 0}, {0, 1, 0}}, Rgb(0.5f, 0.5f, 1)), tilted);
}

TEST(NormalMap, ColourEncodesTheNormalInTheTangentFrame) {
  const float s = std::sin(radians(20)), c = std::cos(radians(20));
  test::expect_near(normal_mapped(kUp, kFlat, Rgb((s + 1) / 2, 0.5f, (c + 1) / 2)), {s, 0, c});
  test::expect_near(normal_mapped(kUp, kFlat, Rgb(0.5f, (s + 1) / 2, (c + 1) / 2)), {0, s, c});
  // Mirrored uvs (v running down): the bitangent follows dpdv.
  test::expect_near(normal_mapped(kUp, {{2, 0, 0}, {0, -2, 0}}, Rgb(0.5f, (s + 1) / 2, (c + 1) / 2)), {0, -s, c});
  // A tangent that is not perpendicular to the normal is made so first.
  test::expect_near(normal_mapped(kUp, {{2, 0, 1}, {0, 2, 0}}, Rgb((s + 1) / 2, 0.5f, (c + 1) / 2)), {s, 0, c});
}

TEST(BumpMap, ALinearRampTiltsTheNormalByItsSlope) {
  // h = k u over a quad 2 wide: the displaced surface rises k over 2, so it tilts by atan(k/2)
  // away from +x.
  const float k = 0.7f, angle = std::atan(k / 2);
  test::expect_near(bumped(kUp, kFlat, k, 0), {-std::sin(angle), 0, std::cos(angle)});
  test::expect_near(bumped(kUp, kFlat, 0, k), {0, -std::sin(angle), std::cos(angle)});
  EXPECT_EQ(bumped(kUp, kFlat, 0, 0), kUp);
}

TEST(BumpMap, FiniteDifferencesOfALinearImageRampGiveItsSlope) {
  Film ramp(64, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 64; ++x) ramp.at(x, y) = Rgb((float(x) + 0.5f) / 64);  // h = u
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(ramp);
  t.wrap = TextureWrap::kClamp;
  std::vector<Texture> textures{t};
  Material m;
  m.maps.bump = 0;
  m.maps.bump_scale = 0.7f;
  const float angle = std::atan(0.7f / 2);
  for (float u : {0.2f, 0.5f, 0.8f})
    test::expect_near(detail_normal(m, textures, {u, 0.5f}, {}, kUp, kFlat), {-std::sin(angle), 0, std::cos(angle)}, 1e-3f);
}

TEST(UvTangents, SolveTheTrianglesUvToSurfaceMap) {
  TriangleMesh quad = make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});  // uvs (0,0) .. (1,1)
  for (std::uint32_t f = 0; f < 2; ++f) {
    const UvTangents t = uv_tangents(quad, f);
    test::expect_near(t.dpdu, {2, 0, 0});
    test::expect_near(t.dpdv, {0, 2, 0});
  }
}

// Random bent normals and view directions: the result always sees wo and reflects it above
// the surface, and a normal that already does is left alone.
TEST(ShadingNormalSafety, TheMirroredViewDirectionStaysAboveTheSurface) {
  Rng rng(7);
  auto random_unit = [&] {
    while (true) {
      const Vec3 v{2 * rng.next_float() - 1, 2 * rng.next_float() - 1, 2 * rng.next_float() - 1};
      if (length_squared(v) > 1e-4f && length_squared(v) <= 1) return normalize(v);
    }
  };
  int changed = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 ng = random_unit();
    Vec3 ns = random_unit();
    if (dot(ns, ng) < 0) ns = -ns;
    const Vec3 wo = random_unit();
    const Vec3 n = keep_reflection_above(ns, ng, wo);
    const float side = dot(wo, ng) < 0 ? -1.0f : 1.0f;
    ASSERT_NEAR(length(n), 1, 1e-4f);
    ASSERT_GE(dot(n, ng), -1e-5f) << "the result stays on the stored normals' side";
    ASSERT_GT(dot(wo, n * side), 0);
    const float threshold = std::min(0.01f, 0.9f * std::abs(dot(wo, ng)));
    ASSERT_GE(dot(reflect(wo, n * side), ng * side), threshold * 0.999f);
    const bool was_valid = dot(wo, ns * side) > 0 && dot(reflect(wo, ns * side), ng * side) >= threshold;
    if (was_valid) {
      ASSERT_EQ(n, ns);
    } else {
      ++changed;
      // The least turn: no more than a fine bisection along the great circle needs.
      auto valid = [&](Vec3 m) { return dot(wo, m * side) > 0 && dot(reflect(wo, m * side), ng * side) >= threshold; };
      float bad = 0, good = 1;
      for (int k = 0; k < 40; ++k) {
        const float mid = (bad + good) / 2;
        (valid(normalize(ns * (1 - mid) + ng * mid)) ? good : bad) = mid;
      }
      const Vec3 least = normalize(ns * (1 - good) + ng * good);
      ASSERT_GE(dot(n, ns), dot(least, ns) - 1e-4f) << "turned further than it needs to";
    }
  }
  EXPECT_GT(changed, 1000);  // the random normals are bent enough to need the rule often
}

}  // namespace
}  // namespace radiant
