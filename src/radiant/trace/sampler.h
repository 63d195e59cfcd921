#pragma once
// The random numbers of one pixel sample. Each (pixel, sample index, seed) has its own
// stream, so an image is the same for any thread count or tile order, and a render resumed
// from a checkpoint continues exactly where it stopped.

#include <cstdint>

#include "radiant/math/rng.h"
#include "radiant/math/vec.h"

namespace radiant::trace {

class PixelSampler {
 public:
  PixelSampler(int x, int y, std::uint32_t sample_index, std::uint64_t seed)
      : rng_(mix_bits(seed ^ (std::uint64_t(sample_index) << 32)),
             mix_bits((std::uint64_t(std::uint32_t(y)) << 32) | std::uint32_t(x))) {}

  float get_1d() { return rng_.next_float(); }
  Vec2 get_2d() { return rng_.next_vec2(); }

 private:
  Rng rng_;
};

}  // namespace radiant::trace
