#include "radiant/render/radiosity/hierarchy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace radiant::radiosity {
namespace {

// A point of a source triangle's subdivision lattice: corner 0 + i/n edge 01 + j/n edge 02.
struct Lattice {
  int i, j;
};

class Builder {
 public:
  Builder(const Elements& elements, Hierarchy& out) : el_(elements), out_(out) {}

  // The quadtree of source triangle `f` of mesh `m` (split n x n), rooted at node `root`.
  void tree(std::uint32_t m, std::uint32_t f, int n, std::uint32_t root) {
    n_ = n;
    const std::uint32_t first = el_.first_patch[m] + f * std::uint32_t(n) * std::uint32_t(n);
    // The source corners: the lattice points (0,0), (n,0) and (0,n), taken from the patches
    // that hold them (the first patch of the first, second and last row).
    p0_ = el_.patches[first + local(0, 0, false)].corners[0];
    p1_ = el_.patches[first + local(n - 1, 0, false)].corners[1];
    p2_ = el_.patches[first + local(0, n - 1, false)].corners[2];
    first_patch_ = first;
    Vec3 centroid;
    float area = 0;
    triangle_geometry(p0_, p1_, p2_, centroid, normal_, area);
    fill(root, {0, 0}, {n, 0}, {0, n}, root, n);
  }

 private:
  // Index of the lattice triangle up(i, j) = (i,j) (i+1,j) (i,j+1) or down(i, j) =
  // (i+1,j) (i+1,j+1) (i,j+1) within the source triangle, in the order the Subdivider emits
  // them: rows j, in each row up(0), down(0), up(1), ... (row j holds 2 (n - j) - 1).
  std::uint32_t local(int i, int j, bool down) const { return std::uint32_t(2 * n_ * j - j * j + 2 * i + (down ? 1 : 0)); }

  Vec3 world(Lattice q) const {
    return p0_ + (p1_ - p0_) * (float(q.i) / float(n_)) + (p2_ - p0_) * (float(q.j) / float(n_));
  }

  // Node `id` covers the lattice triangle (a, b, c) of side `span` lattice steps; builds its
  // subtree.
  void fill(std::uint32_t id, Lattice a, Lattice b, Lattice c, std::uint32_t root, int span) {
    HierarchyNode node;
    node.corners = {world(a), world(b), world(c)};
    node.centroid = (node.corners[0] + node.corners[1] + node.corners[2]) / 3;
    node.normal = normal_;
    node.root = root;
    if (span == 1) {  // a lattice triangle: an element
      const int i = std::min({a.i, b.i, c.i}), j = std::min({a.j, b.j, c.j});
      auto is = [&](Lattice q) { return q.i == i && q.j == j; };
      const bool down = !(is(a) || is(b) || is(c));
      const Patch& patch = el_.patches[first_patch_ + local(i, j, down)];
      if (patch.count != 1)
        throw std::invalid_argument("hierarchical radiosity needs the uniform element mesh (no adaptive refinement)");
      const Element& e = el_.elements[patch.first];
      node.element = patch.first;
      node.area = e.area;
      node.reflectance = e.reflectance;
      node.exitance = e.exitance;
      out_.nodes[id] = node;
      return;
    }
    const std::uint32_t first = std::uint32_t(out_.nodes.size());
    out_.nodes.resize(out_.nodes.size() + 4);
    const Lattice ab{(a.i + b.i) / 2, (a.j + b.j) / 2}, bc{(b.i + c.i) / 2, (b.j + c.j) / 2},
        ca{(c.i + a.i) / 2, (c.j + a.j) / 2};
    fill(first, a, ab, ca, root, span / 2);
    fill(first + 1, ab, b, bc, root, span / 2);
    fill(first + 2, ca, bc, c, root, span / 2);
    fill(first + 3, bc, ca, ab, root, span / 2);
    node.first_child = first;
    node.reflectance = node.exitance = Rgb(0);
    for (std::uint32_t k = first; k < first + 4; ++k) {
      const HierarchyNode& child = out_.nodes[k];
      node.area += child.area;
      node.reflectance += child.reflectance * child.area;
      node.exitance += child.exitance * child.area;
    }
    if (node.area > 0) {
      node.reflectance = node.reflectance / node.area;
      node.exitance = node.exitance / node.area;
    }
    out_.nodes[id] = node;
  }

  const Elements& el_;
  Hierarchy& out_;
  std::uint32_t first_patch_ = 0;
  int n_ = 1;
  Vec3 p0_, p1_, p2_, normal_;
};

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

Hierarchy build_hierarchy(const Elements& elements) {
  Hierarchy h;
  if (!elements.refinement_log.empty())
    throw std::invalid_argument("hierarchical radiosity needs the uniform element mesh (no adaptive refinement)");
  std::vector<std::uint32_t> triangles(elements.splits.size());
  for (std::size_t m = 0; m < elements.splits.size(); ++m) {
    const int n = elements.splits[m];
    if (!power_of_two(n))
      throw std::invalid_argument("hierarchical radiosity needs power-of-two splits (mesh " + std::to_string(m) + " has " +
                                  std::to_string(n) + ")");
    const std::size_t end = m + 1 < elements.first_patch.size() ? elements.first_patch[m + 1] : elements.patches.size();
    triangles[m] = std::uint32_t((end - elements.first_patch[m]) / (std::size_t(n) * std::size_t(n)));
    h.root_count += triangles[m];
  }
  h.nodes.resize(h.root_count);
  Builder builder(elements, h);
  std::uint32_t root = 0;
  for (std::size_t m = 0; m < triangles.size(); ++m)
    for (std::uint32_t f = 0; f < triangles[m]; ++f, ++root) builder.tree(std::uint32_t(m), f, elements.splits[m], root);
  return h;
}

}  // namespace radiant::radiosity
