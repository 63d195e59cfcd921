// Subdivision surfaces (subdivision.h): Catmull-Clark and Loop converge to smooth closed
// surfaces with the vertex counts the refinement rules predict, planes stay planes, boundaries
// and creases behave as the rules say, and the "subdivide" JSON key is checked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <unistd.h>

#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "radiant/geometry/shapes.h"
#include "radiant/geometry/polygon_mesh.h"
#include "radiant/geometry/subdivision.h"
#include "support/scene_test_helpers.h"

using namespace radiant;

namespace {

SubdivisionOptions options(SubdivisionScheme scheme, int levels, bool limit = true) {
  SubdivisionOptions o;
  o.scheme = scheme;
  o.levels = levels;
  o.limit_positions = limit;
  return o;
}

constexpr auto kCatmark = SubdivisionScheme::catmull_clark;
constexpr auto kLoop = SubdivisionScheme::loop;

// Volume enclosed by a closed, outward-wound mesh (divergence theorem).
double volume(const TriangleMesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    v += double(dot(m.vertex(f, 0), cross(m.vertex(f, 1), m.vertex(f, 2)))) / 6;
  return v;
}

double angle(Vec3 a, Vec3 b) { return std::atan2(double(length(cross(a, b))), double(dot(a, b))); }

// Undirected edges of the triangles, by position (crease splits give one position two indices),
// each with the triangles on it.
std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges_of(const TriangleMesh& m) {
  const PolygonMesh welded = polygons_from_triangles(m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < welded.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = welded.indices[3 * f + k], b = welded.indices[3 * f + (k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  return edges;
}

std::size_t distinct_positions(const TriangleMesh& m) { return polygons_from_triangles(m).positions.size(); }

// The largest angle between the normals of two triangles sharing an edge.
double max_dihedral_change(const TriangleMesh& m) {
  double worst = 0;
  for (const auto& [edge, faces] : edges_of(m))
    if (faces.size() == 2) worst = std::max(worst, angle(m.face_normal(faces[0]), m.face_normal(faces[1])));
  return worst;
}

// Every edge has exactly two triangles, and V - E + F = 2.
void expect_closed_sphere(const TriangleMesh& m) {
  const auto edges = edges_of(m);
  for (const auto& [edge, faces] : edges) ASSERT_EQ(faces.size(), 2u) << edge.first << "-" << edge.second;
  EXPECT_EQ(int(distinct_positions(m)) - int(edges.size()) + int(m.triangle_count()), 2);
}

// Every vertex normal is unit and on the front side of each triangle using it.
void expect_outward_unit_normals(const TriangleMesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3& n : m.normals) ASSERT_NEAR(length(n), 1, 1e-5f);
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) ASSERT_GT(dot(m.face_normal(f), m.normals[m.triangles[f][c]]), 0) << "face " << f;
}

PolygonMesh grid(int n, float z) {  // n x n quads over [0, 1]^2 at height z, facing +z
  PolygonMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({float(i) / float(n), float(j) / float(n), z});
  const auto row = std::uint32_t(n + 1);
  for (std::uint32_t j = 0; j < std::uint32_t(n); ++j)
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
      const std::uint32_t a = j * row + i;
      m.indices.insert(m.indices.end(), {a, a + 1, a + 1 + row, a + row});
      m.face_sizes.push_back(4);
    }
  return m;
}

bool has_position(const TriangleMesh& m, Vec3 p, float tol = 0) {
  return std::any_of(m.positions.begin(), m.positions.end(), [&](Vec3 q) { return length(q - p) <= tol; });
}

}  // namespace

