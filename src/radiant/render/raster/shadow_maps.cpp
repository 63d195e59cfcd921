#include "radiant/render/raster/shadow_maps.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <cmath>
#include <cstring>
#include <optional>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "radiant/scene/camera.h"

namespace radiant::raster {
namespace {

constexpr Vec3 kCubeAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

Vec3 cube_up(int face) { return face == 2 || face == 3 ? Vec3(0, 0, 1) : Vec3(0, 1, 0); }

// Clamped to [0, last]: std::clamp would pass a NaN through, and int(NaN) is a wild index;
// this gives 0 (and for finite values the same as the SSE2 lanes' min then max).
float clamp_texel(float t, float last) { return std::max(0.0f, std::min(t, last)); }

// FNV-1a over 8-byte words (and the tail byte by byte): a few milliseconds for a mesh of a
// million triangles, against redrawing every map.
template <class T>
void hash_into(std::uint64_t& h, const std::vector<T>& v) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
  const std::size_t n = v.size() * sizeof(T);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes + i, 8);
    h = (h ^ word) * 0x100000001b3ull;
  }
  for (; i < n; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  h = (h ^ n) * 0x100000001b3ull;
}

}  // namespace

ShadowMaps::Key ShadowMaps::key_of(const Scene& scene, const DeltaLights& lights, int resolution) {
  Key key;
  key.resolution = resolution;
  key.contents = 0xcbf29ce484222325ull;
  for (const TriangleMesh& m : scene.meshes) {
    hash_into(key.contents, m.positions);
    hash_into(key.contents, m.triangles);
    hash_into(key.contents, m.uvs);
    hash_into(key.contents, m.face_material);
    key.storage.insert(key.storage.end(), {m.positions.data(), m.triangles.data(), m.uvs.data(), m.face_material.data()});
    key.sizes.insert(key.sizes.end(), {m.positions.size(), m.triangles.size(), m.uvs.size(), m.face_material.size()});
  }
  // Opacity masks are materials' textures.
  key.storage.insert(key.storage.end(), {scene.materials.data(), scene.textures.data()});
  key.sizes.insert(key.sizes.end(), {scene.materials.size(), scene.textures.size()});
  auto add = [&](Vec3 v) { key.sources.insert(key.sources.end(), {v.x, v.y, v.z}); };
  for (const PointLight& l : lights.points) {
    add(l.position);
    add(l.cosine_axis && !l.two_sided ? *l.cosine_axis : Vec3(0, 0, 0));
  }
  for (const DistantLight& l : lights.distants) add(l.direction);
  for (const SpotLight& l : lights.spots) add(l.position);
  key.sizes.insert(key.sizes.end(), {lights.points.size(), lights.distants.size(), lights.spots.size()});
  return key;
}

// The same sizes as the constructor below chooses.
std::uint64_t ShadowMaps::bytes_needed(const DeltaLights& lights, int resolution) {
  const std::uint64_t base = std::uint64_t(std::clamp(resolution, 16, 8192));
  const std::uint64_t twice = std::min<std::uint64_t>(2 * base, 8192);
  std::uint64_t texels = 0;
  for (const PointLight& l : lights.points) {
    // A one-sided cosine source gets maps of the base size (one face may be skipped: not counted).
    const bool cosine = l.cosine_axis && !l.two_sided;
    texels += 6 * (cosine ? base * base : twice * twice);
  }
  texels += lights.distants.size() * twice * twice + lights.spots.size() * 6 * twice * twice;
  // While a map is drawn, its depth-only buffer lives beside the maps already made.
  const bool any = !lights.points.empty() || !lights.distants.empty() || !lights.spots.empty();
  const std::uint64_t drawing = any ? twice * twice * sizeof(float) : 0;
  return (texels + 2) * sizeof(std::uint16_t) + drawing;
}

