#pragma once
// Small scenes built in code for the rasterizer tests.

#include "radiant/scene/scene.h"
#include "radiant/geometry/shapes.h"

namespace radiant::test {

inline Material lambert(const char* name, Rgb albedo) { return {name, Lambert{albedo}, true}; }

// A scene of one mesh with one material, and the given lights.
inline Scene single_mesh_scene(TriangleMesh mesh, Material material, std::vector<Light> lights, Camera camera) {
  Scene s;
  s.source = "test";
  assign_material(mesh, 0);
  s.meshes.push_back(std::move(mesh));
  s.materials.push_back(std::move(material));
  s.lights = std::move(lights);
  s.camera = camera;
  return s;
}

// Camera on +z looking down -z at the origin.
inline Camera camera_looking_down_z(float height, float vfov_degrees) {
  Camera c;
  c.position = {0, 0, height};
  c.look_at = {0, 0, 0};
  c.up = {0, 1, 0};
  c.vfov = radians(vfov_degrees);
  c.near = 0.01f;
  return c;
}

}  // namespace radiant::test