TEST(Subdivision, CatmullClarkVertexCountsFollowTheRefinementRecursion) {
  // Each level adds a vertex per edge and per face: V' = V + E + F, E' = 2E + 4F, F' = 4F for
  // quads. The Euler formula V - E + F = 2 of the closed cube gives E from V and F.
  long v = 8, f = 6, e = v + f - 2;
  for (int level = 0; level <= 4; ++level) {
    const TriangleMesh m = subdivide(make_polygon_box({-1, -1, -1}, {1, 1, 1}), options(kCatmark, level));
    EXPECT_EQ(long(m.positions.size()), v) << "level " << level;
    EXPECT_EQ(long(m.triangle_count()), 2 * f) << "level " << level;
    expect_closed_sphere(m);
    expect_outward_unit_normals(m);
    const long v2 = v + e + f, e2 = 2 * e + 4 * f, f2 = 4 * f;
    v = v2, e = e2, f = f2;
  }
}

TEST(Subdivision, CatmullClarkCubeAreaAndVolumeConverge) {
  // Both the limit points and the refined points approach the one limit surface: successive
  // changes shrink geometrically (by about 4 per level for the O(h^2) refined polyhedra) and
  // the two sequences close in on each other.
  const PolygonMesh cube = make_polygon_box({-1, -1, -1}, {1, 1, 1});
  for (const bool limit : {false, true}) {
    double last_area = 0, last_volume = 0, last_da = 0, last_dv = 0;
    for (int level = 1; level <= 6; ++level) {
      const TriangleMesh m = subdivide(cube, options(kCatmark, level, limit));
      const double a = m.area(), vol = volume(m);
      EXPECT_LT(a, 24);   // strictly inside the cube's faces ...
      EXPECT_LT(vol, 8);  // ... and its volume
      if (level >= 2) {
        const double da = std::abs(a - last_area), dv = std::abs(vol - last_volume);
        if (level >= 3) {
          EXPECT_LT(da, 0.4 * last_da) << "limit " << limit << " level " << level;
          EXPECT_LT(dv, 0.4 * last_dv) << "limit " << limit << " level " << level;
        }
        last_da = da, last_dv = dv;
      }
      last_area = a, last_volume = vol;
    }
    EXPECT_LT(last_da, 2e-3 * last_area);
  }
  const TriangleMesh refined = subdivide(cube, options(kCatmark, 6, false));
  const TriangleMesh limit = subdivide(cube, options(kCatmark, 6, true));
  EXPECT_NEAR(refined.area(), limit.area(), 2e-3 * limit.area());
  EXPECT_NEAR(volume(refined), volume(limit), 3e-3 * volume(limit));
}

TEST(Subdivision, CatmullClarkCubeNormalChangeHalvesPerLevel) {
  // Adjacent faces of a smooth surface sampled at spacing h differ in normal by O(h): halving h
  // per level roughly halves the largest change. The cube itself has 90 degrees.
  const PolygonMesh cube = make_polygon_box({-1, -1, -1}, {1, 1, 1});
  double last = kPi / 2;
  for (int level = 1; level <= 6; ++level) {
    const double change = max_dihedral_change(subdivide(cube, options(kCatmark, level)));
    EXPECT_LT(change, last * (level == 1 ? 0.75 : 0.6)) << "level " << level;
    if (level >= 3) {
      EXPECT_GT(change, last * 0.4) << "level " << level;
    }
    last = change;
  }
  EXPECT_LT(last, radians(3));
}

TEST(Subdivision, LimitNormalsMatchTheFacesAroundThem) {
  // The exact limit normal and the average of the neighbouring flat faces' normals agree ever
  // better as the faces shrink.
  double last = 1;
  for (int level = 2; level <= 5; ++level) {
    const TriangleMesh m = subdivide(make_polygon_box({-1, -1, -1}, {1, 1, 1}), options(kCatmark, level));
    const std::vector<Vec3> averaged = angle_weighted_normals(m.positions, m.triangles);
    double worst = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) worst = std::max(worst, angle(m.normals[v], averaged[v]));
    EXPECT_LT(worst, last * 0.7) << "level " << level;
    last = worst;
  }
  EXPECT_LT(last, radians(1));
}

