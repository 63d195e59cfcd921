// The "transform" list of an object.

#include "radiant/import/json/scene_parsers.h"

namespace radiant {

namespace {

Transform parse_step(const JsonNode& step) {
  step.expect_object();
  if (step.json().size() != 1)
    step.fail("a transform step must have exactly one key: translate, rotate, scale or matrix");
  step.allow_only({"translate", "rotate", "scale", "matrix"});
  if (const auto t = step.find("translate")) return Transform::translate(t->vec3());
  if (const auto r = step.find("rotate")) {
    r->allow_only({"axis", "angle"});
    const JsonNode axis = r->at("axis");
    const Vec3 a = axis.vec3();
    if (length_squared(a) == 0) axis.fail("rotation axis is the zero vector");
    return Transform::rotate(radians(r->at("angle").number()), a);
  }
  if (const auto s = step.find("scale")) {
    const Vec3 factors = s->is_array() ? s->vec3() : Vec3(1, 1, 1) * s->number();
    if (factors.x == 0 || factors.y == 0 || factors.z == 0) s->fail("scale factor is zero");
    return Transform::scale(factors);
  }
  const JsonNode matrix = step.at("matrix");
  const auto e = matrix.elements(16);
  Mat4 m;
  for (int i = 0; i < 16; ++i) m.m[i / 4][i % 4] = e[i].number();
  if (m.m[3][0] != 0 || m.m[3][1] != 0 || m.m[3][2] != 0 || m.m[3][3] != 1)
    matrix.fail("the last row must be 0 0 0 1 (only affine transforms are accepted)");
  Mat4 inverse;
  if (!m.inverse(inverse)) matrix.fail("matrix is singular");
  return {m, inverse};
}

}  // namespace

Transform parse_transform(const JsonNode& list) {
  // Steps apply to the object in list order: [scale, rotate, translate] scales first.
  // Applying step k after the previous ones means multiplying it on the left.
  Transform object_to_world;
  for (const JsonNode& step : list.elements()) object_to_world = parse_step(step) * object_to_world;
  return object_to_world;
}

}  // namespace radiant
