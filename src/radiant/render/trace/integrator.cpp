#include "radiant/render/trace/integrator.h"

#include <algorithm>

#include "radiant/light/light.h"
#include "radiant/light/light_queries.h"

namespace radiant::trace {

Integrator::Integrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings)
    : scene_(scene), accel_(accel), settings_(settings), delta_lights_(delta_lights_of(scene.lights, settings.light_samples)) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    if (is_infinite_light(scene.lights[i])) infinite_lights_.push_back(int(i));
}

Rgb Integrator::radiance(const Ray& ray, PixelSampler& sampler) const {
  switch (settings_.kind) {
    case IntegratorKind::kWhitted: return whitted(ray, sampler, 0);
    case IntegratorKind::kDirect: return path(ray, sampler, true);
    case IntegratorKind::kPath: return path(ray, sampler, false);
  }
  return Rgb(0);
}

void Integrator::radiance(CameraSample* samples, int n, Rgb* out) const {
  if (settings_.kind == IntegratorKind::kWhitted) {
    for (int i = 0; i < n; ++i) out[i] = whitted(samples[i].ray, samples[i].sampler, 0);
    return;
  }
  for (int start = 0; start < n; start += EmbreeScene::kPacket)
    paths(samples + start, std::min(EmbreeScene::kPacket, n - start), settings_.kind == IntegratorKind::kDirect,
          out + start);
}

}  // namespace radiant::trace
