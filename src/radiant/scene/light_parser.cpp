// The "lights" section: point and distant lights (area lights come from emitting objects).

#include "radiant/scene/scene_parsers.h"

namespace radiant {

namespace {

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
  const JsonNode direction = node.at("direction");
  const Vec3 d = direction.vec3();
  if (length_squared(d) == 0) direction.fail("direction is the zero vector");
  light.direction = normalize(d);  // silently: only the direction is meant
  light.irradiance = node.at("irradiance").rgb(kNonNegative);
  return light;
}

}  // namespace

std::vector<Light> parse_lights(const JsonNode& node) {
  std::vector<Light> lights;
  for (const JsonNode& l : node.elements()) {
    l.expect_object();
    if (l.at("type").choice({"point", "distant"}) == 0) lights.emplace_back(parse_point_light(l));
    else lights.emplace_back(parse_distant_light(l));
  }
  return lights;
}

}  // namespace radiant
