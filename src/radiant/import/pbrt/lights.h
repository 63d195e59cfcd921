#pragma once
// pbrt-v4 light sources (`LightSource`, and the emission of `AreaLightSource`) as Radiant
// lights (mapping table: docs/import-pbrt.md).

#include <optional>
#include <string>

#include "radiant/light/light.h"
#include "radiant/math/transform.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

// A `LightSource` of the given type under the current transform, or nullopt for a type
// Radiant lacks (counted in `unsupported`).
std::optional<Light> pbrt_light(const std::string& type, const PbrtParams& params, const Transform& to_world,
                                ImportReport& report);

// An `infinite` light with a "filename" (pbrt-v4: a square equal-area map): its map, read
// linear and times "scale", and the light's frame. The builder makes it an environment light
// once the world's final orientation is known (environment_map.h).
struct PbrtImageEnvironment {
  Film square;  // or, for pbrt-v3's "mapname", its latitude-longitude map
  Transform to_world;
  bool v3_lat_long = false;
};
std::optional<PbrtImageEnvironment> pbrt_image_environment(const PbrtParams& params, const Transform& to_world,
                                                           const std::string& base_dir, ImportReport& report);

// A `LightSource "projection"`: a point source casting "filename" (an sRGB or linear image)
// through a frustum of "fov" degrees across the image's shorter side, its intensity "scale"
// times the texel (pbrt-v4's nearest lookup), nothing outside the image. Its frame is pbrt-v4's
// with y flipped, so that the image is cast the right way up.
SpotLight pbrt_projection_light(const PbrtParams& params, const Transform& to_world, const std::string& base_dir,
                                ImportReport& report);

// What an `AreaLightSource "diffuse"` makes the following shapes emit.
struct PbrtEmission {
  Rgb radiance;
  bool two_sided = false;
};

// nullopt for another type than "diffuse" (counted) or a black emitter.
std::optional<PbrtEmission> pbrt_area_emission(const std::string& type, const PbrtParams& params,
                                               ImportReport& report);

}  // namespace radiant
