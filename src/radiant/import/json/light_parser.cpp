// The "lights" section: point, distant, spot, projector, line, sky and environment lights (area lights
// come from emitting objects). Units and meaning: docs/lights.md.

#include <cmath>
#include <filesystem>

#include "radiant/image/image_io.h"
#include "radiant/import/json/scene_parsers.h"
#include "radiant/geometry/unit_direction.h"

namespace radiant {

namespace {

// A direction: not zero; normalised silently, since only the direction is meant.
Vec3 direction_at(const JsonNode& node, const std::string& key) {
  const JsonNode d = node.at(key);
  const Vec3 unit = unit_direction(d.vec3());
  if (unit == Vec3(0, 0, 0)) d.fail(key + " is the zero vector");
  return unit;
}

PointLight parse_point_light(const JsonNode& node) {
  node.allow_only({"type", "position", "intensity"});
  PointLight light;
  light.position = node.at("position").vec3();
  light.intensity = node.at("intensity").rgb(kNonNegative);
  return light;
}

DistantLight parse_distant_light(const JsonNode& node) {
  node.allow_only({"type", "direction", "irradiance"});
  DistantLight light;
  light.direction = direction_at(node, "direction");
  light.irradiance = node.at("irradiance").rgb(kNonNegative);
  return light;
}

// The texture that "image" names, shared by the light.
std::shared_ptr<const Texture> light_image(const JsonNode& image, const TextureIndex& textures,
                                           const std::vector<Texture>& values) {
  const auto t = textures.find(image.string());
  if (t == textures.end()) image.fail("no texture named '" + image.string() + "' in \"textures\"");
  auto texture = std::make_shared<const Texture>(values[t->second]);
  const Rgb mean = texture_mean(*texture);
  if (!mean.is_finite()) image.fail("a light's image is not finite (its values overflow single precision)");
  if (!(mean.min_component() >= 0)) image.fail("a light's image must be non-negative");
  return texture;
}

// The image plane's axes for a light shining along `axis`: x to the right and y up as seen
// from behind the light, `up` (default +y, or +z for a light shining along y) giving up.
void orient(LightPattern& p, Vec3 axis, const JsonNode& node) {
  Vec3 up = node.has("up") ? direction_at(node, "up") : std::abs(axis.y) > 0.999f ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
  const Vec3 right = cross(axis, up);
  if (!(length(right) > 1e-4f)) node.at("up").fail("up is parallel to the light's direction");
  p.x_axis = normalize(right);
  p.y_axis = normalize(cross(p.x_axis, axis));
}

SpotLight parse_spot_light(const JsonNode& node, const TextureIndex& textures, const std::vector<Texture>& values) {
  node.allow_only({"type", "position", "direction", "intensity", "inner_angle", "outer_angle", "image", "up"});
  SpotLight light;
  light.position = node.at("position").vec3();
  light.direction = direction_at(node, "direction");
  light.intensity = node.at("intensity").rgb(kNonNegative);
  const float outer = node.number_or("outer_angle", 30, {0, 180, true, false});
  const float inner = node.number_or("inner_angle", 0.75f * outer, {0, 180, false, false});
  if (inner > outer) node.at("inner_angle").fail("inner_angle " + format_number(inner) +
                                                 " exceeds outer_angle " + format_number(outer));
  light.cos_inner = std::cos(radians(inner));
  light.cos_outer = std::cos(radians(outer));
  if (const auto image = node.find("image")) {
    // The image spans the outer cone (a square inscribing its circle, Mitsuba's mapping).
    if (!(outer < 90)) node.at("outer_angle").fail("a spot light with an image needs outer_angle < 90");
    light.pattern.image = light_image(*image, textures, values);
    light.pattern.tan_x = light.pattern.tan_y = std::tan(radians(outer));
    light.pattern.dark_outside = false;
    orient(light.pattern, light.direction, node);
  } else if (node.has("up")) {
    node.at("up").fail("up orients a spot light's image; this light has none");
  }
  return light;
}

// A projector: a point source casting an image through a frustum (a slide projector). Its
// intensity where the image is 1 is "intensity" (W/sr); no light leaves outside the image.
SpotLight parse_projector(const JsonNode& node, const TextureIndex& textures, const std::vector<Texture>& values) {
  node.allow_only({"type", "position", "direction", "up", "image", "fov", "aspect", "intensity"});
  SpotLight light;
  light.position = node.at("position").vec3();
  light.direction = direction_at(node, "direction");
  light.intensity = node.has("intensity") ? node.at("intensity").rgb(kNonNegative) : Rgb(1);
  light.cos_inner = -1;  // no falloff: the image bounds the light
  light.cos_outer = -2;
  light.pattern.image = light_image(node.at("image"), textures, values);
  const float fov = node.number_or("fov", 30, {0, 180, true, true});
  float aspect = 1;
  if (const auto* image = std::get_if<ImageTexture>(light.pattern.image.get()))
    aspect = float(image->image->width(0)) / float(image->image->height(0));
  aspect = node.number_or("aspect", aspect, {0, 1e4f, true, false});
  // The frustum's half extents at distance 1, each between 1e-6 and 1e6: beyond them it is
  // unbounded or degenerate. What fails is blamed on what was written: the fov, else the
  // aspect (or, where the image gives the aspect, the image).
  constexpr float kLeast = 1e-6f, kMost = 1e6f;
  auto written = [&](const char* key) { return node.at(key).json().dump(); };  // 179.9999, not 180
  light.pattern.tan_y = std::tan(radians(fov) / 2);
  if (!(light.pattern.tan_y < kMost))
    node.at("fov").fail("value " + written("fov") + " is too close to 180: the frustum is unbounded");
  if (!(light.pattern.tan_y >= kLeast))
    node.at("fov").fail("value " + written("fov") + " is too small: the frustum is degenerate");
  light.pattern.tan_x = light.pattern.tan_y * aspect;
  if (!(light.pattern.tan_x < kMost)) {
    if (node.has("aspect")) node.at("aspect").fail("the image is too wide for this fov (fov " + (node.has("fov") ? written("fov") : std::string("30")) + ")");
    node.at(node.has("fov") ? "fov" : "image").fail("the image (aspect " + format_number(aspect) + ") is too wide for this fov");
  }
  if (!(light.pattern.tan_x >= kLeast)) {
    if (node.has("aspect")) node.at("aspect").fail("value " + written("aspect") + " is too small for this fov: the frustum is degenerate");
    node.at(node.has("fov") ? "fov" : "image").fail("the image (aspect " + format_number(aspect) + ") is too narrow for this fov: the frustum is degenerate");
  }
  light.pattern.dark_outside = true;
  orient(light.pattern, light.direction, node);
  return light;
}

LineLight parse_line_light(const JsonNode& node) {
  node.allow_only({"type", "start", "end", "intensity"});
  LineLight light;
  light.p0 = node.at("start").vec3();
  light.p1 = node.at("end").vec3();
  if (!(length_squared(light.p1 - light.p0) > 0)) node.at("end").fail("the line has zero length (end equals start)");
  light.intensity = node.at("intensity").rgb(kNonNegative);
  return light;
}

SkyLight parse_sky_light(const JsonNode& node) {
  node.allow_only({"type", "radiance", "model", "up"});
  SkyLight light;
  light.zenith_radiance = node.at("radiance").rgb(kNonNegative);
  if (const auto model = node.find("model"))
    light.model = model->choice({"uniform", "overcast"}) == 0 ? SkyModel::kUniform : SkyModel::kOvercast;
  if (node.has("up")) light.up = direction_at(node, "up");
  return light;
}

EnvironmentLight parse_environment_light(const JsonNode& node, const std::string& base_dir) {
  node.allow_only({"type", "file", "scale", "rotate"});
  const JsonNode file = node.at("file");
  std::filesystem::path path(file.string());
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  const Rgb scale = node.rgb_or("scale", Rgb(1), kNonNegative);
  const float rotate = node.number_or("rotate", 0);
  Film image;
  try {
    node.report().read_file(path.string());
    image = read_image(path.string());
  } catch (const std::exception& e) {
    file.fail(std::string("cannot read the environment map: ") + e.what());
  }
  if (image.width() < 1 || image.height() < 1) file.fail("the environment map " + path.string() + " is empty");
  for (Rgb& p : image.pixels()) {
    if (!p.is_finite() || p.min_component() < 0)
      file.fail("the environment map " + path.string() + " has a negative or non-finite pixel");
    p = p * scale;
  }
  return EnvironmentLight::from_image(std::move(image), radians(rotate));
}

}  // namespace

std::vector<Light> parse_lights(const JsonNode& node, const std::string& base_dir, const TextureIndex& textures,
                               const std::vector<Texture>& texture_values) {
  std::vector<Light> lights;
  for (const JsonNode& l : node.elements()) {
    l.expect_object();
    switch (l.at("type").choice({"point", "distant", "spot", "line", "sky", "environment", "projector"})) {
      case 0: lights.emplace_back(parse_point_light(l)); break;
      case 1: lights.emplace_back(parse_distant_light(l)); break;
      case 2: lights.emplace_back(parse_spot_light(l, textures, texture_values)); break;
      case 3: lights.emplace_back(parse_line_light(l)); break;
      case 4: lights.emplace_back(parse_sky_light(l)); break;
      case 5: lights.emplace_back(parse_environment_light(l, base_dir)); break;
      default: lights.emplace_back(parse_projector(l, textures, texture_values)); break;
    }
  }
  return lights;
}

}  // namespace radiant
