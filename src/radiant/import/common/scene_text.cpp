#include "radiant/import/common/scene_text.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "radiant/scene/scene_error.h"

namespace radiant {

std::string read_text_file(const std::string& path) {
  require_regular_file(path);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxSceneTextBytes)
    throw std::runtime_error("the file is " + std::to_string(size) + " bytes; scene text is read up to " +
                             std::to_string(kMaxSceneTextBytes >> 20) + " MiB (keep large meshes in PLY or OBJ files)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("read error");
  return text.str();
}

std::string read_scene_text(const std::string& path) {
  try {
    return read_text_file(path);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, "", std::string("cannot open scene file: ") + e.what());
  }
}

}  // namespace radiant
