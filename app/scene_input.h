#pragma once
// What the render and view commands share about their input: the scene argument (a built-in
// scene's name or a file) and --size.

#include <string>
#include <vector>

#include "radiant/scene/scene.h"

namespace radiant::app {

// "WxH" with both sides in [1, kMaxImageSide]; throws std::invalid_argument naming --size.
void parse_size(const std::string& text, int& width, int& height);

// A built-in scene, or the file `name`, its import's warnings printed one a line. `read` gets
// every file the import read (the scene, its includes, meshes and maps). Confined, the import
// refuses every file outside the scene's folder.
Scene load(const std::string& name, bool confined, std::vector<std::string>& read);

}  // namespace radiant::app
