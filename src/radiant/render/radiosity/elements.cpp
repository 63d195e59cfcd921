#include "radiant/render/radiosity/elements.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "radiant/light/light.h"
#include "radiant/material/material_choice.h"
#include "radiant/material/textured_bsdf.h"

namespace radiant::radiosity {
namespace {

float longest_edge(const TriangleMesh& m) {
  float longest = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, length(m.vertex(f, (k + 1) % 3) - m.vertex(f, k)));
  return longest;
}

constexpr int kMaxSplits = 4096;

int splits_for(const TriangleMesh& m, float size, bool power_of_two) {
  const float n = std::ceil(longest_edge(m) / size);
  // Clamped as a float: 556 / 1e-9 does not fit an int (converting it was undefined, and made
  // a tiny element size mean no subdivision at all).
  if (!(n >= 1)) return 1;
  const int splits = n >= float(kMaxSplits) ? kMaxSplits : int(n);
  if (!power_of_two) return splits;
  int p = 1;  // kMaxSplits is a power of two
  while (p < splits) p *= 2;
  return p;
}

// Builds the n x n subdivision of every triangle of `src`, sharing the vertices of shared edges.
class Subdivider {
 public:
  Subdivider(const TriangleMesh& src, int n) : src_(src), n_(n) {}

  TriangleMesh run(std::vector<std::uint32_t>& source_face) {
    out_.name = src_.name;
    out_.area_light = src_.area_light;
    out_.positions = src_.positions;  // the corners keep their indices
    out_.normals = src_.normals;
    out_.uvs = src_.uvs;
    out_.colors = src_.colors;
    const int n = n_;
    std::vector<std::uint32_t> lattice;
    for (std::size_t f = 0; f < src_.triangle_count(); ++f) {
      const auto& tri = src_.triangles[f];
      lattice.assign(std::size_t(n + 1) * (n + 1), 0);
      auto at = [&](int i, int j) -> std::uint32_t& { return lattice[std::size_t(j) * (n + 1) + i]; };
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i + j <= n; ++i) at(i, j) = vertex(tri, i, j);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + j < n; ++i) {
          add(at(i, j), at(i + 1, j), at(i, j + 1), f, source_face);
          if (i + j < n - 1) add(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), f, source_face);
        }
    }
    return std::move(out_);
  }

 private:
  void add(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::size_t f, std::vector<std::uint32_t>& source_face) {
    out_.triangles.push_back({a, b, c});
    out_.face_material.push_back(src_.face_material[f]);
    source_face.push_back(std::uint32_t(f));
  }

  std::uint32_t new_vertex(const std::array<std::uint32_t, 3>& v, const std::array<float, 3>& w) {
    Vec3 p, nrm;
    Vec2 uv;
    Rgb colour(0);
    for (int k = 0; k < 3; ++k) {
      p += src_.positions[v[k]] * w[k];
      if (!src_.normals.empty()) nrm += src_.normals[v[k]] * w[k];
      if (!src_.uvs.empty()) uv = uv + src_.uvs[v[k]] * w[k];
      if (!src_.colors.empty()) colour += src_.colors[v[k]] * w[k];
    }
    out_.positions.push_back(p);
    if (!src_.normals.empty()) {
      const float len = length(nrm);
      out_.normals.push_back(len > 0 ? nrm / len : src_.normals[v[0]]);
    }
    if (!src_.uvs.empty()) out_.uvs.push_back(uv);
    if (!src_.colors.empty()) out_.colors.push_back(colour);
    return std::uint32_t(out_.positions.size() - 1);
  }

  // Vertex k of n along the edge u-v: computed from the lower index towards the higher one, so
  // the two triangles that share the edge make the same vertex once.
  std::uint32_t edge_vertex(std::uint32_t u, std::uint32_t v, int k) {
    if (u > v) {
      std::swap(u, v);
      k = n_ - k;
    }
    const std::uint64_t key = (std::uint64_t(u) << 32) | v;
    auto [it, inserted] = edges_.try_emplace(key, 0u);
    if (inserted) {
      it->second = std::uint32_t(out_.positions.size());
      for (int s = 1; s < n_; ++s) {
        const float t = float(s) / float(n_);
        new_vertex({u, v, v}, {1 - t, t, 0});
      }
    }
    return it->second + std::uint32_t(k - 1);
  }

  std::uint32_t vertex(const std::array<std::uint32_t, 3>& tri, int i, int j) {
    const int n = n_;
    if (i == 0 && j == 0) return tri[0];
    if (i == n) return tri[1];
    if (j == n) return tri[2];
    if (j == 0) return edge_vertex(tri[0], tri[1], i);
    if (i == 0) return edge_vertex(tri[0], tri[2], j);
    if (i + j == n) return edge_vertex(tri[1], tri[2], j);
    const float wb = float(i) / float(n), wc = float(j) / float(n);
    return new_vertex(tri, {1 - wb - wc, wb, wc});
  }

  const TriangleMesh& src_;
  int n_;
  TriangleMesh out_;
  std::unordered_map<std::uint64_t, std::uint32_t> edges_;
};

}  // namespace

