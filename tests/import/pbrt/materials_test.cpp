// pbrt-v4 materials that map onto Radiant's glass models.

#include <gtest/gtest.h>

#include <string>

#include "radiant/import/pbrt/importer.h"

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

}  // namespace
}  // namespace radiant
