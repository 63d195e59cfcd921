#pragma once
// A named material: one BSDF model (a tagged union, so hot loops dispatch without virtual
// calls) and whether it reflects from both faces. See docs/materials.md.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>

#include "radiant/material/blinn.h"
#include "radiant/material/coated_conductor.h"
#include "radiant/material/coated_diffuse.h"
#include "radiant/material/coated_plastic.h"
#include "radiant/material/conductor.h"
#include "radiant/material/dielectric.h"
#include "radiant/material/glossy.h"
#include "radiant/material/lambert.h"
#include "radiant/material/lunar.h"
#include "radiant/material/mirror.h"
#include "radiant/material/oren_nayar.h"
#include "radiant/material/phong.h"
#include "radiant/material/plastic.h"
#include "radiant/material/principled.h"
#include "radiant/material/principled_thin.h"
#include "radiant/material/rough_dielectric.h"
#include "radiant/material/thin_dielectric.h"
#include "radiant/util/visit.h"

namespace radiant {

using Bsdf = std::variant<Lambert, Phong, Blinn, Mirror, Glossy, Plastic, Conductor, Dielectric,
                          OrenNayar, Lunar, RoughDielectric, ThinDielectric, CoatedPlastic,
                          Principled, PrincipledThin, CoatedDiffuse, CoatedConductor>;

// Glass of relative IOR eta and GGX roughness alpha: the smooth model for alpha 0, or for
// eta 1 (an index-matched boundary, which passes light straight through whatever its
// roughness), the rough one otherwise.
inline Bsdf glass(float eta, float alpha) {
  if (alpha > 0 && eta != 1) return RoughDielectric{eta, alpha};
  return Dielectric{eta};
}

// How a roughness texture's value t (clamped to [0, 1]) becomes the GGX alpha of the models.
enum class RoughnessMap : std::uint8_t {
  kAlpha,   // alpha = t (JSON, Mitsuba)
  kSqrt,    // alpha = sqrt(t): t is alpha^2 (pbrt-v4's remapped roughness)
  kSquare,  // alpha = t^2: t is perceptual roughness (glTF)
};
inline float alpha_of(RoughnessMap map, float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return map == RoughnessMap::kSqrt ? std::sqrt(t) : map == RoughnessMap::kSquare ? t * t : t;
}

// Which of a material's parameters come from textures: indices into Scene::textures, -1 for
// none. Scalar parameters read the mean of a texture's three channels (a ChannelTexture picks
// one of them). See docs/textures.md.
struct TextureSlots {
  int reflectance = -1;  // the BSDF's main colour (set_reflectance, textured_bsdf.h)
  int specular = -1;     // Phong's and Blinn's ks
  int roughness = -1;    // the GGX alpha of Glossy, Plastic and Conductor; Principled's roughness
  int metallic = -1;     // Principled's metallic
  RoughnessMap roughness_map = RoughnessMap::kAlpha;  // what the roughness texture gives
  int exponent = -1;     // Phong's and Blinn's cosine exponent
  int normal = -1;       // tangent-space normal map: colour (x, y, z) / 2 + 1/2, read raw
  // The tangent frame's y axis: along dpdv (glTF's and Blender's handedness, which follows
  // mirrored uvs), or n x tangent whatever the uvs do (pbrt's and Mitsuba's).
  bool bitangent_from_uv = true;
  int bump = -1;         // height map, in world units times bump_scale along the normal
  float bump_scale = 1;
  int opacity = -1;      // coverage: 0 is a hole, 1 solid, between: that fraction of rays stop
  // The main colour is the mesh's interpolated vertex colour (times the reflectance texture,
  // if any) where the mesh has vertex colours.
  bool vertex_colors = false;

