#include "radiant/import/pbrt/importer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <optional>
#include <stdexcept>

#include "radiant/geometry/crease_normals.h"
#include "radiant/import/common/bake.h"
#include "radiant/import/common/emitters.h"
#include "radiant/import/pbrt/camera.h"
#include "radiant/import/pbrt/lights.h"
#include "radiant/import/pbrt/materials.h"
#include "radiant/import/pbrt/shapes.h"
#include "radiant/import/pbrt/token_stream.h"
#include "radiant/import/pbrt/unsupported.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// Every triangle of the scene together, instances included: beyond this an import would
// need gigabytes (instancing makes that easy to ask for in a few lines).
constexpr std::size_t kMaxTriangles = std::size_t(1) << 24;

[[noreturn]] void fail(const PbrtPlace& place, const std::string& what) { throw SceneError(place.str(), "", what); }

std::string describe(const PbrtToken& t) {
  switch (t.kind) {
    case PbrtTokenKind::kIdentifier: return "'" + t.text + "'";
    case PbrtTokenKind::kString: return "string \"" + t.text + "\"";
    case PbrtTokenKind::kNumber: return "number " + t.text;
    case PbrtTokenKind::kOpenBracket: return "'['";
    case PbrtTokenKind::kCloseBracket: return "']'";
  }
  return "?";
}

// pbrt orients a triangle with shading normals so that its geometric normal lies on their
// side: the winding is turned to agree with them (this decides which side an area light emits).
void orient_by_normals(TriangleMesh& m) {
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    auto& t = m.triangles[f];
    const Vec3 n = m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]];
    if (dot(m.face_normal(f), n) < 0) std::swap(t[1], t[2]);
  }
}

bool normals_usable(const TriangleMesh& m) {
  for (const Vec3& n : m.normals)
    if (!is_finite(n) || !(length_squared(n) > 0)) return false;
  return true;
}

struct GraphicsState {
  Transform ctm;
  bool reverse_orientation = false;
  int material = -1;  // index into Scene::materials; -1: pbrt's default, made on first use
  std::string material_name;
  std::optional<PbrtEmission> emission;
};

// An object definition (ObjectBegin/End): its meshes in the definition's world space.
struct ObjectDefinition {
  std::vector<TriangleMesh> meshes;
};

class Importer {
 public:
  Importer(const std::string& text, const std::string& source_name, const std::string& base_dir)
      : tokens_(text, source_name), source_(source_name), base_dir_(base_dir) {}

  PbrtImport run();

 private:
  // Reading directive arguments.
  std::string read_string(const PbrtToken& directive);
  std::vector<double> read_numbers(const PbrtToken& directive, std::size_t count);
  PbrtParams read_params();
  PbrtParam read_param(const PbrtToken& declaration);

  void directive(const PbrtToken& d);
  void transform_directive(const PbrtToken& d);
  void apply(const Transform& t, bool replace);
  Transform checked(const PbrtToken& d, Transform (*make)(const std::vector<double>&), const std::vector<double>& v);
  void require_world(const PbrtToken& d, bool inside) const;

  void camera(const PbrtToken& d);
  void film(const PbrtToken& d);
  void sampler(const PbrtToken& d);
  void integrator(const PbrtToken& d);
  void pixel_filter(const PbrtToken& d);
  void shape(const PbrtToken& d);
  void object_instance(const PbrtToken& d);
  int current_material();
  int make_material(const std::string& name, const std::string& type, const PbrtParams& params, const PbrtPlace& at);
  void add_mesh(TriangleMesh mesh, std::optional<PbrtEmission> emission, const PbrtPlace& place,
                std::optional<EmitterSphere> sphere = std::nullopt);
  void finish(PbrtImport& out);

  PbrtTokenStream tokens_;
  std::string source_, base_dir_;
  Scene scene_;
  ImportReport report_;

  GraphicsState gs_;
  std::vector<std::pair<char, GraphicsState>> stack_;  // 'a' attributes, 't' transform, 'o' object
  std::map<std::string, Transform> named_coordinates_;
  std::map<std::string, int> named_materials_;
  std::map<std::string, ObjectDefinition> objects_;
  std::string current_object_;
  bool in_object_ = false;
  bool in_world_ = false;
  bool end_time_only_ = false;  // ActiveTransform EndTime: motion blur's second transform

