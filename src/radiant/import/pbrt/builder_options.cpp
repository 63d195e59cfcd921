#include "radiant/import/pbrt/builder.h"

// The directives that set up the rendering before WorldBegin: camera, film, sampler,
// integrator, pixel filter, and the ones that do not change the image.

#include <algorithm>
#include <cmath>

#include "radiant/import/common/excerpt.h"
#include "radiant/import/pbrt/unsupported.h"
#include "radiant/scene/render_settings.h"

namespace radiant::pbrt {

void Builder::require_world(const PbrtToken& d, bool inside) const {
  if (inside && !in_world_) fail(d.place, d.text + " is only allowed after WorldBegin");
  if (!inside && in_world_) fail(d.place, d.text + " is not allowed after WorldBegin");
}

void Builder::camera(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  camera_from_world_ = gs_.ctm;
  camera_place_ = d.place;
  // pbrt names the camera's frame "camera": CoordSysTransform "camera" puts things at the eye.
  named_coordinates_["camera"] = gs_.ctm.inverse();
  if (type != "perspective" && type != "orthographic") {
    report_.count("Camera \"" + excerpt(type) + "\" (a perspective camera stands in)");
    for (const PbrtParam* p : params.unused()) p->used = true;
    return;
  }
  if (type == "orthographic") {
    projection_ = Projection::kOrthographic;
    if (const PbrtParam* w = params.find("screenwindow")) {
      if (w->numbers.size() != 4 || !(w->numbers[3] > w->numbers[2]) || !(w->numbers[1] > w->numbers[0]))
        fail(w->place, "Camera: screenwindow must be [xmin xmax ymin ymax] with min < max");
      if (w->numbers[0] != -w->numbers[1] || w->numbers[2] != -w->numbers[3])
        report_.count("Camera \"orthographic\" off-centre screenwindow (centred)");
      screen_height_ = w->numbers[3] - w->numbers[2];
    }
  } else {
    fov_ = params.number("fov", 90);
    if (!(fov_ > 0 && fov_ < 180)) fail(params.find("fov")->place, "Camera: fov must be in (0, 180)");
  }
  lens_radius_ = params.number("lensradius", 0);
  focal_distance_ = params.number("focaldistance", 1e6);
  // Beyond 1e12 ray origins leave what single precision can intersect.
  if (!(lens_radius_ >= 0 && lens_radius_ <= 1e12)) fail(params.find("lensradius")->place, "Camera: lensradius must be in [0, 1e12]");
  if (!(focal_distance_ > 0 && focal_distance_ <= 1e12))
    fail(params.find("focaldistance")->place, "Camera: focaldistance must be in (0, 1e12]");
  if (!(screen_height_ <= 1e12)) fail(params.find("screenwindow")->place, "Camera: screenwindow is beyond 1e12");
  count_unused(report_, "Camera \"" + type + "\"", params);
}

void Builder::film(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  if (type != "rgb" && type != "gbuffer" && type != "spectral") report_.count("Film \"" + type + "\"");
  width_ = params.integer("xresolution", 1280, 1, kMaxImageSide);
  height_ = params.integer("yresolution", 720, 1, kMaxImageSide);
  params.find("filename");  // the command line names the output
  count_unused(report_, "Film", params);
}

void Builder::sampler(const PbrtToken& d) {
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

void Builder::integrator(const PbrtToken& d) {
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

void Builder::pixel_filter(const PbrtToken& d) {
  require_world(d, false);
  const std::string type = read_string(d);
  const PbrtParams params = read_params();
  // Radiant's default filter is a tent of radius 1: pbrt's triangle filter of radius 1.
  const bool tent = type == "triangle" && params.number("xradius", 2) == 1 && params.number("yradius", 2) == 1;
  if (!tent) report_.count("PixelFilter \"" + type + "\" (the renderer's --filter applies)");
  for (const PbrtParam* p : params.unused()) p->used = true;
}

void Builder::accelerator(const PbrtToken& d) {
  require_world(d, false);
  read_string(d);
  read_params();  // acceleration structures do not change the image
}

void Builder::color_space(const PbrtToken& d) {
  if (read_string(d) != "srgb") report_.count("ColorSpace other than srgb");
}

void Builder::option(const PbrtToken& d) {
  const auto t = tokens_.next();
  if (!t || t->kind != PbrtTokenKind::kString) fail(d.place, "Option: expected \"type name\" value");
  report_.count("Option \"" + read_param(*t).name + "\"");
}

}  // namespace radiant::pbrt
