#pragma once
// An image as a texture: a pyramid of box-filtered levels (each half the size of the one
// before, rounded up, down to 1 x 1) with nearest, bilinear and trilinear lookups under a wrap
// mode. Texel (i, j) of a level covers [i, i+1) x [j, j+1) of it; st = (0, 0) is the image's
// top-left corner and (1, 1) its bottom-right.
//
// Under a texture cache limit (image/texture_cache.h) the levels larger than one tile are
// kept out of memory and read back through the cache (image/tiled_levels.h); lookups give the
// same values, bit for bit, either way. A finest level in memory that an 8-bit file gave is
// kept as its 8-bit codes (image/byte_level.h), again with the same values.

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "radiant/image/byte_level.h"
#include "radiant/image/film.h"
#include "radiant/math/vec.h"

namespace radiant {

enum class TextureWrap { kRepeat, kMirror, kClamp };

class TiledLevels;

class MipMap {
 public:
  // The image must have at least one pixel. `name` (its file) names the texture in errors:
  // under a texture cache limit, a backing file that cannot be made or written (a full disk)
  // throws std::runtime_error naming it.
  explicit MipMap(Film image, std::string_view name = {});
  ~MipMap();
  MipMap(const MipMap&) = delete;
  MipMap& operator=(const MipMap&) = delete;

  int levels() const { return static_cast<int>(sizes_.size()); }
  int width(int level) const { return sizes_[std::size_t(level)].width; }
  int height(int level) const { return sizes_[std::size_t(level)].height; }
  // How many of the finest levels live in the texture cache rather than in memory.
  int tiled_levels() const { return tiled_levels_; }
  // Whether the finest level is held as 8-bit codes (byte_level.h).
  bool finest_level_in_bytes() const { return bytes_.has_value(); }

  // The texel of `level` holding st (no interpolation).
  Rgb nearest(int level, Vec2 st, TextureWrap wrap) const;
  // Bilinear interpolation between the four texel centres around st.
  Rgb bilinear(int level, Vec2 st, TextureWrap wrap) const;
  // Bilinear lookups in the two levels whose texels are closest to `width` (the lookup's
  // footprint, in st units), blended linearly in log2 of the texel size.
  Rgb trilinear(Vec2 st, float width, TextureWrap wrap) const;
  // The mean of trilinear lookups at n points from first to first + (n - 1) step, all of
  // footprint `width` (an anisotropic lookup's probes): the levels are chosen once. With
  // `choice` in [0, 1): one bilinear lookup, of the probe and level that choice picks with
  // the weights of the mean (its expectation over a uniform choice is the mean exactly).
  Rgb trilinear_probes(Vec2 first, Vec2 step, int n, float width, TextureWrap wrap, float choice = -1) const;
  // The mean of the whole image (the 1 x 1 level, always in memory).
  Rgb mean() const { return resident_.back().at(0, 0); }

 private:
  struct Size {
    int width, height;
  };
  Rgb tiled_nearest(int level, Vec2 st, TextureWrap wrap) const;
  Rgb tiled_bilinear(int level, Vec2 st, TextureWrap wrap) const;
  Rgb tiled_texel(int level, int x, int y, TextureWrap wrap) const;
  const Film& resident(int level) const { return resident_[std::size_t(level - tiled_levels_ - (bytes_ ? 1 : 0))]; }

  std::vector<Size> sizes_;
  int tiled_levels_ = 0;          // levels [0, tiled_levels_) are in tiles_
  std::optional<ByteLevel> bytes_;  // level 0 as 8-bit codes, when it is in memory and can be
  std::vector<Film> resident_;    // the other levels [tiled_levels_, levels()) in memory
  std::unique_ptr<const TiledLevels> tiles_;
};

}  // namespace radiant
