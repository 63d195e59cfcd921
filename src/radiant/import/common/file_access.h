#pragma once
// Which files an import may read. By default any: scenes reach beyond their folder as a matter
// of course (`../textures`, Mitsuba's shared `<path value="../../common"/>`). Confined to a
// folder (rendering scenes from elsewhere, a render service), an import refuses every file
// outside it before opening it, so a hostile scene cannot read /etc/passwd as vertex data.

#include <filesystem>
#include <string>

namespace radiant {

class FileAccess {
 public:
  FileAccess() = default;  // any file
  // Only files inside `folder`, judged after resolving symbolic links and `..`.
  static FileAccess confined_to(const std::string& folder);

  bool confined() const { return !folder_.empty(); }
  const std::filesystem::path& folder() const { return folder_; }  // canonical; empty: any file

  // Throws std::runtime_error if the access is confined and `path` lies outside its folder.
  void check(const std::string& path) const;

 private:
  std::filesystem::path folder_;
};

// Whether `path` lies inside `canonical_folder` (itself already canonical), judged after
// resolving the symbolic links of the part of `path` that exists.
bool lies_inside(const std::string& path, const std::filesystem::path& canonical_folder);

// The folder of a scene file, for confining its import and for telling what lies outside it.
std::filesystem::path folder_of_scene(const std::string& scene_path);

}  // namespace radiant
