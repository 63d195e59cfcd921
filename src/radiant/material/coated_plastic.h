#pragma once
// Mitsuba 3's `plastic` and `roughplastic`, as Mitsuba defines them (src/bsdfs/plastic.cpp,
// roughplastic.cpp, render/microfacet.h, render/fresnel.h): a dielectric coat of relative IOR
// eta over a Lambertian body, with the light that the coat reflects back down summed in closed
// form. Radiant's own Plastic (plastic.h) drops that light and the 1/eta^2; this model is for
// scenes that must look as they do in Mitsuba. With t(mu) what the coat lets through at
// cos theta = mu and R_int the coat's reflectance for diffuse light from inside:
//   f = coat + body' t(cos_o) t(cos_i) / (pi eta^2)
//   body' = diffuse / (1 - R_int)             (linear, Mitsuba's default: keeps texture colours)
//   body' = diffuse / (1 - diffuse R_int)     (nonlinear: the physical sum of the bounces)
// smooth (`plastic`):  coat = delta mirror of weight F(cos_o) specular_reflectance;
//                      t = 1 - F (exact Fresnel); R_int = Mitsuba's fit of the diffuse Fresnel
//                      reflectance at 1/eta (Egan and Hilgeman 1973 below 1, d'Eon and Irving
//                      2011 above).
// rough (`roughplastic`): coat = specular_reflectance F(wo.h) D(h) G1(wo, h) G1(wi, h) /
//                      (4 cos_o cos_i), GGX or Beckmann with Mitsuba's separable Smith term
//                      (Beckmann's G1 by the rational fit Mitsuba uses); t and R_int from the
//                      table Mitsuba precomputes for the given alpha and eta
//                      (rough_transmittance_table.h).
// Lobes are picked as Mitsuba picks them: the coat with probability
//   p = (1 - t(cos_o)) w / ((1 - t(cos_o)) w + t(cos_o) (1 - w)),
// w = specular_sampling_weight = mean(specular) / (mean(diffuse) + mean(specular)), the means
// over the whole texture (so a textured diffuse does not change it per hit).
//
// Why the tables sit behind a pointer (option b) and not in a fit (option a): t(mu) is a
// function of three variables that drops steeply near grazing and near alpha = 1, and what is
// wanted is Mitsuba's table, whose definition (64 nodes, linear interpolation, R_int as a plain
// mean over the nodes) is simple to reproduce exactly and hard to fit to 0.5% everywhere. The
// table is built once per (alpha, eta, distribution) at scene load and never changes, so the
// model stays a small trivially copyable value; eval reads two entries and one float.
//
// Where this differs from Mitsuba (all noted in docs/draft_coated_plastic.md):
//   - alpha below kMinAlpha (1e-3) is raised to it (Mitsuba: 1e-4), as in every Radiant model.
//   - Beckmann's coat is sampled from D cos theta_h (Radiant's Beckmann), not Mitsuba's visible
//     normals: the same expected value, more samples lost below the horizon at grazing angles.
//     GGX samples its visible normals as Mitsuba does.
//   - Textured specular_reflectance is not looked up per hit (Mitsuba allows it; rarely used).
//   - The smooth model's albedo() uses Mitsuba's Fdr fit for the body's exit (0.1% off).

#include <cmath>
#include <cstdint>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/beckmann.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"
#include "radiant/material/rough_transmittance_table.h"
#include "radiant/math/sampling.h"

namespace radiant {

// Mitsuba's fresnel_diffuse_reflectance(eta): the cosine-weighted hemispherical mean of the
// Fresnel reflectance for light arriving through a boundary of relative IOR eta, by the fits
// that Mitsuba cherry-picks (each within about 0.1% over 1 to 2 and its side of 1).
inline float mitsuba_fresnel_diffuse_reflectance(float eta) {
  if (eta < 1) return -1.4399f * eta * eta + 0.7099f * eta + 0.6681f + 0.0636f / eta;
  const float i = 1 / eta, i2 = i * i, i3 = i2 * i, i4 = i3 * i, i5 = i4 * i;
  return 0.919317f - 3.4793f * i + 6.75335f * i2 - 7.80989f * i3 + 4.98554f * i4 - 1.36881f * i5;
}

// Mitsuba's steering of samples between coat and body, from the textures' channel means.
inline float mitsuba_specular_sampling_weight(float diffuse_mean, float specular_mean) {
  const float sum = diffuse_mean + specular_mean;
  return sum > 0 ? specular_mean / sum : 0.5f;
}

struct CoatedPlastic {
  // Roughplastic's table, which also holds the coat's alpha and distribution; null for the
  // smooth plastic. First, so the struct packs into 48 bytes.
  const RoughTransmittanceTable* rough = nullptr;
  Rgb diffuse{0.5f};               // diffuse_reflectance (the texturable main colour)
  Rgb specular_reflectance{1};     // a tint on the coat; physically 1
  float eta = 1.49f / 1.000277f;   // int_ior / ext_ior (polypropylene in air)
  float specular_sampling_weight = 2.0f / 3;
  bool nonlinear = false;

  bool smooth() const { return rough == nullptr; }
  float alpha() const { return smooth() ? 0 : rough->alpha; }

