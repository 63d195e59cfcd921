#pragma once
// The camera, defined once for every renderer: the rasterizer takes its view-projection
// matrix, the ray tracer its primary rays, and both meet pixel for pixel. Perspective (a
// pinhole, or a thin lens for depth of field) or orthographic (parallel rays).

#include <limits>

#include "radiant/math/transform.h"

namespace radiant {

enum class Projection { kPerspective, kOrthographic };

struct Camera {
  Vec3 position{0, 0, 5};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  Projection projection = Projection::kPerspective;
  float vfov = radians(40);  // perspective: vertical field of view, radians
  float ortho_height = 2;    // orthographic: height of the view in scene units
  // Thin lens (depth of field): rays start on a disk of this radius around `position`, at right
  // angles to the view, and meet again on the plane at focus_distance (0: the distance to
  // look_at) in front of it. 0 is a pinhole. The rasterizer always draws through the pinhole.
  float lens_radius = 0;
  float focus_distance = 0;
  float near = 0.01f;  // view-space clipping distances
  float far = std::numeric_limits<float>::infinity();

  bool orthographic() const { return projection == Projection::kOrthographic; }
  bool has_lens() const { return lens_radius > 0; }
  // The distance from the lens to the plane in focus.
  float focal_plane_distance() const { return focus_distance > 0 ? focus_distance : length(look_at - position); }

  Transform world_to_camera() const { return Transform::look_at(position, look_at, up); }
  // Clip-space transform for an image of the given aspect (width / height). An orthographic
  // view maps depth linearly and needs a finite far plane: `far_bound` stands in where `far` is
  // infinite (the depth of the scene's far side).
  Mat4 view_projection(float aspect, float far_bound = std::numeric_limits<float>::infinity()) const;

  // Continuous raster coordinates (pixel (0,0) top-left, centres at +0.5) of a world point
  // in front of the camera; the point must be in front (view z < 0).
  Vec2 project_to_raster(Vec3 world, int width, int height) const;
  // Unit world-space direction of the ray through continuous raster position (px, py).
  Vec3 ray_direction(float px, float py, int width, int height) const;
};

}  // namespace radiant
