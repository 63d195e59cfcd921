#include "radiant/import/common/excerpt.h"

#include "radiant/util/short_message.h"

namespace radiant {

std::string excerpt(std::string_view text) {
  const bool cut = text.size() > kExcerptBytes + 16;  // no shorter for the cut than the note it needs
  // Control bytes and broken UTF-8 as '?', as in every message (a cut may split a character).
  std::string out = short_message(cut ? text.substr(0, kExcerptBytes) : text);
  if (cut) {  // appended piece by piece: GCC 12 warns (-Wrestrict) on the chained form
    out += "... (";
    out += std::to_string(text.size());
    out += " bytes)";
  }
  return out;
}

}  // namespace radiant
