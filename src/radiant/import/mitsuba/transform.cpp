#include "radiant/import/mitsuba/transform.h"

#include <cmath>

#include "radiant/import/mitsuba/properties.h"

namespace radiant {

namespace {

Vec3 point_attribute(const MitsubaElement& e, const char* key) {
  const std::vector<float> v = parse_mitsuba_floats(e.attribute(key), e);
  if (v.size() != 3) e.fail(std::string(key) + ": expected 3 numbers, found " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Mat4 matrix_step(const MitsubaElement& e) {
  const std::vector<float> v = parse_mitsuba_floats(e.attribute("value"), e);
  Mat4 m;
  if (v.size() == 16) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.m[r][c] = v[std::size_t(r * 4 + c)];
    if (m.m[3][0] != 0 || m.m[3][1] != 0 || m.m[3][2] != 0 || m.m[3][3] != 1)
      e.fail("the matrix is not affine (its last row must be 0 0 0 1)");
  } else if (v.size() == 9) {  // a 3 x 3 linear map
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.m[r][c] = v[std::size_t(r * 3 + c)];
  } else {
    e.fail("expected 16 (or 9) numbers, found " + std::to_string(v.size()));
  }
  return m;
}

Mat4 rotate_step(const MitsubaElement& e) {
  const Vec3 axis = xyz_attributes(e, 0);
  const float angle = parse_mitsuba_float(e.attribute("angle"), e);
  if (!(length_squared(axis) > 0)) e.fail("the rotation axis is the zero vector");
  return Transform::rotate(radians(angle), axis).matrix();
}

Mat4 scale_step(const MitsubaElement& e) {
  const Vec3 s = xyz_attributes(e, 1);
  if (s.x == 0 || s.y == 0 || s.z == 0) e.fail("a scale factor is zero");
  return Transform::scale(s).matrix();
}

Mat4 lookat_step(const MitsubaElement& e) {
  const Vec3 origin = point_attribute(e, "origin"), target = point_attribute(e, "target");
  Vec3 up{0, 1, 0};
  if (e.find_attribute("up")) up = point_attribute(e, "up");
  const Vec3 forward = target - origin;
  if (!(length_squared(forward) > 0)) e.fail("target equals origin");
  if (!(length_squared(cross(up, forward)) > 1e-12f * length_squared(up) * length_squared(forward)))
    e.fail("up is zero or parallel to the view direction");
  return mitsuba_look_at(origin, target, up);
}

}  // namespace

Mat4 mitsuba_look_at(Vec3 origin, Vec3 target, Vec3 up) {
  const Vec3 forward = normalize(target - origin);
  const Vec3 left = normalize(cross(up, forward));
  const Vec3 new_up = cross(forward, left);
  Mat4 m;
  const Vec3 columns[4] = {left, new_up, forward, origin};
  for (int c = 0; c < 4; ++c) {
    m.m[0][c] = columns[c].x;
    m.m[1][c] = columns[c].y;
    m.m[2][c] = columns[c].z;
  }
  return m;
}

Transform parse_mitsuba_transform(const MitsubaElement& transform) {
  Mat4 m;
  for (const MitsubaElement& step : transform.children) {
    step.used = true;
    Mat4 s;
    if (step.tag == "translate") {
      s = Transform::translate(xyz_attributes(step, 0)).matrix();
    } else if (step.tag == "rotate") {
      s = rotate_step(step);
    } else if (step.tag == "scale") {
      s = scale_step(step);
    } else if (step.tag == "matrix") {
      s = matrix_step(step);
    } else if (step.tag == "lookat") {
      s = lookat_step(step);
    } else {
      step.fail("unknown transform step (expected translate, rotate, scale, matrix or lookat)");
    }
    m = s * m;  // applied after the steps before it
    for (const auto& row : m.m)
      for (float x : row)
        if (!std::isfinite(x)) step.fail("the transform overflows single precision");
  }
  Mat4 inverse;
  bool ok = m.inverse(inverse);
  for (const auto& row : inverse.m)
    for (float x : row) ok = ok && std::isfinite(x);
  if (!ok) transform.fail("the transform is singular (it flattens space)");
  return Transform(m, inverse);
}

std::optional<Transform> mitsuba_to_world(const MitsubaElement& object) {
  const MitsubaElement* t = find_parameter(object, "to_world");
  if (!t) return std::nullopt;
  if (t->tag != "transform") t->fail("to_world must be a <transform>");
  return parse_mitsuba_transform(*t);
}

}  // namespace radiant
