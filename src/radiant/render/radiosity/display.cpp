#include "radiant/render/radiosity/display.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "radiant/image/downsample.h"
#include "radiant/math/rng.h"
#include "radiant/render/raster/fragment_mask.h"
#include "radiant/render/raster/raster_view.h"
#include "radiant/scene/camera_rays.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/light/light_queries.h"
#include "radiant/render/trace/shading_frame.h"

namespace radiant::radiosity {
namespace {

Film rasterize_elements(const Elements& el, const std::vector<Rgb>& radiosity, DisplayMode mode, int width, int height) {
  const auto& meshes = el.scene.meshes;
  const raster::RasterView view = raster::raster_view(el.scene.camera, meshes, width, height);
  const Mat4& vp = view.view_projection;
  std::vector<std::vector<Vec4>> clip(meshes.size());
  std::vector<raster::ClipSpaceMesh> clip_meshes(meshes.size());
  const std::vector<raster::FragmentMask> masks = raster::fragment_masks(el.scene);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    clip[m].resize(meshes[m].positions.size());
    tbb::parallel_for(std::size_t(0), clip[m].size(), [&](std::size_t v) {
      const Vec3 p = meshes[m].positions[v];
      clip[m][v] = vp * Vec4(p.x, p.y, p.z, 1);
    });
    clip_meshes[m] = {clip[m], meshes[m].triangles, el.first_element[m], raster::mask_of(masks, m)};
  }
  const raster::VisibilityBuffer vis =
      raster::rasterize(clip_meshes, width, height, view.options);
  std::vector<std::vector<Rgb>> vertex;
  if (mode == DisplayMode::kGouraud) vertex = vertex_average(el, radiosity);
  Film film(width, height);
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = vis.index(x, y);
      const std::uint32_t id = vis.primitive[i];
      if (id == raster::kNoPrimitive) continue;
      Rgb b = radiosity[id];
      if (mode == DisplayMode::kGouraud) {
        const Element& e = el.elements[id];
        const auto& tri = meshes[e.mesh].triangles[e.face];
        const Vec2 w = vis.weights[i];
        const auto& v = vertex[e.mesh];
        b = v[tri[0]] * (1 - w.x - w.y) + v[tri[1]] * w.x + v[tri[2]] * w.y;
      }
      film.at(x, y) = b * kInvPi;
    }
  });
  return film;
}

class Gatherer {
 public:
  Gatherer(const Elements& el, const std::vector<Rgb>& radiosity, const DisplayOptions& options)
      : scene_(el.scene), accel_(el.scene), options_(options) {
    std::vector<Rgb> reflected(radiosity.size());
    for (std::size_t i = 0; i < reflected.size(); ++i) {
      const Rgb r = radiosity[i] - el.elements[i].exitance;
      reflected[i] = Rgb(std::max(0.0f, r.r), std::max(0.0f, r.g), std::max(0.0f, r.b)) * kInvPi;
    }
    reflected_ = vertex_average(el, reflected);
  }

  Rgb radiance(Ray ray, Rng& rng) const {
    Rgb total(0), throughput(1);
    for (int depth = 0; depth <= options_.max_depth; ++depth) {
      const auto h = accel_.intersect(ray);
      if (!h) {
        for (const auto& light : scene_.lights) total += throughput * escaped_radiance(light, ray.direction);
        break;
      }
      const trace::SurfaceHit hit = trace::surface_at(scene_, *h, 0, ray.direction);
      const Vec3 wo = -ray.direction;
      if (hit.area_light >= 0)
        total += throughput * std::get<AreaLight>(scene_.lights[hit.area_light]).emitted(hit.geometric_normal, wo, hit.uv);
      const trace::ShadingFrame sf = trace::shading_frame(hit, wo);
      if (!sf.reflects) break;
      const Bsdf& bsdf = hit.bsdf;
      if (is_delta(bsdf)) {  // follow mirrors and glass
        const BsdfSample bs = sample(bsdf, sf.wo, rng.next_float(), rng.next_vec2());
        if (!bs.valid() || bs.value.is_black()) break;
        throughput = throughput * bs.value;
        const Vec3 wi = sf.frame.to_world(bs.wi);
        ray = trace::spawn_ray(hit.position, sf.geometric_normal, wi);
        continue;
      }
      total += throughput * (direct(hit, sf, bsdf, rng) + gather(hit, sf, bsdf, rng));
      break;
    }
    return total;
  }

