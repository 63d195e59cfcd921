#include "radiant/import/mitsuba/context.h"

#include <filesystem>

#include "radiant/import/mitsuba/transform.h"

namespace radiant {

const MitsubaElement& MitsubaContext::resolve(const MitsubaElement& e) const {
  if (e.tag != "ref") return e;
  const std::string& id = e.attribute("id");
  const auto it = ids.find(id);
  if (it == ids.end()) e.fail("no object has id \"" + id + "\"");
  return *it->second;
}

Transform MitsubaContext::placement(const MitsubaElement& object) const {
  Transform to_world = mitsuba_to_world(object).value_or(Transform{});
  if (instance) to_world = *instance * to_world;
  return world ? *world * to_world : to_world;
}

std::string MitsubaContext::resolve_path(const std::string& name, const MitsubaElement& where) const {
  namespace fs = std::filesystem;
  const fs::path found = mitsuba_lookup(name, base_dir, search_dirs, where.file);
  std::error_code ec;
  if (!fs::exists(found, ec)) where.fail(found.string() + ": file not found");
  if (!fs::is_regular_file(found, ec)) where.fail(found.string() + " is not a regular file");
  return found.string();
}

}  // namespace radiant
