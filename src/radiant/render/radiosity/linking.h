#pragma once
// The links of hierarchical radiosity (hierarchical.h explains the oracle): which pairs of
// nodes carry light, and with what form factor and visibility. Each source triangle's quadtree
// is linked as a receiver against the cluster tree (clusters.h), which it descends until a
// cluster is far and uniform enough to send its light through one link, or down to single
// triangles, where the surface oracle takes over.

#include <cstdint>
#include <vector>

#include "radiant/math/ray.h"
#include "radiant/render/radiosity/clusters.h"
#include "radiant/render/radiosity/hierarchy.h"
#include "radiant/render/radiosity/solver.h"

namespace radiant {
struct Scene;
namespace trace {
class EmbreeScene;
}
}  // namespace radiant

namespace radiant::radiosity {

// Light from `source` to `receiver`: form factor (from the receiver) times visibility. A source
// id at or past the hierarchy's node count is a cluster: id - nodes.size().
struct Link {
  std::uint32_t receiver, source;
  float factor;
};

// The links sorted by receiver: begin[r] .. begin[r + 1] are node r's.
struct Links {
  std::vector<Link> links;
  std::vector<std::uint32_t> begin;
};

// What linking reads and does not change.
struct LinkingScene {
  const Hierarchy& hierarchy;
  const Clusters& clusters;
  const trace::EmbreeScene& accel;
  const Scene& scene;
  const std::vector<bool>& closed;  // per mesh: whether it bounds volumes (closed_surface_parts)
  const std::vector<float>& exposed;  // per node: its area outside closed meshes
};

// radiosity: per node, then per cluster, from the last solve (or the first guess);
// irradiance: per node. Receivers darker than `darkest` are held to that irradiance.
// `interrupted` says whether Ctrl-C stopped it (the links are then incomplete).
Links link_all(const LinkingScene& in, const std::vector<Rgb>& radiosity, const std::vector<Rgb>& irradiance,
               double tolerance, double darkest, const SolveOptions& options, bool& interrupted);

// Whether the first thing `ray` meets is the back of a face of a closed mesh: its origin is
// then inside a closed object (the floor under a block), a point no light reaches from
// anywhere, not one in shadow. Without closed meshes, no ray is traced.
bool starts_inside_closed_mesh(const trace::EmbreeScene& accel, const Scene& scene, const std::vector<bool>& closed,
                               const Ray& ray);

// A point of triangle t, uniform in area for u uniform in the unit square.
Vec3 sample_triangle(const std::array<Vec3, 3>& t, Vec2 u);

}  // namespace radiant::radiosity
