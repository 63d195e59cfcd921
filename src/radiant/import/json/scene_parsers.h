#pragma once
// The parts of the JSON scene loader, one per section of the file (internal to the loader).
// Each reads a JsonNode, checks everything it reads, and fails with a SceneError naming the
// place. The format is documented in docs/scene-format.md.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "radiant/math/transform.h"
#include "radiant/import/json/json_node.h"
#include "radiant/scene/scene.h"

namespace radiant {

Camera parse_camera(const JsonNode& node);
RenderSettings parse_render_settings(const JsonNode& node);

// Texture name -> index into Scene::textures.
using TextureIndex = std::map<std::string, std::uint32_t>;
// Appends the textures of the "textures" object to `out` and indexes them by name; relative
// image files are resolved against base_dir.
TextureIndex parse_textures(const JsonNode& node, const std::string& base_dir, std::vector<Texture>& out);

// Material name -> index into Scene::materials.
using MaterialIndex = std::map<std::string, std::uint32_t>;
// Appends the materials of the "materials" object to `out` and indexes them by name. A
// material's main colour may name one of `textures` (held in `texture_values`) instead.
MaterialIndex parse_materials(const JsonNode& node, std::vector<Material>& out, const TextureIndex& textures = {},
                              const std::vector<Texture>& texture_values = {});

// The lights of the "lights" array; relative environment-map files are resolved against
// base_dir; spot lights' and projectors' "image" names one of `textures`.
std::vector<Light> parse_lights(const JsonNode& node, const std::string& base_dir, const TextureIndex& textures = {},
                               const std::vector<Texture>& texture_values = {});

// A list of transform steps, applied to the object in the order they are listed.
Transform parse_transform(const JsonNode& list);

// The geometry of one object, in its own (object) space, with unit vertex normals.
// Relative mesh file names are resolved against base_dir.
TriangleMesh parse_shape(const JsonNode& object, const std::string& base_dir);

// The most triangles the objects of one JSON scene may come to (about 2 GiB of meshes).
inline constexpr std::size_t kMaxSceneFileTriangles = std::size_t(1) << 25;

// Appends one object of the "objects" array to the scene: its mesh baked into world space,
// its material resolved and, if it emits, its area light ("emission" a colour, or the name of
// a texture of scene.textures that gives the radiance over the surface).
void parse_object(const JsonNode& object, const MaterialIndex& materials, const TextureIndex& textures,
                  const std::string& base_dir, Scene& scene);

}  // namespace radiant
