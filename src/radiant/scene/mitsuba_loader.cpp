#include "radiant/scene/mitsuba_loader.h"

#include "radiant/scene/scene_error.h"

namespace radiant {

Scene load_mitsuba_file(const std::string& path) {
  throw SceneError(path, "", "Mitsuba 3 scenes are not supported yet");
}

Scene load_mitsuba_text(const std::string&, const std::string& source_name, const std::string&) {
  throw SceneError(source_name, "", "Mitsuba 3 scenes are not supported yet");
}

}  // namespace radiant
