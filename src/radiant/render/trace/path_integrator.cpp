// Path tracing with next-event estimation and multiple importance sampling (Veach 1997), and
// its one-bounce form, direct lighting. At every non-specular vertex one light, chosen
// uniformly, is sampled with a shadow ray, and the BSDF is sampled to continue the path; a
// light that the BSDF-sampled ray then hits is weighted by the power heuristic against the
// light-sampling density, so each way of finding the light counts where it is better.
//
// path_step() advances a path by one vertex given what its ray hit, and leaves the shadow
// ray of that vertex for the caller to trace; radiance() traces one path with it, paths() up to
// 16 camera samples whose first vertex goes in lock-step, its rays as Embree packets.

#include <algorithm>
#include <cmath>
#include <optional>

#include "radiant/render/trace/path_integrator.h"
#include "radiant/light/light_queries.h"
#include "radiant/math/sampling.h"
#include "radiant/render/trace/shading_frame.h"

namespace radiant::trace {

namespace {
// The spread (radians) that a non-specular bounce gives a path's ray cone.
constexpr float kScatteredSpread = 0.125f;
}  // namespace

PathIntegrator::PathIntegrator(const Scene& scene, const EmbreeScene& accel, const IntegratorSettings& settings,
                               bool direct_only)
    : scene_(scene), accel_(accel), settings_(settings), direct_only_(direct_only) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    if (is_infinite_light(scene.lights[i])) infinite_lights_.push_back(int(i));
}

void PathIntegrator::radiance(CameraSample* samples, int n, Rgb* out) const {
  for (int start = 0; start < n; start += EmbreeScene::kPacket)
    paths(samples + start, std::min(EmbreeScene::kPacket, n - start), out + start);
}

void PathIntegrator::path_step(PathState& s, const Hit* h) const {
  const auto& lights = scene_.lights;
  const float light_select_pdf = lights.empty() ? 0 : 1.0f / float(lights.size());
  PixelSampler& sampler = s.sampler;
  const Ray& ray = s.ray;
  s.has_shadow_ray = false;
  if (!h) {
    for (int i : infinite_lights_) {
      const Rgb le = escaped_radiance(lights[i], ray.direction);
      if (le.is_black()) continue;
      const float w = s.prev.specular ? 1
                      : power_heuristic(s.prev.bsdf_pdf, light_select_pdf *
                                        infinite_light_pdf(lights[i], s.prev.position, s.prev.normal, ray.direction));
      s.radiance += s.throughput * le * w;
    }
    s.alive = false;
    return;
  }
  s.distance += h->t;
  // After a non-specular bounce the ray stands for a lobe of directions, not a pixel: its
  // footprint widens by the lobe's spread over the last segment (ray cones, Akenine-Moller et
  // al. 2019, with a fixed spread for every non-specular lobe), which keeps the lookups of
  // indirect light in coarse, cache-resident MIP levels.
  const float cone = settings_.cone.width + settings_.cone.spread * s.distance + (s.scattered ? kScatteredSpread * h->t : 0);
  const SurfaceHit hit = surface_at(scene_, *h, cone, ray.direction, s.scattered, settings_.stochastic_filtering);
  const Vec3 wo_world = -ray.direction;
  if (hit.area_light >= 0) {
    const auto& area = std::get<AreaLight>(lights[hit.area_light]);
    const Rgb le = area.emitted(hit.geometric_normal, wo_world, hit.uv);
    if (!le.is_black()) {
      const float w = s.prev.specular ? 1
                      : power_heuristic(s.prev.bsdf_pdf, light_select_pdf *
                                        area.pdf_li(s.prev.position, EmitterPoint{hit.position, hit.geometric_normal}));
      s.radiance += s.throughput * le * w;
    }
  }
  // Direct lighting ends after the first non-specular vertex has gathered its light.
  if (s.depth >= settings_.max_depth || (direct_only_ && !s.prev.specular)) {
    s.alive = false;
    return;
  }
  const ShadingFrame sf = shading_frame(hit, wo_world);
  if (!sf.reflects) {
    s.alive = false;
    return;
  }
  const Bsdf& bsdf = hit.bsdf;
  const bool delta = is_delta(bsdf);
  // The vertex's two discrete choices, the light to sample and the BSDF lobe, share one
  // dimension pair (stratified jointly, one sampler call instead of two), drawn only when
  // there is a choice: one light and a one-lobe BSDF need no number.
  const bool choose_light = !delta && lights.size() > 1;
  const Vec2 u_choice = choose_light || picks_lobe(bsdf) ? sampler.get_2d() : Vec2(0.5f, 0.5f);

  if (!delta && !lights.empty()) {  // next-event estimation
    const std::size_t pick = std::min(lights.size() - 1, std::size_t(u_choice.x * float(lights.size())));
    const LightSample ls = sample_light(lights[pick], hit.position, sf.frame.n, sampler.get_2d());
    if (ls.valid() && !ls.value.is_black()) {
      const Vec3 wi = sf.frame.to_local(ls.wi);
      const Rgb f = eval(bsdf, sf.wo, wi);
      if (!f.is_black()) {
        const float light_pdf = light_select_pdf * ls.pdf;
        const float w = ls.is_delta ? 1 : power_heuristic(light_pdf, pdf(bsdf, sf.wo, wi));
        s.shadow_contribution = s.throughput * f * ls.value * (std::abs(wi.z) * w / light_pdf);
        s.shadow_ray = spawn_shadow_ray(hit.position, sf.geometric_normal, ls.wi, ls.distance);
        s.has_shadow_ray = true;
      }
    }
  }

  const BsdfSample bs = sample(bsdf, sf.wo, u_choice.y, sampler.get_2d());
  if (!bs.valid() || bs.value.is_black()) {
    s.alive = false;
    return;
  }
  s.throughput = s.throughput * bs.value;
  const Vec3 wi_world = sf.frame.to_world(bs.wi);
  s.prev = {hit.position, sf.frame.n, bs.pdf, (bs.flags & kBsdfSpecular) != 0};
  s.scattered = s.scattered || !s.prev.specular;
  s.ray = spawn_ray(hit.position, sf.geometric_normal, wi_world);
  ++s.depth;

  // Russian roulette: survival sqrt(throughput) rather than throughput itself keeps paths a
  // little longer, which costs less variance than it costs time (Cornell box, 16 spp, from
  // bounce 2: RMSE -1.8% and 2.7% faster than survival = min(0.95, throughput) from bounce 3).
  if (!direct_only_ && s.depth >= settings_.roulette_depth) {
    const float survive = std::min(1.0f, std::sqrt(s.throughput.max_component()));
    if (sampler.get_1d() >= survive) {
      s.alive = false;
      return;
    }
    s.throughput = s.throughput / survive;
  }
}