  Transform camera_from_world_;
  PbrtPlace camera_place_;
  double fov_ = 90;
  int width_ = 1280, height_ = 720;
  int default_material_ = -1;
  std::set<int> interface_materials_;  // pbrt's "interface": no surface at all
  // Per scene mesh: what it emits, and where it was said. Lights are made in finish(), after
  // the camera's mirroring has moved the meshes.
  struct PendingEmitter {
    Emission emission;
    PbrtPlace place;
  };
  std::vector<std::optional<PendingEmitter>> emitters_;
  std::size_t triangles_ = 0;
  std::size_t degenerate_ = 0;
};

std::string Importer::read_string(const PbrtToken& directive) {
  auto t = tokens_.next();
  if (!t) fail(directive.place, directive.text + ": expected a string argument before the end of the file");
  if (t->kind != PbrtTokenKind::kString)
    fail(t->place, directive.text + ": expected a string argument, got " + describe(*t));
  return t->text;
}

std::vector<double> Importer::read_numbers(const PbrtToken& directive, std::size_t count) {
  std::vector<double> v;
  const PbrtToken* first = tokens_.peek();
  const bool bracketed = first && first->kind == PbrtTokenKind::kOpenBracket;
  if (bracketed) tokens_.next();
  while (v.size() < count) {
    auto t = tokens_.next();
    if (!t) fail(directive.place, directive.text + ": expected " + std::to_string(count) + " numbers");
    if (t->kind != PbrtTokenKind::kNumber)
      fail(t->place, directive.text + ": expected " + std::to_string(count) + " numbers, got " + describe(*t));
    v.push_back(t->number);
  }
  if (bracketed) {
    auto t = tokens_.next();
    if (!t || t->kind != PbrtTokenKind::kCloseBracket)
      fail(t ? t->place : directive.place, directive.text + ": expected ']' after " + std::to_string(count) + " numbers");
  }
  return v;
}

PbrtParam Importer::read_param(const PbrtToken& declaration) {
  PbrtParam p;
  p.place = declaration.place;
  // "type name", separated by white space.
  const std::string& s = declaration.text;
  const auto type_begin = s.find_first_not_of(" \t");
  const auto type_end = s.find_first_of(" \t", type_begin);
  const auto name_begin = type_end == std::string::npos ? type_end : s.find_first_not_of(" \t", type_end);
  const auto name_end = name_begin == std::string::npos ? name_begin : s.find_first_of(" \t", name_begin);
  if (type_begin == std::string::npos || name_begin == std::string::npos ||
      (name_end != std::string::npos && s.find_first_not_of(" \t", name_end) != std::string::npos))
    fail(p.place, "parameter declaration \"" + s + "\" is not of the form \"type name\"");
  p.type = s.substr(type_begin, type_end - type_begin);
  p.name = s.substr(name_begin, name_end == std::string::npos ? std::string::npos : name_end - name_begin);
  if (p.type == "normal3") p.type = "normal";
  if (pbrt_type_arity(p.type) == 0) fail(p.place, "unknown parameter type \"" + p.type + "\"");

  auto take = [&](const PbrtToken& v) {
    if (v.kind == PbrtTokenKind::kNumber) {
      p.numbers.push_back(v.number);
    } else if (v.kind == PbrtTokenKind::kString && p.type != "bool") {
      p.strings.push_back(v.text);
    } else if ((v.kind == PbrtTokenKind::kIdentifier || v.kind == PbrtTokenKind::kString) &&
               (v.text == "true" || v.text == "false")) {
      p.bools.push_back(v.text == "true");
    } else {
      fail(v.place, "parameter \"" + p.declaration() + "\": unexpected " + describe(v));
    }
  };
  auto value = tokens_.next();
  if (!value) fail(p.place, "parameter \"" + p.declaration() + "\" has no value");
  if (value->kind == PbrtTokenKind::kOpenBracket) {
    while (true) {
      auto v = tokens_.next();
      if (!v) fail(value->place, "parameter \"" + p.declaration() + "\": '[' is never closed");
      if (v->kind == PbrtTokenKind::kCloseBracket) break;
      take(*v);
    }
  } else {
    take(*value);
  }

  // The values must be of the kind the type says, in whole tuples.
  const bool numeric = p.type != "bool" && p.type != "string" && p.type != "texture" && p.type != "spectrum";
  const std::size_t kinds = (p.numbers.empty() ? 0 : 1) + (p.strings.empty() ? 0 : 1) + (p.bools.empty() ? 0 : 1);
  bool ok = kinds <= 1;
  if (numeric) ok = ok && p.strings.empty() && p.bools.empty() && p.numbers.size() % pbrt_type_arity(p.type) == 0;
  if (p.type == "bool") ok = ok && p.numbers.empty() && p.strings.empty();
  if (p.type == "string" || p.type == "texture") ok = ok && p.numbers.empty() && p.bools.empty();
  if (p.type == "spectrum") ok = ok && p.bools.empty() && p.numbers.size() % 2 == 0;
  if (!ok) fail(p.place, "parameter \"" + p.declaration() + "\": values do not fit type \"" + p.type + "\"");
  return p;
}

