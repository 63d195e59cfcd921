#include "radiant/import/common/import_report.h"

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

void ImportReport::append(const ImportReport& other) {
  warnings_.insert(warnings_.end(), other.warnings_.begin(), other.warnings_.end());
  for (const auto& [what, n] : other.counts_) counts_[what] += n;
  files_read_.insert(files_read_.end(), other.files_read_.begin(), other.files_read_.end());
}

}  // namespace radiant