ShadowMaps::ShadowMaps(const Scene& scene, const DeltaLights& lights, int resolution)
    : resolution_(std::clamp(resolution, 16, 8192)), masks_(fragment_masks(scene)), clip_(scene.meshes.size()),
      scratch_(std::make_unique<RasterizeScratch>()) {
  const SceneBounds bounds = bounds_of(scene.meshes);
  const float radius = std::max(bounds.radius, 1e-6f);
  const float near = radius * 1e-4f;
  // First every face's view and size, then one atlas for all, then the drawing.
  std::vector<std::pair<std::array<std::size_t, 2>, View>> views;  // (source, face), view
  std::size_t texels = 0;
  auto add_face = [&](Source& s, int size, const View& view) {
    Face face;
    face.size = size;
    face.offset = texels;
    texels += std::size_t(size) * std::size_t(size);
    views.push_back({{sources_.size(), s.faces.size()}, view});
    s.faces.push_back(face);
  };
  // `behind`: a direction the source does not shine into (a cosine emitter's back), whose
  // face needs no map; lookups there say "lit" and the light's own falloff gives zero.
  // The point sources that stand for an area light (cosine emitters) soften each other's
  // edges; a lone isotropic point or spot light gets maps of twice the resolution.
  auto add_cube = [&](Vec3 position, std::optional<Vec3> behind) {
    // The depths any face can draw: along a face's axis a point lies at least its distance over
    // sqrt(3) away, and at most its distance; the scene lies within `radius` of its centre.
    // (A source far outside the scene would otherwise spend the codes on octaves of nothing.)
    const float d = length(position - bounds.center);
    const float nearest = std::max(near, (d - radius) / std::sqrt(3.0f)), farthest = d + radius;
    Source s;
    s.position = position;
    const int size = behind ? resolution_ : std::min(2 * resolution_, 8192);
    s.texel_per_depth = 2 / float(size);
    s.face_size = size;
    for (int f = 0; f < 6; ++f) {
      if (behind && dot(kCubeAxes[f], *behind) > 0.999f) s.faces.push_back({});
      else add_face(s, size, {position, kCubeAxes[f], cube_up(f), radians(90), near, nearest, farthest, f});
    }
    sources_.push_back(std::move(s));
  };
  for (const PointLight& l : lights.points)
    add_cube(l.position, l.cosine_axis && !l.two_sided ? std::optional<Vec3>(-*l.cosine_axis) : std::nullopt);
  for (const DistantLight& l : lights.distants) {
    // From 1000 radii away the rays that pass the scene are parallel to a milliradian.
    const float distance = 1000 * radius;
    Source s;
    s.cube = false;
    s.position = bounds.center - l.direction * distance;
    const Vec3 up = std::abs(l.direction.y) < 0.9f ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    const float fov = 2 * std::asin(std::min(1.0f, 1.001f * radius / distance));
    const int size = std::min(2 * resolution_, 8192);
    s.texel_per_depth = 2 * std::tan(fov / 2) / float(size);
    s.face_size = size;
    add_face(s, size, {s.position, l.direction, up, fov, distance - 2 * radius, distance - 2 * radius, distance + 2 * radius});
    sources_.push_back(std::move(s));
  }
  for (const SpotLight& l : lights.spots) add_cube(l.position, std::nullopt);

  if (texels > 0) {
    atlas_ = {HugePageAllocator<std::uint16_t>().allocate(texels + 2), AtlasDeleter{texels + 2}};
    atlas_[texels] = atlas_[texels + 1] = kNothingDrawn;
  }
  for (const auto& [where, view] : views) draw(scene, view, sources_[where[0]].faces[where[1]]);
  build_lanes();
  // Kept across frames, the maps need none of what drew them (the scratch's buffers may be
  // larger than a map; the masks point into this scene).
  scratch_.reset();
  clip_ = {};
  masks_ = {};
}

void ShadowMaps::draw(const Scene& scene, const View& v, Face& face) {
  Camera view;
  view.position = v.eye;
  view.look_at = v.eye + v.forward;
  view.up = v.up;
  view.vfov = v.fov;
  view.near = v.near;
  const Mat4 view_projection = view.view_projection(1);
  const int size = face.size;
  // tx = (x / w + 1) size / 2 - 1/2, ty = (1 - y / w) size / 2 - 1/2.
  const float half = 0.5f * float(size);
  for (int j = 0; j < 4; ++j) {
    const float w = view_projection.m[3][j];
    face.projection.to_x[j] = half * view_projection.m[0][j] + (half - 0.5f) * w;
    face.projection.to_y[j] = -half * view_projection.m[1][j] + (half - 0.5f) * w;
    face.projection.to_w[j] = w;
  }
  if (v.cube_face >= 0) {
    // The signed axes the projection reads u and v from: (to_x - (half - 1/2) to_w) / half
    // and the same of to_y, each a signed unit axis for a cube face.
    CubeAxes& axes = cube_axes_[v.cube_face];
    for (int j = 0; j < 3; ++j) {
      const float u = (face.projection.to_x[j] - (half - 0.5f) * face.projection.to_w[j]) / half;
      const float w = (face.projection.to_y[j] - (half - 0.5f) * face.projection.to_w[j]) / half;
      if (std::abs(u) > 0.5f) axes.u_axis = j, axes.u_sign = u > 0 ? 1.0f : -1.0f;
      if (std::abs(w) > 0.5f) axes.v_axis = j, axes.v_sign = w > 0 ? 1.0f : -1.0f;
    }
  }
  std::vector<ClipSpaceMesh> meshes;
  std::uint32_t first = 0;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = scene.meshes[m];
    clip_[m].resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      clip_[m][i] = view_projection * Vec4(p.x, p.y, p.z, 1);
    }
    meshes.push_back({clip_[m], mesh.triangles, first, mask_of(masks_, m)});
    first += std::uint32_t(mesh.triangle_count());
  }
  // Drawn in the scratch's own buffer (touched already from the last face), then coded.
  const VisibilityBuffer& vis = rasterize(meshes, size, size, {.clip_far = false, .depth_only = true}, *scratch_);
  encode_depths(vis.inv_w, v.nearest, v.farthest, face);
}

