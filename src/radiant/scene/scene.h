#pragma once
// Scene: everything a renderer reads. Built once by a loader, immutable afterwards.

#include <string>
#include <vector>

#include "radiant/light/light.h"
#include "radiant/material/material.h"
#include "radiant/material/texture.h"
#include "radiant/scene/camera.h"
#include "radiant/geometry/mesh.h"
#include "radiant/scene/render_settings.h"

namespace radiant {

struct Scene {
  std::string source;  // file path or built-in name, for messages
  std::vector<TriangleMesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;  // named by materials (Material::maps)
  std::vector<Light> lights;
  Camera camera;
  RenderSettings settings;

  std::size_t triangle_count() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.triangle_count();
    return n;
  }
};

}  // namespace radiant
