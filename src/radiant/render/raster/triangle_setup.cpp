#include "radiant/render/raster/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace radiant::raster {
namespace {

// floor(a / b) and ceil(a / b) for b > 0 and any sign of a.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// The nearest integer (ties to even), inline: std::lround is a library call, and it was 6% of
// a million-triangle frame. Any rounding that is a function of the coordinate alone keeps
// shared edges watertight.
std::int32_t round_to_int(float x) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(x));
#else
  return static_cast<std::int32_t>(std::lrint(x));
#endif
}

// With y down and positive double area, an edge i -> j is a top edge when it is horizontal
// and runs to the right, and a left edge when it runs upwards.
bool is_top_left(std::int64_t dx, std::int64_t dy) { return (dy == 0 && dx > 0) || dy < 0; }

}  // namespace

bool setup_triangle(const std::array<Vec4, 3>& clip, int width, int height, SetupTriangle& t,
                    bool& reordered) {
  const float half_w = 0.5f * float(width), half_h = 0.5f * float(height);
  for (int v = 0; v < 3; ++v) {
    const float iw = 1.0f / clip[v].w;
    const float sx = (clip[v].x * iw + 1) * half_w;
    const float sy = (1 - clip[v].y * iw) * half_h;
    t.x[v] = round_to_int(sx * float(kSubpixelOne));
    t.y[v] = round_to_int(sy * float(kSubpixelOne));
    t.inv_w[v] = iw;
  }
  t.double_area = (std::int64_t(t.x[1]) - t.x[0]) * (std::int64_t(t.y[2]) - t.y[0]) -
                  (std::int64_t(t.x[2]) - t.x[0]) * (std::int64_t(t.y[1]) - t.y[0]);
  if (t.double_area == 0) return false;
  reordered = t.double_area < 0;
  if (reordered) {
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
    std::swap(t.inv_w[1], t.inv_w[2]);
    t.double_area = -t.double_area;
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    t.bias[k] = is_top_left(std::int64_t(t.x[j]) - t.x[i], std::int64_t(t.y[j]) - t.y[i]) ? 0 : -1;
  }
  // Pixel x has its centre at x * 256 + 128 in fixed point.
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t lo_x = std::min({t.x[0], t.x[1], t.x[2]}), hi_x = std::max({t.x[0], t.x[1], t.x[2]});
  const std::int64_t lo_y = std::min({t.y[0], t.y[1], t.y[2]}), hi_y = std::max({t.y[0], t.y[1], t.y[2]});
  t.min_x = static_cast<std::int32_t>(std::max<std::int64_t>(0, ceil_div(lo_x - half, kSubpixelOne)));
  t.max_x = static_cast<std::int32_t>(std::min<std::int64_t>(width - 1, floor_div(hi_x - half, kSubpixelOne)));
  t.min_y = static_cast<std::int32_t>(std::max<std::int64_t>(0, ceil_div(lo_y - half, kSubpixelOne)));
  t.max_y = static_cast<std::int32_t>(std::min<std::int64_t>(height - 1, floor_div(hi_y - half, kSubpixelOne)));
  return t.min_x <= t.max_x && t.min_y <= t.max_y;
}

}  // namespace radiant::raster
