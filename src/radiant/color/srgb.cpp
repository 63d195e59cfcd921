#include "radiant/color/srgb.h"

#include <algorithm>
#include <array>
#include <bit>

namespace radiant {
namespace {

// thresholds[k - 1]: the least float in (0, 1) whose byte is at least k. The byte rises with
// the value, so bisecting the bit patterns of [0, 1] (which order as the floats do) finds it.
std::array<float, 255> byte_thresholds() {
  std::array<float, 255> t{};
  for (int k = 1; k <= 255; ++k) {
    std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // byte(lo) < k <= byte(hi)
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (srgb_encode_8bit(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
    }
    t[std::size_t(k - 1)] = std::bit_cast<float>(hi);
  }
  return t;
}

}  // namespace

std::uint8_t srgb_encode_8bit_fast(float linear) {
  static const std::array<float, 255> thresholds = byte_thresholds();
  if (!(linear > 0)) return 0;  // NaN too, as srgb_encode
  if (linear >= 1) return 255;
  return std::uint8_t(std::upper_bound(thresholds.begin(), thresholds.end(), linear) - thresholds.begin());
}

}  // namespace radiant
