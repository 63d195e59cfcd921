#include "radiant/live/live_render.h"

#include <algorithm>
#include <chrono>
#include <span>

#include "radiant/render/raster/raster_context.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/radiosity/adaptive.h"
#include "radiant/render/radiosity/display.h"
#include "radiant/render/radiosity/repeated_triangles.h"
#include "radiant/render/trace/aovs.h"
#include "radiant/render/trace/trace_renderer.h"

namespace radiant::live {

std::optional<Mode> mode_named(std::string_view name) {
  constexpr std::string_view kNames[] = {"raster", "whitted", "direct", "path", "albedo", "normal", "depth", "radiosity"};
  for (std::size_t i = 0; i < std::size(kNames); ++i)
    if (kNames[i] == name) return Mode(i);
  return std::nullopt;
}

struct LiveRender::Contexts {
  std::shared_ptr<const Scene> source;
  Scene scene;
  raster::RasterContext raster;
  // The radiosity solution of `solved` (a scene pointer), kept while only the camera moves.
  std::shared_ptr<const Scene> solved;
  std::unique_ptr<radiosity::Elements> elements;
  radiosity::Solution solution;
};

LiveRender::LiveRender() : contexts_(std::make_unique<Contexts>()), worker_([this] { work(); }) {}

LiveRender::~LiveRender() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    ++requested_;  // cancels the running render
  }
  changed_.notify_all();
  worker_.join();
}

std::uint64_t LiveRender::request(std::shared_ptr<const Scene> scene, const View& view) {
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    generation = ++requested_;
    pending_ = Request{std::move(scene), view, generation};
  }
  changed_.notify_all();
  return generation;
}

std::optional<LiveRender::Failure> LiveRender::failure() const {
  std::lock_guard lock(mutex_);
  if (error_ && error_->generation == requested_) return error_;
  return std::nullopt;
}

std::optional<Frame> LiveRender::latest_after(std::uint64_t generation, std::uint32_t spp) const {
  std::lock_guard lock(mutex_);
  if (!frame_ || frame_->generation < generation || (frame_->generation == generation && frame_->spp <= spp)) return std::nullopt;
  return frame_;
}

bool LiveRender::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_.has_value();
}

void LiveRender::wait_until_idle() const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !running_ && !pending_; });
}

void LiveRender::work() {
  for (;;) {
    Request r;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      r = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    std::string failure;
    try {
      Contexts& c = *contexts_;
      if (r.scene != c.source) {
        c.scene = *r.scene, c.source = r.scene;
        // The copy may reuse the old vectors' storage, which the context's caches are keyed by.
        c.raster.forget_meshes();
      }
      c.scene.camera = r.view.camera.value_or(r.scene->camera);
      render(r, c.scene);
    } catch (const std::exception& e) {
      failure = e.what();  // the window says it; the next request may well succeed
    } catch (...) {
      failure = "unknown error";
    }
    {
      std::lock_guard lock(mutex_);
      running_ = false;
      if (!failure.empty() && r.generation == requested_) error_ = {failure, r.generation};
    }
    changed_.notify_all();
  }
}

// Only the latest request's frames are shown: one that a newer request overtook is dropped.
void LiveRender::publish(Frame frame) {
  std::lock_guard lock(mutex_);
  if (frame.generation == requested_) frame_ = std::move(frame);
}

void LiveRender::render(const Request& r, const Scene& scene) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const View& v = r.view;
  if (v.mode == Mode::kRaster) {
    raster::RasterOptions o = raster::options_from(scene.settings);
    o.width = v.width, o.height = v.height, o.threads = v.threads;
    o.shading = v.shading;
    o.shadows = v.shadows;
    o.supersample = v.supersample;
    const Film& film = contexts_->raster.render(scene, o);
    publish({film, r.generation, 0, seconds()});
    return;
  }
  if (v.mode == Mode::kRadiosity) {
    Contexts& c = *contexts_;
    if (c.solved != r.scene) {
      Scene unrepeated = scene;
      radiosity::drop_repeated_triangles(unrepeated);  // as the command line does
      c.elements = std::make_unique<radiosity::Elements>(radiosity::make_elements(unrepeated, {.power_of_two = true}));
      radiosity::SolveOptions solve;
      solve.solver = radiosity::SolverKind::kHierarchical;
      solve.form_factors = radiosity::FormFactorMethod::kRayCast;
      solve.threads = v.threads;
      c.solution = radiosity::solve_adaptive(*c.elements, solve, {});
      c.solved = r.scene;
    }
    c.elements->scene.camera = scene.camera;
    radiosity::DisplayOptions display;
    display.width = v.width, display.height = v.height, display.threads = v.threads, display.supersample = v.supersample;
    publish({radiosity::render(*c.elements, c.solution, radiosity::DisplayMode::kGouraud, display), r.generation, 0, seconds()});
    return;
  }
  if (v.mode == Mode::kAlbedo || v.mode == Mode::kNormal || v.mode == Mode::kDepth) {
    const trace::Aov aov = v.mode == Mode::kAlbedo ? trace::Aov::kAlbedo : v.mode == Mode::kNormal ? trace::Aov::kNormal : trace::Aov::kDepth;
    const std::vector<ExtraChannel> layers = trace::render_aovs(scene, v.width, v.height, std::span(&aov, 1), v.threads);
    Film film(v.width, v.height);
    float deepest = 0;
    if (aov == trace::Aov::kDepth)
      for (const float d : layers[0].values) deepest = std::max(deepest, d);
    for (std::size_t i = 0; i < film.pixels().size(); ++i) {
      Rgb& p = film.pixels()[i];
      if (aov == trace::Aov::kDepth) p = Rgb(deepest > 0 ? layers[0].values[i] / deepest : 0);
      else p = Rgb(layers[0].values[i], layers[1].values[i], layers[2].values[i]);
      if (aov == trace::Aov::kNormal && !(p == Rgb(0))) p = p * 0.5f + Rgb(0.5f);  // nothing seen stays black
    }
    publish({std::move(film), r.generation, 0, seconds()});
    return;
  }
  trace::TraceOptions o;
  o.width = v.width, o.height = v.height, o.threads = v.threads, o.seed = v.seed;
  o.spp = int(v.spp);
  o.integrator.kind = v.mode == Mode::kWhitted ? trace::IntegratorKind::kWhitted
                      : v.mode == Mode::kDirect ? trace::IntegratorKind::kDirect
                                                : trace::IntegratorKind::kPath;
  o.integrator.max_depth = scene.settings.max_depth;
  o.cancelled = [&] { return requested_.load(std::memory_order_relaxed) != r.generation; };
  o.on_pass = [&](const Film& film, std::uint32_t spp) { publish({film, r.generation, spp, seconds()}); };
  o.one_sample_passes = true;  // an update per sample per pixel
  trace::render(scene, o);
}

}  // namespace radiant::live
