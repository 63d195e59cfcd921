#include "radiant/import/common/scene_text.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "radiant/scene/scene_error.h"

namespace radiant {

std::string read_scene_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw SceneError(path, "", "cannot open scene file: no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw SceneError(path, "", "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, "", "cannot read scene file");
  return text.str();
}

}  // namespace radiant
