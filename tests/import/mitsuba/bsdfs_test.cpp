// Mitsuba BSDFs that map onto Radiant's rough models.

#include <gtest/gtest.h>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/material/textured_bsdf.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

TEST(MitsubaBsdfs, RoughDielectricIsRoughGlass) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/><float name="int_ior" value="1.33"/>
        <float name="ext_ior" value="1"/><rgb name="specular_transmittance" value="0.9, 0.8, 0.7"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const auto& g = std::get<RoughDielectric>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_FLOAT_EQ(g.roughness, 0.2f);
  EXPECT_FLOAT_EQ(g.eta, 1.33f);
  EXPECT_EQ(g.specular_transmittance, Rgb(0.9f, 0.8f, 0.7f));
  EXPECT_EQ(g.specular_reflectance, Rgb(1));
  EXPECT_FALSE(has_reflectance(g));  // the tints are not a main colour that textures replace
  EXPECT_FALSE(g.beckmann);
  // Without alpha, Mitsuba's default 0.1; without a distribution, Mitsuba's Beckmann.
  ImportReport defaults;
  const Scene d = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="roughdielectric"/></shape></scene>)", "t.xml", "", &defaults);
  const auto& dg = std::get<RoughDielectric>(d.materials.at(d.meshes.at(0).face_material[0]).bsdf);
  EXPECT_FLOAT_EQ(dg.roughness, 0.1f);
  EXPECT_TRUE(dg.beckmann);
  EXPECT_TRUE(defaults.empty()) << defaults.warnings()[0];
}

TEST(MitsubaBsdfs, RoughConductorTakesTheBeckmannDistribution) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="beckmann"/>
        <float name="alpha" value="0.3"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const auto& c = std::get<Conductor>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_TRUE(c.beckmann);
  EXPECT_FLOAT_EQ(c.roughness, 0.3f);
}

TEST(MitsubaBsdfs, ThinDielectricIsAThinSheet) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="rectangle"><bsdf type="thindielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  EXPECT_FLOAT_EQ(std::get<ThinDielectric>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf).eta, 1.5f);
}

TEST(MitsubaBsdfs, AnisotropicRoughConductorKeepsBothAlphas) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="roughconductor"><string name="material" value="Cu"/><string name="distribution" value="ggx"/>
        <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const auto& c = std::get<Conductor>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_FALSE(c.beckmann);
  EXPECT_FLOAT_EQ(c.roughness, 0.05f);
  EXPECT_FLOAT_EQ(c.roughness_v, 0.3f);
  EXPECT_TRUE(c.anisotropic());
}

TEST(MitsubaBsdfs, PrincipledKeepsEveryParameter) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="principled"><rgb name="base_color" value="0.8, 0.4, 0.2"/><float name="roughness" value="0.3"/>
        <float name="anisotropic" value="0.4"/><float name="metallic" value="0.7"/><float name="specular" value="0.5"/>
        <float name="spec_tint" value="0.1"/><float name="sheen" value="0.2"/><float name="sheen_tint" value="0.3"/>
        <float name="clearcoat" value="0.6"/><float name="clearcoat_gloss" value="0.9"/></bsdf></shape>
      <shape type="sphere"><bsdf type="principledthin"><float name="spec_trans" value="0.5"/><float name="eta" value="1.33"/>
        <float name="diff_trans" value="1.5"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const auto& p = std::get<Principled>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_EQ(p.base_color, Rgb(0.8f, 0.4f, 0.2f));
  EXPECT_FLOAT_EQ(p.roughness, 0.3f);
  EXPECT_FLOAT_EQ(p.anisotropy, 0.4f);
  EXPECT_FLOAT_EQ(p.metallic, 0.7f);
  EXPECT_NEAR(p.eta, 1.5f, 1e-3f);  // specular 0.5 is F0 0.04
  EXPECT_FLOAT_EQ(p.spec_tint, 0.1f);
  EXPECT_FLOAT_EQ(p.sheen, 0.2f);
  EXPECT_FLOAT_EQ(p.sheen_tint, 0.3f);
  EXPECT_FLOAT_EQ(p.clearcoat, 0.6f);
  EXPECT_FLOAT_EQ(p.clearcoat_gloss, 0.9f);
  EXPECT_FALSE(s.materials.at(s.meshes.at(0).face_material[0]).two_sided);
  const auto& t = std::get<PrincipledThin>(s.materials.at(s.meshes.at(1).face_material[0]).bsdf);
  EXPECT_FLOAT_EQ(t.spec_trans, 0.5f);
  EXPECT_FLOAT_EQ(t.eta, 1.33f);
  EXPECT_FLOAT_EQ(t.diff_trans, 1.5f);
  EXPECT_EQ(t.base_color, Rgb(0.5f));
}

TEST(MitsubaBsdfs, BlendAndTwoSidedWithTwoBsdfsAreComposites) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="blendbsdf"><float name="weight" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.3"/></bsdf><bsdf type="conductor"/></bsdf></shape>
      <shape type="sphere"><bsdf type="twosided"><bsdf type="diffuse"/><bsdf type="roughconductor"/></bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const Material& blend = s.materials.at(s.meshes.at(0).face_material[0]);
  ASSERT_EQ(blend.parts.kind, MaterialParts::Kind::kBlend);
  EXPECT_FLOAT_EQ(blend.parts.weight, 0.3f);
  EXPECT_EQ(std::get<Lambert>(s.materials.at(std::size_t(blend.parts.a)).bsdf).reflectance, Rgb(0.1f, 0.2f, 0.3f));
  EXPECT_TRUE(std::holds_alternative<Mirror>(s.materials.at(std::size_t(blend.parts.b)).bsdf));
  const Material& card = s.materials.at(s.meshes.at(1).face_material[0]);
  ASSERT_EQ(card.parts.kind, MaterialParts::Kind::kSides);
  EXPECT_TRUE(std::holds_alternative<Lambert>(s.materials.at(std::size_t(card.parts.a)).bsdf));
  EXPECT_TRUE(std::holds_alternative<Conductor>(s.materials.at(std::size_t(card.parts.b)).bsdf));
  EXPECT_TRUE(s.materials.at(std::size_t(card.parts.b)).two_sided);  // seen from its own side
}

TEST(MitsubaBsdfs, AnisotropicRoughDielectric) {
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><sensor type="perspective"/>
      <shape type="sphere"><bsdf type="roughdielectric"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.2"/>
        </bsdf></shape></scene>)",
                                    "t.xml", "", &report);
  EXPECT_TRUE(report.empty()) << report.warnings()[0];
  const auto& g = std::get<RoughDielectric>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_FLOAT_EQ(g.roughness, 0.05f);
  EXPECT_FLOAT_EQ(g.roughness_v, 0.2f);
  EXPECT_TRUE(g.beckmann);
}

}  // namespace
}  // namespace radiant
