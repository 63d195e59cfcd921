#include "radiant/import/pbrt/builder.h"

// The transform directives: each multiplies onto pbrt's current transformation matrix (CTM)
// or replaces it; CoordinateSystem names the CTM for later.

#include <stdexcept>

namespace radiant::pbrt {

namespace {

// pbrt's 16 numbers list the matrix column by column (the translation comes last).
Transform from_pbrt_matrix(const std::vector<double>& v) {
  Mat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m.m[row][col] = static_cast<float>(v[std::size_t(4 * col + row)]);
  return Transform::from_matrix(m);
}

// pbrt's LookAt: camera space with +z towards `look` and +y towards `up`, right = up x dir;
// returned as the camera-from-world transform pbrt multiplies onto the current one.
Transform pbrt_look_at(const std::vector<double>& v) {
  const Vec3 eye{float(v[0]), float(v[1]), float(v[2])}, look{float(v[3]), float(v[4]), float(v[5])};
  const Vec3 up{float(v[6]), float(v[7]), float(v[8])};
  if (!(length_squared(look - eye) > 0)) throw std::invalid_argument("the eye and the look-at point coincide");
  if (!(length_squared(up) > 0)) throw std::invalid_argument("the up vector is zero");
  const Vec3 dir = normalize(look - eye);
  const Vec3 side = cross(normalize(up), dir);
  if (!(length_squared(side) > 1e-12f)) throw std::invalid_argument("the up vector is parallel to the view direction");
  const Vec3 right = normalize(side), new_up = cross(dir, right);
  Mat4 world_from_camera, camera_from_world;
  for (int i = 0; i < 3; ++i) {
    world_from_camera.m[i][0] = right[i];
    world_from_camera.m[i][1] = new_up[i];
    world_from_camera.m[i][2] = dir[i];
    world_from_camera.m[i][3] = eye[i];
    const Vec3 axis = i == 0 ? right : (i == 1 ? new_up : dir);
    for (int j = 0; j < 3; ++j) camera_from_world.m[i][j] = axis[j];
    camera_from_world.m[i][3] = -dot(axis, eye);
  }
  return {camera_from_world, world_from_camera};
}

}  // namespace

void Builder::apply(const PbrtToken& d, const Transform& t, bool replace) {
  if (end_time_only_) return;  // only the shutter-open transform is rendered
  gs_.ctm = replace ? t : gs_.ctm * t;
  if (!is_finite(gs_.ctm.point({0, 0, 0}))) fail(d.place, d.text + ": the transform overflows the float range");
}

Transform Builder::checked(const PbrtToken& d, Transform (*make)(const std::vector<double>&),
                           const std::vector<double>& v) {
  try {
    return make(v);
  } catch (const std::invalid_argument& e) {
    fail(d.place, d.text + ": " + e.what());
  }
}

void Builder::identity(const PbrtToken& d) { apply(d, Transform(), true); }

void Builder::translate(const PbrtToken& d) {
  const auto v = read_numbers(d, 3);
  apply(d, Transform::translate({float(v[0]), float(v[1]), float(v[2])}), false);
}

void Builder::scale(const PbrtToken& d) {
  const auto v = read_numbers(d, 3);
  apply(d, checked(d, [](const std::vector<double>& s) { return Transform::scale({float(s[0]), float(s[1]), float(s[2])}); }, v),
        false);
}

void Builder::rotate(const PbrtToken& d) {
  const auto v = read_numbers(d, 4);
  apply(d, checked(d, [](const std::vector<double>& r) {
          return Transform::rotate(radians(float(r[0])), {float(r[1]), float(r[2]), float(r[3])});
        }, v),
        false);
}

void Builder::look_at(const PbrtToken& d) { apply(d, checked(d, pbrt_look_at, read_numbers(d, 9)), false); }

void Builder::transform(const PbrtToken& d) { apply(d, checked(d, from_pbrt_matrix, read_numbers(d, 16)), true); }

void Builder::concat_transform(const PbrtToken& d) {
  apply(d, checked(d, from_pbrt_matrix, read_numbers(d, 16)), false);
}

void Builder::coordinate_system(const PbrtToken& d) { named_coordinates_[read_string(d)] = gs_.ctm; }

void Builder::coord_sys_transform(const PbrtToken& d) {
  const std::string name = read_string(d);
  const auto it = named_coordinates_.find(name);
  if (it == named_coordinates_.end()) {
    report_.count("CoordSysTransform of an unknown name (ignored)");
  } else {
    apply(d, it->second, true);
  }
}

void Builder::active_transform(const PbrtToken& d) {
  const auto t = tokens_.next();
  if (!t || t->kind != PbrtTokenKind::kIdentifier || (t->text != "StartTime" && t->text != "EndTime" && t->text != "All"))
    fail(t ? t->place : d.place, "ActiveTransform: expected StartTime, EndTime or All");
  end_time_only_ = t->text == "EndTime";
  if (end_time_only_) report_.count("ActiveTransform EndTime (motion blur; the start transform used)");
}

void Builder::transform_times(const PbrtToken& d) {
  read_numbers(d, 2);  // only matters with motion blur
}

}  // namespace radiant::pbrt
