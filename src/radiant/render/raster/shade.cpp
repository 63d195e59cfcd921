#include "radiant/render/raster/shade.h"

#include "radiant/math/frame.h"
#include "radiant/render/raster/point_light_batch.h"
#include "radiant/render/raster/shadow_maps.h"
#include "radiant/util/visit.h"

namespace radiant::raster {
namespace {

// Only the shading normal decides whether a light is above the surface: with interpolated
// normals a coarse mesh then shades like the smooth surface it stands for, instead of showing
// its facets along the terminator. (Shadow maps then decide what the geometry hides.)
template <class Model>
[[gnu::always_inline]] inline Rgb reflect_delta(const Model& model, const Frame& frame, Vec3 wo_local, const LightSample& ls) {
  if (!ls.valid()) return Rgb(0);
  const Vec3 wi = frame.to_local(ls.wi);
  if (wi.z <= 0) return Rgb(0);
  return model.eval(wo_local, wi) * ls.value * (wi.z / ls.pdf);
}

// The light loop for one BSDF model, so that its eval inlines into the loop (one dispatch per
// shaded point, not one per light sample).
template <class Model>
Rgb reflect_lights(const Model& model, const Frame& frame, Vec3 wo, const SurfacePoint& sp, Vec3 ns,
                   const DeltaLights& lights, const ShadowMaps* shadows) {
  Rgb radiance(0);
  if (!shadows) {
    lights.for_each_sample(sp.position, ns, [&](const LightSample& ls) { radiance += reflect_delta(model, frame, wo, ls); });
    return radiance;
  }
  // The shadow lookups of a batch of sources in one tight loop, apart from the BSDF: they are
  // independent, so the processor overlaps their cache misses.
  constexpr int kBatch = 32;
  Rgb unshadowed[kBatch];
  std::uint32_t sources[kBatch];
  float visible[kBatch];
  int n = 0;
  auto flush = [&] {
    shadows->visibility(sources, n, sp.position, sp.geometric_normal, visible);
    for (int i = 0; i < n; ++i) radiance += unshadowed[i] * visible[i];
    n = 0;
  };
  lights.for_each_sample(sp.position, ns, [&](const LightSample& ls, std::size_t source) {
    const Rgb r = reflect_delta(model, frame, wo, ls);
    if (r.is_black()) return;
    unshadowed[n] = r;
    sources[n] = std::uint32_t(source);
    if (++n == kBatch) flush();
  });
  if (n > 0) flush();
  return radiance;
}

}  // namespace

Rgb shade(const Bsdf& bsdf, bool two_sided, const SurfacePoint& sp, Vec3 to_eye, const DeltaLights& lights,
          Rgb ambient, const ShadowMaps* shadows, const PointLightBatch* points) {
  Vec3 ns = sp.shading_normal;
  // The viewer is behind the face; transmissive models tell the sides apart themselves.
  if (dot(sp.geometric_normal, to_eye) < 0 && !handles_both_sides(bsdf)) {
    if (!two_sided) return Rgb(0);
    ns = -ns;
  }
  if (const Lambert* lambert = std::get_if<Lambert>(&bsdf); lambert && points && points->usable()) {
    // Lambert's eval is rho / pi where the viewer and the light are both above (wo.z > 0).
    const Rgb base = ambient.is_black() ? Rgb(0) : ambient * lambert->albedo({0, 0, 1});
    if (!(dot(to_eye, ns) > 0)) return base;
    return base + lambert_point_lights(lambert->reflectance, sp.position, ns, sp.geometric_normal, *points, shadows);
  }
  const Frame frame = sp.tangent == Vec3(0, 0, 0) ? Frame::from_normal(ns) : Frame::from_normal_tangent(ns, sp.tangent);
  const Vec3 wo = frame.to_local(to_eye);
  // Uniform ambient radiance times the albedo at normal incidence (the only light that reaches
  // delta lobes here); skipped when black, as estimating some albedos costs a few hundred samples.
  const Rgb radiance = ambient.is_black() ? Rgb(0) : ambient * albedo(bsdf, {0, 0, 1});
  return radiance + switch_visit([&](const auto& model) { return reflect_lights(model, frame, wo, sp, ns, lights, shadows); }, bsdf);
}

}  // namespace radiant::raster
