// Tessellated shapes (shapes.h) and Bezier patches (bezier.h): closed-form area and volume
// as the resolution grows, orientation, watertightness of Newell's teapot, and the JSON keys.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "radiant/import/mesh/bezier_file.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "radiant/geometry/shapes.h"
#include "support/mesh_checks.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::volume;

namespace {

double rel_error(double got, double want) { return std::abs(got - want) / want; }

// Relative errors of area and volume against the closed forms at each resolution must fall
// monotonically and end below `final_tolerance`.
template <class Make>
void expect_convergence(Make make, double area, double vol, std::initializer_list<int> resolutions,
                        double final_tolerance) {
  double last_area = 1e9, last_volume = 1e9;
  for (int n : resolutions) {
    const TriangleMesh m = make(n);
    const double ea = rel_error(m.area(), area), ev = rel_error(volume(m), vol);
    EXPECT_LT(ea, last_area) << "resolution " << n;
    EXPECT_LT(ev, last_volume) << "resolution " << n;
    last_area = ea;
    last_volume = ev;
  }
  EXPECT_LT(last_area, final_tolerance);
  EXPECT_LT(last_volume, final_tolerance);
}

// Every vertex normal points to the outside half-space of each face it belongs to.
void expect_outward(const TriangleMesh& m) {
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c)
      ASSERT_GT(dot(m.face_normal(f), m.normals[m.triangles[f][c]]), 0) << m.name << " face " << f;
}

}  // namespace

TEST(Tessellation, UvSphereAreaAndVolumeConverge) {
  const float r = 1.5f;
  expect_convergence([&](int n) { return make_uv_sphere({0.3f, 0, 0}, r, n, n / 2); }, 4 * kPi * r * r,
                     4.0 / 3 * kPi * r * r * r, {8, 16, 64, 256}, 1e-3);
}

TEST(Tessellation, IcoSphereAreaAndVolumeConverge) {
  expect_convergence([](int n) { return make_ico_sphere({0, 0, 0}, 1, n); }, 4 * kPi, 4.0 / 3 * kPi,
                     {0, 1, 3, 5}, 1e-3);
}

TEST(Tessellation, CylinderAreaAndVolumeConverge) {
  const float r = 0.5f, h = 2;
  expect_convergence([&](int n) { return make_cylinder({0, 1, 0}, r, h, n); },
                     2 * kPi * r * h + 2 * kPi * r * r, kPi * r * r * h, {8, 32, 128, 512}, 1e-4);
  expect_outward(make_cylinder({0, 0, 0}, r, h, 16));
  EXPECT_EQ(make_cylinder({0, 0, 0}, r, h, 16).triangle_count(), 64u);
  EXPECT_EQ(make_cylinder({0, 0, 0}, r, h, 16, false).triangle_count(), 32u);
}

TEST(Tessellation, ConeAreaAndVolumeConverge) {
  const float r = 1, h = 2;
  const double slant = std::sqrt(r * r + h * h);
  expect_convergence([&](int n) { return make_cone({0, 0, 0}, r, h, n); }, kPi * r * slant + kPi * r * r,
                     kPi * r * r * h / 3, {8, 32, 128, 512}, 1e-4);
  expect_outward(make_cone({0, 0, 0}, r, h, 16));
}

TEST(Tessellation, TorusAreaAndVolumeConverge) {
  const float major = 2, minor = 0.5f;
  expect_convergence([&](int n) { return make_torus({0, 0, 0}, major, minor, n, n / 2); },
                     4 * kPi * kPi * major * minor, 2 * kPi * kPi * major * minor * minor,
                     {8, 32, 128, 512}, 1e-3);
  expect_outward(make_torus({0, 0, 0}, major, minor, 12, 6));
}

