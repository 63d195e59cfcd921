// Mitsuba's plastic and roughplastic (material/coated_plastic.h): the precomputed table
// against brute-force integration of the rough interface's lobes, the smooth model against
// closed-form Fresnel values, values derived by hand from Mitsuba's formulas, energy, limits
// against Dielectric and Lambert, and the sampling contract every model keeps.

#include "radiant/material/coated_plastic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "chi_square.h"
#include "radiant/material/dielectric.h"
#include "radiant/material/lambert.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

// ---- An independent rough interface, in double precision ------------------------------

double fresnel(double cos_i, double eta) {  // unpolarised, cos_i > 0, 1 on total reflection
  const double sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  const double ct = std::sqrt(1 - sin2_t);
  const double rs = (cos_i - eta * ct) / (cos_i + eta * ct), rp = (eta * cos_i - ct) / (eta * cos_i + ct);
  return 0.5 * (rs * rs + rp * rp);
}

struct D3 {
  double x, y, z;
};
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 unit(D3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}

struct Interface {
  double alpha;
  bool beckmann;
  double D(D3 h) const {
    if (h.z <= 0) return 0;
    const double c2 = h.z * h.z, t2 = (1 - c2) / c2, a2 = alpha * alpha;
    if (beckmann) return std::exp(-t2 / a2) / (M_PI * a2 * c2 * c2);
    const double k = a2 + t2;
    return a2 / (M_PI * c2 * c2 * k * k);
  }
  // The exact Smith G1, which normalises the visible normals of the incident direction.
  double exact_g1(double mu) const {
    const double t = std::sqrt(1 - mu * mu) / mu;
    if (!beckmann) return 2 / (1 + std::sqrt(1 + alpha * alpha * t * t));
    const double a = 1 / (alpha * t);
    return 1 / (1 + 0.5 * (std::erf(a) - 1) + std::exp(-a * a) / (2 * a * std::sqrt(M_PI)));
  }
  // Mitsuba's G1 for the outgoing direction (its BSDFs' rational fit for Beckmann).
  double g1(D3 v, D3 h) const {
    if (dot(v, h) * v.z <= 0) return 0;
    return mitsuba_smith_g1(alpha * alpha * (v.x * v.x + v.y * v.y) / (v.z * v.z), beckmann);
  }
};

D3 incident(double mu) { return {std::sqrt(1 - mu * mu), 0, mu}; }
D3 to_d3(Vec3 w) { return {w.x, w.y, w.z}; }

// The fraction of the flux from wi that the rough interface refracts and that leaves the
// microsurface: the integral over wt below of the visible-normal density of h times
// (1 - F) G1(wt, h) and the Jacobian dh/dwt = eta^2 |wt.h| / (wi.h + eta wt.h)^2 (Walter et
// al. 2007), on a direction grid about the refracted direction.
double brute_transmittance(const Interface& s, double mu, double eta, int n_theta = 1024) {
  const D3 wi = incident(mu);
  const double sin_t = wi.x / eta;
  const Vec3 axis{float(-sin_t), 0, float(-std::sqrt(1 - sin_t * sin_t))};
  return test::integrate_about(axis, [&](Vec3 w) {
    const D3 wt = to_d3(w);
    if (wt.z >= 0) return 0.0;
    D3 h = unit({-(wi.x + eta * wt.x), -(wi.y + eta * wt.y), -(wi.z + eta * wt.z)});
    if (h.z < 0) h = {-h.x, -h.y, -h.z};
    const double ci = dot(wi, h), ct = dot(wt, h);
    if (ci <= 0 || ct >= 0) return 0.0;
    const double visible = s.exact_g1(mu) * ci / mu * s.D(h);
    const double jacobian = eta * eta * -ct / ((ci + eta * ct) * (ci + eta * ct));
    return (1 - fresnel(ci, eta)) * visible * jacobian * s.g1(wt, h);
  }, n_theta, 256);
}

// The same for the reflection lobe: F D G1(wi) G1(wo) / (4 mu) over wo above.
double brute_reflectance(const Interface& s, double mu, double eta, int n_theta = 1024) {
  const D3 wi = incident(mu);
  return test::integrate_about(Vec3{float(-wi.x), 0, float(mu)}, [&](Vec3 w) {
    const D3 wo = to_d3(w);
    if (wo.z <= 0) return 0.0;
    const D3 h = unit({wi.x + wo.x, wi.y + wo.y, wi.z + wo.z});
    const double c = dot(wi, h);
    return fresnel(c, eta) * s.D(h) * s.exact_g1(mu) * s.g1(wo, h) / (4 * mu);
  }, n_theta, 256);
}

