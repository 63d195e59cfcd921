#pragma once
// Reading the text of scene files and of the files they name (pbrt Include, Mitsuba
// <include>, Bezier patch files), the same way for every format.

#include <cstdint>
#include <string>

namespace radiant {

// The largest scene text file read (JSON, pbrt, Mitsuba, and the files they include): reading
// one means holding it, and its parse, in memory. Scenes larger than this keep their meshes in
// mesh files (PLY, OBJ), which have no such limit.
inline constexpr std::uintmax_t kMaxSceneTextBytes = std::uintmax_t(512) << 20;

// Throws std::runtime_error saying why `path` cannot be read as a file, without its name, for
// the caller to place: "no such file", "not a regular file" (a folder; a FIFO or a device,
// which could be read for ever), or the system's reason.
void require_regular_file(const std::string& path);

// The whole text of the file, after require_regular_file(); std::runtime_error as it says,
// and for a file larger than kMaxSceneTextBytes (saying its size).
std::string read_text_file(const std::string& path);

// read_text_file() for a scene file: SceneError "PATH: cannot open scene file: why".
std::string read_scene_text(const std::string& path);

}  // namespace radiant
