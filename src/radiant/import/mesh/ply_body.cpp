// check_ply_body (ply_header.h): one pass over a PLY body that reads only list lengths.

#include <algorithm>
#include <array>
#include <charconv>
#include <vector>

#include "radiant/import/mesh/ply_body_bytes.h"
#include "radiant/import/mesh/ply_header.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// A binary list length of `bytes` bytes in the file's byte order; negative lengths as -1.
std::int64_t binary_count(const std::array<char, 8>& raw, int bytes, bool big_endian, bool is_signed) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    const auto byte = static_cast<unsigned char>(raw[static_cast<std::size_t>(big_endian ? i : bytes - 1 - i)]);
    v = (v << 8) | byte;
  }
  if (is_signed && (v >> (8 * bytes - 1)) != 0) return -1;
  return static_cast<std::int64_t>(v);
}

}  // namespace

void check_ply_body(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                    const std::string& path) {
  const bool ascii = layout.encoding == PlyLayout::Encoding::kAscii;
  const bool big_endian = layout.encoding == PlyLayout::Encoding::kBinaryBigEndian;
  PlyBodyBytes body(read, body_bytes);
  std::string word;
  for (const PlyLayout::Element& e : layout.elements) {
    std::uint64_t fixed_bytes = 0;  // of one instance, if it holds no list
    const bool has_list = std::any_of(e.properties.begin(), e.properties.end(), [](const auto& p) { return p.count_bytes > 0; });
    for (const auto& p : e.properties) fixed_bytes += static_cast<std::uint64_t>(p.value_bytes);
    if (!ascii && !has_list) {
      // The header check has made sure the product fits in the file.
      if (!body.skip(e.count * fixed_bytes))
        throw SceneError(path, "", "the file ends inside element '" + e.name + "'");
      continue;
    }
    for (std::uint64_t index = 0; index < e.count; ++index) {
      auto fail = [&](const std::string& what) {
        throw SceneError(path, "", "element '" + e.name + "' " + std::to_string(index) + ": " + what);
      };
      for (const PlyLayout::Property& p : e.properties) {
        if (ascii) {
          if (!body.word(word)) fail("the file ends inside it");
          if (p.count_bytes == 0) continue;
          std::uint64_t n = 0;
          const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
          if (ec != std::errc() || ptr != word.data() + word.size()) fail("list length '" + word + "' is not a count");
          // Each entry takes a digit and a separator, the last perhaps only its digit.
          if (n > body.remaining() / 2 + 1) fail("a list of " + std::to_string(n) + " entries needs more data than the file holds");
          for (std::uint64_t i = 0; i < n; ++i)
            if (!body.word(word)) fail("the file ends inside it");
        } else if (p.count_bytes == 0) {
          if (!body.skip(static_cast<std::uint64_t>(p.value_bytes))) fail("the file ends inside it");
        } else {
          std::array<char, 8> raw{};
          if (!body.take(raw.data(), static_cast<std::size_t>(p.count_bytes))) fail("the file ends inside it");
          const std::int64_t n = binary_count(raw, p.count_bytes, big_endian, p.count_signed);
          if (n < 0) fail("a list has a negative length");
          const auto un = static_cast<std::uint64_t>(n);
          if (un > body.remaining() / static_cast<std::uint64_t>(p.value_bytes))
            fail("a list of " + std::to_string(un) + " entries needs more data than the file holds");
          body.skip(un * static_cast<std::uint64_t>(p.value_bytes));
        }
      }
    }
  }
}

}  // namespace radiant
