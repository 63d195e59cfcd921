#pragma once
// What the parts of the Mitsuba importer share while they turn one document into a Scene:
// the objects by id, the scene being built, the materials already converted, the tally of
// unsupported features, and the mirroring that a mirrored sensor imposes on the whole world.
// Internal to the importer (loader.cpp drives it).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radiant/math/transform.h"
#include "radiant/import/mitsuba/properties.h"
#include "radiant/import/mitsuba/xml.h"
#include "radiant/scene/scene.h"

namespace radiant {

struct MitsubaContext {
  std::string source;    // the scene file, for messages
  std::string base_dir;  // its folder: mesh and image files resolve against it first
  std::vector<std::string> search_dirs;  // then in these (<path>), then beside the naming file
  std::map<std::string, const MitsubaElement*> ids;
  Scene scene;
  std::map<const MitsubaElement*, std::uint32_t> materials;  // bsdf element -> Scene::materials index
  std::map<const MitsubaElement*, int> textures;             // texture element -> Scene::textures index
  // Decoded bitmaps by file and decoding: a file named by several <texture> elements is read once.
  std::map<std::string, std::shared_ptr<const MipMap>> images;
  std::optional<std::uint32_t> default_material;           // for shapes without a bsdf
  ImportReport report;
  // Set when the sensor's to_world mirrors (negative determinant): applied to everything in
  // the world so that the camera becomes an ordinary one and the image is not mirrored.
  std::optional<Transform> world;
  // While the shapes of a shapegroup are added for an instance: the instance's to_world.
  std::optional<Transform> instance;
  int instances = 0;  // shapes added through instances, capped against hostile input

  // The element a <ref id> names, or the element itself if it is no <ref>.
  const MitsubaElement& resolve(const MitsubaElement& e) const;
  // An object's to_world (identity if absent), then the enclosing instance's, then the world
  // mirroring.
  Transform placement(const MitsubaElement& object) const;
  // A file name found as mitsuba_lookup() finds it.
  // Fails naming the element unless the result is a regular file (a device could hang a reader).
  std::string resolve_path(const std::string& name, const MitsubaElement& where) const;
};

// The material a bsdf element (or a reference to one) becomes; converted once per element.
std::uint32_t mitsuba_material(const MitsubaElement& bsdf, MitsubaContext& ctx);
// Mitsuba's default for a shape without a bsdf: a one-sided diffuse of reflectance 0.5.
std::uint32_t mitsuba_default_material(MitsubaContext& ctx);

// Adds a <shape> (and the area light of its nested or referenced emitter) to the scene.
void add_mitsuba_shape(const MitsubaElement& shape, MitsubaContext& ctx);

// Adds a top-level <emitter> that is not an area emitter (point, spot, directional,
// constant, envmap).
void add_mitsuba_emitter(const MitsubaElement& emitter, MitsubaContext& ctx);

// Radiant's vertical field of view (radians) from a sensor's or projector's fov along
// fov_axis, or its 35 mm equivalent focal_length, for an image of this aspect (width / height).
float vertical_fov(const MitsubaElement& sensor, float aspect);

// The camera, image size and samples of a <sensor>; sets ctx.world if the sensor mirrors.
void apply_mitsuba_sensor(const MitsubaElement& sensor, MitsubaContext& ctx);
// The integrator's max_depth as Radiant's.
void apply_mitsuba_integrator(const MitsubaElement& integrator, MitsubaContext& ctx);
// Mitsuba's path max_depth (segments from the camera to the light, -1 infinite) as Radiant's
// max_depth (bounces: one fewer), clamped to [1, 1024].
int radiant_max_depth(int mitsuba_max_depth);

}  // namespace radiant
