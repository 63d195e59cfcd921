#pragma once
// 4x4 matrices and affine/projective transforms (row-major, column vectors: p' = M p).

#include "radiant/math/vec.h"

namespace radiant {

struct Mat4 {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  static Mat4 identity() { return {}; }
  Mat4 operator*(const Mat4& b) const;
  Vec4 operator*(Vec4 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z + m[0][3] * v.w,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z + m[1][3] * v.w,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z + m[2][3] * v.w,
            m[3][0] * v.x + m[3][1] * v.y + m[3][2] * v.z + m[3][3] * v.w};
  }
  Mat4 transposed() const;
  // Inverse by cofactors in double precision; returns false if singular.
  bool inverse(Mat4& out) const;
};

// A transform keeps its inverse, so normals (inverse transpose) cost nothing extra.
class Transform {
 public:
  Transform() = default;
  Transform(const Mat4& m, const Mat4& m_inv) : m_(m), inv_(m_inv) {}
  // Throws std::invalid_argument if m is singular.
  static Transform from_matrix(const Mat4& m);

  static Transform translate(Vec3 d);
  static Transform scale(Vec3 s);
  // Rotation by angle (radians) about an axis (need not be unit), right-handed.
  static Transform rotate(float angle, Vec3 axis);
  // World-to-camera: camera at eye looking at target; camera looks down -z, y up.
  static Transform look_at(Vec3 eye, Vec3 target, Vec3 up);

  Transform operator*(const Transform& b) const { return {m_ * b.m_, b.inv_ * inv_}; }
  Transform inverse() const { return {inv_, m_}; }
  const Mat4& matrix() const { return m_; }
  const Mat4& inverse_matrix() const { return inv_; }

  Vec3 point(Vec3 p) const;
  Vec3 vector(Vec3 v) const;
  // Normals transform by the inverse transpose; the result is not renormalised.
  Vec3 normal(Vec3 n) const;
  // True if the transform flips handedness (negative determinant of the linear part).
  bool swaps_handedness() const;

 private:
  Mat4 m_, inv_;
};

// OpenGL-style perspective projection to clip space with w = -z_view, mapping the view depth
// range [near, far] to z_ndc in [-1, 1]. vfov in radians, aspect = width / height.
Mat4 perspective(float vfov, float aspect, float near, float far);

}  // namespace radiant