void triangle_geometry(Vec3 p0, Vec3 p1, Vec3 p2, Vec3& centroid, Vec3& normal, float& area) {
  centroid = (p0 + p1 + p2) / 3;
  const Vec3 n = cross(p1 - p0, p2 - p0);
  // In double: the squares of a large triangle's cross product overflow a float (a ground
  // quad of 1e11 had infinite area and a zero normal, and nothing was lit).
  const float len = float(std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z));
  area = 0.5f * len;
  normal = len > 0 && std::isfinite(len) ? n / len : Vec3(0, 0, 1);
}

float Elements::total_area() const {
  double a = 0;
  for (const auto& e : elements) a += e.area;
  return float(a);
}

Patch element_patch(const Elements& elements, std::uint32_t id) {
  const Element& e = elements.elements[id];
  const TriangleMesh& m = elements.scene.meshes[e.mesh];
  Patch p;
  p.mesh = e.mesh;
  p.first = id;
  p.count = 1;
  p.corners = {m.vertex(e.face, 0), m.vertex(e.face, 1), m.vertex(e.face, 2)};
  p.centroid = e.centroid;
  p.normal = e.normal;
  p.area = e.area;
  return p;
}

Rgb diffuse_reflectance(const Material& material) { return albedo(material.bsdf, {0, 0, 1}); }

