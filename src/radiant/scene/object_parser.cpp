// One entry of the "objects" array: geometry, placement, material and emission.

#include <cmath>

#include "radiant/scene/scene_parsers.h"
#include "radiant/scene/shapes.h"
#include "radiant/scene/unit_direction.h"

namespace radiant {

namespace {

// Moves the mesh from object to world space. Normals take the inverse transpose; a mirroring
// transform would turn counter-clockwise triangles clockwise, so their winding is restored.
void bake(TriangleMesh& m, const Transform& to_world) {
  for (Vec3& p : m.positions) p = to_world.point(p);
  for (Vec3& n : m.normals) n = unit_direction(to_world.normal(n));
  if (to_world.swaps_handedness())
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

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

// The exact sphere a "sphere" object tessellates, in world space, if its transform kept it
// a sphere (every vertex at one distance from the transformed centre): the emitter can then
// be sampled by the cone it subtends.
std::optional<EmitterSphere> exact_sphere(const JsonNode& object, const TriangleMesh& world_mesh) {
  if (object.at("shape").string() != "sphere" || world_mesh.positions.empty()) return std::nullopt;
  Vec3 center = object.vec3_or("center", {0, 0, 0});
  if (const auto transform = object.find("transform")) center = parse_transform(*transform).point(center);
  const float radius = length(world_mesh.positions.front() - center);
  for (const Vec3& p : world_mesh.positions)
    if (std::abs(length(p - center) - radius) > 1e-4f * radius) return std::nullopt;
  return EmitterSphere{center, radius};
}

}  // namespace

void parse_object(const JsonNode& object, const MaterialIndex& materials,
                  const std::string& base_dir, Scene& scene) {
  object.expect_object();
  TriangleMesh mesh = parse_shape(object, base_dir);
  if (const auto name = object.find("name")) mesh.name = name->string();
  if (const auto transform = object.find("transform")) {
    bake(mesh, parse_transform(*transform));
    for (const Vec3& p : mesh.positions)
      if (!is_finite(p)) transform->fail("the transform takes a vertex beyond the float range");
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
  const Rgb radiance = emission ? emission->rgb(kNonNegative) : Rgb(0);
  // A black emitter would only cost the renderers light samples, so it makes no light.
  if (!radiance.is_black()) {
    AreaLight light;
    light.mesh = mesh_index;
    light.radiance = radiance;
    light.two_sided = two_sided;
    light.measure(mesh);
    if (const auto sphere = exact_sphere(object, mesh)) light.use_sphere_sampling(sphere->center, sphere->radius);
    mesh.area_light = static_cast<int>(scene.lights.size());
    scene.lights.emplace_back(light);
  }
  scene.meshes.push_back(std::move(mesh));
}

}  // namespace radiant
