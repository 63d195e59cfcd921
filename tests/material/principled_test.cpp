// The principled BSDF's values (material/principled.h): Mitsuba 3's own reference numbers, an
// independent transcription of Burley 2012 as Mitsuba weights it, the metallic, roughness and
// glass limits, sheen, clearcoat and diffuse against hand-derived closed forms, the white
// furnace, and albedo() against brute-force integration.

#include "radiant/material/principled.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "radiant/material/rough_dielectric.h"
#include "radiant/math/rng.h"
#include "mitsuba_reference.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

Vec3 inside(Vec3 w) { return {w.x, w.y, -w.z}; }
double schlick5(double c) { return std::pow(std::clamp(1 - c, 0.0, 1.0), 5); }

// Burley 2012 written from the paper, in double precision and independently of principled_lobes.h:
// the diffuse as (1 + (Fd90 - 1) w_o)(1 + (Fd90 - 1) w_i) / pi, a GGX specular with separable
// Smith masking, sheen, and Mitsuba's clearcoat (without 1 / (4 cos cos)). Reflection outside
// only, spec_trans 0, flatness 0; Fresnel of the dielectric part from fresnel.h.
struct Reference {
  Principled p;
  double ggx_d(double hx, double hy, double hz, double ax, double ay) const {
    const double t = hx * hx / (ax * ax) + hy * hy / (ay * ay) + hz * hz;
    return 1 / (M_PI * ax * ay * t * t);
  }
  double ggx_g1(Vec3 w, double ax, double ay) const {
    const double t2 = (ax * ax * w.x * w.x + ay * ay * w.y * w.y) / (double(w.z) * w.z);
    return 2 / (1 + std::sqrt(1 + t2));
  }
  Rgb specular(Vec3 wo, Vec3 wi) const {
    const double a = double(p.roughness) * p.roughness, aspect = std::sqrt(1 - 0.9 * p.anisotropy);
    const double ax = std::max(1e-3, a / aspect), ay = std::max(1e-3, a * aspect);
    const Vec3 h = normalize(wo + wi);
    const double cd = dot(wo, h), w = schlick5(cd);
    const double dg = ggx_d(h.x, h.y, h.z, ax, ay) * ggx_g1(wo, ax, ay) * ggx_g1(wi, ax, ay) / (4.0 * wo.z * wi.z);
    const double r0 = std::pow((p.eta - 1) / (p.eta + 1), 2), lum = p.base_color.luminance();
    Rgb f;
    for (int c = 0; c < 3; ++c) {
      const double base = p.base_color[c], tint = lum > 0 ? base / lum : 1;
      const double metal = base + (1 - base) * w, tinted = tint * r0 + (1 - tint * r0) * w;
      const double fc = (1 - p.metallic) * (1 - p.spec_tint) * fresnel_dielectric(float(cd), p.eta) + p.metallic * metal +
                        (1 - p.metallic) * p.spec_tint * tinted;
      (c == 0 ? f.r : c == 1 ? f.g : f.b) = float(fc * dg);
    }
    return f;
  }
  double diffuse(Vec3 wo, Vec3 wi) const {  // without the base colour
    const double cd = dot(wi, normalize(wo + wi));
    const double fd90 = 0.5 + 2 * p.roughness * cd * cd;
    return (1 + (fd90 - 1) * schlick5(wo.z)) * (1 + (fd90 - 1) * schlick5(wi.z)) / M_PI;
  }
  double sheen(Vec3 wo, Vec3 wi) const { return p.sheen * (1 - p.metallic) * schlick5(dot(wi, normalize(wo + wi))); }
  double clearcoat(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    const double a = 0.1 + (0.001 - 0.1) * p.clearcoat_gloss, a2 = a * a;
    const double d = (a2 - 1) / (M_PI * std::log(a2) * (1 + (a2 - 1) * h.z * h.z));
    const auto g1 = [](double c) { return 2 / (1 + std::sqrt(1 + 0.0625 * (1 - c * c) / (c * c))); };
    return 0.25 * p.clearcoat * (0.04 + 0.96 * schlick5(dot(wo, h))) * d * g1(wo.z) * g1(wi.z);
  }
  Rgb eval(Vec3 wo, Vec3 wi) const {
    const double lum = p.base_color.luminance();
    Rgb f = specular(wo, wi);
    for (int c = 0; c < 3; ++c) {
      const double base = p.base_color[c], tint = lum > 0 ? base / lum : 1;
      const double sheen_c = 1 + (tint - 1) * p.sheen_tint;
      const double v = (1 - p.metallic) * base * diffuse(wo, wi) + sheen(wo, wi) * sheen_c + clearcoat(wo, wi);
      (c == 0 ? f.r : c == 1 ? f.g : f.b) += float(v);
    }
    return f;
  }
};

