// Mitsuba emitter plugins that stand on their own -> Radiant lights: point, spot (with its
// texture), projector, directional, constant (a uniform environment) and envmap. Area emitters belong to shapes
// (shapes.cpp).

#include <cmath>
#include <map>

#include "radiant/image/image_io.h"
#include "radiant/import/mitsuba/context.h"
#include "radiant/import/mitsuba/textures.h"

namespace radiant {

namespace {

// A direction the light shines along: the parameter if given, else to_world's +z.
Vec3 shine_direction(const MitsubaElement& e, const MitsubaContext& ctx, const char* parameter) {
  if (parameter) {
    if (const auto d = vector_parameter(e, parameter)) {
      if (!(length_squared(*d) > 0)) find_parameter(e, parameter)->fail("the direction is the zero vector");
      const Vec3 world = ctx.world ? ctx.world->vector(*d) : *d;
      return normalize(world);
    }
  }
  const Vec3 d = ctx.placement(e).vector({0, 0, 1});
  if (!(length_squared(d) > 0) || !is_finite(d)) e.fail("to_world gives no direction");
  return normalize(d);
}

PointLight point(const MitsubaElement& e, MitsubaContext& ctx) {
  PointLight light;
  light.intensity = color_parameter(e, "intensity", Rgb(1), ColorKind::kUnbounded, ctx.report);
  const auto position = vector_parameter(e, "position");
  const Transform place = ctx.placement(e);
  light.position = position ? (ctx.world ? ctx.world->point(*position) : *position) : place.point({0, 0, 0});
  if (position && find_parameter(e, "to_world")) e.fail("give either position or to_world, not both");
  return light;
}

// Mitsuba's spot has full intensity within beam_width of its axis and falls to 0 at
// cutoff_angle (linearly in angle); Radiant eases between the same two angles along a
// smoothstep in cos, which is close, not equal.
SpotLight spot(const MitsubaElement& e, MitsubaContext& ctx) {
  SpotLight light;
  light.intensity = color_parameter(e, "intensity", Rgb(1), ColorKind::kUnbounded, ctx.report);
  const Transform place = ctx.placement(e);
  light.position = place.point({0, 0, 0});
  light.direction = shine_direction(e, ctx, nullptr);
  const float cutoff = float_parameter(e, "cutoff_angle", 20);
  const float beam = float_parameter(e, "beam_width", 0.75f * cutoff);
  if (!(cutoff > 0 && cutoff <= 180)) e.fail("cutoff_angle must be in (0, 180]");
  if (!(beam >= 0 && beam <= cutoff)) e.fail("beam_width must be in [0, cutoff_angle]");
  light.cos_outer = std::cos(radians(cutoff));
  light.cos_inner = std::cos(radians(beam));
  if (light.cos_inner <= light.cos_outer) light.cos_inner = std::nextafter(light.cos_outer, 2.0f);
  if (find_parameter(e, "texture")) {
    // Mitsuba looks the texture up at uv = (1 + x / (z tan(cutoff))) / 2 and likewise for y,
    // (x, y, z) the direction in the light's frame.
    if (cutoff >= 90) {
      ctx.report.count("emitter 'spot': texture with cutoff_angle >= 90 (ignored)");
    } else if (const int t = texture_slot(e, "texture", ctx); t >= 0) {
      light.pattern.image = std::make_shared<const Texture>(ctx.scene.textures[std::size_t(t)]);
      light.pattern.x_axis = normalize(place.vector({1, 0, 0}));
      light.pattern.y_axis = normalize(place.vector({0, 1, 0}));
      light.pattern.tan_x = light.pattern.tan_y = std::tan(radians(cutoff));
      light.pattern.dark_outside = false;
    }
  }
  return light;
}

// Mitsuba's projector: the reverse of its perspective camera. The irradiance texture is
// looked up where a direction meets the image plane of a camera with the same fov (its +x
// to the image's left, +y up), and the intensity is pi scale texture / cos^3 (a constant
// texture lights the plane z = 1 evenly); nothing leaves outside the image.
SpotLight projector(const MitsubaElement& e, MitsubaContext& ctx) {
  SpotLight light;
  const float scale = float_parameter(e, "scale", 1);
  if (!(scale >= 0 && std::isfinite(scale))) e.fail("scale must be >= 0");
  const Transform place = ctx.placement(e);
  // Mitsuba maps receivers through the inverse of to_world: scaling its axes by (sx, sy, sz)
  // widens the image by sx / sz and sy / sz, and (its normal being to_world's unnormalised
  // +z) makes it sz times as bright.
  const Vec3 ax = place.vector({1, 0, 0}), ay = place.vector({0, 1, 0}), az = place.vector({0, 0, 1});
  const float sx = length(ax), sy = length(ay), sz = length(az);
  if (!(sx > 0 && sy > 0 && sz > 0 && std::isfinite(sx * sy * sz))) e.fail("to_world collapses the projector's frame");
  if (std::abs(dot(ax, ay)) > 1e-4f * sx * sy || std::abs(dot(ax, az)) > 1e-4f * sx * sz || std::abs(dot(ay, az)) > 1e-4f * sy * sz)
    ctx.report.count("emitter 'projector': a sheared to_world (its axes' lengths used)");
  light.intensity = Rgb(kPi * scale * sz);
  if (!light.intensity.is_finite()) find_parameter(e, "scale")->fail("the projector's intensity overflows single precision");
  light.position = place.point({0, 0, 0});
  light.direction = shine_direction(e, ctx, nullptr);
  light.cos_inner = -1;  // no falloff: the image bounds the light
  light.cos_outer = -2;
  if (!find_parameter(e, "irradiance")) e.fail("missing parameter \"irradiance\"");
  const int t = texture_slot(e, "irradiance", ctx);  // -1: a texture Radiant does not read (counted)
  light.pattern.image = std::make_shared<const Texture>(t >= 0 ? ctx.scene.textures[std::size_t(t)] : Texture(ConstantTexture{Rgb(1)}));
  float aspect = 1;  // Mitsuba's: the texture's resolution, 1 x 1 for all but bitmaps
  if (const auto* image = std::get_if<ImageTexture>(light.pattern.image.get()))
    aspect = float(image->image->width(0)) / float(image->image->height(0));
  const float tan_half = std::tan(vertical_fov(e, aspect) / 2);
  light.pattern.tan_y = tan_half * sy / sz;
  light.pattern.tan_x = tan_half * aspect * sx / sz;
  if (!(std::isfinite(light.pattern.tan_x) && std::isfinite(light.pattern.tan_y) && light.pattern.tan_x > 0 &&
        light.pattern.tan_y > 0))
    e.fail("to_world stretches the projector's frustum beyond single precision");
  light.pattern.x_axis = -ax * (1 / sx);
  light.pattern.y_axis = -ay * (1 / sy);
  light.pattern.dark_outside = true;
  light.pattern.even_on_plane = true;
  return light;
}

DistantLight directional(const MitsubaElement& e, MitsubaContext& ctx) {
  DistantLight light;
  light.irradiance = color_parameter(e, "irradiance", Rgb(1), ColorKind::kUnbounded, ctx.report);
  light.direction = shine_direction(e, ctx, "direction");
  return light;
}

// A uniform environment: a one-pixel map, which covers the whole sphere of directions.
EnvironmentLight constant(const MitsubaElement& e, MitsubaContext& ctx) {
  Film image(1, 1);
  image.at(0, 0) = color_parameter(e, "radiance", Rgb(1), ColorKind::kUnbounded, ctx.report);
  return EnvironmentLight::from_image(std::move(image));
}

// Mitsuba looks a direction d up at u = atan2(d.x, -d.z) / 2 pi in the map's frame; Radiant's
// map centre looks along -z: the two differ by half a turn about +y. A to_world that turns
// about +y by a adds -a to Radiant's rotation; other to_world transforms cannot be expressed.
std::optional<EnvironmentLight> envmap(const MitsubaElement& e, MitsubaContext& ctx) {
  const MitsubaElement* file = find_parameter(e, "filename");
  if (!file) e.fail("missing parameter \"filename\"");
  const std::string path = ctx.resolve_path(file->attribute("value"), *file);
  const float scale = float_parameter(e, "scale", 1);
  if (!(scale >= 0)) e.fail("scale must be >= 0");
  float rotation = kPi;
  const Transform place = ctx.placement(e);
  const Vec3 x = place.vector({1, 0, 0}), y = place.vector({0, 1, 0});
  if (place.swaps_handedness() || std::abs(y.x) > 1e-4f || std::abs(y.z) > 1e-4f || std::abs(y.y - 1) > 1e-4f ||
      std::abs(length(x) - 1) > 1e-4f || std::abs(x.y) > 1e-4f)
    ctx.report.count("emitter 'envmap': to_world other than a turn about +y, or a mirrored sensor (ignored)");
  else
    rotation -= std::atan2(-x.z, x.x);
  for (const char* key : {"filter_type", "wrap_mode"}) find_parameter(e, key);
  Film image;
  try {
    ctx.report.read_file(path);
    image = read_image(path);
  } catch (const std::exception& error) {
    file->fail(std::string("cannot read the environment map: ") + error.what());
  }
  if (image.width() < 1 || image.height() < 1) file->fail("the environment map is empty");
  for (Rgb& p : image.pixels()) {
    if (!p.is_finite() || p.min_component() < 0) file->fail("the environment map has a negative or non-finite pixel");
    p = p * scale;
  }
  return EnvironmentLight::from_image(std::move(image), rotation);
}

// Every emitter plugin Radiant reads, by type, each adding its light.
using EmitterPlugin = void (*)(const MitsubaElement& e, MitsubaContext& ctx);
const std::map<std::string, EmitterPlugin, std::less<>>& emitter_plugins() {
  static const std::map<std::string, EmitterPlugin, std::less<>> table = {
      {"point", [](const MitsubaElement& e, MitsubaContext& ctx) { ctx.scene.lights.emplace_back(point(e, ctx)); }},
      {"spot", [](const MitsubaElement& e, MitsubaContext& ctx) { ctx.scene.lights.emplace_back(spot(e, ctx)); }},
      {"projector", [](const MitsubaElement& e, MitsubaContext& ctx) { ctx.scene.lights.emplace_back(projector(e, ctx)); }},
      {"directional",
       [](const MitsubaElement& e, MitsubaContext& ctx) { ctx.scene.lights.emplace_back(directional(e, ctx)); }},
      {"constant", [](const MitsubaElement& e, MitsubaContext& ctx) { ctx.scene.lights.emplace_back(constant(e, ctx)); }},
      {"envmap",
       [](const MitsubaElement& e, MitsubaContext& ctx) {
         if (auto env = envmap(e, ctx)) ctx.scene.lights.emplace_back(std::move(*env));
       }},
      {"area",
       [](const MitsubaElement& e, MitsubaContext& ctx) {
         ctx.report.count("emitter 'area' not attached to a shape (ignored)");
         for (const MitsubaElement& c : e.children) c.used = true;
       }},
  };
  return table;
}

}  // namespace

void add_mitsuba_emitter(const MitsubaElement& e, MitsubaContext& ctx) {
  e.used = true;
  if (const auto it = emitter_plugins().find(e.type()); it != emitter_plugins().end()) {
    it->second(e, ctx);
  } else {
    ctx.report.count(plugin_name(e) + " (ignored)");
    for (const MitsubaElement& c : e.children) c.used = true;
  }
  note_unused(e, ctx.report);
}

}  // namespace radiant
