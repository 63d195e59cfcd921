#pragma once
// The local frame a BSDF is evaluated in at a hit, seen from direction wo. Inline for the
// same reason as surface.h: it runs at every path vertex.

#include "radiant/material/material.h"
#include "radiant/math/frame.h"
#include "radiant/render/trace/surface.h"

namespace radiant::trace {

struct ShadingFrame {
  Frame frame;
  Vec3 geometric_normal;  // flipped with the frame for two-sided materials
  Vec3 wo;                // local
  bool reflects = true;   // false: the back of a one-sided surface, black
};

inline ShadingFrame shading_frame(const SurfaceHit& hit, Vec3 wo_world) {
  Vec3 ng = hit.geometric_normal, ns = hit.shading_normal;
  ShadingFrame f;
  // Transmissive BSDFs tell inside from outside by the sign of wo.z: never flip them.
  if (dot(ng, wo_world) < 0 && !handles_both_sides(hit.bsdf)) {
    if (!hit.material->two_sided) f.reflects = false;
    ng = -ng;
    ns = -ns;
  }
  f.frame = hit.tangent == Vec3(0, 0, 0) ? Frame::from_normal(ns) : Frame::from_normal_tangent(ns, hit.tangent);
  f.geometric_normal = ng;
  f.wo = f.frame.to_local(wo_world);
  return f;
}

}  // namespace radiant::trace
