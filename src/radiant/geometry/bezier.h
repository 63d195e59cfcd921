#pragma once
// Bicubic Bezier patches, such as Newell's teapot, and their tessellation
// (import/mesh/bezier_file.h reads them from files).

#include <array>
#include <vector>

#include "radiant/geometry/mesh.h"

namespace radiant {

struct BezierPatches {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 16>> patches;  // 0-based indices into points, rows of 4
};

// Tessellates every patch into a `resolution` x `resolution` grid of quads (two triangles each),
// with exact surface normals (from the partial derivatives; near a collapsed edge, where they
// vanish, taken just inside the patch). Each patch has its own vertices, but points on a patch
// edge are computed from that edge's four control points alone, in a canonical direction, so
// patches sharing an edge's control points get bit-identical points along it: the mesh is
// watertight wherever the patches meet. Triangles collapsed at degenerate patch corners are
// dropped. u runs down the 4 x 4 rows, v along them. Triangles wind counter-clockwise about
// dv x du, which is outward for Newell's teapot; `reverse` winds them (and the normals) the
// other way.
TriangleMesh tessellate_bezier(const BezierPatches& patches, int resolution, bool reverse = false);

}  // namespace radiant
