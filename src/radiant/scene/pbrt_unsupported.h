#pragma once
// The pbrt features an import met but could not honour, counted, so that one warning line can
// name them all ("Texture x3, Shape \"curve\" x1, ...") instead of dropping them silently.

#include <map>
#include <string>

#include "radiant/scene/pbrt_params.h"

namespace radiant {

class PbrtUnsupported {
 public:
  void add(const std::string& what) { ++counts_[what]; }
  // Every parameter of `params` that nobody used, as `<context> "type name"`.
  void add_unused(const std::string& context, const PbrtParams& params);

  bool empty() const { return counts_.empty(); }
  const std::map<std::string, int>& counts() const { return counts_; }
  // "unsupported pbrt-v4 features (ignored): A x2, B x1", or empty when there are none.
  std::string summary() const;

 private:
  std::map<std::string, int> counts_;
};

}  // namespace radiant
