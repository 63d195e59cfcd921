#pragma once
// An image as a texture: a pyramid of box-filtered levels (each half the size of the one
// before, rounded up, down to 1 x 1) with nearest, bilinear and trilinear lookups under a wrap
// mode. Texel (i, j) of a level covers [i, i+1) x [j, j+1) of it; st = (0, 0) is the image's
// top-left corner and (1, 1) its bottom-right.

#include <cstddef>
#include <vector>

#include "radiant/image/film.h"
#include "radiant/math/vec.h"

namespace radiant {

enum class TextureWrap { kRepeat, kMirror, kClamp };

class MipMap {
 public:
  explicit MipMap(const Film& image);  // the image must have at least one pixel

  int levels() const { return static_cast<int>(levels_.size()); }
  int width(int level) const { return levels_[std::size_t(level)].width(); }
  int height(int level) const { return levels_[std::size_t(level)].height(); }
  const Film& level(int l) const { return levels_[std::size_t(l)]; }

  // The texel of `level` holding st (no interpolation).
  Rgb nearest(int level, Vec2 st, TextureWrap wrap) const;
  // Bilinear interpolation between the four texel centres around st.
  Rgb bilinear(int level, Vec2 st, TextureWrap wrap) const;
  // Bilinear lookups in the two levels whose texels are closest to `width` (the lookup's
  // footprint, in st units), blended linearly in log2 of the texel size.
  Rgb trilinear(Vec2 st, float width, TextureWrap wrap) const;
  // The mean of trilinear lookups at n points from first to first + (n - 1) step, all of
  // footprint `width` (an anisotropic lookup's probes): the levels are chosen once.
  Rgb trilinear_probes(Vec2 first, Vec2 step, int n, float width, TextureWrap wrap) const;
  // The mean of the whole image (the 1 x 1 level).
  Rgb mean() const { return levels_.back().at(0, 0); }

 private:
  Rgb texel(int level, int x, int y, TextureWrap wrap) const;

  std::vector<Film> levels_;
};

}  // namespace radiant
