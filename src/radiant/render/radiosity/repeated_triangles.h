#pragma once
// Triangles that repeat another exactly (the same three corners, wound the same way, in any
// mesh): two copies of a sphere, an index list with a triangle twice. The path tracer and
// the hemicube see one of them; ray-cast form factors see all, since a shadow ray aimed at
// one stops short of its plane and passes every copy, so each copy would send and receive
// as if alone: light multiplied by the copies, and with enough of them a solution that
// diverges. Radiosity leaves the repeats out. (Copies wound the other way are the two
// faces of a thin sheet, and stay.)

#include <cstddef>

#include "radiant/scene/scene.h"

namespace radiant::radiosity {

// Removes from `scene`'s meshes every triangle that repeats an earlier one; returns how many.
std::size_t drop_repeated_triangles(Scene& scene);

}  // namespace radiant::radiosity
