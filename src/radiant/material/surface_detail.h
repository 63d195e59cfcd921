#pragma once
// Surface detail: normal maps and bump maps bend the shading normal, so that a flat triangle
// shades like a finer surface. Every renderer applies them the same way, to any BSDF.

#include <vector>

#include "radiant/geometry/surface_uv.h"
#include "radiant/material/material.h"
#include "radiant/material/texture.h"

namespace radiant {

// The normal a tangent-space normal map's colour stands for: (2c - 1) in the frame of the
// tangent (dpdu made perpendicular to ns), the bitangent (ns x tangent, turned toward dpdv
// when `bitangent_from_uv`, so that mirrored uvs work) and ns. A colour of (0.5, 0.5, 1)
// gives ns itself.
Vec3 normal_mapped(Vec3 ns, const UvTangents& tangents, Rgb colour, bool bitangent_from_uv = true);

// The normal of the surface displaced by h along ns, p'(u, v) = p + h(u, v) ns, from the
// height's derivatives: n' = dp'/du x dp'/dv with dp'/du = dpdu + ns dh/du (the term in
// h dn/du is left out, as the normal's own variation over a triangle is unknown here).
Vec3 bumped(Vec3 ns, const UvTangents& tangents, float dhdu, float dhdv);

// The material's normal and bump maps applied to ns at uv; ns where it has none.
// `footprint` filters the lookups and sets the step of the bump map's differences.
Vec3 detail_normal(const Material& m, const std::vector<Texture>& textures, Vec2 uv, const UvFootprint& footprint,
                   Vec3 ns, const UvTangents& tangents);

// Shading-normal safety: a bent normal can face away from the viewer, or reflect the view
// direction into the surface, and a BSDF in its frame would then be black there. Where that
// happens the normal is turned toward the geometric one (along their great circle) until wo is
// above it and its mirror direction of wo rises at least min(0.01, 0.9 cos) above the
// surface: the fix Blender Cycles applies (ensure_valid_reflection), here in closed form (the
// root of a quadratic along the great circle).
// ns and ng are the stored normals (on the same side); the result is too, whichever side wo
// is on.
Vec3 keep_reflection_above(Vec3 ns, Vec3 ng, Vec3 wo);

}  // namespace radiant