// ---- The table ------------------------------------------------------------------------

struct TableCase {
  float alpha, eta;
  bool beckmann;
};
std::string describe(const TableCase& c) {
  return std::string(c.beckmann ? "beckmann" : "ggx") + " alpha " + std::to_string(c.alpha) + " eta " +
         std::to_string(c.eta);
}

TEST(CoatedPlasticTable, TransmittanceMatchesBruteForceIntegration) {
  const TableCase cases[] = {{0.05f, 1.5f, false}, {0.3f, 1.5f, false}, {1.0f, 3.0f, false},
                             {0.05f, 2.0f, true},  {0.1f, 1.33f, true}, {0.5f, 1.05f, true}};
  for (const TableCase& c : cases) {
    const RoughTransmittanceTable* t = rough_transmittance_table(c.alpha, c.eta, c.beckmann);
    const Interface s{c.alpha, c.beckmann};
    for (const int i : {4, 16, 32, 48, 63}) {
      const double mu = rough_table_mu(i), expected = brute_transmittance(s, mu, c.eta, 2048);
      EXPECT_NEAR(t->transmittance[i], expected, 1e-3) << describe(c) << " mu " << mu;
      // Read at the node, the interpolation returns the node.
      EXPECT_FLOAT_EQ(t->external_transmittance(float(double(i) / 63)), t->transmittance[i]);
      // Single scattering loses what the microsurface masks: less than 1 - R passes.
      EXPECT_LT(t->transmittance[i], 1 - brute_reflectance(s, mu, c.eta) + 1e-4) << describe(c) << " mu " << mu;
    }
  }
}

// R_int is 2 mean(R(mu_i) mu_i) over Mitsuba's 64 nodes, R reflected from inside (1 / eta).
TEST(CoatedPlasticTable, InternalReflectanceMatchesBruteForceIntegration) {
  for (const TableCase& c : {TableCase{0.3f, 1.5f, false}, TableCase{0.1f, 1.33f, true}}) {
    const Interface s{c.alpha, c.beckmann};
    double sum = 0;
    for (int i = 0; i < RoughTransmittanceTable::kResolution; ++i) {
      const double mu = rough_table_mu(i);
      sum += brute_reflectance(s, mu, 1 / double(c.eta), 512) * mu;
    }
    const double expected = 2 * sum / RoughTransmittanceTable::kResolution;
    EXPECT_NEAR(rough_transmittance_table(c.alpha, c.eta, c.beckmann)->internal_reflectance, expected, 1e-3)
        << describe(c);
  }
}

// As alpha -> 0 the interface is smooth: T = 1 - F, and R_int is the plain mean of the smooth
// internal Fresnel reflectance over the nodes, about 1.5% below its integral, 0.596 at 1.5.
TEST(CoatedPlasticTable, SmoothLimitIsFresnel) {
  for (const float eta : {1.05f, 1.5f, 3.0f})
    for (const bool beckmann : {false, true}) {
      const RoughTransmittanceTable* t = rough_transmittance_table(kMinAlpha, eta, beckmann);
      double crude_mean = 0;
      for (int i = 0; i < RoughTransmittanceTable::kResolution; ++i) {
        const double mu = rough_table_mu(i);
        crude_mean += 2 * fresnel(mu, 1 / double(eta)) * mu / RoughTransmittanceTable::kResolution;
        if (mu > 0.1) {
          EXPECT_NEAR(t->transmittance[i], 1 - fresnel(mu, eta), 2e-4) << eta << " mu " << mu;
        }
      }
      EXPECT_NEAR(t->internal_reflectance, crude_mean, 1e-3) << eta;
    }
  EXPECT_NEAR(rough_transmittance_table(kMinAlpha, 1.5f, false)->internal_reflectance, 0.5875, 1e-3);
}

