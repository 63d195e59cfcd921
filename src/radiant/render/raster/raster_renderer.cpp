#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/raster/raster_context.h"
#include "radiant/render/raster/closed_mesh.h"

#include "radiant/material/material_choice.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "radiant/image/downsample.h"
#include "radiant/geometry/surface_uv.h"
#include "radiant/light/light_queries.h"
#include "radiant/material/surface_detail.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/render/raster/fragment_mask.h"
#include "radiant/render/raster/point_light_batch.h"
#include "radiant/render/raster/raster_view.h"
#include "radiant/render/raster/rasterize.h"
#include "radiant/render/raster/seen_elements.h"
#include "radiant/render/raster/shade.h"
#include "radiant/render/raster/shadow_maps.h"
#include "radiant/scene/camera_rays.h"

namespace radiant::raster {
namespace {

bool has_uniform_material(const TriangleMesh& m) {
  return std::all_of(m.face_material.begin(), m.face_material.end(),
                     [&](std::uint32_t i) { return i == m.face_material.front(); });
}

// Pre-shaded colours: per face (flat), or per vertex / per face corner (Gouraud); only those
// the frame shows are lit (SeenElements), the others keep whatever they held.
struct PreShaded {
  std::vector<Rgb> colors;
  bool per_corner = false;
};

}  // namespace

// What a frame allocates, kept for the next one (raster_context.h).
struct RasterContext::Storage {
  // Which meshes bound volumes from outside (closed_mesh.h), learnt on a context's second
  // frame (a single render would spend more finding out than culling saves), per mesh storage
  // (RasterContext::forget_meshes() after changing a mesh in place).
  struct Closure {
    const Vec3* positions = nullptr;
    const std::array<std::uint32_t, 3>* triangles = nullptr;
    std::size_t vertex_count = 0, triangle_count = 0;
    bool closed = false;
  };
  std::vector<Closure> closure;
  int frames = 0;
  std::vector<std::vector<Vec4>> clip_vertices;
  std::vector<PreShaded> pre_shaded;
  SeenElements seen;
  RasterizeScratch scratch;
  // The shadow maps, drawn again only when what they depend on changes (ShadowMaps::Key).
  std::unique_ptr<ShadowMaps> shadows;
  ShadowMaps::Key shadow_key;
  Film film, fine;  // fine: the supersampled frame before its downsampling
};

namespace {

class Renderer {
 public:
  Renderer(const Scene& scene, const RasterOptions& options, RasterContext::Storage& storage)
      : scene_(scene), options_(options), storage_(storage), clip_vertices_(storage.clip_vertices), pre_shaded_(storage.pre_shaded), lights_(delta_lights_of(scene.lights, options.light_samples)), eye_(scene.camera.position),
        backward_(normalize(scene.camera.position - scene.camera.look_at)) {
    for (const Light& l : scene.lights)
      if (is_infinite_light(l)) infinite_lights_.push_back(&l);
    points_ = PointLightBatch::of(lights_);
    if (!options.shadows || lights_.size() == 0) return;
    ShadowMaps::Key key = ShadowMaps::key_of(scene, lights_, options.shadow_map_resolution);
    if (!storage.shadows || !(key == storage.shadow_key)) {
      storage.shadows.reset();  // before the new maps are drawn: never two sets at once
      storage.shadows = std::make_unique<ShadowMaps>(scene, lights_, options.shadow_map_resolution);
      storage.shadow_key = std::move(key);
    }
    shadows_ = storage.shadows.get();
  }

