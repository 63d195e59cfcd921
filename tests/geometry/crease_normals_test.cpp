// apply_crease_normals / apply_flat_normals (geometry/crease_normals.h).

#include "radiant/geometry/crease_normals.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "radiant/geometry/shapes.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::expect_near;

namespace {

// A cube of 8 shared corners and 12 triangles, outward winding.
TriangleMesh shared_cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Two unit right triangles sharing the edge from (0,0,0) to (1,0,0): one in the z = 0 plane,
// the other turned up about the x axis so their normals differ by `angle` radians.
TriangleMesh hinge(float angle) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -std::cos(angle), std::sin(angle)}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  return m;
}

float angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

// n triangles around a centre vertex (index 0) at height `apex` above a unit rim: a flat disk
// for apex 0, a cone otherwise.
TriangleMesh fan(std::uint32_t n, float apex) {
  TriangleMesh m;
  m.positions.push_back({0, 0, apex});
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = 2 * 3.14159265358979323846 * i / n;
    m.positions.push_back({static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0});
  }
  for (std::uint32_t i = 0; i < n; ++i) m.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
  return m;
}

}  // namespace

TEST(CreaseNormals, CubeKeepsFlatFacesAt60Degrees) {
  TriangleMesh m = shared_cube();
  const Vec3 centre{0.5f, 0.5f, 0.5f};
  for (std::size_t f = 0; f < m.triangle_count(); ++f) ASSERT_GT(dot(m.face_normal(f), m.vertex(f, 0) - centre), 0);
  apply_crease_normals(m, radians(60));
  EXPECT_EQ(m.positions.size(), 24u);  // each corner once per face that meets there
  ASSERT_EQ(m.normals.size(), 24u);
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) expect_near(m.normals[m.triangles[f][c]], normalize(m.face_normal(f)));
  EXPECT_NEAR(m.area(), 6, 1e-5f);
}

TEST(CreaseNormals, CubeIsSmoothAt180Degrees) {
  TriangleMesh m = shared_cube();
  apply_crease_normals(m, kPi);
  ASSERT_EQ(m.positions.size(), 8u);
  for (std::size_t v = 0; v < 8; ++v) expect_near(m.normals[v], normalize(m.positions[v] - Vec3(0.5f, 0.5f, 0.5f)));
  // The same as the plain angle-weighted normals.
  const TriangleMesh cube = shared_cube();
  const auto plain = angle_weighted_normals(cube.positions, cube.triangles);
  for (std::size_t v = 0; v < 8; ++v)  // vertices are renumbered: match them by position
    for (std::size_t w = 0; w < 8; ++w)
      if (length(cube.positions[w] - m.positions[v]) == 0) expect_near(m.normals[v], plain[w], 1e-6f);
}

TEST(CreaseNormals, FineSphereStaysSmoothAndUnsplit) {
  TriangleMesh m = make_ico_sphere({0, 0, 0}, 1, 4);  // neighbouring faces ~4 degrees apart
  const std::size_t vertices = m.positions.size();
  apply_crease_normals(m, radians(60));
  EXPECT_EQ(m.positions.size(), vertices);
  float worst = 0;
  for (std::size_t v = 0; v < vertices; ++v) worst = std::max(worst, angle_between(m.normals[v], normalize(m.positions[v])));
  EXPECT_LT(worst, radians(0.5f));
}

TEST(CreaseNormals, FacesMeetingAtExactlyTheCreaseAngleAreSmoothedBeyondItSplit) {
  const float dihedral = radians(40);
  const TriangleMesh base = hinge(dihedral);
  const float measured = angle_between(normalize(base.face_normal(0)), normalize(base.face_normal(1)));
  ASSERT_NEAR(measured, dihedral, 1e-5f);

  TriangleMesh at = base;  // exactly the angle: smoothed (the rule is "more than the angle splits")
  apply_crease_normals(at, measured);
  EXPECT_EQ(at.positions.size(), 4u);

  TriangleMesh above = base;
  apply_crease_normals(above, measured + radians(0.01f));
  EXPECT_EQ(above.positions.size(), 4u);
  // The shared edge's normal bisects the two faces.
  const Vec3 bisector = normalize(normalize(base.face_normal(0)) + normalize(base.face_normal(1)));
  expect_near(above.normals[above.triangles[0][0]], bisector, 1e-5f);

  TriangleMesh below = base;
  apply_crease_normals(below, measured - radians(0.01f));
  EXPECT_EQ(below.positions.size(), 6u);  // both shared corners split
  for (std::size_t f = 0; f < 2; ++f)
    for (int c = 0; c < 3; ++c) expect_near(below.normals[below.triangles[f][c]], normalize(below.face_normal(f)));
}

// Faces are joined through the edges they share, not by comparing every pair: a million faces
// around one vertex (issue 14: 30000 took 15.5 s) are a few hundred milliseconds' work. The
// bound is twenty times that, so that only the quadratic algorithm (hours) can fail it.
TEST(CreaseNormals, AMillionFacesAroundOneVertexTakeUnderTenSeconds) {
  TriangleMesh disk = fan(1'000'000, 0);
  const auto t0 = std::chrono::steady_clock::now();
  apply_crease_normals(disk, radians(60));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 10.0);
  EXPECT_EQ(disk.positions.size(), 1'000'001u);  // flat: nothing split
  expect_near(disk.normals[disk.triangles[0][0]], {0, 0, 1});
}

