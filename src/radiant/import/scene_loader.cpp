#include "radiant/import/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "radiant/import/common/scene_text.h"
#include "radiant/import/json/scene_parsers.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/import/mesh/mesh_scene.h"
#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// "file:line:column" for a 0-based byte offset into text.
std::string text_position(const std::string& file, const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  if (offset == 0) return file + ":1:1";  // rfind from npos would search the whole text
  const auto line_start = text.rfind('\n', offset - 1);
  const auto newlines = std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n');
  const std::size_t line = 1 + static_cast<std::size_t>(newlines);
  const std::size_t column = line_start == std::string::npos ? offset + 1 : offset - line_start;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// nlohmann's messages start with "[json.exception...] parse error at line L, column C: ";
// we print our own position, so keep only what follows.
std::string without_prefix(const std::string& message) {
  const auto at = message.find("column ");
  const auto colon = at == std::string::npos ? std::string::npos : message.find(": ", at);
  if (colon != std::string::npos) return message.substr(colon + 2);
  const auto bracket = message.find("] ");
  return bracket == std::string::npos ? message : message.substr(bracket + 2);
}

nlohmann::json parse_json(const std::string& text, const std::string& source_name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts the characters read, the offending one included.
    throw SceneError(text_position(source_name, text, e.byte == 0 ? 0 : e.byte - 1), "",
                     "invalid JSON: " + without_prefix(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // Numbers beyond double range (1e999) fail without a position; find the literal instead.
    const std::string message = without_prefix(e.what());
    const auto open = message.find('\''), close = message.rfind('\'');
    std::string where = source_name;
    if (open != std::string::npos && close > open) {
      const auto found = text.find(message.substr(open + 1, close - open - 1));
      if (found != std::string::npos) where = text_position(source_name, text, found);
    }
    throw SceneError(where, "", "invalid JSON: " + message);
  }
}

}  // namespace

Scene load_scene_json(const std::string& text, const std::string& source_name,
                      const std::string& base_dir, ImportReport* report) {
  const nlohmann::json document = parse_json(text, source_name);
  ImportReport discarded;
  const JsonNode root(document, "", source_name, report ? *report : discarded);
  root.allow_only({"description", "camera", "render", "textures", "materials", "lights", "objects"});

  Scene scene;
  scene.source = source_name;
  scene.camera = parse_camera(root.at("camera"));
  if (const auto render = root.find("render")) scene.settings = parse_render_settings(*render);
  TextureIndex textures;
  if (const auto t = root.find("textures")) textures = parse_textures(*t, base_dir, scene.textures);
  MaterialIndex materials;
  if (const auto m = root.find("materials")) materials = parse_materials(*m, scene.materials, textures, scene.textures);
  if (const auto lights = root.find("lights")) scene.lights = parse_lights(*lights, base_dir, textures, scene.textures);
  for (const JsonNode& object : root.at("objects").elements())
    parse_object(object, materials, textures, base_dir, scene);
  fit_lights_to_scene(scene.lights, bounds_of(scene.meshes));
  return scene;
}

namespace {
std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Scene files are JSON; anything else is taken for a mesh file (OBJ, PLY, glTF, ...). glTF is
// JSON too, so its extensions decide before the content does.
bool is_json_file(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".json") return true;
  if (ext == ".gltf" || ext == ".glb") return false;
  std::ifstream in(path, std::ios::binary);
  char first = 0;
  while (in.get(first) && std::isspace(static_cast<unsigned char>(first))) {}
  return in && first == '{';
}
}  // namespace

namespace {
Scene load_any_scene_file(const std::string& path, ImportReport* report) {
  report->read_file(path);
  // Third-party scene formats, told apart by extension (Mitsuba 3 scenes are .xml files).
  const std::string ext = lowercase_extension(path);
  if (ext == ".pbrt") return load_pbrt_file(path, report);
  if (ext == ".xml") return load_mitsuba_file(path, report);
  // Only regular files are scenes (a FIFO or /dev/zero could be read for ever); checked before
  // the first bytes are read to tell a mesh file from JSON.
  try {
    require_regular_file(path);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, "", std::string("cannot open scene file: ") + e.what());
  }
  if (!is_json_file(path)) {
    LoadedMesh loaded = load_mesh_file(path, {}, report);
    if (std::string removed = removal_summary(loaded); !removed.empty()) report->warn(path, removed);
    return scene_around_mesh(std::move(loaded), path, *report);
  }
  return load_scene_json(read_scene_text(path), path, std::filesystem::path(path).parent_path().string(), report);
}

// One warning listing the files read from outside the scene's folder (issue 14): normal for a
// scene that shares textures or meshes, but worth seeing in one from elsewhere.
void warn_about_files_outside(const std::string& path, ImportReport& report) {
  const std::vector<std::string> outside = report.files_read_outside(folder_of_scene(path));
  if (outside.empty()) return;
  constexpr std::size_t kListed = 8;
  std::string names;
  for (std::size_t i = 0; i < outside.size() && i < kListed; ++i) names += (i ? ", " : "") + outside[i];
  if (outside.size() > kListed) names += ", and " + std::to_string(outside.size() - kListed) + " more";
  report.warn(path, "read " + std::to_string(outside.size()) + " file(s) from outside its folder: " + names);
}
}  // namespace

Scene load_scene_file(const std::string& path, ImportReport* report) {
  ImportReport discarded;
  ImportReport& to = report ? *report : discarded;
  Scene scene = load_any_scene_file(path, &to);
  warn_about_files_outside(path, to);
  return scene;
}

}  // namespace radiant
