#pragma once
// Reading the text of scene files and of the files they name (pbrt Include, Mitsuba
// <include>, Bezier patch files), the same way for every format.

#include <cstdint>
#include <string>

#include "radiant/util/regular_file.h"  // require_regular_file, which read_text_file applies

namespace radiant {

// The largest scene text file read (JSON, pbrt, Mitsuba, and the files they include): reading
// one means holding it, and its parse, in memory. Scenes larger than this keep their meshes in
// mesh files (PLY, OBJ), which have no such limit.
inline constexpr std::uintmax_t kMaxSceneTextBytes = std::uintmax_t(512) << 20;

// The whole text of the file, after require_regular_file(); std::runtime_error as it says,
// and for a file larger than kMaxSceneTextBytes (saying its size).
std::string read_text_file(const std::string& path);

// read_text_file() for a scene file: SceneError "PATH: cannot open scene file: why".
std::string read_scene_text(const std::string& path);

}  // namespace radiant
