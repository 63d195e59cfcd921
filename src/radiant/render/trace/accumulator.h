#pragma once
// Running sums of radiance samples per pixel, with each pixel's own sample count, so that a
// render stopped mid-pass still averages correctly, and a checkpoint resumes exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/image/film.h"

namespace radiant::trace {

// The most samples a pixel of a checkpoint may hold (a thousand times more than any render
// takes, far from the 32-bit count's end).
inline constexpr std::uint32_t kMaxCheckpointSpp = 1u << 30;

class Accumulator {
 public:
  Accumulator(int width, int height)
      : width_(width), height_(height), sums_(std::size_t(width) * height), counts_(std::size_t(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t index(int x, int y) const { return std::size_t(y) * width_ + x; }
  void add(std::size_t i, Rgb sample) { sums_[i] += sample; ++counts_[i]; }
  std::uint32_t count(std::size_t i) const { return counts_[i]; }
  std::uint64_t total_samples() const;
  Film film() const;  // mean per pixel; pixels with no sample are black

  // Binary checkpoint, written atomically. `fingerprint` identifies the scene and settings;
  // load() refuses a checkpoint made for another one.
  void save(const std::string& path, std::uint64_t fingerprint) const;
  static Accumulator load(const std::string& path, std::uint64_t fingerprint, int width, int height);

 private:
  int width_, height_;
  std::vector<Rgb> sums_;
  std::vector<std::uint32_t> counts_;
};

}  // namespace radiant::trace