// The codes of a face's depths (1/w, 0 where nothing was drawn) over the range the view can
// draw, 1/far to 1/near: one pass of integer work, in parallel, as it runs for every texel of
// every map (a first pass for the range actually drawn cost more than the lookups saved).
void ShadowMaps::encode_depths(std::span<const float> inv_w, float near, float far, Face& face) {
  constexpr std::int32_t kInfinity = 0x7f800000;  // the bits of +inf; positive finite floats lie in (0, this)
  face.depth_top = std::bit_cast<std::int32_t>(1 / near);
  const std::int32_t range = face.depth_top - std::bit_cast<std::int32_t>(1 / std::max(far, near));
  face.depth_shift = 0;
  while ((range >> face.depth_shift) >= kNothingDrawn - 1) ++face.depth_shift;
  const std::int32_t top = face.depth_top, round_up = (1 << face.depth_shift) - 1;
  const int shift = face.depth_shift;
  std::uint16_t* codes = atlas_.get() + face.offset;
  const float* depths = inv_w.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, inv_w.size(), 1 << 15), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const std::int32_t b = std::bit_cast<std::int32_t>(depths[i]);
      const std::int32_t code = std::min((std::max(top - b, 0) + round_up) >> shift, kNothingDrawn - 1);
      codes[i] = std::uint16_t(b > 0 && b < kInfinity ? code : kNothingDrawn);
    }
  });
}

inline int ShadowMaps::receiver_code(const Face& face, float receiver) {
  // A hair nearer (1/w times 1 + 1e-5), against the rasterizer's rounding of 1/w.
  const std::int32_t bits = std::bit_cast<std::int32_t>(receiver * (1 + 1e-5f));
  return std::min(std::max(face.depth_top - bits, 0) >> face.depth_shift, int(kNothingDrawn));
}

inline float ShadowMaps::lookup(const Face& face, Vec3 p) const {
  if (face.size == 0) return 1;
  const Projection& m = face.projection;
  const float w = m.to_w[0] * p.x + m.to_w[1] * p.y + m.to_w[2] * p.z + m.to_w[3];
  if (!(w > 0)) return 1;
  const float receiver = 1 / w;
  const int r = face.size;
  const float last = float(r - 1);
  // Clamped to the edge texels' centres, so that truncation is floor and the 2 x 2 footprint
  // stays inside (bilinear weights with clamp-to-edge, as before).
  const float tx = clamp_texel((m.to_x[0] * p.x + m.to_x[1] * p.y + m.to_x[2] * p.z + m.to_x[3]) * receiver, last);
  const float ty = clamp_texel((m.to_y[0] * p.x + m.to_y[1] * p.y + m.to_y[2] * p.z + m.to_y[3]) * receiver, last);
  return filtered_test(face, tx, ty, receiver_code(face, receiver));
}

inline ShadowMaps::Texels ShadowMaps::texels_at(const Face& face, int x0, int y0) const {
  const int r = face.size;
  const std::uint16_t* row0 = atlas_.get() + face.offset + std::size_t(y0) * std::size_t(r) + std::size_t(x0);
  const std::size_t dx = x0 < r - 1 ? 1 : 0, dy = y0 < r - 1 ? std::size_t(r) : 0;
  return {row0[0], row0[dx], row0[dy], row0[dy + dx]};
}

