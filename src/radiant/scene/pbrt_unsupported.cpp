#include "radiant/scene/pbrt_unsupported.h"

namespace radiant {

void PbrtUnsupported::add_unused(const std::string& context, const PbrtParams& params) {
  for (const PbrtParam* p : params.unused()) add(context + " parameter \"" + p->declaration() + "\"");
}

std::string PbrtUnsupported::summary() const {
  if (counts_.empty()) return "";
  std::string s = "unsupported pbrt-v4 features (ignored or approximated, see docs/import-pbrt.md): ";
  bool first = true;
  for (const auto& [what, n] : counts_) {
    if (!first) s += ", ";
    s += what + " x" + std::to_string(n);
    first = false;
  }
  return s;
}

}  // namespace radiant
