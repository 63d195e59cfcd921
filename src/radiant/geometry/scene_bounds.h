#pragma once
// The sphere that bounds a scene's geometry. Lights at infinity (distant, sky, environment)
// need it to state a finite power: the flux they send through the scene's cross-section,
// which is all that choosing lights in proportion to their power asks for. Shadow maps and
// radiosity meshing use it for the scene's scale.

#include <vector>

#include "radiant/geometry/mesh.h"
#include "radiant/math/vec.h"

namespace radiant {

struct SceneBounds {
  Vec3 center;
  float radius = 1;
  // pi r^2: the cross-section that parallel light must cross to reach the scene.
  float cross_section() const { return kPi * radius * radius; }
};

// The bounding sphere of the meshes (a unit sphere at the origin if there are none).
SceneBounds bounds_of(const std::vector<TriangleMesh>& meshes);

}  // namespace radiant
