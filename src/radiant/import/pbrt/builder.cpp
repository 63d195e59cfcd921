#include "radiant/import/pbrt/builder.h"

#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "radiant/import/common/bake.h"
#include "radiant/import/common/excerpt.h"
#include "radiant/import/pbrt/camera.h"
#include "radiant/import/pbrt/environment_map.h"
#include "radiant/import/pbrt/materials.h"
#include "radiant/import/pbrt/unsupported.h"
#include "radiant/scene/scene_error.h"

namespace radiant {
namespace pbrt {

namespace {

// Every triangle of the scene together, instances included: beyond this an import would
// need gigabytes (instancing makes that easy to ask for in a few lines).
constexpr std::size_t kMaxTriangles = std::size_t(1) << 24;

// Every directive pbrt-v4 defines (and pbrt-v3's WorldEnd), by name.
const std::unordered_map<std::string_view, Builder::Directive>& directives() {
  static const std::unordered_map<std::string_view, Builder::Directive> table = {
      {"Identity", &Builder::identity},
      {"Translate", &Builder::translate},
      {"Scale", &Builder::scale},
      {"Rotate", &Builder::rotate},
      {"LookAt", &Builder::look_at},
      {"Transform", &Builder::transform},
      {"ConcatTransform", &Builder::concat_transform},
      {"CoordinateSystem", &Builder::coordinate_system},
      {"CoordSysTransform", &Builder::coord_sys_transform},
      {"ActiveTransform", &Builder::active_transform},
      {"TransformTimes", &Builder::transform_times},
      {"Camera", &Builder::camera},
      {"Film", &Builder::film},
      {"Sampler", &Builder::sampler},
      {"Integrator", &Builder::integrator},
      {"PixelFilter", &Builder::pixel_filter},
      {"Accelerator", &Builder::accelerator},
      {"ColorSpace", &Builder::color_space},
      {"Option", &Builder::option},
      {"WorldBegin", &Builder::world_begin},
      {"WorldEnd", &Builder::world_end},
      {"AttributeBegin", &Builder::attribute_begin},
      {"AttributeEnd", &Builder::attribute_end},
      {"TransformBegin", &Builder::attribute_begin},
      {"TransformEnd", &Builder::attribute_end},
      {"Attribute", &Builder::attribute},
      {"ReverseOrientation", &Builder::reverse_orientation},
      {"Material", &Builder::material},
      {"MakeNamedMaterial", &Builder::make_named_material},
      {"NamedMaterial", &Builder::named_material},
      {"Texture", &Builder::texture},
      {"LightSource", &Builder::light_source},
      {"AreaLightSource", &Builder::area_light_source},
      {"Shape", &Builder::shape},
      {"ObjectBegin", &Builder::object_begin},
      {"ObjectEnd", &Builder::object_end},
      {"ObjectInstance", &Builder::object_instance},
      {"MakeNamedMedium", &Builder::make_named_medium},
      {"MediumInterface", &Builder::medium_interface},
      {"Include", &Builder::include},
      {"Import", &Builder::include},
  };
  return table;
}

}  // namespace

[[noreturn]] void fail(const PbrtPlace& place, const std::string& what) { throw SceneError(place.str(), "", what); }

std::string describe(const PbrtToken& t) {
  switch (t.kind) {
    case PbrtTokenKind::kIdentifier: return "'" + excerpt(t.text) + "'";
    case PbrtTokenKind::kString: return "string \"" + excerpt(t.text) + "\"";
    case PbrtTokenKind::kNumber: return "number " + excerpt(t.text);
    case PbrtTokenKind::kOpenBracket: return "'['";
    case PbrtTokenKind::kCloseBracket: return "']'";
  }
  return "?";
}

void Builder::dispatch(const PbrtToken& d) {
  const auto it = directives().find(d.text);
  if (it == directives().end()) fail(d.place, "unknown directive '" + excerpt(d.text) + "'");
  (this->*(it->second))(d);
}

PbrtImport Builder::run() {
  scene_.source = source_;
  // pbrt's defaults where a file says nothing: 16 samples, path depth 5.
  scene_.settings.spp = 16;
  scene_.settings.max_depth = 5;
  while (auto t = tokens_.next()) {
    if (t->kind != PbrtTokenKind::kIdentifier) fail(t->place, "expected a directive, got " + describe(*t));
    dispatch(*t);
  }
  PbrtImport out;
  finish(out);
  out.scene = std::move(scene_);
  return out;
}

void Builder::finish(PbrtImport& out) {
  Scene& s = scene_;
  try {
    const PbrtCameraMapping cam = pbrt_camera(camera_from_world_, fov_, width_, height_);
    s.camera = cam.camera;
    s.camera.projection = projection_;
    // pbrt's default screen window spans [-1, 1] on the shorter image side.
    s.camera.ortho_height = float(screen_height_ > 0 ? screen_height_ : width_ >= height_ ? 2.0 : 2.0 * height_ / width_);
    s.camera.lens_radius = float(lens_radius_);
    s.camera.focus_distance = float(focal_distance_);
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
          sp->pattern.x_axis = cam.mirror->vector(sp->pattern.x_axis);
          sp->pattern.y_axis = cam.mirror->vector(sp->pattern.y_axis);
        }
        if (auto* dl = std::get_if<DistantLight>(&light)) dl->direction = cam.mirror->vector(dl->direction);
      }
    }
    for (const PbrtImageEnvironment& env : image_environments_) {
      const Transform light_from_world = cam.mirror ? env.to_world.inverse() * cam.mirror->inverse() : env.to_world.inverse();
      s.lights.push_back(EnvironmentLight::from_image(env.v3_lat_long ? lat_long_from_pbrt_v3(env.square, light_from_world)
                                                                      : lat_long_from_equal_area(env.square, light_from_world)));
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
      fail(emitters_[i]->place, std::string("Shape: ") + e.what());
    }
  }
  fit_lights_to_scene(s.lights, bounds_of(s.meshes));
  if (!stack_.empty()) report_.count("AttributeBegin/TransformBegin/ObjectBegin left open at the end");
  for (const std::string& included : tokens_.included_files()) report_.read_file(included);
  report_.summarize(source_, kPbrtUnsupportedHeading);
  if (degenerate_ > 0) report_.warn(source_, "dropped " + std::to_string(degenerate_) + " degenerate triangle(s)");
  out.report = std::move(report_);
}

