#pragma once
// Importing the common subset of Mitsuba 3's XML scene format (see docs/scene-format.md).

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/scene/scene.h"

namespace radiant {

// Reads a Mitsuba 3 XML file; files it includes or names (OBJ, PLY meshes) are found relative to its folder.
// Warnings go to `report` when one is given.
Scene load_mitsuba_file(const std::string& path, ImportReport* report = nullptr);

// Loads Mitsuba 3 XML text. source_name names it in messages; relative file names resolve against
// base_dir (empty: the working directory).
Scene load_mitsuba_text(const std::string& text, const std::string& source_name, const std::string& base_dir,
                        ImportReport* report = nullptr);

}  // namespace radiant