inline float ShadowMaps::filtered_test(const Face& face, float tx, float ty, int receiver) const {
  const int x0 = int(tx), y0 = int(ty);
  const float fx = tx - float(x0), fy = ty - float(y0);
  const Texels t = texels_at(face, x0, y0);
  // Lit unless something nearer the source was drawn here.
  const float l00 = float(t.t00 >= receiver), l10 = float(t.t10 >= receiver);
  const float l01 = float(t.t01 >= receiver), l11 = float(t.t11 >= receiver);
  const float top = l00 + (l10 - l00) * fx, bottom = l01 + (l11 - l01) * fx;
  return top + (bottom - top) * fy;
}

// Off the surface, towards the source's side, by 1.5 texels at the distance; then the cube
// face that e = q - source points into, and its texel coordinates from e's components (the
// same operations, in the same order, as visible4's lanes: the two agree to the bit).
inline float ShadowMaps::visible(std::size_t index, Vec3 p, Vec3 ng) const {
  if (index >= sources_.size()) return 1;
  const Source& s = sources_[index];
  const float dx = s.position.x - p.x, dy = s.position.y - p.y, dz = s.position.z - p.z;
  const float distance = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(distance > 0)) return 1;
  float offset = 1.5f * s.texel_per_depth * distance;
  if (ng.x * dx + ng.y * dy + ng.z * dz < 0) offset = -offset;
  const Vec3 e{p.x + ng.x * offset - s.position.x, p.y + ng.y * offset - s.position.y, p.z + ng.z * offset - s.position.z};
  if (!s.cube) return lookup(s.faces[0], s.position + e);
  const float ax = std::abs(e.x), ay = std::abs(e.y), az = std::abs(e.z);
  const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const float w = axis == 0 ? ax : axis == 1 ? ay : az;
  const int f = 2 * axis + (e[axis] < 0 ? 1 : 0);
  const Face& face = s.faces[std::size_t(f)];
  if (face.size == 0 || !(w > 0)) return 1;
  const float receiver = 1 / w, half = 0.5f * float(face.size), last = float(face.size - 1);
  const CubeAxes& c = cube_axes_[f];
  const float tx = clamp_texel(half * (c.u_sign * e[c.u_axis]) * receiver + (half - 0.5f), last);
  const float ty = clamp_texel(half * (c.v_sign * e[c.v_axis]) * receiver + (half - 0.5f), last);
  return filtered_test(face, tx, ty, receiver_code(face, receiver));
}

