#pragma once
// The random numbers of one pixel sample. Each (pixel, sample index, seed) determines its
// numbers, so an image is the same for any thread count or tile order, and a render resumed
// from a checkpoint continues exactly where it stopped.
//   independent: a PCG32 stream per pixel sample;
//   sobol:       Owen-scrambled Sobol (0,2) points per pair of dimensions, shuffled per pair
//                and per pixel: stratified over the pixel's samples, so error falls faster
//                than 1/sqrt(spp) on smooth integrands. Best at power-of-two spp. The
//                first kSobolPairs pairs only; later ones continue the PCG32 stream.

#include <cstdint>

#include "radiant/math/rng.h"
#include "radiant/math/vec.h"
#include "radiant/render/trace/sobol.h"

namespace radiant::trace {

enum class SamplerKind { kIndependent, kSobol };

class PixelSampler {
 public:
  PixelSampler() = default;  // a placeholder, e.g. in an array to be filled
  PixelSampler(int x, int y, std::uint32_t sample_index, std::uint64_t seed,
               SamplerKind kind = SamplerKind::kIndependent)
      : kind_(kind), reversed_index_(reverse_bits(sample_index)),
        pixel_seed_(std::uint32_t(mix_bits(seed ^ ((std::uint64_t(std::uint32_t(y)) << 32) | std::uint32_t(x))))),
        rng_(mix_bits(seed ^ (std::uint64_t(sample_index) << 32)),
             mix_bits((std::uint64_t(std::uint32_t(y)) << 32) | std::uint32_t(x))) {}

  float get_1d() {
    if (kind_ == SamplerKind::kIndependent || dimension_ >= kSobolPairs) return rng_.next_float();
    return owen_sobol_1d(reversed_index_, pair_seeds(pixel_seed_, dimension_++));
  }
  Vec2 get_2d() {
    if (kind_ == SamplerKind::kIndependent || dimension_ >= kSobolPairs) return rng_.next_vec2();
    float x, y;
    owen_sobol_2d(reversed_index_, pair_seeds(pixel_seed_, dimension_++), x, y);
    return {x, y};
  }

 private:
  // Dimension pairs beyond the first kSobolPairs come from the PCG stream: the camera sample
  // and the first two path vertices (2-3 pairs each) are where stratification pays. Measured
  // on the Cornell box at 16 spp (6 seeds): the same RMSE as Sobol in every dimension, ~9%
  // faster (an Owen-scrambled point costs five times the instructions of a PCG draw).
  static constexpr std::uint32_t kSobolPairs = 6;
  SamplerKind kind_ = SamplerKind::kIndependent;
  std::uint32_t reversed_index_ = 0;  // the sample index, bit-reversed once for all dimensions
  std::uint32_t pixel_seed_ = 0;
  std::uint32_t dimension_ = 0;  // pairs of dimensions used so far
  Rng rng_;
};

}  // namespace radiant::trace
