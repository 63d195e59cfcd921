#pragma once
// A strict reading of a PLY file before assimp sees it: assimp 5.2's PLY reader loops forever
// on some malformed headers and allocates whatever element counts and list lengths claim (a
// 220-byte file whose face has 2^31 corners grows past 6 GB), so a file it would choke on is
// refused here with a SceneError instead.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace radiant {

// What the header says the body holds.
struct PlyLayout {
  enum class Encoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
  struct Property {
    std::string name;
    int value_bytes = 0;  // of the scalar, or of each list entry
    int count_bytes = 0;  // of a list's length; 0 for a scalar
    bool count_signed = false;
    bool value_float = false;   // float or double (else an integer type)
    bool value_signed = false;  // a signed integer type
  };
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  std::size_t header_bytes = 0;  // where the body starts
  std::size_t header_lines = 0;  // the header's lines (end_header is the last)
};

// Checks `head` (the file's first bytes, at least the whole header) of a PLY file of
// `file_size` bytes: known keywords and types, integer list lengths, an end_header line, and
// element counts that the rest of the file could hold. Throws SceneError naming `path` and
// the header line.
PlyLayout check_ply_header(std::string_view head, std::uintmax_t file_size, const std::string& path);

// How many of a PLY file's first bytes check_ply_header needs at most.
inline constexpr std::size_t kPlyHeaderLimit = 1 << 16;

// Reads up to `capacity` bytes of the body into `buffer`, returning how many (0 at its end).
using PlyBodyReader = std::function<std::size_t(char* buffer, std::size_t capacity)>;

// Walks the body (`body_bytes` long, read by `read`) as the layout says, in one pass with
// constant memory, and throws SceneError naming `path`, the element and its index if a list
// claims more entries than the rest of the file could hold or the file ends inside an element.
void check_ply_body(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                    const std::string& path);

}  // namespace radiant
