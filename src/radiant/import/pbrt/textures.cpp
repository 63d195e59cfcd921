#include "radiant/import/pbrt/textures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "radiant/image/texture_image.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

// pbrt's uv mapping: s = su u + du, t = sv v + dv.
UvTransform uv_mapping(const PbrtParams& params, const std::string& cls, ImportReport& report) {
  const std::string mapping = params.string("mapping", "uv");
  if (mapping != "uv") report.count("Texture \"" + cls + "\" mapping \"" + mapping + "\" (uv used)");
  UvTransform t;
  t.a = float(params.number("uscale", 1));
  t.e = float(params.number("vscale", 1));
  t.c = float(params.number("udelta", 0));
  t.f = float(params.number("vdelta", 0));
  return t;
}

Rgb clamped_mean(const Texture& t) {
  const Rgb m = texture_mean(t);
  return {std::clamp(m.r, 0.0f, 1.0f), std::clamp(m.g, 0.0f, 1.0f), std::clamp(m.b, 0.0f, 1.0f)};
}

}  // namespace

int PbrtTextures::add(Texture t) {
  scene_.textures.push_back(std::move(t));
  return static_cast<int>(scene_.textures.size() - 1);
}

int PbrtTextures::find(bool spectrum, const std::string& name, const PbrtParam& where) {
  const auto& table = spectrum ? spectrum_ : float_;
  const auto it = table.find(name);
  if (it != table.end()) return it->second;
  // A texture of a class Radiant does not read was counted where it was defined.
  if (unread_.count({spectrum, name})) return -1;
  // Named but never defined as that kind: pbrt-v4 refuses the scene.
  if ((spectrum ? float_ : spectrum_).count(name) || unread_.count({!spectrum, name}))
    fail(where, "\"" + name + "\" is a " + (spectrum ? "float" : "spectrum") + " texture");
  fail(where, "no " + std::string(spectrum ? "spectrum" : "float") + " texture named \"" + name + "\"" +
                  (name == defining_ ? " (a texture cannot be made of itself)" : ""));
}

std::shared_ptr<const MipMap> PbrtTextures::image(const std::string& file, bool raw, const PbrtParam& where) {
  std::filesystem::path path(file);
  if (path.is_relative() && !base_dir_.empty()) path = std::filesystem::path(base_dir_) / path;
  auto& cached = images_[path.string() + (raw ? "\n raw" : "\n srgb")];
  if (!cached) {
    try {
      report_.read_file(path.string());
      cached = std::make_shared<const MipMap>(read_texture_image(path.string(), raw), path.string());
    } catch (const std::exception& e) {
      fail(where, e.what());
    }
  }
  return cached;
}

Texture PbrtTextures::operand(const PbrtParams& params, const std::string& name, Rgb fallback, bool spectrum) {
  const PbrtParam* p = params.find(name);
  if (!p) return ConstantTexture{fallback};
  if (p->type == "texture") {
    if (p->strings.size() != 1) fail(*p, "expected one texture name");
    const int i = find(spectrum, p->strings[0], *p);
    if (i < 0) return ConstantTexture{fallback};
    return scene_.textures[std::size_t(i)];
  }
  if (p->type == "spectrum") {
    report_.count("Texture parameter \"spectrum " + name + "\" (" + "its default used)");
    return ConstantTexture{fallback};
  }
  // As the JSON loader's parts: a colour (or amount) below 0 would make no reflectance.
  const Rgb value = params.rgb(name).value_or(fallback);
  if (!value.is_finite()) fail(*p, "is not finite in single precision");
  if (value.min_component() < 0) fail(*p, "must be non-negative");
  return ConstantTexture{value};
}