  // Draws the frame into `film`: the options' size when `multisample` is 1, or that size
  // divided by `multisample`, each pixel resolved from multisample^2 samples
  // (RasterOptions::sample_shading = false).
  void run(Film& film, int multisample = 1) {
    const auto& meshes = scene_.meshes;
    const RasterView view = raster_view(scene_.camera, meshes, options_.width, options_.height);
    const Mat4& view_projection = view.view_projection;
    clip_vertices_.resize(meshes.size());
    first_ids_.resize(meshes.size());
    std::vector<ClipSpaceMesh> clip_meshes(meshes.size());
    std::uint32_t next_id = 0;
    const std::vector<FragmentMask> masks = fragment_masks(scene_);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const auto& positions = meshes[m].positions;
      auto& clip = clip_vertices_[m];
      clip.resize(positions.size());
      tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
        const Vec3 p = positions[v];
        clip[v] = view_projection * Vec4(p.x, p.y, p.z, 1);
      });
      first_ids_[m] = next_id;
      clip_meshes[m] = {clip, meshes[m].triangles, next_id, mask_of(masks, m), may_cull(m, mask_of(masks, m) != nullptr)};
      next_id += static_cast<std::uint32_t>(meshes[m].triangle_count());
    }
    const VisibilityBuffer& vis = rasterize(clip_meshes, options_.width, options_.height, view.options, storage_.scratch);
    if (options_.shading != ShadingMode::kPhong) {
      // Pre-shaded composites take their textured weights at the texture's mean.
      if (std::any_of(scene_.materials.begin(), scene_.materials.end(), [](const Material& x) { return x.composite(); }))
        for (const Texture& t : scene_.textures) mean_textures_.push_back(ConstantTexture{texture_mean(t)});
      find_seen_elements(vis, meshes, first_ids_, storage_.seen);
      pre_shade(storage_.seen);
    }
    const CameraRays rays(scene_.camera, options_.width, options_.height);
    if (multisample > 1) return resolve_multisampled(vis, rays, multisample, film);
    if (film.width() != options_.width || film.height() != options_.height) film = Film(options_.width, options_.height);
    tbb::parallel_for(0, options_.height, [&](int y) {
      for (int x = 0; x < options_.width; ++x) {
        const std::size_t i = vis.index(x, y);
        if (vis.primitive[i] != kNoPrimitive)
          film.at(x, y) = resolve(vis.primitive[i], vis.weights[i], rays.ray(float(x) + 0.5f, float(y) + 0.5f));
        else if (!infinite_lights_.empty())
          film.at(x, y) = background(rays.ray(float(x) + 0.5f, float(y) + 0.5f).direction);
        else
          film.at(x, y) = Rgb(0);
      }
    });
  }

 private:
  // One shade per pixel and triangle: at the mean position of the pixel's samples that see it
  // (inside the triangle, which is convex on screen), weighted by their share of the pixel.
  // The background is taken per sample. Textures are filtered over the whole pixel.
  void resolve_multisampled(const VisibilityBuffer& vis, const CameraRays& rays, int s, Film& film) {
    const int width = options_.width / s, height = options_.height / s;
    if (film.width() != width || film.height() != height) film = Film(width, height);
    footprint_scale_ = float(s);
    tbb::parallel_for(0, height, [&](int y) {
      constexpr int kMaxSamples = 64;  // supersample <= 8
      std::uint32_t ids[kMaxSamples];
      float sx[kMaxSamples], sy[kMaxSamples];
      Vec2 weights[kMaxSamples];
      int counts[kMaxSamples];
      for (int x = 0; x < width; ++x) {
        int groups = 0;
        Rgb sum(0);
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) {
            const int fx = x * s + i, fy = y * s + j;
            const std::size_t k = vis.index(fx, fy);
            const std::uint32_t id = vis.primitive[k];
            const float px = float(fx) + 0.5f, py = float(fy) + 0.5f;
            if (id == kNoPrimitive) {
              if (!infinite_lights_.empty()) sum += background(rays.ray(px, py).direction);
              continue;
            }
            int g = 0;
            while (g < groups && ids[g] != id) ++g;
            if (g == groups) {
              ids[g] = id, sx[g] = sy[g] = 0, weights[g] = {0, 0}, counts[g] = 0;
              ++groups;
            }
            sx[g] += px, sy[g] += py, weights[g] = weights[g] + vis.weights[k], ++counts[g];
          }
        for (int g = 0; g < groups; ++g) {
          const float n = float(counts[g]);
          sum += resolve(ids[g], weights[g] * (1 / n), rays.ray(sx[g] / n, sy[g] / n)) * n;
        }
        film.at(x, y) = sum / float(s * s);
      }
    });
  }

  const Material& material_of(const TriangleMesh& mesh, std::size_t face) const {
    return scene_.materials[mesh.face_material[face]];
  }

  // Whether mesh m's back faces may be skipped: a context's later frames, a perspective eye
  // outside the mesh's bounds, no opacity mask, and a mesh that bounds volumes from outside.
  bool may_cull(std::size_t m, bool masked) {
    if (storage_.frames == 0 || masked || scene_.camera.orthographic()) return false;
    const TriangleMesh& mesh = scene_.meshes[m];
    if (storage_.closure.size() < scene_.meshes.size()) storage_.closure.resize(scene_.meshes.size());
    auto& c = storage_.closure[m];
    if (c.positions != mesh.positions.data() || c.triangles != mesh.triangles.data() ||
        c.vertex_count != mesh.positions.size() || c.triangle_count != mesh.triangles.size())
      c = {mesh.positions.data(), mesh.triangles.data(), mesh.positions.size(), mesh.triangles.size(),
           bounds_volumes_from_outside(mesh)};
    if (!c.closed) return false;
    Vec3 lo = mesh.positions.front(), hi = lo;
    for (const Vec3& p : mesh.positions) lo = min(lo, p), hi = max(hi, p);
    const Vec3 eye = scene_.camera.position;
    // The near plane must not cut into the mesh either: its corners lie this far from the eye.
    const float t = std::tan(scene_.camera.vfov / 2), aspect = float(options_.width) / float(std::max(1, options_.height));
    const float margin = scene_.camera.near * std::sqrt(1 + t * t * (1 + aspect * aspect)) * 1.01f;
    return eye.x < lo.x - margin || eye.y < lo.y - margin || eye.z < lo.z - margin || eye.x > hi.x + margin ||
           eye.y > hi.y + margin || eye.z > hi.z + margin;
  }

  // Textured materials are pre-shaded (flat and Gouraud) with a white main colour, and the
  // texture then modulates each pixel, as fixed-function pipelines do (GL_MODULATE): exact for
  // diffuse models, and a classic approximation for the specular part of the others.
  // A composite: its parts with the weights at their mean (textured weights), seen from the
  // side the viewer is on.
  Rgb shade_at(const Material& material, Vec3 p, Vec3 ns, Vec3 ng, Vec3 tangent = {0, 0, 0}) const {
    if (!material.composite()) return shade_with(colour_set(material, Rgb(1)), material.two_sided, p, ns, ng, tangent);
    Rgb sum(0);
    const bool behind = dot(ng, toward_viewer(p)) < 0;
    for_each_part(scene_.materials, mean_textures_, material, behind, {0.5f, 0.5f}, UvFootprint{},
                  [&](const Material& part, float weight) { sum += shade_with(part.bsdf, part.two_sided, p, ns, ng, tangent) * weight; });
    return sum;
  }
  Rgb shade_with(const Bsdf& bsdf, bool two_sided, Vec3 p, Vec3 ns, Vec3 ng, Vec3 tangent = {0, 0, 0}) const {
    return shade(bsdf, two_sided, {p, ns, ng, tangent}, toward_viewer(p), lights_, options_.ambient, shadows_, &points_);
  }
  // The face's dpdu where its material is anisotropic (zero otherwise: any frame will do).
  Vec3 tangent_of(const TriangleMesh& mesh, std::size_t face) const {
    return is_anisotropic(material_of(mesh, face).bsdf) ? uv_tangents(mesh, std::uint32_t(face)).dpdu : Vec3(0, 0, 0);
  }
  // Per-vertex tangents for Gouraud shading: the sum of the adjacent faces' unit dpdu.
  std::vector<Vec3> vertex_tangents(const TriangleMesh& mesh) const {
    std::vector<Vec3> t(mesh.positions.size(), Vec3(0, 0, 0));
    for (std::size_t f = 0; f < mesh.triangle_count(); ++f) {
      const Vec3 d = tangent_of(mesh, f);
      if (d == Vec3(0, 0, 0)) continue;
      for (const std::uint32_t v : mesh.triangles[f]) t[v] += normalize(d);
    }
    return t;
  }
  // The material's BSDF, with `texel` as its main colour if a texture or the vertex colours
  // give that colour.
  static Bsdf colour_set(const Material& material, Rgb texel) {
    Bsdf bsdf = material.bsdf;
    if (material.maps.reflectance >= 0 || material.maps.vertex_colors) set_reflectance(bsdf, texel);
    return bsdf;
  }

  // The footprint of one pixel at p, in world units: the camera's ray cone.
  float pixel_width_at(Vec3 p) const {
    const Camera& c = scene_.camera;
    if (c.orthographic()) return footprint_scale_ * c.ortho_height / float(options_.height);
    return footprint_scale_ * 2 * std::tan(c.vfov / 2) / float(options_.height) * length(p - eye_);
  }

  // Lights the faces (flat) or vertices (Gouraud) that the frame shows.
  void pre_shade(const SeenElements& seen) {
    pre_shaded_.resize(scene_.meshes.size());
    for (std::size_t m = 0; m < scene_.meshes.size(); ++m) {
      const TriangleMesh& mesh = scene_.meshes[m];
      PreShaded& out = pre_shaded_[m];
      out.per_corner = false;
      if (options_.shading == ShadingMode::kFlat) {
        out.colors.resize(mesh.triangle_count());
        tbb::parallel_for(std::size_t(0), mesh.triangle_count(), [&](std::size_t f) {
          if (!seen.faces[m][f]) return;
          const Vec3 c = (mesh.vertex(f, 0) + mesh.vertex(f, 1) + mesh.vertex(f, 2)) / 3;
          const Vec3 n = normalize(mesh.face_normal(f));
          out.colors[f] = shade_at(material_of(mesh, f), c, n, n, tangent_of(mesh, f));
        });
      } else if (has_uniform_material(mesh)) {
        out.colors.resize(mesh.positions.size());
        const Material& material = mesh.triangles.empty() ? scene_.materials.front() : material_of(mesh, 0);
        const std::vector<Vec3> tangents = is_anisotropic(material.bsdf) ? vertex_tangents(mesh) : std::vector<Vec3>();
        tbb::parallel_for(std::size_t(0), mesh.positions.size(), [&](std::size_t v) {
          if (!seen.vertices[m][v]) return;
          out.colors[v] = shade_at(material, mesh.positions[v], mesh.normals[v], mesh.normals[v],
                                   tangents.empty() ? Vec3(0, 0, 0) : tangents[v]);
        });
      } else {
        out.per_corner = true;
        out.colors.resize(3 * mesh.triangle_count());
        tbb::parallel_for(std::size_t(0), mesh.triangle_count(), [&](std::size_t f) {
          if (!seen.faces[m][f]) return;
          for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = mesh.triangles[f][c];
            out.colors[3 * f + c] = shade_at(material_of(mesh, f), mesh.positions[v], mesh.normals[v], mesh.normals[v], tangent_of(mesh, f));
          }
        });
      }
    }
  }

  // Rasterization found which triangle the pixel sees; where on it is recomputed exactly by
  // meeting the pixel's ray with the triangle (Moller-Trumbore), as the ray tracer does. The
  // weights the rasterizer interpolated carry the error of the 1/256-pixel vertex snap; these
  // do not, so the two renderers shade the very same points.
  static Vec2 exact_weights(const Ray& ray, Vec3 p0, Vec3 p1, Vec3 p2, Vec2 fallback) {
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 pvec = cross(ray.direction, e2);
    const float det = dot(e1, pvec);
    if (std::abs(det) < 1e-20f) return fallback;  // seen edge-on
    const float inv = 1 / det;
    const Vec3 tvec = ray.origin - p0;
    const Vec3 qvec = cross(tvec, e1);
    return {dot(tvec, pvec) * inv, dot(ray.direction, qvec) * inv};
  }

  Rgb resolve(std::uint32_t id, Vec2 raster_weights, const Ray& ray) const {
    const std::size_t m = std::size_t(std::upper_bound(first_ids_.begin(), first_ids_.end(), id) - first_ids_.begin()) - 1;
    const TriangleMesh& mesh = scene_.meshes[m];
    const std::size_t face = id - first_ids_[m];
    const auto& tri = mesh.triangles[face];
    const Vec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
    const Vec2 w12 = exact_weights(ray, p0, p1, p2, raster_weights);
    const float w[3] = {1 - w12.x - w12.y, w12.x, w12.y};
    const Vec3 p = p0 * w[0] + p1 * w[1] + p2 * w[2];
    const Vec3 ng = normalize(mesh.face_normal(face));

    Rgb radiance(0);
    if (mesh.area_light >= 0)
      radiance = std::get<AreaLight>(scene_.lights[mesh.area_light]).emitted(ng, toward_viewer(p), uv_at(mesh, std::uint32_t(face), w[1], w[2]));
    const Material& material = material_of(mesh, face);
    if (!material.composite()) return radiance + shade_part(material, m, face, w, p, ng, ray, false);
    // A composite: its parts' radiances, weighted (Flat and Gouraud pre-shaded the weighted
    // sum already, which their parts' main-colour textures do not modulate).
    if (options_.shading != ShadingMode::kPhong) return radiance + shade_part(material, m, face, w, p, ng, ray, true);
    const bool behind = dot(ng, toward_viewer(p)) < 0;
    for_each_part(scene_.materials, scene_.textures, material, behind, uv_at(mesh, std::uint32_t(face), w[1], w[2]), UvFootprint{},
                  [&](const Material& part, float weight) { radiance += shade_part(part, m, face, w, p, ng, ray, true) * weight; });
    return radiance;
  }

  // The light a (non-composite) material reflects at point p of mesh m's face, whose
  // barycentrics are w. `in_composite`: the material is a part of the face's material.
  Rgb shade_part(const Material& material, std::size_t m, std::size_t face, const float w[3], Vec3 p, Vec3 ng, const Ray& ray,
                 bool in_composite) const {
    const TriangleMesh& mesh = scene_.meshes[m];
    const auto& tri = mesh.triangles[face];
    const Rgb radiance(0);
    const bool textured = is_textured(material), detailed = material.maps.any_detail();
    Vec2 uv{0, 0};
    UvFootprint footprint;
    if (textured || detailed) {
      uv = uv_at(mesh, std::uint32_t(face), w[1], w[2]);
      footprint = uv_footprint_at(mesh, std::uint32_t(face), pixel_width_at(p), ray.direction, ng);
    }
    // Flat and Gouraud shading lit the vertices or faces already: the main colour's texture
    // modulates them, and the other textures and maps, which need per-pixel shading, are
    // Phong shading's alone.
    Rgb colour(1);
    const bool coloured = material.maps.vertex_colors && !mesh.colors.empty();
    if (coloured) colour = color_at(mesh, std::uint32_t(face), w[1], w[2]);
    auto texel = [&] {
      if (in_composite) return Rgb(1);
      const Rgb t = material.maps.reflectance >= 0
                        ? eval_texture(scene_.textures[std::size_t(material.maps.reflectance)], uv, footprint)
                        : Rgb(1);
      if (coloured) return t * colour;
      // A material that takes vertex colours on a mesh without them: its own colour.
      return material.maps.vertex_colors && material.maps.reflectance < 0 ? reflectance_of(material.bsdf) : t;
    };
    switch (options_.shading) {
      case ShadingMode::kFlat:
        return radiance + pre_shaded_[m].colors[face] * texel();
      case ShadingMode::kGouraud: {
        const PreShaded& ps = pre_shaded_[m];
        Rgb lit(0);
        for (int c = 0; c < 3; ++c) lit += ps.colors[ps.per_corner ? 3 * face + c : tri[c]] * w[c];
        return radiance + lit * texel();
      }
      case ShadingMode::kPhong: {
        const Vec3 n = mesh.normals[tri[0]] * w[0] + mesh.normals[tri[1]] * w[1] + mesh.normals[tri[2]] * w[2];
        const float len = length(n);
        Vec3 ns = len > 0 ? n / len : ng;
        if (detailed) {
          ns = detail_normal(material, scene_.textures, uv, footprint, ns, uv_tangents(mesh, std::uint32_t(face)));
          ns = keep_reflection_above(ns, ng, toward_viewer(p));
        }
        const Bsdf bsdf = textured ? bsdf_at(material, scene_.textures, uv, footprint, coloured ? &colour : nullptr) : material.bsdf;
        return radiance + shade_with(bsdf, material.two_sided, p, ns, ng, tangent_of(mesh, face));
      }
    }
    return radiance;
  }

  // What a camera ray that misses every surface sees: the sky or environment, if any.
  Rgb background(Vec3 direction) const {
    Rgb sum(0);
    for (const Light* l : infinite_lights_) sum += escaped_radiance(*l, direction);
    return sum;
  }

  const Scene& scene_;
  RasterOptions options_;
  RasterContext::Storage& storage_;
  std::vector<std::vector<Vec4>>& clip_vertices_;
  std::vector<PreShaded>& pre_shaded_;
  DeltaLights lights_;
  const ShadowMaps* shadows_ = nullptr;  // the storage's
  PointLightBatch points_;                // lights_ as arrays, if they are all point sources
  std::vector<const Light*> infinite_lights_;
  Vec3 eye_;
  float footprint_scale_ = 1;  // the shaded pixel's width in the rasterized grid's pixels
  Vec3 backward_;  // toward the viewer everywhere in an orthographic view

  Vec3 toward_viewer(Vec3 p) const { return scene_.camera.orthographic() ? backward_ : normalize(eye_ - p); }
  std::vector<std::uint32_t> first_ids_;
  std::vector<Texture> mean_textures_;  // each texture's mean, for pre-shaded composites
};

}  // namespace

