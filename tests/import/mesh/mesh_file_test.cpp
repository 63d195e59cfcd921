#include "radiant/import/mesh/mesh_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "radiant/image/image_io.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::expect_near;
using radiant::test::kSceneData;
using radiant::test::TempDir;

TEST(MeshFile, ObjQuadsAreTriangulatedAndCreasedAtTheCubeEdges) {
  const LoadedMesh loaded = load_mesh_file(kSceneData + "/cube_quads.obj");
  const TriangleMesh& m = loaded.mesh;
  EXPECT_EQ(m.name, "cube_quads");
  EXPECT_EQ(m.triangle_count(), 12u);
  // The corners are shared in the file, but the 90 degree edges exceed the default 60 degree
  // crease angle: every corner splits into three, one per face, each with the face's normal.
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(loaded.degenerate_triangles_removed, 0u);
  EXPECT_EQ(loaded.duplicate_triangles_removed, 0u);
  EXPECT_EQ(m.face_material, std::vector<std::uint32_t>(12, 0));  // the default material
  ASSERT_EQ(loaded.materials.size(), 1u);
  EXPECT_FALSE(loaded.materials[0].from_file);
  EXPECT_NEAR(m.area(), 6, 1e-5);
  ASSERT_EQ(m.normals.size(), 24u);
  const Vec3 centre{0.5f, 0.5f, 0.5f};
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    EXPECT_GT(dot(m.face_normal(f), m.vertex(f, 0) - centre), 0);  // the file's winding is kept
    for (int c = 0; c < 3; ++c) expect_near(m.normals[m.triangles[f][c]], normalize(m.face_normal(f)));
  }
}

TEST(MeshFile, CreaseAngle180SmoothsTheCubeCorners) {
  const TriangleMesh m = load_mesh_file(kSceneData + "/cube_quads.obj", {.crease_angle_degrees = 180}).mesh;
  ASSERT_EQ(m.positions.size(), 8u);
  const Vec3 centre{0.5f, 0.5f, 0.5f};
  for (std::size_t v = 0; v < 8; ++v)  // a cube corner's normal is its diagonal
    expect_near(m.normals[v], normalize(m.positions[v] - centre));
}

TEST(MeshFile, FlatNormalsOverrideTheFileNormals) {
  const TriangleMesh m = load_mesh_file(kSceneData + "/triangle_with_normals.obj", {.flat_normals = true}).mesh;
  ASSERT_EQ(m.normals.size(), 3u);
  for (const Vec3& n : m.normals) expect_near(n, normalize(m.face_normal(0)));
  EXPECT_EQ(m.uvs.size(), 3u);
}

TEST(MeshFile, FileNormalsAndUvsAreKept) {
  const TriangleMesh m = load_mesh_file(kSceneData + "/triangle_with_normals.obj").mesh;
  ASSERT_EQ(m.triangle_count(), 1u);
  ASSERT_EQ(m.normals.size(), 3u);
  for (const Vec3& n : m.normals) expect_near(n, {0, 0.6f, 0.8f});
  ASSERT_EQ(m.uvs.size(), 3u);
  EXPECT_FLOAT_EQ(m.uvs[1].x, 1);
}

TEST(MeshFile, DegenerateTrianglesAreDroppedAndCounted) {
  const LoadedMesh loaded = load_mesh_file(kSceneData + "/with_degenerate.obj");
  EXPECT_EQ(loaded.degenerate_triangles_removed, 1u);
  EXPECT_EQ(loaded.mesh.triangle_count(), 2u);
}