PbrtParams Importer::read_params() {
  PbrtParams params;
  while (const PbrtToken* t = tokens_.peek()) {
    if (t->kind != PbrtTokenKind::kString) break;
    const PbrtToken declaration = *tokens_.next();
    params.add(read_param(declaration));
  }
  return params;
}

void Importer::require_world(const PbrtToken& d, bool inside) const {
  if (inside && !in_world_) fail(d.place, d.text + " is only allowed after WorldBegin");
  if (!inside && in_world_) fail(d.place, d.text + " is not allowed after WorldBegin");
}

void Importer::apply(const Transform& t, bool replace) {
  if (end_time_only_) return;  // only the shutter-open transform is rendered
  gs_.ctm = replace ? t : gs_.ctm * t;
}

Transform Importer::checked(const PbrtToken& d, Transform (*make)(const std::vector<double>&),
                            const std::vector<double>& v) {
  try {
    return make(v);
  } catch (const std::invalid_argument& e) {
    fail(d.place, d.text + ": " + e.what());
  }
}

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

void Importer::transform_directive(const PbrtToken& d) {
  const std::string& n = d.text;
  if (n == "Identity") {
    apply(Transform(), true);
  } else if (n == "Translate") {
    const auto v = read_numbers(d, 3);
    apply(Transform::translate({float(v[0]), float(v[1]), float(v[2])}), false);
  } else if (n == "Scale") {
    const auto v = read_numbers(d, 3);
    apply(checked(d, [](const std::vector<double>& s) { return Transform::scale({float(s[0]), float(s[1]), float(s[2])}); }, v),
          false);
  } else if (n == "Rotate") {
    const auto v = read_numbers(d, 4);
    apply(checked(d, [](const std::vector<double>& r) {
            return Transform::rotate(radians(float(r[0])), {float(r[1]), float(r[2]), float(r[3])});
          }, v),
          false);
  } else if (n == "LookAt") {
    apply(checked(d, pbrt_look_at, read_numbers(d, 9)), false);
  } else if (n == "Transform" || n == "ConcatTransform") {
    apply(checked(d, from_pbrt_matrix, read_numbers(d, 16)), n == "Transform");
  } else if (n == "CoordinateSystem") {
    named_coordinates_[read_string(d)] = gs_.ctm;
  } else if (n == "CoordSysTransform") {
    const std::string name = read_string(d);
    const auto it = named_coordinates_.find(name);
    if (it == named_coordinates_.end()) {
      report_.count("CoordSysTransform of an unknown name (ignored)");
    } else {
      apply(it->second, true);
    }
  }
  if (!is_finite(gs_.ctm.point({0, 0, 0}))) fail(d.place, d.text + ": the transform overflows the float range");
}

