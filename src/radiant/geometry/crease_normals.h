#pragma once
// Vertex normals for meshes that come without them: smooth where neighbouring faces meet at a
// small angle, faceted across creases. Vertices are split where a crease passes through them,
// so each side of the crease gets its own normal.

#include "radiant/geometry/mesh.h"

namespace radiant {

// The default crease angle (degrees) for meshes loaded without normals.
inline constexpr float kDefaultCreaseAngleDegrees = 60;

// Replaces the mesh's normals (and splits its vertices as needed). The normal of a face's
// corner is the angle-weighted average (as angle_weighted_normals) of the normals of the faces
// around that vertex whose face normal is within `crease_angle` (radians) of this face's: faces
// meeting at more than the angle keep their own normals; at exactly the angle (to 1e-5 rad)
// they are smoothed together. An angle >= pi gives angle_weighted_normals() without splits;
// 0 keeps only coplanar faces together. Corners that end up with bit-identical normals share
// a vertex. uvs follow their vertices; triangles, face_material and area_light are unchanged
// apart from the renumbering.
void apply_crease_normals(TriangleMesh& mesh, float crease_angle);

// Faceted normals: every triangle gets its own three vertices carrying its face normal.
void apply_flat_normals(TriangleMesh& mesh);

}  // namespace radiant
