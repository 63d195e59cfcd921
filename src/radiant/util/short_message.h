#pragma once
// One line of a message, whatever a file or a command line put into it: control bytes and
// bytes that are not UTF-8 become '?', and any run of more than kLongestWord bytes without a
// space (a 4000-byte file name, a binary file read as a name) keeps its first 60 bytes and
// says how long it was. Applied to every SceneError, import warning and command-line error.

#include <cstddef>
#include <string>
#include <string_view>

namespace radiant {

inline constexpr std::size_t kLongestWord = 200;

std::string short_message(std::string_view message);

}  // namespace radiant
