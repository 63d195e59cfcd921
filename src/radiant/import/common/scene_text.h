#pragma once
// Reading a scene file's text, the same way for every format.

#include <string>

namespace radiant {

// The whole text of the file. Throws SceneError naming it when it does not exist, is not a
// regular file (a folder; a FIFO or a device, which could be read for ever) or cannot be read.
std::string read_scene_text(const std::string& path);

}  // namespace radiant
