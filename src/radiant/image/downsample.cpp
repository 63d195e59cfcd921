#include "radiant/image/downsample.h"

#include <tbb/parallel_for.h>

namespace radiant {

Film box_downsample(const Film& fine, int s) {
  Film out(fine.width() / s, fine.height() / s);
  const float weight = 1.0f / float(s * s);
  tbb::parallel_for(0, out.height(), [&](int y) {
    for (int x = 0; x < out.width(); ++x) {
      Rgb sum(0);
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) sum += fine.at(x * s + i, y * s + j);
      out.at(x, y) = sum * weight;
    }
  });
  return out;
}

}  // namespace radiant
