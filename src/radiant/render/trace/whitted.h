#pragma once
// Whitted-style ray tracing (1980): hard shadows from point-like lights (area, line and sky
// lights by their point approximation, as in the rasterizer), perfect mirrors and glass by
// recursion, and an ambient term.

#include <vector>

#include "radiant/light/delta_lights.h"
#include "radiant/render/trace/camera_sample.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/integrator_settings.h"
#include "radiant/render/trace/sampler.h"
#include "radiant/scene/scene.h"

namespace radiant::trace {

class WhittedIntegrator {
 public:
  WhittedIntegrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings);

  Rgb radiance(const Ray& ray, PixelSampler& sampler) const { return trace_ray(ray, sampler, 0); }
  void radiance(CameraSample* samples, int n, Rgb* out) const;

 private:
  Rgb trace_ray(const Ray& ray, PixelSampler& sampler, int depth) const;
  Rgb direct(const struct SurfaceHit& hit, const struct ShadingFrame& sf) const;

  const Scene& scene_;
  const EmbreeScene& accel_;
  IntegratorSettings settings_;
  DeltaLights delta_lights_;          // every light as point, spot or distant sources
  std::vector<int> infinite_lights_;  // indices of sky/environment lights
};

}  // namespace radiant::trace
