// Whitted-style ray tracing (1980): direct light from point-like sources with hard shadows,
// recursion into perfect mirrors and glass.

#include "radiant/render/trace/whitted.h"
#include "radiant/light/light_queries.h"
#include "radiant/render/trace/shading_frame.h"

namespace radiant::trace {

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings)
    : scene_(scene), accel_(accel), settings_(settings), delta_lights_(delta_lights_of(scene.lights, settings.light_samples)) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    if (is_infinite_light(scene.lights[i])) infinite_lights_.push_back(int(i));
}

void WhittedIntegrator::radiance(CameraSample* samples, int n, Rgb* out) const {
  for (int i = 0; i < n; ++i) out[i] = trace_ray(samples[i].ray, samples[i].sampler, 0);
}

Rgb WhittedIntegrator::direct(const SurfaceHit& hit, const ShadingFrame& sf) const {
  const Bsdf& bsdf = hit.bsdf;
  Rgb sum = settings_.ambient * albedo(bsdf, sf.wo);
  auto add = [&](const LightSample& ls) {
    if (!ls.valid() || ls.value.is_black()) return;
    const Vec3 wi = sf.frame.to_local(ls.wi);
    if (wi.z <= 0) return;
    const Rgb f = eval(bsdf, sf.wo, wi);
    if (f.is_black()) return;
    if (accel_.occluded(spawn_shadow_ray(hit.position, sf.geometric_normal, ls.wi, ls.distance))) return;
    sum += f * ls.value * (wi.z / ls.pdf);
  };
  delta_lights_.for_each_sample(hit.position, sf.frame.n, add);
  return sum;
}

Rgb WhittedIntegrator::trace_ray(const Ray& ray, PixelSampler& sampler, int depth) const {
  const auto h = accel_.intersect(ray);
  if (!h) {
    Rgb sky(0);
    for (int i : infinite_lights_) sky += escaped_radiance(scene_.lights[i], ray.direction);
    return sky;
  }
  const SurfaceHit hit = surface_at(scene_, *h, settings_.cone.width + settings_.cone.spread * h->t, ray.direction, false,
                                    settings_.stochastic_filtering);
  const Vec3 wo_world = -ray.direction;
  Rgb radiance(0);
  if (hit.area_light >= 0)
    radiance += std::get<AreaLight>(scene_.lights[hit.area_light]).emitted(hit.geometric_normal, wo_world, hit.uv);
  const ShadingFrame sf = shading_frame(hit, wo_world);
  if (!sf.reflects) return radiance;
  const Bsdf& bsdf = hit.bsdf;
  if (!is_delta(bsdf)) return radiance + direct(hit, sf);
  if (depth + 1 >= settings_.max_depth) return radiance;
  // A delta BSDF: follow the lobe the sample picks (reflection or refraction for glass), the
  // stochastic form of Whitted's two-way branch; it converges over the pixel's samples.
  const BsdfSample bs = sample(bsdf, sf.wo, sampler.get_1d(), sampler.get_2d());
  if (!bs.valid()) return radiance;
  const Vec3 wi = sf.frame.to_world(bs.wi);
  return radiance + bs.value * trace_ray(spawn_ray(hit.position, sf.geometric_normal, wi), sampler, depth + 1);
}

}  // namespace radiant::trace
