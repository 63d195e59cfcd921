// pbrt-v4 materials that map onto Radiant's glass models.

#include <gtest/gtest.h>

#include <string>

#include "radiant/import/pbrt/importer.h"
#include "radiant/material/conductor_ior.h"

namespace radiant {
namespace {

const Bsdf& bsdf_of(const PbrtImport& p) { return p.scene.materials.at(p.scene.meshes.at(0).face_material[0]).bsdf; }

const std::string kTriangle = "Shape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  0 1 0] \"integer indices\" [0 1 2]\n";

TEST(PbrtMaterials, ThinDielectricIsAThinSheet) {
  const PbrtImport p = import_pbrt("Camera \"perspective\"\nWorldBegin\nMaterial \"thindielectric\" \"float eta\" 1.45\n" + kTriangle,
                                   "t.pbrt", "");
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  EXPECT_FLOAT_EQ(std::get<ThinDielectric>(bsdf_of(p)).eta, 1.45f);
}

// uroughness along dpdu, vroughness along dpdv, each remapped (alpha = sqrt(roughness)).
TEST(PbrtMaterials, ConductorKeepsAnisotropicRoughness) {
  const PbrtImport p = import_pbrt("Camera \"perspective\"\nWorldBegin\nMaterial \"conductor\" \"float uroughness\" 0.01 "
                                   "\"float vroughness\" 0.16\n" + kTriangle, "t.pbrt", "");
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  const auto& c = std::get<Conductor>(bsdf_of(p));
  EXPECT_FLOAT_EQ(c.roughness, 0.1f);
  EXPECT_FLOAT_EQ(c.roughness_v, 0.4f);
}

// pbrt-v4's layered materials keep every parameter of their random walks.
TEST(PbrtMaterials, CoatedDiffuseAndCoatedConductor) {
  const std::string head = "Camera \"perspective\"\nWorldBegin\n";
  const PbrtImport d = import_pbrt(head + "Material \"coateddiffuse\" \"rgb reflectance\" [0.5 0.1 0.1] \"float roughness\" 0.09 "
                                   "\"float eta\" 1.4 \"float thickness\" 0.2 \"rgb albedo\" [0.3 0.4 0.5] \"float g\" 0.25 "
                                   "\"integer maxdepth\" 20 \"integer nsamples\" 2\n" + kTriangle, "t.pbrt", "");
  EXPECT_TRUE(d.report.empty()) << d.report.warnings()[0];
  const auto& p = std::get<CoatedDiffuse>(bsdf_of(d));
  EXPECT_EQ(p.reflectance, Rgb(0.5f, 0.1f, 0.1f));
  EXPECT_NEAR(p.roughness, 0.3f, 1e-6f);
  EXPECT_NEAR(p.eta, 1.4f, 1e-6f);
  EXPECT_FLOAT_EQ(p.thickness, 0.2f);
  EXPECT_EQ(p.medium_albedo, Rgb(0.3f, 0.4f, 0.5f));
  EXPECT_FLOAT_EQ(p.g, 0.25f);
  EXPECT_EQ(p.max_depth, 20);
  EXPECT_EQ(p.samples, 2);
  const PbrtImport c = import_pbrt(head + "Material \"coatedconductor\" \"float interface.roughness\" 0.04 "
                                   "\"float interface.eta\" 1.6 \"spectrum conductor.eta\" \"metal-Au-eta\" "
                                   "\"spectrum conductor.k\" \"metal-Au-k\" \"float conductor.uroughness\" 0.01 "
                                   "\"float conductor.vroughness\" 0.09\n" + kTriangle, "t.pbrt", "");
  EXPECT_TRUE(c.report.empty()) << c.report.warnings()[0];
  const auto& m = std::get<CoatedConductor>(bsdf_of(c));
  EXPECT_NEAR(m.interface_roughness, 0.2f, 1e-6f);
  EXPECT_NEAR(m.interface_eta, 1.6f, 1e-6f);
  EXPECT_EQ(m.conductor.eta, find_conductor_ior("gold")->eta);
  EXPECT_NEAR(m.conductor.roughness, 0.1f, 1e-6f);
  EXPECT_NEAR(m.conductor.roughness_v, 0.3f, 1e-6f);
  const PbrtImport plain = import_pbrt(head + "Material \"coatedconductor\"\n" + kTriangle, "t.pbrt", "");
  const auto& defaults = std::get<CoatedConductor>(bsdf_of(plain));
  EXPECT_EQ(defaults.conductor.k, find_conductor_ior("copper")->k);
  EXPECT_EQ(defaults.interface_roughness, 0);
  EXPECT_FLOAT_EQ(defaults.thickness, 0.01f);
}

TEST(PbrtMaterials, DielectricKeepsAnisotropicRoughness) {
  const PbrtImport p = import_pbrt("Camera \"perspective\"\nWorldBegin\nMaterial \"dielectric\" \"float uroughness\" 0.04 "
                                   "\"float vroughness\" 0.25\n" + kTriangle, "t.pbrt", "");
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  const auto& g = std::get<RoughDielectric>(bsdf_of(p));
  EXPECT_NEAR(g.roughness, 0.2f, 1e-6f);
  EXPECT_NEAR(g.roughness_v, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace radiant
