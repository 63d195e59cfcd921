// Which faces and vertices a visibility buffer shows: every id maps to its mesh and face, and
// a vertex is seen exactly when a face around it is.

#include "radiant/render/raster/seen_elements.h"

#include <gtest/gtest.h>

#include <set>

#include "radiant/geometry/shapes.h"

using namespace radiant;

TEST(SeenElements, EachIdMarksItsMeshesFaceAndThatFacesVertices) {
  // Three quads of two triangles each: ids 0-1, 2-3, 4-5.
  std::vector<TriangleMesh> meshes;
  for (int m = 0; m < 3; ++m) meshes.push_back(make_quad(Vec3(float(m), 0, 0), {1, 1}, {0, 1, 0}));
  const std::vector<std::uint32_t> first_ids = {0, 2, 4};
  raster::VisibilityBuffer vis(7, 3);
  // Row 0 shows mesh 0's face 1 and mesh 2's face 0, in runs and alone; row 1 mesh 0's face 1
  // again; row 2 nothing. Mesh 1 is hidden.
  const std::uint32_t rows[3][7] = {{1, 1, 4, raster::kNoPrimitive, 4, 1, 4},
                                    {1, raster::kNoPrimitive, 1, 1, 1, 1, 1},
                                    {raster::kNoPrimitive, raster::kNoPrimitive, raster::kNoPrimitive, raster::kNoPrimitive,
                                     raster::kNoPrimitive, raster::kNoPrimitive, raster::kNoPrimitive}};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x) vis.primitive[vis.index(x, y)] = rows[y][x];
  raster::SeenElements seen;
  seen.faces = {{1, 1, 1}};  // a previous frame's flags, of another size: all cleared
  raster::find_seen_elements(vis, meshes, first_ids, seen);
  ASSERT_EQ(seen.faces.size(), 3u);
  EXPECT_EQ(seen.faces[0], (std::vector<std::uint8_t>{0, 1}));
  EXPECT_EQ(seen.faces[1], (std::vector<std::uint8_t>{0, 0}));
  EXPECT_EQ(seen.faces[2], (std::vector<std::uint8_t>{1, 0}));
  for (std::size_t m = 0; m < 3; ++m) {
    std::set<std::uint32_t> expected;
    for (std::size_t f = 0; f < meshes[m].triangle_count(); ++f)
      if (seen.faces[m][f]) expected.insert(meshes[m].triangles[f].begin(), meshes[m].triangles[f].end());
    ASSERT_EQ(seen.vertices[m].size(), meshes[m].positions.size());
    for (std::uint32_t v = 0; v < seen.vertices[m].size(); ++v)
      EXPECT_EQ(seen.vertices[m][v], expected.count(v)) << "mesh " << m << ", vertex " << v;
  }
}
