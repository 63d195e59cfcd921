#pragma once
// Keeps NaN and infinity out of image files: a single bad sample would otherwise poison every
// downstream filter, metric or viewer that reads the file.

#include <cstddef>
#include <vector>

#include "radiant/color/rgb.h"

namespace radiant {

// Sets every non-finite channel to 0 and returns how many pixels had at least one.
std::size_t zero_nonfinite(std::vector<Rgb>& pixels);

}  // namespace radiant