void Importer::camera(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  camera_from_world_ = gs_.ctm;
  camera_place_ = d.place;
  // pbrt names the camera's frame "camera": CoordSysTransform "camera" puts things at the eye.
  named_coordinates_["camera"] = gs_.ctm.inverse();
  if (type != "perspective") {
    report_.count("Camera \"" + type + "\" (a perspective camera stands in)");
    for (const PbrtParam* p : params.unused()) p->used = true;
    return;
  }
  fov_ = params.number("fov", 90);
  if (!(fov_ > 0 && fov_ < 180)) fail(params.find("fov")->place, "Camera: fov must be in (0, 180)");
  if (params.number("lensradius", 0) > 0) report_.count("Camera \"lensradius\" (depth of field; a pinhole used)");
  params.find("focaldistance");
  count_unused(report_, "Camera \"perspective\"", params);
}

void Importer::film(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  if (type != "rgb" && type != "gbuffer" && type != "spectral") report_.count("Film \"" + type + "\"");
  width_ = params.integer("xresolution", 1280, 1, kMaxImageSide);
  height_ = params.integer("yresolution", 720, 1, kMaxImageSide);
  params.find("filename");  // the command line names the output
  count_unused(report_, "Film", params);
}

void Importer::sampler(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  if (type == "stratified") {
    const int x = params.integer("xsamples", 4, 1, 1 << 12), y = params.integer("ysamples", 4, 1, 1 << 12);
    scene_.settings.spp = x * y;
    params.find("jitter");
  } else {
    scene_.settings.spp = params.integer("pixelsamples", 16, 1, 1 << 24);
  }
  // Radiant picks its own sample pattern (--sampler); the pattern's options do not carry over.
  count_unused(report_, "Sampler", params);
}

void Importer::integrator(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  if (type != "path" && type != "volpath") report_.count("Integrator \"" + type + "\" (path tracing used)");
  // pbrt's maxdepth counts scattering events, as Radiant's max_depth does: 1 is direct light.
  const int depth = params.integer("maxdepth", 5, 0, 1 << 20);
  if (depth < 1) report_.count("Integrator maxdepth 0 (emitters only; 1 used)");
  if (depth > 1024) report_.count("Integrator maxdepth above 1024 (1024 used)");
  scene_.settings.max_depth = std::clamp(depth, 1, 1024);
  if (type != "path" && type != "volpath")
    for (const PbrtParam* p : params.unused()) p->used = true;
  count_unused(report_, "Integrator \"" + type + "\"", params);
}

void Importer::pixel_filter(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  // Radiant's default filter is a tent of radius 1: pbrt's triangle filter of radius 1.
  const bool tent = type == "triangle" && params.number("xradius", 2) == 1 && params.number("yradius", 2) == 1;
  if (!tent) report_.count("PixelFilter \"" + type + "\" (the renderer's --filter applies)");
  for (const PbrtParam* p : params.unused()) p->used = true;
}

int Importer::current_material() {
  if (gs_.material >= 0) return gs_.material;
  if (default_material_ < 0) {
    default_material_ = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(pbrt_default_material());
  }
  return default_material_;
}

int Importer::make_material(const std::string& name, const std::string& type, const PbrtParams& params,
                            const PbrtPlace& at) {
  if (type == "mix") {
    // pbrt picks materials[1] with probability "amount" (0.5), per shading point; the more
    // likely of the two stands in for the blend.
    const PbrtParam* list = params.find("materials");
    if (!list || list->strings.size() != 2) fail(at, "Material \"mix\" needs \"string materials\" with two names");
    const PbrtParam* amount_param = params.find("amount");
    const bool textured = amount_param && amount_param->type == "texture";
    if (textured) report_.count("Material \"mix\" texture-valued \"amount\" (0.5 used)");
    const double amount = textured ? 0.5 : params.number("amount", 0.5);
    const std::string& pick = list->strings[amount > 0.5 ? 1 : 0];
    const auto it = named_materials_.find(pick);
    if (it == named_materials_.end()) fail(list->place, "Material \"mix\": no material named \"" + pick + "\"");
    report_.count("Material \"mix\" (the more likely of its two materials used)");
    count_unused(report_, "Material \"mix\"", params);
    return it->second;
  }
  const int index = static_cast<int>(scene_.materials.size());
  if (type == "interface") interface_materials_.insert(index);
  scene_.materials.push_back(pbrt_material(name, type, params, report_));
  return index;
}