RasterOptions options_from(const RenderSettings& s) {
  RasterOptions o;
  o.width = s.width;
  o.height = s.height;
  o.shading = s.shading;
  o.ambient = s.ambient;
  return o;
}

RasterContext::RasterContext() : storage_(std::make_unique<Storage>()) {}
RasterContext::~RasterContext() = default;

const Film& RasterContext::render(const Scene& scene, const RasterOptions& options) {
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    const int s = std::max(1, options.supersample);
    if (s == 1) {
      Renderer(scene, options, *storage_).run(storage_->film);
    } else {
      RasterOptions fine = options;
      fine.width *= s;
      fine.height *= s;
      if (options.sample_shading || s > 8) {  // the multisampled resolve groups at most 8 x 8 samples
        Renderer(scene, fine, *storage_).run(storage_->fine);
        storage_->film = box_downsample(storage_->fine, s);
      } else {
        Renderer(scene, fine, *storage_).run(storage_->film, s);
      }
    }
    ++storage_->frames;
  });
  return storage_->film;
}

void RasterContext::forget_meshes() {
  storage_->closure.clear();
  storage_->shadows.reset();
}

Film RasterContext::take() {
  Film out = std::move(storage_->film);
  storage_->film = Film();  // a moved-from film may keep its size with no pixels
  return out;
}

Film render(const Scene& scene, const RasterOptions& options) {
  RasterContext context;
  context.render(scene, options);
  return context.take();
}

}  // namespace radiant::raster
