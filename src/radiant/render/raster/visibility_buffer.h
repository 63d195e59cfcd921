#pragma once
// The output of rasterization: for every pixel, the nearest surface and where on it.
// Shading happens afterwards, once per pixel (deferred), whatever the depth complexity.

#include <cstdint>
#include <limits>
#include <vector>

#include "radiant/math/vec.h"
#include "radiant/util/huge_page_allocator.h"

namespace radiant::raster {

inline constexpr std::uint32_t kNoPrimitive = std::numeric_limits<std::uint32_t>::max();

struct VisibilityBuffer {
  int width = 0, height = 0;
  // Depth as 1/w (w = view depth): larger is nearer, 0 is empty. Like reversed-z, it keeps
  // float precision uniform in relative terms at every distance.
  std::vector<float, HugePageAllocator<float>> inv_w;
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> primitive;  // triangle id, or kNoPrimitive
  // Perspective-correct barycentric weights of the triangle's vertices 1 and 2
  // (vertex 0 has 1 - x - y), relative to the source triangle even when it was clipped.
  std::vector<Vec2, HugePageAllocator<Vec2>> weights;

  VisibilityBuffer() = default;
  VisibilityBuffer(int w, int h)
      : width(w), height(h), inv_w(std::size_t(w) * h, 0.0f),
        primitive(std::size_t(w) * h, kNoPrimitive), weights(std::size_t(w) * h) {}
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

}  // namespace radiant::raster
