#include "radiant/import/pbrt/lights.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "radiant/image/texture_image.h"

#include "radiant/import/pbrt/blackbody.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

// A light's spectrum times its "scale". pbrt-v4 turns "rgb L" into an illuminant spectrum
// (the RGB times the colour space's illuminant, D65 for sRGB) and divides the light's scale by
// that illuminant's luminance, so on an sRGB film the rendered RGB is the given RGB; Radiant
// uses the RGB as is. The named illuminant "stdillum-D65" is white (1, 1, 1) for the same
// reason; a "blackbody" is its colour at luminance 1 (blackbody.h); other spectra are
// counted and white stands in.
Rgb emitted(const PbrtParams& params, const std::string& name, const std::string& context,
            ImportReport& report) {
  Rgb c(1);
  if (params.has(name)) {
    const PbrtParam& p = *params.find(name);
    if (p.type == "rgb" || p.type == "color" || p.type == "float") {
      c = *params.rgb(name);
    } else if (p.type == "spectrum" && p.strings.size() == 1 && p.strings[0] == "stdillum-D65") {
      c = Rgb(1);
    } else if (p.type == "blackbody") {
      if (p.numbers.size() != 1 || !(p.numbers[0] > 0)) fail(p, "expected one temperature > 0 (kelvin)");
      c = pbrt_blackbody_rgb(p.numbers[0]);
    } else {
      report.count(context + " \"" + p.declaration() + "\" (white used)");
    }
    if (c.min_component() < 0) fail(p, "emission must be >= 0");
  }
  const PbrtParam* s = params.find("scale");
  const float scale = static_cast<float>(params.number("scale", 1));
  if (s && scale < 0) fail(*s, "scale must be >= 0");
  if (params.has("power")) {
    params.find("power");
    report.count(context + " \"power\" (scale and spectrum used as given)");
  }
  const Rgb value = c * scale;
  if (!value.is_finite()) {
    const PbrtParam* at = s ? s : params.find(name);
    throw SceneError(at ? at->place.str() : std::string("<pbrt>"), "", context + ": emission overflows the float range");
  }
  return value;
}

Vec3 point_param(const PbrtParams& params, const std::string& name, Vec3 fallback) {
  const PbrtParam* p = params.find(name);
  if (!p) return fallback;
  const auto v = params.vec3s(name);
  if (v.size() != 1) fail(*p, "expected one point");
  return v[0];
}

Vec3 position(const PbrtParams& params, const Transform& to_world, Vec3 from) {
  const Vec3 p = to_world.point(from);
  if (!is_finite(p)) {
    const PbrtParam* at = params.find("from");
    throw SceneError(at ? at->place.str() : std::string("<pbrt>"), "", "light position beyond the float range");
  }
  return p;
}

Vec3 direction(const PbrtParam* at, const Transform& to_world, Vec3 from, Vec3 to) {
  const Vec3 d = to_world.vector(to - from);
  if (!(length_squared(d) > 0) || !is_finite(d)) {
    const std::string where = at ? at->place.str() : std::string("<pbrt>");
    throw SceneError(where, "", "light direction: \"from\" and \"to\" must differ");
  }
  return normalize(d);
}

}  // namespace

std::optional<Light> pbrt_light(const std::string& type, const PbrtParams& params, const Transform& to_world,
                                ImportReport& report) {
  const std::string context = "LightSource \"" + type + "\"";
  std::optional<Light> light;
  if (type == "point") {
    const Rgb intensity = emitted(params, "I", context, report);
    light = PointLight{position(params, to_world, point_param(params, "from", {0, 0, 0})), intensity, std::nullopt, false};
  } else if (type == "spot") {
    const Rgb intensity = emitted(params, "I", context, report);
    const Vec3 from = point_param(params, "from", {0, 0, 0}), to = point_param(params, "to", {0, 0, 1});
    const double cone = params.number("coneangle", 30), delta = params.number("conedelta", 5);
    if (!(cone > 0 && cone <= 180)) fail(*params.find("coneangle"), "coneangle must be in (0, 180]");
    if (delta < 0) fail(*params.find("conedelta"), "conedelta must be >= 0");
    // pbrt-v4's falloff is a smoothstep in cos between cos(coneangle) and
    // cos(coneangle - conedelta): Radiant's spot light exactly.
    SpotLight s;
    s.position = position(params, to_world, from);
    s.direction = direction(params.find("to"), to_world, from, to);
    s.intensity = intensity;
    s.cos_outer = static_cast<float>(std::cos(cone * kPi / 180));
    s.cos_inner = static_cast<float>(std::cos(std::max(cone - delta, 0.0) * kPi / 180));
    if (s.cos_inner <= s.cos_outer) s.cos_inner = std::nextafter(s.cos_outer, 2.0f);
    light = s;
  } else if (type == "distant") {
    const Rgb irradiance = emitted(params, "L", context, report);
    const Vec3 from = point_param(params, "from", {0, 0, 0}), to = point_param(params, "to", {0, 0, 1});
    // pbrt's light travels from "from" towards "to"; its L is the irradiance it delivers
    // to a surface facing it.
    light = DistantLight{direction(params.find("to"), to_world, from, to), irradiance};
  } else if (type == "infinite") {
    // A constant environment (image maps are pbrt_image_environment's): one lat-long pixel
    // of radiance L over the whole sphere.
    Film map(1, 1);
    map.at(0, 0) = emitted(params, "L", context, report);
    if (!map.at(0, 0).is_black()) light = EnvironmentLight::from_image(std::move(map));
  } else {
    report.count(context);
    for (const PbrtParam* p : params.unused()) p->used = true;
  }
  count_unused(report, context, params);
  return light;
}

