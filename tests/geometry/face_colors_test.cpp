// apply_face_colors (geometry/face_colors.h): face colours become vertex colours, with
// vertices split only where faces of different colours meet.

#include "radiant/geometry/face_colors.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace radiant {
namespace {

// Two triangles sharing the edge 1-2 of a unit square, smooth normals tilted per vertex.
TriangleMesh two_triangles() {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.normals = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}, {0, 0, 1}};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  m.face_material = {0, 1};
  return m;
}

TEST(FaceColors, FacesOfDifferentColoursSplitTheirSharedVerticesAndKeepTheNormals) {
  TriangleMesh m = two_triangles();
  const Rgb red(1, 0, 0), blue(0, 0, 1);
  apply_face_colors(m, {red, blue});
  ASSERT_EQ(m.positions.size(), 6u);  // the shared edge's two vertices, once per colour
  ASSERT_EQ(m.colors.size(), 6u);
  ASSERT_EQ(m.normals.size(), 6u);
  ASSERT_EQ(m.uvs.size(), 6u);
  EXPECT_EQ(m.face_material, (std::vector<std::uint32_t>{0, 1}));
  const TriangleMesh before = two_triangles();
  for (std::size_t f = 0; f < 2; ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = m.triangles[f][c], old = before.triangles[f][c];
      EXPECT_EQ(m.colors[v], f == 0 ? red : blue);
      EXPECT_EQ(m.positions[v], before.positions[old]);
      EXPECT_EQ(m.normals[v], before.normals[old]);  // smooth shading stays smooth
      EXPECT_EQ(m.uvs[v], before.uvs[old]);
    }
}

TEST(FaceColors, FacesOfOneColourStayWelded) {
  TriangleMesh m = two_triangles();
  apply_face_colors(m, {Rgb(0.5f), Rgb(0.5f)});
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.colors, std::vector<Rgb>(4, Rgb(0.5f)));
  EXPECT_EQ(m.triangles[0][1], m.triangles[1][0]);  // still one vertex
  EXPECT_THROW(apply_face_colors(m, {Rgb(1)}), std::invalid_argument);
}

}  // namespace
}  // namespace radiant
