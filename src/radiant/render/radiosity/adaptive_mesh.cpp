#include "radiant/render/radiosity/adaptive_mesh.h"

#include <algorithm>

namespace radiant::radiosity {

AdaptiveMesh::AdaptiveMesh(const TriangleMesh& mesh) : base_(mesh), patch_count_(mesh.triangle_count()) {
  base_.triangles.clear();
  base_.face_material.clear();
  leaves_.reserve(mesh.triangle_count());
  for (std::size_t f = 0; f < mesh.triangle_count(); ++f)
    leaves_.push_back({mesh.triangles[f], std::uint32_t(f), mesh.face_material.empty() ? 0u : mesh.face_material[f], 0});
}

std::uint64_t AdaptiveMesh::edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

const std::uint32_t* AdaptiveMesh::midpoint(std::uint32_t a, std::uint32_t b) const {
  const auto it = midpoints_.find(edge_key(a, b));
  return it == midpoints_.end() ? nullptr : &it->second;
}

std::uint32_t AdaptiveMesh::make_midpoint(std::uint32_t a, std::uint32_t b) {
  auto [it, inserted] = midpoints_.try_emplace(edge_key(a, b), 0u);
  if (!inserted) return it->second;
  it->second = std::uint32_t(base_.positions.size());
  base_.positions.push_back((base_.positions[a] + base_.positions[b]) * 0.5f);
  if (!base_.normals.empty()) {
    const Vec3 n = base_.normals[a] + base_.normals[b];
    const float len = length(n);
    base_.normals.push_back(len > 0 ? n / len : base_.normals[a]);
  }
  if (!base_.uvs.empty()) base_.uvs.push_back((base_.uvs[a] + base_.uvs[b]) * 0.5f);
  if (!base_.colors.empty()) base_.colors.push_back((base_.colors[a] + base_.colors[b]) * 0.5f);
  return it->second;
}

void AdaptiveMesh::split(std::size_t k) {
  const Leaf parent = leaves_[k];
  const auto [a, b, c] = parent.v;
  const std::uint32_t ab = make_midpoint(a, b), bc = make_midpoint(b, c), ca = make_midpoint(c, a);
  const int level = parent.level + 1;
  // Same winding as the parent.
  leaves_[k] = {{ab, bc, ca}, parent.patch, parent.material, level};
  leaves_.push_back({{a, ab, ca}, parent.patch, parent.material, level});
  leaves_.push_back({{ab, b, bc}, parent.patch, parent.material, level});
  leaves_.push_back({{ca, bc, c}, parent.patch, parent.material, level});
}

bool AdaptiveMesh::needs_split(const Leaf& leaf) const {
  int hanging = 0;
  for (int e = 0; e < 3; ++e) {
    const std::uint32_t x = leaf.v[e], y = leaf.v[(e + 1) % 3];
    const std::uint32_t* m = midpoint(x, y);
    if (!m) continue;
    ++hanging;
    // The neighbour's halves of this edge are split again: two levels finer than this leaf.
    if (midpoint(x, *m) || midpoint(*m, y)) return true;
  }
  return hanging >= 2;
}

void AdaptiveMesh::sort_by_patch() {
  std::stable_sort(leaves_.begin(), leaves_.end(), [](const Leaf& l, const Leaf& r) { return l.patch < r.patch; });
}

std::size_t AdaptiveMesh::refine(const std::vector<std::uint32_t>& leaves_to_split, int max_level) {
  std::vector<std::uint32_t> marks = leaves_to_split;
  std::sort(marks.begin(), marks.end());
  marks.erase(std::unique(marks.begin(), marks.end()), marks.end());
  std::size_t splits = 0;
  for (const std::uint32_t k : marks)
    if (k < leaves_.size() && leaves_[k].level < max_level) split(k), ++splits;
  // Closing may cascade (a split makes new hanging midpoints next door), but every pass only
  // splits leaves coarser than a neighbour, so it ends.
  for (bool changed = splits > 0; changed;) {
    changed = false;
    for (std::size_t k = 0; k < leaves_.size(); ++k)
      if (needs_split(leaves_[k])) split(k), ++splits, changed = true;
  }
  sort_by_patch();
  return splits;
}

AdaptiveMesh::Triangulation AdaptiveMesh::triangulate() const {
  Triangulation t;
  t.mesh.name = base_.name;
  t.mesh.area_light = base_.area_light;
  t.mesh.positions = base_.positions;
  t.mesh.normals = base_.normals;
  t.mesh.uvs = base_.uvs;
  t.mesh.colors = base_.colors;
  auto emit = [&](std::array<std::uint32_t, 3> v, const Leaf& leaf, std::size_t k) {
    t.mesh.triangles.push_back(v);
    t.mesh.face_material.push_back(leaf.material);
    t.patch.push_back(leaf.patch);
    t.leaf.push_back(std::uint32_t(k));
  };
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    const Leaf& leaf = leaves_[k];
    int hanging_edge = -1;
    for (int e = 0; e < 3 && hanging_edge < 0; ++e)
      if (midpoint(leaf.v[e], leaf.v[(e + 1) % 3])) hanging_edge = e;
    if (hanging_edge < 0) {
      emit(leaf.v, leaf, k);
      continue;
    }
    // Green: the two halves meet at the hanging midpoint m of edge (v0, v1), winding kept.
    const std::uint32_t v0 = leaf.v[hanging_edge], v1 = leaf.v[(hanging_edge + 1) % 3],
                        v2 = leaf.v[(hanging_edge + 2) % 3];
    const std::uint32_t m = *midpoint(v0, v1);
    emit({v0, m, v2}, leaf, k);
    emit({m, v1, v2}, leaf, k);
  }
  return t;
}

}  // namespace radiant::radiosity