namespace {

// Where an element looks its textures up: at its centroid's uv, over its size in uv (the
// square root of its uv area), so that it sees a texture's mean over itself.
struct ElementLookup {
  Vec2 uv;
  UvFootprint footprint;
};
ElementLookup element_lookup(const TriangleMesh& mesh, std::size_t f) {
  const auto& tri = mesh.triangles[f];
  const Vec2 a = mesh.uvs[tri[0]], b = mesh.uvs[tri[1]], c = mesh.uvs[tri[2]];
  const float uv_area = 0.5f * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  return {{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3}, UvFootprint::isotropic(std::sqrt(uv_area))};
}

// The exitance pi L of element f; a textured emitter's is its texture's mean over the element
// (the whole texture's where the mesh has no uvs).
Rgb exitance_of(const Scene& scene, const TriangleMesh& mesh, std::size_t f) {
  if (mesh.area_light < 0) return Rgb(0);
  const auto* area = std::get_if<AreaLight>(&scene.lights[mesh.area_light]);
  if (!area) return Rgb(0);
  if (!area->texture) return area->radiance * kPi;
  if (mesh.uvs.empty()) return area->mean_radiance() * kPi;
  const ElementLookup at = element_lookup(mesh, f);
  return area->radiance * eval_texture(*area->texture, at.uv, at.footprint) * kPi;
}

// The reflectance of element f of the element mesh: a textured material's is its textures'
// mean over the element (the whole texture's mean where the mesh has no uvs). An element with
// an opacity mask reflects in proportion to its mean opacity: what its holes let through, the
// hemicubes see through.
Rgb part_reflectance(const Scene& source, const TriangleMesh& mesh, std::size_t f, const Material& material) {
  const TextureSlots& maps = material.maps;
  if (!is_textured(material) && maps.opacity < 0) return diffuse_reflectance(material);
  auto channel_mean = [](Rgb c) { return std::clamp((c.r + c.g + c.b) / 3, 0.0f, 1.0f); };
  Rgb colour;  // the vertex colours' mean over the element
  const bool coloured = maps.vertex_colors && !mesh.colors.empty();
  if (coloured) colour = color_at(mesh, std::uint32_t(f), 1.0f / 3, 1.0f / 3);
  if (mesh.uvs.empty()) {
    Bsdf bsdf = material.bsdf;
    const Rgb main = maps.reflectance >= 0 ? texture_mean(source.textures[std::size_t(maps.reflectance)]) : Rgb(1);
    if (maps.reflectance >= 0 || coloured) set_reflectance(bsdf, coloured ? main * colour : main);
    const float coverage = maps.opacity >= 0 ? channel_mean(texture_mean(source.textures[std::size_t(maps.opacity)])) : 1;
    return albedo(bsdf, {0, 0, 1}) * coverage;
  }
  const ElementLookup at = element_lookup(mesh, f);
  const float coverage =
      maps.opacity >= 0 ? channel_mean(eval_texture(source.textures[std::size_t(maps.opacity)], at.uv, at.footprint)) : 1;
  return albedo(bsdf_at(material, source.textures, at.uv, at.footprint, coloured ? &colour : nullptr), {0, 0, 1}) * coverage;
}

// A composite's parts weighted at the element's centre; elements are seen from the front.
Rgb element_reflectance(const Scene& source, const TriangleMesh& mesh, std::size_t f) {
  const Material& material = source.materials[mesh.face_material[f]];
  if (!material.composite()) return part_reflectance(source, mesh, f, material);
  Rgb sum(0);
  const Vec2 uv = mesh.uvs.empty() ? Vec2(0.5f, 0.5f) : element_lookup(mesh, f).uv;
  for_each_part(source.materials, source.textures, material, false, uv, UvFootprint{},
                [&](const Material& part, float weight) { sum += part_reflectance(source, mesh, f, part) * weight; });
  return sum;
}


// Rebuilds the derived meshes and the element list from the adaptive meshes (materials and
// lights are read from `source`, the scene or the derived scene: they are the same).
void build_elements(const Scene& source, Elements& out) {
  out.elements.clear();
  out.first_element.clear();
  for (std::size_t m = 0; m < out.adaptive.size(); ++m) {
    AdaptiveMesh::Triangulation t = out.adaptive[m].triangulate();
    out.first_element.push_back(std::uint32_t(out.elements.size()));
    for (std::size_t f = 0; f < t.mesh.triangle_count(); ++f) {
      Element e;
      e.mesh = std::uint32_t(m);
      e.face = std::uint32_t(f);
      e.patch = out.first_patch[m] + t.patch[f];
      e.leaf = t.leaf[f];
      e.source_face = out.patch_source_face[e.patch];
      triangle_geometry(t.mesh.vertex(f, 0), t.mesh.vertex(f, 1), t.mesh.vertex(f, 2), e.centroid, e.normal, e.area);
      e.reflectance = element_reflectance(source, t.mesh, f);
      e.exitance = exitance_of(source, t.mesh, f);
      out.elements.push_back(e);
    }
    out.scene.meshes[m] = std::move(t.mesh);
  }
  for (Patch& p : out.patches) p.count = 0;
  for (std::uint32_t id = 0; id < out.elements.size(); ++id) {
    Patch& p = out.patches[out.elements[id].patch];
    if (p.count++ == 0) p.first = id;
  }
}

}  // namespace

namespace {

// The element size make_elements uses, each mesh's splits, and the element count.
struct Meshing {
  float size = 0;
  std::vector<int> splits;
  std::size_t total = 0;
};

Meshing plan_meshing(const Scene& scene, const MeshingOptions& options) {
  Meshing plan;
  float size = options.element_size;
  if (!(size > 0)) size = 2 * bounds_of(scene.meshes).radius / 15;
  if (!(size > 0)) size = 1;
  std::vector<int> splits(scene.meshes.size());
  // The size grows until the elements fit the budget; it always can once every triangle is one
  // element, so a scene with more triangles than the budget is refused.
  std::size_t total = 0;
  for (;;) {
    total = 0;
    bool all_whole = true;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      splits[m] = splits_for(scene.meshes[m], size, options.power_of_two);
      total += scene.meshes[m].triangle_count() * std::size_t(splits[m]) * std::size_t(splits[m]);
      all_whole = all_whole && splits[m] == 1;
    }
    if (options.max_elements == 0 || total <= options.max_elements) break;
    if (all_whole)
      throw std::invalid_argument("the scene has " + std::to_string(total) + " triangles, more than the element budget (" +
                                  std::to_string(options.max_elements) + ", --max-elements)");
    size *= 1.25f;
  }
  return {size, std::move(splits), total};
}

}  // namespace

