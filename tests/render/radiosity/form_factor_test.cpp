// Form factors against the closed forms of ../shared/PHYSICS.md, by both methods: ray-cast
// (Lambert's contour formula at element centroids, sampled visibility) and the hemicube.

#include "radiant/render/radiosity/form_factors.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;
using namespace radiant::test;

namespace {

// Two a x a squares facing each other at distance c.
Scene parallel_squares(float a, float c) {
  Scene s;
  const auto m = add_material(s, Rgb(0.5f));
  add_mesh(s, make_quad({0, 0, 0}, {a, a}, {0, 0, 1}), m);
  add_mesh(s, make_quad({0, 0, c}, {a, a}, {0, 0, -1}), m);
  return s;
}

// A 1 x 1 square in the xy plane (facing +z) and a 1 x h rectangle in the xz plane (facing
// +y), sharing the edge y = 0 along x.
Scene perpendicular(float h) {
  Scene s;
  const auto m = add_material(s, Rgb(0.5f));
  TriangleMesh floor = make_quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});  // +z
  TriangleMesh wall = make_quad({0, 0, 0}, {0, 0, h}, {1, 0, h}, {1, 0, 0});   // +y
  add_mesh(s, std::move(floor), m);
  add_mesh(s, std::move(wall), m);
  return s;
}

double ray_cast_ff(const Scene& scene, float element_size, std::uint32_t a, std::uint32_t b, int rays = 0) {
  const Elements el = make_elements(scene, {.element_size = element_size});
  const trace::EmbreeScene accel(el.scene);
  const RayCastFormFactors ff(el, accel, rays);
  return mesh_form_factor(el, a, b, [&](std::uint32_t i, std::vector<float>& out) {
    Rng rng(i);
    for (std::uint32_t j = 0; j < el.size(); ++j) out[j] = ff(i, j, rng);
  });
}

double hemicube_ff(const Scene& scene, float element_size, std::uint32_t a, std::uint32_t b, int resolution) {
  const Elements el = make_elements(scene, {.element_size = element_size});
  const Hemicube hc(resolution);
  return mesh_form_factor(el, a, b, [&](std::uint32_t i, std::vector<float>& out) { hc.row(el, i, 0.37f * float(i), out); });
}

}  // namespace

TEST(PointToPolygon, SquareAboveItsCentreMatchesTheClosedForm) {
  // A differential area under the centre of a 2 x 2 square at height 1: by the closed form for
  // a point below the corner of a rectangle (4 quarters, X = Y = 1):
  // F = 4 * (1 / 2pi) (X / sqrt(1+X^2) atan(Y / sqrt(1+X^2)) + Y / sqrt(1+Y^2) atan(X / sqrt(1+Y^2))).
  const double x = 1 / std::sqrt(2.0);
  const double expected = 4 * (2 * x * std::atan(x)) / (2 * 3.14159265358979323846);
  const std::array<Vec3, 4> square = {Vec3(-1, -1, 1), Vec3(1, -1, 1), Vec3(1, 1, 1), Vec3(-1, 1, 1)};
  EXPECT_NEAR(point_to_polygon({0, 0, 0}, {0, 0, 1}, square), expected, 1e-7);
  // Either winding gives the same factor.
  const std::array<Vec3, 4> reversed = {square[3], square[2], square[1], square[0]};
  EXPECT_NEAR(point_to_polygon({0, 0, 0}, {0, 0, 1}, reversed), expected, 1e-7);
}

TEST(PointToPolygon, ThePartBelowTheHorizonIsClippedAway) {
  // A vertical square straddling the tangent plane: only its upper half counts, which is
  // what the upper half alone gives.
  const std::array<Vec3, 4> whole = {Vec3(-1, 1, -1), Vec3(1, 1, -1), Vec3(1, 1, 1), Vec3(-1, 1, 1)};
  const std::array<Vec3, 4> upper = {Vec3(-1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 1), Vec3(-1, 1, 1)};
  const double f = point_to_polygon({0, 0, 0}, {0, 0, 1}, whole);
  EXPECT_GT(f, 0.01);
  EXPECT_NEAR(f, point_to_polygon({0, 0, 0}, {0, 0, 1}, upper), 1e-9);
  const std::array<Vec3, 3> below = {Vec3(0, 1, -1), Vec3(1, 1, -1), Vec3(0, 1, -2)};
  EXPECT_EQ(point_to_polygon({0, 0, 0}, {0, 0, 1}, below), 0);
}

TEST(RayCastFormFactors, ParallelSquaresMatchTheClosedForm) {
  EXPECT_NEAR(ray_cast_ff(parallel_squares(1, 1), 0.05f, 0, 1), 0.199825, 5e-4);
  EXPECT_NEAR(ray_cast_ff(parallel_squares(2, 1), 0.1f, 0, 1), 0.415253, 5e-4);
  EXPECT_NEAR(ray_cast_ff(parallel_squares(1, 2), 0.05f, 0, 1), 0.068590, 2e-4);
}

TEST(RayCastFormFactors, VisibilityRaysChangeNothingWhenNothingOccludes) {
  EXPECT_NEAR(ray_cast_ff(parallel_squares(1, 1), 0.1f, 0, 1, 4), 0.199825, 1e-3);
}

TEST(RayCastFormFactors, AnOccluderBetweenSquaresBlocksTheLight) {
  Scene s = parallel_squares(1, 1);
  add_mesh(s, make_quad({0, 0, 0.5f}, {4, 4}, {0, 0, 1}), 0);  // a big plate between them
  EXPECT_NEAR(ray_cast_ff(s, 0.2f, 0, 1, 4), 0.0, 1e-6);
}

