#include "radiant/render/trace/embree_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <stdexcept>
#include <string>
#include <vector>

#include "radiant/geometry/surface_uv.h"
#include "radiant/material/opacity.h"

namespace radiant::trace {

// What the opacity filter of a masked mesh reads (Embree hands it back as user data).
struct MaskedMesh {
  const Scene* scene;
  const TriangleMesh* mesh;
};

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string error;  // the first error Embree reported, if any
  std::vector<MaskedMesh> masked;  // reserved once: Embree holds pointers into it
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Embree reports errors through a C callback; exceptions must not cross it, so the message is
// kept and thrown once the build returns.
void record_error(void* user, RTCError code, const char* message) {
  auto* error = static_cast<std::string*>(user);
  if (error->empty()) *error = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// Embree reads the ray with 16-byte loads (org + tnear, dir + time, tfar + mask + id + flags).
// Filling it with 16-byte stores lets those loads forward from the stores; twelve 4-byte stores
// make each of them stall instead, which cost ~25% of a query on a small scene (measured in
// bench/trace_bench: Cornell primary rays 10.5 -> 13+ Mrays per CPU-second). Same values either way.
void fill_rtc(RTCRay& r, const Ray& ray) {
#if defined(__SSE2__)
  _mm_store_ps(&r.org_x, _mm_setr_ps(ray.origin.x, ray.origin.y, ray.origin.z, 0.0f));
  _mm_store_ps(&r.dir_x, _mm_setr_ps(ray.direction.x, ray.direction.y, ray.direction.z, 0.0f));
  std::uint32_t tfar_bits;
  std::memcpy(&tfar_bits, &ray.t_max, sizeof tfar_bits);
  _mm_store_si128(reinterpret_cast<__m128i*>(&r.tfar),
                  _mm_setr_epi32(int(tfar_bits), int(0xFFFFFFFFu), 0, 0));
#else
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.tnear = 0;
  r.tfar = ray.t_max;
  r.time = 0;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
#endif
}

// Lane i of a 16-ray packet; unused lanes are masked off by `valid`.
void fill_rtc16(RTCRay16& r, int i, const Ray& ray) {
  r.org_x[i] = ray.origin.x;
  r.org_y[i] = ray.origin.y;
  r.org_z[i] = ray.origin.z;
  r.dir_x[i] = ray.direction.x;
  r.dir_y[i] = ray.direction.y;
  r.dir_z[i] = ray.direction.z;
  r.tnear[i] = 0;
  r.tfar[i] = ray.t_max;
  r.time[i] = 0;
  r.mask[i] = 0xFFFFFFFFu;
  r.id[i] = 0;
  r.flags[i] = 0;
}

// Embree's filter function (its any-hit callback) for meshes with opacity masks, for both
// nearest-hit and occlusion queries: a hit where the mask lets the ray through is dropped,
// and traversal goes on behind it.
void opacity_filter(const RTCFilterFunctionNArguments* args) {
  const auto& masked = *static_cast<const MaskedMesh*>(args->geometryUserPtr);
  const TriangleMesh& mesh = *masked.mesh;
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned face = RTCHitN_primID(args->hit, n, i);
    const Material& m = masked.scene->materials[mesh.face_material[face]];
    if (m.maps.opacity < 0) continue;
    const float a = opacity_at(m, masked.scene->textures, uv_at(mesh, face, RTCHitN_u(args->hit, n, i), RTCHitN_v(args->hit, n, i)));
    const Vec3 o{RTCRayN_org_x(args->ray, n, i), RTCRayN_org_y(args->ray, n, i), RTCRayN_org_z(args->ray, n, i)};
    const Vec3 d{RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i), RTCRayN_dir_z(args->ray, n, i)};
    if (!stops_at(a, ray_key(o, d))) args->valid[i] = 0;
  }
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene, const char* embree_config) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(embree_config);
  if (!impl_->device) throw std::runtime_error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(impl_->device, record_error, &impl_->error);
  impl_->scene = rtcNewScene(impl_->device);
  // Robust mode: watertight traversal, so rays do not slip through shared edges.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  // Low build quality makes Embree build one BVH per mesh and a BVH over those (its two-level
  // builder) instead of one SAH tree with spatial splits over all triangles. Measured in
  // bench/trace_bench (pinned to one core, raw Embree rates): Cornell bounce rays 10.0 -> 15.3
  // Mrays/s, shadow rays 17.6 -> 33.1; the 69k-triangle bunny scene bounce 6.5 -> 8.2; with
  // all meshes merged into one, low and high quality trace at the same rate. See BENCHMARKS.md.
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_LOW);
  impl_->masked.reserve(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = scene.meshes[m];
    if (mesh.triangles.empty()) continue;
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree-owned buffers: they carry the padding Embree's vector loads need.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(Vec3));
    auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.triangles.size()));
    std::memcpy(indices, mesh.triangles.data(), mesh.triangles.size() * 3 * sizeof(std::uint32_t));
    if (has_opacity_mask(mesh, scene.materials)) {
      impl_->masked.push_back({&scene, &mesh});
      rtcSetGeometryUserData(geom, &impl_->masked.back());
      rtcSetGeometryIntersectFilterFunction(geom, opacity_filter);
      rtcSetGeometryOccludedFilterFunction(geom, opacity_filter);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, static_cast<unsigned>(m));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  if (!impl_->error.empty()) throw std::runtime_error(impl_->error);
}

EmbreeScene::~EmbreeScene() = default;

std::optional<Hit> EmbreeScene::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_rtc(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return Hit{rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}};
}

bool EmbreeScene::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  fill_rtc(r, ray);
  rtcOccluded1(impl_->scene, &context, &r);
  return r.tfar < 0;  // Embree sets tfar to -inf when it finds a hit
}

void EmbreeScene::intersect(const Ray* rays, int n, std::optional<Hit>* hits) const {
  if (n <= 0) return;
  alignas(64) int valid[kPacket];
  RTCRayHit16 rh;
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = i < n ? -1 : 0;
    fill_rtc16(rh.ray, i, rays[i < n ? i : 0]);  // see occluded() on unused lanes
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, impl_->scene, &context, &rh);
  for (int i = 0; i < n; ++i) {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i].reset();
      continue;
    }
    hits[i] = Hit{rh.ray.tfar[i], rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i],
                  {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]}};
  }
}

void EmbreeScene::occluded(const Ray* rays, const bool* active, int n, bool* blocked) const {
  alignas(64) int valid[kPacket];
  RTCRay16 r;
  int first = 0;
  while (first < n && !active[first]) ++first;
  if (first == n) {
    std::fill(blocked, blocked + n, false);
    return;
  }
  // Unused lanes hold a copy of a used one: Embree's AVX2 and SSE kernels split the packet and
  // check the rays of lanes the mask leaves out (its assertion fails on garbage there).
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = i < n && active[i] ? -1 : 0;
    fill_rtc16(r, i, rays[valid[i] ? i : first]);
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcOccluded16(valid, impl_->scene, &context, &r);
  for (int i = 0; i < n; ++i) blocked[i] = valid[i] && r.tfar[i] < 0;
}

}  // namespace radiant::trace
