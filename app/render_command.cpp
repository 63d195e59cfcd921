// `radiant render`: a scene file or built-in scene through one of the renderers to an image.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "radiosity_render.h"
#include "radiant/image/image_format.h"
#include "radiant/image/image_io.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/geometry/crease_normals.h"
#include "radiant/import/scene_loader.h"
#include "radiant/render/trace/trace_renderer.h"
#include "radiant/util/interrupt.h"

namespace radiant::app {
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
  int light_samples = 16;
  std::string shadows = "on";
  int shadow_map_resolution = 512;
  std::optional<int> spp;  // default: the scene's
  double time_limit = 0;
  std::uint64_t seed = 0;
  std::string filter = "tent";
  std::string sampler = "sobol";
  std::optional<int> max_depth;  // default: the scene's
  std::string checkpoint;
  double checkpoint_interval = 30;
  bool resume = false;
  bool quiet = false;
  RadiosityArgs radiosity;
  bool flat_normals = false;
};

ShadingMode parse_shading(const std::string& s) {
  if (s == "flat") return ShadingMode::kFlat;
  if (s == "gouraud") return ShadingMode::kGouraud;
  return ShadingMode::kPhong;
}

// "WxH" with both sides in [1, kMaxImageSide].
void parse_size(const std::string& text, int& width, int& height) {
  const std::string usage = "--size: expected WIDTHxHEIGHT, e.g. 640x480, got '" + text + "'";
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) throw std::invalid_argument(usage);
  long w = 0, h = 0;
  std::size_t end_w = 0, end_h = 0;
  try {
    w = std::stol(text.substr(0, x), &end_w);
    h = std::stol(text.substr(x + 1), &end_h);
  } catch (const std::exception&) {
    throw std::invalid_argument(usage);
  }
  if (end_w != x || end_h != text.size() - x - 1) throw std::invalid_argument(usage);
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
  ImportReport report;
  Scene scene = load_scene_file(name, &report);
  // The library reports; the command line says it, one line per warning.
  for (const std::string& w : report.warnings()) std::cerr << "radiant: warning: " << w << "\n";
  return scene;
}

std::string default_output(const std::string& scene) {
  return std::filesystem::path(scene).stem().string() + ".png";
}

trace::IntegratorKind integrator_kind(const std::string& name) {
  if (name == "whitted") return trace::IntegratorKind::kWhitted;
  if (name == "direct") return trace::IntegratorKind::kDirect;
  return trace::IntegratorKind::kPath;
}

trace::FilterKind filter_kind(const std::string& name) {
  if (name == "box") return trace::FilterKind::kBox;
  if (name == "gaussian") return trace::FilterKind::kGaussian;
  if (name == "point") return trace::FilterKind::kPoint;
  return trace::FilterKind::kTent;
}

using Ms = std::chrono::duration<double, std::milli>;

