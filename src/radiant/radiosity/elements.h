#pragma once
// Meshing for radiosity: every triangle of the scene is split into n x n smaller triangles, the
// elements (patches) whose radiosity the solver finds. n is chosen per mesh, from the mesh's
// longest edge and the target element size, so neighbouring triangles of one mesh are split the
// same way along their shared edge: the elements share vertices there, with no T-vertices, and
// vertex radiosities can be averaged without cracks.
//
// The result is a derived Scene (same materials, lights and camera; each mesh replaced by its
// subdivision, at the same index) plus per-element data. Element ids are global: the triangles
// of mesh 0 first, then mesh 1, and so on, so element = first_element[mesh] + face, which is
// what both a rasterizer's primitive id and an Embree hit give.
//
// Elements are one-sided: they receive and reflect on the side their winding faces (the side
// the scene's geometric normal points to). Light arriving at the back of an element is lost.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/scene/scene.h"

namespace radiant::radiosity {

struct Element {
  std::uint32_t mesh = 0, face = 0;  // in the derived scene
  std::uint32_t source_face = 0;     // the triangle of the source mesh it came from
  Vec3 centroid;
  Vec3 normal;                       // unit, from the winding
  float area = 0;
  Rgb reflectance;                   // diffuse reflectance rho (albedo at normal incidence)
  Rgb exitance;                      // emitted radiosity E = pi L (one-sided emitters)
};

struct MeshingOptions {
  // Target edge length of an element in scene units; <= 0 picks the bounding sphere's diameter / 15.
  float element_size = 0;
  // Largest number of elements; the element size grows until the mesh fits. 0: no limit.
  std::size_t max_elements = 200000;
};

struct Elements {
  Scene scene;  // the derived scene whose triangles are the elements
  std::vector<Element> elements;
  std::vector<std::uint32_t> first_element;  // per mesh of `scene`
  std::vector<int> splits;                   // per mesh: n, each source triangle gives n^2
  float element_size = 0;                    // the size actually used
  // Materials that are not purely diffuse: radiosity treats them by their diffuse albedo.
  std::vector<std::string> non_diffuse_materials;
  // Lights that the solver does not shoot (anything but area lights), by index, and
  // two-sided emitters (shot from their front only).
  std::vector<int> unsupported_lights;
  std::vector<int> two_sided_emitters;

  std::size_t size() const { return elements.size(); }
  std::uint32_t id(std::uint32_t mesh, std::uint32_t face) const { return first_element[mesh] + face; }
  float total_area() const;
};

// The diffuse reflectance radiosity uses for a material: its albedo at normal incidence.
Rgb diffuse_reflectance(const Material& material);

// Subdivides every mesh of `scene` into elements.
Elements make_elements(const Scene& scene, const MeshingOptions& options = {});

// Per-vertex values of the derived scene's meshes: the area-weighted average of the values of
// the elements that meet at each vertex. `values` has one entry per element.
std::vector<std::vector<Rgb>> vertex_average(const Elements& elements, const std::vector<Rgb>& values);

}  // namespace radiant::radiosity
