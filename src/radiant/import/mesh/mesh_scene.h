#pragma once
// A ready-to-render scene around a mesh file, so that `radiant render bunny.ply` works without
// writing a scene file: the file's materials (or a grey Lambert), a camera that frames the
// mesh, and a light beside the camera unless the file has emitters of its own.

#include <optional>
#include <string>
#include <vector>

#include "radiant/import/mesh/mesh_file.h"
#include "radiant/scene/scene.h"

namespace radiant {

// The mesh is split into one TriangleMesh per material the faces use (named
// "<stem>/<material>"), so that an emitting material (Ke) becomes an area light of its own
// faces, one-sided as its triangles wind. Materials are mapped by material_from_file(); its
// warnings go to `report`.
//
// Camera: with no emitter, a three-quarter view from the front (+z), a little above, and a
// point light up and to the left of it. With emitters (a closed room lit from inside, such as
// a Cornell box), the camera looks in horizontally through the open side of the bounding box,
// found by casting rays out from its centre; if no side is open, the three-quarter view is used.
// A flat scene (all its triangles in one plane) with emitters is seen face on from the side
// they shine to instead, as is one without emitters whose plane the three-quarter view nearly
// lies in.
// Throws SceneError naming `source` for a mesh too large to frame in single precision.
Scene scene_around_mesh(LoadedMesh loaded, const std::string& source, ImportReport& report);

// The horizontal direction (+-x or +-z) through which most rays from the centre of the
// meshes' bounding box escape, or nullopt if fewer than half escape on every side.
std::optional<Vec3> open_side(const std::vector<TriangleMesh>& meshes);

}  // namespace radiant
