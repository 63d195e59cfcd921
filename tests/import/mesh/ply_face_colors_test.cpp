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

namespace {

// The error loading `text` (a PLY file written as bad.ply) with face colours, or "".
std::string face_colour_error(const std::string& text) {
  const TempDir dir;
  MeshFileOptions options;
  options.face_colors = true;
  try {
    load_mesh_file(dir.write("bad.ply", text), options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// kTwoQuads with its text `from` replaced by `to`.
std::string two_quads_with(const std::string& from, const std::string& to) {
  std::string text = kTwoQuads;
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

// An ASCII face is one line, as assimp reads it: a line short of a value must not take the
// next face's first value (which left face 1 a list of no corners coloured (3, 2, 0)), and a
// value left over is no face. Each error names the file, its line and the face. The header
// is 12 lines, the vertices 6: face 0 is line 19, face 1 line 20.
TEST(PlyFaceColors, AMalformedAsciiFaceLineIsAnErrorNamingTheLineAndTheFace) {
  struct Case { std::string text, where, what; };
  const Case cases[] = {
      {two_quads_with("255 0 0\n", "255 0\n"), "bad.ply:19: face 0", "the line ends before its 'blue'"},
      {two_quads_with("255 0 0\n", "255 0 0 7\n"), "bad.ply:19: face 0", "more values than its properties ('7'"},
      {two_quads_with("4 1 2 5 4", "9 1 2 5 4"), "bad.ply:20: face 1", "the line ends inside its list 'vertex_indices' of 9 entries"},
      {kTwoQuads + std::string("255\n"), "bad.ply:21", "values left over after the last element ('255')"},
      {two_quads_with("0 128 255", "0 300 255"), "bad.ply:20: face 1", "colour 300 is outside the range of uchar (0 to 255)"},
      {two_quads_with("0 128 255", "0 -5 255"), "bad.ply:20: face 1", "colour -5 is outside the range of uchar"},
      {two_quads_with("0 128 255", "0 12.5 255"), "bad.ply:20: face 1", "colour '12.5' is not an integer (its type is uchar)"},
      {two_quads_with("4 1 2 5 4", "2 1 2"), "bad.ply:20: face 1", "a face needs 3 or more corners, not 2"},
      {two_quads_with("0 0 0\n1 0 0\n", "0 0 0 1\n0 0\n"), "bad.ply:13: element 'vertex' 0", "more values"},
  };
  for (const Case& c : cases) {
    const std::string e = face_colour_error(c.text);
    EXPECT_NE(e.find(c.where), std::string::npos) << c.what << ": " << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << c.what << ": " << e;
  }
  // Float colours: negative or not finite is refused (above 1 is clamped, as before).
  std::string floats = kTwoQuads;
  for (const char* p : {"red", "green", "blue"})
    floats.replace(floats.find(std::string("uchar ") + p), 5, "float");
  EXPECT_EQ(face_colour_error(floats), "");  // 255 and 128 clamp to 1
  EXPECT_NE(face_colour_error([&] {
              std::string t = floats;
              t.replace(t.find("0 128 255"), 9, "0 -0.5 1");
              return t;
            }()).find("bad.ply:20: face 1: its colour -0.5 is negative"),
            std::string::npos);
  EXPECT_NE(face_colour_error([&] {
              std::string t = floats;
              t.replace(t.find("0 128 255"), 9, "0 inf 1");
              return t;
            }()).find("face 1: its colour is not finite"),
            std::string::npos);
  // Lines as assimp reads them: one blank line between faces is skipped, CRLF line ends and a
  // missing final newline are fine; a second blank line, or a line of spaces, is an element
  // of no values (assimp would make a face of one corner of it).
  EXPECT_EQ(face_colour_error(two_quads_with("4 1 2 5 4 0 128 255\n", "\n4 1 2 5 4 0 128 255")), "");
  std::string crlf;
  for (const char c : std::string(kTwoQuads)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(face_colour_error(crlf), "");
  for (const char* gap : {"\n\n", "\n  \n", "  \n"}) {
    const std::string e = face_colour_error(two_quads_with("4 1 2 5 4 0 128 255\n", gap + std::string("4 1 2 5 4 0 128 255\n")));
    EXPECT_NE(e.find("bad.ply:" + std::string(gap[0] == ' ' ? "20" : "21") + ": face 1: the line ends before its 'vertex_indices'"),
              std::string::npos) << e;
  }
}

// In a binary file too, a float colour must be finite and non-negative, and a face must have
// 3 corners or more.
TEST(PlyFaceColors, BinaryFacesAreCheckedToo) {
  auto file = [](std::int32_t corners, float red) {
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nproperty float r\n"
                      "property float g\nproperty float b\nend_header\n";
    const float vertices[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    ply.append(reinterpret_cast<const char*>(vertices), sizeof vertices);
    ply.push_back(char(corners));
    for (std::int32_t i = 0; i < corners; ++i) ply.append(reinterpret_cast<const char*>(&i), 4);
    const float rgb[3] = {red, 0, 0};
    ply.append(reinterpret_cast<const char*>(rgb), sizeof rgb);
    return ply;
  };
  EXPECT_EQ(face_colour_error(file(3, 0.5f)), "");
  EXPECT_NE(face_colour_error(file(3, -1)).find("bad.ply: face 0: its colour -1 is negative"), std::string::npos);
  EXPECT_NE(face_colour_error(file(3, std::nanf(""))).find("face 0: its colour is not finite"), std::string::npos);
  EXPECT_NE(face_colour_error(file(2, 0.5f)).find("face 0: a face needs 3 or more corners, not 2"), std::string::npos);
}
