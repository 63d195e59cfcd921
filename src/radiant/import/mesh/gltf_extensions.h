#pragma once
// What assimp 5.2 drops from a glTF file and Radiant reads itself: the emissive strength of
// each material (KHR_materials_emissive_strength), which multiplies its emissiveFactor.

#include <string>
#include <vector>

namespace radiant {

// One factor per glTF material, in the file's order (assimp's material order), 1 where the
// material has none; empty if the file's JSON cannot be read (assimp has read it already, so
// this only happens for files assimp would refuse). `.gltf` or `.glb`.
std::vector<float> gltf_emissive_strengths(const std::string& path);

}  // namespace radiant
