#include "radiant/raster/shade.h"

#include "radiant/math/frame.h"

namespace radiant::raster {
namespace {

Rgb reflect_delta(const Bsdf& bsdf, const Frame& frame, Vec3 ng, Vec3 wo_local, const LightSample& ls) {
  if (!ls.valid() || dot(ng, ls.wi) <= 0) return Rgb(0);  // the light is behind the face
  const Vec3 wi = frame.to_local(ls.wi);
  if (wi.z <= 0) return Rgb(0);
  return eval(bsdf, wo_local, wi) * ls.value * (wi.z / ls.pdf);
}

}  // namespace

Rgb shade(const Material& material, const SurfacePoint& sp, Vec3 to_eye, const DeltaLights& lights,
          Rgb ambient) {
  Vec3 ng = sp.geometric_normal, ns = sp.shading_normal;
  if (dot(ng, to_eye) < 0) {
    if (!material.two_sided) return Rgb(0);
    ng = -ng;
    ns = -ns;
  }
  const Frame frame = Frame::from_normal(ns);
  const Vec3 wo = frame.to_local(to_eye);
  Rgb radiance = ambient * ambient_reflectance(material.bsdf);
  for (const PointLight& l : lights.points)
    radiance += reflect_delta(material.bsdf, frame, ng, wo, l.sample_li(sp.position));
  for (const DistantLight& l : lights.distants)
    radiance += reflect_delta(material.bsdf, frame, ng, wo, l.sample_li(sp.position));
  return radiance;
}

}  // namespace radiant::raster
