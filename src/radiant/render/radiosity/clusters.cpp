#include "radiant/render/radiosity/clusters.h"

#include <algorithm>
#include <cmath>

namespace radiant::radiosity {

namespace {

// Texel k of the residual table: face k / kSide^2 (+x, -x, +y, -y, +z, -z), then row and column.
Vec3 table_direction(int k) {
  const int face = k / (Clusters::kSide * Clusters::kSide), texel = k % (Clusters::kSide * Clusters::kSide);
  const float u = (float(texel % Clusters::kSide) + 0.5f) / Clusters::kSide * 2 - 1;
  const float v = (float(texel / Clusters::kSide) + 0.5f) / Clusters::kSide * 2 - 1;
  const float s = face % 2 == 0 ? 1.0f : -1.0f;
  const int axis = face / 2;
  Vec3 d;
  d[axis] = s;
  d[(axis + 1) % 3] = u;
  d[(axis + 2) % 3] = v;
  return normalize(d);
}

float flat_part(const Cluster& c, Vec3 w) { return std::max(0.0f, dot(c.normal_sum, w)); }

}  // namespace

float Clusters::projected_area(std::uint32_t c, Vec3 w, float* spread) const {
  const Cluster& cn = nodes[c];
  if (cn.table < 0) {
    if (spread) *spread = 0;
    float sum = 0;
    for (std::uint32_t i = cn.first; i < cn.first + cn.count; ++i) {
      const HierarchyNode& root = hierarchy->nodes[order[i]];
      sum += member_area[i] * std::max(0.0f, dot(root.normal, w));
    }
    return sum;
  }
  const float ax = std::abs(w.x), ay = std::abs(w.y), az = std::abs(w.z);
  const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const float major = std::max({ax, ay, az});
  const int face = 2 * axis + (w[axis] >= 0 ? 0 : 1);
  // Continuous texel coordinates, clamped to the centres of the face's outer texels.
  const float last = float(kSide - 1);
  const float tu = std::max(0.0f, std::min((w[(axis + 1) % 3] / major + 1) * 0.5f * kSide - 0.5f, last));  // NaN: 0
  const float tv = std::max(0.0f, std::min((w[(axis + 2) % 3] / major + 1) * 0.5f * kSide - 0.5f, last));  // NaN: 0
  const int u0 = std::min(int(tu), kSide - 2), v0 = std::min(int(tv), kSide - 2);
  const float fu = tu - float(u0), fv = tv - float(v0);
  const float* t = residual.data() + std::size_t(cn.table) * kTable + std::size_t(face) * kSide * kSide;
  const float a = t[v0 * kSide + u0], b = t[v0 * kSide + u0 + 1], d = t[(v0 + 1) * kSide + u0],
              e = t[(v0 + 1) * kSide + u0 + 1];
  if (spread) *spread = std::max({a, b, d, e}) - std::min({a, b, d, e});
  const float interpolated = (a * (1 - fu) + b * fu) * (1 - fv) + (d * (1 - fu) + e * fu) * fv;
  return flat_part(nodes[c], w) + std::max(0.0f, interpolated);
}

namespace {

class Builder {
 public:
  Builder(const Hierarchy& h, const std::vector<float>& exposed, Clusters& out) : h_(h), exposed_(exposed), out_(out) {}

  // The cluster of order[first .. first + count), count >= 2; returns its index.
  std::uint32_t build(std::uint32_t first, std::uint32_t count) {
    const auto id = std::uint32_t(out_.nodes.size());
    out_.nodes.emplace_back();
    Cluster c;
    c.first = first;
    c.count = count;
    Vec3 lo = h_.nodes[out_.order[first]].corners[0], hi = lo;
    Vec3 clo = h_.nodes[out_.order[first]].centroid, chi = clo;
    for (std::uint32_t i = first; i < first + count; ++i) {
      const HierarchyNode& root = h_.nodes[out_.order[i]];
      for (const Vec3& p : root.corners) lo = min(lo, p), hi = max(hi, p);
      clo = min(clo, root.centroid), chi = max(chi, root.centroid);
      c.area += exposed_[out_.order[i]];
      c.normal_sum += root.normal * exposed_[out_.order[i]];
    }
    c.center = (lo + hi) * 0.5f;
    for (std::uint32_t i = first; i < first + count; ++i)
      for (const Vec3& p : h_.nodes[out_.order[i]].corners) c.radius = std::max(c.radius, length(p - c.center));
    // The median along the centroids' longest axis.
    const Vec3 extent = chi - clo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    const std::uint32_t half = count / 2;
    const auto begin = out_.order.begin() + std::ptrdiff_t(first);
    std::nth_element(begin, begin + std::ptrdiff_t(half), begin + std::ptrdiff_t(count), [&](std::uint32_t a, std::uint32_t b) {
      const float ka = h_.nodes[a].centroid[axis], kb = h_.nodes[b].centroid[axis];
      return ka < kb || (ka == kb && a < b);  // ties by index: the same tree on every run
    });
    c.children[0] = child(first, half);
    c.children[1] = child(first + half, count - half);
    out_.nodes[id] = c;
    return id;
  }

