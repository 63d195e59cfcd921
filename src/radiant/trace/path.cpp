// Path tracing with next-event estimation and multiple importance sampling (Veach 1997), and
// its one-bounce form, direct lighting. At every non-specular vertex one light, chosen
// uniformly, is sampled with a shadow ray, and the BSDF is sampled to continue the path; a
// light that the BSDF-sampled ray then hits is weighted by the power heuristic against the
// light-sampling density, so each way of finding the light counts where it is better.

#include <algorithm>

#include "radiant/trace/integrator.h"
#include "radiant/trace/light_queries.h"
#include "radiant/trace/shading_frame.h"

namespace radiant::trace {
namespace {

// The previous path vertex, for weighting emission found by BSDF sampling.
struct PathVertex {
  Vec3 position;
  Vec3 normal;
  float bsdf_pdf = 0;
  bool specular = true;  // the camera counts as specular: what it sees directly is unweighted
};

}  // namespace

Rgb Integrator::path(Ray ray, PixelSampler& sampler, bool direct_only) const {
  const auto& lights = scene_.lights;
  const float light_select_pdf = lights.empty() ? 0 : 1.0f / float(lights.size());
  Rgb radiance(0), throughput(1);
  PathVertex prev;
  for (int depth = 0;; ++depth) {
    const auto h = accel_.intersect(ray);
    if (!h) {
      for (int i : infinite_lights_) {
        const Rgb le = escaped_radiance(lights[i], ray.direction);
        if (le.is_black()) continue;
        const float w = prev.specular ? 1
                        : power_heuristic(prev.bsdf_pdf, light_select_pdf *
                                          infinite_light_pdf(lights[i], prev.position, prev.normal, ray.direction));
        radiance += throughput * le * w;
      }
      break;
    }
    const SurfaceHit hit = surface_at(scene_, *h);
    const Vec3 wo_world = -ray.direction;
    if (hit.area_light >= 0) {
      const auto& area = std::get<AreaLight>(lights[hit.area_light]);
      const Rgb le = area.emitted(hit.geometric_normal, wo_world);
      if (!le.is_black()) {
        const float w = prev.specular ? 1
                        : power_heuristic(prev.bsdf_pdf, light_select_pdf *
                                          area.pdf_li(prev.position, hit.position, hit.geometric_normal));
        radiance += throughput * le * w;
      }
    }
    // Direct lighting ends after the first non-specular vertex has gathered its light.
    if (depth >= settings_.max_depth || (direct_only && !prev.specular)) break;

    const ShadingFrame sf = shading_frame(hit, wo_world);
    if (!sf.reflects) break;
    const Bsdf& bsdf = hit.material->bsdf;
    const bool delta = is_delta(bsdf);

    if (!delta && !lights.empty()) {  // next-event estimation
      const std::size_t pick = std::min(lights.size() - 1, std::size_t(sampler.get_1d() * float(lights.size())));
      const LightSample ls = sample_light(lights[pick], hit.position, sf.frame.n, sampler.get_2d());
      if (ls.valid() && !ls.value.is_black()) {
        const Vec3 wi = sf.frame.to_local(ls.wi);
        const Rgb f = eval(bsdf, sf.wo, wi);
        if (!f.is_black() &&
            !accel_.occluded(spawn_shadow_ray(hit.position, sf.geometric_normal, ls.wi, ls.distance))) {
          const float light_pdf = light_select_pdf * ls.pdf;
          const float w = ls.is_delta ? 1 : power_heuristic(light_pdf, pdf(bsdf, sf.wo, wi));
          radiance += throughput * f * ls.value * (std::abs(wi.z) * w / light_pdf);
        }
      }
    }

    const BsdfSample bs = sample(bsdf, sf.wo, sampler.get_1d(), sampler.get_2d());
    if (!bs.valid() || bs.value.is_black()) break;
    throughput = throughput * bs.value;
    const Vec3 wi_world = sf.frame.to_world(bs.wi);
    prev = {hit.position, sf.frame.n, bs.pdf, (bs.flags & kBsdfSpecular) != 0};
    ray = spawn_ray(hit.position, sf.geometric_normal, wi_world);

    if (!direct_only && depth + 1 >= settings_.roulette_depth) {
      const float survive = std::min(0.95f, throughput.max_component());
      if (sampler.get_1d() >= survive) break;
      throughput = throughput / survive;
    }
  }
  return radiance;
}

}  // namespace radiant::trace
