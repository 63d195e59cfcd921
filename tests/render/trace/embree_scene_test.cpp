// The Embree scene: what a hit reports, and watertight traversal.

#include "radiant/render/trace/embree_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "radiant/math/rng.h"
#include "radiant/import/builtin_scenes.h"
#include "render/trace/trace_test_scenes.h"

using namespace radiant;
using namespace radiant::trace;

namespace {

Vec3 random_point(Rng& rng, float scale) {
  return {scale * (rng.next_float() - 0.5f), scale * (rng.next_float() - 0.5f), scale * (rng.next_float() - 0.5f)};
}

}  // namespace

TEST(EmbreeScene, HitsReportTheTriangleItsBarycentricsAndItsWindingNormal) {
  // Random triangles, each alone in a scene, hit by rays aimed at a random interior point
  // from either side: the hit names the triangle, u and v rebuild the aimed-at point, and
  // the normal is the winding's (p1 - p0) x (p2 - p0), which the shading relies on to tell
  // front from back (a flipped sign would light one-sided emitters from behind).
  Rng rng(11, 3);
  for (int n = 0; n < 2000; ++n) {
    Scene scene;
    TriangleMesh mesh;
    mesh.positions = {random_point(rng, 10), random_point(rng, 10), random_point(rng, 10)};
    mesh.triangles = {{0, 1, 2}};
    mesh.normals.assign(3, Vec3(0, 0, 1));
    const Vec3 fn = mesh.face_normal(0);
    if (length(fn) < 1) continue;  // skip slivers: the aimed-at point would be ill-defined
    test::add_mesh(scene, mesh, test::add_material(scene, Material{}));
    const EmbreeScene accel(scene);

    const float b1 = 0.05f + 0.45f * rng.next_float(), b2 = 0.05f + 0.45f * rng.next_float() * (1 - b1);
    const Vec3 target = mesh.positions[0] * (1 - b1 - b2) + mesh.positions[1] * b1 + mesh.positions[2] * b2;
    const Vec3 origin = target + normalize(random_point(rng, 2) + normalize(fn) * (n % 2 ? 1.5f : -1.5f)) * 7.0f;
    const auto hit = accel.intersect({origin, normalize(target - origin)});
    ASSERT_TRUE(hit) << "ray " << n;
    EXPECT_EQ(hit->mesh, 0u);
    EXPECT_EQ(hit->face, 0u);
    EXPECT_NEAR(hit->u, b1, 1e-4f) << "ray " << n;
    EXPECT_NEAR(hit->v, b2, 1e-4f) << "ray " << n;
    EXPECT_GT(dot(normalize(hit->ng), normalize(fn)), 1 - 1e-5f) << "ray " << n;
  }
}

TEST(EmbreeScene, RaysThroughASharedEdgeOrVertexDoNotSlipThrough) {
  // A fan of 8 triangles closes an octagon away from the origin (where rounding is coarser):
  // rays aimed at the shared edges and the centre vertex must hit one of them (robust,
  // watertight traversal). Without Embree's robust flag about 5% of them slip through.
  Scene scene;
  TriangleMesh fan;
  const Vec3 c(300.3f, -200.7f, 100.1f);
  fan.positions.push_back(c);
  for (int k = 0; k < 8; ++k) {
    const float a = float(k) * kPi / 4;
    fan.positions.push_back(c + Vec3(std::cos(a), 0.3f * std::sin(a), std::sin(a)));
  }
  for (std::uint32_t k = 0; k < 8; ++k) fan.triangles.push_back({0, 1 + k, 1 + (k + 1) % 8});
  fan.normals.assign(fan.positions.size(), Vec3(0, 0, 1));
  test::add_mesh(scene, fan, test::add_material(scene, Material{}));
  const EmbreeScene accel(scene);
  Rng rng(5, 7);
  int missed = 0;
  for (int n = 0; n < 200000; ++n) {
    // A point on a spoke (the shared edge from the centre to vertex k), or the centre itself.
    const int k = n % 8;
    const float s = n % 97 == 0 ? 0.0f : 0.9f * rng.next_float();
    const Vec3 target = c + (fan.positions[1 + k] - c) * s;
    const Vec3 origin = target + Vec3(rng.next_float() - 0.5f, 1.0f, rng.next_float() - 0.5f) * 3.0f;
    const Vec3 d = normalize(target - origin);
    missed += !accel.intersect({origin, d});
    missed += !accel.occluded({origin, d, 10.0f});
  }
  EXPECT_EQ(missed, 0);
}

