// Radiosity solvers against closed forms: furnace (B = E / (1 - rho)), the sphere with an
// emitting cap (on a sphere F_ij = A_j / A), energy conservation; and meshing.

#include "radiant/render/radiosity/solver.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <algorithm>
#include <tuple>

#include "radiant/import/builtin_scenes.h"
#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;
using namespace radiant::test;

namespace {

struct Config {
  FormFactorMethod ff;
  SolverKind solver;
};

SolveOptions options_for(Config c) {
  SolveOptions o;
  o.form_factors = c.ff;
  o.solver = c.solver;
  o.hemicube_resolution = 64;
  o.visibility_rays = 4;
  o.convergence = 1e-5;
  // Hierarchical: tighter than the default 0.01, under which single elements of the furnace
  // are off by up to 1.3% (a leaf takes its links' factors from coarser nodes).
  o.link_tolerance = 0.002;
  return o;
}

// The hierarchical solver's quadtrees need power-of-two splits.
MeshingOptions meshing_for(Config c, float element_size) {
  return {.element_size = element_size, .power_of_two = c.solver == SolverKind::kHierarchical};
}

std::string name_of(const testing::TestParamInfo<Config>& info) {
  return std::string(info.param.ff == FormFactorMethod::kHemicube ? "Hemicube" : "RayCast") +
         (info.param.solver == SolverKind::kProgressive   ? "Progressive"
          : info.param.solver == SolverKind::kGaussSeidel ? "GaussSeidel"
                                                          : "Hierarchical");
}

// An inward-facing cube of reflectance rho whose every face emits E.
Scene furnace(Rgb rho, Rgb e) {
  Scene s = closed_cube(1, rho);
  for (std::size_t m = 0; m < s.meshes.size(); ++m) make_emitter(s, m, e);
  return s;
}

// A sphere seen from inside: its highest triangles, 10% of the area (to a triangle), emit E;
// all reflect rho.
class Solvers : public testing::TestWithParam<Config> {};

}  // namespace

TEST(Meshing, AQuadBecomesAGridWithSharedVertices) {
  Scene s;
  add_mesh(s, make_quad({0, 0, 0}, {2, 1}, {0, 0, 1}), add_material(s, Rgb(0.5f)));
  const Elements el = make_elements(s, {.element_size = 0.25f});
  // The longest edge is the diagonal, sqrt(5) = 2.24: n = 9 splits per triangle.
  ASSERT_EQ(el.splits[0], 9);
  EXPECT_EQ(el.size(), 2u * 81u);
  EXPECT_EQ(el.scene.meshes[0].positions.size(), 10u * 10u);  // no duplicates on the diagonal
  EXPECT_NEAR(el.total_area(), 2.0, 1e-5);
  for (const auto& e : el.elements) {
    EXPECT_NEAR(e.normal.z, 1, 1e-6);
    EXPECT_NEAR(e.area, 2.0 / 162, 1e-6);
    EXPECT_NEAR(e.reflectance.g, 0.5, 1e-6);
  }
}

TEST(Meshing, EmittersGetExitancePiL) {
  Scene s = closed_cube(1, Rgb(0.5f));
  make_emitter(s, 2, Rgb(3, 2, 1));
  const Elements el = make_elements(s, {.element_size = 0.5f});
  for (const auto& e : el.elements) {
    const Rgb expected = e.mesh == 2 ? Rgb(3, 2, 1) : Rgb(0);
    EXPECT_NEAR(e.exitance.r, expected.r, 1e-5);
    EXPECT_NEAR(e.exitance.b, expected.b, 1e-5);
  }
}

TEST(Meshing, TheElementBudgetIsKept) {
  const Scene s = *builtin_scene("cornell");
  const Elements el = make_elements(s, {.element_size = 1, .max_elements = 5000});
  EXPECT_LE(el.size(), 5000u);
  EXPECT_GT(el.size(), 1000u);
  EXPECT_GT(el.element_size, 1);
}

