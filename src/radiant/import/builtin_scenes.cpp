#include "radiant/import/builtin_scenes.h"

#include "radiant/import/builtin_scene_text.h"
#include "radiant/import/scene_loader.h"

namespace radiant {

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const auto& s : builtin_scene_texts()) names.emplace_back(s.name);
  return names;
}

std::string builtin_scene_json(const std::string& name) {
  for (const auto& s : builtin_scene_texts())
    if (s.name == name) return std::string(s.json);
  return {};
}

std::optional<Scene> builtin_scene(const std::string& name) {
  const std::string json = builtin_scene_json(name);
  if (json.empty()) return std::nullopt;
  // Built-ins name no mesh files, so no base directory is needed.
  return load_scene_json(json, "builtin:" + name, "");
}

}  // namespace radiant
