#include "radiant/import/mesh/ply_header.h"

#include <charconv>
#include <vector>

#include "radiant/import/common/excerpt.h"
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

bool is_integer_type(std::string_view type) {
  return type != "float" && type != "float32" && type != "double" && type != "float64";
}

bool is_signed_type(std::string_view type) {
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" || type == "int32";
}

// The fewest bytes one instance of an element can take in the file's body.
std::uint64_t min_bytes(const PlyLayout::Element& e, bool ascii) {
  std::uint64_t bytes = 0;
  // An ASCII value takes a digit and a separator; a list at least its (zero) length.
  for (const PlyLayout::Property& p : e.properties) bytes += ascii ? 2 : static_cast<std::uint64_t>(p.count_bytes ? p.count_bytes : p.value_bytes);
  return bytes;
}

}  // namespace

PlyLayout check_ply_header(std::string_view head, std::uintmax_t file_size, const std::string& path) {
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    throw SceneError(path + ":" + std::to_string(line_number), "", "PLY header: " + what);
  };
  bool have_format = false;
  PlyLayout layout;
  std::vector<PlyLayout::Element>& elements = layout.elements;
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
      if (w[1] == "ascii") layout.encoding = PlyLayout::Encoding::kAscii;
      else if (w[1] == "binary_little_endian") layout.encoding = PlyLayout::Encoding::kBinaryLittleEndian;
      else if (w[1] == "binary_big_endian") layout.encoding = PlyLayout::Encoding::kBinaryBigEndian;
      else fail("unknown format '" + excerpt(w[1]) + "'");
      have_format = true;
    } else if (w[0] == "element") {
      std::uint64_t count = 0;
      if (w.size() != 3) fail("expected 'element <name> <count>'");
      const auto [ptr, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
      if (ec != std::errc() || ptr != w[2].data() + w[2].size()) fail("expected 'element <name> <count>'");
      elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) fail("property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (list ? type_size(w[2]) == 0 || type_size(w[3]) == 0 : w.size() != 3 || type_size(w[1]) == 0)
        fail("expected 'property <type> <name>' or 'property list <type> <type> <name>' with PLY types");
      if (list && !is_integer_type(w[2])) fail("a list's length must have an integer type, not " + std::string(w[2]));
      PlyLayout::Property property;
      const std::string_view value_type = list ? w[3] : w[1];
      property.name = std::string(list ? w[4] : w[2]);
      property.value_bytes = type_size(value_type);
      property.count_bytes = list ? type_size(w[2]) : 0;
      property.count_signed = list && is_signed_type(w[2]);
      property.value_float = !is_integer_type(value_type);
      property.value_signed = is_signed_type(value_type);
      elements.back().properties.push_back(property);
    } else if (w[0] == "end_header") {
      if (w.size() != 1) fail("unexpected words after end_header");
      break;
    } else {
      fail("unknown keyword '" + excerpt(w[0]) + "'");
    }
  }
  if (!have_format) fail("no format line");
  layout.header_bytes = at;
  layout.header_lines = static_cast<std::size_t>(line_number);
  const bool ascii = layout.encoding == PlyLayout::Encoding::kAscii;
  // Counts beyond what the body could hold would only make the reader allocate for them. The
  // last ASCII value may end the file without a separator, hence one byte of slack.
  const std::uint64_t body = file_size > at ? file_size - at : 0;
  const std::uint64_t available = body + (ascii ? 1 : 0);
  std::uint64_t needed = 0;
  for (const PlyLayout::Element& e : elements) {
    // Instances of nothing take no bytes, so no count is too large for the file, and assimp's
    // ASCII reader counts through every one of them (10^12 of them in a 208-byte file).
    if (e.properties.empty() && e.count > 0)
      fail("element '" + excerpt(e.name) + "' has " + std::to_string(e.count) + " instances but no properties");
    const std::uint64_t least = min_bytes(e, ascii);
    if (least == 0) continue;
    // Compared by division first, so that no product of a huge count can wrap around.
    if (e.count > available / least || (needed += e.count * least) > available)
      fail("the element counts need more data than the file holds");
  }
  return layout;
}

}  // namespace radiant
