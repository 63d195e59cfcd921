#pragma once
// Path tracing with next-event estimation and multiple importance sampling, and its
// one-bounce form, direct lighting (soft shadows; specular surfaces are followed).

#include <vector>

#include "radiant/render/trace/camera_sample.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/integrator_settings.h"
#include "radiant/render/trace/path_state.h"
#include "radiant/render/trace/sampler.h"
#include "radiant/scene/scene.h"

namespace radiant::trace {

class PathIntegrator {
 public:
  // direct_only: stop each path at its first non-specular vertex (direct lighting).
  PathIntegrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings, bool direct_only);

  Rgb radiance(const Ray& ray, PixelSampler& sampler) const;
  // The radiance of n camera samples (best in groups of EmbreeScene::kPacket neighbours): their
  // camera rays, and the first vertices' shadow rays, go as Embree packets (coherent rays,
  // faster together), then each path continues on its own; the same result as one at a time.
  void radiance(CameraSample* samples, int n, Rgb* out) const;

 private:
  // Up to one packet of camera samples.
  void paths(CameraSample* samples, int n, Rgb* out) const;
  // Traces s to its end, one ray at a time.
  void finish_path(PathState& s) const;
  // One vertex of a path: given what s.ray hit (nullptr: nothing), adds what the vertex sees
  // to s.radiance, leaves its shadow ray in s (if any) and the next ray in s.ray, or clears
  // s.alive.
  void path_step(PathState& s, const Hit* hit) const;

  const Scene& scene_;
  const EmbreeScene& accel_;
  IntegratorSettings settings_;
  bool direct_only_;
  std::vector<int> infinite_lights_;  // indices of sky/environment lights
};

}  // namespace radiant::trace
