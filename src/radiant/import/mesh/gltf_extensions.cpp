#include "radiant/import/mesh/gltf_extensions.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace radiant {

namespace {

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(s[at + std::size_t(i)]);
  return v;
}

// A .glb's JSON chunk: after the 12-byte header, the first chunk (length, type "JSON").
std::string glb_json(const std::string& bytes) {
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || bytes.compare(16, 4, "JSON") != 0) return "";
  const std::uint32_t length = le32(bytes, 12);
  if (length > bytes.size() - 20) return "";
  return bytes.substr(20, length);
}

}  // namespace

std::vector<float> gltf_emissive_strengths(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string text = bytes.compare(0, 4, "glTF") == 0 ? glb_json(bytes) : bytes;
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return {};
  const auto materials = doc.find("materials");
  if (materials == doc.end() || !materials->is_array()) return {};
  std::vector<float> out;
  for (const nlohmann::json& m : *materials) {
    float strength = 1;
    if (m.is_object()) {
      const auto ext = m.find("extensions");
      if (ext != m.end() && ext->is_object()) {
        const auto k = ext->find("KHR_materials_emissive_strength");
        if (k != ext->end() && k->is_object()) {
          const auto s = k->find("emissiveStrength");
          if (s != k->end() && s->is_number()) strength = s->get<float>();
        }
      }
    }
    out.push_back(std::isfinite(strength) && strength >= 0 ? strength : -1);  // -1: refused by the caller
  }
  return out;
}

}  // namespace radiant
