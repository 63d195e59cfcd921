#pragma once
// An image level held as 8-bit codes and a table of what each code decodes to: a third of the
// memory of float texels, for images that were 8-bit files. Texture lookups at the finest level
// are bound by memory traffic (most of a bilinear lookup's time is waiting for its texels), so
// a texel of 4 bytes instead of 12 is most of the speed of a lookup there.
//
// Lossless by construction: a level is stored so only when every channel of every texel is
// exactly, bit for bit, one entry of a table (the 8-bit codes decoded raw, or from sRGB, as
// texture_image.cpp decodes them), so lookups give the same values as the floats would.

#include <cstdint>
#include <optional>
#include <vector>

#include "radiant/image/film.h"

namespace radiant {

class ByteLevel {
 public:
  // The level as codes, or nothing where some value is not an 8-bit code of either table.
  static std::optional<ByteLevel> exactly(const Film& level);

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb at(int x, int y) const {
    const std::uint32_t c = texels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
    return {table_[c & 255u], table_[(c >> 8) & 255u], table_[(c >> 16) & 255u]};
  }

 private:
  ByteLevel(int width, int height, const float* table) : width_(width), height_(height), table_(table) {}
  int width_, height_;
  const float* table_;                // 256 values, static
  std::vector<std::uint32_t> texels_;  // r | g << 8 | b << 16
};

// What 8-bit code k of an image file decodes to, as texture_image.cpp reads it (through 16
// bits, k * 257): raw, and from sRGB.
float decoded_8bit(int k, bool raw);

}  // namespace radiant
