#include "radiant/import/mesh/ply_face_colors.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

#include "radiant/color/srgb.h"
#include "radiant/import/mesh/ply_body_bytes.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

// The indices of the face element's red, green and blue properties, or -1s.
std::array<int, 3> colour_properties(const PlyLayout::Element& face) {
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

// A binary scalar of the property's type in the file's byte order.
double binary_value(const char* raw, const PlyLayout::Property& p, bool big_endian) {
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

// A value as a linear colour channel: integers over their type's largest value, from sRGB.
float channel(double v, const PlyLayout::Property& p) {
  if (p.value_float) return float(std::clamp(v, 0.0, 1.0));
  const double largest = std::ldexp(1.0, 8 * p.value_bytes - (p.value_signed ? 1 : 0)) - 1;
  return srgb_decode(float(std::clamp(v / largest, 0.0, 1.0)));
}

}  // namespace

std::vector<Rgb> read_ply_face_colors(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                                      const std::string& path) {
  const bool ascii = layout.encoding == PlyLayout::Encoding::kAscii;
  const bool big_endian = layout.encoding == PlyLayout::Encoding::kBinaryBigEndian;
  PlyBodyBytes body(read, body_bytes);
  std::string word;
  std::array<char, 8> raw{};
  for (const PlyLayout::Element& e : layout.elements) {
    const bool is_face = e.name == "face";
    const std::array<int, 3> rgb = is_face ? colour_properties(e) : std::array<int, 3>{-1, -1, -1};
    if (is_face && rgb[0] < 0) return {};
    if (!is_face && !ascii && std::none_of(e.properties.begin(), e.properties.end(), [](const auto& p) { return p.count_bytes > 0; })) {
      std::uint64_t bytes = 0;  // fixed-size instances: skipped at once
      for (const auto& p : e.properties) bytes += std::uint64_t(p.value_bytes);
      body.skip(e.count * bytes);
      continue;
    }
    std::vector<Rgb> colours;
    if (is_face) colours.reserve(std::size_t(std::min<std::uint64_t>(e.count, 1 << 20)));
    for (std::uint64_t index = 0; index < e.count; ++index) {
      auto fail = [&](const std::string& what) {
        throw SceneError(path, "", "face " + std::to_string(index) + ": " + what);
      };
      float c[3] = {0, 0, 0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyLayout::Property& p = e.properties[k];
        const int which = int(std::find(rgb.begin(), rgb.end(), int(k)) - rgb.begin());
        std::uint64_t entries = 0;
        if (p.count_bytes > 0) {  // a list: its length, then its entries (skipped)
          if (ascii) {
            if (!body.word(word)) fail("the file ends inside it");
            std::from_chars(word.data(), word.data() + word.size(), entries);
            for (std::uint64_t i = 0; i < entries; ++i) body.word(word);
          } else {
            body.take(raw.data(), std::size_t(p.count_bytes));
            PlyLayout::Property count{"", p.count_bytes, 0, false, false, p.count_signed};
            entries = std::uint64_t(std::max(0.0, binary_value(raw.data(), count, big_endian)));
            body.skip(entries * std::uint64_t(p.value_bytes));
          }
          continue;
        }
        double v = 0;
        if (ascii) {
          if (!body.word(word)) fail("the file ends inside it");
          if (which < 3) {
            const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
            if (ec != std::errc() || ptr != word.data() + word.size()) fail("colour '" + word + "' is not a number");
          }
        } else {
          if (!body.take(raw.data(), std::size_t(p.value_bytes))) fail("the file ends inside it");
          if (which < 3) v = binary_value(raw.data(), p, big_endian);
        }
        if (which < 3) {
          if (!std::isfinite(v)) fail("its colour is not finite");
          c[which] = channel(v, p);
        }
      }
      if (is_face) colours.push_back({c[0], c[1], c[2]});
    }
    if (is_face) return colours;
  }
  return {};
}

}  // namespace radiant
