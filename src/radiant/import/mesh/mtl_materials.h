#pragma once
// Materials read from mesh files (OBJ's MTL, and whatever else assimp reports in its common
// material keys) and their mapping onto Radiant's models; see docs/scene-format.md.
//   Kd            -> Lambert reflectance                (Ks black or absent)
//   Kd, Ks, Ns    -> Phong kd = Kd, ks = Ks, exponent = Ns
//   Ke            -> emission: the faces become an area light of radiance Ke
//   map_Kd        -> an image texture giving the diffuse colour (decoded from sRGB)
//   map_Ks        -> an image texture giving Phong's ks (sRGB), times Ks where Ks is given
//   map_Ns        -> a scalar texture (raw) times Ns, Phong's exponent
//   bump, map_bump-> a height map (raw), in world units times its -bm multiplier
//   norm          -> a tangent-space normal map (raw)
//   d, map_d      -> opacity: d alone a constant, map_d (raw) times d
//   map_Ke        -> the emission's texture (sRGB), times Ke where Ke is given
// Reflectances are clamped to [0, 1] and, where kd + ks > 1 in a channel, both are scaled by
// 1 / (kd + ks) in that channel so the model conserves energy; each fix is a warning.

#include <optional>
#include <string>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/import/common/import_report.h"
#include "radiant/import/mesh/file_map.h"
#include "radiant/material/material.h"

namespace radiant {

struct FileMaterial {
  std::string name;
  Rgb diffuse{0.8f};    // Kd
  Rgb specular{0};      // Ks
  float shininess = 0;  // Ns
  Rgb emission{0};      // Ke, radiance W sr^-1 m^-2
  // False for the material assimp invents for files without any (PLY and STL always, an OBJ
  // without MTL): such faces get Radiant's default grey.
  bool from_file = false;
  float dissolve = 1;   // d: opacity
  // Image files, relative to the mesh file's folder; empty where the material has none.
  struct Maps {
    FileMap diffuse, specular, shininess;  // map_Kd, map_Ks, map_Ns (glTF: baseColorTexture)
    FileMap bump, normal, opacity;         // bump or map_bump, norm, map_d
    FileMap emission;                      // map_Ke (glTF: the emissive texture)
    FileMap metallic_roughness;            // glTF: roughness in G, metalness in B (linear)
    float bump_multiplier = 1;             // bump's -bm
  } maps = {};
  // glTF 2.0's metallic-roughness factors (pbrMetallicRoughness) with its transmission and
  // IOR extensions, or MTL's PBR extension (Pr, Pm, Ps, Pc, Pcr, aniso, Ni) where a file
  // gives Pr or Pm: the principled material gltf_materials.h makes of them.
  struct MetallicRoughness {
    float metallic = 1, roughness = 1;
    float transmission = 0;  // KHR_materials_transmission
    float ior = 1.5f;        // KHR_materials_ior, MTL Ni
    float sheen = 0, clearcoat = 0, clearcoat_roughness = 0, anisotropy = 0;  // MTL Ps, Pc, Pcr, aniso
  };
  std::optional<MetallicRoughness> pbr;
  // What the file asks for that is not imported, for the importer's one warning line
  // (ImportReport::count).
  std::vector<std::string> unsupported;
};

// The Radiant material for a file's material; problems fixed on the way are warnings in
// `report`, naming `source` (the mesh file) and the material.
Material material_from_file(const FileMaterial& m, const std::string& source, ImportReport& report);

}  // namespace radiant
