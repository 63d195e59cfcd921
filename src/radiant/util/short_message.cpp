#include "radiant/util/short_message.h"

namespace radiant {

namespace {

// The length of the valid UTF-8 sequence starting at s[i] (1 to 4), or 0 if none starts there.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return n;
}

// Control bytes and broken UTF-8 as '?'.
std::string cleaned(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    if (n == 0 || c < 0x20 || c == 0x7f) {
      out += '?';
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string short_message(std::string_view message) {
  const std::string clean = cleaned(message);
  std::string out;
  std::size_t i = 0;
  while (i < clean.size()) {
    const std::size_t space = clean.find(' ', i);
    const std::size_t end = space == std::string::npos ? clean.size() : space;
    const std::size_t length = end - i;
    if (length > kLongestWord) {
      out.append(clean, i, 60);
      out += "...(";
      out += std::to_string(length);
      out += " bytes)";
    } else {
      out.append(clean, i, length);
    }
    if (space == std::string::npos) break;
    out += ' ';
    i = space + 1;
  }
  return out;
}

}  // namespace radiant
