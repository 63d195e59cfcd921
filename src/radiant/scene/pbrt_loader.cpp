#include "radiant/scene/pbrt_loader.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "radiant/scene/pbrt_importer.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

Scene load_pbrt_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, "", "cannot read scene file");
  return load_pbrt_text(text.str(), path, std::filesystem::path(path).parent_path().string());
}

Scene load_pbrt_text(const std::string& text, const std::string& source_name, const std::string& base_dir) {
  PbrtImport imported = import_pbrt(text, source_name, base_dir);
  for (const std::string& w : imported.warnings) std::clog << "radiant: warning: " << source_name << ": " << w << "\n";
  return std::move(imported.scene);
}

}  // namespace radiant
