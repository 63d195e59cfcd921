// `radiant view SCENE`: the scene in a window, live (viewer/viewer.h).

#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "scene_input.h"
#include "radiant/image/tonemap.h"
#include "radiant/import/builtin_scenes.h"
#if defined(RADIANT_HAVE_VIEWER)
#include "viewer/viewer.h"
#endif

namespace radiant::app {

Command add_view_command(CLI::App& app) {
  struct Args {
    std::string scene = "cornell";
    std::optional<std::string> size;
    std::string renderer = "raster";
    std::string shading;
    int threads = 0;
    std::optional<float> exposure;
    std::optional<std::string> tonemap;
    std::string script;
  };
  auto args = std::make_shared<Args>();
  CLI::App* v = app.add_subcommand("view", "Show a scene in a window, live, with any renderer (GLFW and Dear ImGui)");
  v->add_option("scene", args->scene, "Scene file (.json), mesh file, or built-in scene name")->capture_default_str();
  v->add_option("--size", args->size, "Image size WIDTHxHEIGHT (default: the scene's)");
  v->add_option("--renderer", args->renderer, "The first renderer: raster, whitted, direct or path")
      ->check(CLI::IsMember({"raster", "whitted", "direct", "path"}))->capture_default_str();
  v->add_option("--shading", args->shading, "The rasterizer's first shading: flat, gouraud or phong (default: the scene's)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  v->add_option("--threads", args->threads, "Render threads; 0 uses every core")->check(CLI::Range(0, 4096))->capture_default_str();
  v->add_option("--exposure", args->exposure, "Exposure in stops (default: the scene's)")->check(CLI::Range(-64.0f, 64.0f));
  v->add_option("--tonemap", args->tonemap, "clamp or aces (default: the scene's)")->check(CLI::IsMember({"clamp", "aces"}));
  v->add_option("--script", args->script, "Run the actions of FILE as if typed (docs/viewer.md), then close");
  return [v, args]() -> int {
    if (!v->parsed()) return -1;
#if defined(RADIANT_HAVE_VIEWER)
    std::vector<std::string> read;
    Scene scene = load(args->scene, false, read);
    ViewerOptions o;
    o.title = args->scene;
    o.view.width = scene.settings.width, o.view.height = scene.settings.height;
    if (args->size) parse_size(*args->size, o.view.width, o.view.height);
    // The window holds the image one texel a pixel beside the controls: OpenGL's limits (and a
    // screen's) bound it.
    if (o.view.width > 8192 || o.view.height > 8192)
      throw std::invalid_argument("--size: the viewer shows at most 8192 pixels a side (render larger images with radiant render)");
    o.view.threads = args->threads;
    o.view.mode = live::mode_named(args->renderer).value_or(live::Mode::kRaster);  // CLI::IsMember checked it
    o.view.shading = shading_mode_named(args->shading).value_or(scene.settings.shading);  // empty: the scene's
    o.view.spp = 1024;  // the ray tracers refine this far, then rest
    o.exposure = args->exposure.value_or(scene.settings.exposure);
    o.tone_curve = args->tonemap ? *tone_curve_named(*args->tonemap) : scene.settings.tone_curve;
    o.script = args->script;
    if (!builtin_scene(args->scene)) {
      o.scene_file = args->scene;
      o.reload = [](const std::string& file) {
        std::vector<std::string> files;
        return load(file, false, files);
      };
    }
    return run_viewer(std::move(scene), o);
#else
    throw std::runtime_error("this radiant was built without the viewer: it needs GLFW, OpenGL and Dear ImGui "
                             "(scripts/install-deps installs them; then cmake again)");
#endif
  };
}

}  // namespace radiant::app