#if defined(__SSE2__)
void ShadowMaps::visible4(const std::uint32_t* indices, Vec3 p, Vec3 ng, float* out) const {
  const Source* s[4] = {&sources_[indices[0]], &sources_[indices[1]], &sources_[indices[2]], &sources_[indices[3]]};
  const __m128 sx = _mm_setr_ps(s[0]->position.x, s[1]->position.x, s[2]->position.x, s[3]->position.x);
  const __m128 sy = _mm_setr_ps(s[0]->position.y, s[1]->position.y, s[2]->position.y, s[3]->position.y);
  const __m128 sz = _mm_setr_ps(s[0]->position.z, s[1]->position.z, s[2]->position.z, s[3]->position.z);
  const __m128 tpd = _mm_setr_ps(s[0]->texel_per_depth, s[1]->texel_per_depth, s[2]->texel_per_depth, s[3]->texel_per_depth);
  const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
  const __m128 nx = _mm_set1_ps(ng.x), ny = _mm_set1_ps(ng.y), nz = _mm_set1_ps(ng.z);
  const __m128 sign_bit = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps();
  const __m128 dx = _mm_sub_ps(sx, px), dy = _mm_sub_ps(sy, py), dz = _mm_sub_ps(sz, pz);
  const __m128 distance =
      _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
  const __m128 facing = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz));
  __m128 offset = _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(1.5f), tpd), distance);
  offset = _mm_xor_ps(offset, _mm_and_ps(_mm_cmplt_ps(facing, zero), sign_bit));
  const __m128 e[3] = {_mm_sub_ps(_mm_add_ps(px, _mm_mul_ps(nx, offset)), sx),
                       _mm_sub_ps(_mm_add_ps(py, _mm_mul_ps(ny, offset)), sy),
                       _mm_sub_ps(_mm_add_ps(pz, _mm_mul_ps(nz, offset)), sz)};
  const __m128 ax = _mm_andnot_ps(sign_bit, e[0]), ay = _mm_andnot_ps(sign_bit, e[1]), az = _mm_andnot_ps(sign_bit, e[2]);
  const __m128 mx = _mm_and_ps(_mm_cmpge_ps(ax, ay), _mm_cmpge_ps(ax, az));
  const __m128 my = _mm_andnot_ps(mx, _mm_cmpge_ps(ay, az));
  const __m128 mz = _mm_andnot_ps(_mm_or_ps(mx, my), _mm_castsi128_ps(_mm_set1_epi32(-1)));
  const __m128 w = _mm_or_ps(_mm_or_ps(_mm_and_ps(mx, ax), _mm_and_ps(my, ay)), _mm_and_ps(mz, az));
  const __m128 major = _mm_or_ps(_mm_or_ps(_mm_and_ps(mx, e[0]), _mm_and_ps(my, e[1])), _mm_and_ps(mz, e[2]));
  const __m128 receiver = _mm_div_ps(_mm_set1_ps(1.0f), w);
  // The face, 2 axis + (major < 0), and the signed components it reads u and v from.
  const __m128i one = _mm_set1_epi32(1);
  const __m128i face = _mm_or_si128(
      _mm_or_si128(_mm_and_si128(_mm_castps_si128(my), _mm_set1_epi32(2)), _mm_and_si128(_mm_castps_si128(mz), _mm_set1_epi32(4))),
      _mm_and_si128(_mm_castps_si128(_mm_cmplt_ps(major, zero)), one));
  __m128 u = zero, v = zero;
  for (int f = 0; f < 6; ++f) {
    const __m128 is = _mm_castsi128_ps(_mm_cmpeq_epi32(face, _mm_set1_epi32(f)));
    const CubeAxes& c = cube_axes_[f];
    u = _mm_or_ps(u, _mm_and_ps(is, _mm_mul_ps(_mm_set1_ps(c.u_sign), e[c.u_axis])));
    v = _mm_or_ps(v, _mm_and_ps(is, _mm_mul_ps(_mm_set1_ps(c.v_sign), e[c.v_axis])));
  }
  const __m128 half = _mm_setr_ps(0.5f * float(s[0]->face_size), 0.5f * float(s[1]->face_size),
                                  0.5f * float(s[2]->face_size), 0.5f * float(s[3]->face_size));
  const __m128 last = _mm_setr_ps(float(s[0]->face_size - 1), float(s[1]->face_size - 1), float(s[2]->face_size - 1),
                                  float(s[3]->face_size - 1));
  const __m128 centre = _mm_sub_ps(half, _mm_set1_ps(0.5f));
  // min then max with these operands, as clamp_texel: a NaN coordinate becomes 0.
  const __m128 tx = _mm_max_ps(_mm_min_ps(last, _mm_add_ps(_mm_mul_ps(_mm_mul_ps(half, u), receiver), centre)), zero);
  const __m128 ty = _mm_max_ps(_mm_min_ps(last, _mm_add_ps(_mm_mul_ps(_mm_mul_ps(half, v), receiver), centre)), zero);
  const __m128i x0 = _mm_cvttps_epi32(tx), y0 = _mm_cvttps_epi32(ty);
  const __m128 fx = _mm_sub_ps(tx, _mm_cvtepi32_ps(x0)), fy = _mm_sub_ps(ty, _mm_cvtepi32_ps(y0));
  alignas(16) std::int32_t lane_face[4], lane_x[4], lane_y[4];
  alignas(16) float lane_w[4], lane_distance[4], lane_receiver[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(lane_face), face);
  _mm_store_si128(reinterpret_cast<__m128i*>(lane_x), x0);
  _mm_store_si128(reinterpret_cast<__m128i*>(lane_y), y0);
  _mm_store_ps(lane_w, w);
  _mm_store_ps(lane_distance, distance);
  _mm_store_ps(lane_receiver, receiver);
  // The four texels of each lane (SSE2 has no gather); 0 (nothing drawn: lit) and not valid
  // where the lane has no map. Built in registers: stored to the stack as scalars and loaded
  // as vectors, they stalled store-to-load forwarding.
  int code[4] = {0, 0, 0, 0};
  auto texels = [&](int k) {
    const Face& f = s[k]->faces[std::size_t(lane_face[k])];
    if (f.size == 0 || !(lane_w[k] > 0) || !(lane_distance[k] > 0)) return Texels{};
    Texels t = texels_at(f, lane_x[k], lane_y[k]);
    t.valid = 1;
    code[k] = receiver_code(f, lane_receiver[k]);
    return t;
  };
  const Texels k0 = texels(0), k1 = texels(1), k2 = texels(2), k3 = texels(3);
  const __m128i v00 = _mm_setr_epi32(k0.t00, k1.t00, k2.t00, k3.t00), v10 = _mm_setr_epi32(k0.t10, k1.t10, k2.t10, k3.t10);
  const __m128i v01 = _mm_setr_epi32(k0.t01, k1.t01, k2.t01, k3.t01), v11 = _mm_setr_epi32(k0.t11, k1.t11, k2.t11, k3.t11);
  const __m128 valid = _mm_setr_ps(k0.valid, k1.valid, k2.valid, k3.valid);
  const __m128i receiver_codes = _mm_setr_epi32(code[0], code[1], code[2], code[3]);
  const __m128 ones = _mm_set1_ps(1.0f);
  // Lit where the texel's code is not below the receiver's.
  auto lit = [&](__m128i t) { return _mm_andnot_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(receiver_codes, t)), ones); };
  const __m128 l00 = lit(v00), l10 = lit(v10), l01 = lit(v01), l11 = lit(v11);
  const __m128 top = _mm_add_ps(l00, _mm_mul_ps(_mm_sub_ps(l10, l00), fx));
  const __m128 bottom = _mm_add_ps(l01, _mm_mul_ps(_mm_sub_ps(l11, l01), fx));
  const __m128 filtered = _mm_add_ps(top, _mm_mul_ps(_mm_sub_ps(bottom, top), fy));
  // Lanes without a map are lit.
  const __m128 has = _mm_cmpgt_ps(valid, zero);
  _mm_storeu_ps(out, _mm_or_ps(_mm_and_ps(has, filtered), _mm_andnot_ps(has, ones)));
}
#endif