TEST(CoatedPlasticTable, OneTablePerKeySharedAcrossThreads) {
  const RoughTransmittanceTable* a = rough_transmittance_table(0.21f, 1.4f, false);
  EXPECT_EQ(a, rough_transmittance_table(0.21f, 1.4f, false));
  EXPECT_NE(a, rough_transmittance_table(0.21f, 1.4f, true));
  EXPECT_NE(a, rough_transmittance_table(0.22f, 1.4f, false));
  EXPECT_EQ(rough_transmittance_table(0, 1.4f, false), rough_transmittance_table(kMinAlpha, 1.4f, false));
  std::vector<const RoughTransmittanceTable*> seen(8);
  std::vector<std::thread> threads;
  for (int k = 0; k < 8; ++k) threads.emplace_back([&, k] { seen[k] = rough_transmittance_table(0.37f, 1.6f, true); });
  for (auto& th : threads) th.join();
  for (const auto* p : seen) EXPECT_EQ(p, seen[0]);
  EXPECT_THROW(rough_transmittance_table(NAN, 1.5f, false), std::invalid_argument);
}

// Mitsuba's masking: GGX's is Smith's exact form, Beckmann's the rational fit (<0.35% off).
TEST(CoatedPlasticTable, MitsubaMaskingAgreesWithTheExactSmithTerm) {
  for (const float alpha : {0.05f, 0.3f, 1.0f})
    for (const float theta : {10.0f, 45.0f, 70.0f, 85.0f, 89.0f}) {
      const Vec3 w = test::direction_at(theta);
      const float a2t2 = alpha * alpha * (1 - w.z * w.z) / (w.z * w.z);
      EXPECT_NEAR(mitsuba_smith_g1(a2t2, false), Ggx{alpha}.G1(w), 1e-5f);
      const float exact = Beckmann{alpha}.G1(w);
      EXPECT_NEAR(mitsuba_smith_g1(a2t2, true), exact, 0.0035f * exact + 1e-6f) << alpha << " at " << theta;
    }
}

// ---- The smooth model -----------------------------------------------------------------

// Published Fresnel values at IOR 1.5 (PHYSICS.md): 0.04 at 0 deg, 0.089187 at 60, 0.3877 at
// 80. The coat's delta lobe carries exactly F(cos_o) (value times the probability of picking
// it), and the body what the Fresnel transmittances let through.
TEST(CoatedPlasticSmooth, FollowsClosedFormFresnel) {
  const CoatedPlastic p = mitsuba_plastic(Rgb(0.5f), 1.5f);
  const float published[][2] = {{0, 0.04f}, {60, 0.089187f}, {80, 0.3877f}};
  for (const auto& [theta, f] : published) {
    const Vec3 wo = test::direction_at(theta, 30);
    const BsdfSample s = p.sample(wo, 0.0f, {0.5f, 0.5f});
    ASSERT_TRUE(s.is_delta()) << theta;
    EXPECT_NEAR(s.value.g * s.pdf, f, 1e-4f) << theta;
    EXPECT_NEAR(s.wi.x, -wo.x, 1e-6f);
    EXPECT_NEAR(p.transmittance(wo.z), 1 - f, 1e-4f);
  }
  // Mitsuba's Fdr fit at 1 / 1.5 (Egan and Hilgeman), against the integral 0.596346.
  EXPECT_NEAR(mitsuba_fresnel_diffuse_reflectance(1 / 1.5f), 0.596346f, 0.001f);
  EXPECT_NEAR(mitsuba_fresnel_diffuse_reflectance(1.5f), 0.091778f, 0.0005f);  // d'Eon-Irving
  const float body = 0.5f / (1 - mitsuba_fresnel_diffuse_reflectance(1 / 1.5f)) / (kPi * 2.25f);
  EXPECT_NEAR(p.eval(test::direction_at(0), test::direction_at(60, 200)).g, body * 0.96f * (1 - 0.089187f), 1e-5f);
}

