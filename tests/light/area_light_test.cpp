// Area sources (disk, sphere, rectangle, any mesh) against PHYSICS.md closed forms, their
// sampling against their pdf, and their approximation by point sources.

#include <gtest/gtest.h>

#include <cmath>

#include "light_test_helpers.h"
#include "radiant/geometry/shapes.h"

using namespace radiant;
using namespace radiant::test;

namespace {

constexpr Vec3 kUp{0, 0, 1};

AreaLight light_of(const TriangleMesh& mesh, float radiance, bool two_sided = false) {
  AreaLight l;
  l.mesh = 0;
  l.radiance = Rgb(radiance);
  l.two_sided = two_sided;
  l.measure(mesh);
  return l;
}

// A disk of radius R in the plane z = h facing down (-z), as a fan of `segments` triangles.
TriangleMesh disk(float R, float h, int segments) {
  TriangleMesh m;
  m.positions.push_back({0, 0, h});
  for (int k = 0; k < segments; ++k) {
    const float phi = 2 * kPi * float(k) / float(segments);
    m.positions.push_back({R * std::cos(phi), R * std::sin(phi), h});
  }
  for (int k = 0; k < segments; ++k)
    m.triangles.push_back({0, std::uint32_t(1 + (k + 1) % segments), std::uint32_t(1 + k)});
  m.normals.assign(m.positions.size(), {0, 0, -1});
  return m;
}

// Where the ray from o along w first meets one of the light's triangles (Moller-Trumbore).
std::optional<EmitterPoint> hit_triangles(const AreaLight& light, Vec3 o, Vec3 w) {
  std::optional<EmitterPoint> best;
  float best_t = 1e30f;
  for (const EmitterTriangle& t : light.triangles) {
    const Vec3 p = cross(w, t.e2);
    const float det = dot(t.e1, p);
    if (std::abs(det) < 1e-12f) continue;
    const Vec3 s = o - t.p0;
    const float u = dot(s, p) / det;
    const Vec3 q = cross(s, t.e1);
    const float v = dot(w, q) / det;
    const float dist = dot(t.e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= best_t) continue;
    best_t = dist;
    best = EmitterPoint{o + w * dist, t.normal};
  }
  return best;
}

std::optional<EmitterPoint> hit_sphere(Vec3 c, float R, Vec3 o, Vec3 w) {
  const Vec3 oc = o - c;
  const float b = dot(oc, w), disc = b * b - (length_squared(oc) - R * R);
  if (disc < 0) return std::nullopt;
  const float t = -b - std::sqrt(disc);
  if (t <= 0) return std::nullopt;
  const Vec3 p = o + w * t;
  return EmitterPoint{p, (p - c) / R};
}

std::optional<Vec3> direction_of(const LightSample& s) {
  return s.valid() ? std::optional<Vec3>(s.wi) : std::nullopt;
}

}  // namespace

TEST(AreaLight, DiskOnAxis) {
  // R = h = L = 1: E = pi L R^2 / (R^2 + h^2) = 1.570796. The 2048-gon has 1.6e-6 less area.
  const AreaLight l = light_of(disk(1, 1, 2048), 1);
  EXPECT_NEAR(estimate_irradiance(l, {0, 0, 0}, kUp, 1 << 18), 1.570796, 4e-3);
}

TEST(AreaLight, CentredSquareAndCornerFormula) {
  // 2 x 2 square at height 1 centred over the receiver: E = pi L 0.554126.
  const AreaLight square = light_of(make_quad({0, 0, 1}, {2, 2}, {0, 0, -1}), 1);
  ASSERT_TRUE(square.parallelogram.has_value());
  EXPECT_NEAR(estimate_irradiance(square, {0, 0, 0}, kUp, 1 << 18), M_PI * 0.554126, 4e-3);
  // Unit square with a corner above the receiver: F = 0.138532. Corners clockwise seen from
  // above, so the front faces down.
  const AreaLight corner = light_of(make_quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}), 2);
  EXPECT_NEAR(estimate_irradiance(corner, {0, 0, 0}, kUp, 1 << 18), 2 * M_PI * 0.138532, 4e-3);
}

