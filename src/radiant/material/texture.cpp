#include "radiant/material/texture.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "radiant/util/visit.h"

namespace radiant {

namespace {

// floor(x) without a libm call (SSE2 has no rounding instruction): exact for |x| < 2^52,
// and the checkerboard's coordinates are far smaller.
double fast_floor(double x) {
  if (!(std::abs(x) < 4.5e15)) return std::floor(x);
  const double t = double(static_cast<long long>(x));
  return t > x ? t - 1 : t;
}

// The integral from 0 to x of the square wave of period 1 that is 0 on [0, 0.5) and 1 on
// [0.5, 1): floor(2x) mod 2, one axis of the checkerboard.
double square_wave_integral(double x) {
  const double whole = fast_floor(x);
  return whole / 2 + std::max(x - whole - 0.5, 0.0);
}

// The square wave's mean over [x - w/2, x + w/2] (its value at x for w = 0).
double square_wave_mean(double x, double w) {
  if (w <= 0) return x - fast_floor(x) >= 0.5 ? 1 : 0;
  return (square_wave_integral(x + w / 2) - square_wave_integral(x - w / 2)) / w;
}

Rgb eval_checker(const CheckerTexture& t, Vec2 uv, const UvFootprint& f) {
  const Vec2 p = t.to_uv.apply(uv);
  const Vec2 major = t.to_uv.apply_linear(f.major), minor = t.to_uv.apply_linear(f.minor);
  const double wu = std::abs(major.x) + std::abs(minor.x), wv = std::abs(major.y) + std::abs(minor.y);
  // The squares are the two waves' exclusive or; over a box the waves' means are
  // independent, so the mean of the xor is a + b - 2ab.
  const double a = square_wave_mean(p.x, wu), b = square_wave_mean(p.y, wv);
  const float odd = float(a + b - 2 * a * b);
  return t.color0 * (1 - odd) + t.color1 * odd;
}

Rgb eval_image(const ImageTexture& t, Vec2 uv, const UvFootprint& f) {
  const Vec2 p = t.to_uv.apply(uv);
  const Vec2 st{p.x, 1 - p.y};  // images are stored top row first
  switch (t.filter) {
    case TextureFilter::kNearest: return t.image->nearest(0, st, t.wrap) * t.scale;
    case TextureFilter::kBilinear: return t.image->bilinear(0, st, t.wrap) * t.scale;
    case TextureFilter::kTrilinear:
    default: {
      if (f.coarse) {  // one bilinear lookup in the level whose texels are nearest the footprint
        const float scale = std::sqrt(std::abs(t.to_uv.a * t.to_uv.e - t.to_uv.b * t.to_uv.d));
        const float texels = f.major.x * scale * float(std::max(t.image->width(0), t.image->height(0)));
        // round(log2 texels) = floor(log2(texels sqrt 2)): the exponent, with no logarithm.
        const int level = texels > 1 ? std::min(std::ilogb(texels * 1.41421356f), t.image->levels() - 1) : 0;
        return t.image->bilinear(level, st, t.wrap) * t.scale;
      }
      // In st, v runs down: the axes' v components change sign.
      Vec2 major = t.to_uv.apply_linear(f.major), minor = t.to_uv.apply_linear(f.minor);
      major.y = -major.y;
      minor.y = -minor.y;
      float long_side = std::sqrt(major.x * major.x + major.y * major.y);
      float short_side = std::sqrt(minor.x * minor.x + minor.y * minor.y);
      if (short_side > long_side) {
        std::swap(major, minor);
        std::swap(long_side, short_side);
      }
      // Probes closer than a texel of the finest level add nothing to their bilinear lookups
      // there: the minor axis counts as at least one texel (a magnified texture, whose
      // footprint is inside one texel, is one bilinear lookup).
      const float texel = 1 / float(std::max(t.image->width(0), t.image->height(0)));
      const float minor_or_texel = std::max(short_side, texel);
      const int probes = std::clamp(int(std::ceil(long_side / minor_or_texel)), 1, 8);
      const float width = std::max(short_side, long_side / float(probes));
      const float spacing = 1 / float(probes);
      return t.image->trilinear_probes(st + major * (0.5f * spacing - 0.5f), major * spacing, probes, width, t.wrap,
                                       f.choice) *
             t.scale;
    }
  }
}

Rgb mix(Rgb a, Rgb b, Rgb amount) {
  const float t = (amount.r + amount.g + amount.b) / 3;
  return a * (1 - t) + b * t;
}

Rgb channel_of(Rgb c, int channel) { return Rgb(channel == 0 ? c.r : channel == 1 ? c.g : c.b); }

}  // namespace

Texture scale_texture(std::shared_ptr<const TextureNode> a, std::shared_ptr<const TextureNode> b) {
  const auto* ca = std::get_if<ConstantTexture>(&a->texture);
  const auto* cb = std::get_if<ConstantTexture>(&b->texture);
  if (!ca && !cb) return ScaleTexture{std::move(a), std::move(b)};
  const Rgb factor = ca ? ca->value : cb->value;
  Texture other = ca ? b->texture : a->texture;
  if (auto* c = std::get_if<ConstantTexture>(&other)) c->value = c->value * factor;
  else if (auto* k = std::get_if<CheckerTexture>(&other)) k->color0 = k->color0 * factor, k->color1 = k->color1 * factor;
  else if (auto* i = std::get_if<ImageTexture>(&other)) i->scale = i->scale * factor;
  else return ScaleTexture{std::move(a), std::move(b)};
  return other;
}

Rgb eval_texture(const Texture& texture, Vec2 uv, const UvFootprint& width) {
  return switch_visit(
      [&](const auto& t) -> Rgb {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, ConstantTexture>) return t.value;
        else if constexpr (std::is_same_v<T, CheckerTexture>) return eval_checker(t, uv, width);
        else if constexpr (std::is_same_v<T, ImageTexture>) return eval_image(t, uv, width);
        else if constexpr (std::is_same_v<T, ScaleTexture>)
          return eval_texture(t.a->texture, uv, width) * eval_texture(t.b->texture, uv, width);
        else if constexpr (std::is_same_v<T, ChannelTexture>) return channel_of(eval_texture(t.source->texture, uv, width), t.channel);
        else return mix(eval_texture(t.a->texture, uv, width), eval_texture(t.b->texture, uv, width),
                        eval_texture(t.amount->texture, uv, width));
      },
      texture);
}

