#include "radiant/import/mesh/assimp_material.h"

#include <assimp/GltfMaterial.h>
#include <assimp/ObjMaterial.h>
#include <assimp/material.h>

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

Rgb colour(const aiMaterial& m, const char* key, unsigned type, unsigned index, Rgb fallback) {
  aiColor3D c;
  if (m.Get(key, type, index, c) != AI_SUCCESS) return fallback;
  return {c.r, c.g, c.b};
}

TextureWrap wrap_of(int mode) {
  switch (mode) {
    case aiTextureMapMode_Clamp:
    case aiTextureMapMode_Decal: return TextureWrap::kClamp;
    case aiTextureMapMode_Mirror: return TextureWrap::kMirror;
    default: return TextureWrap::kRepeat;
  }
}

// glTF's sampler filters (the OpenGL enums), and what Radiant's one filter per texture makes
// of them. Minification picks the filter; a nearest magnification is kept only where the
// minification is nearest too (or left to the viewer), as pixel art asks.
constexpr int kGlNearest = 9728, kGlLinear = 9729;

TextureFilter filter_of(int mag, int min, const std::string& slot, std::vector<std::string>& unsupported) {
  const bool mag_nearest = mag == kGlNearest;
  if (min == 0) return mag_nearest ? TextureFilter::kNearest : TextureFilter::kTrilinear;
  if (min == kGlNearest) {
    if (!mag_nearest) unsupported.push_back(slot + ": minFilter NEAREST with magFilter LINEAR (bilinear used)");
    return mag_nearest ? TextureFilter::kNearest : TextureFilter::kBilinear;
  }
  if (mag_nearest) unsupported.push_back(slot + ": magFilter NEAREST with a linear minFilter (the minFilter's used)");
  return min == kGlLinear ? TextureFilter::kBilinear : TextureFilter::kTrilinear;
}

// The first image of `type` with its uv set, wrap and filter; `slot` names it in notes.
FileMap read_map(const aiMaterial& m, aiTextureType type, const std::string& slot, std::vector<std::string>& unsupported) {
  FileMap map;
  aiString file;
  if (m.GetTexture(type, 0, &file) != AI_SUCCESS) return map;
  map.file = file.C_Str();
  int uv_set = 0;
  if (m.Get(AI_MATKEY_UVWSRC(type, 0), uv_set) == AI_SUCCESS && uv_set > 0) {
    map.uv_set = unsigned(uv_set);
    unsupported.push_back(slot + ": texCoord " + std::to_string(uv_set) + " (TEXCOORD_0 used)");
  }
  int u = aiTextureMapMode_Wrap, v = aiTextureMapMode_Wrap;
  const bool has_u = m.Get(AI_MATKEY_MAPPINGMODE_U(type, 0), u) == AI_SUCCESS;
  const bool has_v = m.Get(AI_MATKEY_MAPPINGMODE_V(type, 0), v) == AI_SUCCESS;
  if (!has_u && has_v) u = v;
  map.wrap = wrap_of(u);
  if (has_u && has_v && wrap_of(u) != wrap_of(v)) unsupported.push_back(slot + ": different wrapS and wrapT (wrapS used)");
  if (u == aiTextureMapMode_Decal) unsupported.push_back(slot + ": decal mapping (clamped)");
  int mag = 0, min = 0;
  m.Get(AI_MATKEY_GLTF_MAPPINGFILTER_MAG(type, 0), mag);
  m.Get(AI_MATKEY_GLTF_MAPPINGFILTER_MIN(type, 0), min);
  map.filter = filter_of(mag, min, slot, unsupported);
  return map;
}

}  // namespace

