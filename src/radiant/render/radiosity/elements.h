#pragma once
// Meshing for radiosity: every triangle of the scene is split into n x n smaller triangles, the
// patches; adaptive refinement (refine_elements, adaptive_mesh.h) may split patches further into
// elements, where the solution changes fast. Patches shoot, elements receive (Cohen et al.
// 1986); before any refinement every patch is one element. n is chosen per mesh, from the mesh's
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

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/render/radiosity/adaptive_mesh.h"
#include "radiant/scene/scene.h"

namespace radiant::radiosity {

struct Element {
  std::uint32_t mesh = 0, face = 0;  // in the derived scene
  std::uint32_t source_face = 0;     // the triangle of the source mesh it came from
  std::uint32_t patch = 0;           // index into Elements::patches
  std::uint32_t leaf = 0;            // its red leaf in the mesh's AdaptiveMesh
  Vec3 centroid;
  Vec3 normal;                       // unit, from the winding
  float area = 0;
  Rgb reflectance;                   // diffuse reflectance rho (albedo at normal incidence)
  Rgb exitance;                      // emitted radiosity E = pi L (one-sided emitters)
};

// A triangle of the uniform subdivision; its elements are contiguous.
struct Patch {
  std::uint32_t mesh = 0;
  std::uint32_t first = 0, count = 0;  // element ids
  std::array<Vec3, 3> corners;
  Vec3 centroid, normal;
  float area = 0;
};

struct MeshingOptions {
  // Target edge length of an element in scene units; <= 0 picks the bounding sphere's diameter / 15.
  float element_size = 0;
  // Largest number of elements; the element size grows until the mesh fits. 0: no limit.
  std::size_t max_elements = 200000;
  // Split each triangle 2^k x 2^k (the least power of two at or above what the size asks):
  // the element mesh hierarchical radiosity's quadtrees need (hierarchy.h).
  bool power_of_two = false;
};

struct Elements {
  Scene scene;  // the derived scene whose triangles are the elements
  std::vector<Element> elements;
  std::vector<Patch> patches;
  std::vector<AdaptiveMesh> adaptive;        // per mesh: its patches' refinement
  std::vector<std::uint32_t> first_patch;    // per mesh
  std::vector<std::uint32_t> patch_source_face;  // per patch: its triangle of the source mesh
  // The element ids each refine_elements() call was given, in order and before the split: a
  // saved solution replays them to rebuild the same elements.
  std::vector<std::vector<std::uint32_t>> refinement_log;
  int refinement_max_level = 0;
  std::vector<std::uint32_t> first_element;  // per mesh of `scene`
  std::vector<int> splits;                   // per mesh: n, each source triangle gives n^2 patches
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

// Centroid, unit normal (from the winding; (0, 0, 1) for a degenerate triangle) and area of a
// triangle, its cross product's length taken in double (a large triangle's squares overflow a
// float).
void triangle_geometry(Vec3 p0, Vec3 p1, Vec3 p2, Vec3& centroid, Vec3& normal, float& area);

// An element's own triangle as a patch (for element-to-element form factors).
Patch element_patch(const Elements& elements, std::uint32_t id);

// The diffuse reflectance radiosity uses for a material: its albedo at normal incidence.
Rgb diffuse_reflectance(const Material& material);

// Subdivides every mesh of `scene` into elements.
Elements make_elements(const Scene& scene, const MeshingOptions& options = {});
// How many elements make_elements would make (before any refinement), without making them;
// throws as make_elements does.
std::size_t planned_element_count(const Scene& scene, const MeshingOptions& options = {});

// Splits the marked elements (one flag per element) into four, keeping the mesh free of
// T-vertices (see adaptive_mesh.h), and rebuilds the derived scene and the element list.
// Elements of `max_level` (splits below their patch) are not split again. Returns the number
// of splits made, closure splits included.
std::size_t refine_elements(Elements& elements, const std::vector<bool>& split, int max_level);

// Per-vertex values of the derived scene's meshes: the area-weighted average of the values of
// the elements that meet at each vertex. `values` has one entry per element.
std::vector<std::vector<Rgb>> vertex_average(const Elements& elements, const std::vector<Rgb>& values);

}  // namespace radiant::radiosity
