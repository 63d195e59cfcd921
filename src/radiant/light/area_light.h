#pragma once
// An emitting surface: a scene mesh that also emits uniform radiance L (W sr^-1 m^-2),
// from its front face (the side its triangles' winding faces) or from both faces.
// The emitter keeps its material, so it also reflects.

#include <vector>

#include "radiant/light/point_light.h"
#include "radiant/scene/mesh.h"

namespace radiant {

struct AreaLight {
  int mesh = -1;  // index into Scene::meshes
  Rgb radiance;
  bool two_sided = false;

  // Set at scene load from the mesh geometry.
  float area = 0;
  Vec3 centroid;      // area-weighted
  Vec3 mean_normal;   // unit, area-weighted average of the face normals

  // Radiant flux: pi L A one-sided, twice that two-sided.
  Rgb power() const { return radiance * (kPi * area * (two_sided ? 2.0f : 1.0f)); }
  // Radiance leaving the emitter towards direction w (world), from a face with normal n.
  Rgb emitted(Vec3 n, Vec3 w) const { return two_sided || dot(n, w) > 0 ? radiance : Rgb(0); }

  // The far-field approximation by one point source at the centroid: intensity L A cos,
  // about the mean normal. It has the emitter's power.
  PointLight as_point_light() const;
  // Fills area, centroid and mean_normal from the mesh.
  void measure(const TriangleMesh& m);
};

}  // namespace radiant