TEST(Tessellation, DiskAndAnnulusFaceTheirNormal) {
  const TriangleMesh disk = make_disk({1, 2, 3}, {0, 1, 0}, 2, 0, 256);
  EXPECT_NEAR(disk.area(), kPi * 4, 1e-3 * kPi * 4);
  for (std::size_t f = 0; f < disk.triangle_count(); ++f) EXPECT_GT(disk.face_normal(f).y, 0);
  for (const Vec3& p : disk.positions) EXPECT_FLOAT_EQ(p.y, 2);
  const TriangleMesh ring = make_disk(1, 0.5f, 512);
  EXPECT_NEAR(ring.area(), kPi * 0.75, 1e-4);
  for (std::size_t f = 0; f < ring.triangle_count(); ++f) EXPECT_GT(ring.face_normal(f).z, 0);
}

TEST(Tessellation, BadParametersThrow) {
  EXPECT_THROW(make_cylinder({0, 0, 0}, 1, 1, 2), std::invalid_argument);
  EXPECT_THROW(make_torus({0, 0, 0}, 1, 1, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_disk(1, 1, 8), std::invalid_argument);
}

// ---- Bezier patches -----------------------------------------------------------------------

namespace {

// Two bicubic patches sharing the edge x = 1, the second listed with its rows reversed, so the
// shared edge runs the opposite way in it. The shared edge is bent; the second patch bulges.
const char* kTwoPatches = R"(2
1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16
28,27,26,25,24,23,22,21,20,19,18,17,16,15,14,13
28
0,0,0
0,0.333,0
0,0.667,0
0,1,0
0.333,0,0
0.333,0.333,0
0.333,0.667,0
0.333,1,0
0.667,0,0
0.667,0.333,0
0.667,0.667,0
0.667,1,0
1,0,0
1,0.3,0.1
1,0.7,-0.1
1,1,0
1.333,0,0
1.333,0.333,0.5
1.333,0.667,0.5
1.333,1,0
1.667,0,0
1.667,0.333,0.5
1.667,0.667,0.5
1.667,1,0
2,0,0
2,0.333,0
2,0.667,0
2,1,0
)";

const std::string kTeapot =
    std::string(RADIANT_THIRD_PARTY_DATA) + "/meshes/common-3d-test-models/newell-teaset/teapot";

// Whether every position of `a` on the segment of shared control points has a position of `b`
// within tol, over the points of the tessellation that lie at a patch's edge.
std::size_t count_unmatched(const std::vector<Vec3>& edge_points_a, const std::vector<Vec3>& all_b, float tol) {
  std::size_t unmatched = 0;
  for (const Vec3& p : edge_points_a) {
    bool found = false;
    for (const Vec3& q : all_b) found = found || length(p - q) <= tol;
    if (!found) ++unmatched;
  }
  return unmatched;
}

}  // namespace

TEST(Bezier, ParsesThePatchFormat) {
  const BezierPatches p = parse_bezier_patches(kTwoPatches, "two.bpt");
  ASSERT_EQ(p.patches.size(), 2u);
  ASSERT_EQ(p.points.size(), 28u);
  EXPECT_EQ(p.patches[1][0], 27u);  // 1-based in the file
  EXPECT_FLOAT_EQ(p.points[13].y, 0.3f);
}