FileMaterial read_file_material(const aiMaterial& m, bool trusted, bool gltf) {
  FileMaterial out;
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
  out.from_file = trusted && out.name != AI_DEFAULT_MATERIAL_NAME;
  if (!out.from_file) return out;
  out.diffuse = colour(m, AI_MATKEY_COLOR_DIFFUSE, Rgb(0.8f));
  out.specular = colour(m, AI_MATKEY_COLOR_SPECULAR, Rgb(0));
  out.emission = colour(m, AI_MATKEY_COLOR_EMISSIVE, Rgb(0));
  float shininess = 0;
  if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS) out.shininess = shininess;
  float dissolve = 1;
  if (m.Get(AI_MATKEY_OPACITY, dissolve) == AI_SUCCESS && std::isfinite(dissolve)) out.dissolve = std::clamp(dissolve, 0.0f, 1.0f);
  std::vector<std::string>& notes = out.unsupported;
  out.maps.diffuse = read_map(m, aiTextureType_DIFFUSE, gltf ? "baseColorTexture" : "map_Kd", notes);
  out.maps.normal = read_map(m, aiTextureType_NORMALS, gltf ? "normalTexture" : "norm", notes);
  out.maps.emission = read_map(m, aiTextureType_EMISSIVE, gltf ? "emissiveTexture" : "map_Ke", notes);
  float multiplier = 1;
  if (m.Get(AI_MATKEY_OBJ_BUMPMULT_HEIGHT(0), multiplier) == AI_SUCCESS && std::isfinite(multiplier))
    out.maps.bump_multiplier = multiplier;
  auto factor = [&](const char* key, unsigned type, unsigned index, float& into) {
    float v = 0;
    if (m.Get(key, type, index, v) != AI_SUCCESS || !std::isfinite(v)) return false;
    into = std::clamp(v, 0.0f, 1.0f);
    return true;
  };
  if (!gltf) {
    out.maps.specular = read_map(m, aiTextureType_SPECULAR, "map_Ks", notes);
    out.maps.shininess = read_map(m, aiTextureType_SHININESS, "map_Ns", notes);
    out.maps.bump = read_map(m, aiTextureType_HEIGHT, "bump", notes);
    out.maps.opacity = read_map(m, aiTextureType_OPACITY, "map_d", notes);
    // MTL's PBR extension (assimp reads Pr and Pm as glTF's factors): a principled material.
    FileMaterial::MetallicRoughness pbr{0, 0.5f};
    const bool has_r = factor(AI_MATKEY_ROUGHNESS_FACTOR, pbr.roughness), has_m = factor(AI_MATKEY_METALLIC_FACTOR, pbr.metallic);
    if (has_r || has_m) {
      aiColor3D sheen(0, 0, 0);
      if (m.Get(AI_MATKEY_SHEEN_COLOR_FACTOR, sheen) == AI_SUCCESS && std::isfinite(sheen.r)) pbr.sheen = std::clamp(sheen.r, 0.0f, 1.0f);
      factor(AI_MATKEY_CLEARCOAT_FACTOR, pbr.clearcoat);
      factor(AI_MATKEY_CLEARCOAT_ROUGHNESS_FACTOR, pbr.clearcoat_roughness);
      factor(AI_MATKEY_ANISOTROPY_FACTOR, pbr.anisotropy);
      if (float ior = 0; m.Get(AI_MATKEY_REFRACTI, ior) == AI_SUCCESS && std::isfinite(ior) && ior > 1) pbr.ior = ior;
      out.pbr = pbr;
    }
    return out;
  }
  // glTF: the metallic-roughness model. assimp gives the factors (defaults 1, as glTF's) and
  // the packed texture under its own key; the shininess it derives from the roughness is no
  // Phong exponent.
  out.shininess = 0;
  FileMaterial::MetallicRoughness pbr;
  float f = 1;
  if (m.Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS && std::isfinite(f)) pbr.metallic = std::clamp(f, 0.0f, 1.0f);
  if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS && std::isfinite(f)) pbr.roughness = std::clamp(f, 0.0f, 1.0f);
  factor(AI_MATKEY_TRANSMISSION_FACTOR, pbr.transmission);
  if (float ior = 0; m.Get(AI_MATKEY_REFRACTI, ior) == AI_SUCCESS && std::isfinite(ior) && ior >= 1) pbr.ior = ior;
  if (aiString file; m.GetTexture(aiTextureType_TRANSMISSION, 0, &file) == AI_SUCCESS) notes.push_back("transmissionTexture (its factor is used)");
  out.pbr = pbr;
  out.maps.metallic_roughness = read_map(m, aiTextureType_UNKNOWN, "metallicRoughnessTexture", notes);
  if (aiString file; m.GetTexture(aiTextureType_LIGHTMAP, 0, &file) == AI_SUCCESS) notes.push_back("occlusionTexture (ignored)");
  return out;
}

}  // namespace radiant
