#pragma once
// A ready-to-render scene around a bare mesh, so that `radiant render bunny.ply` works without
// writing a scene file: a grey Lambert material, a camera that frames the mesh and a light
// beside the camera.

#include <string>

#include "radiant/scene/scene.h"

namespace radiant {

// The mesh keeps its geometry; its face_material is set to the one material.
Scene scene_around_mesh(TriangleMesh mesh, const std::string& source);

}  // namespace radiant
