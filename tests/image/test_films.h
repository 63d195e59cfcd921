#pragma once
// Small films with known contents for the image tests.

#include "radiant/image/film.h"

namespace radiant::test {

inline Film constant_film(int width, int height, Rgb value) {
  Film film(width, height);
  for (Rgb& p : film.pixels()) p = value;
  return film;
}

// A small image whose every pixel differs, so flips, transposes and channel swaps all show.
inline Film asymmetric_film(int width = 3, int height = 2) {
  Film film(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      film.at(x, y) = {0.1f * float(x + 1), 0.25f * float(y + 1), float(x + 10 * y) / 64.0f};
  return film;
}

}  // namespace radiant::test
