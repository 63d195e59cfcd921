#pragma once
// A thin sheet of glass (a window pane, a soap film): two parallel smooth boundaries so close
// that the light between them leaves where it entered. Of the light that enters, each pass
// between the faces returns a fraction R to the first face: summing the bounces, the sheet
// reflects R' = R + T^2 R / (1 - R^2) and transmits T' = 1 - R' (T = 1 - R, with
// R = F(cos theta, eta) at the first face), and the transmitted light keeps its direction,
// wi = -wo: it enters and leaves the same medium, so no radiance scaling either. Both delta
// lobes; the same from both sides (Mitsuba's and pbrt-v4's thindielectric).

#include <cmath>

#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"

namespace radiant {

struct ThinDielectric {
  float eta = 1.5f;

  // The fraction of the light the sheet reflects, seen at |cos theta| from its normal.
  float reflected(float cos_theta) const {
    const float r = fresnel_dielectric(std::abs(cos_theta), eta);
    if (r >= 1) return 1;
    const float t = 1 - r;
    return r + t * t * r / (1 - r * r);
  }

  Rgb eval(Vec3, Vec3) const { return Rgb(0); }
  float pdf(Vec3, Vec3) const { return 0; }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 /*u*/) const {
    if (wo.z == 0) return {};
    const float r = reflected(wo.z);
    if (u_lobe < r) return {mirror_about_normal(wo), Rgb(1), r, kBsdfSpecular | kBsdfReflection};
    return {-wo, Rgb(1), 1 - r, kBsdfSpecular | kBsdfTransmission};
  }
  // R' + T' = 1: a thin sheet absorbs nothing and transports radiance unchanged.
  Rgb albedo(Vec3 wo) const { return wo.z == 0 ? Rgb(0) : Rgb(1); }
  std::uint8_t flags() const { return kBsdfSpecular | kBsdfReflection | kBsdfTransmission; }
};

}  // namespace radiant
