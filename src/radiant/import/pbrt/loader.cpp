#include "radiant/import/pbrt/loader.h"

#include <filesystem>

#include "radiant/import/common/scene_text.h"
#include "radiant/import/pbrt/importer.h"

namespace radiant {

Scene load_pbrt_file(const std::string& path, ImportReport* report) {
  return load_pbrt_text(read_scene_text(path), path, std::filesystem::path(path).parent_path().string(), report);
}

Scene load_pbrt_text(const std::string& text, const std::string& source_name, const std::string& base_dir,
                     ImportReport* report) {
  PbrtImport imported = import_pbrt(text, source_name, base_dir, report ? report->access() : FileAccess{});
  if (report) report->append(imported.report);
  return std::move(imported.scene);
}

}  // namespace radiant
