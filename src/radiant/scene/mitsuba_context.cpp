#include "radiant/scene/mitsuba_context.h"

#include <filesystem>

#include "radiant/scene/mitsuba_transform.h"

namespace radiant {

const MitsubaElement& MitsubaContext::resolve(const MitsubaElement& e) const {
  if (e.tag != "ref") return e;
  const std::string& id = e.attribute("id");
  const auto it = ids.find(id);
  if (it == ids.end()) e.fail("no object has id \"" + id + "\"");
  return *it->second;
}

Transform MitsubaContext::placement(const MitsubaElement& object) const {
  const Transform to_world = mitsuba_to_world(object).value_or(Transform{});
  return world ? *world * to_world : to_world;
}

std::string MitsubaContext::resolve_path(const std::string& name, const MitsubaElement& where) const {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  std::error_code ec;
  const std::filesystem::path from_scene = base_dir.empty() ? p : std::filesystem::path(base_dir) / p;
  if (std::filesystem::exists(from_scene, ec)) return from_scene.string();
  const std::filesystem::path here = std::filesystem::path(where.file).parent_path();
  const std::filesystem::path from_file = here.empty() ? p : here / p;
  if (std::filesystem::exists(from_file, ec)) return from_file.string();
  return from_scene.string();  // missing: the message names the path beside the scene
}

}  // namespace radiant
