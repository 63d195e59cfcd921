#include "radiant/image/byte_level.h"

#include <array>
#include <cmath>
#include <cstring>

#include "radiant/color/srgb.h"

namespace radiant {

namespace {

using Table = std::array<float, 256>;

const Table& table_of(bool raw) {
  static const Table tables[2] = {[] {
                                    Table t;
                                    for (int k = 0; k < 256; ++k) t[std::size_t(k)] = decoded_8bit(k, false);
                                    return t;
                                  }(),
                                  [] {
                                    Table t;
                                    for (int k = 0; k < 256; ++k) t[std::size_t(k)] = decoded_8bit(k, true);
                                    return t;
                                  }()};
  return tables[raw ? 1 : 0];
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The code whose table entry is v exactly, or -1. The nearest code by the table's inverse,
// and its neighbours, for rounding in the inverse.
int code_of(float v, const Table& t, bool raw) {
  if (!(v >= 0 && v <= 1)) return -1;
  const int guess = int(std::lround((raw ? v : srgb_encode(v)) * 255));
  for (int k = std::max(0, guess - 1); k <= std::min(255, guess + 1); ++k)
    if (same_bits(t[std::size_t(k)], v)) return k;
  return -1;
}

}  // namespace

float decoded_8bit(int k, bool raw) {
  const float encoded = float(k * 257) / 65535.0f;
  return raw ? encoded : srgb_decode(encoded);
}

std::optional<ByteLevel> ByteLevel::exactly(const Film& level) {
  if (level.pixels().empty()) return std::nullopt;
  for (const bool raw : {true, false}) {
    const Table& t = table_of(raw);
    ByteLevel out(level.width(), level.height(), t.data());
    out.texels_.reserve(level.pixels().size());
    bool exact = true;
    for (const Rgb& p : level.pixels()) {
      const int r = code_of(p.r, t, raw), g = code_of(p.g, t, raw), b = code_of(p.b, t, raw);
      if (r < 0 || g < 0 || b < 0) {
        exact = false;
        break;
      }
      out.texels_.push_back(std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16);
    }
    if (exact) return out;
  }
  return std::nullopt;
}

}  // namespace radiant