void Importer::add_mesh(TriangleMesh mesh, std::optional<PbrtEmission> emission, const PbrtPlace& place,
                        std::optional<EmitterSphere> sphere) {
  if (triangles_ + mesh.triangle_count() > kMaxTriangles)
    fail(place, "the scene has more than " + std::to_string(kMaxTriangles) + " triangles");
  triangles_ += mesh.triangle_count();
  if (in_object_) {
    if (emission) report_.count("AreaLightSource inside ObjectBegin (not emitting, as in pbrt)");
    objects_[current_object_].meshes.push_back(std::move(mesh));
    return;
  }
  scene_.meshes.push_back(std::move(mesh));
  if (emission)
    emitters_.push_back(PendingEmitter{{emission->radiance, emission->two_sided, sphere}, place});
  else
    emitters_.emplace_back();
}

void Importer::shape(const PbrtToken& d) {
  require_world(d, true);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  auto shape = pbrt_shape(type, params, base_dir_, d.place, report_);
  if (!shape) return;
  if (interface_materials_.count(gs_.material)) {
    // pbrt's "interface" material marks a boundary between media and has no surface: pbrt
    // renders such shapes invisible, so they are left out rather than drawn grey.
    report_.count("Shape with Material \"interface\" (left out: invisible in pbrt)");
    return;
  }
  TriangleMesh& m = shape->mesh;
  const bool has_normals = !m.normals.empty();
  // ReverseOrientation turns the surface's front (pbrt flips its normals too).
  if (gs_.reverse_orientation) flip(m);
  if (!bake(m, gs_.ctm)) fail(d.place, "Shape: the transform takes a vertex beyond the float range");
  if (has_normals && !normals_usable(m)) {
    report_.count("Shape \"" + type + "\" zero or non-finite normals (computed instead)");
    m.normals.clear();
  }
  if (!m.normals.empty()) orient_by_normals(m);
  // pbrt's quadrics flip their normal when the transform mirrors.
  if (shape->quadric && gs_.ctm.swaps_handedness()) flip(m);
  degenerate_ += remove_degenerate_triangles(m);
  if (m.triangles.empty()) return;
  if (!std::isfinite(m.area())) fail(d.place, "Shape: the shape is too large for single precision");
  if (m.normals.empty()) apply_crease_normals(m, 0);  // pbrt shades such meshes flat
  const int material = current_material();
  m.face_material.assign(m.triangle_count(), static_cast<std::uint32_t>(material));
  m.name = scene_.materials[std::size_t(material)].name;
  const auto sphere = type == "sphere" ? exact_sphere(m, gs_.ctm.point({0, 0, 0})) : std::nullopt;
  add_mesh(std::move(m), gs_.emission, d.place, sphere);
}

void Importer::object_instance(const PbrtToken& d) {
  require_world(d, true);
  const std::string name = read_string(d);
  if (in_object_) fail(d.place, "ObjectInstance inside ObjectBegin");
  const auto it = objects_.find(name);
  if (it == objects_.end()) fail(d.place, "ObjectInstance: no object named \"" + name + "\"");
  for (const TriangleMesh& def : it->second.meshes) {
    TriangleMesh m = def;
    if (!bake(m, gs_.ctm)) fail(d.place, "ObjectInstance: the transform takes a vertex beyond the float range");
    add_mesh(std::move(m), std::nullopt, d.place);
  }
}

