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
      if (behind && dot(kCubeAxes[f], *behind) > 0.999f) {
        s.faces.push_back({});
        continue;
      }
      s.faces.push_back(draw(scene, position, kCubeAxes[f], cube_up(f), radians(90), near, size));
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
    s.faces.push_back(draw(scene, s.position, l.direction, up, fov, distance - 2 * radius, size));
    sources_.push_back(std::move(s));
  }
  for (const SpotLight& l : lights.spots) add_cube(l.position, std::nullopt);
}

ShadowMaps::Face ShadowMaps::draw(const Scene& scene, Vec3 eye, Vec3 forward, Vec3 up, float fov, float near,
                                  int size) {
  Camera view;
  view.position = eye;
  view.look_at = eye + forward;
  view.up = up;
  view.vfov = fov;
  view.near = near;
  Face face;
  face.view_projection = view.view_projection(1);
  face.size = size;
  std::vector<ClipSpaceMesh> meshes;
  std::uint32_t first = 0;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = scene.meshes[m];
    clip_[m].resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const Vec3 p = mesh.positions[v];
      clip_[m][v] = face.view_projection * Vec4(p.x, p.y, p.z, 1);
    }
    meshes.push_back({clip_[m], mesh.triangles, first, mask_of(masks_, m)});
    first += std::uint32_t(mesh.triangle_count());
  }
  rasterize(meshes, size, size, {.clip_far = false, .depth_only = true}, *scratch_);
  scratch_->swap_depth(face.inv_w);
  return face;
}

float ShadowMaps::lookup(const Face& face, Vec3 p) const {
  if (face.inv_w.empty()) return 1;
  const Vec4 c = face.view_projection * Vec4(p.x, p.y, p.z, 1);
  if (!(c.w > 0)) return 1;
  const float receiver = 1 / c.w;
  const int r = face.size;
  // Continuous texel coordinates, centres at +0.5, row 0 at the top (as the rasterizer's).
  const float tx = (c.x / c.w + 1) * 0.5f * float(r) - 0.5f;
  const float ty = (1 - c.y / c.w) * 0.5f * float(r) - 0.5f;
  const int x0 = int(std::floor(tx)), y0 = int(std::floor(ty));
  const float fx = tx - float(x0), fy = ty - float(y0);
  auto lit = [&](int x, int y) -> float {
    x = std::clamp(x, 0, r - 1);
    y = std::clamp(y, 0, r - 1);
    // Larger 1/w is nearer: lit unless something nearer the source was drawn here.
    return face.inv_w[std::size_t(y) * r + x] <= receiver * (1 + 1e-5f) ? 1.0f : 0.0f;
  };
  return (lit(x0, y0) * (1 - fx) + lit(x0 + 1, y0) * fx) * (1 - fy) +
         (lit(x0, y0 + 1) * (1 - fx) + lit(x0 + 1, y0 + 1) * fx) * fy;
}

float ShadowMaps::visibility(std::size_t index, Vec3 p, Vec3 ng) const {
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

}  // namespace radiant::raster
