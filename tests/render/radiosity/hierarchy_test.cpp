// The quadtrees of hierarchical radiosity over the element mesh: every element is exactly one
// leaf, at its own place, and every node is the union of its four children.

#include "radiant/render/radiosity/hierarchy.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;
using namespace radiant::test;

namespace {

// Barycentric coordinates of p in triangle t (p in its plane).
Vec3 barycentric(const std::array<Vec3, 3>& t, Vec3 p) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  const float area = dot(n, n);
  return {dot(cross(t[1] - p, t[2] - p), n) / area, dot(cross(t[2] - p, t[0] - p), n) / area,
          dot(cross(t[0] - p, t[1] - p), n) / area};
}

}  // namespace

TEST(Hierarchy, EveryElementIsOneLeafAndEveryNodeTheUnionOfItsChildren) {
  Scene s = closed_cube(1, Rgb(0.5f));
  make_emitter(s, 2, Rgb(1));
  const Elements el = make_elements(s, {.element_size = 0.3f, .power_of_two = true});
  ASSERT_EQ(el.splits[0], 8);  // the faces' diagonal 1.41 / 0.3 -> 5 -> 8
  const Hierarchy h = build_hierarchy(el);
  ASSERT_EQ(h.root_count, 12u);                  // two triangles per face
  EXPECT_EQ(h.nodes.size(), 12u * (1 + 4 + 16 + 64));
  std::vector<int> seen(el.size(), 0);
  for (std::size_t i = 0; i < h.nodes.size(); ++i) {
    const HierarchyNode& node = h.nodes[i];
    if (node.leaf()) {
      ASSERT_LT(node.element, el.size());
      ++seen[node.element];
      const Element& e = el.elements[node.element];
      EXPECT_NEAR(node.area, e.area, 1e-6f);
      EXPECT_LT(length(node.centroid - e.centroid), 1e-5f) << "leaf " << i;
      EXPECT_LT(length(node.normal - e.normal), 1e-5f);
      EXPECT_FLOAT_EQ(node.exitance.g, e.exitance.g);
      continue;
    }
    float area = 0;
    for (std::uint32_t c = node.first_child; c < node.first_child + 4; ++c) {
      const HierarchyNode& child = h.nodes[c];
      ASSERT_GT(c, i) << "children come after their parent";
      EXPECT_EQ(child.root, node.root);
      area += child.area;
      const Vec3 w = barycentric(node.corners, child.centroid);
      EXPECT_GT(std::min({w.x, w.y, w.z}), 0.1f) << "a child's centroid lies well inside its parent";
    }
    EXPECT_NEAR(area, node.area, 1e-5f * node.area);
  }
  for (std::size_t e = 0; e < seen.size(); ++e) EXPECT_EQ(seen[e], 1) << "element " << e;
}

TEST(Hierarchy, NeedsPowerOfTwoSplitsAndNoAdaptiveRefinement) {
  const Scene s = closed_cube(1, Rgb(0.5f));
  EXPECT_THROW(build_hierarchy(make_elements(s, {.element_size = 0.3f})), std::invalid_argument);  // 5 x 5
  Elements el = make_elements(s, {.element_size = 0.3f, .power_of_two = true});
  std::vector<bool> split(el.size(), false);
  split[0] = true;
  ASSERT_GT(refine_elements(el, split, 2), 0u);
  EXPECT_THROW(build_hierarchy(el), std::invalid_argument);
}