Principled every_lobe(Rgb base) {
  Principled p;
  p.base_color = base;
  p.roughness = 0.45f, p.anisotropy = 0.6f, p.metallic = 0.25f, p.spec_tint = 0.5f, p.sheen = 1, p.sheen_tint = 0.5f;
  p.clearcoat = 1, p.clearcoat_gloss = 0.3f, p.eta = 1.45f;
  return p;
}

void expect_near_rgb(Rgb a, Rgb b, float rel, const std::string& where) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], rel * std::max(1e-3f, std::abs(b[c]))) << where << " channel " << c;
}

// Mitsuba's src/bsdfs/tests/test_principled.py pins pdf() and eval()'s red channel (f cos_i) for
// one material and a viewer at (1, 0, 1) (not normalised, as in that test) over 20 light
// directions; every lobe but the back side takes part. Matching them is matching Mitsuba.
TEST(Principled, MatchesMitsubasReferenceValues) {
  Principled p;
  p.metallic = 0.3f, p.spec_tint = 0.6f, p.eta = principled_eta_from_specular(0.4f), p.anisotropy = 0.3f;
  p.clearcoat = 0.3f, p.clearcoat_gloss = 0.5f, p.sheen = 0.9f, p.sheen_tint = 0.9f, p.spec_trans = 0.5f;
  p.flatness = 0.5f;
  const double pdf_true[] = {0.17007458209991455, 0.15398569405078888, 0.14061447978019714, 0.12924496829509735,
                             0.1193309798836708,  0.1104581207036972,  0.10231398791074753, 0.09466464817523956,
                             0.08733665198087692, 0.08020336925983429, 0.07317451387643814, 0.06618815660476685,
                             0.0592045858502388,  0.052201706916093826, 0.045171335339546204, 0.03811638057231903,
                             0.031048627570271492, 0.02398696169257164, 0.016955917701125145, 0.009984553791582584};
  const double eval_true[] = {0.06804995983839035,  0.06425636261701584,  0.060901228338479996, 0.057847555726766586,
                              0.05498623475432396,  0.05223095044493675,  0.049513764679431915, 0.04678140580654144,
                              0.04399249702692032,  0.04111534729599953,  0.03812596574425697,  0.03500543162226677,
                              0.031735487282276154, 0.02829158864915371,  0.024633212015032768, 0.02069348469376564,
                              0.01637275144457817,  0.011544802226126194, 0.006091561634093523, 4.703659982886835e-18};
  test::expect_mitsuba_reference_values(p, pdf_true, eval_true);
}

// Everywhere outside, for opaque parameter sets, eval() is the transcription above.
TEST(Principled, AgreesWithAnIndependentTranscriptionOfBurley2012) {
  Principled metal;
  metal.base_color = {0.95f, 0.64f, 0.54f}, metal.metallic = 1, metal.roughness = 0.3f;
  Principled plain;
  plain.roughness = 0.8f, plain.base_color = {0.2f, 0.6f, 0.3f};
  std::mt19937 rng(2);
  for (const Principled& p : {every_lobe({0.8f, 0.5f, 0.3f}), metal, plain}) {
    const Reference ref{p};
    for (int k = 0; k < 2000; ++k) {
      const Vec3 wo = test::random_upper_direction(rng), wi = test::random_upper_direction(rng);
      expect_near_rgb(p.eval(wo, wi), ref.eval(wo, wi), 2e-4f, "pair " + std::to_string(k));
    }
  }
}

