#include "radiant/render/trace/aovs.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <string>

#include "radiant/math/frame.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/surface.h"
#include "radiant/scene/camera_rays.h"

namespace radiant::trace {
namespace {

constexpr std::string_view kNames[] = {"albedo", "normal", "depth", "position", "material"};

std::vector<std::string> channels_of(Aov aov) {
  switch (aov) {
    case Aov::kAlbedo: return {"albedo.R", "albedo.G", "albedo.B"};
    case Aov::kNormal: return {"normal.X", "normal.Y", "normal.Z"};
    case Aov::kDepth: return {"depth.Z"};
    case Aov::kPosition: return {"position.X", "position.Y", "position.Z"};
    case Aov::kMaterial: return {"material.id"};
  }
  return {};
}

}  // namespace

std::optional<Aov> aov_named(std::string_view name) {
  for (int i = 0; i < 5; ++i)
    if (kNames[i] == name) return Aov(i);
  return std::nullopt;
}

std::string_view aov_name(Aov aov) { return kNames[int(aov)]; }

std::vector<ExtraChannel> render_aovs(const Scene& scene, int width, int height, std::span<const Aov> asked, int threads) {
  std::vector<Aov> aovs;
  for (const Aov a : asked)
    if (std::find(aovs.begin(), aovs.end(), a) == aovs.end()) aovs.push_back(a);
  std::vector<ExtraChannel> out;
  std::vector<int> first(aovs.size());  // each AOV's first channel in `out`
  for (std::size_t i = 0; i < aovs.size(); ++i) {
    first[i] = int(out.size());
    for (std::string& name : channels_of(aovs[i])) out.push_back({std::move(name), std::vector<float>(std::size_t(width) * height, 0.0f)});
  }
  if (out.empty()) return out;
  const EmbreeScene accel(scene);
  const CameraRays rays(scene.camera, width, height);
  const Vec3 forward = normalize(scene.camera.world_to_camera().inverse().vector({0, 0, -1}));
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(0, height, [&](int y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
        const Ray ray = rays.ray(float(x) + 0.5f, float(y) + 0.5f);
        const std::optional<Hit> hit = accel.intersect(ray);
        if (!hit) {
          for (std::size_t a = 0; a < aovs.size(); ++a)
            if (aovs[a] == Aov::kMaterial) out[first[a]].values[i] = -1;
          continue;
        }
        const SurfaceHit s = surface_at(scene, *hit, 0, ray.direction);
        const Vec3 ns = dot(s.geometric_normal, ray.direction) > 0 ? -s.shading_normal : s.shading_normal;  // the seen side
        for (std::size_t a = 0; a < aovs.size(); ++a) {
          auto set = [&](std::initializer_list<float> values) {
            int k = first[a];
            for (const float v : values) out[k++].values[i] = v;
          };
          switch (aovs[a]) {
            case Aov::kAlbedo: {
              const Rgb rho = albedo(s.bsdf, Frame::from_normal(ns).to_local(-ray.direction));
              set({rho.r, rho.g, rho.b});
              break;
            }
            case Aov::kNormal: set({ns.x, ns.y, ns.z}); break;
            case Aov::kPosition: set({s.position.x, s.position.y, s.position.z}); break;
            case Aov::kDepth: set({dot(s.position - scene.camera.position, forward)}); break;
            // The face's own material (a composite's, not the part this hit happened to pick).
            case Aov::kMaterial: set({float(scene.meshes[hit->mesh].face_material[hit->face])}); break;
          }
        }
      }
    });
  });
  return out;
}

}  // namespace radiant::trace
