#pragma once
// Vertex normals for meshes that come without them: smooth where neighbouring faces meet at a
// small angle, faceted across creases. Vertices are split where a crease passes through them,
// so each side of the crease gets its own normal.

#include "radiant/geometry/mesh.h"

namespace radiant {

// The default crease angle (degrees) for meshes loaded without normals.
inline constexpr float kDefaultCreaseAngleDegrees = 60;

// Replaces the mesh's normals (and splits its vertices as needed). Around each vertex the
// faces fall into fans: faces that share an edge at the vertex and whose normals are within
// `crease_angle` (radians; at exactly the angle, to 1e-5 rad, they are smoothed together) are
// in one fan, and so are faces reached through a chain of such edges. Each fan gets a vertex
// of its own whose normal is the angle-weighted average (as angle_weighted_normals) of its
// faces' normals, so faces meeting across a crease keep their own. An angle >= pi puts every
// face around a vertex in one fan: angle_weighted_normals() without splits; 0 keeps only
// coplanar faces together. Where more than two faces share an edge (a mesh that is not
// manifold), each joins the edge's first face (in face order) if within the angle. O(n log n)
// in the faces. uvs follow their vertices; triangles, face_material and area_light are
// unchanged apart from the renumbering.
void apply_crease_normals(TriangleMesh& mesh, float crease_angle);

// Faceted normals: every triangle gets its own three vertices carrying its face normal.
void apply_flat_normals(TriangleMesh& mesh);

}  // namespace radiant
