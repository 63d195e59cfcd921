#pragma once
// Reading bicubic Bezier patches from a file.
//
// Patch file format (the one of Newell's teapot data as posted in 1991):
//   line 1: the number of patches P
//   P lines: 16 comma-separated 1-based control-point indices, row by row (4 x 4)
//   then: the number of control points V
//   V lines: x,y,z
// Blank lines are skipped; spaces around the commas are allowed.

#include <string>

#include "radiant/geometry/bezier.h"

namespace radiant {

// Parses the text of a patch file; SceneError naming source_name and the line on any problem.
BezierPatches parse_bezier_patches(const std::string& text, const std::string& source_name);
// Reads and parses a patch file (SceneError naming it if missing or malformed).
BezierPatches load_bezier_file(const std::string& path);

}  // namespace radiant
