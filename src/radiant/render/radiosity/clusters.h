#pragma once
// Clusters of source triangles for hierarchical radiosity (after Smits, Arvo & Greenberg 1994
// and Sillion 1995): a binary tree over the quadtrees' roots, so that a receiver gathers the
// light of a far group of triangles through one link instead of one per triangle, and linking
// costs about n log n instead of n^2 in the number n of source triangles.
//
// A cluster is a source only (every receiver is a surface node): it shines with its members'
// exposed-area-weighted mean radiosity B, and towards a direction w with its projected area
//     P(w) = sum over members of A_m max(0, n_m . w)
// (A_m exposed area, n_m unit normal). A small cluster (at most kExactMembers) sums it. A
// larger one splits it as |N| max(0, n . w) for N = sum of A_m n_m, n = N / |N| (exact for a
// flat cluster: a tessellated wall), plus a residual, smooth in w away from its members'
// horizons, tabulated at 6 x 8 x 8 directions (a small cube map; a table is the sum of its
// children's) and interpolated bilinearly. The spread of the four entries interpolated is the
// error the linker allows for (0 for a flat cluster and for a sphere, whose residual is the
// constant A / 4).

#include <cstdint>
#include <vector>

#include "radiant/math/vec.h"
#include "radiant/render/radiosity/hierarchy.h"

namespace radiant::radiosity {

struct Cluster {
  // A child is a root (a source triangle's quadtree) when kRootBit is set, else a cluster.
  static constexpr std::uint32_t kRootBit = 1u << 31;
  Vec3 center;               // of the bounding sphere of its members' corners
  float radius = 0;
  float area = 0;            // exposed area of the members
  Vec3 normal_sum{0, 0, 0};  // N: sum over members of exposed area x unit normal
  std::uint32_t children[2] = {0, 0};
  std::uint32_t first = 0, count = 0;  // its members: order[first .. first + count)
  std::int32_t table = -1;             // its residual table's index, or -1: P summed
};

struct Clusters {
  static constexpr std::uint32_t kExactMembers = 16;
  static constexpr int kSide = 8;                          // texels along a cube face
  static constexpr int kTable = 6 * kSide * kSide;         // residual entries per table
  std::vector<Cluster> nodes;          // nodes[0] the top, parents before their children
  std::vector<std::uint32_t> order;    // the roots, each cluster's members contiguous
  std::vector<float> member_area;      // the exposed area of order[i]
  std::vector<double> area_before;     // prefix sums of member_area
  std::vector<float> residual;         // kTable per cluster with more than kExactMembers
  const Hierarchy* hierarchy = nullptr;  // whose roots these are (for the sums)

  // P(w) of cluster c for the unit direction w the light leaves in; `spread`, if given, gets
  // the interpolation's uncertainty (max - min of the residual entries it used).
  float projected_area(std::uint32_t c, Vec3 w, float* spread = nullptr) const;
};

// The tree over h's roots, split at the median of the longest axis of their centroids;
// `exposed`: per node of h, its area outside closed meshes (what shines). Empty with fewer
// than two roots.
Clusters build_clusters(const Hierarchy& h, const std::vector<float>& exposed);

// The member of cluster c whose share of the exposed area holds u in [0, 1) (for sampling
// points of the cluster by area).
std::uint32_t member_at(const Clusters& clusters, const Cluster& c, float u);

}  // namespace radiant::radiosity