// A tiny element size asks for ~10^23 elements: the budget still holds, the size reported is
// the one used, and a budget below the triangle count is an error (it used to grow past 4.6 GB,
// or on the Cornell box not subdivide at all while reporting size 1e-9).
TEST(Meshing, TheBudgetHoldsForAbsurdlySmallElementsAndTheSizeIsTheOneUsed) {
  const Scene s = *builtin_scene("cornell");
  const Elements el = make_elements(s, {.element_size = 1e-9f, .max_elements = 20000});
  EXPECT_LE(el.size(), 20000u);
  EXPECT_GT(el.size(), 5000u);  // still subdivided as finely as the budget allows
  EXPECT_GT(el.element_size, 1);
  // The reported size is consistent with the elements made: no edge much longer than it.
  for (const auto& p : el.patches) {
    const float longest = std::max({length(p.corners[1] - p.corners[0]), length(p.corners[2] - p.corners[1]),
                                    length(p.corners[0] - p.corners[2])});
    EXPECT_LE(longest, el.element_size * 1.0001f);
  }
  EXPECT_THROW(make_elements(s, {.element_size = 1e-9f, .max_elements = 10}), std::invalid_argument);
}

TEST(Meshing, VertexAverageIsAreaWeighted) {
  Scene s;
  add_mesh(s, make_quad({0, 0, 0}, {1, 1}, {0, 0, 1}), add_material(s, Rgb(0.5f)));
  const Elements el = make_elements(s, {.element_size = 2});  // two triangles sharing a diagonal
  ASSERT_EQ(el.size(), 2u);
  const auto v = vertex_average(el, {Rgb(1), Rgb(3)});
  const auto& tri0 = el.scene.meshes[0].triangles[0];
  const auto& tri1 = el.scene.meshes[0].triangles[1];
  int shared = 0;
  for (auto a : tri0)
    for (auto b : tri1)
      if (a == b) {
        ++shared;
        EXPECT_FLOAT_EQ(v[0][a].r, 2);
      }
  EXPECT_EQ(shared, 2);
}

TEST_P(Solvers, FurnaceGivesEOverOneMinusRho) {
  for (float rho : {0.5f, 0.8f}) {
    const Elements el = make_elements(furnace(Rgb(rho, 0.5f, 0), Rgb(1, 2, 3)), meshing_for(GetParam(), 0.3f));
    SolveOptions o = options_for(GetParam());
    const Solution s = solve(el, o);
    const std::vector<Rgb> b = s.displayed(el);
    // Shooting with hemicubes conserves power exactly, but a receiver's share comes from the
    // shooter's point estimate through reciprocity, F_ji = F_ij A_i / A_j, which is off for
    // receivers next to the shooter: on this mesh sum_i F_ji comes out 0.91 to 1.05 instead of
    // 1 at any hemicube resolution, so elements are off by up to 5% at rho = 0.5 and 11% at
    // rho = 0.8. Exact on average.
    const bool shooting_hemicube = o.form_factors == FormFactorMethod::kHemicube && o.solver == SolverKind::kProgressive;
    const double tol = shooting_hemicube ? (rho < 0.6f ? 0.07 : 0.15) : 0.01;
    Rgb mean(0);
    for (std::size_t i = 0; i < el.size(); ++i) {
      mean += b[i] * (el.elements[i].area / el.total_area());
      ASSERT_NEAR(b[i].r, 1 / (1 - rho), tol / (1 - rho)) << "rho " << rho << " element " << i;
      ASSERT_NEAR(b[i].g, 4, 4 * tol) << "element " << i;
      ASSERT_NEAR(b[i].b, 3, 1e-5) << "element " << i;
    }
    EXPECT_NEAR(mean.r, 1 / (1 - rho), 2e-3 / (1 - rho));
    EXPECT_NEAR(mean.g, 4, 8e-3);
  }
}