class PacketQueries : public testing::TestWithParam<const char*> {};

TEST_P(PacketQueries, EqualOneRayAtATime) {
  // The render loop traces camera rays and first shadow rays 16 at a time; each lane must
  // report exactly what the single-ray query reports (images stay bit-identical), for full
  // and partial packets and for shadow rays switched off; also with the kernels Embree runs on
  // CPUs without AVX-512 (which split the packet, and once asserted on unused lanes' rays).
  const Scene scene = *builtin_scene("materials");
  const EmbreeScene accel(scene, GetParam());
  Rng rng(21, 4);
  int hit_count = 0, blocked_count = 0, lanes = 0;
  for (int packet = 0; packet < 400; ++packet) {
    const int n = 1 + packet % EmbreeScene::kPacket;
    Ray rays[EmbreeScene::kPacket];
    bool active[EmbreeScene::kPacket];
    // Rays between random points inside the scene's bounds, some short (occluded tests
    // both outcomes), from one origin per packet half so that lanes agree and differ.
    const Vec3 origin = scene.camera.position + random_point(rng, 0.2f);
    for (int i = 0; i < n; ++i) {
      const Vec3 o = i % 2 ? origin : scene.camera.position + random_point(rng, 0.5f);
      const Vec3 d = normalize(scene.camera.look_at - o + random_point(rng, 4.0f));
      rays[i] = {o, d, i % 3 == 0 ? 0.5f + 10 * rng.next_float() : std::numeric_limits<float>::infinity()};
      active[i] = i % 5 != 4;
    }
    std::optional<Hit> hits[EmbreeScene::kPacket];
    bool blocked[EmbreeScene::kPacket];
    accel.intersect(rays, n, hits);
    accel.occluded(rays, active, n, blocked);
    for (int i = 0; i < n; ++i) {
      const auto single = accel.intersect(rays[i]);
      ASSERT_EQ(bool(hits[i]), bool(single)) << "packet " << packet << " lane " << i;
      if (single) {
        EXPECT_EQ(hits[i]->t, single->t);
        EXPECT_EQ(hits[i]->mesh, single->mesh);
        EXPECT_EQ(hits[i]->face, single->face);
        EXPECT_EQ(hits[i]->u, single->u);
        EXPECT_EQ(hits[i]->v, single->v);
        EXPECT_EQ(hits[i]->ng, single->ng);
      }
      EXPECT_EQ(blocked[i], active[i] && accel.occluded(rays[i])) << "packet " << packet << " lane " << i;
      hit_count += bool(single);
      blocked_count += blocked[i];
      ++lanes;
    }
  }
  // Both outcomes of both queries occur often enough to be compared.
  EXPECT_GT(hit_count, lanes / 5);
  EXPECT_LT(hit_count, lanes - lanes / 5);
  EXPECT_GT(blocked_count, lanes / 10);
  EXPECT_LT(blocked_count, lanes - lanes / 10);
}

std::string isa_name(const testing::TestParamInfo<const char*>& param_info) {
  if (!param_info.param) return "default";
  std::string name = param_info.param + 4;  // after "isa="
  name.erase(std::remove(name.begin(), name.end(), '.'), name.end());
  return name;
}

INSTANTIATE_TEST_SUITE_P(EmbreeScene, PacketQueries, testing::Values(nullptr, "isa=avx2", "isa=sse4.2"), isa_name);
