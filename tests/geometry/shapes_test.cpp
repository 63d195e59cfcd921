#include "radiant/geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radiant;

namespace {

Vec3 centroid(const TriangleMesh& m, std::size_t f) {
  return (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) / 3;
}

// Every face's winding normal points away from `inside`, and every vertex normal is unit.
void expect_outward(const TriangleMesh& m, Vec3 inside) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    EXPECT_GT(dot(m.face_normal(f), centroid(m, f) - inside), 0) << m.name << " face " << f;
  for (const Vec3& n : m.normals) EXPECT_NEAR(length(n), 1, 1e-5);
}

void expect_near(Vec3 a, Vec3 b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(Shapes, UnitQuadFacesPlusZ) {
  const TriangleMesh q = make_quad();
  ASSERT_EQ(q.triangle_count(), 2u);
  EXPECT_EQ(q.positions.size(), 4u);
  EXPECT_EQ(q.uvs.size(), 4u);
  EXPECT_FLOAT_EQ(q.area(), 1);
  for (std::size_t f = 0; f < 2; ++f) EXPECT_GT(q.face_normal(f).z, 0);
}

TEST(Shapes, QuadFromCenterSizeNormal) {
  const TriangleMesh q = make_quad({1, 2, 3}, {2, 4}, {0, 5, 0});
  EXPECT_NEAR(q.area(), 8, 1e-5);
  for (std::size_t f = 0; f < 2; ++f) expect_near(normalize(q.face_normal(f)), {0, 1, 0});
  for (const Vec3& p : q.positions) EXPECT_NEAR(p.y, 2, 1e-6);
  for (const Vec3& n : q.normals) expect_near(n, {0, 1, 0});
  // The smallest rotation from +z to +y leaves x alone: the width runs along x.
  float max_x = -1e9f;
  for (const Vec3& p : q.positions) max_x = std::max(max_x, p.x);
  EXPECT_NEAR(max_x, 2, 1e-5);
  // Facing -z has no unique smallest rotation; it must still face -z.
  const TriangleMesh back = make_quad({0, 0, 0}, {1, 1}, {0, 0, -1});
  for (std::size_t f = 0; f < 2; ++f) EXPECT_LT(back.face_normal(f).z, 0);
}

TEST(Shapes, QuadFromCornersKeepsThemAndTheirWinding) {
  const TriangleMesh q = make_quad({0, 0, 0}, {2, 0, 0}, {2, 0, -3}, {0, 0, -3});
  EXPECT_EQ(q.positions[2], Vec3(2, 0, -3));
  EXPECT_NEAR(q.area(), 6, 1e-5);
  for (std::size_t f = 0; f < 2; ++f) EXPECT_GT(q.face_normal(f).y, 0);
  for (const Vec3& n : q.normals) expect_near(n, {0, 1, 0});
}

TEST(Shapes, BoxHasFlatOutwardFaces) {
  const TriangleMesh b = make_box({-1, 0, 2}, {1, 3, 6});
  EXPECT_EQ(b.triangle_count(), 12u);
  EXPECT_EQ(b.positions.size(), 24u);  // unshared corners: 4 per face
  EXPECT_NEAR(b.area(), 2 * (2 * 3 + 2 * 4 + 3 * 4), 1e-4);
  expect_outward(b, {0, 1.5f, 4});
  // Flat: each vertex normal equals the face normal of the triangles using it.
  for (std::size_t f = 0; f < b.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) expect_near(b.normals[b.triangles[f][c]], normalize(b.face_normal(f)));
}

TEST(Shapes, UvSphereCountsAndExactNormals) {
  const Vec3 c{1, -2, 3};
  const TriangleMesh s = make_uv_sphere(c, 2, 12, 8);
  EXPECT_EQ(s.triangle_count(), 2u * 12 * 7);
  EXPECT_EQ(s.positions.size(), 13u * 9);
  EXPECT_EQ(s.uvs.size(), s.positions.size());
  expect_outward(s, c);
  for (std::size_t v = 0; v < s.positions.size(); ++v) {
    EXPECT_NEAR(length(s.positions[v] - c), 2, 1e-5);
    expect_near(s.normals[v], (s.positions[v] - c) / 2);
  }
  EXPECT_EQ(s.positions.front(), c + Vec3(0, 2, 0));  // the north pole is on +y, exactly
}

TEST(Shapes, IcoSphereCountsAndExactNormals) {
  for (int level = 0; level <= 3; ++level) {
    const TriangleMesh s = make_ico_sphere({0, 0, 0}, 3, level);
    const std::size_t faces = 20u << (2 * level);
    EXPECT_EQ(s.triangle_count(), faces);
    EXPECT_EQ(s.positions.size(), faces / 2 + 2);  // Euler: V - E + F = 2 with E = 3F/2
    expect_outward(s, {0, 0, 0});
    for (std::size_t v = 0; v < s.positions.size(); ++v) expect_near(s.normals[v], s.positions[v] / 3);
  }
}

TEST(Shapes, SphereAreasConvergeToFourPiRSquared) {
  const float r = 1.5f, exact = 4 * kPi * r * r;
  float uv_error = 1e9f, ico_error = 1e9f;
  for (int n : {8, 16, 32, 64, 128}) {
    const float e = std::abs(make_uv_sphere({}, r, n, n / 2).area() - exact) / exact;
    EXPECT_LT(e, uv_error) << n;
    uv_error = e;
  }
  for (int level = 0; level <= 5; ++level) {
    const float e = std::abs(make_ico_sphere({}, r, level).area() - exact) / exact;
    EXPECT_LT(e, ico_error) << level;
    ico_error = e;
  }
  EXPECT_LT(uv_error, 1e-3);
  EXPECT_LT(ico_error, 1e-3);
}

TEST(Shapes, AssignMaterialCoversEveryTriangle) {
  TriangleMesh b = make_box({0, 0, 0}, {1, 1, 1});
  assign_material(b, 7);
  ASSERT_EQ(b.face_material.size(), b.triangle_count());
  for (auto m : b.face_material) EXPECT_EQ(m, 7u);
}
