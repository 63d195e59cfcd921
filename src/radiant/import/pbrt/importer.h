#pragma once
// Importing pbrt-v4 text into a Scene (the work is done by pbrt::Builder, builder.h). What it
// cannot honour is collected into an ImportReport rather than dropped silently.

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/scene/scene.h"

namespace radiant {

struct PbrtImport {
  Scene scene;
  // The first warning (if any) lists every unsupported feature with its count.
  ImportReport report;
};

// Imports pbrt-v4 text. source_name names it in messages; Include files and meshes are found
// relative to base_dir (empty: the working directory); `access` says which files may be read.
// Throws SceneError on malformed input.
PbrtImport import_pbrt(const std::string& text, const std::string& source_name, const std::string& base_dir,
                       const FileAccess& access = {});

}  // namespace radiant
