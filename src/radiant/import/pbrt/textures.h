#pragma once
// pbrt's textures: the Texture directive's named float and spectrum textures, and the
// texture-valued material parameters, normal maps and displacement that name them (mapping
// table: docs/import-pbrt.md). Internal to the pbrt importer.

#include <map>
#include <memory>
#include <set>
#include <string>

#include "radiant/image/mipmap.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/unsupported.h"
#include "radiant/scene/scene.h"

namespace radiant {

class PbrtTextures {
 public:
  PbrtTextures(Scene& scene, ImportReport& report, std::string base_dir)
      : scene_(scene), report_(report), base_dir_(std::move(base_dir)) {}

  // Texture "name" "float"|"spectrum" "class" params: imagemap, checkerboard, constant, scale
  // and mix are added to scene.textures; other classes are counted, and whatever names them
  // takes its constant. A texture parameter naming no texture (or the one being defined), a
  // negative or non-finite constant operand and a name defined twice are errors, as in pbrt-v4.
  void define(const std::string& name, const std::string& kind, const std::string& cls, const PbrtParams& params,
              const PbrtPlace& at);

  // Binds the texture-valued parameters of a material of `type` to m's slots (reflectance,
  // roughness, displacement as a bump map, the "normalmap" image) and sets the stand-in
  // values to the textures' means. The parameters it binds are no longer counted as
  // unsupported; call it before the material is converted, and apply() after.
  void bind(const std::string& type, const PbrtParams& params);
  void apply(Material& m, const std::string& type);

  // A shape's "alpha": the index of the float texture it names, or of a constant texture of
  // its value; -1 where absent or 1 (opaque).
  int shape_alpha(const PbrtParams& params);
  // The float texture a "texture" parameter names (-1 for a class Radiant does not read).
  int float_texture(const PbrtParam& p);

 private:
  int find(bool spectrum, const std::string& name, const PbrtParam& where);
  Texture operand(const PbrtParams& params, const std::string& name, Rgb fallback, bool spectrum);
  std::shared_ptr<const MipMap> image(const std::string& file, bool raw, const PbrtParam& where);
  int add(Texture t);

  Scene& scene_;
  ImportReport& report_;
  std::string base_dir_;
  std::map<std::string, int> float_, spectrum_;  // pbrt keeps the two kinds apart
  std::set<std::pair<bool, std::string>> unread_;  // (spectrum, name) of classes not read
  std::string defining_;                            // the Texture being defined
  std::map<std::string, std::shared_ptr<const MipMap>> images_;
  TextureSlots bound_;
  bool remap_roughness_ = true;
};

}  // namespace radiant