int run(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::string output = args.output.empty() ? default_output(args.scene) : args.output;
  image_format_from_path(output);  // refuse an unknown format before any work
  if (args.resume && args.checkpoint.empty()) throw std::invalid_argument("--resume needs --checkpoint FILE");
  Scene scene = load(args.scene);
  if (args.flat_normals)
    for (TriangleMesh& mesh : scene.meshes) apply_flat_normals(mesh);
  RenderSettings settings = scene.settings;
  if (args.shading) settings.shading = parse_shading(*args.shading);
  if (args.size) parse_size(*args.size, settings.width, settings.height);
  if (args.exposure) settings.exposure = *args.exposure;
  if (args.ambient) settings.ambient = Rgb(*args.ambient);
  if (args.spp) settings.spp = *args.spp;
  if (args.max_depth) settings.max_depth = *args.max_depth;
  const auto loaded = std::chrono::steady_clock::now();

  Film film;
  std::string what;
  if (args.renderer == "raster") {
    if (std::int64_t(std::max(settings.width, settings.height)) * args.supersample > 4 * kMaxImageSide)
      throw std::invalid_argument("--supersample: the image times the supersampling factor is too large");
    raster::RasterOptions options = raster::options_from(settings);
    options.threads = args.threads;
    options.supersample = args.supersample;
    options.light_samples = args.light_samples;
    options.shadows = args.shadows == "on";
    options.shadow_map_resolution = args.shadow_map_resolution;
    film = raster::render(scene, options);
    what = std::string("raster, ") + shading_mode_name(settings.shading) + " shading" + (options.shadows ? ", shadow maps" : "");
  } else if (args.renderer == "radiosity") {
    film = render_radiosity(scene, args.radiosity,
                            {settings.width, settings.height, args.supersample, settings.spp, settings.max_depth, args.seed,
                             args.threads, args.quiet},
                            what);
  } else {
    trace::TraceOptions options;
    options.width = settings.width;
    options.height = settings.height;
    options.spp = settings.spp;
    options.time_limit = args.time_limit;
    options.seed = args.seed;
    options.filter = filter_kind(args.filter);
    options.sampler = args.sampler == "independent" ? trace::SamplerKind::kIndependent : trace::SamplerKind::kSobol;
    options.integrator.kind = integrator_kind(args.renderer);
    options.integrator.max_depth = settings.max_depth;
    options.integrator.ambient = settings.ambient;
    options.integrator.light_samples = args.light_samples;
    options.threads = args.threads;
    options.checkpoint = args.checkpoint;
    options.checkpoint_interval = args.checkpoint_interval;
    options.resume = args.resume;
    options.progress = !args.quiet;
    install_interrupt_handlers();
    trace::TraceReport report;
    film = trace::render(scene, options, &report);
    const double spp = double(report.samples) / (double(settings.width) * settings.height);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s, %.4g spp, %.3g Msamples/s%s", args.renderer.c_str(), spp,
                  double(report.samples) / report.seconds * 1e-6, report.interrupted ? ", interrupted" : "");
    what = buf;
    if (report.discarded > 0)
      std::cerr << "radiant: warning: " << report.discarded << " samples were NaN, infinite or negative and counted as 0\n";
  }
  const auto rendered = std::chrono::steady_clock::now();

  const WriteReport written = write_image(film, output, {.exposure_stops = settings.exposure});
  if (written.nonfinite_pixels > 0)
    std::cerr << "radiant: warning: " << written.nonfinite_pixels << " pixels were not finite and were written as 0\n";
  if (!args.quiet)
    std::fprintf(stderr, "radiant: %s, %s, %dx%d, %zu triangles: load %.1f ms, render %.1f ms -> %s\n",
                 scene.source.c_str(), what.c_str(), settings.width, settings.height, scene.triangle_count(),
                 Ms(loaded - start).count(), Ms(rendered - loaded).count(), output.c_str());
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  RenderArgs& a = *args;
  CLI::App* r = app.add_subcommand("render", "Render a scene file or a built-in scene to an image");
  r->add_option("scene", a.scene, "Scene file (.json), mesh file, or built-in scene name")->capture_default_str();
  r->add_option("-o,--output", a.output, "Output image: .png (sRGB 8-bit), .exr or .pfm (linear); default SCENE.png");
  r->add_option("--renderer", a.renderer, "raster, a ray-tracing integrator (whitted, direct, path), or radiosity")
      ->check(CLI::IsMember({"raster", "whitted", "direct", "path", "radiosity"}))->capture_default_str();
  r->add_option("--size", a.size, "Image size WIDTHxHEIGHT (default: the scene's)");
  r->add_option("--exposure", a.exposure, "Exposure in stops: the image is scaled by 2^EV (default: the scene's)")
      ->check(CLI::Range(-64.0f, 64.0f));
  r->add_option("--threads", a.threads, "Worker threads; 0 uses every core")->check(CLI::NonNegativeNumber)->capture_default_str();
  r->add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
  r->add_flag("--flat-normals", a.flat_normals, "Faceted normals on every mesh (each triangle its own normal)");

  auto* raster = "Rasterizer";
  r->add_option("--shading", a.shading, "flat, gouraud or phong (default: the scene's)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))->group(raster);
  r->add_option("--supersample", a.supersample, "Anti-aliasing: N x N samples per pixel (1 to 8)")
      ->check(CLI::Range(1, 8))->capture_default_str()->group(raster);
  r->add_option("--shadows", a.shadows, "Rasterizer shadows from depth maps drawn from every light: on or off")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str()->group(raster);
  r->add_option("--shadow-map-res", a.shadow_map_resolution, "Texels along each side of a shadow map (16 to 8192)")
      ->check(CLI::Range(16, 8192))->capture_default_str()->group(raster);
  r->add_option("--light-samples", a.light_samples,
                "Point sources standing in for each area, line or sky light (rasterizer and whitted)")
      ->check(CLI::Range(1, 4096))->capture_default_str()->group(raster);
  r->add_option("--ambient", a.ambient, "Uniform ambient radiance (rasterizer and whitted; default: the scene's)")
      ->check(CLI::NonNegativeNumber)->group(raster);

  auto* trace = "Ray tracer";
  r->add_option("--spp", a.spp, "Samples per pixel (with --time: the most to take; 0: no limit; default: the scene's, 16)")
      ->check(CLI::Range(0, 1 << 24))->group(trace);
  r->add_option("--time", a.time_limit, "Render for at most this many seconds, progressively")
      ->check(CLI::Range(0.0, 1e7))->group(trace);
  r->add_option("--seed", a.seed, "Random seed; the same seed gives the same image")->capture_default_str()->group(trace);
  r->add_option("--filter", a.filter, "Pixel filter: box, tent, gaussian, or point (pixel centres only)")
      ->check(CLI::IsMember({"box", "tent", "gaussian", "point"}))->capture_default_str()->group(trace);
  r->add_option("--sampler", a.sampler, "Sample generator: sobol (Owen-scrambled, stratified) or independent")
      ->check(CLI::IsMember({"sobol", "independent"}))->capture_default_str()->group(trace);
  r->add_option("--max-depth", a.max_depth, "Most bounces of a path (path; 1 = direct light), or specular recursion depth (default: the scene's, 64)")
      ->check(CLI::Range(1, 1024))->group(trace);
  r->add_option("--checkpoint", a.checkpoint, "Write the accumulated samples to FILE periodically")->group(trace);
  r->add_option("--checkpoint-interval", a.checkpoint_interval, "Seconds between checkpoints")
      ->check(CLI::Range(0.0, 1e7))->capture_default_str()->group(trace);
  r->add_flag("--resume", a.resume, "Continue from the --checkpoint file")->group(trace);
  add_radiosity_options(r, a.radiosity);
  return [r, args]() -> int { return *r ? run(*args) : -1; };
}

}  // namespace radiant::app
