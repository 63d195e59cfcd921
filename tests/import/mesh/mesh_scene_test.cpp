// The scene made around a bare mesh file (mesh_scene.h): its camera sees a flat emitter (a
// panel, a sign) face on, from the side it shines to, where a level view could meet it edge
// on and render black.

#include "radiant/import/mesh/mesh_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "radiant/import/scene_loader.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::TempDir;

namespace {

// A 2 x 2 emissive quad in the xz plane facing +y (one-sided), placed by the node's
// `rotation` quaternion [x, y, z, w] (glTF), emissive unless `emissive` is false.
std::string write_panel(const TempDir& dir, const std::string& rotation, bool emissive = true) {
  const float positions[12] = {-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1};
  const std::uint16_t indices[6] = {0, 2, 1, 0, 3, 2};  // wound towards +y
  std::string buffer(sizeof positions + sizeof indices, '\0');
  std::memcpy(buffer.data(), positions, sizeof positions);
  std::memcpy(buffer.data() + sizeof positions, indices, sizeof indices);
  dir.write("panel.bin", buffer);
  return dir.write("panel.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "rotation": )" + rotation + R"(}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "materials": [{"name": "panel", "pbrMetallicRoughness": {"metallicFactor": 0}, "emissiveFactor": )" +
                                        std::string(emissive ? "[1, 1, 1]" : "[0, 0, 0]") + R"(}],
    "buffers": [{"byteLength": 60, "uri": "panel.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, 0, -1], "max": [1, 0, 1]},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
}

float mean_of(const Film& f) {
  double sum = 0;
  for (const Rgb& p : f.pixels()) sum += p.r + p.g + p.b;
  return float(sum / (3.0 * double(f.pixels().size())));
}

}  // namespace

// Stood up to face +z (a quarter turn about x, whose float rounding tilts it by 1e-8, so
// level rays along x graze it unblocked), and lying flat facing up: both render lit, seen
// from their front along their normal, in the tracer and the rasterizer.
TEST(MeshScene, AFlatEmitterIsSeenFaceOnFromItsFront) {
  struct Case { const char* rotation; Vec3 front; };
  for (const Case& c : {Case{"[0.7071068, 0, 0, 0.7071068]", {0, 0, 1}}, Case{"[0, 0, 0, 1]", {0, 1, 0}}}) {
    const TempDir dir;
    const Scene s = load_scene_file(write_panel(dir, c.rotation));
    ASSERT_EQ(s.lights.size(), 1u);
    const Vec3 view = normalize(s.camera.position - s.camera.look_at);
    EXPECT_GT(dot(view, c.front), 0.999f) << c.rotation;
    trace::TraceOptions o;
    o.width = o.height = 16;
    o.spp = 4;
    o.progress = false;
    o.integrator.kind = trace::IntegratorKind::kDirect;
    raster::RasterOptions r;
    r.width = r.height = 16;
    r.progress = false;
    for (const Film& f : {trace::render(s, o), raster::render(s, r)}) {
      EXPECT_GT(mean_of(f), 0.2f) << c.rotation;  // the panel, radiance 1, fills much of the frame
      EXPECT_NEAR(f.at(8, 8).r, 1, 1e-3f) << c.rotation;
    }
  }
}

// Without emitters the three-quarter view stays (it meets no axis-aligned plane edge on), and
// a key light is added.
TEST(MeshScene, AFlatMeshWithoutEmittersKeepsTheThreeQuarterView) {
  const TempDir dir;
  const Scene s = load_scene_file(write_panel(dir, "[0.7071068, 0, 0, 0.7071068]", false));
  const Vec3 view = normalize(s.camera.position - s.camera.look_at);
  EXPECT_NEAR(view.x, normalize(Vec3(0.4f, 0.35f, 1)).x, 1e-5f);
  EXPECT_NEAR(view.y, normalize(Vec3(0.4f, 0.35f, 1)).y, 1e-5f);
  EXPECT_EQ(s.lights.size(), 1u);
}
