#include "radiant/radiosity/elements.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "radiant/light/light.h"

namespace radiant::radiosity {
namespace {

float longest_edge(const TriangleMesh& m) {
  float longest = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, length(m.vertex(f, (k + 1) % 3) - m.vertex(f, k)));
  return longest;
}

int splits_for(const TriangleMesh& m, float size) {
  const float n = std::ceil(longest_edge(m) / size);
  return std::clamp(int(std::isfinite(n) ? n : 1.0f), 1, 4096);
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
    for (int k = 0; k < 3; ++k) {
      p += src_.positions[v[k]] * w[k];
      if (!src_.normals.empty()) nrm += src_.normals[v[k]] * w[k];
      if (!src_.uvs.empty()) uv = uv + src_.uvs[v[k]] * w[k];
    }
    out_.positions.push_back(p);
    if (!src_.normals.empty()) {
      const float len = length(nrm);
      out_.normals.push_back(len > 0 ? nrm / len : src_.normals[v[0]]);
    }
    if (!src_.uvs.empty()) out_.uvs.push_back(uv);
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

float Elements::total_area() const {
  double a = 0;
  for (const auto& e : elements) a += e.area;
  return float(a);
}

Rgb diffuse_reflectance(const Material& material) { return albedo(material.bsdf, {0, 0, 1}); }

Elements make_elements(const Scene& scene, const MeshingOptions& options) {
  Elements out;
  float size = options.element_size;
  if (!(size > 0)) size = 2 * bounds_of(scene.meshes).radius / 15;
  if (!(size > 0)) size = 1;
  std::vector<int> splits(scene.meshes.size());
  for (int attempt = 0; attempt < 64; ++attempt) {
    std::size_t total = 0;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      splits[m] = splits_for(scene.meshes[m], size);
      total += scene.meshes[m].triangle_count() * std::size_t(splits[m]) * std::size_t(splits[m]);
    }
    if (options.max_elements == 0 || total <= options.max_elements) break;
    size *= 1.25f;
  }
  out.element_size = size;
  out.splits = splits;

  out.scene.source = scene.source;
  out.scene.materials = scene.materials;
  out.scene.lights = scene.lights;
  out.scene.camera = scene.camera;
  out.scene.settings = scene.settings;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    std::vector<std::uint32_t> source_face;
    out.first_element.push_back(std::uint32_t(out.elements.size()));
    TriangleMesh mesh = Subdivider(scene.meshes[m], splits[m]).run(source_face);
    Rgb exitance(0);
    if (mesh.area_light >= 0) {
      if (const auto* area = std::get_if<AreaLight>(&scene.lights[mesh.area_light])) {
        exitance = area->radiance * kPi;
        if (area->two_sided) out.two_sided_emitters.push_back(mesh.area_light);
      }
    }
    for (std::size_t f = 0; f < mesh.triangle_count(); ++f) {
      Element e;
      e.mesh = std::uint32_t(m);
      e.face = std::uint32_t(f);
      e.source_face = source_face[f];
      const Vec3 p0 = mesh.vertex(f, 0), p1 = mesh.vertex(f, 1), p2 = mesh.vertex(f, 2);
      e.centroid = (p0 + p1 + p2) / 3;
      const Vec3 n = cross(p1 - p0, p2 - p0);
      const float len = length(n);
      e.area = 0.5f * len;
      e.normal = len > 0 ? n / len : Vec3(0, 0, 1);
      e.reflectance = diffuse_reflectance(scene.materials[mesh.face_material[f]]);
      e.exitance = exitance;
      out.elements.push_back(e);
    }
    out.scene.meshes.push_back(std::move(mesh));
  }
  for (const auto& m : scene.materials)
    if ((flags(m.bsdf) & (kBsdfGlossy | kBsdfSpecular | kBsdfTransmission)) != 0) out.non_diffuse_materials.push_back(m.name);
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    if (!std::holds_alternative<AreaLight>(scene.lights[l])) out.unsupported_lights.push_back(int(l));
  return out;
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
