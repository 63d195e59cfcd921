#pragma once
// Placing an imported mesh in world space, the one way every importer does it: Radiant's
// renderers never see transforms (docs/design.md, "Scene").

#include "radiant/geometry/mesh.h"
#include "radiant/math/transform.h"

namespace radiant {

// Moves the mesh from object to world space: positions by the transform, normals by its
// inverse transpose, made unit with unit_direction() so that a huge or tiny normal neither
// overflows nor vanishes. A mirroring transform would turn counter-clockwise triangles
// clockwise, so their winding is restored: the front stays the front.
// Returns false when a vertex leaves the float range; the caller names the place.
[[nodiscard]] bool bake(TriangleMesh& mesh, const Transform& to_world);

// Turns the surface round: the winding of every triangle and the direction of every normal.
void flip(TriangleMesh& mesh);

}  // namespace radiant
