// The `radiant` command line.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "radiant/image/image_format.h"
#include "radiant/image/image_io.h"
#include "radiant/raster/raster_renderer.h"
#include "radiant/scene/builtin_scenes.h"
#include "radiant/scene/scene_loader.h"

using namespace radiant;

namespace {

struct RenderArgs {
  std::string scene = "cornell";
  std::string output;
  std::string renderer = "raster";
  std::optional<std::string> shading;
  std::optional<std::string> size;
  std::optional<float> exposure;
  std::optional<float> ambient;
  int threads = 0;
  int supersample = 2;
  bool quiet = false;
};

ShadingMode parse_shading(const std::string& s) {
  if (s == "flat") return ShadingMode::kFlat;
  if (s == "gouraud") return ShadingMode::kGouraud;
  return ShadingMode::kPhong;
}

const char* shading_name(ShadingMode m) {
  switch (m) {
    case ShadingMode::kFlat: return "flat";
    case ShadingMode::kGouraud: return "gouraud";
    case ShadingMode::kPhong: return "phong";
  }
  return "?";
}

// "WxH" with both sides in [1, kMaxImageSide].
void parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  std::size_t end_w = 0, end_h = 0;
  long w = 0, h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    w = std::stol(text.substr(0, x), &end_w);
    h = std::stol(text.substr(x + 1), &end_h);
  } catch (const std::exception&) {
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT, e.g. 640x480, got '" + text + "'");
  }
  if (end_w != x || end_h != text.size() - x - 1)
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT, e.g. 640x480, got '" + text + "'");
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw std::invalid_argument("--size: each side must be between 1 and " + std::to_string(kMaxImageSide) +
                                ", got '" + text + "'");
  width = int(w);
  height = int(h);
}

Scene load(const std::string& name) {
  if (auto builtin = builtin_scene(name)) return std::move(*builtin);
  if (!std::filesystem::exists(name)) {
    std::string names;
    for (const auto& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument(name + ": no such file, and not a built-in scene (" + names + ")");
  }
  return load_scene_file(name);
}

std::string default_output(const std::string& scene) {
  return std::filesystem::path(scene).stem().string() + ".png";
}

int run_render(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::string output = args.output.empty() ? default_output(args.scene) : args.output;
  image_format_from_path(output);  // refuse an unknown format before any work
  const Scene scene = load(args.scene);
  RenderSettings settings = scene.settings;
  if (args.shading) settings.shading = parse_shading(*args.shading);
  if (args.size) parse_size(*args.size, settings.width, settings.height);
  if (args.exposure) settings.exposure = *args.exposure;
  if (args.ambient) settings.ambient = Rgb(*args.ambient);

  raster::RasterOptions options = raster::options_from(settings);
  options.threads = args.threads;
  options.supersample = args.supersample;
  if (std::int64_t(settings.width) * args.supersample > 4 * kMaxImageSide ||
      std::int64_t(settings.height) * args.supersample > 4 * kMaxImageSide)
    throw std::invalid_argument("--supersample: the image times the supersampling factor is too large");
  const auto loaded = std::chrono::steady_clock::now();
  const Film film = raster::render(scene, options);
  const auto rendered = std::chrono::steady_clock::now();

  const WriteReport report = write_image(film, output, {.exposure_stops = settings.exposure});
  if (report.nonfinite_pixels > 0)
    std::cerr << "radiant: warning: " << report.nonfinite_pixels << " pixels were not finite and were written as 0\n";
  if (!args.quiet) {
    using ms = std::chrono::duration<double, std::milli>;
    std::fprintf(stderr, "radiant: %s, %s shading, %dx%d, %zu triangles: load %.1f ms, render %.1f ms -> %s\n",
                 scene.source.c_str(), shading_name(settings.shading), settings.width, settings.height,
                 scene.triangle_count(), ms(loaded - start).count(), ms(rendered - loaded).count(), output.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Radiant: a physically based renderer (rasterizer, ray tracer, radiosity)", "radiant"};
  app.set_version_flag("--version", std::string("radiant ") + RADIANT_VERSION);
  app.require_subcommand(1);

  RenderArgs args;
  CLI::App* render = app.add_subcommand("render", "Render a scene file or a built-in scene to an image");
  render->add_option("scene", args.scene, "Scene file (.json) or built-in scene name")->capture_default_str();
  render->add_option("-o,--output", args.output, "Output image: .png (sRGB 8-bit), .exr or .pfm (linear); default SCENE.png");
  render->add_option("--renderer", args.renderer, "Renderer")->check(CLI::IsMember({"raster"}))->capture_default_str();
  render->add_option("--shading", args.shading, "Rasterizer shading: flat, gouraud or phong (default: the scene's)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  render->add_option("--size", args.size, "Image size WIDTHxHEIGHT (default: the scene's)");
  render->add_option("--exposure", args.exposure, "Exposure in stops: the image is scaled by 2^EV (default: the scene's)")
      ->check(CLI::Range(-64.0f, 64.0f));
  render->add_option("--ambient", args.ambient, "Uniform ambient radiance (default: the scene's)")->check(CLI::NonNegativeNumber);
  render->add_option("--threads", args.threads, "Worker threads; 0 uses every core")->check(CLI::NonNegativeNumber)->capture_default_str();
  render->add_option("--supersample", args.supersample, "Anti-aliasing: N x N samples per pixel (1 to 8)")
      ->check(CLI::Range(1, 8))->capture_default_str();
  render->add_flag("-q,--quiet", args.quiet, "Print nothing but errors");

  CLI::App* scenes = app.add_subcommand("scenes", "List the built-in scenes");
  std::string show_name;
  CLI::App* show = app.add_subcommand("show-scene", "Print a built-in scene as JSON, to start a scene file from");
  show->add_option("name", show_name, "Built-in scene name")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (*render) return run_render(args);
    if (*scenes) {
      for (const auto& n : builtin_scene_names()) std::cout << n << "\n";
      return 0;
    }
    if (*show) {
      const std::string json = builtin_scene_json(show_name);
      if (json.empty()) throw std::invalid_argument(show_name + ": not a built-in scene");
      std::cout << json;
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "radiant: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