std::optional<PbrtImageEnvironment> pbrt_image_environment(const PbrtParams& params, const Transform& to_world,
                                                           const std::string& base_dir, ImportReport& report) {
  const bool v3 = params.has("mapname");
  const PbrtParam* file = params.find(v3 ? "mapname" : "filename");
  if (!file) return std::nullopt;
  if (file->strings.size() != 1) fail(*file, "expected one file name");
  if (v3 && params.has("filename")) fail(*params.find("filename"), "an infinite light takes \"mapname\" or \"filename\", not both");
  if (!v3 && params.has("L")) fail(*params.find("L"), "an infinite light takes \"L\" or \"filename\", not both");
  std::filesystem::path path(file->strings[0]);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  PbrtImageEnvironment env{Film(1, 1), to_world, v3};
  try {
    report.read_file(path.string());
    // pbrt-v3 decodes 8-bit maps from sRGB; pbrt-v4's equal-area maps are read as stored.
    env.square = read_texture_image(path.string(), !v3);
  } catch (const std::exception& e) {
    fail(*file, e.what());
  }
  if (!v3 && env.square.width() != env.square.height())
    fail(*file, "pbrt-v4 environment maps are square (equal-area), this one is " + std::to_string(env.square.width()) + " x " +
                    std::to_string(env.square.height()));
  // pbrt-v3 multiplies its map by L and scale; pbrt-v4 by scale.
  const Rgb factor = v3 ? emitted(params, "L", "LightSource \"infinite\"", report)
                        : [&] {
                            const PbrtParam* s = params.find("scale");
                            const float scale = static_cast<float>(params.number("scale", 1));
                            if (s && !(scale >= 0)) fail(*s, "scale must be >= 0");
                            return Rgb(scale);
                          }();
  for (Rgb& p : env.square.pixels()) p = p * factor;
  if (params.has("illuminance")) {
    params.find("illuminance");
    report.count("LightSource \"infinite\" \"illuminance\" (the map's own scale used)");
  }
  count_unused(report, "LightSource \"infinite\"", params);
  return env;
}

SpotLight pbrt_projection_light(const PbrtParams& params, const Transform& to_world, const std::string& base_dir,
                                ImportReport& report) {
  const std::string context = "LightSource \"projection\"";
  const PbrtParam* file = params.find("filename");
  if (!file || file->strings.size() != 1) throw std::invalid_argument(context + " needs \"string filename\"");
  std::filesystem::path path(file->strings[0]);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  ImageTexture image;
  try {
    report.read_file(path.string());
    image.image = std::make_shared<const MipMap>(read_texture_image(path.string(), false), path.string());
  } catch (const std::exception& e) {
    fail(*file, e.what());
  }
  image.wrap = TextureWrap::kClamp;
  image.filter = TextureFilter::kNearest;
  const PbrtParam* s = params.find("scale");
  const float scale = static_cast<float>(params.number("scale", 1));
  if (s && !(scale >= 0 && std::isfinite(scale))) fail(*s, "scale must be >= 0");
  if (params.has("power")) {
    params.find("power");
    report.count(context + " \"power\" (scale used as given)");
  }
  const PbrtParam* f = params.find("fov");
  const double fov = params.number("fov", 90);
  if (f && !(fov > 0 && fov < 180)) fail(*f, "fov must be in (0, 180) degrees");
  SpotLight light;
  light.position = to_world.point({0, 0, 0});
  const Vec3 axis = to_world.vector({0, 0, 1}), x = to_world.vector({1, 0, 0}), y = to_world.vector({0, 1, 0});
  if (!(length(axis) > 0 && length(x) > 0 && length(y) > 0) || !is_finite(axis))
    throw std::invalid_argument(context + ": the transform collapses the light's frame");
  light.direction = normalize(axis);
  light.intensity = Rgb(scale);
  light.cos_inner = -1;  // no falloff: the image bounds the light
  light.cos_outer = -2;
  const float aspect = float(image.image->width(0)) / float(image.image->height(0));
  const float t = static_cast<float>(std::tan(fov * kPi / 360));
  light.pattern.tan_x = t * std::max(aspect, 1.0f);
  light.pattern.tan_y = t * std::max(1.0f, 1 / aspect);
  // The image's left column at the frame's -x, its top row at +y (after pbrt's flip).
  light.pattern.x_axis = normalize(x);
  light.pattern.y_axis = normalize(y);
  light.pattern.dark_outside = true;
  light.pattern.image = std::make_shared<const Texture>(image);
  count_unused(report, context, params);
  return light;
}

std::optional<PbrtEmission> pbrt_area_emission(const std::string& type, const PbrtParams& params,
                                               ImportReport& report) {
  const std::string context = "AreaLightSource \"" + type + "\"";
  if (type != "diffuse") {
    report.count(context);
    for (const PbrtParam* p : params.unused()) p->used = true;
    return std::nullopt;
  }
  PbrtEmission e{emitted(params, "L", context, report), params.boolean("twosided", false)};
  if (params.has("filename")) {
    params.find("filename");
    report.count(context + " \"filename\" (image emission; L used)");
  }
  count_unused(report, context, params);
  if (e.radiance.is_black()) return std::nullopt;
  return e;
}

}  // namespace radiant
