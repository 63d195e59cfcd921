// `radiant scenes` and `radiant show-scene NAME`.

#include <iostream>
#include <memory>

#include "commands.h"
#include "radiant/import/builtin_scenes.h"

namespace radiant::app {

Command add_scene_commands(CLI::App& app) {
  CLI::App* list = app.add_subcommand("scenes", "List the built-in scenes");
  auto name = std::make_shared<std::string>();
  CLI::App* show = app.add_subcommand("show-scene", "Print a built-in scene as JSON, to start a scene file from");
  show->add_option("name", *name, "Built-in scene name")->required();
  return [list, show, name]() -> int {
    if (*list) {
      for (const auto& n : builtin_scene_names()) std::cout << n << "\n";
      return 0;
    }
    if (*show) {
      const std::string json = builtin_scene_json(*name);
      if (json.empty()) throw std::invalid_argument(*name + ": not a built-in scene");
      std::cout << json;
      return 0;
    }
    return -1;  // not chosen
  };
}

}  // namespace radiant::app
