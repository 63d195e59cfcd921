#pragma once
// The subcommands of the `radiant` program, one a file. Each registers its options on the CLI
// and runs when chosen (returning -1 when it was not); errors are thrown as exceptions and
// printed by main() as one line.

#include <CLI/CLI.hpp>

#include <functional>

namespace radiant::app {

using Command = std::function<int()>;

Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_scenes_command(CLI::App& app);
Command add_show_scene_command(CLI::App& app);
Command add_view_command(CLI::App& app);

}  // namespace radiant::app
