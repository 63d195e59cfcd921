#pragma once
// Mitsuba's textures: <texture type="checkerboard"> and <texture type="bitmap">, nested in
// the bsdf or named by <ref id>, for a material's parameters and its normal, bump and
// opacity maps. Internal to the importer.

#include <string_view>

#include "radiant/import/mitsuba/context.h"

namespace radiant {

// The colour parameter `name` of `bsdf`. Given as a texture Radiant reads, it becomes one of
// ctx.scene.textures and `m` names it (Material::maps); the texture's mean,
// clamped to [0, 1], is returned to stand in where one colour is needed. Other textures are
// counted as unsupported and `fallback` is returned; plain colours are read as colours. A
// <texture type="mesh_attribute"> named vertex_color or face_color makes the mesh's colours
// the main colour (m.maps.vertex_colors; face colours are per-vertex by then, mesh_file.h).
Rgb colour_or_texture(const MitsubaElement& bsdf, std::string_view name, Rgb fallback, MitsubaContext& ctx, Material& m);

// Whether `object` (a shape, a bsdf, a texture), or a bsdf or texture nested in it or
// referenced from it, reads the mesh attribute `name` (<texture type="mesh_attribute">): a
// look ahead, before the shape's geometry is loaded, that reads nothing.
bool uses_mesh_attribute(const MitsubaElement& object, std::string_view name, const MitsubaContext& ctx);

// The <texture> a parameter element is or refers to (<ref id>), or null if it is no texture.
const MitsubaElement* texture_element(const MitsubaElement& parameter, MitsubaContext& ctx);
// The index in ctx.scene.textures of a texture element Radiant reads (converted once per
// element); -1 for other types.
int texture_index(const MitsubaElement& texture, MitsubaContext& ctx);
// Parameter `name` as a texture index: a texture (nested or by reference), or a plain value
// made a constant texture; -1 if absent or a texture type Radiant does not read (counted).
int texture_slot(const MitsubaElement& parent, std::string_view name, MitsubaContext& ctx);

}  // namespace radiant
