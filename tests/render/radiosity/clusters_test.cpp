// Clusters of source triangles (clusters.h): the tree's invariants, the projected area against
// its exact sum, sampling members by area (chi-square), and hierarchical radiosity with
// clusters against the sphere's closed form and the growth of its links.

#include "radiant/render/radiosity/clusters.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "radiant/math/rng.h"
#include "radiant/render/radiosity/solver.h"
#include "radiosity_test_scenes.h"

using namespace radiant;
using namespace radiant::radiosity;

namespace {

// A hierarchy of roots only (what build_clusters reads), one per triangle of `mesh`.
Hierarchy roots_of(const TriangleMesh& mesh, std::vector<float>& exposed) {
  Hierarchy h;
  for (std::size_t f = 0; f < mesh.triangle_count(); ++f) {
    HierarchyNode n;
    n.corners = {mesh.vertex(f, 0), mesh.vertex(f, 1), mesh.vertex(f, 2)};
    n.centroid = (n.corners[0] + n.corners[1] + n.corners[2]) / 3;
    const Vec3 c = cross(n.corners[1] - n.corners[0], n.corners[2] - n.corners[0]);
    n.area = 0.5f * length(c);
    n.normal = normalize(c);
    n.root = std::uint32_t(f);
    h.nodes.push_back(n);
  }
  h.root_count = h.nodes.size();
  exposed.clear();
  for (const HierarchyNode& n : h.nodes) exposed.push_back(n.area);
  return h;
}

// The exact projected area of cluster c towards w: its members' sum.
double exact_projected(const Hierarchy& h, const Clusters& cl, std::uint32_t c, Vec3 w) {
  double sum = 0;
  const Cluster& cn = cl.nodes[c];
  for (std::uint32_t i = cn.first; i < cn.first + cn.count; ++i) {
    const HierarchyNode& n = h.nodes[cl.order[i]];
    sum += double(n.area) * std::max(0.0f, dot(n.normal, w));
  }
  return sum;
}

Vec3 random_direction(Rng& rng) {
  const float z = 2 * rng.next_float() - 1, phi = 2 * kPi * rng.next_float(), r = std::sqrt(std::max(0.0f, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// An open height field of n x n x 2 triangles over [0, sx] x [0, sy]; with bumps, normals
// all over the upper hemisphere.
TriangleMesh sheet(float sx, float sy, float bumps, int n = 24) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = float(i) / float(n), y = float(j) / float(n);
      m.positions.push_back({sx * x, sy * y, bumps * std::sin(9 * x) * std::cos(7 * y)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = std::uint32_t(j * (n + 1) + i);
      m.triangles.push_back({v, v + 1, v + n + 2});
      m.triangles.push_back({v, v + n + 2, v + n + 1});
    }
  return m;
}

}  // namespace

TEST(Clusters, EveryClusterHoldsItsChildrensMembersInsideItsSphere) {
  std::vector<float> exposed;
  const Hierarchy h = roots_of(make_ico_sphere({0, 0, 0}, 1, 3), exposed);
  const Clusters cl = build_clusters(h, exposed);
  ASSERT_EQ(cl.nodes.size(), h.root_count - 1);  // a binary tree over the roots
  EXPECT_EQ(cl.nodes[0].count, h.root_count);
  std::vector<int> seen(h.root_count, 0);
  for (const std::uint32_t r : cl.order) ++seen[r];
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(h.root_count)) << "order is a permutation";
  for (std::size_t c = 0; c < cl.nodes.size(); ++c) {
    const Cluster& cn = cl.nodes[c];
    std::uint32_t next = cn.first;
    double area = 0;
    for (const std::uint32_t child : cn.children) {
      const bool root = child & Cluster::kRootBit;
      const std::uint32_t first = root ? next : cl.nodes[child].first, count = root ? 1 : cl.nodes[child].count;
      if (root) EXPECT_EQ(cl.order[next], child & ~Cluster::kRootBit);
      else EXPECT_GT(child, c) << "children after their parent";
      EXPECT_EQ(first, next) << "the children's members follow each other";
      next += count;
    }
    EXPECT_EQ(next, cn.first + cn.count);
    for (std::uint32_t i = cn.first; i < cn.first + cn.count; ++i) {
      area += exposed[cl.order[i]];
      for (const Vec3& p : h.nodes[cl.order[i]].corners) EXPECT_LE(length(p - cn.center), cn.radius * (1 + 1e-5f));
    }
    EXPECT_NEAR(cn.area, area, 1e-4 * area);
  }
}

TEST(Clusters, TheProjectedAreaOfAFlatClusterIsExact) {
  // A tessellated square facing +z: P(w) = A max(0, w.z) whatever the table holds.
  std::vector<float> exposed;
  const Hierarchy h = roots_of(sheet(2, 3, 0), exposed);
  const Clusters cl = build_clusters(h, exposed);
  Rng rng(5, 1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 w = random_direction(rng);
    float spread = -1;
    EXPECT_NEAR(cl.projected_area(0, w, &spread), 6 * std::max(0.0f, w.z), 1e-4f) << w.x << " " << w.y << " " << w.z;
    EXPECT_NEAR(spread, 0, 1e-4f);
  }
}

TEST(Clusters, ASphereShowsAQuarterOfItsAreaEveryWay) {
  // Cauchy: a convex body's mean projected area is a quarter of its surface; a sphere's is
  // that in every direction (the icosphere's to within its facets).
  std::vector<float> exposed;
  const Hierarchy h = roots_of(make_ico_sphere({0, 0, 0}, 1, 3), exposed);
  const Clusters cl = build_clusters(h, exposed);
  const float area = cl.nodes[0].area;
  Rng rng(6, 1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 w = random_direction(rng);
    const double exact = exact_projected(h, cl, 0, w);
    EXPECT_NEAR(exact, area / 4, 0.01 * area / 4);
    EXPECT_NEAR(cl.projected_area(0, w), exact, 0.01 * exact);
  }
}

TEST(Clusters, TheProjectedAreaOfACurvedClusterIsWithinItsSpread) {
  // Every cluster of a bumpy sheet, towards random directions: the interpolated P against the
  // exact sum, off by no more than the spread of the entries used plus 5% of the area (near
  // many members' horizons the residual bends between the entries: measured up to 3.4%).
  std::vector<float> exposed;
  const Hierarchy h = roots_of(sheet(1, 1, 0.15f), exposed);
  const Clusters cl = build_clusters(h, exposed);
  Rng rng(7, 1);
  double error_sum = 0, area_sum = 0, worst = 0;
  for (std::uint32_t c = 0; c < cl.nodes.size(); c += 7)
    for (int k = 0; k < 20; ++k) {
      const Vec3 w = random_direction(rng);
      float spread = 0;
      const double p = cl.projected_area(c, w, &spread), exact = exact_projected(h, cl, c, w);
      EXPECT_LE(std::abs(p - exact), spread + 0.05 * cl.nodes[c].area) << "cluster " << c;
      worst = std::max(worst, std::abs(p - exact) / cl.nodes[c].area);
      error_sum += std::abs(p - exact);
      area_sum += cl.nodes[c].area;
    }
  EXPECT_LT(error_sum / area_sum, 0.01) << "mean error per unit area";
  std::printf("mean error per unit area %.5f, worst %.5f\n", error_sum / area_sum, worst);
}

TEST(Clusters, MembersAreSampledByArea) {
  // Triangles of areas 1 : 2 : ... : 8 in a row; chi-square of 80,000 draws against the shares.
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    const auto v = std::uint32_t(m.positions.size());
    const float x = 3.0f * float(i), s = float(i + 1);
    m.positions.insert(m.positions.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x, 2 * s, 0}});
    m.triangles.push_back({v, v + 1, v + 2});
  }
  std::vector<float> exposed;
  const Hierarchy h = roots_of(m, exposed);
  const Clusters cl = build_clusters(h, exposed);
  std::vector<double> counts(8, 0);
  Rng rng(8, 1);
  const int draws = 80000;
  for (int k = 0; k < draws; ++k) ++counts[member_at(cl, cl.nodes[0], rng.next_float())];
  double chi2 = 0;
  for (int i = 0; i < 8; ++i) {
    const double expected = draws * double(i + 1) / 36;
    chi2 += (counts[std::size_t(i)] - expected) * (counts[std::size_t(i)] - expected) / expected;
  }
  EXPECT_LT(chi2, 24.3) << "7 degrees of freedom, p = 0.001";
}

