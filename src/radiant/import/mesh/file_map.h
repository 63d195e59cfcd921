#pragma once
// One texture slot of a mesh file's material, as assimp reports it: the image, which uv set
// looks it up, and how (glTF's sampler; OBJ's -clamp). See docs/textures.md.

#include <string>

#include "radiant/material/texture.h"

namespace radiant {

struct FileMap {
  // Relative to the mesh file's folder, or the name of an image the file embeds ("*0");
  // empty where the material has none.
  std::string file;
  unsigned uv_set = 0;  // glTF's texCoord: Radiant's meshes have one uv set, the file's first
  TextureWrap wrap = TextureWrap::kRepeat;
  TextureFilter filter = TextureFilter::kTrilinear;

  bool empty() const { return file.empty(); }
};

}  // namespace radiant
