#include "radiant/render/raster/raster_view.h"

#include <cmath>

#include "radiant/geometry/scene_bounds.h"

namespace radiant::raster {

RasterView raster_view(const Camera& camera, const std::vector<TriangleMesh>& meshes, int width, int height) {
  const float aspect = float(width) / float(height);
  RasterView view;
  view.options.linear_depth = camera.orthographic();
  if (camera.orthographic() && !std::isfinite(camera.far)) {
    const SceneBounds bounds = bounds_of(meshes);
    const Vec3 forward = normalize(camera.look_at - camera.position);
    const float far_side = dot(bounds.center - camera.position, forward) + bounds.radius;
    view.view_projection = camera.view_projection(aspect, far_side * 1.01f + bounds.radius * 0.01f);
    view.options.clip_far = true;
    return view;
  }
  view.view_projection = camera.view_projection(aspect);
  view.options.clip_far = std::isfinite(camera.far);
  return view;
}

}  // namespace radiant::raster
