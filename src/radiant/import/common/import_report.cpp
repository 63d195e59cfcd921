#include "radiant/import/common/import_report.h"

#include <algorithm>
#include <stdexcept>

#include "radiant/scene/scene_error.h"

namespace radiant {

void ImportReport::summarize(const std::string& file, const std::string& heading) {
  if (counts_.empty()) return;
  std::string list;
  for (const auto& [what, n] : counts_) {
    if (!list.empty()) list += ", ";
    list += what;
    if (n > 1) list += " (x" + std::to_string(n) + ")";
  }
  warn(file, heading + ": " + list);
}

void ImportReport::read_file(const std::string& path) {
  try {
    access_.check(path);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, "", e.what());
  }
  files_read_.push_back(path);
}

std::vector<std::string> ImportReport::files_read_outside(const std::filesystem::path& folder) const {
  std::vector<std::string> outside;
  for (const std::string& f : files_read_)
    if (!lies_inside(f, folder) && std::find(outside.begin(), outside.end(), f) == outside.end()) outside.push_back(f);
  return outside;
}

void ImportReport::append(const ImportReport& other) {
  warnings_.insert(warnings_.end(), other.warnings_.begin(), other.warnings_.end());
  for (const auto& [what, n] : other.counts_) counts_[what] += n;
  files_read_.insert(files_read_.end(), other.files_read_.begin(), other.files_read_.end());
}

}  // namespace radiant