void PathIntegrator::finish_path(PathState& s) const {
  while (s.alive) {
    const auto h = accel_.intersect(s.ray);
    path_step(s, h ? &*h : nullptr);
    if (s.has_shadow_ray && !accel_.occluded(s.shadow_ray)) s.radiance += s.shadow_contribution;
  }
}

Rgb PathIntegrator::radiance(const Ray& ray, PixelSampler& sampler) const {
  PathState s(ray, sampler);
  finish_path(s);
  sampler = s.sampler;
  return s.radiance;
}

// The first vertex of every path in lock-step, its two queries as packets (coherent rays:
// 2-3x faster per ray); then each path on its own. Lock-step at every vertex, or at the first
// two, was slower: deeper rays are incoherent (docs/BENCHMARKS.md, sessions C and D).
void PathIntegrator::paths(CameraSample* samples, int n, Rgb* out) const {
  constexpr int kMax = EmbreeScene::kPacket;
  Ray rays[kMax];
  std::optional<Hit> hits[kMax];
  for (int i = 0; i < n; ++i) rays[i] = samples[i].ray;
  accel_.intersect(rays, n, hits);
  std::optional<PathState> states[kMax];
  bool active[kMax], blocked[kMax];
  for (int i = 0; i < n; ++i) {
    PathState& s = states[i].emplace(samples[i].ray, samples[i].sampler);
    path_step(s, hits[i] ? &*hits[i] : nullptr);
    active[i] = s.has_shadow_ray;
    rays[i] = s.shadow_ray;
  }
  accel_.occluded(rays, active, n, blocked);
  for (int i = 0; i < n; ++i) {
    PathState& s = *states[i];
    if (active[i] && !blocked[i]) s.radiance += s.shadow_contribution;
    finish_path(s);
    samples[i].sampler = s.sampler;
    out[i] = s.radiance;
  }
}

}  // namespace radiant::trace
