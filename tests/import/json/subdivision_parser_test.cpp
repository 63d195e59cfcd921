// The "subdivide" key of JSON scene objects (import/json/subdivision_parser.h): boxes, polygons
// and mesh files subdivide as the geometry does, triangle shapes are welded at their seams,
// and bad values name their place.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "radiant/geometry/shapes.h"
#include "radiant/geometry/subdivision.h"
#include "radiant/import/scene_loader.h"
#include "radiant/scene/scene_error.h"
#include "support/mesh_checks.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

namespace {

std::string scene_with(const std::string& object) {
  return R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
             "materials": {"m": {"type": "lambert"}}, "objects": [)" + object + "]}";
}

std::string error_of(const std::string& object) {
  try {
    load_scene_json(scene_with(object), "sub.json", "");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SubdivisionJson, BoxAndPolygonsSubdivide) {
  const Scene box = load_scene_json(
      scene_with(R"({"shape": "box", "material": "m", "subdivide": {"levels": 3}})"), "s", "");
  const TriangleMesh direct = subdivide(make_polygon_box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}),
                                        options(kCatmark, 3));
  ASSERT_EQ(box.meshes.size(), 1u);
  EXPECT_EQ(box.meshes[0].positions, direct.positions);
  EXPECT_EQ(box.meshes[0].triangles, direct.triangles);
  EXPECT_EQ(box.meshes[0].face_material.size(), direct.triangle_count());

  const Scene poly = load_scene_json(scene_with(R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0], [1,1,0], [0,1,0]], "faces": [[0, 1, 2, 3]],
      "subdivide": {"scheme": "catmull-clark", "levels": 2, "limit": false}})"), "s", "");
  EXPECT_EQ(poly.meshes[0].positions.size(), 25u);
  EXPECT_NEAR(poly.meshes[0].area(), 1, 1e-6);

  // Without "subdivide", polygons are fan-triangulated: a pentagon makes 3 triangles.
  const Scene plain = load_scene_json(scene_with(R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [2,0,0], [2,1,0], [1,2,0], [0,1,0]], "faces": [[0, 1, 2, 3, 4]]})"), "s", "");
  EXPECT_EQ(plain.meshes[0].triangle_count(), 3u);
  EXPECT_NEAR(plain.meshes[0].area(), 2 + 1, 1e-6);
}