void Importer::directive(const PbrtToken& d) {
  const std::string& n = d.text;
  if (n == "Identity" || n == "Translate" || n == "Scale" || n == "Rotate" || n == "LookAt" || n == "Transform" ||
      n == "ConcatTransform" || n == "CoordinateSystem" || n == "CoordSysTransform") {
    transform_directive(d);
  } else if (n == "Camera") {
    camera(d);
  } else if (n == "Film") {
    film(d);
  } else if (n == "Sampler") {
    sampler(d);
  } else if (n == "Integrator") {
    integrator(d);
  } else if (n == "PixelFilter") {
    pixel_filter(d);
  } else if (n == "Accelerator") {
    require_world(d, false);
    read_string(d);
    read_params();  // acceleration structures do not change the image
  } else if (n == "ColorSpace") {
    if (read_string(d) != "srgb") report_.count("ColorSpace other than srgb");
  } else if (n == "Option") {
    const auto t = tokens_.next();
    if (!t || t->kind != PbrtTokenKind::kString) fail(d.place, "Option: expected \"type name\" value");
    report_.count("Option \"" + read_param(*t).name + "\"");
  } else if (n == "WorldBegin") {
    require_world(d, false);
    in_world_ = true;
    gs_.ctm = Transform();
    named_coordinates_["world"] = gs_.ctm;
  } else if (n == "WorldEnd") {
    // pbrt-v3's end marker; pbrt-v4 ends the world at the end of the file.
  } else if (n == "AttributeBegin" || n == "TransformBegin") {
    stack_.emplace_back(n == "AttributeBegin" ? 'a' : 't', gs_);
  } else if (n == "AttributeEnd" || n == "TransformEnd") {
    const char kind = n == "AttributeEnd" ? 'a' : 't';
    if (stack_.empty() || stack_.back().first != kind)
      fail(d.place, n + " without a matching " + (kind == 'a' ? "AttributeBegin" : "TransformBegin"));
    if (kind == 'a') {
      gs_ = stack_.back().second;
    } else {
      gs_.ctm = stack_.back().second.ctm;
    }
    stack_.pop_back();
  } else if (n == "ReverseOrientation") {
    gs_.reverse_orientation = !gs_.reverse_orientation;
  } else if (n == "Material") {
    require_world(d, true);
    const std::string type = read_string(d);
    const PbrtParams params = read_params();
    gs_.material = make_material("Material " + std::to_string(scene_.materials.size()) + " (" + type + ")", type,
                                 params, d.place);
  } else if (n == "MakeNamedMaterial") {
    require_world(d, true);
    const std::string name = read_string(d);
    const PbrtParams params = read_params();
    if (!params.has("type")) fail(d.place, "MakeNamedMaterial \"" + name + "\": no \"string type\"");
    const std::string type = params.string("type", "");
    if (named_materials_.count(name)) fail(d.place, "MakeNamedMaterial: \"" + name + "\" is already defined");
    named_materials_[name] = make_material(name, type, params, d.place);
  } else if (n == "NamedMaterial") {
    require_world(d, true);
    const std::string name = read_string(d);
    const auto it = named_materials_.find(name);
    if (it == named_materials_.end()) fail(d.place, "NamedMaterial: no material named \"" + name + "\"");
    gs_.material = it->second;
  } else if (n == "Texture") {
    require_world(d, true);
    read_string(d);
    read_string(d);
    const std::string cls = read_string(d);
    read_params();
    report_.count("Texture \"" + cls + "\"");
  } else if (n == "LightSource") {
    require_world(d, true);
    const std::string type = read_string(d);
    const PbrtParams params = read_params();
    if (auto light = pbrt_light(type, params, gs_.ctm, report_)) scene_.lights.push_back(std::move(*light));
  } else if (n == "AreaLightSource") {
    require_world(d, true);
    const std::string type = read_string(d);
    const PbrtParams params = read_params();
    gs_.emission = pbrt_area_emission(type, params, report_);
  } else if (n == "Shape") {
    shape(d);
  } else if (n == "ObjectBegin") {
    require_world(d, true);
    const std::string name = read_string(d);
    if (in_object_) fail(d.place, "ObjectBegin inside ObjectBegin \"" + current_object_ + "\"");
    if (objects_.count(name)) fail(d.place, "ObjectBegin: \"" + name + "\" is already defined");
    stack_.emplace_back('o', gs_);
    in_object_ = true;
    current_object_ = name;
    objects_[name];
  } else if (n == "ObjectEnd") {
    if (!in_object_ || stack_.empty() || stack_.back().first != 'o') fail(d.place, "ObjectEnd without ObjectBegin");
    gs_ = stack_.back().second;
    stack_.pop_back();
    in_object_ = false;
  } else if (n == "ObjectInstance") {
    object_instance(d);
  } else if (n == "ActiveTransform") {
    const auto t = tokens_.next();
    if (!t || t->kind != PbrtTokenKind::kIdentifier || (t->text != "StartTime" && t->text != "EndTime" && t->text != "All"))
      fail(t ? t->place : d.place, "ActiveTransform: expected StartTime, EndTime or All");
    end_time_only_ = t->text == "EndTime";
    if (end_time_only_) report_.count("ActiveTransform EndTime (motion blur; the start transform used)");
  } else if (n == "TransformTimes") {
    read_numbers(d, 2);  // only matters with motion blur
  } else if (n == "MakeNamedMedium") {
    read_string(d);
    read_params();
    report_.count("MakeNamedMedium");
  } else if (n == "MediumInterface") {
    const std::string inside = read_string(d);
    std::string outside = inside;
    if (const PbrtToken* t = tokens_.peek(); t && t->kind == PbrtTokenKind::kString) outside = read_string(d);
    if (!inside.empty() || !outside.empty()) report_.count("MediumInterface");
  } else if (n == "Attribute") {
    read_string(d);
    read_params();
    report_.count("Attribute");
  } else if (n == "Include" || n == "Import") {
    tokens_.include(read_string(d), base_dir_, d.place);
  } else {
    fail(d.place, "unknown directive '" + n + "'");
  }
}

