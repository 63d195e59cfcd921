#pragma once
// Reading triangle meshes from files (OBJ, PLY, glTF, ... whatever assimp reads).

#include <cstddef>
#include <string>

#include "radiant/scene/mesh.h"

namespace radiant {

struct LoadedMesh {
  TriangleMesh mesh;  // all of the file's meshes merged, in the file's coordinates
  std::size_t degenerate_triangles_removed = 0;  // repeated corners or zero area
  std::size_t non_triangles_skipped = 0;         // points and lines, which have no area to draw
};

// Loads every mesh of the file into one TriangleMesh, node transforms applied. Vertex normals
// come from the file where it has them, else from angle_weighted_normals(). face_material is
// left empty. The mesh is named after the file's stem. Throws SceneError naming the file if it
// is missing, unreadable, holds no triangles, or has a non-finite coordinate.
LoadedMesh load_mesh_file(const std::string& path);

}  // namespace radiant