  // What the coat lets through at cos theta = mu, on the way in or out.
  float transmittance(float mu) const {
    return smooth() ? 1 - fresnel_dielectric(mu, eta) : rough->external_transmittance(mu);
  }
  float internal_reflectance() const {
    return smooth() ? mitsuba_fresnel_diffuse_reflectance(1 / eta) : rough->internal_reflectance;
  }
  // The body with its internal bounces summed: diffuse / (1 - R_int), or / (1 - diffuse R_int).
  Rgb body() const {
    const float r = internal_reflectance();
    auto channel = [&](float d) { return d / (1 - (nonlinear ? d * r : r)); };
    return {channel(diffuse.r), channel(diffuse.g), channel(diffuse.b)};
  }
  float coat_probability(float cos_o) const {
    const float t = transmittance(cos_o), w = specular_sampling_weight;
    const float coat = (1 - t) * w, body_part = t * (1 - w);
    return coat + body_part > 0 ? coat / (coat + body_part) : w;
  }

  // Mitsuba's G1 of direction v by the microfacet h, zero where v sees the facet's back.
  float smith_g1(Vec3 v, Vec3 h) const {
    if (dot(v, h) * v.z <= 0) return 0;
    const float a = rough->alpha;
    return mitsuba_smith_g1(a * a * (v.x * v.x + v.y * v.y) / (v.z * v.z), rough->beckmann);
  }
  // The rough coat's f, before the specular tint.
  float coat(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    const float d = rough->beckmann ? Beckmann{rough->alpha}.D(h) : Ggx{rough->alpha}.D(h);
    return fresnel_dielectric(dot(wo, h), eta) * d * smith_g1(wo, h) * smith_g1(wi, h) / (4 * wo.z * wi.z);
  }
  float coat_pdf(Vec3 wo, Vec3 wi) const {
    return rough->beckmann ? Beckmann{rough->alpha}.reflection_pdf(wo, wi) : Ggx{rough->alpha}.reflection_pdf(wo, wi);
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    const Rgb b = body() * (transmittance(wo.z) * transmittance(wi.z) * kInvPi / (eta * eta));
    return smooth() ? b : b + specular_reflectance * coat(wo, wi);
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    const float pc = coat_probability(wo.z);
    const float body_pdf = (1 - pc) * cosine_hemisphere_pdf(wi.z);
    return smooth() ? body_pdf : body_pdf + pc * coat_pdf(wo, wi);
  }
  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z <= 0) return {};
    const float pc = coat_probability(wo.z);
    const bool coat_lobe = u_lobe < pc;
    if (coat_lobe && smooth()) {
      const float f = fresnel_dielectric(wo.z, eta);
      return {mirror_about_normal(wo), specular_reflectance * (f / pc), pc, kBsdfSpecular | kBsdfReflection};
    }
    Vec3 wi;
    if (coat_lobe) {
      const Vec3 h = rough->beckmann ? Beckmann{rough->alpha}.sample_normal(u)
                                     : Ggx{rough->alpha}.sample_visible_normal(wo, u);
      if (dot(wo, h) <= 0) return {};
      wi = reflect(wo, h);
    } else {
      wi = sample_cosine_hemisphere(u);
    }
    if (wi.z <= 0) return {};
    const float p = pdf(wo, wi);
    if (!(p > 0)) return {};
    const std::uint8_t lobe = coat_lobe ? kBsdfGlossy : kBsdfDiffuse;
    return {wi, eval(wo, wi) * (wi.z / p), p, static_cast<std::uint8_t>(lobe | kBsdfReflection)};
  }
  // Smooth: F(cos_o) tint + body' (1 - F(cos_o)) (1 - Fdr_ext) / eta^2, the body's exit
  // integrated with Mitsuba's Fdr fit; rough: the sampled estimate.
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    if (!smooth()) return estimate_albedo(*this, wo);
    const float f = fresnel_dielectric(wo.z, eta);
    const float exit = (1 - mitsuba_fresnel_diffuse_reflectance(eta)) / (eta * eta);
    return specular_reflectance * f + body() * ((1 - f) * exit);
  }
  std::uint8_t flags() const {
    return static_cast<std::uint8_t>(kBsdfDiffuse | kBsdfReflection | (smooth() ? kBsdfSpecular : kBsdfGlossy));
  }
};

// Mitsuba's `plastic` (eta = int_ior / ext_ior).
inline CoatedPlastic mitsuba_plastic(Rgb diffuse, float eta, bool nonlinear = false, Rgb specular = Rgb(1)) {
  CoatedPlastic p;
  p.diffuse = diffuse;
  p.specular_reflectance = specular;
  p.eta = eta;
  p.nonlinear = nonlinear;
  const auto mean = [](Rgb c) { return (c.r + c.g + c.b) / 3; };
  p.specular_sampling_weight = mitsuba_specular_sampling_weight(mean(diffuse), mean(specular));
  return p;
}

// Mitsuba's `roughplastic`: builds (or finds) its table, so call it at scene load.
inline CoatedPlastic mitsuba_rough_plastic(Rgb diffuse, float alpha, float eta, bool beckmann,
                                           bool nonlinear = false, Rgb specular = Rgb(1)) {
  CoatedPlastic p = mitsuba_plastic(diffuse, eta, nonlinear, specular);
  p.rough = rough_transmittance_table(alpha, eta, beckmann);
  return p;
}

}  // namespace radiant
