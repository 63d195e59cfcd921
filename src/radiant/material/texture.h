#pragma once
// Textures: colours that vary over a surface, looked up by its (u, v) coordinates. A material
// parameter names one by its index in Scene::textures. uv (0, 0) is an image's bottom-left
// corner and (1, 1) its top-right (OBJ's and pbrt's convention); every lookup takes the
// footprint it covers in uv (geometry/surface_uv.h), for filtering.

#include <cstdint>
#include <memory>
#include <variant>

#include "radiant/color/rgb.h"
#include "radiant/geometry/surface_uv.h"
#include "radiant/image/mipmap.h"
#include "radiant/math/vec.h"

namespace radiant {

// uv' = (a u + b v + c, d u + e v + f): scale, rotate, offset (Mitsuba's to_uv, pbrt's
// uscale/vscale/udelta/vdelta, a JSON scale and offset).
struct UvTransform {
  float a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;
  Vec2 apply(Vec2 uv) const { return {a * uv.x + b * uv.y + c, d * uv.x + e * uv.y + f}; }
  // The map's linear part, for footprint axes.
  Vec2 apply_linear(Vec2 v) const { return {a * v.x + b * v.y, d * v.x + e * v.y}; }
};

enum class TextureFilter { kNearest, kBilinear, kTrilinear };

struct ConstantTexture {
  Rgb value{1};
};

// Mitsuba's checkerboard: squares of side 0.5 in uv', color0 where floor(2u') + floor(2v') is
// even. Filtered exactly over the footprint's bounding box in uv' (the box-filtered square
// wave on each axis, pbrt's closed form).
struct CheckerTexture {
  Rgb color0{0.4f}, color1{0.2f};
  UvTransform to_uv;
};

struct ImageTexture {
  std::shared_ptr<const MipMap> image;  // shared by every texture naming the same file
  UvTransform to_uv;
  TextureWrap wrap = TextureWrap::kRepeat;
  TextureFilter filter = TextureFilter::kTrilinear;
  Rgb scale{1};  // multiplies the texel values
};

struct TextureNode;  // a texture that another one is made of

// a x b, channel by channel (pbrt's "scale").
struct ScaleTexture {
  std::shared_ptr<const TextureNode> a, b;
};
// (1 - t) a + t b with t the mean channel of `amount` (pbrt's "mix").
struct MixTexture {
  std::shared_ptr<const TextureNode> a, b, amount;
};
// One channel of another texture (0 red, 1 green, 2 blue) in all three: a scalar packed with
// others in one image, as glTF packs roughness in green and metalness in blue.
struct ChannelTexture {
  std::shared_ptr<const TextureNode> source;
  int channel = 0;
};

using Texture = std::variant<ConstantTexture, CheckerTexture, ImageTexture, ScaleTexture, MixTexture, ChannelTexture>;

struct TextureNode {
  Texture texture;
};
inline std::shared_ptr<const TextureNode> texture_node(Texture t) {
  return std::make_shared<const TextureNode>(TextureNode{std::move(t)});
}

// a x b as one texture where that is exact: a constant times a constant, checkerboard or image
// folds into it (its colours or its texel scale; one lookup instead of three); otherwise a
// ScaleTexture of the two.
Texture scale_texture(std::shared_ptr<const TextureNode> a, std::shared_ptr<const TextureNode> b);

// The texture's value at uv, averaged over the footprint (none: at the point). Images are
// filtered anisotropically: up to 8 trilinear probes along the footprint's major axis, at
// the level of its minor one.
Rgb eval_texture(const Texture& texture, Vec2 uv, const UvFootprint& footprint = {});
// How many leaf lookups (constants, checkerboards, images) one evaluation makes: a scale or
// mix makes its parts' together, a channel its source's. Counted up to `cap` and then given as cap + 1, so that a
// hostile chain of textures made twice of the one before (2^n lookups) is refused at once.
std::uint64_t texture_lookups(const Texture& texture, std::uint64_t cap);
// The most lookups a texture made of others may make (importers refuse more).
inline constexpr std::uint64_t kMaxTextureLookups = 64;

// Its mean over one period of uv, [0, 1)^2 (what radiosity uses where it needs one colour).
// A scale or mix takes the product or blend of its parts' means: exact where the parts do
// not vary together. A channel's is its source's mean in that channel, exactly.
Rgb texture_mean(const Texture& texture);

}  // namespace radiant