std::size_t planned_element_count(const Scene& scene, const MeshingOptions& options) {
  return plan_meshing(scene, options).total;
}

Elements make_elements(const Scene& scene, const MeshingOptions& options) {
  Elements out;
  const Meshing plan = plan_meshing(scene, options);
  const float size = plan.size;
  const std::vector<int>& splits = plan.splits;
  out.element_size = size;
  out.splits = splits;

  out.scene.source = scene.source;
  out.scene.materials = scene.materials;
  out.scene.textures = scene.textures;  // the images are shared, not copied
  out.scene.lights = scene.lights;
  out.scene.camera = scene.camera;
  out.scene.settings = scene.settings;
  out.scene.meshes.resize(scene.meshes.size());
  std::vector<std::uint32_t> source_face;  // per patch
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    std::vector<std::uint32_t> faces;
    const TriangleMesh patches = Subdivider(scene.meshes[m], splits[m]).run(faces);
    out.first_patch.push_back(std::uint32_t(out.patches.size()));
    for (std::size_t f = 0; f < patches.triangle_count(); ++f) {
      Patch p;
      p.mesh = std::uint32_t(m);
      p.corners = {patches.vertex(f, 0), patches.vertex(f, 1), patches.vertex(f, 2)};
      triangle_geometry(p.corners[0], p.corners[1], p.corners[2], p.centroid, p.normal, p.area);
      out.patches.push_back(p);
      source_face.push_back(faces[f]);
    }
    out.adaptive.emplace_back(patches);
    if (patches.area_light >= 0)
      if (const auto* area = std::get_if<AreaLight>(&scene.lights[patches.area_light]); area && area->two_sided)
        out.two_sided_emitters.push_back(patches.area_light);
  }
  out.patch_source_face = std::move(source_face);
  build_elements(scene, out);
  for (const auto& m : scene.materials)
    if ((flags(m.bsdf) & (kBsdfGlossy | kBsdfSpecular | kBsdfTransmission)) != 0) out.non_diffuse_materials.push_back(m.name);
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    if (!std::holds_alternative<AreaLight>(scene.lights[l])) out.unsupported_lights.push_back(int(l));
  return out;
}

std::size_t refine_elements(Elements& elements, const std::vector<bool>& split, int max_level) {
  std::vector<std::vector<std::uint32_t>> leaves(elements.adaptive.size());
  std::vector<std::uint32_t> ids;
  for (std::size_t id = 0; id < elements.size() && id < split.size(); ++id)
    if (split[id]) leaves[elements.elements[id].mesh].push_back(elements.elements[id].leaf), ids.push_back(std::uint32_t(id));
  std::size_t splits = 0;
  for (std::size_t m = 0; m < leaves.size(); ++m)
    if (!leaves[m].empty()) splits += elements.adaptive[m].refine(leaves[m], max_level);
  if (splits == 0) return 0;
  elements.refinement_log.push_back(std::move(ids));
  elements.refinement_max_level = max_level;
  build_elements(elements.scene, elements);
  return splits;
}

std::vector<std::vector<Rgb>> vertex_average(const Elements& elements, const std::vector<Rgb>& values) {
  std::vector<std::vector<Rgb>> out(elements.scene.meshes.size());
  for (std::size_t m = 0; m < out.size(); ++m) {
    const TriangleMesh& mesh = elements.scene.meshes[m];
    std::vector<Rgb> sum(mesh.positions.size());
    std::vector<float> weight(mesh.positions.size(), 0.0f);
    for (std::size_t f = 0; f < mesh.triangle_count(); ++f) {
      const std::uint32_t id = elements.first_element[m] + std::uint32_t(f);
      const float a = elements.elements[id].area;
      for (const std::uint32_t v : mesh.triangles[f]) {
        sum[v] += values[id] * a;
        weight[v] += a;
      }
    }
    out[m].resize(sum.size());
    for (std::size_t v = 0; v < sum.size(); ++v) out[m][v] = weight[v] > 0 ? sum[v] / weight[v] : Rgb(0);
  }
  return out;
}

}  // namespace radiant::radiosity