void Importer::finish(PbrtImport& out) {
  Scene& s = scene_;
  try {
    const PbrtCameraMapping cam = pbrt_camera(camera_from_world_, fov_, width_, height_);
    s.camera = cam.camera;
    if (cam.mirror) {
      for (TriangleMesh& m : s.meshes)
        if (!bake(m, *cam.mirror)) throw std::invalid_argument("mirroring the scene takes a vertex beyond the float range");
      for (auto& e : emitters_)
        if (e && e->emission.sphere) e->emission.sphere->center = cam.mirror->point(e->emission.sphere->center);
      for (Light& light : s.lights) {
        if (auto* p = std::get_if<PointLight>(&light)) p->position = cam.mirror->point(p->position);
        if (auto* sp = std::get_if<SpotLight>(&light)) {
          sp->position = cam.mirror->point(sp->position);
          sp->direction = cam.mirror->vector(sp->direction);
        }
        if (auto* dl = std::get_if<DistantLight>(&light)) dl->direction = cam.mirror->vector(dl->direction);
      }
    }
  } catch (const std::invalid_argument& e) {
    fail(camera_place_.file ? camera_place_ : PbrtPlace{&source_, 1, 1}, std::string("Camera: ") + e.what());
  }
  s.settings.width = width_;
  s.settings.height = height_;
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    if (!emitters_[i]) continue;
    try {
      attach_area_light(s.meshes[i], static_cast<int>(i), emitters_[i]->emission, s.lights);
    } catch (const std::invalid_argument& e) {
      fail(emitters_[i]->place, std::string("AreaLightSource: ") + e.what());
    }
  }
  fit_lights_to_scene(s.lights, bounds_of(s.meshes));
  if (!stack_.empty()) report_.count("AttributeBegin/TransformBegin/ObjectBegin left open at the end");
  report_.summarize(source_, kPbrtUnsupportedHeading);
  if (degenerate_ > 0) report_.warn(source_, "dropped " + std::to_string(degenerate_) + " degenerate triangle(s)");
  out.report = std::move(report_);
}

PbrtImport Importer::run() {
  scene_.source = source_;
  // pbrt's defaults where a file says nothing: 16 samples, path depth 5.
  scene_.settings.spp = 16;
  scene_.settings.max_depth = 5;
  while (auto t = tokens_.next()) {
    if (t->kind != PbrtTokenKind::kIdentifier) fail(t->place, "expected a directive, got " + describe(*t));
    directive(*t);
  }
  PbrtImport out;
  finish(out);
  out.scene = std::move(scene_);
  return out;
}

}  // namespace

PbrtImport import_pbrt(const std::string& text, const std::string& source_name, const std::string& base_dir) {
  return Importer(text, source_name, base_dir).run();
}

}  // namespace radiant
