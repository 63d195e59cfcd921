#pragma once
// Emitting meshes become area lights, the same way from every scene format: the mesh stays
// a mesh (it is seen and reflects through its material) and an AreaLight points back at it.

#include <memory>
#include <optional>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/geometry/mesh.h"
#include "radiant/light/light.h"

namespace radiant {

// The sphere a tessellated sphere still is in world space: every vertex at one distance from
// the transformed centre (to 1e-4 of the radius) and the normals facing out, so that its
// emitter can be sampled by the cone it subtends. nullopt after a non-uniform scale, with
// inward normals (the surface emits inward: the cone would miss it), or with no radius.
std::optional<EmitterSphere> exact_sphere(const TriangleMesh& world_mesh, Vec3 world_center);

struct Emission {
  Rgb radiance;  // W sr^-1 m^-2, non-negative
  bool two_sided = false;
  std::optional<EmitterSphere> sphere = std::nullopt;  // from exact_sphere()
  std::shared_ptr<const Texture> texture = nullptr;    // multiplies radiance (AreaLight::texture)
};

// Makes `mesh` (scene mesh number mesh_index, whether or not it is in the list yet) emit:
// appends its AreaLight to `lights` and sets mesh.area_light. A black emission makes no
// light, since it would only cost the renderers light samples: returns false. Throws
// std::invalid_argument when the mesh has no area, which the importer reports with its place.
bool attach_area_light(TriangleMesh& mesh, int mesh_index, const Emission& emission, std::vector<Light>& lights);

}  // namespace radiant
