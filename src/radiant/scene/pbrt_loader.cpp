#include "radiant/scene/pbrt_loader.h"

#include "radiant/scene/scene_error.h"

namespace radiant {

Scene load_pbrt_file(const std::string& path) {
  throw SceneError(path, "", "pbrt-v4 scenes are not supported yet");
}

Scene load_pbrt_text(const std::string&, const std::string& source_name, const std::string&) {
  throw SceneError(source_name, "", "pbrt-v4 scenes are not supported yet");
}

}  // namespace radiant
