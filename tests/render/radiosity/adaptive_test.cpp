// Adaptive subdivision: red-green refinement keeps the mesh conforming (no T-vertices, no
// cracks), refinement follows the solution's jumps, and it buys accuracy per element.

#include "radiant/render/radiosity/adaptive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/form_factors.h"
#include "radiant/render/radiosity/solution_file.h"
#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;

namespace {

// Checks that the triangulation is conforming: every edge is shared by at most two triangles
// with opposite directions, and no vertex lies inside another triangle's edge (a T-vertex).
void expect_conforming(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::set<std::uint32_t> used;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[k], t[(k + 1) % 3]}];
      used.insert(t[k]);
    }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge used twice in one direction";
    const Vec3 a = m.positions[edge.first], b = m.positions[edge.second];
    const float len2 = dot(b - a, b - a);
    for (const std::uint32_t v : used) {
      if (v == edge.first || v == edge.second) continue;
      const Vec3 p = m.positions[v];
      const float t = dot(p - a, b - a) / len2;
      if (t <= 1e-4f || t >= 1 - 1e-4f) continue;
      const Vec3 off = p - (a + (b - a) * t);
      EXPECT_GT(dot(off, off), 1e-10f * len2) << "T-vertex " << v << " on edge " << edge.first << "-" << edge.second;
    }
  }
}

double total_area(const TriangleMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f) a += 0.5 * double(length(m.face_normal(f)));
  return a;
}

double smallest_angle(const TriangleMesh& m) {
  double smallest = 180;
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = m.vertex(f, k), b = m.vertex(f, (k + 1) % 3), c = m.vertex(f, (k + 2) % 3);
      const double cosine = double(dot(normalize(b - a), normalize(c - a)));
      smallest = std::min(smallest, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / 3.14159265358979);
    }
  return smallest;
}

}  // namespace

TEST(AdaptiveMesh, ASplitTriangleClosesItsNeighboursWithGreenHalves) {
  AdaptiveMesh mesh(make_quad());  // two triangles sharing the diagonal
  ASSERT_EQ(mesh.refine({0}, 4), 1u);
  const auto t = mesh.triangulate();
  // Red 4 + the neighbour drawn as 2 green halves.
  EXPECT_EQ(t.mesh.triangle_count(), 6u);
  EXPECT_EQ(mesh.leaf_count(), 5u);
  expect_conforming(t.mesh);
  EXPECT_NEAR(total_area(t.mesh), total_area(make_quad()), 1e-6);
}

TEST(AdaptiveMesh, RepeatedRandomRefinementStaysConformingBalancedAndWellShaped) {
  AdaptiveMesh mesh(make_quad(Vec3(0, 0, 0), {2, 2}, {0, 0, 1}));
  const double area = total_area(make_quad(Vec3(0, 0, 0), {2, 2}, {0, 0, 1}));
  Rng rng(7);
  for (int pass = 0; pass < 5; ++pass) {
    std::vector<std::uint32_t> marks;
    for (std::uint32_t k = 0; k < mesh.leaf_count(); ++k)
      if (rng.next_float() < 0.3f) marks.push_back(k);
    mesh.refine(marks, 5);
    const auto t = mesh.triangulate();
    expect_conforming(t.mesh);
    EXPECT_NEAR(total_area(t.mesh), area, 1e-5 * area);
    // Red children are similar to their parent (45-45-90 here); the worst green half of one,
    // cut from a leg's midpoint, has atan(1/3) = 18.43 degrees. Slivers from splitting greens
    // again would go below that and keep shrinking.
    EXPECT_GT(smallest_angle(t.mesh), 18.4);
    for (std::size_t f = 0; f < t.mesh.triangle_count(); ++f)
      EXPECT_GT(dot(t.mesh.face_normal(f), Vec3(0, 0, 1)), 0) << "winding flipped";
  }
}

TEST(AdaptiveMesh, SplitsStopAtTheLevelLimit) {
  AdaptiveMesh mesh(make_quad());
  for (int pass = 0; pass < 4; ++pass) {
    std::vector<std::uint32_t> all(mesh.leaf_count());
    for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
    mesh.refine(all, 2);
  }
  EXPECT_EQ(mesh.leaf_count(), 2u * 16u);  // two levels: 4^2 leaves per patch
}

