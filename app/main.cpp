// The `radiant` command line.

#include <iostream>
#include <new>
#include <vector>

#include "commands.h"
#include "radiant/util/short_message.h"

int main(int argc, char** argv) {
  CLI::App app{"Radiant: a physically based renderer (rasterizer, ray tracer, radiosity)", "radiant"};
  app.set_version_flag("--version", std::string("radiant ") + RADIANT_VERSION);
  app.require_subcommand(1);
  const std::vector<radiant::app::Command> commands = {radiant::app::add_render_command(app),
                                                       radiant::app::add_compare_command(app),
                                                       radiant::app::add_scenes_command(app),
                                                       radiant::app::add_show_scene_command(app),
                                                       radiant::app::add_view_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& command : commands)
      if (int code = command(); code >= 0) return code;
  } catch (const std::bad_alloc&) {
    // What the memory estimate does not foresee (a scene's own meshes): one line, not a crash.
    std::cerr << "radiant: error: out of memory; the scene or the render is larger than this machine "
                 "(or its limits) can hold\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radiant: error: " << radiant::short_message(e.what()) << "\n";
    return 1;
  }
  return 0;
}