TEST(Subdivision, LoopIcosahedronConvergesToASmoothClosedSurface) {
  // Loop: V' = V + E, E' = 2E + 3F, F' = 4F.
  const PolygonMesh ico = polygons_from_triangles(make_ico_sphere({0, 0, 0}, 1, 0));
  ASSERT_EQ(ico.positions.size(), 12u);
  long v = 12, e = 30, f = 20;
  double last_change = kPi, last_area = 0, last_da = 0;
  for (int level = 0; level <= 5; ++level) {
    const TriangleMesh m = subdivide(ico, options(kLoop, level));
    EXPECT_EQ(long(m.positions.size()), v);
    EXPECT_EQ(long(m.triangle_count()), f);
    expect_closed_sphere(m);
    expect_outward_unit_normals(m);
    const double change = max_dihedral_change(m);
    EXPECT_LT(change, last_change * (level <= 1 ? 0.8 : 0.6)) << "level " << level;
    const double a = m.area();
    if (level >= 1) {
      if (level >= 2) {
        EXPECT_LT(std::abs(a - last_area), 0.4 * last_da) << "level " << level;
      }
      last_da = std::abs(a - last_area);
    }
    last_area = a, last_change = change;
    const long v2 = v + e, e2 = 2 * e + 3 * f, f2 = 4 * f;
    v = v2, e = e2, f = f2;
  }
  EXPECT_LT(last_change, radians(3));
}

TEST(Subdivision, CatmullClarkOnTrianglesMakesQuads) {
  // The first level turns each n-gon into n quads: V + E + F vertices, 3F quads.
  const PolygonMesh ico = polygons_from_triangles(make_ico_sphere({0, 0, 0}, 1, 0));
  const TriangleMesh m = subdivide(ico, options(kCatmark, 1));
  EXPECT_EQ(m.positions.size(), 12u + 30u + 20u);
  EXPECT_EQ(m.triangle_count(), 2u * 3u * 20u);
  expect_closed_sphere(m);
  expect_outward_unit_normals(m);
}

TEST(Subdivision, LoopTriangulatesQuadsFirst) {
  const TriangleMesh m = subdivide(make_polygon_box({0, 0, 0}, {1, 1, 1}), options(kLoop, 2));
  EXPECT_EQ(m.triangle_count(), 12u * 16u);
  expect_closed_sphere(m);
  expect_outward_unit_normals(m);
}

TEST(Subdivision, LevelZeroIsTheInput) {
  const PolygonMesh cube = make_polygon_box({-1, -2, -3}, {1, 2, 3});
  const TriangleMesh m = subdivide(cube, options(kCatmark, 0, false));
  ASSERT_EQ(m.positions, cube.positions);
  ASSERT_EQ(m.triangle_count(), 12u);
  // Each face's two triangles cover exactly its four corners.
  for (std::size_t f = 0; f < 6; ++f) {
    std::set<std::uint32_t> corners(cube.indices.begin() + long(4 * f), cube.indices.begin() + long(4 * f + 4));
    std::set<std::uint32_t> used;
    for (int t = 0; t < 2; ++t) used.insert(m.triangles[2 * f + t].begin(), m.triangles[2 * f + t].end());
    EXPECT_EQ(used, corners) << "face " << f;
  }
  EXPECT_NEAR(m.area(), 2 * (2 * 4 + 2 * 6 + 4 * 6), 1e-4);
}

TEST(Subdivision, PlanarGridStaysPlanar) {
  PolygonMesh g = grid(3, 0.25f);
  // Move the inner vertices about within the plane: the surface must still stay in it.
  for (Vec3& p : g.positions)
    if (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1) p += Vec3(0.07f * p.y, -0.05f * p.x, 0);
  for (const auto scheme : {kCatmark, kLoop})
    for (const bool limit : {false, true}) {
      const TriangleMesh m = subdivide(g, options(scheme, 3, limit));
      for (const Vec3& p : m.positions) ASSERT_EQ(p.z, 0.25f);
      for (const Vec3& n : m.normals) test::expect_near(n, {0, 0, 1}, 1e-6f);
    }
}

