#pragma once
// Tessellated primitive shapes, each returned as a TriangleMesh with positions, unit normals and
// (where a natural parameterisation exists) uvs. Triangles wind counter-clockwise seen from the
// outside, so (p1 - p0) x (p2 - p0) points outward. face_material is left empty: call
// assign_material() once the caller knows which material the shape wears.

#include <cstdint>

#include "radiant/scene/mesh.h"

namespace radiant {

// Gives every triangle of the mesh the same material index.
void assign_material(TriangleMesh& mesh, std::uint32_t material);

// The unit square [-1/2, 1/2]^2 in the xy plane, facing +z; uv (0,0) at its (-,-) corner.
TriangleMesh make_quad();
// A quad from four corners listed counter-clockwise as seen from its front. The corners need
// not be coplanar (measured data rarely is); it is split along the p0-p2 diagonal.
TriangleMesh make_quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);
// A size.x by size.y rectangle centred at `center` facing `normal` (need not be unit): the unit
// square scaled by size, then turned by the smallest rotation that takes +z to `normal`
// (for normal = -z, which has no unique smallest rotation: half a turn about y).
TriangleMesh make_quad(Vec3 center, Vec2 size, Vec3 normal);

// An axis-aligned box, 6 faces x 2 triangles. Each face has its own 4 vertices, so the normals
// stay flat and the edges sharp under smooth shading. Requires lo < hi in every axis.
TriangleMesh make_box(Vec3 lo, Vec3 hi);

// A latitude-longitude sphere with poles on the y axis: `segments` (>= 3) slices around and
// `rings` (>= 2) bands from pole to pole, 2 * segments * (rings - 1) triangles. The seam and
// the poles repeat vertices so that every vertex has a single uv.
TriangleMesh make_uv_sphere(Vec3 center, float radius, int segments, int rings);

// A geodesic sphere: an icosahedron whose faces are split in four `subdivisions` times and
// pushed onto the sphere, 20 * 4^s triangles of nearly equal size. No uvs.
TriangleMesh make_ico_sphere(Vec3 center, float radius, int subdivisions);

}  // namespace radiant
