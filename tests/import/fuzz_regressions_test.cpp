// Inputs the fuzz targets of tests/fuzz found (docs/fuzzing.md lists them), kept as files in
// tests/data/fuzz-regressions/. Each once crashed, hung or leaked; each must now be refused
// with a one-line SceneError that names the file.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "radiant/import/mesh/memory_files_io.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/import/mesh/ply_header.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const std::string kRegressions = std::string(RADIANT_TEST_DATA) + "/fuzz-regressions/";

// The message of the SceneError that loading `path` as a scene throws ("" if none is thrown).
std::string scene_error_of(const std::string& path) {
  try {
    load_scene_file(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& name, const std::string& reason) {
  const std::string message = scene_error_of(kRegressions + name);
  EXPECT_NE(message.find(kRegressions + name), std::string::npos) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// assimp 5.2.5's PLY reader loops forever on this header (an unknown type "itn" in a property
// list, then a truncated header); the header check refuses it at the line of the bad property.
TEST(FuzzRegressions, PbrtDiskRadiiEqualOnlyAsFloatsAreASceneError) {
  // Different doubles, the same float: the disk would be built with inner = outer radius, and
  // the shape code's std::invalid_argument escaped the importer.
  const std::string text = R"(WorldBegin
Shape "disk" "float radius" [1.00000001] "float innerradius" [1]
)";
  try {
    load_pbrt_text(text, "disk.pbrt", "");
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("innerradius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_pbrt_text("WorldBegin\nShape \"disk\" \"float radius\" [1e-60]\n", "disk.pbrt", ""), SceneError);
}

TEST(FuzzRegressions, PlyHeaderWithUnknownTypeIsRefusedInsteadOfHanging) {
  expect_refused("ply-hang-bad-property-type.ply", "ply-hang-bad-property-type.ply:8: PLY header:");
}

// assimp's STL reader gives up on this file (normals and positions differ in count) and leaks
// part of its scene; we only need its refusal to reach the caller as a SceneError.
TEST(FuzzRegressions, StlWithMismatchedNormalsIsRefused) {
  expect_refused("stl-leak-normal-count.stl", "cannot read mesh");
}

// assimp's PLY reader takes face indices as they come and its post-processing then read out
// of bounds (SEGV in JoinIdenticalVertices); faces are now checked before post-processing.
// The fuzzer's input (whose third face names vertices up to 2^26 of 5) is now refused at its
// first face, which has no vertices; the hand-made file isolates the index check.
TEST(FuzzRegressions, PlyFaceIndexBeyondTheVerticesIsRefused) {
  // Its last face claims 128 corners; the body check finds that before assimp reads it.
  expect_refused("ply-face-index-out-of-range.ply", "element 'face' 2: a list of 128 entries needs more data than the file holds");
  expect_refused("ply-face-index-beyond-vertices.ply", "face 0 of mesh '' names vertex 63 of 3");
}

// Faces with no vertices (a binary PLY list of length 0) made assimp's Triangulate step abort
// on an internal assertion ("numOut != pMesh->mNumFaces").
TEST(FuzzRegressions, PlyFacesWithoutVerticesAreRefused) {
  expect_refused("ply-faces-without-vertices.ply", "face 0 of mesh '' has no vertices");
}

// assimp 5.2's MTL reader writes an 'a' (anisotropy) statement through the current material,
// which is null before the first newmtl: SEGV. Such statements are now dropped before assimp
// sees the file, so the OBJ loads with its one material.
TEST(FuzzRegressions, MtlStatementBeforeNewmtlNoLongerCrashes) {
  const Scene scene = load_scene_file(kRegressions + "mtl-statement-before-newmtl.obj");
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangle_count(), 1u);
  ASSERT_EQ(scene.materials.size(), 1u);
  const auto* lambert = std::get_if<Lambert>(&scene.materials[0].bsdf);
  ASSERT_NE(lambert, nullptr);
  EXPECT_FLOAT_EQ(lambert->reflectance.g, 0.25f);  // the file's Kd 0.5 0.25 0.125
}

TEST(FuzzRegressions, MtlTextLosesOnlyWhatPrecedesTheFirstNewmtl) {
  EXPECT_EQ(without_statements_before_newmtl("# c\n a \nKd 1 1 1\n  newmtl x\nKd 0 0 0\nnewmtl y\n"),
            "  newmtl x\nKd 0 0 0\nnewmtl y\n");
  EXPECT_EQ(without_statements_before_newmtl("Kd 1 1 1\n"), "");
  EXPECT_EQ(without_statements_before_newmtl("newmtl a"), "newmtl a");
}

// The same checks apply to bytes in memory (the mesh fuzzer's path).
TEST(FuzzRegressions, InMemoryPlyIsCheckedLikeAFile) {
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty list uchar itn y\nend_header\n";
  const std::vector<MemoryFile> files{{"broken.ply", text}};
  try {
    load_mesh_memory(files);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.ply:5: PLY header:"), std::string::npos) << e.what();
  }
}

// --- Found by the fuzz targets' scene invariants (tests/fuzz/fuzz_support.h) on inputs made by
// hand while writing them: numbers near the float range gave zero or NaN normals and cameras.

Scene load_text(const std::string& objects, const std::string& extra = "") {
  return load_scene_json(R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
    "materials": {"m": {"type": "lambert", "albedo": 0.5}}, )" + extra + R"("objects": )" + objects + "}",
                         "t.json", "");
}

void expect_all_normals(const TriangleMesh& m, Vec3 expected) {
  ASSERT_FALSE(m.normals.empty());
  for (const Vec3& n : m.normals) {
    EXPECT_NEAR(n.x, expected.x, 1e-6f);
    EXPECT_NEAR(n.y, expected.y, 1e-6f);
    EXPECT_NEAR(n.z, expected.z, 1e-6f);
  }
}

