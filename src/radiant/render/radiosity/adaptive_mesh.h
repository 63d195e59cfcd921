#pragma once
// Adaptive subdivision of one mesh's patches into elements, by red-green refinement (Bank et
// al. 1983): a "red" split cuts a triangle into four at its edge midpoints; a neighbour that is
// not split would then have a T-vertex (a hanging midpoint) on its edge, which shows as a crack
// or a seam in an interpolated display. So after the red splits the mesh is closed:
//   * a triangle with hanging midpoints on two or three edges is split red too, and so is one
//     whose neighbour is two levels finer (2:1 balance), until nothing changes;
//   * a triangle with exactly one hanging midpoint is drawn as two "green" halves joined at it.
// Green halves are derived anew from the red leaves every time, never split themselves
// (splitting one splits its red parent), so repeated refinement does not make slivers.
//
// Patches are the triangles the mesh starts with; every element knows its patch, which is what
// lets coarse patches shoot while fine elements receive.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "radiant/geometry/mesh.h"

namespace radiant::radiosity {

class AdaptiveMesh {
 public:
  // The patches are `mesh`'s triangles (its positions, normals and uvs are kept).
  explicit AdaptiveMesh(const TriangleMesh& mesh);

  struct Triangulation {
    TriangleMesh mesh;                 // conforming: no T-vertices
    std::vector<std::uint32_t> patch;  // per triangle, the patch (a triangle of the start mesh)
    std::vector<std::uint32_t> leaf;   // per triangle, the red leaf it draws (for split marks)
  };
  // Triangles grouped by patch, patches in order.
  Triangulation triangulate() const;

  std::size_t leaf_count() const { return leaves_.size(); }
  std::size_t patch_count() const { return patch_count_; }
  // Red-splits the marked leaves (indices as in Triangulation::leaf) whose level is below
  // max_level, then closes the mesh; returns how many leaves were split in all. Leaf indices
  // change: triangulate() again.
  std::size_t refine(const std::vector<std::uint32_t>& leaves_to_split, int max_level);

 private:
  struct Leaf {
    std::array<std::uint32_t, 3> v;
    std::uint32_t patch;
    std::uint32_t material;
    int level;
  };
  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b);
  const std::uint32_t* midpoint(std::uint32_t a, std::uint32_t b) const;
  std::uint32_t make_midpoint(std::uint32_t a, std::uint32_t b);
  // Splits leaves_[k] into four: the first child replaces it, three are appended.
  void split(std::size_t k);
  // Whether leaf k must be split red to keep the mesh closable.
  bool needs_split(const Leaf& leaf) const;
  void sort_by_patch();

  TriangleMesh base_;  // positions, normals and uvs; grows with midpoints
  std::vector<Leaf> leaves_;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints_;
  std::size_t patch_count_ = 0;
};

}  // namespace radiant::radiosity
