// One entry of the "objects" array: geometry, placement, material and emission.

#include <cmath>
#include <memory>

#include "radiant/geometry/shapes.h"
#include "radiant/import/common/bake.h"
#include "radiant/import/common/emitters.h"
#include "radiant/import/json/scene_parsers.h"

namespace radiant {

namespace {

std::uint32_t resolve_material(const JsonNode& object, const MaterialIndex& materials) {
  const JsonNode name_node = object.at("material");
  const std::string name = name_node.string();
  const auto it = materials.find(name);
  if (it != materials.end()) return it->second;
  std::string known;
  for (const auto& [n, i] : materials) known += (known.empty() ? "" : ", ") + n;
  name_node.fail("unknown material \"" + name + "\" (defined: " + (known.empty() ? "none" : known) +
                 ")");
}

// The centre of a "sphere" object in world space, where an emitter's cone is aimed.
std::optional<Vec3> sphere_center(const JsonNode& object) {
  if (object.at("shape").string() != "sphere") return std::nullopt;
  Vec3 center = object.vec3_or("center", {0, 0, 0});
  if (const auto transform = object.find("transform")) center = parse_transform(*transform).point(center);
  return center;
}

}  // namespace

namespace {
// What a uv sphere or a torus will come to: about resolution^2 triangles (0 for other shapes,
// which are counted once made).
std::size_t expected_triangles(const JsonNode& object) {
  const nlohmann::json& j = object.json();
  if (!j.contains("shape") || !j["shape"].is_string() || !j.contains("resolution") || !j["resolution"].is_number_integer())
    return 0;
  const std::string shape = j["shape"].get<std::string>();
  const bool ico = j.contains("kind") && j["kind"] == "ico";
  if ((shape != "sphere" || ico) && shape != "torus") return 0;
  const long long n = j["resolution"].get<long long>();
  return n > 0 && n <= 1 << 20 ? std::size_t(n) * std::size_t(n) : 0;
}
}  // namespace

void parse_object(const JsonNode& object, const MaterialIndex& materials, const TextureIndex& textures,
                  const std::string& base_dir, Scene& scene) {
  object.expect_object();
  // Shapes are tessellated by Radiant itself, at the resolutions the file asks for: a budget
  // keeps a small file from asking for more than a machine holds (100 spheres of resolution
  // 4096 are 1.7 billion triangles). The shapes whose size grows with the square of their
  // resolution are counted before they are made.
  if (scene.triangle_count() + expected_triangles(object) > kMaxSceneFileTriangles)
    object.fail("the scene's objects would come to more than " + std::to_string(kMaxSceneFileTriangles) +
                " triangles; lower their resolutions");
  TriangleMesh mesh = parse_shape(object, base_dir);
  if (scene.triangle_count() + mesh.triangle_count() > kMaxSceneFileTriangles)
    object.fail("the scene's objects come to more than " + std::to_string(kMaxSceneFileTriangles) +
                " triangles; lower their resolutions");
  if (const auto name = object.find("name")) mesh.name = name->string();
  if (const auto transform = object.find("transform")) {
    if (!bake(mesh, parse_transform(*transform))) transform->fail("the transform takes a vertex beyond the float range");
  }
  // Normals computed from coordinates near the float range can overflow on the way.
  for (const Vec3& n : mesh.normals)
    if (!(std::abs(length(n) - 1) < 1e-3f))
      object.fail("a vertex normal is not representable in single precision (coordinates too large?)");
  assign_material(mesh, resolve_material(object, materials));

  const auto emission = object.find("emission");
  const bool two_sided = object.boolean_or("two_sided_emission", false);
  if (!emission && object.has("two_sided_emission"))
    object.at("two_sided_emission").fail("two_sided_emission without emission");
  const int mesh_index = static_cast<int>(scene.meshes.size());
  std::shared_ptr<const Texture> texture;
  if (emission && emission->json().is_string()) {
    const auto t = textures.find(emission->string());
    if (t == textures.end()) emission->fail("no texture named '" + emission->string() + "' in \"textures\"");
    texture = std::make_shared<const Texture>(scene.textures[t->second]);
    const Rgb mean = texture_mean(*texture);
    if (!mean.is_finite()) emission->fail("an emission texture is not finite (its values overflow single precision)");
    if (!(mean.min_component() >= 0)) emission->fail("an emission texture must be non-negative");
  }
  const Rgb radiance = texture ? Rgb(1) : emission ? emission->rgb(kNonNegative) : Rgb(0);
  if (!radiance.is_black()) {
    const auto center = sphere_center(object);
    const auto sphere = center ? exact_sphere(mesh, *center) : std::nullopt;
    try {
      attach_area_light(mesh, mesh_index, {radiance, two_sided, sphere, texture}, scene.lights);
    } catch (const std::invalid_argument& e) {
      emission->fail(e.what());
    }
  }
  scene.meshes.push_back(std::move(mesh));
}

}  // namespace radiant
