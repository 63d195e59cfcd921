#pragma once
// The camera samples of one image tile in one progressive pass: pixel by pixel, row by row,
// each pixel's samples from the count it already has up to the pass's target. A sample is
// fully determined by its pixel, index and seed, so images do not depend on the order tiles
// are rendered in.

#include <atomic>
#include <cstdint>
#include <optional>

#include "radiant/scene/camera_rays.h"
#include "radiant/render/trace/accumulator.h"
#include "radiant/render/trace/camera_sample.h"
#include "radiant/render/trace/filter.h"
#include "radiant/render/trace/sampler.h"

namespace radiant::trace {

struct SampleSettings {
  const CameraRays& camera;
  FilterKind filter;
  SamplerKind sampler;
  std::uint64_t seed;
};

class TileSamples {
 public:
  TileSamples(const SampleSettings& settings, const Accumulator& acc, int x0, int x1, int y0, int y1,
              std::uint32_t pass_spp)
      : settings_(settings), acc_(acc), x0_(x0), x1_(x1), y1_(y1), pass_spp_(pass_spp), x_(x0), y_(y0) {
    start_pixel();
  }

  // The next sample of the tile; nullopt when there is none.
  std::optional<CameraSample> next() {
    while (s_ >= pass_spp_) {
      if (++x_ == x1_) {
        x_ = x0_;
        ++y_;
      }
      if (y_ >= y1_) return std::nullopt;
      start_pixel();
    }
    PixelSampler sampler(x_, y_, s_++, settings_.seed, settings_.sampler);
    const Vec2 offset = filter_offset(settings_.filter, sampler.get_2d());
    const float px = float(x_) + 0.5f + offset.x, py = float(y_) + 0.5f + offset.y;
    // The lens takes the next two dimensions only when there is one, so that pinhole images
    // stay what they were.
    const Ray ray = settings_.camera.has_lens() ? settings_.camera.ray(px, py, sampler.get_2d()) : settings_.camera.ray(px, py);
    return CameraSample{acc_.index(x_, y_), sampler, ray};
  }

 private:
  void start_pixel() { s_ = y_ < y1_ ? acc_.count(acc_.index(x_, y_)) : pass_spp_; }

  const SampleSettings& settings_;
  const Accumulator& acc_;
  int x0_, x1_, y1_;
  std::uint32_t pass_spp_;
  int x_, y_;
  std::uint32_t s_ = 0;
};

// Adds a finished sample; NaN, infinite or negative radiance counts as black and is reported.
inline void record_sample(Accumulator& acc, std::size_t pixel, Rgb L, std::atomic<std::uint64_t>& discarded) {
  if (!L.is_finite() || L.min_component() < 0) {
    ++discarded;
    L = Rgb(0);
  }
  acc.add(pixel, L);
}

}  // namespace radiant::trace
