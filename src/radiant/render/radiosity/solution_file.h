#pragma once
// A radiosity solution saved to disk, so that other views of the same scene need no new
// solve (`--save-solution`, `--load-solution`). The solution is view-independent; it is only
// valid for the same elements, which the file checks by count, element size and total area.
// An adaptively refined solution also stores which elements each refinement pass split, so
// that loading replays the refinement on the freshly meshed scene. How the solve ended (its
// steps, unshot fraction, and whether it was interrupted) is kept with it.

#include <string>

#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/solver.h"

namespace radiant::radiosity {

// Written atomically (temporary file, then rename).
void save_solution(const std::string& path, const Elements& elements, const Solution& solution);
// `elements` must come straight from make_elements(); the file's refinement is applied to it.
// Throws std::runtime_error naming the file if it is unreadable, truncated, or was made for
// other elements.
Solution load_solution(const std::string& path, Elements& elements);

}  // namespace radiant::radiosity
