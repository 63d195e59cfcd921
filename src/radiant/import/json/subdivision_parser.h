#pragma once
// The JSON side of polygon meshes and subdivision surfaces (internal to the scene loader):
// the "polygons" shape, and the "subdivide" key any shape may carry. Formats are in
// docs/scene-format.md.

#include "radiant/import/json/json_node.h"
#include "radiant/geometry/mesh.h"
#include "radiant/geometry/polygon_mesh.h"

namespace radiant {

// "positions" and "faces" of a "polygons" object, every index checked.
PolygonMesh parse_polygon_mesh(const JsonNode& object);

// A "polygons" object without subdivision: its faces fan-triangulated, with crease-angle normals.
TriangleMesh parse_polygons(const JsonNode& object);

// The object's subdivision surface as its "subdivide" key (`node`) describes it. `tessellated` is the
// shape as it would be drawn without the key; the control cage is taken from it (welded at seams)
// except for shapes with quads: "box" (6 quads), "quad" (1), "polygons" (as written), and a
// "mesh" file's own polygons, which the caller passes as `file_cage`.
TriangleMesh parse_subdivision_surface(const JsonNode& object, const JsonNode& node,
                                       const TriangleMesh& tessellated, const PolygonMesh* file_cage = nullptr);

}  // namespace radiant