TEST(Subdivision, FlatQuadWithBoundaryKeepsItsCorners) {
  // Edge-and-corner boundaries pin the corners and make the straight edges B-spline curves of
  // straight control polygons: the unit square stays the unit square.
  PolygonMesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.indices = {0, 1, 2, 3};
  quad.face_sizes = {4};
  for (const bool limit : {false, true})
    for (int level = 1; level <= 4; ++level) {
      const TriangleMesh m = subdivide(quad, options(kCatmark, level, limit));
      for (const Vec3& corner : quad.positions) EXPECT_TRUE(has_position(m, corner)) << level;
      EXPECT_NEAR(m.area(), 1, 1e-6);
      EXPECT_EQ(m.positions.size(), std::size_t((1 << level) + 1) * std::size_t((1 << level) + 1));
    }
}

TEST(Subdivision, EdgeOnlyBoundaryRoundsCornersToTheBSplineLimit) {
  // Under edge-only boundaries a corner follows the boundary curve's crease rule, whose limit is
  // (previous + 4 corner + next) / 6 along the boundary.
  const PolygonMesh g = grid(2, 0);
  SubdivisionOptions o = options(kCatmark, 2, true);
  o.boundary = SubdivisionBoundary::edge_only;
  const TriangleMesh m = subdivide(g, o);
  const Vec3 expected = (Vec3(0.5f, 0, 0) + Vec3(0, 0, 0) * 4 + Vec3(0, 0.5f, 0)) / 6;
  EXPECT_TRUE(has_position(m, expected, 1e-6f));
  EXPECT_FALSE(has_position(m, {0, 0, 0}, 1e-3f));
  o.boundary = SubdivisionBoundary::edge_and_corner;
  EXPECT_TRUE(has_position(subdivide(g, o), {0, 0, 0}));
}

TEST(Subdivision, CreaseAngleBelowTheCubesKeepsTheCube) {
  // All twelve edges meet at 90 degrees: a crease angle below that makes them infinitely sharp,
  // and sharp edges and corners keep the cube exactly, with the faces' own normals.
  const PolygonMesh cube = make_polygon_box({-1, -1, -1}, {1, 1, 1});
  for (const auto scheme : {kCatmark, kLoop}) {
    SubdivisionOptions o = options(scheme, 3);
    o.crease_angle = radians(89);
    const TriangleMesh m = subdivide(cube, o);
    EXPECT_NEAR(m.area(), 24, 1e-4);
    EXPECT_NEAR(volume(m), 8, 1e-4);
    expect_outward_unit_normals(m);
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      const Vec3 face = normalize(m.face_normal(f));
      for (int c = 0; c < 3; ++c) test::expect_near(m.normals[m.triangles[f][c]], face, 1e-5f);
    }
    // A cube edge's vertices are split in two, a corner's in three.
    const std::size_t per_edge = scheme == kCatmark ? 7 : 7, per_face = scheme == kCatmark ? 49 : 49;
    EXPECT_EQ(m.positions.size(), 8 * 3 + 12 * per_edge * 2 + 6 * per_face);
    // Just above 90 degrees nothing is sharp: the cube rounds off.
    o.crease_angle = radians(91);
    const TriangleMesh round = subdivide(cube, o);
    EXPECT_LT(round.area(), 23);
    EXPECT_EQ(distinct_positions(round), round.positions.size());
  }
}

