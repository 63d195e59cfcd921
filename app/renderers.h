#pragma once
// The renderers `radiant render --renderer NAME` can run, found by name in one table
// (renderers.cpp): adding a renderer is a function and a row, not another branch.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "render_args.h"
#include "radiant/image/film.h"
#include "radiant/render/render_options.h"
#include "radiant/scene/render_settings.h"
#include "radiant/scene/scene.h"

namespace radiant::app {

struct Rendered {
  Film film;
  std::string summary;  // one line for the closing message: "path, 16 spp, 3.1 Msamples/s"
  // Side files (checkpoint, saved solution) that could not be written: each "OPTION 'PATH': why".
  // The image is still written; the command then fails.
  std::vector<std::string> failed_side_files = {};
};

// `settings` are the scene's render settings with the command line's overrides applied;
// `common` holds what every renderer shares (size, threads, seed, progress).
using RenderFunction = Rendered (*)(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                                    const RenderOptions& common);
// The bytes the render will allocate at its peak (the large buffers), for a refusal before it starts.
using MemoryEstimate = std::uint64_t (*)(const Scene& scene, const RenderSettings& settings, const RenderArgs& args);

struct RendererEntry {
  const char* name;
  RenderFunction render;
  MemoryEstimate memory;
};

// Every renderer, in the order the help text lists them.
std::span<const RendererEntry> renderers();
// The entry of that name; throws std::invalid_argument naming the choices if there is none.
const RendererEntry& find_renderer(const std::string& name);

Rendered render_raster(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                       const RenderOptions& common);
std::uint64_t raster_memory(const Scene& scene, const RenderSettings& settings, const RenderArgs& args);
std::uint64_t trace_memory(const Scene& scene, const RenderSettings& settings, const RenderArgs& args);
std::uint64_t radiosity_memory(const Scene& scene, const RenderSettings& settings, const RenderArgs& args);
// Whitted, direct lighting or path tracing, as args.renderer says.
Rendered render_trace(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                      const RenderOptions& common);
Rendered render_radiosity(const Scene& scene, const RenderSettings& settings, const RenderArgs& args,
                          const RenderOptions& common);

// The options of the renderers, registered on the `render` subcommand in their groups.
void add_raster_options(CLI::App* render, RasterArgs& args);
void add_trace_options(CLI::App* render, TraceArgs& args);
void add_radiosity_options(CLI::App* render, RadiosityArgs& args);

}  // namespace radiant::app
