#pragma once
// Per-face colours on a mesh whose colours are per vertex: each face's corners take its
// colour, and a vertex shared by faces of different colours is split into one vertex per
// colour (its position, normal and uv copied), so interpolation across each face gives its
// colour exactly while shading normals stay as they were (smooth where they were smooth).

#include <vector>

#include "radiant/geometry/mesh.h"

namespace radiant {

// triangle_colors: one per triangle of `mesh`. Replaces mesh.colors; vertices are renumbered
// in order of first use, triangles keep their order, materials and light.
void apply_face_colors(TriangleMesh& mesh, const std::vector<Rgb>& triangle_colors);

}  // namespace radiant
