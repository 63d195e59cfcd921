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

}  // namespace
}  // namespace radiant