TEST(AreaLight, OneSidedEmitterIsDarkFromBehindTwoSidedIsNot) {
  const TriangleMesh q = make_quad({0, 0, 1}, {2, 2}, {0, 0, 1});  // faces up, away from the receiver
  EXPECT_EQ(estimate_irradiance(light_of(q, 1), {0, 0, 0}, kUp, 1024), 0);
  EXPECT_NEAR(estimate_irradiance(light_of(q, 1, true), {0, 0, 0}, kUp, 1 << 18), M_PI * 0.554126, 4e-3);
}

TEST(AreaLight, SphereSourceEqualsAPointOfIntensityPiR2L) {
  // R = 0.5, d = 3, L = 2: E = pi L (R/d)^2 = 0.174533.
  const Vec3 c{0, 0, 3};
  const TriangleMesh ball = make_uv_sphere(c, 0.5f, 256, 128);
  AreaLight cone_sampled = light_of(ball, 2);
  cone_sampled.use_sphere_sampling(c, 0.5f);
  const double e = estimate_irradiance(cone_sampled, {0, 0, 0}, kUp, 1 << 16);
  EXPECT_NEAR(e, 0.174533, 3e-4);
  const PointLight equivalent{c, Rgb(kPi * 0.25f * 2), std::nullopt, false};
  EXPECT_NEAR(equivalent.sample_li({0, 0, 0}, kUp).value.r, 0.174533, 1e-6);
  // Area sampling of the tessellation agrees (one-sided: its far side faces away).
  const AreaLight area_sampled = light_of(ball, 2);
  EXPECT_NEAR(estimate_irradiance(area_sampled, {0, 0, 0}, kUp, 1 << 18), 0.174533, 2e-3);
}

TEST(AreaLight, MonteCarloErrorShrinksWithSamples) {
  const AreaLight square = light_of(make_quad({0, 0, 1}, {2, 2}, {0, 0, -1}), 1);
  const Vec3 c{0, 0, 3};
  AreaLight ball = light_of(make_uv_sphere(c, 0.5f, 128, 64), 2);
  ball.use_sphere_sampling(c, 0.5f);
  // A tilted receiver, so the cone-sampled sphere has variance to lose: E = pi L (R/d)^2 cos.
  const Vec3 tilt = normalize(Vec3(1, 0, 1));
  double prev_square = 1e9, prev_ball = 1e9;
  for (int n : {64, 1024, 16384, 262144}) {
    const double es = rms_error(square, {0, 0, 0}, kUp, n, M_PI * 0.554126);
    const double eb = rms_error(ball, {0, 0, 0}, tilt, n, 0.174533 * std::sqrt(0.5));
    EXPECT_LT(es, prev_square) << n;
    EXPECT_LT(eb, prev_ball) << n;
    prev_square = es;
    prev_ball = eb;
  }
}

TEST(AreaLight, PointSourcesOfEqualShareConvergeToTheArea) {
  // The 2 x 2 square split into N cosine point sources: N = 1, 4, 16, 64.
  const AreaLight square = light_of(make_quad({0, 0, 1}, {2, 2}, {0, 0, -1}), 1);
  double previous = 1e9;
  for (int n : {1, 4, 16, 64}) {
    DeltaLights lights;
    lights.points = square.as_point_lights(n);
    ASSERT_EQ(int(lights.points.size()), n);
    Rgb total(0);
    for (const PointLight& p : lights.points) total += p.power();
    EXPECT_NEAR(total.r, square.power().r, 1e-4 * square.power().r);  // equal shares of the power
    const double err = std::abs(irradiance_from(lights, {0, 0, 0}, kUp) - M_PI * 0.554126);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous, 1e-2);  // midpoint rule: O(1/N) in the cell area
  // N = 1 is the single centroid source.
  EXPECT_EQ(square.as_point_lights(1).front().position, square.as_point_light().position);
}

