#pragma once
// The local frame a BSDF is evaluated in at a hit, seen from direction wo.

#include "radiant/math/frame.h"
#include "radiant/trace/surface.h"

namespace radiant::trace {

struct ShadingFrame {
  Frame frame;
  Vec3 geometric_normal;  // flipped with the frame for two-sided materials
  Vec3 wo;                // local
  bool reflects = true;   // false: the back of a one-sided surface, black
};

ShadingFrame shading_frame(const SurfaceHit& hit, Vec3 wo_world);

}  // namespace radiant::trace
