#pragma once
// sRGB transfer function (IEC 61966-2-1): linear [0,1] <-> encoded [0,1].

#include <cmath>
#include <cstdint>

namespace radiant {

inline float srgb_encode(float linear) {
  if (!(linear > 0)) return 0;  // also maps NaN to 0
  if (linear >= 1) return 1;
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
}

inline float srgb_decode(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

inline std::uint8_t srgb_encode_8bit(float linear) {
  return static_cast<std::uint8_t>(std::lround(srgb_encode(linear) * 255.0f));
}

// The same byte for every float, without a pow: a binary search of the 255 linear values at
// which the byte steps up (found once from srgb_encode_8bit itself, so the two cannot differ).
// Image writers and the viewer encode every pixel with it.
std::uint8_t srgb_encode_8bit_fast(float linear);

}  // namespace radiant