int Builder::current_material() {
  if (gs_.material >= 0) return gs_.material;
  if (default_material_ < 0) {
    default_material_ = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(pbrt_default_material());
  }
  return default_material_;
}

int Builder::make_material(const std::string& name, const std::string& type, const PbrtParams& params,
                            const PbrtPlace& at) {
  if (type == "mix") {
    // pbrt picks materials[1] with probability "amount" (0.5) per shading point: a blend
    // composite, which the ray tracer resolves the same way.
    const PbrtParam* list = params.find("materials");
    if (!list || list->strings.size() != 2) fail(at, "Material \"mix\" needs \"string materials\" with two names");
    Material m;
    m.name = name;
    m.parts.kind = MaterialParts::Kind::kBlend;
    int* part[2] = {&m.parts.a, &m.parts.b};
    for (int i = 0; i < 2; ++i) {
      const auto it = named_materials_.find(list->strings[std::size_t(i)]);
      if (it == named_materials_.end()) fail(list->place, "Material \"mix\": no material named \"" + list->strings[std::size_t(i)] + "\"");
      *part[i] = it->second;
    }
    const PbrtParam* amount = params.find("amount");
    if (amount && amount->type == "texture") {
      m.parts.weight_texture = textures_.float_texture(*amount);
    } else {
      m.parts.weight = static_cast<float>(params.number("amount", 0.5));
      if (!(m.parts.weight >= 0 && m.parts.weight <= 1) && amount) fail(amount->place, "Material \"mix\": amount must be in [0, 1]");
    }
    count_unused(report_, "Material \"mix\"", params);
    scene_.materials.push_back(std::move(m));
    return static_cast<int>(scene_.materials.size() - 1);
  }
  const int index = static_cast<int>(scene_.materials.size());
  if (type == "interface") interface_materials_.insert(index);
  textures_.bind(type, params);
  Material m = pbrt_material(name, type, params, report_);
  textures_.apply(m, type);
  scene_.materials.push_back(std::move(m));
  return index;
}

void Builder::add_mesh(TriangleMesh mesh, std::optional<PbrtEmission> emission, const PbrtPlace& place,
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
}  // namespace pbrt

PbrtImport import_pbrt(const std::string& text, const std::string& source_name, const std::string& base_dir,
                       const FileAccess& access) {
  return pbrt::Builder(text, source_name, base_dir, access).run();
}

}  // namespace radiant
