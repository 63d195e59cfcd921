#include "radiant/import/mesh/gltf_extensions.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>

namespace radiant {

namespace {

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(s[at + std::size_t(i)]);
  return v;
}

// The file's JSON: a .gltf whole, or a .glb's first chunk (after the 12-byte header: length,
// type "JSON"), read alone so that the binary chunk, which assimp has read already, is not.
std::string gltf_json(std::ifstream& in) {
  std::string header(20, '\0');
  in.read(header.data(), 20);
  header.resize(std::size_t(in.gcount()));
  if (header.compare(0, 4, "glTF") != 0) {
    in.clear();
    in.seekg(0);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  if (header.size() < 20 || header.compare(16, 4, "JSON") != 0) return "";
  const std::uint32_t length = le32(header, 12);
  in.seekg(0, std::ios::end);
  if (std::streamoff(length) > std::streamoff(in.tellg()) - 20) return "";  // a chunk beyond the file's end
  in.seekg(20);
  std::string json(length, '\0');
  in.read(json.data(), std::streamsize(json.size()));
  return in.gcount() == std::streamsize(json.size()) ? json : "";
}

}  // namespace

std::vector<float> gltf_emissive_strengths(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string text = gltf_json(in);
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
