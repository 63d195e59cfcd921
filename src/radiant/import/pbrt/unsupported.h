#pragma once
// The pbrt features an import met but could not honour are counted in the ImportReport, so
// that one warning line names them all instead of dropping them silently.

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/import/pbrt/params.h"

namespace radiant {

// Counts every parameter of `params` that nobody used, as `<context> parameter "type name"`.
void count_unused(ImportReport& report, const std::string& context, const PbrtParams& params);

// The heading of the pbrt features line of the report.
inline constexpr const char* kPbrtUnsupportedHeading =
    "unsupported pbrt-v4 features (ignored or approximated, see docs/import-pbrt.md)";

}  // namespace radiant
