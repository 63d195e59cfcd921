#pragma once
// One path of the path tracer between two ray casts. The integrator advances it one vertex at
// a time (Integrator::path_step): the estimator is written once, whoever traces its rays.

#include "radiant/color/rgb.h"
#include "radiant/math/ray.h"
#include "radiant/render/trace/sampler.h"

namespace radiant::trace {

// The previous path vertex, for weighting emission found by BSDF sampling.
struct PathVertex {
  Vec3 position;
  Vec3 normal;
  float bsdf_pdf = 0;
  bool specular = true;  // the camera counts as specular: what it sees directly is unweighted
};

struct PathState {
  PixelSampler sampler;
  Ray ray;                 // the ray to trace next, while alive
  Rgb radiance{0}, throughput{1};
  PathVertex prev;
  int depth = 0;
  float distance = 0;  // along the path so far: the pixel's cone has widened over it
  // Whether the path has left a non-specular surface: its light is then an average over a
  // lobe, and textures are looked up over a coarse, isotropic footprint (surface.h).
  bool scattered = false;
  bool alive = true;
  // Next-event estimation of the last vertex: its contribution counts if nothing blocks
  // shadow_ray.
  bool has_shadow_ray = false;
  Ray shadow_ray;
  Rgb shadow_contribution{0};

  PathState(const Ray& camera_ray, const PixelSampler& s) : sampler(s), ray(camera_ray) {}
};

}  // namespace radiant::trace