  bool any_parameter() const {
    return reflectance >= 0 || specular >= 0 || roughness >= 0 || metallic >= 0 || exponent >= 0 || vertex_colors;
  }
  bool any_detail() const { return normal >= 0 || bump >= 0; }
};

// A composite material has no BSDF of its own: it stands for two others in Scene::materials.
//   kBlend: `a` with weight 1 - w and `b` with weight w (Mitsuba's blendbsdf, pbrt-v4's mix),
//           w = `weight` or the channel mean of texture `weight_texture`, clamped to [0, 1];
//   kSides: `a` seen from the front, `b` from behind (Mitsuba's twosided with two BSDFs).
// The ray tracer picks one part per hit with those probabilities (material_choice.h), as
// pbrt-v4 does: the estimate's expectation is the blend. The rasterizer and radiosity weigh
// the parts' results instead.
struct MaterialParts {
  enum class Kind : std::uint8_t { kNone, kBlend, kSides };
  Kind kind = Kind::kNone;
  int a = -1, b = -1;  // indices into Scene::materials
  float weight = 0.5f;
  int weight_texture = -1;
};

struct Material {
  std::string name;
  Bsdf bsdf = Lambert{};
  // Opaque BRDFs are two-sided by default: seen from the back (wo.z < 0 in the frame of the
  // stored normal) the integrator flips the shading frame to the viewer's side, so the
  // surface reflects as if its normal were flipped. One-sided surfaces are black from behind.
  // Ignored for models that handle both sides themselves (see handles_both_sides).
  bool two_sided = true;
  TextureSlots maps = {};  // the parameters and surface detail that textures give
  MaterialParts parts = {};  // a composite's parts (its bsdf is then unused)

  bool composite() const { return parts.kind != MaterialParts::Kind::kNone; }
};

[[gnu::always_inline]] inline Rgb eval(const Bsdf& bsdf, Vec3 wo, Vec3 wi) {
  return switch_visit([&](const auto& m) { return m.eval(wo, wi); }, bsdf);
}
[[gnu::always_inline]] inline float pdf(const Bsdf& bsdf, Vec3 wo, Vec3 wi) {
  return switch_visit([&](const auto& m) { return m.pdf(wo, wi); }, bsdf);
}
[[gnu::always_inline]] inline BsdfSample sample(const Bsdf& bsdf, Vec3 wo, float u_lobe, Vec2 u) {
  return switch_visit([&](const auto& m) { return m.sample(wo, u_lobe, u); }, bsdf);
}
// Whether sample() reads its u_lobe number: integrators draw it only for models with more
// than one lobe.
inline bool picks_lobe(const Bsdf& bsdf) {
  return switch_visit([](const auto& m) { return std::decay_t<decltype(m)>::kPicksLobe; }, bsdf);
}
// Directional albedo: the fraction of uniform incident radiance reflected towards wo
// (radiosity, the rasterizer's ambient term, tests).
inline Rgb albedo(const Bsdf& bsdf, Vec3 wo) {
  return switch_visit([&](const auto& m) { return m.albedo(wo); }, bsdf);
}
inline std::uint8_t flags(const Bsdf& bsdf) {
  return switch_visit([](const auto& m) { return m.flags(); }, bsdf);
}
// Every lobe is a delta lobe: eval() and pdf() are 0 everywhere, only sample() reflects.
inline bool is_delta(const Bsdf& bsdf) {
  const std::uint8_t f = flags(bsdf);
  return (f & kBsdfSpecular) != 0 && (f & (kBsdfDiffuse | kBsdfGlossy)) == 0;
}
// The model's roughness has a direction: it must be evaluated in a frame whose x axis is the
// surface's tangent (dpdu), not in an arbitrary frame around the normal.
inline bool is_anisotropic(const Bsdf& bsdf) {
  return switch_visit(
      [](const auto& m) {
        if constexpr (requires { m.anisotropic(); }) return m.anisotropic();
        else return false;
      },
      bsdf);
}
// Transmissive models tell the two sides apart themselves (wo.z < 0 is inside): integrators
// must pass them the frame of the stored normal, never flipped.
inline bool handles_both_sides(const Bsdf& bsdf) { return (flags(bsdf) & kBsdfTransmission) != 0; }

}  // namespace radiant