TEST(AreaLight, PowerIsPiLAOneSidedAndEqualsTheFluxThroughASurroundingSphere) {
  const TriangleMesh q = make_quad({0, 0, 0}, {2, 1}, {0, 0, 1});
  const AreaLight one = light_of(q, 3), two = light_of(q, 3, true);
  EXPECT_NEAR(one.power().r, M_PI * 3 * 2, 1e-4);
  EXPECT_NEAR(two.power().r, 2 * M_PI * 3 * 2, 1e-4);
  // Integrate E over a sphere of radius 4 around the emitter, receivers facing inwards.
  Rng rng(5, 9);
  const int points = 4000;
  double flux = 0;
  for (int i = 0; i < points; ++i) {
    const float z = 1 - 2 * rng.next_float(), phi = 2 * kPi * rng.next_float();
    const float s = std::sqrt(1 - z * z);
    const Vec3 w{s * std::cos(phi), s * std::sin(phi), z};
    flux += estimate_irradiance(one, w * 4, -w, 16, std::uint64_t(i)) * (4 * M_PI * 16) / points;
  }
  EXPECT_NEAR(flux, one.power().r, 0.03 * one.power().r);
}

TEST(AreaLight, PdfLiIsTheDensityOfTheSampledDirections) {
  // Chi-square tests of sample_li against pdf_li (integrated over each bin), for area sampling
  // of a parallelogram and of an uneven mesh, and for the cone sampling of a sphere.
  const Vec3 receiver{0.3f, -0.2f, 0};
  {
    const AreaLight quad = light_of(make_quad({0.2f, 0, 1}, {2, 1}, normalize(Vec3(0.3f, 0, -1))), 1);
    DirectionChiSquare test{normalize(Vec3(0.2f, 0, 1) - receiver), radians(70)};
    const double p = test.p_value(
        [&](Vec2 u) { return direction_of(quad.sample_li(receiver, kUp, u)); },
        [&](Vec3 w) {
          const auto hit = hit_triangles(quad, receiver, w);
          return hit ? double(quad.pdf_li(receiver, *hit)) : 0.0;
        },
        100000);
    EXPECT_GT(p, 0.01) << "parallelogram";
  }
  {
    TriangleMesh kite;  // two triangles of different areas, not a parallelogram
    kite.positions = {{-1, 0, 1}, {0, -0.5f, 1.2f}, {1.5f, 0, 1}, {0, 1, 0.8f}};
    kite.triangles = {{0, 2, 1}, {0, 3, 2}};
    kite.normals.assign(4, {0, 0, -1});
    const AreaLight mesh = light_of(kite, 1);
    ASSERT_FALSE(mesh.parallelogram.has_value());
    DirectionChiSquare test{normalize(Vec3(0.2f, 0.2f, 1) - receiver), radians(75)};
    const double p = test.p_value(
        [&](Vec2 u) { return direction_of(mesh.sample_li(receiver, kUp, u)); },
        [&](Vec3 w) {
          const auto hit = hit_triangles(mesh, receiver, w);
          return hit ? double(mesh.pdf_li(receiver, *hit)) : 0.0;
        },
        100000);
    EXPECT_GT(p, 0.01) << "mesh";
  }
  {
    const Vec3 c{0.5f, 0, 2};
    const float R = 0.8f;
    AreaLight ball = light_of(make_uv_sphere(c, R, 64, 32), 1);
    ball.use_sphere_sampling(c, R);
    const Vec3 axis = normalize(c - receiver);
    const float cone = std::asin(R / length(c - receiver));
    DirectionChiSquare test{axis, cone * 1.05f};
    const double p = test.p_value(
        [&](Vec2 u) { return direction_of(ball.sample_li(receiver, kUp, u)); },
        [&](Vec3 w) {
          const auto hit = hit_sphere(c, R, receiver, w);
          return hit ? double(ball.pdf_li(receiver, *hit)) : 0.0;
        },
        100000);
    EXPECT_GT(p, 0.01) << "sphere";
  }
}

TEST(AreaLight, SampledValuesAreTheEmittedRadiance) {
  const AreaLight l = light_of(make_quad({0, 0, 1}, {2, 2}, {0, 0, -1}), 2.5f);
  Rng rng(1, 1);
  for (int i = 0; i < 100; ++i) {
    const LightSample s = l.sample_li({0, 0, 0}, kUp, rng.next_vec2());
    ASSERT_TRUE(s.valid());
    EXPECT_FALSE(s.is_delta);
    EXPECT_FLOAT_EQ(s.value.r, 2.5f);
    EXPECT_NEAR(s.wi.z * s.distance, 1, 1e-5);  // the point lies on the emitter
    EXPECT_NEAR(s.pdf, l.pdf_li({0, 0, 0}, EmitterPoint{s.wi * s.distance, {0, 0, -1}}), 1e-4 * s.pdf);
  }
}
