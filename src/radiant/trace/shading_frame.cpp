#include "radiant/trace/shading_frame.h"

#include "radiant/material/material.h"

namespace radiant::trace {

ShadingFrame shading_frame(const SurfaceHit& hit, Vec3 wo_world) {
  Vec3 ng = hit.geometric_normal, ns = hit.shading_normal;
  ShadingFrame f;
  // Transmissive BSDFs tell inside from outside by the sign of wo.z: never flip them.
  if (dot(ng, wo_world) < 0 && !handles_both_sides(hit.material->bsdf)) {
    if (!hit.material->two_sided) f.reflects = false;
    ng = -ng;
    ns = -ns;
  }
  f.frame = Frame::from_normal(ns);
  f.geometric_normal = ng;
  f.wo = f.frame.to_local(wo_world);
  return f;
}

}  // namespace radiant::trace
