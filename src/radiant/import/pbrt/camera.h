#pragma once
// pbrt-v4's perspective camera as Radiant's look-at camera.
//
// pbrt's camera space has +x to the image's right, +y up and +z forward. With a world-from-
// camera transform that mirrors (det < 0, as in most exported scenes) that frame is right-
// handed in the world and matches Radiant's camera (right = forward x up). Without a mirror
// (det > 0, e.g. a bare LookAt) pbrt's image is the mirror image of what a right-handed
// look-at camera sees: the importer then mirrors the whole world through the plane that
// holds the camera's position, view direction and up, so that the rendered image is pbrt's.

#include <optional>

#include "radiant/math/transform.h"
#include "radiant/scene/camera.h"

namespace radiant {

struct PbrtCameraMapping {
  Camera camera;
  // The reflection to apply to every position, normal and light of the world, if any.
  std::optional<Transform> mirror;
};

// camera_from_world: pbrt's transform at the Camera directive. fov_degrees: pbrt's "fov",
// the angle of the shorter image side. Throws std::invalid_argument if the transform has no
// usable view direction.
PbrtCameraMapping pbrt_camera(const Transform& camera_from_world, double fov_degrees, int width, int height);

// Radiant's vertical field of view (radians) for pbrt's fov (degrees) of the shorter side.
float pbrt_vertical_fov(double fov_degrees, int width, int height);

}  // namespace radiant
