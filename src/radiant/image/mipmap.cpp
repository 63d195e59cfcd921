#include "radiant/image/mipmap.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "radiant/image/texture_cache.h"
#include "radiant/image/tiled_levels.h"

namespace radiant {

namespace {

// Integer coordinate i of a level n texels long, wrapped. Inside the level (nearly every
// lookup) no division is needed: the integer remainders of the general case cost more than
// the rest of a bilinear lookup.
inline int wrapped(int i, int n, TextureWrap wrap) {
  if (static_cast<unsigned>(i) < static_cast<unsigned>(n)) return i;
  switch (wrap) {
    case TextureWrap::kClamp: return std::clamp(i, 0, n - 1);
    case TextureWrap::kMirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case TextureWrap::kRepeat:
    default: {
      const int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

// Coordinates far beyond the image (1e30) would overflow int: they are brought into one
// period first, which changes nothing for repeat and mirror, and clamp needs only the side.
float reduced(float s, TextureWrap wrap) {
  if (!(std::abs(s) < 1e6f)) {
    if (!std::isfinite(s)) return 0;
    if (wrap == TextureWrap::kClamp) return s < 0 ? -1 : 2;
    return s - 2 * std::floor(s / 2);
  }
  return s;
}

// log2(x) for x > 1 to within 0.001, without libm: the exponent, plus a cubic in the mantissa
// m in [1, 2), exact at both ends so that levels blend continuously (the blend needs no more,
// and std::log2 was a tenth of an anisotropic lookup's instructions).
float level_of(float x) {
  if (!(x < 1e30f)) return 100;
  const auto bits = std::bit_cast<std::uint32_t>(x);
  const int exponent = int(bits >> 23) - 127;
  const float f = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u) - 1;  // m - 1 in [0, 1)
  return float(exponent) + f * (1.422f + f * (-0.58f + 0.158f * f));
}

// The next level: each texel the mean of the (up to) 2 x 2 texels it covers. An odd side
// gives its last texel alone to the last new one, which keeps the mean of the whole image
// exact only for even sides; the coarsest levels of odd images are approximations.
Film halved(const Film& f) {
  const int w = std::max(1, (f.width() + 1) / 2), h = std::max(1, (f.height() + 1) / 2);
  Film out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgb sum(0);
      int n = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = 2 * x + dx, sy = 2 * y + dy;
          if (sx < f.width() && sy < f.height()) {
            sum += f.at(sx, sy);
            ++n;
          }
        }
      out.at(x, y) = sum / float(n);
    }
  return out;
}

template <class Level>
Rgb texel_of(const Level& f, int x, int y, TextureWrap wrap) {
  return f.at(wrapped(x, f.width(), wrap), wrapped(y, f.height(), wrap));
}

// The one expression of bilinear interpolation, for levels in memory and in tiles alike, so
// that both round the same way.
Rgb blend(Rgb x0y0, Rgb x1y0, Rgb x0y1, Rgb x1y1, float tx, float ty) {
  return (x0y0 * (1 - tx) + x1y0 * tx) * (1 - ty) + (x0y1 * (1 - tx) + x1y1 * tx) * ty;
}

template <class Level>
Rgb nearest_in(const Level& f, Vec2 st, TextureWrap wrap) {
  const float x = reduced(st.x, wrap) * float(f.width()), y = reduced(st.y, wrap) * float(f.height());
  return texel_of(f, int(std::floor(x)), int(std::floor(y)), wrap);
}

template <class Level>
Rgb bilinear_in(const Level& f, Vec2 st, TextureWrap wrap) {
  const float x = reduced(st.x, wrap) * float(f.width()) - 0.5f, y = reduced(st.y, wrap) * float(f.height()) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const int x0 = int(fx), y0 = int(fy);
  const float tx = x - fx, ty = y - fy;
  // Each axis wrapped once, the four texels read directly.
  const int xa = wrapped(x0, f.width(), wrap), xb = wrapped(x0 + 1, f.width(), wrap);
  const int ya = wrapped(y0, f.height(), wrap), yb = wrapped(y0 + 1, f.height(), wrap);
  return blend(f.at(xa, ya), f.at(xb, ya), f.at(xa, yb), f.at(xb, yb), tx, ty);
}

}  // namespace

MipMap::MipMap(Film image, std::string_view name) {
  for (int w = image.width(), h = image.height();; w = std::max(1, (w + 1) / 2), h = std::max(1, (h + 1) / 2)) {
    sizes_.push_back({w, h});
    if (w == 1 && h == 1) break;
  }
  // Levels that fit in one tile stay in memory (at most 64 KiB a texture): the mean, and the
  // coarse lookups of distant surfaces, never wait for the cache.
  if (texture_cache_settings().limit_bytes > 0) {
    std::vector<TiledLevels::Size> tiled;
    for (const Size& s : sizes_)
      if (s.width > 64 || s.height > 64) tiled.push_back({s.width, s.height});
    tiled_levels_ = int(tiled.size());
    if (!tiled.empty()) tiles_ = std::make_unique<const TiledLevels>(tiled, name);
  }
  // Each tiled level goes to the file as soon as it is made and is dropped once the next one
  // is made from it: the image and one level below it are all that is ever in memory.
  Film level = std::move(image);
  for (int l = 0;; ++l) {
    if (l < tiled_levels_) tiles_->write(l, level);
    if (l + 1 == levels()) {
      resident_.push_back(std::move(level));
      break;
    }
    Film next = halved(level);
    if (l == 0 && tiled_levels_ == 0) bytes_ = ByteLevel::exactly(level);
    if (l >= tiled_levels_ && !(l == 0 && bytes_)) resident_.push_back(std::move(level));
    level = std::move(next);
  }
}

MipMap::~MipMap() = default;

Rgb MipMap::nearest(int level, Vec2 st, TextureWrap wrap) const {
  if (level < tiled_levels_) return tiled_nearest(level, st, wrap);
  if (level == 0 && bytes_) return nearest_in(*bytes_, st, wrap);
  return nearest_in(resident(level), st, wrap);
}

Rgb MipMap::bilinear(int level, Vec2 st, TextureWrap wrap) const {
  if (level < tiled_levels_) return tiled_bilinear(level, st, wrap);
  if (level == 0 && bytes_) return bilinear_in(*bytes_, st, wrap);
  return bilinear_in(resident(level), st, wrap);
}

Rgb MipMap::trilinear(Vec2 st, float width, TextureWrap wrap) const { return trilinear_probes(st, {0, 0}, 1, width, wrap); }

Rgb MipMap::trilinear_probes(Vec2 first, Vec2 step, int n, float width, TextureWrap wrap, float choice) const {
  // Level l has texels 2^l times the finest's: the level whose texel matches the footprint.
  const float texels = width * float(std::max(sizes_[0].width, sizes_[0].height));
  int l0 = 0;
  float t = 0;
  if (texels > 1) {
    const float l = std::min(level_of(texels), float(levels() - 1));
    l0 = std::min(int(l), levels() - 1);
    t = l0 == levels() - 1 ? 0 : l - float(l0);
  }
  if (choice >= 0) {
    // Probe i with probability 1 / n; within it the remainder, uniform too, picks the finer
    // level with probability 1 - t.
    const float scaled = std::min(choice, 0x1.fffffep-1f) * float(n);
    const int i = std::min(int(scaled), n - 1);
    const float rest = scaled - float(i);
    return bilinear(t > 0 && rest < t ? l0 + 1 : l0, first + step * float(i), wrap);
  }
  Rgb sum(0);
  Vec2 st = first;
  for (int i = 0; i < n; ++i, st = st + step) {
    sum += bilinear(l0, st, wrap) * (1 - t);
    if (t > 0) sum += bilinear(l0 + 1, st, wrap) * t;
  }
  return n == 1 ? sum : sum * (1 / float(n));
}

// The tiled lookups compute every coordinate exactly as the ones above, from the same sizes.

Rgb MipMap::tiled_texel(int level, int x, int y, TextureWrap wrap) const {
  const Size s = sizes_[std::size_t(level)];
  return tiles_->texel(level, wrapped(x, s.width, wrap), wrapped(y, s.height, wrap));
}

Rgb MipMap::tiled_nearest(int level, Vec2 st, TextureWrap wrap) const {
  const Size s = sizes_[std::size_t(level)];
  const float x = reduced(st.x, wrap) * float(s.width), y = reduced(st.y, wrap) * float(s.height);
  return tiled_texel(level, int(std::floor(x)), int(std::floor(y)), wrap);
}

Rgb MipMap::tiled_bilinear(int level, Vec2 st, TextureWrap wrap) const {
  const Size s = sizes_[std::size_t(level)];
  const float x = reduced(st.x, wrap) * float(s.width) - 0.5f, y = reduced(st.y, wrap) * float(s.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const int x0 = int(fx), y0 = int(fy);
  const float tx = x - fx, ty = y - fy;
  // The texels the lookup in memory reads: each axis wrapped once.
  const int xa = wrapped(x0, s.width, wrap), xb = wrapped(x0 + 1, s.width, wrap);
  const int ya = wrapped(y0, s.height, wrap), yb = wrapped(y0 + 1, s.height, wrap);
  // Neighbours on both axes (inside the level, and in every period of a repeated or mirrored
  // one, mirrored periods running backwards) are a 2 x 2 block that one tile holds. Only at
  // the image's edges (a clamp, a mirror's turn, a repeat's seam) is each texel read alone.
  const int bx = std::min(xa, xb), by = std::min(ya, yb);
  if (std::max(xa, xb) == bx + 1 && std::max(ya, yb) == by + 1) {
    Rgb q[4];
    tiles_->block(level, bx, by, q);
    auto at = [&](int i, int j) { return q[(i != bx) + 2 * (j != by)]; };
    return blend(at(xa, ya), at(xb, ya), at(xa, yb), at(xb, yb), tx, ty);
  }
  return blend(tiles_->texel(level, xa, ya), tiles_->texel(level, xb, ya), tiles_->texel(level, xa, yb),
               tiles_->texel(level, xb, yb), tx, ty);
}

}  // namespace radiant