TEST_P(Solvers, SphereWithAnEmittingCap) {
  const Elements el = make_elements(sphere_with_cap(0.5f, Rgb(1)), meshing_for(GetParam(), 1));
  ASSERT_EQ(el.splits[0], 1);
  double cap_area = 0;
  for (const auto& e : el.elements)
    if (e.mesh == 0) cap_area += e.area;
  const double fraction = cap_area / el.total_area();
  ASSERT_NEAR(fraction, 0.1, 0.003);
  SolveOptions o = options_for(GetParam());
  o.convergence = 1e-4;
  const Solution s = solve(el, o);
  const std::vector<Rgb> b = s.displayed(el);
  // With this cap's exact area fraction f: elsewhere rho f E / (1 - rho), the cap E more.
  const double rest = 0.5 * fraction / 0.5;
  // On the polyhedron the facets near one another are nearly coplanar and see each other less
  // than A_j / A says; all four methods agree on the difference, 2.5% of the reflected part.
  double cap_mean = 0, rest_mean = 0, rest_area = 0;
  for (std::size_t i = 0; i < el.size(); ++i) {
    const auto& e = el.elements[i];
    if (e.mesh == 0) cap_mean += e.area * b[i].g;
    else rest_mean += e.area * b[i].g, rest_area += e.area;
    EXPECT_NEAR(b[i].g, e.mesh == 0 ? 1 + rest : rest, 0.08 * rest) << "element " << i;
  }
  EXPECT_NEAR(cap_mean / cap_area, 1 + rest, 0.04 * rest);
  EXPECT_NEAR(rest_mean / rest_area, rest, 0.02 * rest);
  EXPECT_NEAR(cap_mean / cap_area, 1.1, 0.005);     // PHYSICS.md: 1.1 and 0.1 for a 10% cap
  EXPECT_NEAR(rest_mean / rest_area, 0.1, 0.003);
}

TEST_P(Solvers, AbsorbedEqualsEmittedInAClosedScene) {
  // One emitting face, the rest of different colours: all the power ends up absorbed.
  Scene s = closed_cube(1, Rgb(0.7f, 0.5f, 0.2f));
  s.materials.push_back({"red", Lambert{Rgb(0.6f, 0.1f, 0.05f)}, true});
  assign_material(s.meshes[1], 1);
  make_emitter(s, 2, Rgb(1, 1, 1));
  const Elements el = make_elements(s, meshing_for(GetParam(), 0.3f));
  const Solution sol = solve(el, options_for(GetParam()));
  const Rgb emitted = emitted_power(el), absorbed = absorbed_power(el, sol);
  Rgb unshot(0);
  for (std::size_t i = 0; i < el.size(); ++i) unshot += sol.unshot[i] * el.elements[i].area;
  const float tol = GetParam().ff == FormFactorMethod::kHemicube ? 2e-3f : 1e-2f;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR((absorbed[c] + unshot[c]) / emitted[c], 1, tol) << "channel " << c;
}

INSTANTIATE_TEST_SUITE_P(Radiosity, Solvers,
                         testing::Values(Config{FormFactorMethod::kHemicube, SolverKind::kProgressive},
                                         Config{FormFactorMethod::kHemicube, SolverKind::kGaussSeidel},
                                         Config{FormFactorMethod::kRayCast, SolverKind::kProgressive},
                                         Config{FormFactorMethod::kRayCast, SolverKind::kGaussSeidel},
                                         Config{FormFactorMethod::kRayCast, SolverKind::kHierarchical}),
                         name_of);

TEST(Progressive, StopsAtTheRequestedUnshotFractionWithAnAmbientTerm) {
  Scene s = closed_cube(1, Rgb(0.5f));
  make_emitter(s, 2, Rgb(1));
  const Elements el = make_elements(s, {.element_size = 0.3f});
  SolveOptions o;
  o.hemicube_resolution = 64;
  o.convergence = 0.05;
  const Solution coarse = solve(el, o);
  EXPECT_LE(coarse.unshot_fraction, 0.05);
  EXPECT_GT(coarse.ambient.g, 0);
  o.convergence = 1e-6;
  const Solution fine = solve(el, o);
  EXPECT_GT(fine.steps, coarse.steps);
  // The ambient term makes the early display close to the converged one on average.
  const auto a = coarse.displayed(el), b = fine.displayed(el);
  double sa = 0, sb = 0, s0 = 0;
  for (std::size_t i = 0; i < el.size(); ++i)
    sa += a[i].g * el.elements[i].area, sb += b[i].g * el.elements[i].area, s0 += coarse.radiosity[i].g * el.elements[i].area;
  EXPECT_NEAR(sa / sb, 1, 0.02);
  EXPECT_LT(s0 / sb, 0.99);
}

