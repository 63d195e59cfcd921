#pragma once
// An emitting surface: a scene mesh that also emits radiance L (W sr^-1 m^-2), uniform or
// times a texture looked up by the surface's uv, from its front face (the side its
// triangles' winding faces) or from both faces.
// The emitter keeps its material, so it also reflects.
//
// Sampling: points uniformly by area (a triangle chosen in proportion to its area, then a
// uniform point in it), converted to solid angle; an emitter known to be a sphere is sampled
// uniformly in the cone it subtends instead, which wastes no samples on its hidden side.

#include <memory>
#include <optional>
#include <vector>

#include "radiant/light/piecewise_constant.h"
#include "radiant/material/texture.h"
#include "radiant/light/point_light.h"
#include "radiant/geometry/mesh.h"

namespace radiant {

// One world-space triangle of an emitter, ready for sampling.
struct EmitterTriangle {
  Vec3 p0, e1, e2;  // p1 = p0 + e1, p2 = p0 + e2
  Vec3 normal;      // unit, front face
  Vec2 uv0{0, 0}, duv1{0, 0}, duv2{0, 0};  // the corners' uvs, as p0 and the edges (textured emitters)
};

// A flat parallelogram emitter (a quad): corner + s eu + t ev for s, t in [0, 1].
struct EmitterParallelogram {
  Vec3 corner, eu, ev;
  Vec3 normal;  // unit, eu x ev
};

struct EmitterSphere {
  Vec3 center;
  float radius = 0;
};

// A point on an emitter, with the emitter's normal there.
struct EmitterPoint {
  Vec3 position;
  Vec3 normal;  // unit, front face
  Vec2 uv{0, 0};  // set by sample_point() for textured emitters
};

struct AreaLight {
  int mesh = -1;  // index into Scene::meshes
  Rgb radiance;
  bool two_sided = false;
  // Multiplies `radiance` where given: looked up (at a point, unfiltered) at the emitting
  // point's uv. Set before measure(); a textured emitter is sampled by its triangles, whose
  // uvs it keeps, not as a parallelogram or a sphere's cone.
  std::shared_ptr<const Texture> texture;

  // Set at scene load from the mesh geometry (measure()).
  float area = 0;
  Vec3 centroid;      // area-weighted
  Vec3 mean_normal;   // unit, area-weighted average of the face normals
  std::vector<EmitterTriangle> triangles;
  Distribution1D triangle_by_area;
  // Set by measure() when the mesh is two triangles making a parallelogram.
  std::optional<EmitterParallelogram> parallelogram;
  // Set by use_sphere_sampling() when the mesh tessellates a sphere.
  std::optional<EmitterSphere> sphere;

  // Radiant flux: pi L A one-sided, twice that two-sided (L the texture's mean times radiance).
  Rgb power() const { return mean_radiance() * (kPi * area * (two_sided ? 2.0f : 1.0f)); }
  bool is_delta() const { return false; }
  // The radiance at uv, and its mean over the texture.
  Rgb radiance_at(Vec2 uv) const { return texture ? radiance * eval_texture(*texture, uv) : radiance; }
  Rgb mean_radiance() const { return texture ? radiance * texture_mean(*texture) : radiance; }
  // Radiance leaving the emitter towards direction w (world), from a face with normal n, at
  // uv on the surface.
  Rgb emitted(Vec3 n, Vec3 w, Vec2 uv = {0, 0}) const { return two_sided || dot(n, w) > 0 ? radiance_at(uv) : Rgb(0); }

  // A direction towards the emitter with the radiance arriving along it; pdf in solid angle.
  // Invalid (pdf 0) when the sampled point turns its back on a one-sided emitter's receiver.
  LightSample sample_li(Vec3 receiver, Vec3 receiver_normal, Vec2 u) const;
  // The solid-angle density with which sample_li picks the direction from `receiver` to `hit`,
  // a point on this emitter: for MIS when a BSDF-sampled ray hits the emitter. (The point is
  // one EmitterPoint, not two more Vec3s, so it cannot be confused with the infinite lights'
  // pdf_li(receiver, receiver_normal, wi).)
  float pdf_li(Vec3 receiver, const EmitterPoint& hit) const;

  // A uniformly distributed point on the surface (density 1 / area).
  EmitterPoint sample_point(Vec2 u) const;
  // The point u maps to, on the parallelogram where the emitter is one unless `by_triangles`
  // (a textured emitter's points need their triangle's uvs); uniform by area either way.
  EmitterPoint point_at(Vec2 u, bool by_triangles) const;

  // The far-field approximation by one point source at the centroid: intensity L A cos,
  // about the mean normal. It has the emitter's power.
  PointLight as_point_light() const;
  // The emitter as n point sources of equal share of its power (n >= 1): cosine sources at
  // stratified points of the surface, each about its own face normal. n = 1 is as_point_light().
  std::vector<PointLight> as_point_lights(int n) const;

  // Fills area, centroid, mean_normal and the sampling tables from the mesh.
  void measure(const TriangleMesh& m);
  // Samples the emitter as the exact sphere it tessellates (see the class comment).
  void use_sphere_sampling(Vec3 center, float radius) { sphere = EmitterSphere{center, radius}; }

 private:
  LightSample sample_sphere_cone(Vec3 receiver, Vec2 u) const;
  bool sees_sphere_from_outside(Vec3 receiver) const;
};

}  // namespace radiant
