#pragma once
// Adaptive subdivision driven by the solution (Cohen et al. 1986): solve on the patches, split
// the elements across whose edges the radiosity jumps (shadow boundaries, corners, the bright
// pool under a light), and find the new elements' radiosity, a given number of times: by
// gathering from the patches' radiosity (regather(), cheap: one form-factor row per new
// element), or by solving again from scratch (patches keep shooting; only the receivers are
// finer, so a solve costs the same number of shots, each over more elements).

#include <cstddef>
#include <vector>

#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/solver.h"

namespace radiant::radiosity {

struct RefinementOptions {
  int passes = 0;           // 0: the uniform mesh only
  // Split both elements of an edge whose luminances differ by more than this fraction of the
  // mean luminance of the scene's reflected radiosity (so dark corners are not refined for
  // differences nobody sees).
  double threshold = 0.1;
  int max_level = 4;        // splits below the patch
  std::size_t max_elements = 200000;
  bool resolve = false;     // solve from scratch after each split instead of regathering
};

// One flag per element: the elements whose radiosity differs from an edge neighbour's by more
// than the threshold; when the budget allows fewer, the largest differences first.
std::vector<bool> elements_to_split(const Elements& elements, const std::vector<Rgb>& radiosity,
                                    const RefinementOptions& options);

// solve(), then passes x (split, regather or solve again). `elements` is refined in place.
Solution solve_adaptive(Elements& elements, const SolveOptions& solve_options, const RefinementOptions& options);

}  // namespace radiant::radiosity
