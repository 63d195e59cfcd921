#pragma once
// Importing the common subset of pbrt-v4's scene format (see docs/scene-format.md).

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/scene/scene.h"

namespace radiant {

// Reads a .pbrt file; files it includes or names (PLY meshes) are found relative to its folder.
// Warnings go to `report` when one is given.
Scene load_pbrt_file(const std::string& path, ImportReport* report = nullptr);

// Loads pbrt-v4 text. source_name names it in messages; relative file names resolve against
// base_dir (empty: the working directory).
Scene load_pbrt_text(const std::string& text, const std::string& source_name, const std::string& base_dir,
                     ImportReport* report = nullptr);

}  // namespace radiant
