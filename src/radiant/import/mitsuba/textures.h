#pragma once
// Mitsuba's textures for a material's main colour: <texture type="checkerboard"> and
// <texture type="bitmap">, nested in the bsdf or named by <ref id>. Internal to the importer.

#include <string_view>

#include "radiant/import/mitsuba/context.h"

namespace radiant {

// The colour parameter `name` of `bsdf`. Given as a texture Radiant reads, it becomes one of
// ctx.scene.textures and `m` names it (Material::maps); the texture's mean,
// clamped to [0, 1], is returned to stand in where one colour is needed. Other textures are
// counted as unsupported and `fallback` is returned; plain colours are read as colours.
Rgb colour_or_texture(const MitsubaElement& bsdf, std::string_view name, Rgb fallback, MitsubaContext& ctx, Material& m);

}  // namespace radiant
