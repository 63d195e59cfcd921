#pragma once
// The light transport algorithms of the ray tracer. Each returns the radiance arriving at
// the camera along one ray, estimated with the sample's random numbers.
//   whitted: hard shadows from point-like lights, perfect mirrors and glass by recursion,
//            area lights by their point approximation (as in the rasterizer), an ambient term;
//   direct:  next-event estimation for every light with multiple importance sampling between
//            light and BSDF sampling: soft shadows; specular surfaces are followed;
//   path:    unbiased path tracing with next-event estimation, MIS and Russian roulette.

#include "radiant/light/delta_lights.h"
#include "radiant/scene/scene.h"
#include "radiant/render/trace/camera_sample.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/path_state.h"
#include "radiant/render/trace/sampler.h"

namespace radiant::trace {

enum class IntegratorKind { kWhitted, kDirect, kPath };

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::kPath;
  int max_depth = 64;           // path: bounces (1 = direct light only); whitted/direct: specular recursion depth
  int roulette_depth = 2;       // path: Russian roulette from this bounce on
  Rgb ambient{0};               // whitted only
  int light_samples = 16;       // whitted: point sources per area, line or sky light
};

class Integrator {
 public:
  Integrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings);

  Rgb radiance(const Ray& ray, PixelSampler& sampler) const;
  // The radiance of n camera samples (best in groups of EmbreeScene::kPacket neighbours): the
  // path tracers trace their camera rays, and the first vertices' shadow rays, as Embree
  // packets (coherent rays, faster together), then each path on its own; the same result as
  // one sample at a time.
  void radiance(CameraSample* samples, int n, Rgb* out) const;

 private:
  Rgb whitted(const Ray& ray, PixelSampler& sampler, int depth) const;
  Rgb path(const Ray& ray, PixelSampler& sampler, bool direct_only) const;
  void paths(CameraSample* samples, int n, bool direct_only, Rgb* out) const;
  // Traces s to its end, one ray at a time.
  void finish_path(PathState& s, bool direct_only) const;
  // One vertex of a path: given what s.ray hit (nullptr: nothing), adds what the vertex sees
  // to s.radiance, leaves its shadow ray in s (if any) and the next ray in s.ray, or clears
  // s.alive.
  void path_step(PathState& s, const Hit* hit, bool direct_only) const;
  Rgb whitted_direct(const struct SurfaceHit& hit, const struct ShadingFrame& sf) const;

  const Scene& scene_;
  const EmbreeScene& accel_;
  IntegratorSettings settings_;
  DeltaLights delta_lights_;            // for whitted
  std::vector<int> infinite_lights_;    // indices of sky/environment lights
};

}  // namespace radiant::trace
