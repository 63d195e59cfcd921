// `radiant show-scene NAME`: a built-in scene's JSON, to start a scene file from.

#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.h"
#include "radiant/import/builtin_scenes.h"

namespace radiant::app {

Command add_show_scene_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  CLI::App* show = app.add_subcommand("show-scene", "Print a built-in scene as JSON, to start a scene file from");
  show->add_option("name", *name, "Built-in scene name")->required();
  return [show, name]() -> int {
    if (!*show) return -1;  // not chosen
    const std::string json = builtin_scene_json(*name);
    if (json.empty()) throw std::invalid_argument(*name + ": not a built-in scene");
    std::cout << json;
    return 0;
  };
}

}  // namespace radiant::app