TEST(FuzzRegressions, HugeTriangleGetsItsUnitNormal) {
  // The edges' cross product (about 1e40) overflows float; the normal is (1, 1, 1) / sqrt(3).
  const Scene s = load_text(R"([{"shape": "triangles", "material": "m",
      "positions": [[1e20, 0, 0], [0, 1e20, 0], [0, 0, 1e20]], "indices": [[0, 1, 2]]}])");
  const float c = 1 / std::sqrt(3.0f);
  expect_all_normals(s.meshes.at(0), {c, c, c});
}

TEST(FuzzRegressions, HugeGivenNormalsAndDirectionsAreNormalised) {
  // Squared lengths of 1e40 and 1e60 overflow float; normalize() made them zero vectors.
  const Scene s = load_text(R"([{"shape": "triangles", "material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "normals": [[0, 0, 1e20], [0, 0, 1], [0, 0, 1]], "indices": [[0, 1, 2]]},
    {"shape": "quad", "material": "m", "normal": [1e20, 0, 0]},
    {"shape": "disk", "material": "m", "normal": [0, 1e30, 0]}])",
      R"("lights": [{"type": "distant", "direction": [0, 0, -1e25], "irradiance": 1}], )");
  expect_all_normals(s.meshes.at(0), {0, 0, 1});
  expect_all_normals(s.meshes.at(1), {1, 0, 0});
  expect_all_normals(s.meshes.at(2), {0, 1, 0});
  const auto& light = std::get<DistantLight>(s.lights.at(0));
  EXPECT_NEAR(light.direction.z, -1, 1e-6f);
}

TEST(FuzzRegressions, TinyScaleKeepsBoxNormalsUnit) {
  // Scaling x by 1e-30 scales the +-x faces' normals by 1e30 before normalisation.
  const Scene s = load_text(R"([{"shape": "box", "material": "m", "transform": [{"scale": [1e-30, 1, 1]}]}])");
  for (const Vec3& n : s.meshes.at(0).normals) {
    EXPECT_NEAR(length(n), 1, 1e-6f);
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1, 1e-6f) << "not an axis";
  }
}

TEST(FuzzRegressions, CameraTooCloseToItsTargetIsRefused) {
  // 1e-30 apart: the squared distance underflows and the view direction would be NaN.
  try {
    load_scene_json(R"({"camera": {"position": [0, 0, 1e-30], "look_at": [0, 0, 0]}, "objects": []})", "t.json", "");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json: /camera/look_at: look_at is too close"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegressions, MeshTooLargeToFrameIsRefused) {
  const test::TempDir dir;
  const std::string path = dir.write("huge.obj", "v 3e38 0 0\nv 0 3e38 0\nv 0 0 -3e38\nf 1 2 3\n");
  const std::string message = scene_error_of(path);
  EXPECT_NE(message.find(path + ": the mesh is too large to frame"), std::string::npos) << message;
}

std::string ply_header_error(const std::string& text) {
  try {
    check_ply_header(text, text.size(), "t.ply");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(PlyHeader, AcceptsAValidHeaderAndBody) {
  const std::string header =
      "ply\r\nformat binary_little_endian 1.0\ncomment made by hand\nelement vertex 3\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  // 3 vertices of 12 bytes and one face of 1 + 3 * 4 bytes: 49 bytes of body.
  const std::string body(3 * 12 + 1 + 3 * 4, '\0');
  EXPECT_EQ(ply_header_error(header + body), "");
  // Without the face's list length byte the counts promise more than the file holds (the
  // check counts a list as its length alone, the least it can take).
  EXPECT_NE(ply_header_error(header + body.substr(0, 36)).find("more data than the file holds"), std::string::npos);
}

TEST(PlyHeader, RefusesCountsTheBodyCannotHold) {
  // An ASCII value takes at least two bytes ("0 "); a billion vertices need far more than 4.
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nend_header\n0 0\n";
  EXPECT_NE(ply_header_error(text).find("more data than the file holds"), std::string::npos);
  const std::string huge = "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\nend_header\n0\n";
  EXPECT_NE(ply_header_error(huge).find("more data than the file holds"), std::string::npos);
  const std::string too_big = "ply\nformat ascii 1.0\nelement vertex 18446744073709551616\nproperty float x\nend_header\n0\n";
  EXPECT_NE(ply_header_error(too_big).find("t.ply:3: PLY header: expected 'element <name> <count>'"), std::string::npos);
}

TEST(PlyHeader, NamesTheLineOfEachMistake) {
  EXPECT_NE(ply_header_error("plx\n").find("t.ply:1: PLY header: the file does not start"), std::string::npos);
  EXPECT_NE(ply_header_error("ply\nformat ascii 2.0\n").find("t.ply:2:"), std::string::npos);
  EXPECT_NE(ply_header_error("ply\nformat ascii 1.0\nproperty float x\n").find("t.ply:3: PLY header: property before"), std::string::npos);
  EXPECT_NE(ply_header_error("ply\nformat ascii 1.0\nelement v 1\nproperty float x\n").find("t.ply:5: PLY header: no end_header"), std::string::npos);
  EXPECT_NE(ply_header_error("ply\nformat ascii 1.0\nbogus\nend_header\n").find("t.ply:3: PLY header: unknown keyword 'bogus'"), std::string::npos);
  EXPECT_NE(ply_header_error("ply\nend_header\n").find("t.ply:2: PLY header: no format line"), std::string::npos);
}

}  // namespace
}  // namespace radiant
