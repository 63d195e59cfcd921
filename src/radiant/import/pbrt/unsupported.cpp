#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

void count_unused(ImportReport& report, const std::string& context, const PbrtParams& params) {
  for (const PbrtParam* p : params.unused()) report.count(context + " parameter \"" + p->declaration() + "\"");
}

}  // namespace radiant
