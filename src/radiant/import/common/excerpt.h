#pragma once
// Text from a file quoted in a message. A hostile or mistaken file can put anything where a
// name belongs (an Include of an unrelated file made a 312-character "directive"), so a quote
// keeps at most kExcerptBytes of it and shows control bytes and broken UTF-8 as '?' (as
// short_message does): one line stays one short line.

#include <cstddef>
#include <string>
#include <string_view>

namespace radiant {

inline constexpr std::size_t kExcerptBytes = 40;

// `text` itself when short, else its first kExcerptBytes and "... (N bytes)".
std::string excerpt(std::string_view text);

}  // namespace radiant
