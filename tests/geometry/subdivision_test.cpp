// Subdivision surfaces (subdivision.h): Catmull-Clark and Loop converge to smooth closed
// surfaces with the vertex counts the refinement rules predict, planes stay planes, boundaries
// and creases behave as the rules say (the "subdivide" JSON key: tests/import/json/).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "radiant/geometry/polygon_mesh.h"
#include "radiant/geometry/shapes.h"
#include "radiant/geometry/subdivision.h"
#include "support/mesh_checks.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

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
