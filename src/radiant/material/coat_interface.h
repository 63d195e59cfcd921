#pragma once
// The dielectric boundary on top of a layered BSDF (layered.h), seen by the random walk:
// smooth (Dielectric's delta lobes) or rough (RoughDielectric's GGX lobes), with the two
// things the walk needs that the models themselves do not offer:
//  - sampling restricted to one branch (reflection or transmission), as pbrt-v4's
//    BxDFReflTransFlags do, with the probability that the unrestricted sampler would have
//    taken that branch (`branch`), which the density estimate of layered.h multiplies in;
//  - the density of the restricted transmission, for the MIS weights of the f estimate.
// Values are radiance transport from wo, as in the models (the 1 / e^2 of refraction
// included). pbrt-v4 takes an index-matched boundary (eta = 1) as smooth whatever its
// roughness: light passes it undeviated, which RoughDielectric cannot express.
// Isotropic: alpha is one number. Anisotropic GGX plugs in here (alpha_u, alpha_v in place of
// alpha, handed to RoughDielectric's distribution); the walk only calls this interface.

#include <cmath>

#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"
#include "radiant/material/rough_dielectric.h"

namespace radiant {

// One event at a layer boundary. For a delta event `pdf` is the discrete probability of the
// sample, as in BsdfSample.
struct LayerEvent {
  Vec3 wi;
  Rgb value;         // f |cos theta_i| / pdf
  float pdf = 0;     // density of this (possibly restricted) sampler
  float branch = 1;  // probability the unrestricted sampler takes this branch
  bool delta = false;
  bool valid() const { return pdf > 0; }
};

enum class Branch : std::uint8_t { kAny, kReflect, kTransmit };

struct CoatInterface {
  float eta = 1.5f;
  float alpha = 0;  // GGX alpha; below kMinAlpha the boundary is smooth (pbrt: "effectively smooth")

  bool smooth() const { return alpha < kMinAlpha || eta == 1; }
  RoughDielectric rough() const { return {eta, alpha}; }

  // f and the unrestricted sampler's density; 0 for a smooth boundary (delta lobes).
  Rgb f(Vec3 wo, Vec3 wi) const { return smooth() ? Rgb(0) : rough().eval(wo, wi); }
  float pdf(Vec3 wo, Vec3 wi) const { return smooth() ? 0 : rough().pdf(wo, wi); }

  // Density of the sampler restricted to transmission (wo and wi on opposite sides).
  float transmit_pdf(Vec3 wo, Vec3 wi) const {
    if (smooth() || wo.z * wi.z >= 0) return 0;
    const RoughDielectric d = rough();
    Vec3 h;
    float e;
    if (!d.half_vector(wo, wi, h, e)) return 0;
    const float t = 1 - fresnel_dielectric(dot(wo, h), eta);
    return t > 0 ? d.pdf(wo, wi) / t : 0;
  }

  LayerEvent sample(Vec3 wo, float u_lobe, Vec2 u, Branch branch) const {
    if (wo.z == 0) return {};
    return smooth() ? sample_smooth(wo, u_lobe, branch) : sample_rough(wo, u_lobe, u, branch);
  }

 private:
  LayerEvent sample_smooth(Vec3 wo, float u_lobe, Branch branch) const {
    const float r = fresnel_dielectric(wo.z, eta);
    const bool reflect = branch == Branch::kReflect || (branch == Branch::kAny && u_lobe < r);
    if (reflect) {
      if (!(r > 0)) return {};
      const float p = branch == Branch::kAny ? r : 1;
      return {mirror_about_normal(wo), Rgb(r / p), p, r, true};
    }
    const float t = 1 - r;
    if (!(t > 0)) return {};
    const float e = wo.z > 0 ? eta : 1 / eta;
    const auto wt = refract(wo, {0, 0, wo.z > 0 ? 1.0f : -1.0f}, e);
    if (!wt) return {};
    const float p = branch == Branch::kAny ? t : 1;
    return {*wt, Rgb(t / (e * e * p)), p, t, true};
  }

  LayerEvent sample_rough(Vec3 wo, float u_lobe, Vec2 u, Branch branch) const {
    const RoughDielectric d = rough();
    const Vec3 h = d.ggx().sample_visible_normal(wo.z > 0 ? wo : -wo, u);
    const float wo_h = dot(wo, h);
    if (wo_h * wo.z <= 0) return {};
    const float fr = fresnel_dielectric(wo_h, eta);
    const bool reflect = branch == Branch::kReflect || (branch == Branch::kAny && u_lobe < fr);
    Vec3 wi;
    if (reflect) {
      wi = h * (2 * wo_h) - wo;
      if (wi.z * wo.z <= 0) return {};
    } else {
      const auto t = refract(wo, wo_h > 0 ? h : -h, wo.z > 0 ? eta : 1 / eta);
      if (!t || t->z * wo.z >= 0) return {};
      wi = *t;
    }
    const float chosen = reflect ? fr : 1 - fr;
    const float full = d.pdf(wo, wi);
    const float p = branch == Branch::kAny ? full : full / chosen;
    if (!(p > 0) || !(chosen > 0) || !std::isfinite(p)) return {};
    return {wi, d.eval(wo, wi) * (std::abs(wi.z) / p), p, chosen, false};
  }
};

}  // namespace radiant
