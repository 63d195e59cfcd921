#pragma once
// Loading a Scene from its JSON description (format: docs/scene-format.md).
// Every problem is reported as a SceneError whose one-line message names the file and the
// JSON pointer of the offending value, or the line and column of a syntax error.

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/scene/scene.h"

namespace radiant {

// Reads and loads a scene file; mesh files it names are found relative to its folder.
// .pbrt files are read as pbrt-v4 scenes and .xml files as Mitsuba 3 scenes.
// A file that is not JSON (by extension .json or a leading '{') is read as a mesh file and
// given a default material, camera and light (see mesh_scene.h). Warnings (features ignored,
// triangles removed, ...) go to `report` when one is given; the library prints nothing.
// Files read from outside the scene's folder are listed in one warning; where the report's
// access is confined (ImportReport::set_access), a file it forbids is refused before it is
// opened, with a SceneError naming the reference.
Scene load_scene_file(const std::string& path, ImportReport* report = nullptr);

// Loads a scene from JSON text. source_name names it in messages and becomes Scene::source;
// relative mesh file names are resolved against base_dir (empty: the working directory).
Scene load_scene_json(const std::string& text, const std::string& source_name,
                      const std::string& base_dir, ImportReport* report = nullptr);

}  // namespace radiant
