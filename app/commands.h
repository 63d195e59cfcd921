#pragma once
// The subcommands of the `radiant` program. Each registers its options on the CLI and runs
// when chosen; errors are thrown as exceptions and printed by main() as one line.

#include <CLI/CLI.hpp>

#include <functional>

namespace radiant::app {

using Command = std::function<int()>;

Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_scene_commands(CLI::App& app);  // `scenes` and `show-scene`

}  // namespace radiant::app
