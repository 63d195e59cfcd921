#pragma once
// Tessellated primitive shapes, each returned as a TriangleMesh with positions, unit normals and
// (where a natural parameterisation exists) uvs. Triangles wind counter-clockwise seen from the
// outside, so (p1 - p0) x (p2 - p0) points outward. face_material is left empty: call
// assign_material() once the caller knows which material the shape wears.

#include <cstdint>

#include "radiant/geometry/mesh.h"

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

namespace radiant {

// Shapes about the y axis take `segments` (>= 3) slices around it; their curved sides get
// exact (smooth) normals, their flat caps their own vertices with flat normals.

// A closed cylinder (caps optional): radius r, from center.y - height/2 to center.y + height/2.
// 4 * segments triangles with caps, 2 * segments without.
TriangleMesh make_cylinder(Vec3 center, float radius, float height, int segments, bool caps = true);

// A cone standing on its base (centred at `base`, radius r) with its apex `height` above it;
// the base cap is optional. The apex is repeated per slice so that each slice has its own
// normal there. 2 * segments triangles with the cap, segments without.
TriangleMesh make_cone(Vec3 base, float radius, float height, int segments, bool cap = true);

// A flat disk (or an annulus, inner_radius > 0) in the xy plane around the origin facing +z,
// `segments` slices; uv = (x, y) / (2 radius) + 1/2.
TriangleMesh make_disk(float radius, float inner_radius, int segments);
// The same disk centred at `center` facing `normal` (turned as make_quad(center, size, normal)).
TriangleMesh make_disk(Vec3 center, Vec3 normal, float radius, float inner_radius, int segments);

// A torus around the y axis: the tube's centre circle has radius `major`, the tube radius
// `minor` (< major). `segments` slices around y, `sides` around the tube; 2 * segments * sides
// triangles; uv = (around y, around the tube).
TriangleMesh make_torus(Vec3 center, float major, float minor, int segments, int sides);

}  // namespace radiant
