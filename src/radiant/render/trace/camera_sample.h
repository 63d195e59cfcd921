#pragma once
// One camera sample: the pixel it counts for, its random numbers and its camera ray.

#include <cstddef>

#include "radiant/math/ray.h"
#include "radiant/render/trace/sampler.h"

namespace radiant::trace {

struct CameraSample {
  std::size_t pixel = 0;  // index into the accumulator
  PixelSampler sampler;
  Ray ray;
};

}  // namespace radiant::trace
