#include "radiant/math/transform.h"

#include <cmath>
#include <stdexcept>

namespace radiant {

Mat4 Mat4::operator*(const Mat4& b) const {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Mat4 Mat4::transposed() const {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
  return r;
}

bool Mat4::inverse(Mat4& out) const {
  // Gauss-Jordan elimination with partial pivoting, in double.
  double a[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[i][j] = m[i][j];
      a[i][j + 4] = i == j ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (std::abs(a[pivot][c]) < 1e-300) return false;
    if (pivot != c)
      for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[pivot][j]);
    const double inv = 1.0 / a[c][c];
    for (int j = 0; j < 8; ++j) a[c][j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
    }
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.m[i][j] = static_cast<float>(a[i][j + 4]);
  return true;
}

Transform Transform::from_matrix(const Mat4& m) {
  Mat4 inv;
  if (!m.inverse(inv)) throw std::invalid_argument("matrix is singular");
  return {m, inv};
}

Transform Transform::translate(Vec3 d) {
  Mat4 m, inv;
  m.m[0][3] = d.x; m.m[1][3] = d.y; m.m[2][3] = d.z;
  inv.m[0][3] = -d.x; inv.m[1][3] = -d.y; inv.m[2][3] = -d.z;
  return {m, inv};
}

Transform Transform::scale(Vec3 s) {
  if (s.x == 0 || s.y == 0 || s.z == 0) throw std::invalid_argument("scale factor is zero");
  Mat4 m, inv;
  m.m[0][0] = s.x; m.m[1][1] = s.y; m.m[2][2] = s.z;
  inv.m[0][0] = 1 / s.x; inv.m[1][1] = 1 / s.y; inv.m[2][2] = 1 / s.z;
  return {m, inv};
}

Transform Transform::rotate(float angle, Vec3 axis) {
  if (length_squared(axis) == 0) throw std::invalid_argument("rotation axis is zero");
  const Vec3 a = normalize(axis);
  const float s = std::sin(angle), c = std::cos(angle), t = 1 - c;
  Mat4 m;
  m.m[0][0] = t * a.x * a.x + c;       m.m[0][1] = t * a.x * a.y - s * a.z; m.m[0][2] = t * a.x * a.z + s * a.y;
  m.m[1][0] = t * a.x * a.y + s * a.z; m.m[1][1] = t * a.y * a.y + c;       m.m[1][2] = t * a.y * a.z - s * a.x;
  m.m[2][0] = t * a.x * a.z - s * a.y; m.m[2][1] = t * a.y * a.z + s * a.x; m.m[2][2] = t * a.z * a.z + c;
  return {m, m.transposed()};  // rotations are orthogonal
}

Transform Transform::look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 forward = target - eye;
  if (length_squared(forward) == 0) throw std::invalid_argument("camera position equals look_at");
  const Vec3 back = normalize(-forward);  // camera +z points away from the view direction
  const Vec3 side = cross(up, back);
  if (length_squared(side) < 1e-12f * length_squared(up))
    throw std::invalid_argument("camera up vector is parallel to the view direction");
  const Vec3 right = normalize(side);
  const Vec3 true_up = cross(back, right);
  Mat4 cam_to_world;
  for (int i = 0; i < 3; ++i) {
    cam_to_world.m[i][0] = right[i];
    cam_to_world.m[i][1] = true_up[i];
    cam_to_world.m[i][2] = back[i];
    cam_to_world.m[i][3] = eye[i];
  }
  Mat4 world_to_cam;
  for (int i = 0; i < 3; ++i) {
    const Vec3 axis = i == 0 ? right : (i == 1 ? true_up : back);
    world_to_cam.m[i][0] = axis.x;
    world_to_cam.m[i][1] = axis.y;
    world_to_cam.m[i][2] = axis.z;
    world_to_cam.m[i][3] = -dot(axis, eye);
  }
  return {world_to_cam, cam_to_world};
}

Vec3 Transform::point(Vec3 p) const {
  const Vec4 r = m_ * Vec4(p.x, p.y, p.z, 1);
  if (r.w == 1) return {r.x, r.y, r.z};
  return Vec3(r.x, r.y, r.z) / r.w;
}

Vec3 Transform::vector(Vec3 v) const {
  const Vec4 r = m_ * Vec4(v.x, v.y, v.z, 0);
  return {r.x, r.y, r.z};
}

Vec3 Transform::normal(Vec3 n) const {
  // (M^-1)^T n, using only the linear 3x3 part of the inverse.
  return {inv_.m[0][0] * n.x + inv_.m[1][0] * n.y + inv_.m[2][0] * n.z,
          inv_.m[0][1] * n.x + inv_.m[1][1] * n.y + inv_.m[2][1] * n.z,
          inv_.m[0][2] * n.x + inv_.m[1][2] * n.y + inv_.m[2][2] * n.z};
}

bool Transform::swaps_handedness() const {
  const auto& a = m_.m;
  const float det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                    a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                    a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return det < 0;
}

Mat4 perspective(float vfov, float aspect, float near, float far) {
  const float f = 1.0f / std::tan(vfov / 2);
  Mat4 p;
  p.m[0][0] = f / aspect;
  p.m[1][1] = f;
  if (std::isinf(far)) {  // the limit far -> infinity: no far plane
    p.m[2][2] = -1;
    p.m[2][3] = -2 * near;
  } else {
    p.m[2][2] = -(far + near) / (far - near);
    p.m[2][3] = -2 * far * near / (far - near);
  }
  p.m[3][2] = -1;
  p.m[3][3] = 0;
  return p;
}

}  // namespace radiant
