#pragma once
// How the camera's view becomes clip space for every renderer that rasterizes (the rasterizer,
// the radiosity display): the view-projection matrix and the rasterizer options it implies.

#include <vector>

#include "radiant/geometry/mesh.h"
#include "radiant/render/raster/rasterize.h"
#include "radiant/scene/camera.h"

namespace radiant::raster {

struct RasterView {
  Mat4 view_projection;
  RasterizeOptions options;
};

// An orthographic view maps depth linearly, so it needs a far plane: without one of its own it
// gets the far side of the meshes' bounding sphere (with a margin).
RasterView raster_view(const Camera& camera, const std::vector<TriangleMesh>& meshes, int width, int height);

}  // namespace radiant::raster