namespace {

// A 2 x 2 floor (rho 0.5) under a small square emitter facing it at height 0.3: the
// irradiance is a sharp peak under the light. The light reflects nothing, so the floor's
// radiosity is one shot: rho E pi L F(point -> light), known exactly by the contour formula.
struct PeakScene {
  Scene scene;
  std::array<Vec3, 4> light;
  static constexpr float kExitance = 10;
  PeakScene() {
    const auto floor_material = test::add_material(scene, Rgb(0.5f));
    const auto black = test::add_material(scene, Rgb(0));
    test::add_mesh(scene, make_quad(Vec3(0, 0, 0), {2, 2}, {0, 1, 0}), floor_material);
    TriangleMesh lamp = make_quad(Vec3(0.3f, 0.3f, 0.1f), {0.2f, 0.2f}, {0, -1, 0});
    for (int k = 0; k < 4; ++k) light[std::size_t(k)] = lamp.positions[std::size_t(k)];
    test::add_mesh(scene, std::move(lamp), black);
    test::make_emitter(scene, 1, Rgb(kExitance));
  }
  float exact(Vec3 p) const {
    return 0.5f * kExitance * float(point_to_polygon(p, {0, 1, 0}, std::span<const Vec3>(light.data(), 4)));
  }
};

struct Errors {
  double mean = 0, worst = 0;
};

// Mean and largest absolute error of the Gouraud-interpolated floor radiosity against the
// exact one, at random points of the floor.
Errors interpolation_error(const PeakScene& peak, const Elements& el, const Solution& s) {
  const auto vertex = vertex_average(el, s.radiosity);
  const TriangleMesh& floor = el.scene.meshes[0];
  Rng rng(3);
  double error = 0, worst = 0;
  const int n = 3000;
  for (int k = 0; k < n; ++k) {
    const Vec3 p{rng.next_float() * 2 - 1, 0, rng.next_float() * 2 - 1};
    for (std::size_t f = 0; f < floor.triangle_count(); ++f) {
      const Vec3 a = floor.vertex(f, 0), b = floor.vertex(f, 1), c = floor.vertex(f, 2);
      // Barycentrics in the xz plane.
      const float d = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
      const float u = ((p.x - a.x) * (c.z - a.z) - (c.x - a.x) * (p.z - a.z)) / d;
      const float v = ((b.x - a.x) * (p.z - a.z) - (p.x - a.x) * (b.z - a.z)) / d;
      if (u < -1e-6f || v < -1e-6f || u + v > 1 + 1e-6f) continue;
      const auto& tri = floor.triangles[f];
      const float value = (vertex[0][tri[0]] * (1 - u - v) + vertex[0][tri[1]] * u + vertex[0][tri[2]] * v).g;
      const double e = std::abs(double(value) - double(peak.exact(p)));
      error += e;
      worst = std::max(worst, e);
      break;
    }
  }
  return {error / n, worst};
}

SolveOptions ray_cast() {
  SolveOptions o;
  o.form_factors = FormFactorMethod::kRayCast;
  o.visibility_rays = 0;  // nothing occludes: the unoccluded factor is exact at each centroid
  o.convergence = 1e-6;
  return o;
}

}  // namespace

