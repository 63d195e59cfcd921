#pragma once
// Scenes built into the program, so that it renders something useful with no files at all.
// Each is JSON text (the documented scene format) parsed by the ordinary loader, so a user can
// print one with builtin_scene_json() and start their own scene from it.

#include <optional>
#include <string>
#include <vector>

#include "radiant/scene/scene.h"

namespace radiant {

// The names of the built-in scenes, e.g. "cornell".
std::vector<std::string> builtin_scene_names();

// The scene of that name, or nothing if there is none.
std::optional<Scene> builtin_scene(const std::string& name);

// The JSON text of the built-in scene; empty if there is none of that name.
std::string builtin_scene_json(const std::string& name);

}  // namespace radiant
