// Mitsuba's <texture type="mesh_attribute"> named face_color: a PLY's per-face colours give
// each face its colour (the mesh's vertices split where colours meet).

#include <gtest/gtest.h>

#include <filesystem>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/material/textured_bsdf.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const char* kTwoTriangles = R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
property float r
property float g
property float b
end_header
0 0 0
1 0 0
0 1 0
1 1 0
3 0 1 2 0.5 0.25 0
3 1 3 2 0 0.75 1
)";

TEST(MitsubaMeshAttribute, FaceColorGivesEachFaceOfAPlyItsColour) {
  const test::TempDir dir;
  dir.write("tris.ply", kTwoTriangles);
  ImportReport report;
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <bsdf type="diffuse" id="painted"><texture type="mesh_attribute" name="reflectance">
        <string name="name" value="face_color"/></texture></bsdf>
      <shape type="ply"><string name="filename" value="tris.ply"/><ref id="painted"/></shape></scene>)",
                                    (std::filesystem::path(dir.path()) / "t.xml").string(), dir.path(), &report);
  ASSERT_EQ(s.meshes.size(), 1u);
  const TriangleMesh& m = s.meshes[0];
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.positions.size(), 6u);  // the diagonal's two vertices, once per face
  const Material& material = s.materials.at(m.face_material[0]);
  EXPECT_TRUE(material.maps.vertex_colors);
  const Rgb expected[2] = {Rgb(0.5f, 0.25f, 0), Rgb(0, 0.75f, 1)};
  for (std::size_t f = 0; f < 2; ++f) {
    // The face whose centroid is nearer the origin is the file's first.
    const Vec3 centroid = (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) / 3.0f;
    const Rgb want = centroid.x + centroid.y < 1 ? expected[0] : expected[1];
    for (int c = 0; c < 3; ++c) {
      const Rgb colour = m.colors.at(m.triangles[f][c]);
      EXPECT_EQ(colour, want);
      // The BSDF there takes it as its reflectance.
      EXPECT_EQ(std::get<Lambert>(bsdf_at(material, s.textures, {0, 0}, {}, &colour)).reflectance, want);
    }
  }
  for (const std::string& w : report.warnings()) EXPECT_EQ(w.find("face_color"), std::string::npos) << w;
}

// A shape whose file has no face colours is said in the one warning line.
TEST(MitsubaMeshAttribute, FaceColorOfAFileWithoutThemIsCounted) {
  const test::TempDir dir;
  std::string plain = kTwoTriangles;
  for (const std::string cut : {"property float r\nproperty float g\nproperty float b\n", " 0.5 0.25 0", " 0 0.75 1"})
    plain.erase(plain.find(cut), cut.size());
  dir.write("plain.ply", plain);
  ImportReport report;
  load_mitsuba_text(R"(<scene version="3.0.0"><shape type="ply"><string name="filename" value="plain.ply"/>
      <bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="face_color"/></texture></bsdf>
      </shape></scene>)", (std::filesystem::path(dir.path()) / "t.xml").string(), dir.path(), &report);
  std::string lines;
  for (const std::string& w : report.warnings()) lines += w + "\n";
  EXPECT_NE(lines.find("shape 'ply': 'face_color' of a file without face colours"), std::string::npos) << lines;
}

}  // namespace
}  // namespace radiant
