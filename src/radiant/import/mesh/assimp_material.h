#pragma once
// A mesh file's material as assimp reports it (its common keys, and glTF's own) read into a
// FileMaterial: colours, image slots with their uv set, wrap and filter, and glTF's
// metallic-roughness factors.

#include "radiant/import/mesh/mtl_materials.h"

struct aiMaterial;

namespace radiant {

// `trusted`: the format has materials of its own (PLY and STL do not; assimp makes one up for
// them), `gltf`: the file is glTF 2.0, whose metallic-roughness model, samplers and
// occlusion map are read too. What is not imported is listed in FileMaterial::unsupported.
FileMaterial read_file_material(const aiMaterial& m, bool trusted, bool gltf);

}  // namespace radiant
