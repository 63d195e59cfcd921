#pragma once
// The ray tracer's render loop: progressive passes over the image in parallel tiles, each pixel
// averaging its samples; stoppable (Ctrl-C, time budget) and resumable from a checkpoint.

#include <cstdint>
#include <functional>
#include <string>

#include "radiant/image/film.h"
#include "radiant/render/render_options.h"
#include "radiant/scene/scene.h"
#include "radiant/render/trace/filter.h"
#include "radiant/render/trace/integrator.h"
#include "radiant/render/trace/sampler.h"

namespace radiant::trace {

struct TraceOptions : RenderOptions {
  int spp = 16;              // samples per pixel to reach; 0 with a time limit: no limit
  double time_limit = 0;     // seconds of rendering; 0: none
  FilterKind filter = FilterKind::kTent;
  SamplerKind sampler = SamplerKind::kSobol;
  IntegratorSettings integrator;
  std::string checkpoint;    // file for periodic checkpoints; empty: none
  double checkpoint_interval = 30;  // seconds
  bool resume = false;       // continue from `checkpoint`
  bool filter_textures = true;  // over each pixel's ray cone; false: point lookups (tests)
  // For interactive callers (live/live_render.h): asked between tiles, true stops the render
  // as Ctrl-C does; and called after each pass (1, 2, 4, ... samples per pixel) with the image
  // so far (1, 2, 3, ... with one_sample_passes). Either may be empty.
  std::function<bool()> cancelled;
  std::function<void(const Film& image, std::uint32_t spp)> on_pass;
  // Passes of one more sample per pixel each, instead of doubling: a steady stream of updates
  // for a window (the samples, and so the image, are the same either way).
  bool one_sample_passes = false;
};

struct TraceReport {
  std::uint64_t samples = 0;    // camera samples in the image, including resumed ones
  std::uint64_t discarded = 0;  // samples that were NaN, infinite or negative (written as 0)
  bool interrupted = false;     // stopped by a signal before reaching spp
  double seconds = 0;
  std::string checkpoint_error;  // why a checkpoint could not be written; empty: none failed
};

Film render(const Scene& scene, const TraceOptions& options, TraceReport* report = nullptr);

}  // namespace radiant::trace
