#pragma once
// Rendering while the user edits: the engine under `radiant view`. One worker thread renders
// the latest request; a new request cancels the running one at its next tile and starts at
// once. The rasterizer draws a frame in a context it keeps (no page faults from frame to
// frame); the ray tracers refine one sample per pixel a pass, each pass a frame. Frames are published whole, under a lock, and only for the latest request: the
// caller (the window's thread) never blocks on a render and never sees a torn or stale frame.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "radiant/image/film.h"
#include "radiant/scene/render_settings.h"
#include "radiant/scene/scene.h"

namespace radiant::live {

// The renderers, and three AOVs (render/trace/aovs.h) shown as images: albedo as it is, the
// shading normal as 0.5 + 0.5 n, depth as grey from black (nearest) to white (farthest).
// kRadiosity: the hierarchical solution, shown with Gouraud interpolation; it is solved once
// per scene (the solve is not cancelled: a change waits for it) and a camera move only draws
// the view-independent solution again.
enum class Mode { kRaster, kWhitted, kDirect, kPath, kAlbedo, kNormal, kDepth, kRadiosity };

// "raster", "whitted", "direct", "path", "albedo", "normal", "depth", "radiosity"; nullopt for
// any other name.
std::optional<Mode> mode_named(std::string_view name);

// What a frame depends on besides the scene.
struct View {
  Mode mode = Mode::kRaster;
  ShadingMode shading = ShadingMode::kPhong;  // the rasterizer's
  bool shadows = true;                        // the rasterizer's shadow maps
  int supersample = 2;                        // the rasterizer's N x N multisampling, as the command line's
  int width = 512, height = 512;
  int threads = 0;          // 0: every core
  std::uint32_t spp = 1024;  // the ray tracers refine to this many samples per pixel, then rest
  std::uint64_t seed = 0;
  // Instead of the scene's camera: a camera move needs no new scene, so the worker keeps its
  // copy of the scene (and the rasterizer's shadow maps, which depend on the meshes' storage).
  std::optional<Camera> camera;
};

struct Frame {
  Film film;
  std::uint64_t generation = 0;  // the request it answers (request()'s number)
  std::uint32_t spp = 0;         // the ray tracers' samples per pixel so far; 0 for the rasterizer
  double seconds = 0;            // since the request
};

class LiveRender {
 public:
  LiveRender();
  ~LiveRender();  // cancels and joins the worker
  LiveRender(const LiveRender&) = delete;
  LiveRender& operator=(const LiveRender&) = delete;

  // Renders `scene` as `view` from now on, cancelling whatever runs; returns the request's
  // generation (1, 2, ...). The worker copies a scene once, when the pointer changes: the
  // caller edits its own copy and shares a new one after a change other than the camera's.
  std::uint64_t request(std::shared_ptr<const Scene> scene, const View& view);
  // The newest frame of the latest request, if it is newer than `generation` and `spp` (so a
  // window polls with what it shows); empty otherwise. A copy: the worker goes on.
  std::optional<Frame> latest_after(std::uint64_t generation, std::uint32_t spp) const;
  // Whether the latest request is still being rendered (a ray tracer not yet at its spp).
  bool busy() const;
  // Why the latest request's render failed (an exception on the worker: a camera on its
  // look-at point, memory), if it did; the worker goes on with the next request.
  struct Failure {
    std::string message;
    std::uint64_t generation = 0;
  };
  std::optional<Failure> failure() const;
  // Blocks until the worker rests (tests; a window never waits).
  void wait_until_idle() const;

 private:
  struct Request {
    std::shared_ptr<const Scene> scene;
    View view;
    std::uint64_t generation = 0;
  };
  void work();
  void render(const Request& r, const Scene& scene);
  void publish(Frame frame);

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<Request> pending_;
  // The latest request's generation: written under the lock, read without it by the
  // cancellation test between tiles.
  std::atomic<std::uint64_t> requested_{0};
  bool running_ = false, quit_ = false;
  std::optional<Frame> frame_;
  std::optional<Failure> error_;
  // The worker's own: the scene it last copied (and from which pointer), the rasterizer's
  // context, kept between frames.
  struct Contexts;
  std::unique_ptr<Contexts> contexts_;
  std::thread worker_;  // last: started once the rest is built
};

}  // namespace radiant::live
