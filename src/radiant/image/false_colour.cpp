#include "radiant/image/false_colour.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace radiant {

Rgb false_colour(float t) {
  t = t > 0 ? std::min(t, 1.0f) : 0.0f;  // NaN: 0
  return {std::clamp(2 * t - 0.5f, 0.0f, 1.0f), std::clamp(2 - std::abs(4 * t - 2), 0.0f, 1.0f), std::clamp(1 - 2 * t, 0.0f, 1.0f)};
}

Film false_colour_luminance(const Film& film, float lo, float hi) {
  Film out(film.width(), film.height());
  const float a = std::log10(lo), span = std::log10(hi) - a;
  for (std::size_t i = 0; i < film.pixels().size(); ++i) {
    const float y = film.pixels()[i].luminance();
    out.pixels()[i] = false_colour(y > 0 && span > 0 ? (std::log10(y) - a) / span : 0.0f);
  }
  return out;
}

Film false_colour_difference(const Film& a, const Film& b) {
  if (a.width() != b.width() || a.height() != b.height()) throw std::invalid_argument("the images differ in size");
  Film out(a.width(), a.height());
  float largest = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    largest = std::max(largest, std::abs((a.pixels()[i] - b.pixels()[i]).luminance()));
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    out.pixels()[i] = false_colour(largest > 0 ? std::abs((a.pixels()[i] - b.pixels()[i]).luminance()) / largest : 0.0f);
  return out;
}

}  // namespace radiant
