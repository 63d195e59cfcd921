// angle_weighted_normals (geometry/mesh.h): the vertex normals used wherever a file or a scene
// gives none.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/geometry/mesh.h"

using namespace radiant;

namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// How the x = 1 face of the corner is cut into triangles.
enum class Split { kDiagonalAwayFromCorner, kFanFromCentre };

// The three faces of the unit cube that meet at the corner (1,1,1), vertex 0, all facing
// outward. The x = 1 face gives vertex 0 one triangle (a 90 degree corner) when cut along the
// other diagonal, or two (45 degrees each) when fanned from its centre into four.
void corner_faces(Split split, std::vector<Vec3>& p, Triangles& t) {
  p = {{1, 1, 1}, {1, 0, 1}, {1, 0, 0}, {1, 1, 0},  // x = 1 face, 0..3
       {0, 1, 1}, {0, 1, 0},                        // y = 1 face adds 4, 5
       {0, 0, 1}};                                  // z = 1 face adds 6
  t.clear();
  if (split == Split::kFanFromCentre) {
    p.push_back({1, 0.5f, 0.5f});  // 7: the face centre
    t.insert(t.end(), {{7, 0, 1}, {7, 1, 2}, {7, 2, 3}, {7, 3, 0}});
  } else {
    t.insert(t.end(), {{0, 1, 3}, {1, 2, 3}});
  }
  t.insert(t.end(), {{0, 3, 5}, {0, 5, 4}});  // y = 1
  t.insert(t.end(), {{0, 4, 6}, {0, 6, 1}});  // z = 1
}

// What angle weighting replaces: the plain mean of the unit normals of the triangles at v.
Vec3 unweighted_normal(const std::vector<Vec3>& p, const Triangles& t, std::uint32_t v) {
  Vec3 sum;
  for (const auto& tri : t)
    if (tri[0] == v || tri[1] == v || tri[2] == v)
      sum += normalize(cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]));
  return normalize(sum);
}

}  // namespace

TEST(AngleWeightedNormals, CubeCornerIsTheDiagonalHoweverFacesAreSplit) {
  const float k = 1 / std::sqrt(3.0f);
  for (Split split : {Split::kDiagonalAwayFromCorner, Split::kFanFromCentre}) {
    std::vector<Vec3> p;
    Triangles t;
    corner_faces(split, p, t);
    for (const auto& tri : t)  // the fixture itself: every triangle faces away from the cube
      EXPECT_GT(dot(cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]), Vec3(1, 1, 1)), 0);
    const Vec3 n = angle_weighted_normals(p, t)[0];
    EXPECT_NEAR(n.x, k, 1e-6);
    EXPECT_NEAR(n.y, k, 1e-6);
    EXPECT_NEAR(n.z, k, 1e-6);
  }
}

TEST(AngleWeightedNormals, UnweightedAveragingWouldDependOnTheSplit) {
  // Why angle weighting: counting triangles tilts the normal towards the face cut into more
  // triangles at that vertex. This guards the fixture of the test above: it does tell them apart.
  std::vector<Vec3> p;
  Triangles t;
  corner_faces(Split::kDiagonalAwayFromCorner, p, t);
  const Vec3 one = unweighted_normal(p, t, 0);
  corner_faces(Split::kFanFromCentre, p, t);
  const Vec3 two = unweighted_normal(p, t, 0);
  EXPECT_GT(length(one - two), 0.05f);
}

TEST(AngleWeightedNormals, FlatFanGivesThePlaneNormalAndUnitLength) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.3f, 1, 0}, {-1, 0.2f, 0}, {0, -1, 0}};
  const Triangles t = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  for (const Vec3& n : angle_weighted_normals(p, t)) {
    EXPECT_NEAR(n.z, 1, 1e-6);
    EXPECT_NEAR(length(n), 1, 1e-6);
  }
}

TEST(RemoveDegenerateTriangles, DropsRepeatedAndCollinearAndKeepsMaterials) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}, {2, 1, 0}};
  m.face_material = {5, 6, 7, 8};
  EXPECT_EQ(remove_degenerate_triangles(m), 2u);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.face_material, (std::vector<std::uint32_t>{5, 8}));
}
