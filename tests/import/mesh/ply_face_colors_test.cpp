// PLY face colours (ply_face_colors.h) through load_mesh_file with MeshFileOptions::face_colors:
// the colours Mitsuba calls "face_color", in ASCII and binary files, on triangles and polygons.

#include "radiant/import/mesh/ply_face_colors.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "radiant/color/srgb.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::TempDir;

namespace {

// Two unit squares side by side (x in [0, 1] and [1, 2]), quads sharing the edge x = 1.
const char* kTwoQuads = R"(ply
format ascii 1.0
element vertex 6
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
property uchar red
property uchar green
property uchar blue
end_header
0 0 0
1 0 0
2 0 0
0 1 0
1 1 0
2 1 0
4 0 1 4 3 255 0 0
4 1 2 5 4 0 128 255
)";

// Every triangle's three corners carry the colour of the face (square) it came from, told by
// its centroid's x.
void expect_face_colours(const TriangleMesh& m, Rgb left, Rgb right) {
  ASSERT_EQ(m.colors.size(), m.positions.size());
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    const float x = (m.vertex(f, 0).x + m.vertex(f, 1).x + m.vertex(f, 2).x) / 3;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m.colors[m.triangles[f][c]], x < 1 ? left : right) << "triangle " << f;
  }
}

}  // namespace

// 8-bit colours are decoded from sRGB, as Mitsuba reads them: 128 is 0.2158605. The two
// vertices on the shared edge are split, one per colour; normals stay smooth (all +z here).
TEST(PlyFaceColors, EachFaceGivesItsColourToItsCornersAndOnlyColourSeamsSplit) {
  const TempDir dir;
  const std::string path = dir.write("quads.ply", kTwoQuads);
  MeshFileOptions options;
  options.face_colors = true;
  const LoadedMesh loaded = load_mesh_file(path, options);
  const TriangleMesh& m = loaded.mesh;
  ASSERT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions.size(), 8u);
  expect_face_colours(m, Rgb(1, 0, 0), Rgb(0, srgb_decode(128.0f / 255), 1));
  EXPECT_NEAR(srgb_decode(128.0f / 255), 0.2158605f, 1e-6f);
  // Without the option the file has no vertex colours, and nothing is split.
  const LoadedMesh plain = load_mesh_file(path);
  EXPECT_TRUE(plain.mesh.colors.empty());
  EXPECT_EQ(plain.mesh.positions.size(), 6u);
}

// Mitsuba writes face attributes as floats named color_0, color_1, color_2 (linear), here in
// a binary file with a triangle and a quad.
TEST(PlyFaceColors, BinaryFloatColoursAsMitsubaWritesThem) {
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nproperty float color_0\n"
                    "property float color_1\nproperty float color_2\nend_header\n";
  const float vertices[15] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0.5f, 0};
  ply.append(reinterpret_cast<const char*>(vertices), sizeof vertices);
  auto face = [&](std::initializer_list<std::int32_t> corners, Rgb c) {
    ply.push_back(char(corners.size()));
    for (std::int32_t i : corners) ply.append(reinterpret_cast<const char*>(&i), 4);
    const float rgb[3] = {c.r, c.g, c.b};
    ply.append(reinterpret_cast<const char*>(rgb), sizeof rgb);
  };
  face({0, 1, 2, 3}, Rgb(0.25f, 0.5f, 0.75f));  // the unit square: x < 1 at its centroids
  face({1, 4, 2}, Rgb(0.125f, 0, 1));           // the triangle to its right
  const TempDir dir;
  MeshFileOptions options;
  options.face_colors = true;
  const LoadedMesh loaded = load_mesh_file(dir.write("mixed.ply", ply), options);
  ASSERT_EQ(loaded.mesh.triangle_count(), 3u);
  expect_face_colours(loaded.mesh, Rgb(0.25f, 0.5f, 0.75f), Rgb(0.125f, 0, 1));
}

// A colour that is not a number is an error naming the file and the face.
TEST(PlyFaceColors, ABadColourIsAnErrorNamingTheFace) {
  std::string text = kTwoQuads;
  text.replace(text.find("0 128 255"), 9, "0 x 255");
  const TempDir dir;
  MeshFileOptions options;
  options.face_colors = true;
  const std::string path = dir.write("bad.ply", text);
  try {
    load_mesh_file(path, options);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.ply"), std::string::npos) << what;
    EXPECT_NE(what.find("face 1: colour 'x' is not a number"), std::string::npos) << what;
  }
}
