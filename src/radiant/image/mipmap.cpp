#include "radiant/image/mipmap.h"

#include <algorithm>
#include <cmath>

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
  // Each axis wrapped once, the four texels read directly.
  const int xa = wrapped(x0, f.width(), wrap), xb = wrapped(x0 + 1, f.width(), wrap);
  const int ya = wrapped(y0, f.height(), wrap), yb = wrapped(y0 + 1, f.height(), wrap);
  return (f.at(xa, ya) * (1 - tx) + f.at(xb, ya) * tx) * (1 - ty) + (f.at(xa, yb) * (1 - tx) + f.at(xb, yb) * tx) * ty;
}

Rgb MipMap::trilinear(Vec2 st, float width, TextureWrap wrap) const { return trilinear_probes(st, {0, 0}, 1, width, wrap); }

Rgb MipMap::trilinear_probes(Vec2 first, Vec2 step, int n, float width, TextureWrap wrap) const {
  // Level l has texels 2^l times the finest's: the level whose texel matches the footprint.
  const float texels = width * float(std::max(levels_[0].width(), levels_[0].height()));
  int l0 = 0;
  float t = 0;
  if (texels > 1) {
    const float l = std::min(std::log2(texels), float(levels() - 1));
    l0 = std::min(int(l), levels() - 1);
    t = l0 == levels() - 1 ? 0 : l - float(l0);
  }
  Rgb sum(0);
  Vec2 st = first;
  for (int i = 0; i < n; ++i, st = st + step) {
    sum += bilinear(l0, st, wrap) * (1 - t);
    if (t > 0) sum += bilinear(l0 + 1, st, wrap) * t;
  }
  return n == 1 ? sum : sum * (1 / float(n));
}

}  // namespace radiant
