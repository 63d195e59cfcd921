#pragma once
// What a ray tracer needs to know about the point a ray hit.

#include "radiant/scene/scene.h"
#include "radiant/trace/ray.h"

namespace radiant::trace {

struct SurfaceHit {
  Vec3 position;
  Vec3 geometric_normal;  // unit, from the triangle's winding
  Vec3 shading_normal;    // unit, interpolated from the vertex normals
  const Material* material = nullptr;
  int area_light = -1;  // index into Scene::lights when the surface emits
};

SurfaceHit surface_at(const Scene& scene, const Hit& hit);

// A ray leaving `p` in direction `d`, its origin pushed off the surface along the geometric
// normal (to the side d goes) by a distance that scales with the coordinates' magnitude, so
// that it does not hit the surface it leaves ("shadow acne").
Ray spawn_ray(Vec3 p, Vec3 geometric_normal, Vec3 d, float t_max = std::numeric_limits<float>::infinity());
// A shadow ray from p towards a point at distance `distance` along unit direction d (stopping
// just short of it) or towards infinity.
Ray spawn_shadow_ray(Vec3 p, Vec3 geometric_normal, Vec3 d, float distance);

}  // namespace radiant::trace
