#pragma once
// Box-filtered reduction of a supersampled film: each factor x factor block becomes one pixel.

#include "radiant/image/film.h"

namespace radiant {

// The film's sides must be multiples of `factor` (>= 1).
Film box_downsample(const Film& fine, int factor);

}  // namespace radiant
