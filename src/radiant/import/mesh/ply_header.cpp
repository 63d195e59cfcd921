#include "radiant/import/mesh/ply_header.h"

#include <charconv>
#include <vector>

#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// Bytes of one scalar of a PLY type name, or 0 if the name is no PLY type.
int type_size(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// The fewest bytes one instance of an element can take in the file's body.
struct ElementSize {
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;
};

}  // namespace

void check_ply_header(std::string_view head, std::uintmax_t file_size, const std::string& path) {
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    throw SceneError(path + ":" + std::to_string(line_number), "", "PLY header: " + what);
  };
  bool ascii = false, have_format = false;
  std::vector<ElementSize> elements;
  std::size_t at = 0;
  while (true) {
    const std::size_t end = head.find('\n', at);
    if (end == std::string_view::npos) {
      ++line_number;
      fail("no end_header line in the first " + std::to_string(kPlyHeaderLimit) + " bytes");
    }
    const std::string_view line = head.substr(at, end - at);
    at = end + 1;
    ++line_number;
    const std::vector<std::string_view> w = words_of(line);
    if (line_number == 1) {
      if (w.size() != 1 || w[0] != "ply") fail("the file does not start with 'ply'");
      continue;
    }
    if (w.empty()) fail("empty line");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (have_format || w.size() != 3 || w[2] != "1.0") fail("expected 'format <encoding> 1.0' once");
      if (w[1] == "ascii") ascii = true;
      else if (w[1] != "binary_little_endian" && w[1] != "binary_big_endian") fail("unknown format '" + std::string(w[1]) + "'");
      have_format = true;
    } else if (w[0] == "element") {
      std::uint64_t count = 0;
      if (w.size() != 3) fail("expected 'element <name> <count>'");
      const auto [ptr, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
      if (ec != std::errc() || ptr != w[2].data() + w[2].size()) fail("expected 'element <name> <count>'");
      elements.push_back({count, 0});
    } else if (w[0] == "property") {
      if (elements.empty()) fail("property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (list ? type_size(w[2]) == 0 || type_size(w[3]) == 0 : w.size() != 3 || type_size(w[1]) == 0)
        fail("expected 'property <type> <name>' or 'property list <type> <type> <name>' with PLY types");
      // An ASCII value takes a digit and a separator; a list at least its (zero) length.
      elements.back().min_bytes += ascii ? 2 : static_cast<std::uint64_t>(type_size(list ? w[2] : w[1]));
    } else if (w[0] == "end_header") {
      if (w.size() != 1) fail("unexpected words after end_header");
      break;
    } else {
      fail("unknown keyword '" + std::string(w[0]) + "'");
    }
  }
  if (!have_format) fail("no format line");
  // Counts beyond what the body could hold would only make the reader allocate for them. The
  // last ASCII value may end the file without a separator, hence one byte of slack.
  const std::uint64_t body = file_size > at ? file_size - at : 0;
  const std::uint64_t available = body + (ascii ? 1 : 0);
  std::uint64_t needed = 0;
  for (const ElementSize& e : elements) {
    if (e.min_bytes == 0) continue;
    // Compared by division first, so that no product of a huge count can wrap around.
    if (e.count > available / e.min_bytes || (needed += e.count * e.min_bytes) > available)
      fail("the element counts need more data than the file holds");
  }
}

}  // namespace radiant