void ShadowMaps::build_lanes() {
  Lanes& l = lanes_;
  for (const Source& s : sources_) {
    l.x.push_back(s.position.x), l.y.push_back(s.position.y), l.z.push_back(s.position.z);
    l.texel_per_depth.push_back(s.texel_per_depth);
    l.half.push_back(0.5f * float(s.face_size));
    l.last.push_back(float(s.face_size - 1));
    l.size.push_back(s.face_size);
    const auto drawn = std::find_if(s.faces.begin(), s.faces.end(), [](const Face& f) { return f.size > 0; });
    l.depth_top.push_back(drawn != s.faces.end() ? drawn->depth_top : 0);
    l.depth_shift.push_back(drawn != s.faces.end() ? drawn->depth_shift : 0);
    for (int f = 0; f < 6; ++f) {
      const bool has_map = s.cube && s.faces[std::size_t(f)].size > 0;
      l.face_offset.push_back(has_map ? std::int32_t(s.faces[std::size_t(f)].offset) : -1);
    }
  }
  for (std::vector<float>* v : {&l.x, &l.y, &l.z, &l.texel_per_depth, &l.half, &l.last}) v->resize(v->size() + 8, 0.0f);
  for (std::vector<std::int32_t>* v : {&l.size, &l.depth_top, &l.depth_shift}) v->resize(v->size() + 8, 0);
  std::size_t texels = 0;
  for (const Source& s : sources_)
    for (const Face& f : s.faces) texels = std::max(texels, f.offset + std::size_t(f.size) * std::size_t(f.size));
#if defined(__x86_64__) || defined(__i386__)
  l.usable = __builtin_cpu_supports("avx2") && texels < (std::size_t(1) << 31);
#endif
}

void ShadowMaps::visibility(const std::uint32_t* sources, int n, Vec3 p, Vec3 ng, float* out) const {
  int i = 0;
  auto cubes = [&](int first, int count) {
    for (int k = first; k < first + count; ++k)
      if (sources[k] >= sources_.size() || !sources_[sources[k]].cube) return false;
    return true;
  };
#if defined(__SSE2__)
  while (i + 4 <= n) {
    if (lanes_.usable && i + 8 <= n && cubes(i, 8)) {
      visible8(sources + i, p, ng, out + i);
      i += 8;
      continue;
    }
    if (cubes(i, 4)) visible4(sources + i, p, ng, out + i);
    else
      for (int k = 0; k < 4; ++k) out[i + k] = visible(sources[i + k], p, ng);
    i += 4;
  }
#endif
  for (; i < n; ++i) out[i] = visible(sources[i], p, ng);
}

float ShadowMaps::visibility(std::size_t index, Vec3 p, Vec3 ng) const { return visible(index, p, ng); }

}  // namespace radiant::raster
