#pragma once
// pbrt-v4 shapes as triangle meshes in the shape's object space (mapping table:
// docs/import-pbrt.md).

#include <optional>
#include <string>

#include "radiant/geometry/mesh.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/tokenizer.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

struct PbrtShape {
  TriangleMesh mesh;  // object space; normals empty when the shape has none (flat in pbrt)
  // pbrt's quadrics (sphere, disk, cylinder) orient their normals in object space and flip
  // them when the transform mirrors; triangle meshes keep their front face (see the importer).
  bool quadric = false;
};

// The shape, or nullopt for a type Radiant lacks (counted in `unsupported`). Mesh files
// ("plymesh") are found relative to base_dir. Malformed data (indices out of range, counts
// that do not match) throws SceneError naming `place` or the parameter.
std::optional<PbrtShape> pbrt_shape(const std::string& type, const PbrtParams& params, const std::string& base_dir,
                                    const PbrtPlace& place, ImportReport& report);

}  // namespace radiant