TEST(Bezier, MalformedFilesNameTheLine) {
  auto message = [](const std::string& text) {
    try {
      parse_bezier_patches(text, "bad.bpt");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("1\n1,2,3\n").find("bad.bpt:2"), std::string::npos) << message("1\n1,2,3\n");
  EXPECT_NE(message("x\n").find("bad.bpt:1"), std::string::npos);
  EXPECT_NE(message("1\n1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,99\n1\n0,0,0\n").find("exceeds"), std::string::npos);
  EXPECT_NE(message("1\n1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n1\n0,nan,0\n").find("bad.bpt:4"), std::string::npos);
  EXPECT_NE(message("1\n1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n2\n0,0,0\n").find("end of file"), std::string::npos);
  EXPECT_THROW(load_bezier_file("/no/such/teapot"), SceneError);
  EXPECT_THROW(load_bezier_file("/dev/zero"), SceneError);  // would be read for ever
}

TEST(Bezier, FlatPatchIsExactAndSharedEdgesCoincideBitForBit) {
  const BezierPatches p = parse_bezier_patches(kTwoPatches, "two.bpt");
  for (int n : {1, 3, 8}) {
    const TriangleMesh m = tessellate_bezier(p, n);
    EXPECT_EQ(m.triangle_count(), std::size_t(4 * n * n));
    // The first patch's corners are its control net's; its edge x = 1 is the shared one.
    const std::size_t per_patch = std::size_t((n + 1) * (n + 1));
    EXPECT_EQ(m.positions[0].x, 0);
    EXPECT_EQ(m.positions[per_patch - 1].x, 1);
    EXPECT_EQ(m.positions[per_patch - 1].y, 1);
    std::vector<Vec3> edge_a, all_b(m.positions.begin() + long(per_patch), m.positions.end());
    for (std::size_t v = 0; v < per_patch; ++v)
      if (std::abs(m.positions[v].x - 1) < 1e-6f) edge_a.push_back(m.positions[v]);
    ASSERT_EQ(edge_a.size(), std::size_t(n + 1));
    EXPECT_EQ(count_unmatched(edge_a, all_b, 0), 0u) << "resolution " << n;
  }
}

TEST(Bezier, NewellTeapotIsWatertightWherePatchesMeet) {
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_regular_file(kTeapot, ec)) << "missing test data: " << kTeapot;
  const BezierPatches p = load_bezier_file(kTeapot);
  ASSERT_EQ(p.patches.size(), 32u);
  ASSERT_EQ(p.points.size(), 306u);
  // Patch edges as their four control-point indices, in a canonical direction.
  using Edge = std::array<std::uint32_t, 4>;
  auto edges_of = [](const std::array<std::uint32_t, 16>& q) {
    std::array<Edge, 4> e = {Edge{q[0], q[1], q[2], q[3]}, Edge{q[12], q[13], q[14], q[15]},
                             Edge{q[0], q[4], q[8], q[12]}, Edge{q[3], q[7], q[11], q[15]}};
    for (Edge& x : e)
      if (Edge{x[3], x[2], x[1], x[0]} < x) x = {x[3], x[2], x[1], x[0]};
    return e;
  };
  std::map<Edge, std::vector<std::size_t>> patches_on;
  for (std::size_t i = 0; i < p.patches.size(); ++i)
    for (const Edge& e : edges_of(p.patches[i])) patches_on[e].push_back(i);
  std::size_t shared = 0;
  for (const auto& [e, on] : patches_on) shared += on.size() >= 2;
  EXPECT_GE(shared, 40u);  // the teapot's patches do meet along many edges

  const float size = 3.5f;  // the teapot is about 6 x 3 x 3
  for (int n : {2, 7, 16}) {
    const TriangleMesh m = tessellate_bezier(p, n);
    const std::size_t per_patch = std::size_t((n + 1) * (n + 1));
    auto patch_points = [&](std::size_t i) {
      return std::vector<Vec3>(m.positions.begin() + long(i * per_patch), m.positions.begin() + long((i + 1) * per_patch));
    };
    ASSERT_EQ(m.positions.size(), per_patch * p.patches.size());
    std::size_t unmatched = 0;
    for (const auto& [e, on] : patches_on) {
      if (on.size() < 2) continue;
      // The points of patch on[0] that lie on the curve of this edge: those whose nearest
      // control polygon is the edge are found as the points matching patch on[1] within a
      // generous tolerance; each such point must match within a tight one.
      const std::vector<Vec3> a = patch_points(on[0]), b = patch_points(on[1]);
      std::vector<Vec3> near_edge;
      for (const Vec3& q : a) {
        float best = 1e30f;
        for (const Vec3& r : b) best = std::min(best, length(q - r));
        if (best < 0.05f * size / float(n)) near_edge.push_back(q);
      }
      EXPECT_GE(near_edge.size(), std::size_t(n + 1)) << "resolution " << n;
      unmatched += count_unmatched(near_edge, b, 1e-6f * size);
    }
    EXPECT_EQ(unmatched, 0u) << "resolution " << n;
    // Surface normals are unit and the tessellation drops the collapsed triangles at the
    // lid's and the bottom's centres.
    for (const Vec3& nrm : m.normals) ASSERT_NEAR(length(nrm), 1, 1e-4f);
    EXPECT_LT(m.triangle_count(), std::size_t(2 * n * n) * p.patches.size());
    // Wound outward (du x dv points out of the pot): the enclosed volume comes out positive.
    EXPECT_GT(volume(m), 0);
    EXPECT_LT(volume(tessellate_bezier(p, n, true)), 0);
  }
}

