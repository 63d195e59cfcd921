#include "radiant/scene/mesh_scene.h"

#include <cmath>

#include "radiant/scene/shapes.h"

namespace radiant {

Scene scene_around_mesh(TriangleMesh mesh, const std::string& source) {
  Vec3 lo = mesh.positions.at(0), hi = lo;
  for (const Vec3& p : mesh.positions) {
    lo = min(lo, p);
    hi = max(hi, p);
  }
  const Vec3 centre = (lo + hi) * 0.5f;
  const float radius = std::max(0.5f * length(hi - lo), 1e-6f);

  Scene scene;
  scene.source = source;
  // Three-quarter view from the front (+z), a little above; far enough for the bounding
  // sphere to fit the vertical field of view with a margin.
  scene.camera.vfov = radians(40);
  const float distance = 1.1f * radius / std::sin(scene.camera.vfov / 2);
  scene.camera.position = centre + normalize(Vec3(0.4f, 0.35f, 1)) * distance;
  scene.camera.look_at = centre;
  scene.camera.near = std::max(distance - 1.5f * radius, 1e-3f * distance);
  scene.camera.far = distance + 1.5f * radius;

  scene.materials.push_back({"default", Lambert{Rgb(0.8f)}, true});
  assign_material(mesh, 0);
  scene.meshes.push_back(std::move(mesh));
  // A key light up and to the left of the camera giving irradiance about 2 at the centre.
  const Vec3 key = scene.camera.position + Vec3(-0.5f, 0.6f, 0) * distance;
  scene.lights.emplace_back(PointLight{key, Rgb(2 * length_squared(key - centre)), std::nullopt, false});
  scene.settings.ambient = Rgb(0.05f);
  return scene;
}

}  // namespace radiant