// Derived by hand from plastic.cpp's formulas. eta = 1.5, diffuse 0.5, linear, wo = wi = n:
//   F(1) = ((1.5 - 1) / 2.5)^2 = 0.04
//   Fdr_int = -1.4399 (1/1.5)^2 + 0.7099 / 1.5 + 0.6681 + 0.0636 * 1.5
//           = -0.639956 + 0.473267 + 0.668100 + 0.095400 = 0.596811
//   f = 0.5 / (1 - 0.596811) / (pi 1.5^2) (1 - 0.04)^2 = 1.240113 / 7.068583 * 0.9216 = 0.161686
// and with wi at 60 deg, F = 0.089187: 0.161686 / 0.96 * (1 - 0.089187) = 0.153402.
// Nonlinear with diffuse 0.5: the denominator is 1 - 0.5 * 0.596811 = 0.701595, so
//   f = 0.5 / 0.701595 / 7.068583 * 0.9216 = 0.092917.
TEST(CoatedPlasticSmooth, MatchesAValueDerivedByHand) {
  CoatedPlastic p = mitsuba_plastic(Rgb(0.5f), 1.5f);
  EXPECT_NEAR(p.eval(test::direction_at(0), test::direction_at(0)).r, 0.161686f, 2e-6f);
  EXPECT_NEAR(p.eval(test::direction_at(0), test::direction_at(60)).r, 0.153402f, 2e-6f);
  p.nonlinear = true;
  EXPECT_NEAR(p.eval(test::direction_at(0), test::direction_at(0)).r, 0.092917f, 2e-6f);
}

// Derived by hand from roughplastic.cpp's coat, GGX alpha 0.5, eta 1.5, diffuse 0:
// wo at 60 deg and wi its mirror image, so h = n.
//   D(n) = 1 / (pi alpha^2) = 1.273240;  G1(60 deg) = 2 / (1 + sqrt(1 + 0.25 * 3)) = 0.861002
//   F(cos 60) = 0.089187;  f = F D G1^2 / (4 cos^2 60) = 0.089187 * 1.273240 * 0.741324 = 0.084182
// At normal incidence with diffuse 0.5 and the table's t = T(1) (node 63) and R_int:
//   f = 0.04 * 1.273240 / 4 + 0.5 / (1 - R_int) * t^2 / (pi 2.25)
TEST(CoatedPlasticRough, MatchesAValueDerivedByHand) {
  CoatedPlastic p = mitsuba_rough_plastic(Rgb(0), 0.5f, 1.5f, false);
  const Vec3 wo = test::direction_at(60, 0), wi = test::direction_at(60, 180);
  EXPECT_NEAR(p.eval(wo, wi).g, 0.084182f, 5e-6f);
  p.diffuse = Rgb(0.5f);
  const float t = p.rough->transmittance[63], r = p.rough->internal_reflectance;
  const float expected = 0.04f * 1.273240f / 4 + 0.5f / (1 - r) * t * t / (kPi * 2.25f);
  EXPECT_NEAR(p.eval(test::direction_at(0), test::direction_at(0)).g, expected, 1e-5f);
  EXPECT_LT(t, 0.96f);  // 1 - F(1), less what the microsurface masks
  EXPECT_GT(t, 0.9f);
}

// ---- Energy, limits -------------------------------------------------------------------

double sampled_albedo(const CoatedPlastic& p, Vec3 wo, int n = 65536) {
  Rng rng(17);
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += p.sample(wo, rng.next_float(), rng.next_vec2()).value.g;
  return sum / n;
}

// A white body (diffuse 1, where linear and nonlinear agree) under a clear coat returns at
// most what arrives. The rough table keeps single scattering's losses, so it stays below 1;
// the smooth model's R_int is Mitsuba's fit, which is 0.1% high around eta 1.5 and so lets
// the smooth plastic return up to 1.0012 at normal incidence (the slack below).
TEST(CoatedPlasticEnergy, WhiteFurnaceAtMostOne) {
  for (const bool nonlinear : {false, true})
    for (const float eta : {1.05f, 1.5f, 2.0f, 3.0f})
      for (const float theta : {0.0f, 40.0f, 70.0f, 85.0f}) {
        const Vec3 wo = test::direction_at(theta);
        for (const bool beckmann : {false, true})
          for (const float alpha : {0.05f, 0.3f, 1.0f}) {
            const double a = sampled_albedo(mitsuba_rough_plastic(Rgb(1), alpha, eta, beckmann, nonlinear), wo);
            EXPECT_LE(a, 1.0) << (beckmann ? "beckmann " : "ggx ") << alpha << " eta " << eta << " at " << theta;
            // Not black, though at alpha 1 (eta 3) only 13-40% comes back: light the
            // microsurface masks is lost, inside as well as out (R_int 0.31 there, not 0.92).
            EXPECT_GT(a, alpha < 1 && eta < 3 ? 0.5 : 0.1) << alpha << " eta " << eta << " at " << theta;
          }
        if (eta <= 2) {
          EXPECT_LE(mitsuba_plastic(Rgb(1), eta, nonlinear).albedo(wo).g, 1.002f) << eta << " at " << theta;
        }
      }
  // Beyond eta 2 Mitsuba's fit of R_int drifts (1.7% high at eta 3) and the smooth plastic
  // creates energy: at normal incidence 0.25 + 0.75 (1 - 0.276203) / (9 (1 - 0.935544)).
  EXPECT_NEAR(mitsuba_plastic(Rgb(1), 3.0f).albedo(test::direction_at(0)).g, 0.25f + 0.75f * 1.247710f, 2e-3f);
  // Darker bodies, and the nonlinear sum of bounces darker than the linear rescaling.
  const Vec3 wo = test::direction_at(30);
  const double linear = sampled_albedo(mitsuba_rough_plastic(Rgb(0.5f), 0.2f, 1.5f, true, false), wo);
  const double physical = sampled_albedo(mitsuba_rough_plastic(Rgb(0.5f), 0.2f, 1.5f, true, true), wo);
  EXPECT_LT(physical, linear - 0.05);
}

