#include "radiant/render/trace/trace_renderer.h"

#include "radiant/image/texture_cache.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>

#include "radiant/render/trace/accumulator.h"
#include "radiant/scene/camera_rays.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/tile_samples.h"
#include "radiant/util/interrupt.h"
#include "radiant/util/progress_bar.h"

namespace radiant::trace {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kTile = 16;

// What a checkpoint must agree on to be resumed.
std::uint64_t fingerprint(const Scene& scene, const TraceOptions& o) {
  std::uint64_t h = std::hash<std::string>{}(scene.source);
  auto mix = [&](std::uint64_t v) { h = mix_bits(h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2))); };
  mix(scene.triangle_count());
  mix(scene.lights.size());
  mix(std::uint64_t(o.width) << 32 | std::uint32_t(o.height));
  mix(o.seed);
  mix(std::uint64_t(o.integrator.kind) << 8 | std::uint64_t(o.filter));
  mix(std::uint64_t(o.integrator.max_depth));
  mix(std::uint64_t(o.integrator.light_samples));
  mix(std::uint64_t(o.sampler));
  return h;
}

// The settings with the camera's ray cone: a pixel's width, which grows with distance in a
// perspective view (spread) and stays in an orthographic one, divided by sqrt(spp) (at most
// by 8, and by 8 when the count is open-ended): the spp samples of a pixel tile it, each
// needs to filter only its share, and the pixel filter averages the rest. Filtering every
// sample over the whole pixel would blur the image by a second pixel width and cost
// anisotropic probes that the sample count makes redundant (pbrt-v4 scales its ray
// differentials the same way).
constexpr int kStochasticFilteringSpp = 4;

IntegratorSettings with_pixel_cone(IntegratorSettings s, const Camera& camera, int height, int spp) {
  const float share = spp > 0 ? std::max(0.125f, 1 / std::sqrt(float(spp))) : 0.125f;
  if (camera.orthographic())
    s.cone = {share * camera.ortho_height / float(height), 0};
  else
    s.cone = {0, share * 2 * std::tan(camera.vfov / 2) / float(height)};
  // From 4 samples a pixel on, one probe per lookup (surface_uv.h): the samples average the
  // filter as they average the pixel, and a lookup costs one bilinear probe, not up to 16.
  s.stochastic_filtering = spp <= 0 || spp >= kStochasticFilteringSpp;
  return s;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

Film render(const Scene& scene, const TraceOptions& o, TraceReport* report) {
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  return arena.execute([&] {
    const auto start = Clock::now();
    const EmbreeScene accel(scene);
    const Integrator integrator(scene, accel, o.filter_textures ? with_pixel_cone(o.integrator, scene.camera, o.height, o.spp <= 0 && o.time_limit > 0 ? 0 : std::max(1, o.spp)) : o.integrator);
    const CameraRays camera(scene.camera, o.width, o.height);
    const SampleSettings samples{camera, o.filter, o.sampler, o.seed};
    const std::uint64_t fp = fingerprint(scene, o);
    Accumulator acc = o.resume ? Accumulator::load(o.checkpoint, fp, o.width, o.height)
                               : Accumulator(o.width, o.height);

    const bool unlimited = o.spp <= 0 && o.time_limit > 0;
    const std::uint32_t target_spp = unlimited ? 0xFFFFFFFFu : std::uint32_t(std::max(1, o.spp));
    const double pixels = double(o.width) * o.height;
    ProgressBar progress("rendering", unlimited ? o.time_limit : pixels * target_spp, o.progress);
    std::atomic<std::uint64_t> done{acc.total_samples()}, discarded{0};
    std::atomic<bool> out_of_time{false};
    auto last_checkpoint = Clock::now();
    std::string checkpoint_error;  // the first failed checkpoint; later ones are not tried

    auto stop_requested = [&] {
      // A texture tile that could not be read back makes the image wrong: stop, and let the
      // caller refuse it (image/texture_cache.h).
      if (interrupt_requested() || texture_cache_failed() || (o.cancelled && o.cancelled())) return true;
      if (o.time_limit > 0 && seconds_since(start) >= o.time_limit) out_of_time = true;
      return out_of_time.load();
    };

    // Passes of doubling size give a quick first image, then grow towards the target.
    const std::uint64_t growth = o.one_sample_passes ? 1 : 0;  // 0: doubling
    for (std::uint32_t pass_spp = 1;;
         pass_spp = std::uint32_t(std::min<std::uint64_t>(target_spp, growth ? pass_spp + growth : 2ull * pass_spp))) {
      tbb::parallel_for(
          tbb::blocked_range2d<int>(0, o.height, kTile, 0, o.width, kTile), [&](const tbb::blocked_range2d<int>& r) {
            if (stop_requested()) return;
            TileSamples tile(samples, acc, r.cols().begin(), r.cols().end(), r.rows().begin(), r.rows().end(),
                             pass_spp);
            std::uint64_t tile_samples = 0;
            CameraSample batch[EmbreeScene::kPacket];
            Rgb radiance[EmbreeScene::kPacket];
            for (;;) {
              int n = 0;
              while (n < EmbreeScene::kPacket)
                if (auto cs = tile.next()) batch[n++] = *cs;
                else break;
              if (n == 0) break;
              integrator.radiance(batch, n, radiance);
              for (int i = 0; i < n; ++i) record_sample(acc, batch[i].pixel, radiance[i], discarded);
              tile_samples += std::uint64_t(n);
            }
            done += tile_samples;
            progress.update(unlimited ? seconds_since(start) : double(done.load()));
          });
      const bool finished = pass_spp >= target_spp;
      const bool cancelled = o.cancelled && o.cancelled();
      // A pass cut short by a cancellation is no image to show.
      if (o.on_pass && !cancelled && !interrupt_requested() && !texture_cache_failed()) o.on_pass(acc.film(), pass_spp);
      const bool stopping = interrupt_requested() || out_of_time || finished || texture_cache_failed() || cancelled;
      if (!o.checkpoint.empty() && checkpoint_error.empty() && !texture_cache_failed() &&
          (stopping || seconds_since(last_checkpoint) >= o.checkpoint_interval)) {
        // A checkpoint that cannot be written (a full disk) must not cost the render: it is
        // reported, and the image is still returned.
        try {
          acc.save(o.checkpoint, fp);
        } catch (const std::exception& e) {
          checkpoint_error = e.what();
        }
        last_checkpoint = Clock::now();
      }
      if (stopping) break;
    }
    progress.finish();
    if (report) {
      report->samples = acc.total_samples();
      report->discarded = discarded;
      report->interrupted = interrupt_requested();
      report->seconds = seconds_since(start);
      report->checkpoint_error = checkpoint_error;
    }
    return acc.film();
  });
}

}  // namespace radiant::trace