TEST(CreaseNormals, AConeApexIsOneFanWithTheAxisAsItsNormal) {
  // Neighbouring faces meet at ~0.5 degrees, opposite ones at 90: joined through their
  // edges, the whole ring is one fan at the apex.
  TriangleMesh cone = fan(720, 1);
  apply_crease_normals(cone, radians(30));
  EXPECT_EQ(cone.positions.size(), 721u);
  expect_near(cone.normals[cone.triangles[0][0]], {0, 0, 1}, 1e-5f);
  // Cut the ring open with one sharp fold and the apex still is one fan (reached the long way).
  TriangleMesh open = fan(720, 1);
  open.triangles.pop_back();
  apply_crease_normals(open, radians(30));
  std::uint32_t apex_vertices = 0;
  for (std::size_t v = 0; v < open.positions.size(); ++v) apex_vertices += open.positions[v].z == 1;
  EXPECT_EQ(apex_vertices, 1u);
}

TEST(CreaseNormals, FacesThatOnlyTouchAtAVertexAreSeparateFans) {
  // A bow tie: two triangles sharing only their tip, turned 90 degrees from each other.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, 0, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  apply_crease_normals(m, radians(120));  // wide enough to smooth them, were they neighbours
  EXPECT_EQ(m.positions.size(), 6u);
  expect_near(m.normals[m.triangles[0][0]], normalize(cross(m.positions[m.triangles[0][1]] - m.positions[m.triangles[0][0]],
                                                           m.positions[m.triangles[0][2]] - m.positions[m.triangles[0][0]])));
}

TEST(CreaseNormals, UvsFollowTheirVertices) {
  TriangleMesh m = hinge(radians(90));
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.5f}};
  apply_crease_normals(m, radians(30));
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (m.positions[v].x == 1) {
      EXPECT_EQ(m.uvs[v].x, 1);
    }
}

TEST(FlatNormals, EveryTriangleGetsItsOwnVerticesAndNormal) {
  TriangleMesh m = make_uv_sphere({0, 0, 0}, 1, 8, 4);
  const std::size_t triangles = m.triangle_count();
  const float area = m.area();
  apply_flat_normals(m);
  EXPECT_EQ(m.triangle_count(), triangles);
  EXPECT_EQ(m.positions.size(), 3 * triangles);
  EXPECT_EQ(m.uvs.size(), 3 * triangles);
  EXPECT_NEAR(m.area(), area, 1e-5f);
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) expect_near(m.normals[m.triangles[f][c]], normalize(m.face_normal(f)));
}

// ---- From a scene file ----------------------------------------------------------------------

#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"

namespace {

Scene load_objects(const std::string& objects) {
  const std::string text = R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "objects": [)" + objects + "]}";
  return load_scene_json(text, "test.json", radiant::test::kSceneData);
}

std::string load_error(const std::string& objects) {
  try {
    load_objects(objects);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(CreaseNormalsJson, MeshObjectsTakeACreaseAngleAndFlatNormals) {
  const Scene s = load_objects(R"({"shape": "mesh", "file": "cube_quads.obj", "material": "m"},
      {"shape": "mesh", "file": "cube_quads.obj", "material": "m", "crease_angle": 90},
      {"shape": "mesh", "file": "cube_quads.obj", "material": "m", "crease_angle": 89.9},
      {"shape": "mesh", "file": "triangle_with_normals.obj", "material": "m", "flat_normals": true})");
  EXPECT_EQ(s.meshes[0].positions.size(), 24u);  // default 60 degrees: flat faces
  EXPECT_EQ(s.meshes[1].positions.size(), 8u);   // exactly the cube's 90 degrees: smooth
  EXPECT_EQ(s.meshes[2].positions.size(), 24u);
  for (const Vec3& n : s.meshes[3].normals) expect_near(n, {0, 0, 1});
}

TEST(CreaseNormalsJson, InlineTrianglesWithoutNormalsAreCreased) {
  const std::string hinge = R"("positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0.001]],
      "indices": [[0, 1, 2], [1, 0, 3]])";
  const Scene s = load_objects(R"({"shape": "triangles", "material": "m", )" + hinge + R"(},
      {"shape": "triangles", "material": "m", "crease_angle": 0, )" + hinge + "}");
  EXPECT_EQ(s.meshes[0].positions.size(), 4u);  // nearly flat: one smooth surface
  EXPECT_EQ(s.meshes[1].positions.size(), 6u);
}

TEST(CreaseNormalsJson, BadCreaseAnglesAreErrors) {
  EXPECT_NE(load_error(R"({"shape": "mesh", "file": "cube_quads.obj", "material": "m", "crease_angle": 181})")
                .find("/objects/0/crease_angle"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"shape": "triangles", "material": "m", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                          "indices": [[0, 1, 2]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1]], "crease_angle": 30})")
                .find("applies only when the normals are computed"),
            std::string::npos);
}
