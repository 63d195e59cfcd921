#pragma once
// Back-face culling without changing the image. A mesh whose triangles bound solid volumes
// from outside (every edge, after welding, met by exactly one other triangle running it the
// other way, and every edge-connected part of positive signed volume) hides, from
// any viewpoint outside its bounding box, each triangle facing away from the viewer behind one
// facing it: a ray reaches a back face only after entering the volume through a front face.
// So the rasterizer may skip those triangles for such a mesh and such a viewpoint, whatever
// the material's sidedness. (An opacity mask lets the back show through: no culling there.)
// Up to depth ties: where a back face and a front face are equally near at a pixel (an edge
// through the pixel centre, a slab thinner than depth precision), the front one now wins, and
// cracks narrower than the weld grid (2^-20 of the mesh's extent) count as closed.

#include <cstdint>
#include <optional>
#include <vector>

#include "radiant/geometry/mesh.h"

namespace radiant::raster {

bool bounds_volumes_from_outside(const TriangleMesh& mesh);

// How vertices are joined before edges are paired: at exactly equal positions, or on a grid
// of 2^-20 of the mesh's extent.
enum class Weld { kExact, kGrid };

// Whether the triangles form closed, consistently wound surfaces (each directed edge once and
// its reverse once, no degenerate edge): each triangle's part (an id shared by the triangles
// joined across paired edges), or nothing. Also what hierarchical radiosity asks to know where
// the back of a face has an inside behind it.
std::optional<std::vector<std::uint32_t>> closed_surface_parts(const TriangleMesh& mesh, Weld weld);

}  // namespace radiant::raster