// metallic 1: f is a GGX lobe with Schlick's F0 = base_color, nothing else (no diffuse, sheen
// or transmission), with alpha = roughness^2 in both directions when anisotropic is 0.
TEST(Principled, MetallicOneIsASchlickGgxLobe) {
  Principled p;
  p.metallic = 1, p.base_color = {0.9f, 0.6f, 0.2f}, p.roughness = 0.4f, p.sheen = 1;
  std::mt19937 rng(4);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 wo = test::random_upper_direction(rng), wi = test::random_upper_direction(rng);
    const Vec3 h = normalize(wo + wi);
    const double alpha = 0.16, a2 = alpha * alpha;  // 0.4^2
    const double t = h.z * h.z * (a2 - 1) + 1;
    const double d = a2 / (M_PI * t * t);
    const auto g1 = [&](Vec3 w) { return 2 / (1 + std::sqrt(1 + a2 * (1 - double(w.z) * w.z) / (double(w.z) * w.z))); };
    const double w5 = std::pow(1 - dot(wo, h), 5);
    Rgb expected;
    for (int c = 0; c < 3; ++c) {
      const double f0 = p.base_color[c];
      (c == 0 ? expected.r : c == 1 ? expected.g : expected.b) =
          float((f0 + (1 - f0) * w5) * d * g1(wo) * g1(wi) / (4.0 * wo.z * wi.z));
    }
    expect_near_rgb(p.eval(wo, wi), expected, 2e-4f, "pair " + std::to_string(k));
    ASSERT_TRUE(p.eval(wo, inside(wi)).is_black());
  }
}
TEST(Principled, RoughnessAndAnisotropyMapToAlphas) {
  for (const float r : {0.05f, 0.3f, 0.7f, 1.0f}) {
    Principled p;
    p.roughness = r;
    EXPECT_FLOAT_EQ(p.distribution().alpha_x, std::max(1e-3f, r * r)) << r;
    EXPECT_FLOAT_EQ(p.distribution().alpha_y, std::max(1e-3f, r * r)) << r;
    p.anisotropy = 0.8f;  // aspect sqrt(1 - 0.72) = 0.52915
    EXPECT_NEAR(p.distribution().alpha_x, std::max(1e-3, r * r / 0.529150262), 1e-6) << r;
    EXPECT_NEAR(p.distribution().alpha_y, std::max(1e-3, r * r * 0.529150262), 1e-6) << r;
  }
  EXPECT_NEAR(principled_eta_from_specular(0.5f), 1.5f, 1e-6f);  // Mitsuba's default specular
  EXPECT_NEAR(r0_from_eta(principled_eta_from_specular(0.3f)), 0.08f * 0.3f, 1e-6f);
}

// spec_trans 1 with a white base is a rough dielectric boundary: outside its reflection and
// refraction are RoughDielectric's (same eta, alpha = roughness^2) up to the Smith term, which
// is separable here and height-correlated there; at alpha 0.01 that difference is < 1e-3.
TEST(Principled, SpecTransOneIsRoughGlassAtSmallRoughness) {
  Principled p;
  p.base_color = Rgb(1), p.spec_trans = 1, p.roughness = 0.1f, p.eta = 1.5f;
  const RoughDielectric glass{1.5f, 0.01f};
  int compared = 0;
  Rng rng(8);
  for (const bool below : {false, true})
    for (const float theta : {0.0f, 30.0f, 60.0f}) {
      const Vec3 wo = below ? inside(test::direction_at(theta, 20)) : test::direction_at(theta, 20);
      // Pairs drawn where the lobes are (from glass's own sampler), so both are far from 0.
      for (int k = 0; k < 200; ++k) {
        const BsdfSample s = glass.sample(wo, rng.next_float(), rng.next_vec2());
        if (!s.valid()) continue;
        const float a = p.eval(wo, s.wi).g, b = glass.eval(wo, s.wi).g;
        if (b < 1e-2f * s.pdf) continue;  // the tails, where G differs most
        EXPECT_NEAR(a, b, 2e-3f * b) << theta << (below ? " inside" : "");
        ++compared;
      }
      const float ap = estimate_albedo_uncached(p, wo, 20000).g, ag = estimate_albedo_uncached(glass, wo, 20000).g;
      EXPECT_NEAR(ap, ag, 0.01f) << theta << (below ? " inside" : "");
    }
  EXPECT_GT(compared, 800);
}

