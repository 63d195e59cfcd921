#pragma once
// Subdivision surfaces: Catmull-Clark (quads) and Loop (triangles) through OpenSubdiv, refined
// uniformly to a level and returned as triangles with the limit surface's normals.

#include <cstddef>

#include "radiant/geometry/mesh.h"
#include "radiant/geometry/polygon_mesh.h"

namespace radiant {

enum class SubdivisionScheme { catmull_clark, loop };

// How the edges of an open mesh are treated. Both make every boundary edge an infinitely sharp
// crease, so the surface reaches the boundary (it does not shrink away from it) and follows a
// cubic B-spline along it; edge_and_corner also pins vertices where only one face meets (the
// corners of a grid), which edge_only rounds off.
enum class SubdivisionBoundary { edge_only, edge_and_corner };

inline constexpr int kMaxSubdivisionLevel = 8;
// A refinement making more faces than this is refused: past it the topology tables alone take
// gigabytes, so it is more likely a mistaken level than a wish.
inline constexpr std::size_t kMaxSubdividedFaces = std::size_t(1) << 22;

struct SubdivisionOptions {
  SubdivisionScheme scheme = SubdivisionScheme::catmull_clark;
  int levels = 2;  // 0 to kMaxSubdivisionLevel
  SubdivisionBoundary boundary = SubdivisionBoundary::edge_and_corner;
  // Edges of the cage whose two faces' normals differ by more than this (radians) become
  // infinitely sharp creases; >= pi makes none.
  float crease_angle = kPi;
  // Place the vertices on the limit surface (the smooth surface the scheme converges to) rather
  // than at their refined positions; either way the normals are the limit surface's.
  bool limit_positions = true;
};

// The number of faces uniform refinement makes from `cage` (Catmull-Clark: an n-gon becomes n
// quads, then each quad 4; Loop: each triangle 4, after fan-triangulating the other faces).
std::size_t subdivided_face_count(const PolygonMesh& cage, SubdivisionScheme scheme, int levels);

// Refines the cage `levels` times and returns the result as triangles (each quad split along
// its shorter diagonal), counter-clockwise like the cage, with one unit normal per vertex: the
// limit surface's normal (from its two limit tangents) at the vertex, except where infinitely
// sharp creases separate the faces around a vertex: each side then gets its own vertex, whose
// normal is the angle-weighted average of that side's face normals. Loop needs triangles: other
// faces are fan-triangulated first. Level 0 with limit_positions false returns the cage itself
// (positions and, for Catmull-Clark, faces). No uvs.
//
// Throws std::invalid_argument on a level outside [0, kMaxSubdivisionLevel], more faces than
// kMaxSubdividedFaces, a malformed cage (check_polygon_mesh), or a non-manifold edge (one with
// more than two faces, or two faces that traverse it the same way: a winding disagreement).
TriangleMesh subdivide(const PolygonMesh& cage, const SubdivisionOptions& options);

}  // namespace radiant