 private:
  std::uint32_t child(std::uint32_t first, std::uint32_t count) {
    return count == 1 ? out_.order[first] | Cluster::kRootBit : build(first, count);
  }

  const Hierarchy& h_;
  const std::vector<float>& exposed_;
  Clusters& out_;
};

}  // namespace

Clusters build_clusters(const Hierarchy& h, const std::vector<float>& exposed) {
  Clusters out;
  if (h.root_count < 2) return out;
  out.order.resize(h.root_count);
  for (std::uint32_t r = 0; r < h.root_count; ++r) out.order[r] = r;
  out.nodes.reserve(h.root_count - 1);
  Builder(h, exposed, out).build(0, std::uint32_t(h.root_count));
  out.hierarchy = &h;
  out.member_area.resize(out.order.size());
  out.area_before.resize(out.order.size() + 1, 0.0);
  for (std::size_t i = 0; i < out.order.size(); ++i) {
    out.member_area[i] = exposed[out.order[i]];
    out.area_before[i + 1] = out.area_before[i] + out.member_area[i];
  }
  // The tables of the large clusters: P at each direction, from the children's tables or
  // their members (children after parents, so backwards), then less the flat part.
  Vec3 directions[Clusters::kTable];
  for (int k = 0; k < Clusters::kTable; ++k) directions[k] = table_direction(k);
  std::int32_t tables = 0;
  for (Cluster& c : out.nodes)
    if (c.count > Clusters::kExactMembers) c.table = tables++;
  out.residual.assign(std::size_t(tables) * Clusters::kTable, 0.0f);
  for (std::size_t c = out.nodes.size(); c-- > 0;) {
    const Cluster& cn = out.nodes[c];
    if (cn.table < 0) continue;
    float* table = out.residual.data() + std::size_t(cn.table) * Clusters::kTable;
    for (const std::uint32_t child : cn.children) {
      const bool root = child & Cluster::kRootBit;
      if (!root && out.nodes[child].table >= 0) {
        const float* sub = out.residual.data() + std::size_t(out.nodes[child].table) * Clusters::kTable;
        for (int k = 0; k < Clusters::kTable; ++k) table[k] += sub[k];
        continue;
      }
      for (int k = 0; k < Clusters::kTable; ++k)
        table[k] += root ? exposed[child & ~Cluster::kRootBit] *
                               std::max(0.0f, dot(h.nodes[child & ~Cluster::kRootBit].normal, directions[k]))
                         : out.projected_area(child, directions[k]);
    }
  }
  // Only now, every child's sum being complete: the residual.
  for (const Cluster& c : out.nodes)
    if (c.table >= 0)
      for (int k = 0; k < Clusters::kTable; ++k)
        out.residual[std::size_t(c.table) * Clusters::kTable + std::size_t(k)] -= flat_part(c, directions[k]);
  return out;
}

std::uint32_t member_at(const Clusters& clusters, const Cluster& c, float u) {
  const double lo = clusters.area_before[c.first], hi = clusters.area_before[c.first + c.count];
  const double target = lo + double(u) * (hi - lo);
  const auto begin = clusters.area_before.begin() + std::ptrdiff_t(c.first) + 1;
  const auto end = clusters.area_before.begin() + std::ptrdiff_t(c.first + c.count);
  // The first member whose running sum passes the target (the last one if rounding says none).
  const auto it = std::upper_bound(begin, end, target);
  return clusters.order[std::size_t(it - clusters.area_before.begin()) - 1];
}

}  // namespace radiant::radiosity
