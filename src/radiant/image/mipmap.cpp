#include "radiant/image/mipmap.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

// Integer coordinate i of a level n texels long, wrapped.
int wrapped(int i, int n, TextureWrap wrap) {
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

}  // namespace

MipMap::MipMap(const Film& image) {
  levels_.push_back(image);
  while (levels_.back().width() > 1 || levels_.back().height() > 1) levels_.push_back(halved(levels_.back()));
}

Rgb MipMap::texel(int level, int x, int y, TextureWrap wrap) const {
  const Film& f = levels_[std::size_t(level)];
  return f.at(wrapped(x, f.width(), wrap), wrapped(y, f.height(), wrap));
}

Rgb MipMap::nearest(int level, Vec2 st, TextureWrap wrap) const {
  const Film& f = levels_[std::size_t(level)];
  const float x = reduced(st.x, wrap) * float(f.width()), y = reduced(st.y, wrap) * float(f.height());
  return texel(level, int(std::floor(x)), int(std::floor(y)), wrap);
}

Rgb MipMap::bilinear(int level, Vec2 st, TextureWrap wrap) const {
  const Film& f = levels_[std::size_t(level)];
  const float x = reduced(st.x, wrap) * float(f.width()) - 0.5f, y = reduced(st.y, wrap) * float(f.height()) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const int x0 = int(fx), y0 = int(fy);
  const float tx = x - fx, ty = y - fy;
  return (texel(level, x0, y0, wrap) * (1 - tx) + texel(level, x0 + 1, y0, wrap) * tx) * (1 - ty) +
         (texel(level, x0, y0 + 1, wrap) * (1 - tx) + texel(level, x0 + 1, y0 + 1, wrap) * tx) * ty;
}

Rgb MipMap::trilinear(Vec2 st, float width, TextureWrap wrap) const {
  // Level l has texels 2^l times the finest's: the level whose texel matches the footprint.
  const float texels = width * float(std::max(levels_[0].width(), levels_[0].height()));
  if (!(texels > 1)) return bilinear(0, st, wrap);
  const float l = std::min(std::log2(texels), float(levels() - 1));
  const int l0 = int(std::floor(l));
  const float t = l - float(l0);
  if (l0 >= levels() - 1) return bilinear(levels() - 1, st, wrap);
  return bilinear(l0, st, wrap) * (1 - t) + bilinear(l0 + 1, st, wrap) * t;
}

}  // namespace radiant