TEST(RayCastFormFactors, PerpendicularSquaresSharingAnEdge) {
  // Centroid quadrature of a log-singular integrand near the shared edge: first order in the
  // element size, hence the tolerance.
  EXPECT_NEAR(ray_cast_ff(perpendicular(1), 0.04f, 0, 1), 0.200044, 3e-3);
}

TEST(RayCastFormFactors, Reciprocity) {
  const Scene s = perpendicular(2);
  const double f12 = ray_cast_ff(s, 0.05f, 0, 1), f21 = ray_cast_ff(s, 0.05f, 1, 0);
  EXPECT_NEAR(f12, 0.232853, 3e-3);
  EXPECT_NEAR(1 * f12, 2 * f21, 3e-3);
}

TEST(RayCastFormFactors, RowsSumToOneInAClosedCube) {
  const Elements el = make_elements(closed_cube(1, Rgb(0.5f)), {.element_size = 0.3f});
  const trace::EmbreeScene accel(el.scene);
  const RayCastFormFactors ff(el, accel, 4);
  Rng rng(1);
  for (std::uint32_t i = 0; i < el.size(); i += 7) {
    double sum = 0;
    for (std::uint32_t j = 0; j < el.size(); ++j) sum += ff(i, j, rng);
    EXPECT_NEAR(sum, 1.0, 1e-4) << "element " << i;
  }
  // And face to face, 4 x 0.200044 + 0.199825.
  const Elements fine = make_elements(closed_cube(1, Rgb(0.5f)), {.element_size = 0.05f});
  const trace::EmbreeScene fine_accel(fine.scene);
  const RayCastFormFactors f(fine, fine_accel, 0);
  double total = 0;
  for (std::uint32_t b = 1; b < 6; ++b)
    total += mesh_form_factor(fine, 0, b, [&](std::uint32_t i, std::vector<float>& out) {
      for (std::uint32_t j = 0; j < fine.size(); ++j) out[j] = fine.elements[j].mesh == b ? f(i, j, rng) : 0;
    });
  EXPECT_NEAR(total, 1.0, 1e-4);
}

TEST(Hemicube, DeltaFormFactorsSumToOne) {
  // Exact: the whole hemicube is the hemisphere, F = 1; its top face is the 2 x 2 square at
  // height 1 over the point, F = 4 (1/2pi) 2 x atan x with x = 1/sqrt 2 (the closed form of
  // PointToPolygon above) = 0.554126. The delta form factors are the midpoint rule on each face,
  // pixel side h = 2/R, whose error is -(h^2/24) times the integral of the Laplacian of the
  // integrand = -(h^2/24) times its outward normal derivative around the face's edge. For
  // f = 1/(pi (1+x^2+y^2)^2) on the top face that is +0.1459/R^2, for all five faces +0.5420/R^2
  // (1.35e-5 at R = 200), with O(1/R^4) after it. The tolerances are twice those leading terms.
  auto sums = [](int r) {
    const Hemicube hc(r);
    double top = 0;
    for (float v : hc.top()) top += v;
    return std::pair{top, hc.total()};
  };
  const double x = 1 / std::sqrt(2.0), exact_top = 4 * (2 * x * std::atan(x)) / (2 * M_PI);
  const auto [top200, total200] = sums(200);
  const auto [top100, total100] = sums(100);
  EXPECT_NEAR(top200, exact_top, 0.3 / (200.0 * 200));
  EXPECT_NEAR(total200, 1.0, 1.1 / (200.0 * 200));
  EXPECT_NEAR(total100, 1.0, 1.1 / (100.0 * 100));
  // Second order: halving h quarters the error, so Richardson's (4 F(200) - F(100)) / 3 cancels
  // the h^2 term and leaves O(h^4) (~1e-9 here) plus the float rounding of the stored delta form
  // factors (relative 6e-8 each, so at most ~1e-7 in the sum): exact to 1e-6. A first-order
  // error (pixel centres off by half a pixel, say) would not cancel.
  EXPECT_NEAR((4 * top200 - top100) / 3, exact_top, 1e-6);
  EXPECT_NEAR((4 * total200 - total100) / 3, 1.0, 1e-6);
}

TEST(Hemicube, RejectsOddResolutions) { EXPECT_THROW(Hemicube(101), std::invalid_argument); }

TEST(Hemicube, ParallelSquaresMatchTheClosedForm) {
  EXPECT_NEAR(hemicube_ff(parallel_squares(1, 1), 0.1f, 0, 1, 128), 0.199825, 2e-3);
  EXPECT_NEAR(hemicube_ff(parallel_squares(2, 1), 0.2f, 0, 1, 128), 0.415253, 3e-3);
  EXPECT_NEAR(hemicube_ff(parallel_squares(1, 2), 0.1f, 0, 1, 128), 0.068590, 1e-3);
}

TEST(Hemicube, PerpendicularSquaresAndReciprocity) {
  const Scene s = perpendicular(2);
  const double f12 = hemicube_ff(s, 0.1f, 0, 1, 128), f21 = hemicube_ff(s, 0.1f, 1, 0, 128);
  EXPECT_NEAR(f12, 0.232853, 5e-3);
  EXPECT_NEAR(f12, 2 * f21, 5e-3);
  EXPECT_NEAR(hemicube_ff(perpendicular(1), 0.1f, 0, 1, 128), 0.200044, 5e-3);
}

TEST(Hemicube, RowsSumToOneInAClosedCube) {
  const Elements el = make_elements(closed_cube(1, Rgb(0.5f)), {.element_size = 0.3f});
  const Hemicube hc(100);
  std::vector<float> row;
  for (std::uint32_t i = 0; i < el.size(); i += 5) {
    hc.row(el, i, 0.1f * float(i), row);
    double sum = 0;
    for (float v : row) sum += v;
    EXPECT_NEAR(sum, 1.0, 2e-3) << "element " << i;
  }
}