// Hierarchical radiosity moves the light between two unit squares, an emitter and a white
// receiver (nothing else reflects), as their area-to-area form factor says: the receiver's mean
// radiosity is F E, for squares sharing an edge at right angles and for squares facing each
// other at distance 1 (PHYSICS.md), at a coarse and a fine tolerance.
TEST(Hierarchical, TransportBetweenUnitSquaresIsTheirFormFactor) {
  for (const bool parallel : {false, true}) {
    Scene s;
    const auto black = add_material(s, Rgb(0)), white = add_material(s, Rgb(1));
    add_mesh(s, make_quad(Vec3(0.5f, 0.5f, 0), Vec2(1, 1), Vec3(0, 0, 1)), black);
    if (parallel) add_mesh(s, make_quad(Vec3(0.5f, 0.5f, 1), Vec2(1, 1), Vec3(0, 0, -1)), white);
    else add_mesh(s, make_quad(Vec3(0, 0.5f, 0.5f), Vec2(1, 1), Vec3(1, 0, 0)), white);
    make_emitter(s, 0, Rgb(1));
    const Elements el = make_elements(s, {.element_size = 0.05f, .power_of_two = true});
    for (const double tolerance : {0.1, 0.01}) {
      SolveOptions o;
      o.solver = SolverKind::kHierarchical;
      o.link_tolerance = tolerance;
      o.convergence = 1e-6;
      const Solution sol = solve(el, o);
      double sum = 0, area = 0;
      for (std::size_t i = 0; i < el.size(); ++i)
        if (el.elements[i].mesh == 1) sum += sol.radiosity[i].g * el.elements[i].area, area += el.elements[i].area;
      EXPECT_NEAR(sum / area, parallel ? 0.199825 : 0.200044, 2e-4) << (parallel ? "parallel" : "perpendicular") << " tolerance " << tolerance;
      EXPECT_LT(sol.links, el.size() * el.size() / 16) << "links between every pair of elements is not hierarchical";
    }
  }
}

// An open one-sided panel over a floor, lit from above: the back of the panel is its
// underside, not the inside of an object, so the floor under it is in shadow, not hidden.
// Hierarchical radiosity must agree with progressive shooting (ray-cast factors) on the floor,
// and leave the floor under the panel dark (one-sided elements: nothing lights it); treating
// every back face as an inside made the floor 3.5% too bright.
TEST(Hierarchical, AnOpenPanelCastsAShadowItDoesNotHide) {
  Scene s;
  const auto grey = add_material(s, Rgb(0.5f)), black = add_material(s, Rgb(0));
  add_mesh(s, make_quad(Vec3(0, 0, 0), Vec2(4, 4), Vec3(0, 1, 0)), grey);
  add_mesh(s, make_quad(Vec3(0, 0.6f, 0), Vec2(1.2f, 1.2f), Vec3(0, 1, 0)), grey);
  add_mesh(s, make_quad(Vec3(0, 2.5f, 0), Vec2(1, 1), Vec3(0, -1, 0)), black);
  make_emitter(s, 2, Rgb(10 * kPi));
  auto floor_means = [&](SolverKind solver) {
    const Elements el = make_elements(s, {.element_size = 0.15f, .power_of_two = solver == SolverKind::kHierarchical});
    SolveOptions o;
    o.solver = solver;
    o.form_factors = FormFactorMethod::kRayCast;
    o.convergence = 1e-4;
    const Solution sol = solve(el, o);
    double all = 0, area = 0, under = 0, under_area = 0;
    for (std::size_t i = 0; i < el.size(); ++i) {
      const Element& e = el.elements[i];
      if (e.mesh != 0) continue;
      all += sol.radiosity[i].g * e.area, area += e.area;
      if (std::abs(e.centroid.x) < 0.4f && std::abs(e.centroid.z) < 0.4f) under += sol.radiosity[i].g * e.area, under_area += e.area;
    }
    return std::pair{all / area, under / under_area};
  };
  const auto [h_all, h_under] = floor_means(SolverKind::kHierarchical);
  const auto [p_all, p_under] = floor_means(SolverKind::kProgressive);
  EXPECT_NEAR(h_all / p_all, 1, 0.015);
  EXPECT_LT(p_under, 0.01 * p_all);
  EXPECT_LT(h_under, 0.02 * h_all) << "the shadow under the panel";
}
