#include "radiant/render/raster/shadow_maps.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "radiant/scene/camera.h"

namespace radiant::raster {
namespace {

constexpr Vec3 kCubeAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

Vec3 cube_up(int face) { return face == 2 || face == 3 ? Vec3(0, 0, 1) : Vec3(0, 1, 0); }

int cube_face(Vec3 d) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ax >= ay && ax >= az) return d.x >= 0 ? 0 : 1;
  if (ay >= az) return d.y >= 0 ? 2 : 3;
  return d.z >= 0 ? 4 : 5;
}

}  // namespace

ShadowMaps::Key ShadowMaps::key_of(const Scene& scene, const DeltaLights& lights, int resolution) {
  Key key;
  key.resolution = resolution;
  for (const TriangleMesh& m : scene.meshes) {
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
  return texels * sizeof(float) + drawing;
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
    Source s;
    s.position = position;
    const int size = behind ? resolution_ : std::min(2 * resolution_, 8192);
    s.texel_per_depth = 2 / float(size);
    for (int f = 0; f < 6; ++f) {
      if (behind && dot(kCubeAxes[f], *behind) > 0.999f) s.faces.push_back({});
      else add_face(s, size, {position, kCubeAxes[f], cube_up(f), radians(90), near});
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
    add_face(s, size, {s.position, l.direction, up, fov, distance - 2 * radius});
    sources_.push_back(std::move(s));
  }
  for (const SpotLight& l : lights.spots) add_cube(l.position, std::nullopt);

  if (texels > 0) atlas_ = {HugePageAllocator<float>().allocate(texels), AtlasDeleter{texels}};
  for (const auto& [where, view] : views) draw(scene, view, sources_[where[0]].faces[where[1]]);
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
  // Drawn in the scratch's own buffer (touched already from the last face), then copied.
  const VisibilityBuffer& vis = rasterize(meshes, size, size, {.clip_far = false, .depth_only = true}, *scratch_);
  std::copy(vis.inv_w.begin(), vis.inv_w.end(), atlas_.get() + face.offset);
}

// Lean on purpose, with no branch on the depth tests (in a penumbra they are a coin's toss):
// it runs for every light sample at every shaded point.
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
  const float tx = std::clamp((m.to_x[0] * p.x + m.to_x[1] * p.y + m.to_x[2] * p.z + m.to_x[3]) * receiver, 0.0f, last);
  const float ty = std::clamp((m.to_y[0] * p.x + m.to_y[1] * p.y + m.to_y[2] * p.z + m.to_y[3]) * receiver, 0.0f, last);
  const int x0 = int(tx), y0 = int(ty);
  const float fx = tx - float(x0), fy = ty - float(y0);
  const float* row0 = atlas_.get() + face.offset + std::size_t(y0) * std::size_t(r) + std::size_t(x0);
  const std::size_t dx = x0 < r - 1 ? 1 : 0, dy = y0 < r - 1 ? std::size_t(r) : 0;
  const float* row1 = row0 + dy;
  // Larger 1/w is nearer: lit unless something nearer the source was drawn here.
  const float limit = receiver * (1 + 1e-5f);
  const float top = float(row0[0] <= limit) + (float(row0[dx] <= limit) - float(row0[0] <= limit)) * fx;
  const float bottom = float(row1[0] <= limit) + (float(row1[dx] <= limit) - float(row1[0] <= limit)) * fx;
  return top + (bottom - top) * fy;
}

inline float ShadowMaps::visible(std::size_t index, Vec3 p, Vec3 ng) const {
  if (index >= sources_.size()) return 1;
  const Source& s = sources_[index];
  Vec3 to_source = s.position - p;
  const float distance = length(to_source);
  if (!(distance > 0)) return 1;
  to_source = to_source / distance;
  // Off the surface, towards the source's side, by 1.5 texels at this distance.
  const Vec3 n = dot(ng, to_source) >= 0 ? ng : -ng;
  const Vec3 q = p + n * (1.5f * s.texel_per_depth * distance);
  return lookup(s.faces[s.cube ? std::size_t(cube_face(q - s.position)) : 0], q);
}

void ShadowMaps::visibility(const std::uint32_t* sources, int n, Vec3 p, Vec3 ng, float* out) const {
  for (int i = 0; i < n; ++i) out[i] = visible(sources[i], p, ng);
}

float ShadowMaps::visibility(std::size_t index, Vec3 p, Vec3 ng) const { return visible(index, p, ng); }

}  // namespace radiant::raster
