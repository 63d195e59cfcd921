#include "radiant/import/common/excerpt.h"

namespace radiant {

std::string excerpt(std::string_view text) {
  const bool cut = text.size() > kExcerptBytes + 16;  // no shorter for the cut than the note it needs
  std::string out(cut ? text.substr(0, kExcerptBytes) : text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  if (cut) {  // appended piece by piece: GCC 12 warns (-Wrestrict) on the chained form
    out += "... (";
    out += std::to_string(text.size());
    out += " bytes)";
  }
  return out;
}

}  // namespace radiant
