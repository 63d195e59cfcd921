#include "radiant/import/common/file_access.h"

#include <algorithm>
#include <stdexcept>
#include <system_error>

namespace radiant {

namespace {

std::filesystem::path resolved(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  if (ec) return path.lexically_normal();
  std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : canonical;
}

}  // namespace

FileAccess FileAccess::confined_to(const std::string& folder) {
  FileAccess access;
  access.folder_ = resolved(folder.empty() ? "." : folder);
  return access;
}

void FileAccess::check(const std::string& path) const {
  if (confined() && !lies_inside(path, folder_))
    throw std::runtime_error("refused: outside " + folder_.string() + ", the folder this import is confined to");
}

bool lies_inside(const std::string& path, const std::filesystem::path& canonical_folder) {
  const std::filesystem::path p = resolved(path);
  // Component by component, so that /a/bc is not taken to lie inside /a/b.
  auto folder_end = canonical_folder.end();
  if (!canonical_folder.empty() && std::prev(folder_end)->empty()) --folder_end;  // a trailing '/'
  const auto [f, q] = std::mismatch(canonical_folder.begin(), folder_end, p.begin(), p.end());
  return f == folder_end;
}

std::filesystem::path folder_of_scene(const std::string& scene_path) {
  const std::filesystem::path parent = std::filesystem::path(scene_path).parent_path();
  return resolved(parent.empty() ? "." : parent);
}

}  // namespace radiant
