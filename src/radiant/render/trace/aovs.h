#pragma once
// Arbitrary output variables: what the camera sees at each pixel besides radiance, written as
// extra EXR layers (`radiant render --aov albedo,normal,depth`) for compositing, denoisers and
// teaching. One camera ray through each pixel's centre (through the lens's centre), the first
// surface it meets; unfiltered, so that ids and depths are never blended across an edge. The
// same for every renderer: the rasterizer's first hit is this one (they agree to 2e-5).
//   albedo    (albedo.R, .G, .B)        the BSDF's directional albedo towards the camera
//   normal    (normal.X, .Y, .Z)        the world-space shading normal, on the camera's side
//   depth     (depth.Z)                 distance along the camera's view axis
//   position  (position.X, .Y, .Z)      the world-space point
//   material  (material.id)             the index of the surface's material in the scene
// Where the ray meets nothing: 0 in every layer, and material id -1.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "radiant/image/exr_io.h"
#include "radiant/scene/scene.h"

namespace radiant::trace {

enum class Aov { kAlbedo, kNormal, kDepth, kPosition, kMaterial };

std::optional<Aov> aov_named(std::string_view name);  // "albedo", "normal", ...
std::string_view aov_name(Aov aov);

// The layers' channels in the order asked for (each AOV once), width x height, on `threads`
// workers (0: every core).
std::vector<ExtraChannel> render_aovs(const Scene& scene, int width, int height, std::span<const Aov> aovs, int threads = 0);

}  // namespace radiant::trace
