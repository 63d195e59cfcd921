#include "radiant/math/transform.h"

#include <gtest/gtest.h>

#include "radiant/math/frame.h"

using namespace radiant;

TEST(Transform, InverseUndoesComposition) {
  const Transform t = Transform::translate({1, 2, 3}) * Transform::rotate(0.7f, {1, 1, 0}) *
                      Transform::scale({2, 3, 0.5f});
  const Vec3 p{0.3f, -1.2f, 4.0f};
  const Vec3 back = t.inverse().point(t.point(p));
  EXPECT_NEAR(back.x, p.x, 1e-5);
  EXPECT_NEAR(back.y, p.y, 1e-5);
  EXPECT_NEAR(back.z, p.z, 1e-5);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
  const Transform t = Transform::scale({4, 1, 1});
  // The plane x + y = 0 has normal (1,1,0); tangent (1,-1,0) lies in it.
  const Vec3 n = t.normal({1, 1, 0});
  const Vec3 tangent = t.vector({1, -1, 0});
  EXPECT_NEAR(dot(n, tangent), 0, 1e-6);
  EXPECT_GT(std::abs(dot(t.vector({1, 1, 0}), tangent)), 1);  // the naive transform is wrong
}

TEST(Transform, RotationIsRightHanded) {
  const Vec3 r = Transform::rotate(radians(90), {0, 0, 1}).vector({1, 0, 0});
  EXPECT_NEAR(r.x, 0, 1e-6);
  EXPECT_NEAR(r.y, 1, 1e-6);
}

TEST(Transform, LookAtPutsTargetOnNegativeZ) {
  const Transform v = Transform::look_at({1, 2, 3}, {1, 2, -7}, {0, 1, 0});
  const Vec3 p = v.point({1, 2, -7});
  EXPECT_NEAR(p.x, 0, 1e-5);
  EXPECT_NEAR(p.y, 0, 1e-5);
  EXPECT_NEAR(p.z, -10, 1e-5);
  EXPECT_THROW(Transform::look_at({0, 0, 0}, {0, 1, 0}, {0, 1, 0}), std::invalid_argument);
}

TEST(Transform, SingularMatrixIsRejected) {
  Mat4 m;
  m.m[2][2] = 0;
  EXPECT_THROW(Transform::from_matrix(m), std::invalid_argument);
}

TEST(Frame, IsOrthonormalForManyNormals) {
  for (int i = 0; i < 100; ++i) {
    const float a = 0.37f * float(i), b = 0.11f * float(i) - 5;
    const Vec3 n = normalize(Vec3(std::cos(a), std::sin(a) * std::cos(b), std::sin(b)));
    const Frame f = Frame::from_normal(n);
    EXPECT_NEAR(dot(f.s, f.t), 0, 1e-5);
    EXPECT_NEAR(dot(f.s, f.n), 0, 1e-5);
    EXPECT_NEAR(length(f.s), 1, 1e-5);
    EXPECT_NEAR(length(f.t), 1, 1e-5);
    const Vec3 back = f.to_world(f.to_local({0.2f, -0.4f, 0.9f}));
    EXPECT_NEAR(back.z, 0.9f, 1e-5);
  }
}
