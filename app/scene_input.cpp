#include "scene_input.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "radiant/import/builtin_scenes.h"
#include "radiant/import/scene_loader.h"

namespace radiant::app {

// "WxH" with both sides in [1, kMaxImageSide].
void parse_size(const std::string& text, int& width, int& height) {
  const std::string usage = "--size: expected WIDTHxHEIGHT, e.g. 640x480, got '" + text + "'";
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) throw std::invalid_argument(usage);
  long w = 0, h = 0;
  std::size_t end_w = 0, end_h = 0;
  try {
    w = std::stol(text.substr(0, x), &end_w);
    h = std::stol(text.substr(x + 1), &end_h);
  } catch (const std::exception&) {
    throw std::invalid_argument(usage);
  }
  if (end_w != x || end_h != text.size() - x - 1) throw std::invalid_argument(usage);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw std::invalid_argument("--size: each side must be between 1 and " + std::to_string(kMaxImageSide) +
                                ", got '" + text + "'");
  width = int(w);
  height = int(h);
}

Scene load(const std::string& name, bool confined, std::vector<std::string>& read) {
  if (auto builtin = builtin_scene(name)) return std::move(*builtin);
  std::error_code status_error;
  const bool exists = std::filesystem::exists(std::filesystem::symlink_status(name, status_error));
  if (status_error && status_error != std::errc::no_such_file_or_directory)
    throw std::invalid_argument(name + ": cannot read the scene: " + status_error.message());
  if (!exists) {
    std::string names;
    for (const auto& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument(name + ": no such file, and not a built-in scene (" + names + ")");
  }
  // The library reports; the command line says it, one line per warning, also when the
  // load then fails (a warning may explain the error).
  ImportReport report;
  if (confined) report.set_access(FileAccess::confined_to(folder_of_scene(name).string()));
  auto say = [&report] {
    for (const std::string& w : report.warnings()) std::cerr << "radiant: warning: " << w << "\n";
  };
  try {
    Scene scene = load_scene_file(name, &report);
    say();
    read = report.files_read();
    return scene;
  } catch (...) {
    say();
    throw;
  }
}

}  // namespace radiant::app
