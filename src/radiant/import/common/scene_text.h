#pragma once
// Reading the text of scene files and of the files they name (pbrt Include, Mitsuba
// <include>, Bezier patch files), the same way for every format.

#include <string>

namespace radiant {

// Throws std::runtime_error saying why `path` cannot be read as a file, without its name, for
// the caller to place: "no such file", "not a regular file" (a folder; a FIFO or a device,
// which could be read for ever), or the system's reason.
void require_regular_file(const std::string& path);

// The whole text of the file, after require_regular_file(); std::runtime_error as it says.
std::string read_text_file(const std::string& path);

// read_text_file() for a scene file: SceneError "PATH: cannot open scene file: why".
std::string read_scene_text(const std::string& path);

}  // namespace radiant
