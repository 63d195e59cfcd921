#pragma once
// The quadtrees of hierarchical radiosity (Hanrahan, Salzman & Aupperle 1991) over a uniform
// element mesh. A triangle split n x n with n = 2^k (MeshingOptions::power_of_two) is exactly
// k levels of midpoint subdivision: each node's four children are its three corner triangles
// and the inverted middle one, and the nodes of the last level are the elements. Every node
// carries the area-weighted means of its elements' reflectance and exitance, so a link may
// carry light at any level and the solution still lives on the elements the display shows.

#include <array>
#include <cstdint>
#include <vector>

#include "radiant/render/radiosity/elements.h"

namespace radiant::radiosity {

struct HierarchyNode {
  static constexpr std::uint32_t kNoNode = ~0u;
  std::array<Vec3, 3> corners;
  Vec3 centroid, normal;
  float area = 0;
  Rgb reflectance, exitance;            // area-weighted means over the node's elements
  std::uint32_t first_child = kNoNode;  // its four children are contiguous; kNoNode: a leaf
  std::uint32_t element = kNoNode;      // a leaf's element id
  std::uint32_t root = 0;               // the node of level 0 it descends from
  bool leaf() const { return first_child == kNoNode; }
};

struct Hierarchy {
  std::vector<HierarchyNode> nodes;  // the roots first, one per source triangle
  std::size_t root_count = 0;
};

// The quadtrees over `elements`, which must come from make_elements with power_of_two set and
// no refinement since (throws std::invalid_argument otherwise).
Hierarchy build_hierarchy(const Elements& elements);

}  // namespace radiant::radiosity