TEST(SubdivisionJson, TriangleShapesAreWeldedAtTheirSeams) {
  // The ico sphere subdivides as the closed surface it is, and so does a box through Loop, whose
  // faces do not share vertices as triangles.
  const Scene s = load_scene_json(scene_with(R"(
      {"shape": "sphere", "kind": "ico", "resolution": 0, "material": "m",
       "subdivide": {"scheme": "loop", "levels": 2}},
      {"shape": "quad", "material": "m", "subdivide": {"levels": 1}},
      {"shape": "cylinder", "resolution": 8, "material": "m", "subdivide": {"levels": 1}},
      {"shape": "sphere", "resolution": 8, "material": "m", "subdivide": {"levels": 2}},
      {"shape": "torus", "resolution": 8, "material": "m", "subdivide": {"levels": 1}})"), "s", "");
  expect_closed_sphere(s.meshes[0]);
  EXPECT_EQ(s.meshes[0].triangle_count(), 20u * 16u);
  EXPECT_EQ(s.meshes[1].positions.size(), 9u);  // the quad stays one quad: 3 x 3 vertices
  expect_closed_sphere(s.meshes[2]);
  // The uv sphere's seam column is computed at 2 pi, a rounding away from the one at 0: it is
  // welded all the same, and the surface is closed with outward normals.
  expect_closed_sphere(s.meshes[3]);
  expect_outward_unit_normals(s.meshes[3]);
  // A torus: V - E + F = 0, every edge with two faces.
  const auto edges = edges_of(s.meshes[4]);
  for (const auto& [edge, faces] : edges) ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(long(distinct_positions(s.meshes[4])) - long(edges.size()) + long(s.meshes[4].triangle_count()), 0);
}

TEST(SubdivisionJson, BadValuesNameTheirPlace) {
  const std::string box = R"({"shape": "box", "material": "m", "subdivide": )";
  EXPECT_NE(error_of(box + R"({"levels": 9}})").find("sub.json: /objects/0/subdivide/levels: value 9 must be in [0, 8]"),
            std::string::npos) << error_of(box + R"({"levels": 9}})");
  EXPECT_NE(error_of(box + R"({"levels": 1.5}})").find("/objects/0/subdivide/levels: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of(box + R"({"scheme": "doo-sabin"}})").find("/objects/0/subdivide/scheme: unknown value"),
            std::string::npos);
  EXPECT_NE(error_of(box + R"({"boundary": "none"}})").find("/objects/0/subdivide/boundary: unknown value"),
            std::string::npos);
  EXPECT_NE(error_of(box + R"({"level": 2}})").find("/objects/0/subdivide/level: unknown key"), std::string::npos);
  EXPECT_NE(error_of(box + R"({"crease_angle": 200}})").find("/objects/0/subdivide/crease_angle: value 200"),
            std::string::npos);
  EXPECT_NE(error_of(box + R"(3})").find("/objects/0/subdivide: expected an object"), std::string::npos);
  // 65024 triangles of a fine sphere would become 3 x 65024 x 4^7 quads at level 8.
  const std::string big = R"({"shape": "sphere", "resolution": 256, "material": "m", "subdivide": {"levels": 8}})";
  EXPECT_NE(error_of(big).find("/objects/0/subdivide/levels: 8 levels would make more than 4194304 faces from 65024"),
            std::string::npos) << error_of(big);

  const std::string fin = R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0], [0,1,0], [0,-1,0], [0,0,1]],
      "faces": [[0, 1, 2], [1, 0, 3], [0, 1, 4]], "subdivide": {"levels": 1}})";
  EXPECT_NE(error_of(fin).find("/objects/0/subdivide: edge between vertices 0 and 1 has more than two faces"),
            std::string::npos) << error_of(fin);
  const std::string repeated = R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0], [0,1,0]], "faces": [[0, 1, 1]]})";
  EXPECT_NE(error_of(repeated).find("/objects/0/faces/0/2: the face repeats vertex 1"), std::string::npos)
      << error_of(repeated);
  const std::string out_of_range = R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0], [0,1,0]], "faces": [[0, 1, 3]]})";
  EXPECT_NE(error_of(out_of_range).find("/objects/0/faces/0/2: value 3 must be in [0, 2]"), std::string::npos);
  const std::string two = R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0]], "faces": [[0, 1]]})";
  EXPECT_NE(error_of(two).find("/objects/0/faces/0: a face needs at least 3 corners"), std::string::npos);
  const std::string normals = R"({"shape": "triangles", "material": "m", "positions": [[0,0,0], [1,0,0], [0,1,0]],
      "indices": [[0, 1, 2]], "crease_angle": 30, "subdivide": {}})";
  EXPECT_NE(error_of(normals).find("/objects/0/crease_angle: crease_angle does not apply to a subdivision surface"),
            std::string::npos) << error_of(normals);
  const std::string crease = R"({"shape": "polygons", "material": "m",
      "positions": [[0,0,0], [1,0,0], [1,1,0], [0,1,0]], "faces": [[0, 1, 2, 3]], "subdivide": {"creases": )";
  EXPECT_NE(error_of(crease + R"([[0, 2, 1]]}})").find("/objects/0/subdivide: crease 0: vertices 0 and 2 are not joined by an edge"),
            std::string::npos) << error_of(crease + R"([[0, 2, 1]]}})");
  EXPECT_NE(error_of(crease + R"([[0, 1, -1]]}})").find("/objects/0/subdivide/creases/0/2: value -1 must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(crease + R"([[0, 4, 1]]}})").find("/objects/0/subdivide/creases/0/1: value 4 must be in [0, 3]"),
            std::string::npos);
  EXPECT_EQ(error_of(crease + R"([[0, 1, 1.5], [1, 2, 10]]}})"), "(no error)");
  EXPECT_NE(error_of(R"({"shape": "box", "material": "m", "subdivide": {"creases": [[0, 1, 1]]}})")
                .find("/objects/0/subdivide/creases: creases name cage vertices"),
            std::string::npos);
}

