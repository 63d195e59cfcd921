// The "camera" and "render" sections.

#include <cmath>

#include "radiant/import/json/scene_parsers.h"

namespace radiant {

namespace {
// A view or lens wider than this would put ray origins beyond what single precision can
// intersect (Embree asserts on them).
constexpr float kMaxCameraExtent = 1e12f;
constexpr Bounds kCameraExtent{0, kMaxCameraExtent, true, false};
}  // namespace

Camera parse_camera(const JsonNode& node) {
  node.allow_only({"type", "position", "look_at", "up", "fov", "height", "lens_radius", "focus_distance", "near", "far"});
  Camera c;
  c.position = node.at("position").vec3();
  c.look_at = node.at("look_at").vec3();
  c.up = node.vec3_or("up", {0, 1, 0});
  if (c.look_at == c.position) node.at("look_at").fail("look_at equals the camera position");
  // Transform::look_at normalises the view direction and the side vector with normalize(), so
  // their squared lengths must be positive and finite floats; with that and the parallel test
  // it makes itself, a camera accepted here never throws or turns NaN later.
  const float distance2 = length_squared(c.position - c.look_at);
  if (!(distance2 > 0) || !std::isfinite(distance2))
    node.at("look_at").fail("look_at is too close to or too far from the camera position for single precision");
  const Vec3 back = normalize(c.position - c.look_at);
  const float up2 = length_squared(c.up), side2 = length_squared(cross(c.up, back));
  if (!(up2 > 0) || !std::isfinite(up2) || !(side2 > 0) || side2 < 1e-12f * up2)
    (node.has("up") ? node.at("up") : node).fail("up vector is zero or parallel to the view direction");

  const bool orthographic = node.has("type") && node.at("type").choice({"perspective", "orthographic"}) == 1;
  if (orthographic) {
    c.projection = Projection::kOrthographic;
    if (node.has("fov")) node.at("fov").fail("an orthographic camera has no field of view (its \"height\" sets the view)");
    c.ortho_height = node.number_or("height", 2, kCameraExtent);
  } else {
    if (node.has("height")) node.at("height").fail("only an orthographic camera has a view \"height\" (a perspective one has \"fov\")");
    c.vfov = radians(node.number_or("fov", 40, {0, 180, true, true}));
  }
  c.lens_radius = node.number_or("lens_radius", 0, {0, kMaxCameraExtent, false, false});
  c.focus_distance = node.number_or("focus_distance", 0, {0, kMaxCameraExtent, false, false});
  if (c.focus_distance > 0 && c.lens_radius == 0)
    node.at("focus_distance").fail("focus_distance needs a lens_radius > 0 (a pinhole is in focus everywhere)");
  c.near = node.number_or("near", 0.01f, kPositive);
  if (const auto far = node.find("far")) {
    c.far = far->number(kPositive);
    if (c.far <= c.near) far->fail("far must be greater than near");
  }
  return c;
}

RenderSettings parse_render_settings(const JsonNode& node) {
  node.allow_only({"width", "height", "shading", "ambient", "exposure", "tonemap", "spp", "max_depth"});
  RenderSettings s;
  if (const auto w = node.find("width")) s.width = w->integer(1, kMaxImageSide);
  if (const auto h = node.find("height")) s.height = h->integer(1, kMaxImageSide);
  if (const auto shading = node.find("shading")) {
    constexpr ShadingMode modes[] = {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong};
    s.shading = modes[shading->choice({"flat", "gouraud", "phong"})];
  }
  s.ambient = node.rgb_or("ambient", Rgb(0));
  s.exposure = node.number_or("exposure", 0);
  if (const auto curve = node.find("tonemap")) {
    constexpr ToneCurve curves[] = {ToneCurve::kClamp, ToneCurve::kAcesFitted};
    s.tone_curve = curves[curve->choice({"clamp", "aces"})];
  }
  if (const auto spp = node.find("spp")) s.spp = spp->integer(0, 1 << 24);
  if (const auto depth = node.find("max_depth")) s.max_depth = depth->integer(1, 1024);
  return s;
}

}  // namespace radiant
