#include "radiant/import/pbrt/builder.h"

// The directives of the world block: attributes, materials, textures, lights, shapes,
// object instancing, media and included files.

#include <cmath>
#include <stdexcept>

#include "radiant/geometry/crease_normals.h"
#include "radiant/import/common/bake.h"
#include "radiant/import/pbrt/shapes.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant::pbrt {

namespace {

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

}  // namespace

void Builder::world_begin(const PbrtToken& d) {
  require_world(d, false);
  in_world_ = true;
  gs_.ctm = Transform();
  named_coordinates_["world"] = gs_.ctm;
}

void Builder::world_end(const PbrtToken&) {
  // pbrt-v3's end marker; pbrt-v4 ends the world at the end of the file.
}

// AttributeBegin saves the whole graphics state, TransformBegin (pbrt-v3) only the transform.
void Builder::attribute_begin(const PbrtToken& d) { stack_.emplace_back(d.text == "AttributeBegin" ? 'a' : 't', gs_); }

void Builder::attribute_end(const PbrtToken& d) {
  const char kind = d.text == "AttributeEnd" ? 'a' : 't';
  if (stack_.empty() || stack_.back().first != kind)
    fail(d.place, d.text + " without a matching " + (kind == 'a' ? "AttributeBegin" : "TransformBegin"));
  if (kind == 'a') {
    gs_ = stack_.back().second;
  } else {
    gs_.ctm = stack_.back().second.ctm;
  }
  stack_.pop_back();
}

void Builder::attribute(const PbrtToken& d) {
  read_string(d);
  read_params();
  report_.count("Attribute");
}

void Builder::reverse_orientation(const PbrtToken&) { gs_.reverse_orientation = !gs_.reverse_orientation; }

void Builder::material(const PbrtToken& d) {
  require_world(d, true);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  gs_.material = make_material("Material " + std::to_string(scene_.materials.size()) + " (" + type + ")", type,
                               params, d.place);
}

void Builder::make_named_material(const PbrtToken& d) {
  require_world(d, true);
  const std::string name = read_string(d);
  const PbrtParams params = read_params();
  if (!params.has("type")) fail(d.place, "MakeNamedMaterial \"" + name + "\": no \"string type\"");
  const std::string type = params.string("type", "");
  if (named_materials_.count(name)) fail(d.place, "MakeNamedMaterial: \"" + name + "\" is already defined");
  named_materials_[name] = make_material(name, type, params, d.place);
}

void Builder::named_material(const PbrtToken& d) {
  require_world(d, true);
  const std::string name = read_string(d);
  const auto it = named_materials_.find(name);
  if (it == named_materials_.end()) fail(d.place, "NamedMaterial: no material named \"" + name + "\"");
  gs_.material = it->second;
}

void Builder::texture(const PbrtToken& d) {
  require_world(d, true);
  const std::string name = read_string(d);
  const std::string kind = read_string(d);
  const std::string cls = read_string(d);
  textures_.define(name, kind, cls, read_params(), d.place);
}

void Builder::light_source(const PbrtToken& d) {
  require_world(d, true);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  if (type == "infinite" && (params.has("filename") || params.has("mapname"))) {
    image_environments_.push_back(*pbrt_image_environment(params, gs_.ctm, base_dir_, report_));
    return;
  }
  if (type == "projection") {
    try {
      scene_.lights.push_back(pbrt_projection_light(params, gs_.ctm, base_dir_, report_));
    } catch (const std::invalid_argument& e) {
      fail(d.place, e.what());
    }
    return;
  }
  if (auto light = pbrt_light(type, params, gs_.ctm, report_)) scene_.lights.push_back(std::move(*light));
}

void Builder::area_light_source(const PbrtToken& d) {
  require_world(d, true);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  gs_.emission = pbrt_area_emission(type, params, report_);
}

void Builder::shape(const PbrtToken& d) {
  require_world(d, true);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  const int alpha = textures_.shape_alpha(params);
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
  int material = current_material();
  if (alpha >= 0) {  // a cut-out: the material with the shape's alpha as its opacity
    auto [it, added] = masked_materials_.try_emplace({material, alpha}, int(scene_.materials.size()));
    if (added) {
      Material masked = scene_.materials[std::size_t(material)];
      masked.maps.opacity = alpha;
      masked.name += " (alpha)";
      scene_.materials.push_back(std::move(masked));
    }
    material = it->second;
  }
  m.face_material.assign(m.triangle_count(), static_cast<std::uint32_t>(material));
  m.name = scene_.materials[std::size_t(material)].name;
  const auto sphere = type == "sphere" ? exact_sphere(m, gs_.ctm.point({0, 0, 0})) : std::nullopt;
  add_mesh(std::move(m), gs_.emission, d.place, sphere);
}

void Builder::object_instance(const PbrtToken& d) {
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

void Builder::object_begin(const PbrtToken& d) {
  require_world(d, true);
  const std::string name = read_string(d);
  if (in_object_) fail(d.place, "ObjectBegin inside ObjectBegin \"" + current_object_ + "\"");
  if (objects_.count(name)) fail(d.place, "ObjectBegin: \"" + name + "\" is already defined");
  stack_.emplace_back('o', gs_);
  in_object_ = true;
  current_object_ = name;
  objects_[name];
}

void Builder::object_end(const PbrtToken& d) {
  if (!in_object_ || stack_.empty() || stack_.back().first != 'o') fail(d.place, "ObjectEnd without ObjectBegin");
  gs_ = stack_.back().second;
  stack_.pop_back();
  in_object_ = false;
}

void Builder::make_named_medium(const PbrtToken& d) {
  read_string(d);
  read_params();
  report_.count("MakeNamedMedium");
}

void Builder::medium_interface(const PbrtToken& d) {
  const std::string inside = read_string(d);
  std::string outside = inside;
  if (const PbrtToken* t = tokens_.peek(); t && t->kind == PbrtTokenKind::kString) outside = read_string(d);
  if (!inside.empty() || !outside.empty()) report_.count("MediumInterface");
}

void Builder::include(const PbrtToken& d) { tokens_.include(read_string(d), base_dir_, d.place); }

}  // namespace radiant::pbrt
