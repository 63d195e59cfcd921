#include "radiant/import/mesh/ply_face_colors.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "radiant/color/srgb.h"
#include "radiant/import/common/excerpt.h"
#include "radiant/import/mesh/ply_body_bytes.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

using Property = PlyLayout::Property;
using Element = PlyLayout::Element;

// The indices of the face element's red, green and blue properties, or -1s.
std::array<int, 3> colour_properties(const Element& face) {
  static const std::array<std::array<const char*, 3>, 4> kNames = {{
      {"red", "green", "blue"}, {"r", "g", "b"}, {"color_r", "color_g", "color_b"}, {"color_0", "color_1", "color_2"}}};
  for (const auto& names : kNames) {
    std::array<int, 3> found{-1, -1, -1};
    for (std::size_t p = 0; p < face.properties.size(); ++p)
      for (int c = 0; c < 3; ++c)
        if (face.properties[p].count_bytes == 0 && face.properties[p].name == names[std::size_t(c)]) found[std::size_t(c)] = int(p);
    if (found[0] >= 0 && found[1] >= 0 && found[2] >= 0) return found;
  }
  return {-1, -1, -1};
}

// The face element's list of vertex indices (named as assimp looks for it, else its first
// list), or -1.
int index_list(const Element& face) {
  int first = -1;
  for (std::size_t p = 0; p < face.properties.size(); ++p) {
    if (face.properties[p].count_bytes == 0) continue;
    if (face.properties[p].name == "vertex_indices" || face.properties[p].name == "vertex_index") return int(p);
    if (first < 0) first = int(p);
  }
  return first;
}

std::string type_name(const Property& p) {
  if (p.value_float) return p.value_bytes == 4 ? "float" : "double";
  const char* names[] = {"char", "short", "", "int"};
  return (p.value_signed ? "" : "u") + std::string(names[std::min(p.value_bytes, 4) - 1]);
}

// A binary scalar of the property's type in the file's byte order.
double binary_value(const char* raw, const Property& p, bool big_endian) {
  unsigned char bytes[8] = {};
  const int n = p.value_bytes;
  for (int i = 0; i < n; ++i) bytes[i] = static_cast<unsigned char>(raw[big_endian ? n - 1 - i : i]);  // little endian now
  std::uint64_t bits = 0;
  for (int i = n - 1; i >= 0; --i) bits = (bits << 8) | bytes[i];
  if (p.value_float) {
    if (n == 4) {
      float f;
      const auto b32 = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &b32, 4);
      return f;
    }
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
  }
  if (p.value_signed && (bits >> (8 * n - 1)) != 0) return double(std::int64_t(bits | ~std::uint64_t(0) << (8 * n)));
  return double(bits);
}

// A value as assimp stores a vertex index (an unsigned int).
std::uint32_t as_index(double v) { return std::isfinite(v) && std::abs(v) < 9e18 ? std::uint32_t(std::int64_t(v)) : 0; }

// A value as a linear colour channel: integers over their type's largest value, from sRGB.
float channel(double v, const Property& p) {
  if (p.value_float) return float(std::clamp(v, 0.0, 1.0));
  const double largest = std::ldexp(1.0, 8 * p.value_bytes - (p.value_signed ? 1 : 0)) - 1;
  return srgb_decode(float(std::clamp(v / largest, 0.0, 1.0)));
}

// What is wrong with colour value v of property p, or "" (integers are checked as read).
std::string colour_problem(double v, const Property& p) {
  if (!std::isfinite(v)) return "its colour is not finite";
  if (p.value_float && v < 0) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return "its colour " + std::string(text) + " is negative";
  }
  return "";
}

// An ASCII word as a number: an integer of the property's type, or a float; "" or what is wrong.
std::string parse_ascii(std::string word, const Property& p, double& v) {
  if (!word.empty() && word[0] == '+') word.erase(0, 1);
  const char* end = word.data() + word.size();
  if (p.value_float) {
    const auto [ptr, ec] = std::from_chars(word.data(), end, v);
    return ec == std::errc() && ptr == end ? "" : "'" + excerpt(word) + "' is not a number";
  }
  std::int64_t i = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), end, i);
  if (ec != std::errc() || ptr != end) {
    double d = 0;
    const auto [dptr, dec] = std::from_chars(word.data(), end, d);
    if (dec == std::errc() && dptr == end) return "'" + excerpt(word) + "' is not an integer (its type is " + type_name(p) + ")";
    return "'" + excerpt(word) + "' is not a number";
  }
  const int bits = 8 * p.value_bytes;
  const std::int64_t lo = p.value_signed ? -(std::int64_t(1) << (bits - 1)) : 0;
  const std::int64_t hi = p.value_signed ? (std::int64_t(1) << (bits - 1)) - 1 : (std::int64_t(1) << bits) - 1;
  if (i < lo || i > hi)
    return word + " is outside the range of " + type_name(p) + " (" + std::to_string(lo) + " to " + std::to_string(hi) + ")";
  v = double(i);
  return "";
}

