// Anisotropic GGX and Beckmann distributions (microfacet.h, beckmann.h) against their defining
// integrals, by brute force: projected D integrates to 1, and Smith's Lambda makes the visible
// microfacet area equal the macro surface's projected area for every direction, whatever its
// azimuth relative to the two roughness axes. Then the frame the renderers line them up in.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/material/beckmann.h"
#include "radiant/material/microfacet.h"
#include "radiant/math/frame.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

// Over the microfacet normals, fine enough for alpha 0.1 along one axis.
template <class G>
double over_normals(G&& g) {
  return test::integrate_over_normals(g, 6000, 720);
}


struct Alphas {
  float x, y;
};
constexpr Alphas kAlphas[] = {{0.1f, 0.4f}, {0.5f, 0.15f}};

template <class Distribution>
void expect_normalised_and_smith(const char* name) {
  for (const Alphas a : kAlphas) {
    const Distribution d{a.x, a.y};
    SCOPED_TRACE(std::string(name) + " alpha " + std::to_string(a.x) + " x " + std::to_string(a.y));
    EXPECT_NEAR(over_normals([&](Vec3 h) { return double(d.D(h)) * h.z; }), 1, 3e-3);
    for (const float theta : {30.0f, 70.0f})
      for (const float phi : {0.0f, 35.0f, 90.0f, 200.0f}) {
        const Vec3 wo = test::direction_at(theta, phi);
        const double visible = d.G1(wo) * over_normals([&](Vec3 h) { return double(d.D(h)) * std::max(0.0f, dot(wo, h)); });
        EXPECT_NEAR(visible, wo.z, 4e-3) << "theta " << theta << " phi " << phi;
      }
  }
}

TEST(AnisotropicGgx, IsNormalisedAndItsSmithTermConservesProjectedArea) { expect_normalised_and_smith<Ggx>("ggx"); }
TEST(AnisotropicBeckmann, IsNormalisedAndItsSmithTermConservesProjectedArea) {
  expect_normalised_and_smith<Beckmann>("beckmann");
}

// Along azimuth phi an anisotropic surface masks as an isotropic one of
// alpha(phi)^2 = alpha_x^2 cos^2 phi + alpha_y^2 sin^2 phi (Heitz 2014).
TEST(AnisotropicMicrofacets, MaskLikeTheIsotropicAlphaOfTheirAzimuth) {
  const Alphas a = kAlphas[0];
  for (const float phi : {0.0f, 30.0f, 90.0f, 135.0f}) {
    const float c = std::cos(radians(phi)), s = std::sin(radians(phi));
    const float alpha_phi = std::sqrt(a.x * a.x * c * c + a.y * a.y * s * s);
    const Vec3 w = test::direction_at(75, phi);
    EXPECT_NEAR(Ggx(a.x, a.y).lambda(w), Ggx(alpha_phi).lambda(w), 1e-5f) << phi;
    EXPECT_NEAR(Beckmann(a.x, a.y).lambda(w), Beckmann(alpha_phi).lambda(w), 1e-5f) << phi;
  }
}

TEST(AnisotropicGgx, VisibleNormalsIntegrateToOne) {
  for (const Alphas a : kAlphas) {
    const Ggx g{a.x, a.y};
    for (const float phi : {0.0f, 60.0f}) {
      const Vec3 wo = test::direction_at(60, phi);
      EXPECT_NEAR(over_normals([&](Vec3 h) { return double(g.visible_pdf(wo, h)); }), 1, 4e-3) << phi;
    }
  }
}

TEST(Frame, FromNormalTangentPutsXAlongTheTangentInThePlane) {
  const Vec3 n = normalize(Vec3(0.2f, -0.3f, 0.9f));
  const Vec3 tangent{2, 0.5f, 0.3f};  // not orthogonal to n, nor unit
  const Frame f = Frame::from_normal_tangent(n, tangent);
  EXPECT_NEAR(length(f.s), 1, 1e-6f);
  EXPECT_NEAR(length(f.t), 1, 1e-6f);
  EXPECT_NEAR(dot(f.s, n), 0, 1e-6f);
  EXPECT_NEAR(dot(f.t, n), 0, 1e-6f);
  EXPECT_NEAR(dot(f.s, f.t), 0, 1e-6f);
  EXPECT_NEAR(length(cross(f.s, f.t) - n), 0, 1e-6f);  // right-handed, as from_normal
  const Vec3 in_plane = normalize(tangent - n * dot(n, tangent));
  EXPECT_NEAR(dot(f.s, in_plane), 1, 1e-6f);
  // A tangent along the normal gives no direction: any frame around n.
  const Frame any = Frame::from_normal_tangent(n, n * 3.0f);
  EXPECT_NEAR(dot(any.n, n), 1, 1e-6f);
  EXPECT_NEAR(dot(any.s, n), 0, 1e-6f);
}

}  // namespace
}  // namespace radiant
