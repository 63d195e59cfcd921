#include "radiant/image/sanitize.h"

#include <cmath>

namespace radiant {

namespace {
float finite_or_zero(float v) { return std::isfinite(v) ? v : 0.0f; }
}  // namespace

std::size_t zero_nonfinite(std::vector<Rgb>& pixels) {
  std::size_t bad_pixels = 0;
  for (Rgb& p : pixels) {
    if (p.is_finite()) continue;
    ++bad_pixels;
    p = {finite_or_zero(p.r), finite_or_zero(p.g), finite_or_zero(p.b)};
  }
  return bad_pixels;
}

}  // namespace radiant