TEST(Bezier, TeapotAreaConvergesWithResolution) {
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_regular_file(kTeapot, ec)) << "missing test data: " << kTeapot;
  const BezierPatches p = load_bezier_file(kTeapot);
  const double reference = tessellate_bezier(p, 128).area();
  double last = 1e9;
  for (int n : {2, 4, 8, 16, 32}) {
    const double e = rel_error(tessellate_bezier(p, n).area(), reference);
    EXPECT_LT(e, last) << n;
    last = e;
  }
  EXPECT_LT(last, 1e-3);
}

// ---- From a scene file --------------------------------------------------------------------

namespace {
Scene load_objects(const std::string& objects, const std::string& base_dir = "") {
  const std::string text = R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "objects": [)" + objects + "]}";
  return load_scene_json(text, "test.json", base_dir);
}
}  // namespace

TEST(TessellationJson, EveryShapeLoadsWithItsKeys) {
  radiant::test::TempDir dir;
  dir.write("two.bpt", kTwoPatches);
  const Scene s = load_objects(R"(
      {"shape": "cylinder", "material": "m", "radius": 0.5, "height": 3, "resolution": 24, "caps": false},
      {"shape": "cone", "material": "m", "center": [0, 1, 0], "radius": 2, "height": 1, "resolution": 10},
      {"shape": "disk", "material": "m", "radius": 2, "inner_radius": 1, "normal": [0, 1, 0], "resolution": 12},
      {"shape": "torus", "material": "m", "major_radius": 3, "minor_radius": 1, "resolution": 16},
      {"shape": "bezier", "material": "m", "file": "two.bpt", "resolution": 4})",
                              dir.path());
  ASSERT_EQ(s.meshes.size(), 5u);
  EXPECT_EQ(s.meshes[0].triangle_count(), 48u);
  EXPECT_EQ(s.meshes[1].triangle_count(), 20u);
  EXPECT_EQ(s.meshes[2].triangle_count(), 24u);
  EXPECT_EQ(s.meshes[3].triangle_count(), 2u * 16 * 8);
  EXPECT_EQ(s.meshes[4].triangle_count(), 2u * 2 * 16);
  EXPECT_EQ(s.meshes[4].name, "two");
  for (const TriangleMesh& m : s.meshes) {
    ASSERT_EQ(m.normals.size(), m.positions.size()) << m.name;
    EXPECT_EQ(m.face_material.size(), m.triangle_count()) << m.name;
  }
}

TEST(TessellationJson, BadValuesNameTheKey) {
  auto error = [](const std::string& object) {
    try {
      load_objects(object);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"shape": "torus", "material": "m", "minor_radius": 2})").find("/objects/0/minor_radius"),
            std::string::npos);
  EXPECT_NE(error(R"({"shape": "disk", "material": "m", "inner_radius": 1})").find("/objects/0/inner_radius"),
            std::string::npos);
  EXPECT_NE(error(R"({"shape": "cylinder", "material": "m", "resolution": 2})").find("/objects/0/resolution"),
            std::string::npos);
  EXPECT_NE(error(R"({"shape": "bezier", "material": "m", "file": "/no/such.bpt"})").find("/objects/0/file"),
            std::string::npos);
  EXPECT_NE(error(R"({"shape": "cone", "material": "m", "apex": 1})").find("unknown key"), std::string::npos);
}
