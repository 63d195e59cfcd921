#pragma once
// PCG32 (O'Neill 2014): a small, fast generator with 2^64 period and 2^63 independent
// streams. Every pixel sample seeds its own stream, so images do not depend on thread
// count or tile order.

#include <cstdint>

#include "radiant/math/vec.h"

namespace radiant {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0x853c49e6748fea9bULL, std::uint64_t stream = 0xda3e39cb94b95bdbULL) {
    state_ = 0;
    inc_ = (stream << 1) | 1;
    next_u32();
    state_ += seed;
    next_u32();
  }

  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18) ^ old) >> 27);
    const auto rot = static_cast<std::uint32_t>(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1) & 31));
  }

  // Uniform in [0, 1): 24 random bits, so 1 is never returned.
  float next_float() { return float(next_u32() >> 8) * 0x1p-24f; }
  Vec2 next_vec2() {
    const float a = next_float();
    return {a, next_float()};
  }

 private:
  std::uint64_t state_, inc_;
};

// A 64-bit mix (splitmix64 finaliser) for deriving seeds from pixel coordinates.
constexpr std::uint64_t mix_bits(std::uint64_t v) {
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ULL;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dULL;
  v ^= v >> 33;
  return v;
}

}  // namespace radiant
