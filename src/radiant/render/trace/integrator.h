#pragma once
// The light transport algorithms of the ray tracer. Each returns the radiance arriving at
// the camera along one ray, estimated with the sample's random numbers.
//   whitted: hard shadows from point-like lights, perfect mirrors and glass by recursion,
//            area lights by their point approximation (as in the rasterizer), an ambient term
//            (whitted.h);
//   direct:  next-event estimation for every light with multiple importance sampling between
//            light and BSDF sampling: soft shadows; specular surfaces are followed;
//   path:    unbiased path tracing with next-event estimation, MIS and Russian roulette
//            (path_integrator.h, which is also direct lighting, stopped after one bounce).
// Integrator is the one the settings name; the render loop asks it for batches of samples.

#include <variant>

#include "radiant/render/trace/integrator_settings.h"
#include "radiant/render/trace/path_integrator.h"
#include "radiant/render/trace/whitted.h"
#include "radiant/util/visit.h"

namespace radiant::trace {

class Integrator {
 public:
  Integrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings)
      : impl_(make(scene, accel, settings)) {}

  Rgb radiance(const Ray& ray, PixelSampler& sampler) const {
    return switch_visit([&](const auto& i) { return i.radiance(ray, sampler); }, impl_);
  }
  // The radiance of n camera samples (best in groups of EmbreeScene::kPacket neighbours); the
  // same result as one sample at a time.
  void radiance(CameraSample* samples, int n, Rgb* out) const {
    switch_visit([&](const auto& i) { i.radiance(samples, n, out); }, impl_);
  }

 private:
  using Impl = std::variant<WhittedIntegrator, PathIntegrator>;
  static Impl make(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings) {
    if (settings.kind == IntegratorKind::kWhitted) return WhittedIntegrator(scene, accel, settings);
    return PathIntegrator(scene, accel, settings, settings.kind == IntegratorKind::kDirect);
  }

  Impl impl_;
};

}  // namespace radiant::trace