// albedo() agrees with the mean of 64k samples (the smooth closed form, and the rough
// deterministic estimate).
TEST(CoatedPlasticEnergy, AlbedoAgreesWithSampling) {
  for (const float theta : {0.0f, 50.0f, 80.0f}) {
    const Vec3 wo = test::direction_at(theta, 15);
    for (const CoatedPlastic& p : {mitsuba_plastic({0.8f, 0.4f, 0.1f}, 1.5f), mitsuba_plastic(Rgb(1), 1.3f, true),
                                   mitsuba_rough_plastic({0.8f, 0.4f, 0.1f}, 0.2f, 1.5f, false),
                                   mitsuba_rough_plastic(Rgb(0.6f), 0.6f, 1.8f, true, true)}) {
      const double sampled = sampled_albedo(p, wo);
      EXPECT_NEAR(p.albedo(wo).g, sampled, 0.01 * sampled + 1e-3) << p.alpha() << " at " << theta;
    }
  }
}

// Limits against existing models: with a black body the smooth coat is Dielectric's reflection
// (probability R, so R = its pdf); at eta -> 1 the coat vanishes and the body is Lambert's;
// as alpha -> 0 roughplastic becomes plastic: coat albedo F(cos_o), and a body 2.3% darker,
// since the plain mean of the table's R_int (0.5875 at 1.5) is below the smooth model's fit
// (0.5968): (1 - 0.5968) / (1 - 0.5875) = 0.977. Mitsuba's two plugins differ so too.
TEST(CoatedPlasticLimits, AgreeWithDielectricLambertAndTheSmoothModel) {
  for (const float theta : {0.0f, 45.0f, 75.0f}) {
    const Vec3 wo = test::direction_at(theta, 40);
    const BsdfSample glass = Dielectric{1.5f}.sample(wo, 0.0f, {0.3f, 0.3f});
    ASSERT_GT(glass.wi.z, 0);
    EXPECT_NEAR(mitsuba_plastic(Rgb(0), 1.5f).albedo(wo).g, glass.pdf, 1e-5f) << theta;

    const Vec3 wi = test::direction_at(30, 250);
    const CoatedPlastic matched = mitsuba_plastic({0.7f, 0.2f, 0.4f}, 1.0001f);
    const Rgb lambert = Lambert{{0.7f, 0.2f, 0.4f}}.eval(wo, wi), coated = matched.eval(wo, wi);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(coated[c], lambert[c], 0.003f * lambert[c]) << theta;

    for (const bool beckmann : {false, true}) {
      const CoatedPlastic sharp = mitsuba_rough_plastic(Rgb(0), kMinAlpha, 1.5f, beckmann);
      EXPECT_NEAR(sampled_albedo(sharp, wo), fresnel(wo.z, 1.5), 0.003) << theta;
      CoatedPlastic body = sharp, smooth = mitsuba_plastic(Rgb(0.5f), 1.5f);
      body.diffuse = Rgb(0.5f);
      const float rough_body = body.eval(wo, wi).g - body.specular_reflectance.g * body.coat(wo, wi);
      EXPECT_NEAR(rough_body / smooth.eval(wo, wi).g, (1 - 0.5968f) / (1 - 0.5875f), 0.003f) << theta;
    }
  }
}