// An ASCII body one element a line, as assimp's reader takes it (IOStreamBuffer::getNextLine):
// a line ends at \r, \n, \0 or \f, which is consumed with it; where the next line starts
// with a line end (a blank line), everything up to and including the next \n is skipped. So
// one blank line between elements is no element, but a second one, or a line of spaces, is
// one (with no values). Words are separated by spaces and tabs.
class AsciiLines {
 public:
  AsciiLines(PlyBodyBytes& body, std::uint64_t header_lines) : body_(body), header_lines_(header_lines) {}
  // The line the reading is on, counted from the file's first.
  std::uint64_t line() const { return header_lines_ + 1 + newlines_; }

  // Moves to the next element's line; false at the end of the body.
  bool start() {
    char c = 0;
    if (!body_.peek(c)) return false;
    if (is_line_end(c)) {
      while (body_.next(c) && c != '\n') {
      }
      if (c == '\n') ++newlines_;
    }
    return body_.peek(c);
  }
  // The next word on the line; false at its end.
  bool word(std::string& out) {
    out.clear();
    char c = 0;
    while (body_.peek(c) && (c == ' ' || c == '\t')) body_.next(c);
    while (body_.peek(c) && c != ' ' && c != '\t' && !is_line_end(c)) {
      body_.next(c);
      if (out.size() < 64) out.push_back(c);
      else if (out.size() == 64) out += "...";  // no number: too long to read as one
    }
    return !out.empty();
  }
  // Consumes the end of a line whose words have all been read.
  void end_line() {
    char c = 0;
    if (body_.peek(c) && is_line_end(c)) {
      body_.next(c);
      if (c == '\n') ++newlines_;
    }
  }
  // After the last element: the first word of whatever follows but white space, or false.
  bool leftover(std::string& out) {
    char c = 0;
    while (body_.peek(c) && (c == ' ' || c == '\t' || c == '\v' || is_line_end(c))) {
      body_.next(c);
      if (c == '\n') ++newlines_;
    }
    return word(out);
  }

 private:
  static bool is_line_end(char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; }
  PlyBodyBytes& body_;
  std::uint64_t header_lines_;
  std::uint64_t newlines_ = 0;
};

PlyFaceColors read_ascii(const PlyLayout& layout, PlyBodyBytes& body, const std::string& path) {
  AsciiLines lines(body, layout.header_lines);
  PlyFaceColors out;
  std::string word;
  for (const Element& e : layout.elements) {
    const bool is_face = e.name == "face";
    const std::array<int, 3> rgb = is_face ? colour_properties(e) : std::array<int, 3>{-1, -1, -1};
    const int indices = is_face ? index_list(e) : -1;
    for (std::uint64_t index = 0; index < e.count; ++index) {
      std::uint64_t line = 0;  // the element's
      auto fail = [&](const std::string& what) {
        throw SceneError(path + ":" + std::to_string(line), "",
                         (is_face ? "face " : "element '" + excerpt(e.name) + "' ") + std::to_string(index) + ": " + what);
      };
      const bool more = lines.start();
      line = lines.line();
      if (!more) fail("the file ends before it");
      float c[3] = {0, 0, 0};
      std::uint64_t corners = 0;
      PlyFaceHash hash;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!lines.word(word)) fail("the line ends before its '" + excerpt(p.name) + "'");
        if (p.count_bytes > 0) {  // a list: its length, then its entries
          std::uint64_t entries = 0;
          const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), entries);
          if (ec != std::errc() || ptr != word.data() + word.size()) fail("list length '" + excerpt(word) + "' is not a count");
          if (int(k) == indices) corners = entries;
          for (std::uint64_t i = 0; i < entries; ++i) {
            if (!lines.word(word))
              fail("the line ends inside its list '" + excerpt(p.name) + "' of " + std::to_string(entries) + " entries");
            if (int(k) != indices) continue;
            double v = 0;
            if (const std::string problem = parse_ascii(word, p, v); !problem.empty()) fail("vertex index " + problem);
            hash.add(as_index(v));
          }
          continue;
        }
        const int which = int(std::find(rgb.begin(), rgb.end(), int(k)) - rgb.begin());
        if (which == 3) continue;
        double v = 0;
        if (std::string problem = parse_ascii(word, p, v); !problem.empty()) fail("colour " + problem);
        if (const std::string problem = colour_problem(v, p); !problem.empty()) fail(problem);
        c[which] = channel(v, p);
      }
      if (lines.word(word)) fail("the line has more values than its properties ('" + excerpt(word) + "' after the last)");
      lines.end_line();
      if (!is_face) continue;
      if (corners < 3) fail("a face needs 3 or more corners, not " + std::to_string(corners));
      out.colors.push_back({c[0], c[1], c[2]});
      out.corners.push_back(std::uint32_t(std::min<std::uint64_t>(corners, UINT32_MAX)));
      out.hashes.push_back(hash.value());
    }
  }
  if (lines.leftover(word)) {
    throw SceneError(path + ":" + std::to_string(lines.line()), "",
                     "values left over after the last element ('" + excerpt(word) + "')");
  }
  return out;
}

