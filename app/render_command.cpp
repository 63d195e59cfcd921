// `radiant render`: a scene file or built-in scene through one of the renderers to an image.
// This file loads the scene, applies the command line's overrides and writes the image; the
// renderers themselves are found in a table (renderers.h), each in its own file.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "commands.h"
#include "memory_budget.h"
#include "option_checks.h"
#include "output_paths.h"
#include "renderers.h"
#include "scene_input.h"
#include "radiant/geometry/crease_normals.h"
#include "radiant/image/image_format.h"
#include "radiant/image/image_io.h"
#include "radiant/image/texture_cache.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/import/scene_loader.h"
#include "radiant/render/trace/aovs.h"
#include "radiant/util/interrupt.h"

namespace radiant::app {
namespace {


std::string default_output(const std::string& scene) {
  return std::filesystem::path(scene).stem().string() + ".png";
}

// The scene's render settings with the command line's overrides.
RenderSettings settings_for(const Scene& scene, const RenderArgs& args) {
  RenderSettings settings = scene.settings;
  if (args.shading) settings.shading = shading_mode_named(*args.shading).value_or(ShadingMode::kPhong);  // CLI::IsMember checked it
  if (args.size) parse_size(*args.size, settings.width, settings.height);
  if (args.exposure) settings.exposure = *args.exposure;
  if (args.tonemap) settings.tone_curve = *tone_curve_named(*args.tonemap);  // CLI::IsMember checked the name
  if (args.ambient) settings.ambient = Rgb(*args.ambient);
  if (args.spp) settings.spp = *args.spp;
  if (args.max_depth) settings.max_depth = *args.max_depth;
  return settings;
}

using Ms = std::chrono::duration<double, std::milli>;

// Every file the render will write can be written, and none is an input or another output:
// checked before the scene loads, so no work is lost to a bad path.
// The files the render will write.
std::vector<NamedPath> outputs_of(const RenderArgs& args, const std::string& output) {
  std::vector<NamedPath> outputs{{output, "-o"}};
  // With --resume the checkpoint is also read, and rewritten: that is its purpose, so it is
  // an output only.
  if (!args.trace.checkpoint.empty()) outputs.push_back({args.trace.checkpoint, "--checkpoint"});
  if (!args.radiosity.save_solution.empty()) outputs.push_back({args.radiosity.save_solution, "--save-solution"});
  return outputs;
}

void check_outputs(const RenderArgs& args, const std::string& output) {
  const std::vector<NamedPath> outputs = outputs_of(args, output);
  std::vector<NamedPath> inputs;
  if (!builtin_scene(args.scene)) inputs.push_back({args.scene, "the scene"});
  if (!args.radiosity.load_solution.empty()) inputs.push_back({args.radiosity.load_solution, "--load-solution"});
  check_output_paths(outputs, inputs);
}

int run(const RenderArgs& args, const std::function<bool(const std::string&)>& given) {
  // An empty name would read as "none given": the file asked for would silently not be made.
  const std::pair<const char*, const std::string*> files[] = {{"--checkpoint", &args.trace.checkpoint},
                                                              {"--save-solution", &args.radiosity.save_solution},
                                                              {"--load-solution", &args.radiosity.load_solution}};
  for (const auto& [option, value] : files)
    if (given(option) && value->empty()) throw std::invalid_argument(std::string(option) + ": an empty file name");
  const auto start = std::chrono::steady_clock::now();
  // From here on a signal asks the work to stop and the image of what was done is written,
  // whichever renderer runs (the rasterizer finishes first; it is quick).
  install_interrupt_handlers();
  check_renderer_options(args.renderer, given);
  check_option_pairs(args, given);
  if (args.renderer == "radiosity") check_radiosity_options(args.radiosity.display, args.radiosity.solver, !args.radiosity.load_solution.empty(), given);
  if (args.spp && *args.spp == 0 && !(args.trace.time_limit > 0))
    throw std::invalid_argument("--spp 0 means no limit on samples, and needs --time SECONDS to end");
  if (args.output && args.output->empty()) throw std::invalid_argument("-o: an empty file name");
  const std::string output = args.output ? *args.output : default_output(args.scene);
  // refuse an unknown format before any work, and AOVs where they cannot go
  if (image_format_from_path(output) != ImageFormat::Exr && !args.aovs.empty())
    throw std::invalid_argument("--aov needs an .exr output (its layers), not " + output);
  if (args.trace.resume && args.trace.checkpoint.empty()) throw std::invalid_argument("--resume needs --checkpoint FILE");
  const RendererEntry& renderer = find_renderer(args.renderer);
  check_outputs(args, output);
  // Before the scene loads: each image's pyramid goes to the cache's file as it is built.
  if (args.texture_cache_mib > 0) {
    TextureCacheSettings cache;
    cache.limit_bytes = std::uint64_t(args.texture_cache_mib) << 20;
    set_texture_cache(cache);
  }
  std::vector<std::string> read;
  Scene scene = load(args.scene, args.confine_to_scene_dir, read);
  // A signal while the scene loaded (which is not interruptible) means: do not render.
  if (interrupt_requested()) {
    std::cerr << "radiant: interrupted while loading " << args.scene << ": nothing rendered, nothing written\n";
    return kInterruptedExitCode;
  }
  // Now that the scene's own files are known (meshes, maps, includes), none may be an output.
  std::vector<NamedPath> scene_files;
  for (const std::string& f : read) scene_files.push_back({f, "a file the scene reads"});
  check_output_paths(outputs_of(args, output), scene_files);
  if (args.flat_normals)
    for (TriangleMesh& mesh : scene.meshes) apply_flat_normals(mesh);
  const bool draws = args.renderer == "raster" || (args.renderer == "radiosity" && args.radiosity.display != "gather");
  if (draws && scene.camera.has_lens())
    std::cerr << "radiant: warning: the camera's lens (depth of field) needs a ray tracer or --display gather; "
              << (args.renderer == "raster" ? "the rasterizer" : "this display") << " draws through its centre\n";
  const RenderSettings settings = settings_for(scene, args);
  // AOV layers: up to 11 float channels (and a copy if one must be sanitized before writing).
  const std::uint64_t aov_bytes = args.aovs.empty() ? 0 : 2 * 11 * sizeof(float) * std::uint64_t(settings.width) * std::uint64_t(settings.height);
  check_memory(renderer.memory(scene, settings, args) + aov_bytes, memory_limit_bytes(args.max_memory_gib), args.max_memory_gib <= 0,
               "--renderer " + args.renderer + " at " + std::to_string(settings.width) + "x" +
                   std::to_string(settings.height));
  RenderOptions common;
  common.width = settings.width;
  common.height = settings.height;
  common.threads = args.threads;
  // More workers than cores only contend (and oneTBB says so in lines of its own).
  if (const unsigned cores = std::thread::hardware_concurrency(); cores > 0 && unsigned(args.threads) > cores) {
    std::cerr << "radiant: warning: --threads " << args.threads << " is more than the " << cores << " cores; using " << cores << "\n";
    common.threads = int(cores);
  }
  common.seed = args.seed;
  common.progress = !args.quiet;
  const auto loaded = std::chrono::steady_clock::now();

  const Rendered rendered = renderer.render(scene, settings, args, common);
  const auto done = std::chrono::steady_clock::now();
  // A texture tile that could not be read back (an I/O error) saw black: nothing is written.
  if (const auto failure = texture_cache_failure()) throw std::runtime_error(*failure + "; nothing written");

  WriteOptions write;
  write.exposure_stops = settings.exposure;
  write.tone_curve = settings.tone_curve;
  if (!args.aovs.empty()) {
    std::vector<trace::Aov> aovs;
    for (const std::string& name : args.aovs) aovs.push_back(*trace::aov_named(name));  // CLI::IsMember checked
    write.extra_channels = trace::render_aovs(scene, rendered.film.width(), rendered.film.height(), aovs, common.threads);
  }
  WriteReport written;
  try {
    written = write_image(rendered.film, output, write);
  } catch (...) {
    // Every failure is said, the side files' first; the image's is the command's error.
    for (const std::string& failure : rendered.failed_side_files) std::cerr << "radiant: error: " << failure << "\n";
    throw;
  }
  if (written.nonfinite_pixels > 0)
    std::cerr << "radiant: warning: " << written.nonfinite_pixels << " pixels were not finite and were written as 0\n";
  if (!args.quiet)
    std::fprintf(stderr, "radiant: %s, %s, %dx%d, %zu triangles: load %.1f ms, render %.1f ms -> %s\n",
                 scene.source.c_str(), rendered.summary.c_str(), settings.width, settings.height,
                 scene.triangle_count(), Ms(loaded - start).count(), Ms(done - loaded).count(), output.c_str());
  for (const std::string& failure : rendered.failed_side_files)
    std::cerr << "radiant: error: " << failure << " (the image was written to " << output << ")\n";
  if (!rendered.failed_side_files.empty()) return 1;
  // The flag stays set once a signal came (nothing clears it), whichever renderer ran.
  if (interrupt_requested()) {
    std::cerr << "radiant: interrupted: " << output << " holds what was rendered before the signal\n";
    return kInterruptedExitCode;
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  RenderArgs& a = *args;
  std::vector<std::string> renderer_names;
  for (const RendererEntry& r : renderers()) renderer_names.emplace_back(r.name);
  CLI::App* r = app.add_subcommand("render", "Render a scene file or a built-in scene to an image");
  r->add_option("scene", a.scene, "Scene file (.json), mesh file, or built-in scene name")->capture_default_str();
  r->add_option("-o,--output", a.output, "Output image: .png (sRGB 8-bit), .exr or .pfm (linear); default SCENE.png");
  r->add_option("--renderer", a.renderer, "raster, a ray-tracing integrator (whitted, direct, path), or radiosity")
      ->check(CLI::IsMember(renderer_names))->capture_default_str();
  r->add_option("--size", a.size, "Image size WIDTHxHEIGHT (default: the scene's)");
  r->add_option("--exposure", a.exposure, "Exposure in stops: the image is scaled by 2^EV (default: the scene's)")
      ->check(finite_number())->check(CLI::Range(-64.0f, 64.0f));
  r->add_option("--tonemap", a.tonemap,
                "How a PNG shows radiance above 1: clamp (each channel, the default) or aces (Hill's fit of the ACES "
                "film curve: highlights roll off); EXR and PFM stay linear (default: the scene's)")
      ->check(CLI::IsMember({"clamp", "aces"}));
  r->add_option("--aov", a.aovs,
                "Extra EXR layers, comma-separated: albedo, normal, depth, position, material (one ray through each "
                "pixel's centre; the output must be .exr)")
      ->delimiter(',')
      ->check(CLI::IsMember({"albedo", "normal", "depth", "position", "material"}));
  r->add_option("--threads", a.threads, "Worker threads; 0 uses every core")->check(CLI::Range(0, 4096))->capture_default_str();
  r->add_option("--max-memory", a.max_memory_gib,
                "Refuse a render whose buffers would need more than this many GiB (default: 3/4 of the memory)")
      ->check(finite_number())->check(CLI::Range(0.0, 1e6));
  r->add_option("--texture-cache", a.texture_cache_mib,
                "Keep at most this many MiB of image texture texels in memory, the rest in a temporary file "
                "(default: no limit, every texture in memory)")
      ->check(CLI::Range(1, 1 << 20));
  r->add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
  r->add_flag("--confine-to-scene-dir", a.confine_to_scene_dir,
              "Refuse to read any file outside the scene file's folder (includes, meshes, maps, MTL, buffers)");
  r->add_flag("--flat-normals", a.flat_normals, "Faceted normals on every mesh (each triangle its own normal)");
  r->add_option("--shading", a.shading, "flat, gouraud or phong (default: the scene's)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))->group("Rasterizer");
  r->add_option("--ambient", a.ambient, "Uniform ambient radiance (rasterizer and whitted; default: the scene's)")
      ->check(finite_number())->check(CLI::NonNegativeNumber)->group("Rasterizer");
  r->add_option("--spp", a.spp, "Samples per pixel (with --time: the most to take; 0: no limit; default: the scene's, 16)")
      ->check(CLI::Range(0, 1 << 24))->group("Ray tracer");
  r->add_option("--seed", a.seed, "Random seed; the same seed gives the same image")
      ->check(uint64_number())->capture_default_str()->group("Ray tracer");
  r->add_option("--max-depth", a.max_depth,
                "Most bounces of a path (path; 1 = direct light), or specular recursion depth (default: the scene's, 64)")
      ->check(CLI::Range(1, 1024))->group("Ray tracer");
  add_raster_options(r, a.raster);
  add_trace_options(r, a.trace);
  add_radiosity_options(r, a.radiosity);
  return [r, args]() -> int {
    if (!*r) return -1;
    return run(*args, [r](const std::string& option) { return r->count(option) > 0; });
  };
}

}  // namespace radiant::app