 private:
  Rgb direct(const trace::SurfaceHit& hit, const trace::ShadingFrame& sf, const Bsdf& bsdf, Rng& rng) const {
    Rgb sum(0);
    for (const auto& light : scene_.lights) {
      const LightSample ls = sample_light(light, hit.position, sf.frame.n, rng.next_vec2());
      if (!ls.valid() || ls.value.is_black()) continue;
      const Vec3 wi = sf.frame.to_local(ls.wi);
      const Rgb f = eval(bsdf, sf.wo, wi);
      if (f.is_black()) continue;
      if (accel_.occluded(trace::spawn_shadow_ray(hit.position, sf.geometric_normal, ls.wi, ls.distance))) continue;
      sum += f * ls.value * (std::abs(wi.z) / ls.pdf);
    }
    return sum;
  }

  // Reflected radiance leaving the hit point towards -direction, from the solution.
  Rgb lookup(const trace::Hit& h, Vec3 direction, bool with_emission) const {
    const TriangleMesh& mesh = scene_.meshes[h.mesh];
    const Vec3 ng = mesh.face_normal(h.face);
    if (dot(ng, direction) >= 0) return Rgb(0);  // the back of a one-sided element
    const auto& tri = mesh.triangles[h.face];
    const auto& v = reflected_[h.mesh];
    Rgb l = v[tri[0]] * (1 - h.u - h.v) + v[tri[1]] * h.u + v[tri[2]] * h.v;
    if (with_emission && mesh.area_light >= 0)
      l += std::get<AreaLight>(scene_.lights[mesh.area_light]).emitted(normalize(ng), -direction, uv_at(mesh, h.face, h.u, h.v));
    return l;
  }

  Rgb gather(const trace::SurfaceHit& hit, const trace::ShadingFrame& sf, const Bsdf& bsdf, Rng& rng) const {
    const int n = std::max(1, options_.gather_rays);
    Rgb sum(0);
    for (int k = 0; k < n; ++k) {
      const Vec2 u{(float(k) + rng.next_float()) / float(n), rng.next_float()};
      const BsdfSample bs = sample(bsdf, sf.wo, rng.next_float(), u);
      if (!bs.valid() || bs.value.is_black()) continue;
      const Vec3 wi = sf.frame.to_world(bs.wi);
      const auto h = accel_.intersect(trace::spawn_ray(hit.position, sf.geometric_normal, wi));
      if (!h) continue;  // lights at infinity are in the direct term
      // Emission is the direct term's, except along delta lobes, which light sampling misses.
      sum += bs.value * lookup(*h, wi, bs.is_delta());
    }
    return sum / float(n);
  }

  const Scene& scene_;
  trace::EmbreeScene accel_;
  DisplayOptions options_;
  std::vector<std::vector<Rgb>> reflected_;
};

}  // namespace

Film render_elements(const Elements& elements, const std::vector<Rgb>& radiosity, DisplayMode mode,
                     const DisplayOptions& options) {
  if (radiosity.size() != elements.size())
    throw std::invalid_argument("radiosity display: " + std::to_string(radiosity.size()) + " values for " +
                                std::to_string(elements.size()) + " elements");
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  return arena.execute([&] {
    const int s = std::max(1, options.supersample);
    Film fine = rasterize_elements(elements, radiosity, mode, options.width * s, options.height * s);
    return s == 1 ? fine : box_downsample(fine, s);
  });
}

Film render_gather(const Elements& elements, const std::vector<Rgb>& radiosity, const DisplayOptions& options) {
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  return arena.execute([&] {
    const Gatherer gatherer(elements, radiosity, options);
    const CameraRays rays(elements.scene.camera, options.width, options.height);
    Film film(options.width, options.height);
    const int spp = std::max(1, options.spp);
    tbb::parallel_for(0, options.height, [&](int y) {
      for (int x = 0; x < options.width; ++x) {
        Rng rng(mix_bits(options.seed ^ (std::uint64_t(y) * std::uint64_t(options.width) + std::uint64_t(x))));
        Rgb sum(0);
        for (int s = 0; s < spp; ++s) {
          const Vec2 j = rng.next_vec2();
          const Ray ray = rays.has_lens() ? rays.ray(float(x) + j.x, float(y) + j.y, rng.next_vec2()) : rays.ray(float(x) + j.x, float(y) + j.y);
          const Rgb l = gatherer.radiance(ray, rng);
          if (l.is_finite()) sum += l;
        }
        film.at(x, y) = sum / float(spp);
      }
    });
    return film;
  });
}

}  // namespace radiant::radiosity