TEST(Subdivision, RefusesBadInput) {
  const PolygonMesh cube = make_polygon_box({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(subdivide(cube, options(kCatmark, 9)), std::invalid_argument);
  EXPECT_THROW(subdivide(cube, options(kCatmark, -1)), std::invalid_argument);
  PolygonMesh fin = cube;  // a seventh face on the edge 0-1 makes it non-manifold
  fin.positions.push_back({0.5f, -1, 0});
  fin.indices.insert(fin.indices.end(), {0, 1, 8});
  fin.face_sizes.push_back(3);
  try {
    subdivide(fin, options(kCatmark, 1));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold"), std::string::npos) << e.what();
  }
  PolygonMesh flipped = cube;  // one face wound the other way
  std::reverse(flipped.indices.begin(), flipped.indices.begin() + 4);
  try {
    subdivide(flipped, options(kCatmark, 1));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("windings disagree"), std::string::npos) << e.what();
  }
  PolygonMesh repeated = cube;
  repeated.indices[1] = repeated.indices[0];
  EXPECT_THROW(subdivide(repeated, options(kCatmark, 1)), std::invalid_argument);
  // Level 8 makes 6 * 4^8 quads from the cube (24 after the first level, then 4 times as many
  // per level); Loop first splits each quad in two.
  EXPECT_EQ(subdivided_face_count(cube, kCatmark, 8), 6u * 65536u);
  EXPECT_EQ(subdivided_face_count(cube, kLoop, 8), 12u * 65536u);
}

TEST(Subdivision, TwoFansTouchingAtAVertexKeepTheirOwnNormals) {
  // A non-manifold vertex (two squares meeting at one corner, one tilted up) is refined as a
  // corner of both; each fan gets its own vertex there with its own normal.
  PolygonMesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 1}, {0, -1, 1}};
  bowtie.indices = {0, 1, 2, 3, 0, 4, 5, 6};
  bowtie.face_sizes = {4, 4};
  const TriangleMesh m = subdivide(bowtie, options(kCatmark, 2, false));
  std::vector<Vec3> at_origin;
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (m.positions[v] == Vec3(0, 0, 0)) at_origin.push_back(m.normals[v]);
  ASSERT_EQ(at_origin.size(), 2u);
  // The flat square's side is exactly +z; the tilted one's is its own plane's normal.
  const Vec3 tilted = normalize(cross(Vec3(-1, 0, 0), Vec3(0, -1, 1)));
  const bool flat_first = std::abs(at_origin[0].z - 1) < 1e-6f;
  test::expect_near(at_origin[flat_first ? 0 : 1], {0, 0, 1}, 1e-6f);
  test::expect_near(at_origin[flat_first ? 1 : 0], tilted, 1e-5f);
}

// ---------------------------------------------------------------- JSON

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

TEST(Subdivision, SemiSharpCreasesFollowTheSharpRuleForTheirSharpness) {
  // An edge of sharpness s uses the sharp rule for s levels: with integer s >= the level, the
  // refined points equal those of an infinitely sharp edge; with less, they do not. The limit
  // point at the edge's middle approaches the cube's edge as s grows, and s = 0 is no crease.
  const PolygonMesh cube = make_polygon_box({-1, -1, -1}, {1, 1, 1});
  auto creased = [&](float s, int levels, bool limit) {
    PolygonMesh c = cube;
    c.creases = {{6, 7, s}};  // the edge y = z = 1
    return subdivide(c, options(kCatmark, levels, limit));
  };
  // (An infinitely sharp edge also splits its vertices for the normals: compare point sets.)
  auto points = [](const TriangleMesh& m) {
    std::set<std::tuple<float, float, float>> out;
    for (const Vec3& p : m.positions) out.insert({p.x, p.y, p.z});
    return out;
  };
  EXPECT_EQ(points(creased(2, 2, false)), points(creased(kInfiniteSharpness, 2, false)));
  EXPECT_NE(points(creased(1, 2, false)), points(creased(kInfiniteSharpness, 2, false)));
  EXPECT_EQ(creased(0, 3, true).positions, subdivide(cube, options(kCatmark, 3)).positions);
  double last = 1e9;
  for (const float s : {0.0f, 0.5f, 1.0f, 2.0f, 3.0f, kInfiniteSharpness}) {
    const TriangleMesh m = creased(s, 4, true);
    // The vertex nearest the middle of the edge, (0, 1, 1): its distance from that edge line.
    double nearest = 1e9;
    for (const Vec3& p : m.positions)
      if (std::abs(p.x) < 1e-6f && p.y > 0 && p.z > 0) nearest = std::min(nearest, double(length(Vec3(0, 1, 1) - p)));
    EXPECT_LT(nearest, last) << "sharpness " << s;
    last = nearest;
  }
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
    for (int c = 0; c < 4; ++c) obj += " " + std::to_string(box.indices[4 * f + std::size_t(c)] + 1);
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
