#pragma once
// The text of the built-in scenes: every scenes/builtin/NAME.json, compiled into the program
// at build time (see cmake/embed_builtin_scenes.cmake), so it renders with no files around it.

#include <span>
#include <string_view>

namespace radiant {

struct BuiltinSceneText {
  std::string_view name;
  std::string_view json;
};

// Sorted by name. Defined in the generated builtin_scene_data.cpp.
std::span<const BuiltinSceneText> builtin_scene_texts();

}  // namespace radiant
