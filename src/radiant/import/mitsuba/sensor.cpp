// Mitsuba's <sensor> (camera, with its <film> and <sampler>) and <integrator> -> Radiant's
// Camera and RenderSettings.
//
// Handedness: Mitsuba's camera frame has +z forward and +y up, and its +x points to the
// image's left. A to_world with a positive determinant is then an ordinary right-handed
// look-at camera, which Radiant's Camera is (right = forward x up). One with a negative
// determinant shows the world mirrored; Radiant's camera cannot, so the importer mirrors the
// world instead: W = C S C^-1 with S = diag(-1, 1, 1) is applied to every shape and light,
// and the camera becomes C S, which has the same eye, forward and up but no mirror.

#include <algorithm>
#include <cmath>

#include "radiant/import/mitsuba/context.h"
#include "radiant/import/mitsuba/transform.h"

namespace radiant {

namespace {

const MitsubaElement* child_object(const MitsubaElement& parent, const char* tag) {
  for (const MitsubaElement& c : parent.children)
    if (c.tag == tag) {
      c.used = true;
      return &c;
    }
  return nullptr;
}

void read_film(const MitsubaElement& film, MitsubaContext& ctx) {
  RenderSettings& s = ctx.scene.settings;
  // Mitsuba's hdrfilm defaults to 768 x 576.
  s.width = integer_parameter(film, "width", 768, 1, kMaxImageSide);
  s.height = integer_parameter(film, "height", 576, 1, kMaxImageSide);
  // Output encoding and the reconstruction filter: Radiant's image writer and --filter decide.
  for (const char* key : {"file_format", "pixel_format", "component_format", "banner"}) find_parameter(film, key);
  if (const MitsubaElement* filter = child_object(film, "rfilter"))
    for (const MitsubaElement& c : filter->children) c.used = true;
  if (film.type() != "hdrfilm") ctx.report.count(plugin_name(film) + " (read as hdrfilm)");
  note_unused(film, ctx.report);
}

void read_sampler(const MitsubaElement& sampler, MitsubaContext& ctx) {
  // Mitsuba's samplers default to 4 samples per pixel; the kind of sampler is Radiant's --sampler.
  ctx.scene.settings.spp = integer_parameter(sampler, "sample_count", 4, 0, 1 << 24);
  for (const char* key : {"seed", "jitter", "scramble_seed"}) find_parameter(sampler, key);
  note_unused(sampler, ctx.report);
}

Transform mirror_x() { return Transform::scale({-1, 1, 1}); }

}  // namespace

// Radiant's vertical field of view (radians) from Mitsuba's fov along fov_axis, or from the
// 35 mm equivalent focal_length (measured along the film diagonal, 36 x 24 mm).
float vertical_fov(const MitsubaElement& sensor, float aspect) {
  const MitsubaElement* fov_element = find_parameter(sensor, "fov");
  const MitsubaElement* focal = find_parameter(sensor, "focal_length");
  if (fov_element && focal) sensor.fail("give either fov or focal_length, not both");
  float degrees = 0;
  std::string axis;
  if (fov_element) {
    degrees = float_parameter(sensor, "fov", 0);
    axis = string_parameter(sensor, "fov_axis", "x");
    if (!(degrees > 0 && degrees < 180)) fov_element->fail("fov must be in (0, 180) degrees");
  } else {
    std::string f = string_parameter(sensor, "focal_length", "50mm");
    if (f.size() > 2 && f.compare(f.size() - 2, 2, "mm") == 0) f.resize(f.size() - 2);
    const float mm = parse_mitsuba_float(f, focal ? *focal : sensor);
    if (!(mm > 0)) (focal ? *focal : sensor).fail("focal_length must be > 0");
    degrees = 2 * std::atan(std::sqrt(36.0f * 36.0f + 24.0f * 24.0f) / (2 * mm)) * 180 / kPi;
    axis = "diagonal";
  }
  if (axis == "smaller") axis = aspect > 1 ? "y" : "x";
  if (axis == "larger") axis = aspect > 1 ? "x" : "y";
  const float t = std::tan(radians(degrees) / 2);
  float tan_half_vertical = 0;
  if (axis == "x") {
    tan_half_vertical = t / aspect;
  } else if (axis == "y") {
    tan_half_vertical = t;
  } else if (axis == "diagonal") {
    tan_half_vertical = t / std::sqrt(1 + aspect * aspect);
  } else {
    sensor.fail("fov_axis \"" + axis + "\" is not x, y, diagonal, smaller or larger");
  }
  const float vfov = 2 * std::atan(tan_half_vertical);
  // A tall film can turn a horizontal fov just under 180 degrees into a vertical one of 180.
  if (!(vfov > 0 && vfov < kPi && std::isfinite(std::tan(vfov / 2))))
    sensor.fail("the vertical field of view for this film is not in (0, 180) degrees");
  return vfov;
}

void apply_mitsuba_sensor(const MitsubaElement& sensor, MitsubaContext& ctx) {
  sensor.used = true;
  const std::string type = sensor.type();
  if (type != "perspective" && type != "thinlens" && type != "orthographic")
    ctx.report.count(plugin_name(sensor) + " (a perspective camera stands in)");
  ctx.scene.settings.width = 768;  // Mitsuba's film size when the sensor names none
  ctx.scene.settings.height = 576;
  if (const MitsubaElement* film = child_object(sensor, "film")) read_film(*film, ctx);
  if (const MitsubaElement* sampler = child_object(sensor, "sampler")) read_sampler(*sampler, ctx);
  const float aspect = float(ctx.scene.settings.width) / float(ctx.scene.settings.height);

  Camera camera;
  if (type == "orthographic")
    camera.projection = Projection::kOrthographic;
  else
    camera.vfov = vertical_fov(sensor, aspect);
  if (type == "thinlens") {
    // Both are required in Mitsuba 3.
    if (!find_parameter(sensor, "aperture_radius")) sensor.fail("missing parameter \"aperture_radius\"");
    if (!find_parameter(sensor, "focus_distance")) sensor.fail("missing parameter \"focus_distance\"");
    camera.lens_radius = float_parameter(sensor, "aperture_radius", 0);
    camera.focus_distance = float_parameter(sensor, "focus_distance", 0);
    if (!(camera.lens_radius >= 0 && camera.lens_radius <= 1e12f)) sensor.fail("aperture_radius must be in [0, 1e12]");
    if (!(camera.focus_distance > 0 && camera.focus_distance <= 1e12f)) sensor.fail("focus_distance must be in (0, 1e12]");
  }
  camera.near = float_parameter(sensor, "near_clip", 0.01f);
  if (!(camera.near > 0)) sensor.fail("near_clip must be > 0");
  if (const MitsubaElement* far = find_parameter(sensor, "far_clip")) {
    camera.far = float_parameter(sensor, "far_clip", 0);
    if (!(camera.far > camera.near)) far->fail("far_clip must exceed near_clip");
  }
  if (type != "thinlens") find_parameter(sensor, "focus_distance");  // a pinhole is in focus everywhere

  Transform to_world = mitsuba_to_world(sensor).value_or(Transform{});
  if (to_world.swaps_handedness()) {
    ctx.world = to_world * mirror_x() * to_world.inverse();
    to_world = to_world * mirror_x();
  }
  const Vec3 forward = to_world.vector({0, 0, 1}), up = to_world.vector({0, 1, 0});
  if (!(length_squared(cross(forward, up)) > 0)) sensor.fail("to_world leaves no view direction or up");
  if (camera.orthographic()) {
    // Mitsuba's orthographic view spans x in [-1, 1] across the film's width and
    // [-1/aspect, 1/aspect] down its height, both scaled by to_world.
    const float sx = length(to_world.vector({1, 0, 0})), sy = length(up);
    if (std::abs(sx - sy) > 1e-4f * std::max(sx, sy)) ctx.report.count("sensor 'orthographic': unequal x and y scale (x used)");
    camera.ortho_height = 2 * sx / aspect;
    if (!(camera.ortho_height > 0 && camera.ortho_height <= 1e12f)) sensor.fail("to_world gives the view no size, or one beyond 1e12");
  }
  camera.position = to_world.point({0, 0, 0});
  camera.look_at = camera.position + normalize(forward);
  camera.up = up;
  ctx.scene.camera = camera;
  note_unused(sensor, ctx.report);
}

int radiant_max_depth(int mitsuba_max_depth) {
  if (mitsuba_max_depth < 0) return 1024;
  return std::clamp(mitsuba_max_depth - 1, 1, 1024);
}

void apply_mitsuba_integrator(const MitsubaElement& integrator, MitsubaContext& ctx) {
  integrator.used = true;
  const std::string type = integrator.type();
  if (type == "path" || type == "volpath" || type == "volpathmis") {
    const int depth = integer_parameter(integrator, "max_depth", -1, -1, 1 << 30);
    if (depth == 0 || depth == 1)
      ctx.report.count("integrator '" + type + "': max_depth " + std::to_string(depth) + " (Radiant's least, direct light, is used)");
    ctx.scene.settings.max_depth = radiant_max_depth(depth);
  } else if (type == "direct") {
    ctx.report.count("integrator 'direct' (choose it with --renderer direct)");
    for (const char* key : {"emitter_samples", "bsdf_samples"}) find_parameter(integrator, key);
  } else {
    ctx.report.count(plugin_name(integrator) + " (ignored)");
    for (const MitsubaElement& c : integrator.children) c.used = true;
  }
  note_unused(integrator, ctx.report);
}

}  // namespace radiant