TEST(MeshFile, MissingFileNamesTheFile) {
  const std::string path = kSceneData + "/no_such_mesh.obj";
  try {
    load_mesh_file(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST(MeshFile, UnreadableFormatNamesTheFile) {
  TempDir dir;
  const std::string path = dir.write("mystery.xyzzy", "this is not a mesh in any format\n");
  try {
    load_mesh_file(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MeshFile, NonFiniteCoordinateIsRejected) {
  TempDir dir;
  const std::string path = dir.write("huge.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  try {
    load_mesh_file(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(MeshFile, SharedDataMeshesLoad) {
  const std::string dir = std::string(RADIANT_THIRD_PARTY_DATA) + "/meshes";
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_directory(dir, ec)) << "missing test data: " << dir;
  for (const char* name : {"common-3d-test-models/teapot.obj", "mitsuba-data/bunny_lowres.ply"}) {
    const TriangleMesh m = load_mesh_file(dir + "/" + name).mesh;
    EXPECT_GT(m.triangle_count(), 500u) << name;
    ASSERT_EQ(m.normals.size(), m.positions.size()) << name;
    for (const Vec3& n : m.normals) ASSERT_NEAR(length(n), 1, 1e-4) << name;
  }
}

// Each format assimp reads comes in as the same kind of mesh: a tetrahedron with its corner at
// the origin has area 3/2 + sqrt(3)/2 and outward faces, whether it was STL or PLY.
TEST(MeshFile, StlAndPlyLoadWithTheirWinding) {
  for (const char* name : {"/tetra.stl", "/tetra.ply"}) {
    const LoadedMesh loaded = load_mesh_file(kSceneData + name);
    const TriangleMesh& m = loaded.mesh;
    ASSERT_EQ(m.triangle_count(), 4u) << name;
    EXPECT_NEAR(m.area(), 1.5 + std::sqrt(3.0) / 2, 1e-5) << name;
    const Vec3 centre{0.25f, 0.25f, 0.25f};
    for (std::size_t f = 0; f < m.triangle_count(); ++f)
      EXPECT_GT(dot(m.face_normal(f), m.vertex(f, 0) - centre), 0) << name << " face " << f;
  }
}

TEST(MeshFile, GltfLoadsWithItsBufferEmbedded) {
  const LoadedMesh loaded = load_mesh_file(kSceneData + "/quad_2x1.gltf");
  const TriangleMesh& m = loaded.mesh;
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_NEAR(m.area(), 2, 1e-6);
  for (std::size_t f = 0; f < m.triangle_count(); ++f) EXPECT_GT(m.face_normal(f).z, 0);  // facing +z
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3& n : m.normals) expect_near(n, Vec3(0, 0, 1));
}

TEST(MeshFile, AGltfFileIsRenderedAsAMeshNotReadAsASceneFile) {
  // glTF is JSON too: the extension, not the leading brace, must decide.
  const Scene s = load_scene_file(kSceneData + "/quad_2x1.gltf");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.triangle_count(), 2u);
  EXPECT_FALSE(s.lights.empty());  // the default light of a bare mesh
}

// A million copies of one triangle (issue 14: effectively a hang, --flat-normals or not) load
// as the one triangle. The bound is far above the few seconds it takes, far below the hours
// that comparing every pair of faces around a vertex took.
TEST(MeshFile, AMillionCopiesOfOneTriangleLoadAsOne) {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 1'000'000; ++i) obj += "f 1 2 3\n";
  const radiant::MemoryFile file{"copies.obj", obj};
  for (bool flat : {false, true}) {
    radiant::MeshFileOptions options;
    options.flat_normals = flat;
    const auto t0 = std::chrono::steady_clock::now();
    const radiant::LoadedMesh loaded = radiant::load_mesh_memory({&file, 1}, options);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
    EXPECT_EQ(loaded.mesh.triangles.size(), 1u);
    EXPECT_EQ(loaded.duplicate_triangles_removed, 999'999u);
  }
}

// assimp triangulates a polygon in time quadratic in its corners; one of 70000 corners is
// refused at once, with a message that says so (it took 10 s at 80000 corners).
TEST(MeshFile, APolygonOfTooManyCornersIsRefused) {
  std::string obj, face = "f";
  for (int i = 0; i < 70000; ++i) {
    const double phi = 2 * 3.14159265358979323846 * i / 70000;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + to_string(..).
    obj.append("v ").append(std::to_string(std::cos(phi))).append(" ").append(std::to_string(std::sin(phi))).append(" 0\n");
    face.append(" ").append(std::to_string(i + 1));
  }
  const std::string text = obj + face + "\n";
  const radiant::MemoryFile file{"circle.obj", text};
  try {
    radiant::load_mesh_memory({&file, 1});
    FAIL() << "loaded";
  } catch (const radiant::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("too many corners to triangulate"), std::string::npos) << e.what();
  }
}

// A PLY's vertex colours are the colour of a mesh without materials: the mesh keeps them (on
// through crease splitting), its material takes them, and both renderers show them.
TEST(MeshFile, PlyVertexColoursColourTheMesh) {
  const radiant::test::TempDir dir;
  const std::string ply = dir.write("painted.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                    "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                    "-1 -1 0 255 0 0\n1 -1 0 255 0 0\n1 1 0 0 0 255\n-1 1 0 0 0 255\n3 0 1 2\n3 0 2 3\n");
  const LoadedMesh loaded = load_mesh_file(ply);
  ASSERT_EQ(loaded.mesh.colors.size(), loaded.mesh.positions.size());
  Scene s = load_scene_file(ply);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_TRUE(s.materials[0].maps.vertex_colors);
  const TriangleMesh& m = s.meshes.at(0);
  ASSERT_EQ(m.colors.size(), m.positions.size());
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    EXPECT_EQ(m.colors[v], m.positions[v].y < 0 ? Rgb(1, 0, 0) : Rgb(0, 0, 1));
  // Lit head-on by a distant light of irradiance pi, a Lambertian surface shows its albedo:
  // red below, blue above, blended between (the colours interpolate across the faces).
  s.lights.clear();
  DistantLight d;
  d.direction = {0, 0, -1};
  d.irradiance = Rgb(kPi);
  s.lights.push_back(d);
  s.camera.position = {0, 0, 3};
  s.camera.look_at = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.projection = Projection::kOrthographic;
  s.camera.ortho_height = 2;
  trace::TraceOptions o;
  o.width = o.height = 16;
  o.spp = 4;
  o.progress = false;
  o.integrator.kind = trace::IntegratorKind::kDirect;
  raster::RasterOptions r;
  r.width = r.height = 16;
  r.progress = false;
  for (const Film& f : {trace::render(s, o), raster::render(s, r)}) {
    EXPECT_NEAR(f.at(8, 15).r, 15.5f / 16, 0.03f);  // the bottom row: nearly all red
    EXPECT_NEAR(f.at(8, 15).b, 0.5f / 16, 0.03f);
    EXPECT_NEAR(f.at(8, 0).b, 15.5f / 16, 0.03f);
    EXPECT_NEAR(f.at(8, 0).g, 0, 1e-4f);
  }
}

namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = unsigned(bytes[i]) << 16 | (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

}  // namespace

// A glTF whose base colour texture is embedded (a data URI, as exporters write them): the
// image is decoded from the file itself and textures the quad.
TEST(MeshFile, GltfEmbeddedBaseColourTexture) {
  const TempDir dir;
  Film image(2, 1);
  image.at(0, 0) = Rgb(1, 0, 0);
  image.at(1, 0) = Rgb(0, 0, 1);
  const std::string png = (std::filesystem::path(dir.path()) / "two.png").string();
  write_image(image, png);
  std::ifstream in(png, std::ios::binary);
  const std::vector<unsigned char> png_bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(png);  // only the embedded copy remains
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};  // glTF: v down
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::vector<unsigned char> buffer(sizeof positions + sizeof uvs + sizeof indices);
  std::memcpy(buffer.data(), positions, sizeof positions);
  std::memcpy(buffer.data() + sizeof positions, uvs, sizeof uvs);
  std::memcpy(buffer.data() + sizeof positions + sizeof uvs, indices, sizeof indices);
  const std::string gltf = dir.write("quad.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
    "materials": [{"name": "painted", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}}],
    "textures": [{"source": 0}],
    "images": [{"uri": "data:image/png;base64,)" + base64(png_bytes) + R"("}],
    "buffers": [{"byteLength": 92, "uri": "data:application/octet-stream;base64,)" + base64(buffer) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                    {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  ASSERT_EQ(s.meshes.size(), 1u);
  const Material& m = s.materials.at(s.meshes[0].face_material[0]);
  ASSERT_GE(m.maps.reflectance, 0) << (report.warnings().empty() ? "" : report.warnings()[0]);
  // The left of the quad (x = 0.25) shows the left texel, red.
  const TriangleMesh& mesh = s.meshes[0];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.positions[v] == Vec3(0, 0, 0)) {
      const Vec2 uv = mesh.uvs[v];
      EXPECT_EQ(eval_texture(s.textures[std::size_t(m.maps.reflectance)], {uv.x + 0.25f, uv.y}), Rgb(1, 0, 0));
    }
}
