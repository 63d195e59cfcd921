// Composite materials (material_choice.h): the ray tracer's pick of one part has the blend's
// probabilities, nested blends and sides resolve, the blending renderers' weights sum to 1,
// and loaders' cycles and dangling parts are caught.

#include "radiant/material/material_choice.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace radiant {
namespace {

Material leaf(const std::string& name) {
  Material m;
  m.name = name;
  return m;
}
Material blend(int a, int b, float w, int texture = -1) {
  Material m;
  m.name = "blend";
  m.parts = {MaterialParts::Kind::kBlend, a, b, w, texture};
  return m;
}
Material sides(int front, int back) {
  Material m;
  m.name = "sides";
  m.parts = {MaterialParts::Kind::kSides, front, back};
  return m;
}

// The fraction of u in [0, 1) that picks each leaf, on a fine grid.
std::map<std::string, double> pick_fractions(const std::vector<Material>& all, std::size_t top, bool behind,
                                             const std::vector<Texture>& textures = {}) {
  std::map<std::string, double> out;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    out[choose_material(all, textures, all[top], behind, {0.5f, 0.5f}, UvFootprint{}, (float(i) + 0.5f) / float(n)).name] += 1.0 / n;
  return out;
}

TEST(MaterialChoice, PicksEachPartWithItsWeightThroughNestedBlends) {
  // 0: a, 1: b, 2: c; 3 = blend(a, b, 0.25); 4 = blend(3, c, 0.6)
  const std::vector<Material> all = {leaf("a"), leaf("b"), leaf("c"), blend(0, 1, 0.25f), blend(3, 2, 0.6f)};
  const auto f = pick_fractions(all, 4, false);
  EXPECT_NEAR(f.at("a"), 0.4 * 0.75, 1e-4);
  EXPECT_NEAR(f.at("b"), 0.4 * 0.25, 1e-4);
  EXPECT_NEAR(f.at("c"), 0.6, 1e-4);
  std::map<std::string, double> w;
  for_each_part(all, {}, all[4], false, {0.5f, 0.5f}, UvFootprint{}, [&](const Material& m, float weight) { w[m.name] += weight; });
  EXPECT_NEAR(w.at("a"), 0.3, 1e-6);
  EXPECT_NEAR(w.at("b"), 0.1, 1e-6);
  EXPECT_NEAR(w.at("c"), 0.6, 1e-6);
}

TEST(MaterialChoice, WeightsZeroAndOneAreThePartsAndATextureGivesTheWeight) {
  const std::vector<Texture> textures = {ConstantTexture{Rgb(0.2f, 0.3f, 0.4f)}};  // mean 0.3
  const std::vector<Material> all = {leaf("a"), leaf("b"), blend(0, 1, 0), blend(0, 1, 1), blend(0, 1, 0.9f, 0)};
  EXPECT_NEAR(pick_fractions(all, 2, false).at("a"), 1, 1e-9);
  EXPECT_NEAR(pick_fractions(all, 3, false).at("b"), 1, 1e-9);
  EXPECT_NEAR(pick_fractions(all, 4, false, textures).at("b"), 0.3, 1e-4);  // the texture, not 0.9
}

TEST(MaterialChoice, SidesShowTheFrontOrTheBack) {
  const std::vector<Material> all = {leaf("front"), leaf("back"), blend(1, 0, 0.5f), sides(0, 2)};
  EXPECT_NEAR(pick_fractions(all, 3, false).at("front"), 1, 1e-9);
  const auto behind = pick_fractions(all, 3, true);  // the back is itself a blend
  EXPECT_NEAR(behind.at("back"), 0.5, 1e-4);
  EXPECT_NEAR(behind.at("front"), 0.5, 1e-4);
}

TEST(MaterialChoice, CyclesAndMissingPartsAreProblems) {
  EXPECT_EQ(composite_problem({leaf("a"), leaf("b"), blend(0, 1, 0.5f)}), "");
  std::vector<Material> cycle = {leaf("a"), blend(0, 2, 0.5f), blend(1, 0, 0.5f)};
  cycle[1].name = "x";
  EXPECT_NE(composite_problem(cycle).find("contains itself"), std::string::npos);
  EXPECT_NE(composite_problem({leaf("a"), blend(0, 7, 0.5f)}).find("does not exist"), std::string::npos);
  // A cycle a loader let through still ends: at the composite, after kMaxCompositeDepth steps.
  const Material& end = choose_material(cycle, {}, cycle[1], false, {0, 0}, UvFootprint{}, 0.99f);
  EXPECT_TRUE(end.name == "x" || end.name == "blend" || end.name == "a");
}

}  // namespace
}  // namespace radiant
