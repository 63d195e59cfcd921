#pragma once
// Film: the linear radiance of every pixel, row-major from the top-left pixel.
// Renderers write radiance here; image writers apply exposure, tone mapping and encoding.

#include <cstddef>
#include <vector>

#include "radiant/color/rgb.h"

namespace radiant {

class Film {
 public:
  Film() = default;
  Film(int width, int height) : width_(width), height_(height), pixels_(std::size_t(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb& at(int x, int y) { return pixels_[std::size_t(y) * width_ + x]; }
  const Rgb& at(int x, int y) const { return pixels_[std::size_t(y) * width_ + x]; }
  std::vector<Rgb>& pixels() { return pixels_; }
  const std::vector<Rgb>& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;
};

}  // namespace radiant
