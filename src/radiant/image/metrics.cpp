#include "radiant/image/metrics.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace radiant {

namespace {

constexpr int kChannels = 3;

std::string size_text(const Film& f) { return std::to_string(f.width()) + "x" + std::to_string(f.height()); }

void require_comparable(const Film& a, const Film& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw std::invalid_argument("cannot compare images of different sizes (" + size_text(a) + " and " +
                                size_text(b) + ")");
  if (a.pixels().empty()) throw std::invalid_argument("cannot compare empty images");
}

// Mean over every channel of every pixel of `per_channel(a, b)`.
template <typename PerChannel>
double mean_over_channels(const Film& a, const Film& b, PerChannel per_channel) {
  require_comparable(a, b);
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    for (int c = 0; c < kChannels; ++c)
      sum += per_channel(double(a.pixels()[i][c]), double(b.pixels()[i][c]));
  return sum / (double(a.pixels().size()) * kChannels);
}

double mse(const Film& a, const Film& b) {
  return mean_over_channels(a, b, [](double x, double y) { return (x - y) * (x - y); });
}

}  // namespace

double rmse(const Film& a, const Film& b) { return std::sqrt(mse(a, b)); }

double mean_relative_error(const Film& test, const Film& reference, double epsilon) {
  return mean_over_channels(test, reference, [epsilon](double t, double r) {
    return std::abs(t - r) / (std::abs(r) + epsilon);
  });
}

double psnr(const Film& a, const Film& b, double peak) {
  const double error = mse(a, b);
  if (error == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(peak * peak / error);
}

double mean_luminance(const Film& film) {
  if (film.pixels().empty()) throw std::invalid_argument("mean luminance of an empty image");
  double sum = 0;
  for (const Rgb& p : film.pixels()) sum += double(p.luminance());
  return sum / double(film.pixels().size());
}

Rgb region_mean(const Film& film, const PixelRect& rect) {
  const bool inside = rect.width > 0 && rect.height > 0 && rect.x >= 0 && rect.y >= 0 &&
                      rect.x + rect.width <= film.width() && rect.y + rect.height <= film.height();
  if (!inside)
    throw std::invalid_argument("region " + std::to_string(rect.width) + "x" + std::to_string(rect.height) +
                                " at (" + std::to_string(rect.x) + "," + std::to_string(rect.y) +
                                ") is empty or outside the " + size_text(film) + " image");
  double sum[kChannels] = {0, 0, 0};
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x)
      for (int c = 0; c < kChannels; ++c) sum[c] += double(film.at(x, y)[c]);
  const double count = double(rect.width) * double(rect.height);
  return {float(sum[0] / count), float(sum[1] / count), float(sum[2] / count)};
}

}  // namespace radiant