TEST(SubdivisionJson, CreasedPyramidFromTheFormatDocument) {
  // The base meets the sides at 117 degrees, the sides each other at 78: with crease_angle 100
  // the base rim is sharp and the base stays flat, with its own normal up to the rim.
  const Scene s = load_scene_json(scene_with(R"({"shape": "polygons", "material": "m",
      "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 1]],
      "faces": [[3, 2, 1, 0], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
      "subdivide": {"scheme": "catmull-clark", "levels": 4, "crease_angle": 100}})"), "s", "");
  const TriangleMesh& m = s.meshes[0];
  expect_closed_sphere(m);
  expect_outward_unit_normals(m);
  double base_area = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    const Vec3 n = m.face_normal(f);
    if (std::abs(m.vertex(f, 0).z) > 1e-6f || std::abs(m.vertex(f, 1).z) > 1e-6f || std::abs(m.vertex(f, 2).z) > 1e-6f)
      continue;
    base_area += 0.5 * length(n);
    for (int c = 0; c < 3; ++c) test::expect_near(m.normals[m.triangles[f][c]], {0, 0, -1}, 1e-6f);
  }
  EXPECT_GT(base_area, 0.5);
  EXPECT_LT(base_area, 1);
  // Without the crease the base bulges: no triangle stays in the plane.
  const Scene smooth = load_scene_json(scene_with(R"({"shape": "polygons", "material": "m",
      "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 1]],
      "faces": [[3, 2, 1, 0], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]], "subdivide": {"levels": 4}})"), "s", "");
  for (const Vec3& p : smooth.meshes[0].positions) EXPECT_GT(p.z, 1e-3f);
}

TEST(SubdivisionJson, MeshFilesKeepTheirQuads) {
  // A cube as an OBJ of 6 quads subdivides as the "box" shape's cage does: the quads reach
  // Catmull-Clark as quads. (Triangulated first, the same cube subdivides to another surface:
  // 12 triangular faces make a cage of different valences and 1.5x the triangles.)
  const PolygonMesh box = make_polygon_box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f});
  std::string obj;
  for (const Vec3& p : box.positions)
    obj += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  for (std::size_t f = 0; f < box.face_count(); ++f) {
    obj += "f";
    for (int c = 0; c < 4; ++c) {
      obj += ' ';  // appended apart: GCC 12 warns falsely (-Wrestrict) on " " + std::to_string(...) here
      obj += std::to_string(box.indices[4 * f + std::size_t(c)] + 1);
    }
    obj += "\n";
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("radiant-quads-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cube.obj") << obj;
  std::string triangles_obj = obj.substr(0, obj.find('f'));
  for (std::size_t f = 0; f < box.face_count(); ++f) {
    const auto i = [&](int c) { return std::to_string(box.indices[4 * f + std::size_t(c)] + 1); };
    triangles_obj += "f " + i(0) + " " + i(1) + " " + i(2) + "\nf " + i(0) + " " + i(2) + " " + i(3) + "\n";
  }
  std::ofstream(dir / "cube-triangles.obj") << triangles_obj;

  const Scene s = load_scene_json(scene_with(R"(
      {"shape": "mesh", "file": "cube.obj", "material": "m", "subdivide": {"levels": 3}},
      {"shape": "mesh", "file": "cube-triangles.obj", "material": "m", "subdivide": {"levels": 3}})"),
                                  "s", dir.string());
  std::filesystem::remove_all(dir);
  const TriangleMesh direct = subdivide(box, options(kCatmark, 3));
  ASSERT_EQ(s.meshes.size(), 2u);
  const TriangleMesh& from_quads = s.meshes[0];
  ASSERT_EQ(from_quads.triangle_count(), direct.triangle_count());
  EXPECT_NEAR(from_quads.area(), direct.area(), 1e-5 * direct.area());
  EXPECT_NEAR(volume(from_quads), volume(direct), 1e-5 * volume(direct));
  auto sorted = [](std::vector<Vec3> v) {
    std::sort(v.begin(), v.end(), [](Vec3 a, Vec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
    return v;
  };
  const auto a = sorted(from_quads.positions), b = sorted(direct.positions);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_LT(length(a[i] - b[i]), 1e-5f) << i;
  EXPECT_NE(s.meshes[1].triangle_count(), direct.triangle_count());
}