PlyFaceColors read_binary(const PlyLayout& layout, PlyBodyBytes& body, const std::string& path) {
  const bool big_endian = layout.encoding == PlyLayout::Encoding::kBinaryBigEndian;
  std::array<char, 8> raw{};
  PlyFaceColors out;
  for (const Element& e : layout.elements) {
    const bool is_face = e.name == "face";
    if (!is_face && std::none_of(e.properties.begin(), e.properties.end(), [](const auto& p) { return p.count_bytes > 0; })) {
      std::uint64_t bytes = 0;  // fixed-size instances: skipped at once
      for (const auto& p : e.properties) bytes += std::uint64_t(p.value_bytes);
      body.skip(e.count * bytes);
      continue;
    }
    const std::array<int, 3> rgb = is_face ? colour_properties(e) : std::array<int, 3>{-1, -1, -1};
    const int indices = is_face ? index_list(e) : -1;
    if (is_face) out.colors.reserve(std::size_t(std::min<std::uint64_t>(e.count, 1 << 20)));
    for (std::uint64_t index = 0; index < e.count; ++index) {
      auto fail = [&](const std::string& what) {
        throw SceneError(path, "", (is_face ? "face " : "element '" + excerpt(e.name) + "' ") + std::to_string(index) + ": " + what);
      };
      float c[3] = {0, 0, 0};
      std::uint64_t corners = 0;
      PlyFaceHash hash;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (p.count_bytes > 0) {  // a list: its length, then its entries
          if (!body.take(raw.data(), std::size_t(p.count_bytes))) fail("the file ends inside it");
          Property count{"", p.count_bytes, 0, false, false, p.count_signed};
          const auto entries = std::uint64_t(std::max(0.0, binary_value(raw.data(), count, big_endian)));
          if (int(k) != indices) {
            body.skip(entries * std::uint64_t(p.value_bytes));
            continue;
          }
          corners = entries;
          for (std::uint64_t i = 0; i < entries; ++i) {
            if (!body.take(raw.data(), std::size_t(p.value_bytes))) fail("the file ends inside it");
            hash.add(as_index(binary_value(raw.data(), p, big_endian)));
          }
          continue;
        }
        if (!body.take(raw.data(), std::size_t(p.value_bytes))) fail("the file ends inside it");
        const int which = int(std::find(rgb.begin(), rgb.end(), int(k)) - rgb.begin());
        if (which == 3) continue;
        const double v = binary_value(raw.data(), p, big_endian);
        if (const std::string problem = colour_problem(v, p); !problem.empty()) fail(problem);
        c[which] = channel(v, p);
      }
      if (!is_face) continue;
      if (corners < 3) fail("a face needs 3 or more corners, not " + std::to_string(corners));
      out.colors.push_back({c[0], c[1], c[2]});
      out.corners.push_back(std::uint32_t(std::min<std::uint64_t>(corners, UINT32_MAX)));
      out.hashes.push_back(hash.value());
    }
    if (is_face) return out;
  }
  return out;
}

}  // namespace

PlyFaceColors read_ply_face_colors(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                                   const std::string& path) {
  const auto face = std::find_if(layout.elements.begin(), layout.elements.end(), [](const Element& e) { return e.name == "face"; });
  if (face == layout.elements.end() || colour_properties(*face)[0] < 0) return {};
  PlyBodyBytes body(read, body_bytes);
  return layout.encoding == PlyLayout::Encoding::kAscii ? read_ascii(layout, body, path) : read_binary(layout, body, path);
}

}  // namespace radiant