void PbrtTextures::define(const std::string& name, const std::string& kind, const std::string& cls,
                          const PbrtParams& params, const PbrtPlace& at) {
  if (kind != "float" && kind != "spectrum")
    throw SceneError(at.str(), "", "Texture \"" + name + "\": the type must be \"float\" or \"spectrum\", not \"" + kind + "\"");
  const bool spectrum = kind == "spectrum";
  // pbrt-v4 refuses a second definition of a name (of the same kind).
  if ((spectrum ? spectrum_ : float_).count(name) || unread_.count({spectrum, name}))
    throw SceneError(at.str(), "", "Texture \"" + name + "\": redefining a " + kind + " texture (pbrt-v4 refuses it)");
  defining_ = name;
  Texture t;
  if (cls == "imagemap") {
    const PbrtParam* file = params.find("filename");
    if (!file || file->strings.size() != 1) throw SceneError(at.str(), "", "Texture \"imagemap\" needs \"string filename\"");
    const std::string encoding = params.string("encoding", "sRGB");
    if (encoding != "sRGB" && encoding != "linear") report_.count("Texture \"imagemap\" encoding \"" + encoding + "\" (sRGB used)");
    ImageTexture map;
    map.image = image(file->strings[0], encoding == "linear", *file);
    map.to_uv = uv_mapping(params, cls, report_);
    const std::string filter = params.string("filter", "bilinear");
    if (filter == "point") map.filter = TextureFilter::kNearest;
    else if (filter == "bilinear") map.filter = TextureFilter::kBilinear;
    else map.filter = TextureFilter::kTrilinear;  // trilinear, and ewa (anisotropic probes)
    if (filter != "point" && filter != "bilinear" && filter != "trilinear" && filter != "ewa" && filter != "EWA")
      report_.count("Texture \"imagemap\" filter \"" + filter + "\" (trilinear used)");
    const std::string wrap = params.string("wrap", "repeat");
    if (wrap == "clamp") map.wrap = TextureWrap::kClamp;
    else if (wrap != "repeat") report_.count("Texture \"imagemap\" wrap \"" + wrap + "\" (repeat used)");
    map.scale = Rgb(float(params.number("scale", 1)));
    if (params.boolean("invert", false)) report_.count("Texture \"imagemap\" invert");
    t = map;
  } else if (cls == "checkerboard") {
    if (params.integer("dimension", 2, 2, 3) == 3) report_.count("Texture \"checkerboard\" dimension 3 (2D used)");
    // pbrt's squares are 1 wide in (s, t), Radiant's 0.5 in uv'; tex1 where floor s + floor t is even.
    UvTransform m = uv_mapping(params, cls, report_);
    m.a *= 0.5f;
    m.c *= 0.5f;
    m.e *= 0.5f;
    m.f *= 0.5f;
    const Texture one = operand(params, "tex1", Rgb(1), spectrum), two = operand(params, "tex2", Rgb(0), spectrum);
    if (!std::holds_alternative<ConstantTexture>(one) || !std::holds_alternative<ConstantTexture>(two))
      report_.count("Texture \"checkerboard\" of textures (their means used)");
    t = CheckerTexture{texture_mean(one), texture_mean(two), m};
  } else if (cls == "constant") {
    t = operand(params, "value", Rgb(1), spectrum);
  } else if (cls == "scale") {
    t = scale_texture(texture_node(operand(params, "tex", Rgb(1), spectrum)), texture_node(operand(params, "scale", Rgb(1), false)));
  } else if (cls == "mix") {
    t = MixTexture{texture_node(operand(params, "tex1", Rgb(0), spectrum)), texture_node(operand(params, "tex2", Rgb(1), spectrum)),
                   texture_node(operand(params, "amount", Rgb(0.5f), false))};
  } else {
    report_.count("Texture \"" + cls + "\"");
    for (const PbrtParam* p : params.unused()) p->used = true;
    unread_.insert({spectrum, name});
    return;
  }
  count_unused(report_, "Texture \"" + cls + "\"", params);
  if (texture_lookups(t, kMaxTextureLookups) > kMaxTextureLookups)
    throw SceneError(at.str(), "", "Texture \"" + name + "\": made of more than " + std::to_string(kMaxTextureLookups) + " lookups");
  (spectrum ? spectrum_ : float_)[name] = add(std::move(t));
}

void PbrtTextures::bind(const std::string& type, const PbrtParams& params) {
  bound_ = {};
  remap_roughness_ = params.boolean("remaproughness", true);
  // Finds a texture-valued parameter without marking others used.
  auto bind_one = [&](const char* name, bool spectrum, int TextureSlots::*slot) {
    if (!params.has(name)) return;
    const PbrtParam& p = *params.find(name);
    if (p.type != "texture") return;
    if (p.strings.size() != 1) fail(p, "expected one texture name");
    const int i = find(spectrum, p.strings[0], p);
    if (i < 0) return;  // a class Radiant does not read (listed where it was defined): the constant stands in
    bound_.*slot = i;
    p.bound = true;
  };
  for (const char* name : {"reflectance", "Kd"}) bind_one(name, true, &TextureSlots::reflectance);
  if (type == "mirror") bind_one("Kr", true, &TextureSlots::reflectance);
  if (type != "dielectric" && type != "glass") bind_one("roughness", false, &TextureSlots::roughness);
  bind_one("displacement", false, &TextureSlots::bump);
  if (const PbrtParam* normal = params.has("normalmap") ? params.find("normalmap") : nullptr) {
    if (normal->strings.size() != 1) fail(*normal, "expected one file name");
    ImageTexture n;
    n.image = image(normal->strings[0], true, *normal);
    n.filter = TextureFilter::kBilinear;
    bound_.normal = add(n);
  }
}

void PbrtTextures::apply(Material& m, const std::string& type) {
  auto lost = [&](int slot, const char* what) {
    if (slot >= 0) report_.count("Material \"" + type + "\" texture-valued \"" + what + "\" (no such parameter in Radiant's model)");
  };
  if (has_reflectance(m.bsdf)) {
    m.maps.reflectance = bound_.reflectance;
    if (m.maps.reflectance >= 0) set_reflectance(m.bsdf, clamped_mean(scene_.textures[std::size_t(m.maps.reflectance)]));
  } else {
    lost(bound_.reflectance, "reflectance");
  }
  if (has_roughness(m.bsdf)) {
    m.maps.roughness = bound_.roughness;
    m.maps.roughness_map = remap_roughness_ ? RoughnessMap::kSqrt : RoughnessMap::kAlpha;
    if (m.maps.roughness >= 0) {
      const Rgb mean = clamped_mean(scene_.textures[std::size_t(m.maps.roughness)]);
      const float r = (mean.r + mean.g + mean.b) / 3;
      set_roughness(m.bsdf, alpha_of(m.maps.roughness_map, r));
    }
  } else {
    lost(bound_.roughness, "roughness");
  }
  m.maps.bump = bound_.bump;
  m.maps.normal = bound_.normal;
  m.maps.bitangent_from_uv = false;  // pbrt's frame: y = n x dpdu
}

int PbrtTextures::float_texture(const PbrtParam& p) {
  if (p.strings.size() != 1) fail(p, "expected one texture name");
  return find(false, p.strings[0], p);
}

int PbrtTextures::shape_alpha(const PbrtParams& params) {
  if (!params.has("alpha")) return -1;
  const PbrtParam& p = *params.find("alpha");
  if (p.type == "texture") {
    if (p.strings.size() != 1) fail(p, "expected one texture name");
    return find(false, p.strings[0], p);  // -1 (opaque) for a class Radiant does not read
  }
  const double v = params.number("alpha", 1);
  if (!(v >= 0 && v <= 1)) fail(p, "must be in [0, 1]");
  return v == 1 ? -1 : add(ConstantTexture{Rgb(float(v))});
}

}  // namespace radiant
