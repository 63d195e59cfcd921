#pragma once
// A mesh of polygons (any number of corners per face) with shared vertices: the control cage
// of a subdivision surface. Catmull-Clark needs the quads of a cage as quads, which a
// TriangleMesh cannot keep, and every subdivision scheme needs neighbouring faces to share
// vertex indices, which a TriangleMesh split at normal or uv seams does not.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/geometry/mesh.h"

namespace radiant {

// A sharpened edge of a subdivision cage: sharpness s keeps the edge's sharp rule for s levels
// (fractional s blends), then it relaxes smoothly; s >= kInfiniteSharpness never relaxes.
struct EdgeCrease {
  std::uint32_t v0 = 0, v1 = 0;  // the edge's two vertices
  float sharpness = 0;
};
inline constexpr float kInfiniteSharpness = 10;  // OpenSubdiv's convention

struct PolygonMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> face_sizes;  // corners of each face, >= 3
  std::vector<std::uint32_t> indices;     // the corners of every face in turn, counter-clockwise
  std::vector<EdgeCrease> creases;        // only subdivision reads them

  std::size_t face_count() const { return face_sizes.size(); }
  bool all_triangles() const;
  bool all_quads() const;
};

// The axis-aligned box lo..hi as 6 outward-facing quads on 8 shared vertices.
PolygonMesh make_polygon_box(Vec3 lo, Vec3 hi);

// The mesh with vertices closer than 1e-5 of its size (in every axis) merged, so that faces
// split apart at normal or uv seams (or a box's flat faces) become one connected surface.
// Faces that merging leaves with fewer than 3 distinct corners are dropped.
PolygonMesh weld_polygons(const PolygonMesh& mesh);
// The triangles of a mesh as polygons, welded as above.
PolygonMesh polygons_from_triangles(const TriangleMesh& mesh);

// Fan triangulation of every face (corner 0 to each other edge); no normals. A convex or
// star-shaped polygon seen from corner 0 triangulates correctly.
TriangleMesh triangulate(const PolygonMesh& mesh);

// Throws std::invalid_argument naming the first face with fewer than 3 corners, an index out of
// range or a repeated corner, a non-finite position, or a crease with a negative or non-finite
// sharpness; or if there are no faces. (Whether a crease's vertices share an edge is checked by
// subdivide().)
void check_polygon_mesh(const PolygonMesh& mesh);

}  // namespace radiant