// The sheen alone, at a pair 160 degrees apart (cos_d = cos 80 degrees), as the difference
// sheen 1 - sheen 0: 1 (1 - metallic) (1 - cos 80)^5 lerp(1, base / lum, tint), with lum the
// Rec. 709 luminance 0.2126 r + 0.7152 g + 0.0722 b.
TEST(Principled, SheenAloneHasItsClosedForm) {
  Principled p;
  p.base_color = {0.8f, 0.5f, 0.3f}, p.metallic = 0.25f, p.sheen_tint = 0.5f;
  Principled q = p;
  q.sheen = 1;
  const Vec3 wo = test::direction_at(80, 0), wi = test::direction_at(80, 180);
  const double lum = 0.2126 * 0.8 + 0.7152 * 0.5 + 0.0722 * 0.3;
  const double w = std::pow(1 - std::cos(80 * M_PI / 180), 5);
  const Rgb d = q.eval(wo, wi) - p.eval(wo, wi);
  const double base[] = {0.8, 0.5, 0.3};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(d[c], 0.75 * w * (1 + 0.5 * (base[c] / lum - 1)), 1e-5) << c;
}

// The clearcoat alone: wo at 50 degrees and wi at 30 degrees on the other side put h 10 degrees
// from the normal and cos_d = cos 40 degrees. With gloss 0.5, alpha = 0.0505:
//   f = 1/4 (0.04 + 0.96 (1 - cos 40)^5) (a^2 - 1) / (pi ln a^2 (1 + (a^2 - 1) cos^2 10))
//       G1(50) G1(30),  G1(t) = 2 / (1 + sqrt(1 + 0.0625 tan^2 t)).
TEST(Principled, ClearcoatAloneHasItsClosedForm) {
  Principled p;
  p.clearcoat_gloss = 0.5f;
  Principled q = p;
  q.clearcoat = 1;
  const Vec3 wo = test::direction_at(50, 0), wi = test::direction_at(30, 180);
  const double deg = M_PI / 180, a = 0.0505, a2 = a * a;
  const auto g1 = [&](double t) { return 2 / (1 + std::sqrt(1 + 0.0625 * std::tan(t * deg) * std::tan(t * deg))); };
  const double d = (a2 - 1) / (M_PI * std::log(a2) * (1 + (a2 - 1) * std::pow(std::cos(10 * deg), 2)));
  const double expected = 0.25 * (0.04 + 0.96 * std::pow(1 - std::cos(40 * deg), 5)) * d * g1(50) * g1(30);
  EXPECT_NEAR((q.eval(wo, wi) - p.eval(wo, wi)).g, expected, 1e-4 * expected);
  // At the mirror pair h = n and D = (a^2 - 1) / (pi ln(a^2) a^2): the peak, 1 / (pi a^2 ln(1 / a^2)).
  const Vec3 m = test::direction_at(50, 180);
  const double peak = 0.25 * (0.04 + 0.96 * std::pow(1 - std::cos(50 * deg), 5)) * (a2 - 1) / (M_PI * std::log(a2) * a2) *
                      g1(50) * g1(50);
  EXPECT_NEAR((q.eval(wo, m) - p.eval(wo, m)).g, peak, 1e-4 * peak);
}

// The diffuse alone (base colour c against 0, metallic and tint 0): c / pi times Burley's
// (1 + (Fd90 - 1)(1 - cos_o)^5)(1 + (Fd90 - 1)(1 - cos_i)^5), Fd90 = 1/2 + 2 roughness cos_d^2;
// wo at 60 and wi at 30 degrees opposite are 90 degrees apart: cos_d^2 = 1/2, Fd90 = 1/2 + roughness.
TEST(Principled, DiffuseAloneHasItsClosedForm) {
  for (const float r : {0.0f, 0.5f, 1.0f}) {
    Principled black;
    black.base_color = Rgb(0), black.roughness = r;
    Principled grey = black;
    grey.base_color = Rgb(0.6f);
    const Vec3 wo = test::direction_at(60, 0), wi = test::direction_at(30, 180);
    const double fd90 = 0.5 + r;
    const double expected = 0.6 / M_PI * (1 + (fd90 - 1) * std::pow(1 - 0.5, 5)) *
                            (1 + (fd90 - 1) * std::pow(1 - std::cos(M_PI / 6), 5));
    EXPECT_NEAR((grey.eval(wo, wi) - black.eval(wo, wi)).g, expected, 1e-5) << r;
  }
}

