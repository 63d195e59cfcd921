#pragma once
// A mesh of polygons (any number of corners per face) with shared vertices: the control cage
// of a subdivision surface. Catmull-Clark needs the quads of a cage as quads, which a
// TriangleMesh cannot keep, and every subdivision scheme needs neighbouring faces to share
// vertex indices, which a TriangleMesh split at normal or uv seams does not.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/scene/mesh.h"

namespace radiant {

struct PolygonMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> face_sizes;  // corners of each face, >= 3
  std::vector<std::uint32_t> indices;     // the corners of every face in turn, counter-clockwise

  std::size_t face_count() const { return face_sizes.size(); }
  bool all_triangles() const;
  bool all_quads() const;
};

// The axis-aligned box lo..hi as 6 outward-facing quads on 8 shared vertices.
PolygonMesh make_polygon_box(Vec3 lo, Vec3 hi);

// The triangles of a mesh as polygons, with vertices closer than 1e-5 of the mesh's size (in
// every axis) merged, so that faces split apart at normal or uv seams (or a box's flat faces)
// become one connected surface. Triangles that merging collapses are dropped.
PolygonMesh polygons_from_triangles(const TriangleMesh& mesh);

// Fan triangulation of every face (corner 0 to each other edge); no normals. A convex or
// star-shaped polygon seen from corner 0 triangulates correctly.
TriangleMesh triangulate(const PolygonMesh& mesh);

// Throws std::invalid_argument naming the first face with fewer than 3 corners, an index out of
// range or a repeated corner, or a non-finite position; or if there are no faces.
void check_polygon_mesh(const PolygonMesh& mesh);

}  // namespace radiant
