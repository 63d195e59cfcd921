// `radiant scenes`: the names of the built-in scenes, one a line.

#include <iostream>

#include "commands.h"
#include "radiant/import/builtin_scenes.h"

namespace radiant::app {

Command add_scenes_command(CLI::App& app) {
  CLI::App* list = app.add_subcommand("scenes", "List the built-in scenes");
  return [list]() -> int {
    if (!*list) return -1;  // not chosen
    for (const auto& n : builtin_scene_names()) std::cout << n << "\n";
    return 0;
  };
}

}  // namespace radiant::app
