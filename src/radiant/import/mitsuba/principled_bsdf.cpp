#include "radiant/import/mitsuba/principled_bsdf.h"

#include <algorithm>
#include <string>

#include "radiant/import/mitsuba/textures.h"

namespace radiant {

namespace {

// A [0, 1] parameter given as a value or a texture. `slot`: where a texture goes, for the
// parameters Radiant looks up per hit (else its mean stands in everywhere, noted).
float unit_parameter(const MitsubaElement& e, const char* name, float fallback, MitsubaContext& ctx, int* slot = nullptr) {
  const MitsubaElement* p = find_parameter(e, name);
  if (!p) return fallback;
  if (p->tag == "texture" || p->tag == "ref") {
    const int index = texture_slot(e, name, ctx);
    if (index < 0) return fallback;
    const Rgb mean = texture_mean(ctx.scene.textures[std::size_t(index)]);
    if (slot) *slot = index;
    else ctx.report.count(plugin_name(e) + ": textured '" + name + "' (its mean is used)");
    return std::clamp((mean.r + mean.g + mean.b) / 3, 0.0f, 1.0f);
  }
  const float v = float_parameter(e, name, fallback);
  if (!(v >= 0 && v <= 1)) p->fail(std::string(name) + " must be in [0, 1]");
  return v;
}

}  // namespace

Material principled_material(const MitsubaElement& e, MitsubaContext& ctx, bool thin) {
  Material m;
  m.two_sided = false;  // black from behind without spec_trans, as Mitsuba (twosided wraps it)
  const Rgb base = colour_or_texture(e, "base_color", Rgb(0.5f), ctx, m);
  const float roughness = unit_parameter(e, "roughness", 0.5f, ctx, &m.maps.roughness);
  const float anisotropic = unit_parameter(e, "anisotropic", 0, ctx);
  const float spec_trans = unit_parameter(e, "spec_trans", 0, ctx);
  const float spec_tint = unit_parameter(e, "spec_tint", 0, ctx), sheen = unit_parameter(e, "sheen", 0, ctx);
  const float sheen_tint = unit_parameter(e, "sheen_tint", 0, ctx), flatness = unit_parameter(e, "flatness", 0, ctx);
  if (find_parameter(e, "eta") && find_parameter(e, "specular")) e.fail("give either eta or specular, not both");
  float eta = float_parameter(e, "eta", 1.5f);
  if (!(eta > 0)) e.fail("eta must be > 0");
  if (!thin && find_parameter(e, "specular")) {
    const float specular = std::max(unit_parameter(e, "specular", 0.5f, ctx), spec_trans > 0 ? 1e-3f : 0.0f);
    eta = principled_eta_from_specular(specular);
  }
  if (spec_trans > 0 && eta == 1) eta = 1.001f;  // as Mitsuba: an index-matched boundary cannot refract
  for (const char* rate : {"main_specular_sampling_rate", "clearcoat_sampling_rate", "diffuse_reflectance_sampling_rate",
                           "spec_trans_sampling_rate", "diff_trans_sampling_rate"})
    if (find_parameter(e, rate) && float_parameter(e, rate, 1) != 1)
      ctx.report.count(plugin_name(e) + ": " + rate + " other than 1");
  if (thin) {
    const float diff_trans = float_parameter(e, "diff_trans", 0);
    if (!(diff_trans >= 0 && diff_trans <= 2)) e.fail("diff_trans must be in [0, 2]");
    m.bsdf = PrincipledThin{base, roughness, anisotropic, spec_trans, eta, spec_tint, sheen, sheen_tint, flatness, diff_trans};
    return m;
  }
  const float metallic = unit_parameter(e, "metallic", 0, ctx, &m.maps.metallic);
  m.bsdf = Principled{base, roughness, anisotropic, metallic, spec_trans, eta, spec_tint, sheen, sheen_tint,
                      unit_parameter(e, "clearcoat", 0, ctx), unit_parameter(e, "clearcoat_gloss", 0, ctx), flatness};
  return m;
}

}  // namespace radiant
