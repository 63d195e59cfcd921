#include "radiant/import/pbrt/loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "radiant/import/pbrt/importer.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

Scene load_pbrt_file(const std::string& path, ImportReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, "", "cannot read scene file");
  return load_pbrt_text(text.str(), path, std::filesystem::path(path).parent_path().string(), report);
}

Scene load_pbrt_text(const std::string& text, const std::string& source_name, const std::string& base_dir,
                     ImportReport* report) {
  PbrtImport imported = import_pbrt(text, source_name, base_dir);
  if (report) report->append(imported.report);
  return std::move(imported.scene);
}

}  // namespace radiant