// Albedo by a fine midpoint rule over the sphere in (theta, phi) about the mirror direction,
// never calling sample() or pdf().
double brute_albedo(const Principled& p, Vec3 wo) {
  return test::integrate_about(mirror_about_normal(wo), [&](Vec3 wi) { return double(p.eval(wo, wi).g) * std::abs(wi.z); },
                               2048, 512);
}

TEST(Principled, AlbedoAgreesWithBruteForceIntegration) {
  Principled glass;
  glass.base_color = Rgb(0.7f), glass.spec_trans = 0.7f, glass.roughness = 0.6f, glass.clearcoat = 0.5f;
  for (const Principled& p : {every_lobe(Rgb(0.6f)), glass})
    for (const float theta : {10.0f, 45.0f, 75.0f})
      for (const bool below : {false, true}) {
        if (below && p.spec_trans == 0) continue;
        const Vec3 wo = below ? inside(test::direction_at(theta, 40)) : test::direction_at(theta, 40);
        const double brute = brute_albedo(p, wo);
        EXPECT_NEAR(estimate_albedo_uncached(p, wo, 100000).g, brute, 0.01 * brute) << theta << (below ? " inside" : "");
        EXPECT_NEAR(p.albedo(wo).g, brute, 0.03 * brute) << theta << (below ? " inside" : "");
      }
}

// White furnace. Where Mitsuba's definition conserves energy the albedo is at most 1: a white
// metal (Schlick F = 1, single scattering only) and white rough glass (reflected plus e^2 times
// refracted radiance, both sides); roughness 1 (alpha 1) loses much more than half, as half
// of its micro normals reflect below the horizon. The diffuse lobe is not reduced by the specular one (Burley
// 2012), so with every lobe on and a white base the albedo passes 1: it is what the
// independent transcription above integrates to, 1.097 at 80 degrees for these parameters
// and 1.035 at normal incidence.
TEST(Principled, WhiteFurnace) {
  for (const float r : {0.1f, 0.5f, 1.0f})
    for (const float theta : {0.0f, 45.0f, 80.0f}) {
      Principled metal;
      metal.base_color = Rgb(1), metal.metallic = 1, metal.roughness = r, metal.anisotropy = 0.5f;
      const Vec3 wo = test::direction_at(theta, 15);
      const float a = estimate_albedo_uncached(metal, wo, 50000).g;
      EXPECT_LE(a, 1.002f) << r << " at " << theta;
      if (r < 0.2f) {
        EXPECT_GE(a, 0.98f) << r << " at " << theta;  // nearly smooth: nearly no loss
      }
      Principled glass;
      glass.base_color = Rgb(1), glass.spec_trans = 1, glass.roughness = r;
      for (const bool below : {false, true}) {
        const Vec3 w = below ? inside(wo) : wo;
        Rng rng(6);
        double energy = 0;
        const int n = 50000;
        for (int k = 0; k < n; ++k) {
          const BsdfSample s = glass.sample(w, rng.next_float(), rng.next_vec2());
          if (!s.valid()) continue;
          const float e = s.wi.z * w.z > 0 ? 1 : (w.z > 0 ? glass.eta : 1 / glass.eta);
          energy += s.value.g * e * e;
        }
        EXPECT_LE(energy / n, 1.005) << "glass " << r << " at " << theta << (below ? " inside" : "");
      }
    }
  const Principled white = every_lobe(Rgb(1));
  const Reference ref{white};
  for (const float theta : {0.0f, 80.0f}) {
    const Vec3 wo = test::direction_at(theta, 15);
    const double predicted = test::integrate_about(
        mirror_about_normal(wo), [&](Vec3 wi) { return wi.z > 0 ? double(ref.eval(wo, wi).g) * wi.z : 0.0; }, 2048, 512);
    const float albedo = estimate_albedo_uncached(white, wo, 100000).g;
    EXPECT_NEAR(albedo, predicted, 0.01 * predicted) << theta;
    EXPECT_GT(predicted, 1.0) << theta;  // Mitsuba's (and Disney's) model, not a bug here
    std::printf("white principled, every lobe, at %.0f degrees: albedo %.4f (predicted %.4f)\n", theta, albedo, predicted);
  }
}

}  // namespace
}  // namespace radiant