std::uint64_t texture_lookups(const Texture& texture, std::uint64_t cap) {
  std::uint64_t n = 0;
  auto add = [&](const std::shared_ptr<const TextureNode>& part) {
    if (n <= cap) n += texture_lookups(part->texture, cap - n);
  };
  if (const auto* s = std::get_if<ScaleTexture>(&texture)) {
    add(s->a);
    add(s->b);
  } else if (const auto* m = std::get_if<MixTexture>(&texture)) {
    add(m->a);
    add(m->b);
    add(m->amount);
  } else if (const auto* c = std::get_if<ChannelTexture>(&texture)) {
    add(c->source);
  } else {
    n = 1;
  }
  return std::min(n, cap + 1);
}

Rgb texture_mean(const Texture& texture) {
  return switch_visit(
      [&](const auto& t) -> Rgb {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, ConstantTexture>) return t.value;
        else if constexpr (std::is_same_v<T, CheckerTexture>) return (t.color0 + t.color1) * 0.5f;
        else if constexpr (std::is_same_v<T, ImageTexture>) return t.image->mean() * t.scale;
        else if constexpr (std::is_same_v<T, ScaleTexture>) return texture_mean(t.a->texture) * texture_mean(t.b->texture);
        else if constexpr (std::is_same_v<T, ChannelTexture>) return channel_of(texture_mean(t.source->texture), t.channel);
        else return mix(texture_mean(t.a->texture), texture_mean(t.b->texture), texture_mean(t.amount->texture));
      },
      texture);
}

}  // namespace radiant
