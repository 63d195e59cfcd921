// import/common/bake.h: a mesh moves into world space with its normals, keeps its front face
// under mirroring transforms, and says when a vertex leaves the float range.

#include "radiant/import/common/bake.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/geometry/shapes.h"

using namespace radiant;

namespace {

// The front of face f, from its winding, as a unit vector.
Vec3 winding_normal(const TriangleMesh& m, std::size_t f) { return normalize(m.face_normal(f)); }

}  // namespace

TEST(Bake, PositionsAndNormalsMoveTogether) {
  TriangleMesh m = make_quad({0, 0, 0}, {2, 2}, {0, 0, 1});
  const Transform t = Transform::translate({1, 2, 3}) * Transform::rotate(kPi / 2, {1, 0, 0}) *
                      Transform::scale({2, 3, 4});
  ASSERT_TRUE(bake(m, t));
  for (const Vec3& p : m.positions) EXPECT_NEAR(p.y, 2, 1e-5f);  // z = 0 plane turned onto y = 2
  for (const Vec3& n : m.normals) {
    EXPECT_NEAR(length(n), 1, 1e-6f);
    EXPECT_NEAR(n.y, -1, 1e-6f);  // +z rotated 90 degrees about x is -y
  }
  for (std::size_t f = 0; f < m.triangle_count(); ++f) EXPECT_GT(dot(winding_normal(m, f), m.normals[0]), 0.999f);
}

TEST(Bake, AMirrorKeepsTheFrontInFront) {
  TriangleMesh m = make_quad({0, 0, 0}, {2, 2}, {0, 0, 1});
  ASSERT_TRUE(bake(m, Transform::scale({1, 1, -1})));  // a mirror through z = 0
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    EXPECT_NEAR(m.normals[m.triangles[f][0]].z, -1, 1e-6f);
    // Without the winding swap the winding would still face +z, against the normals.
    EXPECT_GT(dot(winding_normal(m, f), Vec3(0, 0, -1)), 0.999f);
  }
}

TEST(Bake, HugeNormalsStayUnitAndOverflowIsReported) {
  TriangleMesh m = make_quad({0, 0, 0}, {2, 2}, {0, 0, 1});
  // A scale of 1e22 makes the inverse transpose's normal 1e-22, whose square (1e-44) is all
  // but lost below float's range: the normal must still come out unit length.
  TriangleMesh tiny = m;
  ASSERT_TRUE(bake(tiny, Transform::scale({1e22f, 1e22f, 1e22f})));
  for (const Vec3& n : tiny.normals) EXPECT_NEAR(length(n), 1, 1e-6f);
  // A vertex at x = 1e10 scaled by 1e30 leaves the float range (3.4e38).
  TriangleMesh far = make_quad({1e10f, 0, 0}, {2, 2}, {0, 0, 1});
  EXPECT_FALSE(bake(far, Transform::scale({1e30f, 1e30f, 1e30f})));
  EXPECT_TRUE(bake(m, Transform::scale({1e30f, 1e30f, 1e30f})));  // 1e30 itself still fits
}

TEST(Bake, FlipTurnsWindingAndNormals) {
  TriangleMesh m = make_quad({0, 0, 0}, {2, 2}, {0, 0, 1});
  flip(m);
  for (const Vec3& n : m.normals) EXPECT_EQ(n.z, -1);
  for (std::size_t f = 0; f < m.triangle_count(); ++f) EXPECT_GT(dot(winding_normal(m, f), Vec3(0, 0, -1)), 0.999f);
}