// 5120 source triangles (the old limit of pairing them all was 2048): the sphere's closed form
// B = rho f E / (1 - rho) away from the cap still holds, and the links per triangle grow far
// slower than the triangles (pairing them all, they would grow as fast).
TEST(Clusters, ASphereOfManyTrianglesMatchesItsClosedFormWithFewLinks) {
  std::size_t links_per_root[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    const int level = pass == 0 ? 3 : 4;
    const Elements el = make_elements(test::sphere_with_cap(0.5f, Rgb(1), level), {.element_size = 10, .power_of_two = true});
    SolveOptions o;
    o.solver = SolverKind::kHierarchical;
    o.visibility_rays = 4;
    o.convergence = 1e-4;
    const auto start = std::chrono::steady_clock::now();
    const Solution s = solve(el, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double cap_area = 0, rest_sum = 0, rest_area = 0, cap_sum = 0;
    const std::vector<Rgb> b = s.displayed(el);
    for (std::size_t i = 0; i < el.size(); ++i) {
      const Element& e = el.elements[i];
      if (e.mesh == 0) cap_area += e.area, cap_sum += e.area * b[i].g;
      else rest_area += e.area, rest_sum += e.area * b[i].g;
    }
    const double f = cap_area / (cap_area + rest_area), rest = 0.5 * f / 0.5;
    EXPECT_NEAR(rest_sum / rest_area, rest, 0.02 * rest) << "level " << level;
    EXPECT_NEAR(cap_sum / cap_area, 1 + rest, 0.02 * rest) << "level " << level;
    links_per_root[pass] = s.links / el.size();
    std::printf("level %d: %zu triangles, %zu links, %.2f s\n", level, el.size(), s.links, seconds);
  }
  EXPECT_LT(double(links_per_root[1]), 2.0 * double(links_per_root[0])) << "4x the triangles";
}

// Members of a cluster hide one another: a comb of 12 glowing plates, one behind the other,
// all facing the wall x = 0, which sees only the first. Counting every plate's projected area,
// a cluster link would send that wall up to 12 times the light; its visibility rays, which run
// to points on the members, take the hidden ones off. Clusters against pairing every two
// triangles, per mesh.
TEST(Clusters, MembersHiddenBehindOthersSendNoLight) {
  Scene s;
  const auto grey = test::add_material(s, Rgb(0.5f));
  // The room [0, 1]^3 facing inwards, its wall x = 0 in 288 triangles (small receivers).
  TriangleMesh wall = sheet(1, 1, 0, 12);  // z = 0 facing +z; (x, y, z) -> (z, x, y) keeps the turn: x = 0 facing +x
  for (Vec3& p : wall.positions) p = {0, p.x, p.y};
  test::add_mesh(s, std::move(wall), grey);
  const Vec3 axes[5] = {{-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& a : axes) test::add_mesh(s, make_quad(Vec3(0.5f, 0.5f, 0.5f) - a * 0.5f, {1, 1}, a), grey);
  // The comb: plates at x = 0.3, 0.33, ..., 0.63 over y in [0.1, 0.6], z in [0.25, 0.75], each
  // 6 x 6 x 2 triangles facing -x.
  TriangleMesh comb;
  for (int i = 0; i < 12; ++i) {
    TriangleMesh plate = sheet(0.5f, 0.5f, 0, 6);
    const float x = 0.3f + 0.03f * float(i);
    for (Vec3& p : plate.positions) p = {x, 0.1f + p.x, 0.25f + p.y};
    // Turned as the wall, it would face +x: flipped to face -x.
    const auto first = std::uint32_t(comb.positions.size());
    comb.positions.insert(comb.positions.end(), plate.positions.begin(), plate.positions.end());
    for (auto t : plate.triangles) comb.triangles.push_back({t[0] + first, t[2] + first, t[1] + first});
  }
  test::add_mesh(s, std::move(comb), grey);
  test::make_emitter(s, 6, Rgb(1));
  ASSERT_LT(s.meshes[6].face_normal(0).x, 0) << "the plates face the wall x = 0";
  ASSERT_GT(s.meshes[0].face_normal(0).x, 0) << "the wall faces the room";
  const Elements el = make_elements(s, {.element_size = 10, .power_of_two = true});
  std::vector<double> means[2];
  std::size_t links[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    SolveOptions o;
    o.solver = SolverKind::kHierarchical;
    o.visibility_rays = 16;
    o.convergence = 1e-4;
    o.clusters = pass == 0;
    const Solution sol = solve(el, o);
    links[pass] = sol.links;
    std::vector<double> sum(s.meshes.size(), 0), area(s.meshes.size(), 0);
    for (std::size_t i = 0; i < el.size(); ++i) {
      sum[el.elements[i].mesh] += el.elements[i].area * sol.radiosity[i].g;
      area[el.elements[i].mesh] += el.elements[i].area;
    }
    for (std::size_t m = 0; m < s.meshes.size(); ++m) means[pass].push_back(sum[m] / area[m]);
  }
  for (std::size_t m = 0; m < s.meshes.size(); ++m)
    EXPECT_NEAR(means[0][m], means[1][m], 0.03 * means[1][m]) << "mesh " << m;
  EXPECT_LT(links[0], links[1]) << "clusters link with fewer links";
  std::printf("wall x = 0: B %.4f with clusters, %.4f without; links %zu, %zu\n", means[0][0], means[1][0], links[0], links[1]);
}