TEST(Adaptive, RefinementGoesWhereTheRadiosityPeaksAndBeatsUniformMeshesOfMoreElements) {
  const PeakScene peak;
  // From 0.5 patches, four passes within a budget of 2000 elements (the closure overshoots it
  // a little).
  Elements adaptive = make_elements(peak.scene, {.element_size = 0.5f});
  const Solution a = solve_adaptive(adaptive, ray_cast(), {.passes = 4, .threshold = 0.1, .max_level = 4, .max_elements = 2000});
  const std::size_t floor_elements = adaptive.first_element[1];
  // Finer near the peak than far from it: the element under the light is smaller.
  float near_area = 0, far_area = 0;
  for (std::uint32_t i = 0; i < floor_elements; ++i) {
    const Element& e = adaptive.elements[i];
    const float r = length(e.centroid - Vec3(0.3f, 0, 0.1f));
    if (r < 0.15f) near_area = std::max(near_area, e.area);
    if (r > 1.2f) far_area = std::max(far_area, e.area);
  }
  EXPECT_LT(near_area * 16, far_area) << "the peak was not refined";

  // A uniform mesh of slightly more elements (34 x 34 x 2 on the floor).
  Elements uniform = make_elements(peak.scene, {.element_size = 0.085f});
  ASSERT_GT(uniform.first_element[1], floor_elements) << "the uniform mesh must have more floor elements";
  const Solution u = solve(uniform, ray_cast());
  const Errors adaptive_error = interpolation_error(peak, adaptive, a);
  const Errors uniform_error = interpolation_error(peak, uniform, u);
  std::printf("floor elements: adaptive %zu, uniform %u; mean error %.3g vs %.3g, worst %.3g vs %.3g\n",
              floor_elements, uniform.first_element[1], adaptive_error.mean, uniform_error.mean,
              adaptive_error.worst, uniform_error.worst);
  // Measured: mean 7.2e-4 vs 9.0e-4, worst 0.015 vs 0.031 (2131 vs 2312 elements).
  EXPECT_LT(adaptive_error.mean, 0.9 * uniform_error.mean);
  EXPECT_LT(adaptive_error.worst, 0.7 * uniform_error.worst);
}

TEST(Adaptive, RefinedClosedBoxStaysAFurnaceAndConservesEnergy) {
  Scene box = test::closed_cube(1, Rgb(0.5f));
  for (std::size_t m = 0; m < box.meshes.size(); ++m) test::make_emitter(box, m, Rgb(1));
  Elements el = make_elements(box, {.element_size = 0.5f});
  // Split a random third of the elements, twice: patches now shoot to unequal receivers.
  Rng rng(11);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<bool> split(el.size());
    for (std::size_t i = 0; i < split.size(); ++i) split[i] = rng.next_float() < 0.33f;
    ASSERT_GT(refine_elements(el, split, 4), 0u);
  }
  ASSERT_GT(el.size(), 3 * el.patches.size() / 2);
  SolveOptions o = ray_cast();
  o.visibility_rays = 4;
  o.convergence = 1e-4;
  const Solution s = solve(el, o);
  for (std::size_t i = 0; i < el.size(); ++i) EXPECT_NEAR(s.radiosity[i].g, 2.0f, 0.04f) << i;
  const Rgb absorbed = absorbed_power(el, s), emitted = emitted_power(el);
  EXPECT_NEAR(absorbed.g / emitted.g, 1.0f, 0.02f);
}

TEST(Adaptive, ASavedRefinedSolutionLoadsOntoAFreshMesh) {
  const PeakScene peak;
  Elements el = make_elements(peak.scene, {.element_size = 0.5f});
  const Solution s = solve_adaptive(el, ray_cast(), {.passes = 2});
  ASSERT_FALSE(el.refinement_log.empty());
  const std::string path =
      (std::filesystem::temp_directory_path() / ("radiant-adaptive-" + std::to_string(::getpid()))).string();
  save_solution(path, el, s);
  Elements fresh = make_elements(peak.scene, {.element_size = 0.5f});
  const Solution loaded = load_solution(path, fresh);
  EXPECT_EQ(fresh.size(), el.size());
  EXPECT_EQ(loaded.radiosity, s.radiosity);
  std::filesystem::remove(path);
}

TEST(Adaptive, RegatheringNewElementsMatchesSolvingAgain) {
  // One shot from the light makes the floor's radiosity, so gathering from the patches is
  // exact here, and so is solving again: the two must agree element by element.
  const PeakScene peak;
  Elements gathered = make_elements(peak.scene, {.element_size = 0.5f});
  Elements solved = make_elements(peak.scene, {.element_size = 0.5f});
  const Solution g = solve_adaptive(gathered, ray_cast(), {.passes = 3, .threshold = 0.1});
  const Solution s = solve_adaptive(solved, ray_cast(), {.passes = 3, .threshold = 0.1, .resolve = true});
  ASSERT_EQ(gathered.size(), solved.size());
  ASSERT_GT(gathered.size(), 4 * gathered.patches.size());
  for (std::size_t i = 0; i < gathered.size(); ++i)
    EXPECT_NEAR(g.radiosity[i].g, s.radiosity[i].g, 1e-4f + 1e-4f * s.radiosity[i].g) << i;
}