// ---- The sampling contract ------------------------------------------------------------

std::vector<std::pair<std::string, CoatedPlastic>> cases() {
  return {
      {"smooth", mitsuba_plastic({0.8f, 0.5f, 0.2f}, 1.5f)},
      {"smooth_nonlinear_ior2", mitsuba_plastic(Rgb(0.9f), 2.0f, true)},
      {"ggx_0.05", mitsuba_rough_plastic(Rgb(0.3f), 0.05f, 1.5f, false)},
      {"ggx_0.3_tinted", mitsuba_rough_plastic({0.1f, 0.6f, 0.3f}, 0.3f, 1.49f, false, true, Rgb(0.7f))},
      {"ggx_1", mitsuba_rough_plastic(Rgb(0.5f), 1.0f, 1.5f, false)},
      {"beckmann_0.05", mitsuba_rough_plastic(Rgb(0.2f), 0.05f, 1.5f, true)},
      {"beckmann_0.3_ior3", mitsuba_rough_plastic(Rgb(0.7f), 0.3f, 3.0f, true, true)},
      {"beckmann_0.8", mitsuba_rough_plastic(Rgb(0.1f), 0.8f, 1.2f, true)},
  };
}

TEST(CoatedPlasticSampling, SamplesFollowThePdf) {
  const float angles[] = {10, 45, 80};
  const auto all = cases();
  const double threshold = 0.01 / double(all.size() * std::size(angles));  // Bonferroni
  std::uint64_t seed = 300;
  for (const auto& [name, p] : all)
    for (const float theta : angles) {
      const Vec3 wo = test::direction_at(theta, 20);
      const auto r = test::chi_square_test(p, p, wo, 200000, seed++, 40);
      EXPECT_GT(r.p_value, threshold) << name << " at " << theta << ": " << r.describe();
      EXPECT_FALSE(r.sample_where_pdf_is_zero) << name << " at " << theta;
      EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << name << " at " << theta;
    }
}

TEST(CoatedPlasticSampling, ValueIsEvalTimesCosOverPdfAndEvalIsReciprocal) {
  std::mt19937 dirs(21);
  Rng rng(8);
  for (const auto& [name, p] : cases()) {
    int produced = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec3 wo = test::random_upper_direction(dirs);
      const BsdfSample s = p.sample(wo, rng.next_float(), rng.next_vec2());
      if (!s.valid()) continue;
      ASSERT_TRUE(s.value.is_finite()) << name;
      if (s.is_delta()) continue;
      ++produced;
      const float pd = p.pdf(wo, s.wi);
      ASSERT_NEAR(s.pdf, pd, 1e-3f * pd) << name;
      const Rgb expected = p.eval(wo, s.wi) * (s.wi.z / pd);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(s.value[c], expected[c], 1e-3f * expected[c] + 1e-7f) << name;
      ASSERT_EQ(s.flags & p.flags(), s.flags) << name;
      const Rgb f = p.eval(wo, s.wi), b = p.eval(s.wi, wo);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(f[c], b[c], 2e-4f * f[c] + 1e-7f) << name;
    }
    EXPECT_GT(produced, 1000) << name;
  }
}

// Mitsuba's lobe choice: p = (1 - t) w / ((1 - t) w + t (1 - w)), w from the colours' means.
TEST(CoatedPlasticSampling, PicksLobesAsMitsubaDoes) {
  const CoatedPlastic p = mitsuba_rough_plastic({0.2f, 0.5f, 0.8f}, 0.2f, 1.5f, false, false, Rgb(0.9f));
  EXPECT_NEAR(p.specular_sampling_weight, 0.9f / (0.5f + 0.9f), 1e-6f);
  const Vec3 wo = test::direction_at(70);
  const float t = p.rough->external_transmittance(wo.z), w = p.specular_sampling_weight;
  const float expected = (1 - t) * w / ((1 - t) * w + t * (1 - w));
  Rng rng(4);
  int body = 0;  // cosine samples are never lost, unlike coat samples below the horizon
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    if (p.sample(wo, rng.next_float(), rng.next_vec2()).flags & kBsdfDiffuse) ++body;
  EXPECT_NEAR(1 - double(body) / n, expected, 0.005);
  EXPECT_EQ(sizeof(CoatedPlastic), 48u);
}

}  // namespace
}  // namespace radiant
