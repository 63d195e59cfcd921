#include "radiant/geometry/bezier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace radiant {

namespace {

// Cubic Bernstein weights and their derivatives at t.
void bernstein(float t, float b[4], float db[4]) {
  const float s = 1 - t;
  b[0] = s * s * s;
  b[1] = 3 * t * s * s;
  b[2] = 3 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3 * s * s;
  db[1] = 3 * s * s - 6 * t * s;
  db[2] = 6 * t * s - 3 * t * t;
  db[3] = 3 * t * t;
}

struct PatchEval {
  Vec3 p, du, dv;
};

PatchEval evaluate(const BezierPatches& bp, const std::array<std::uint32_t, 16>& patch, float u, float v) {
  float bu[4], dbu[4], bv[4], dbv[4];
  bernstein(u, bu, dbu);
  bernstein(v, bv, dbv);
  PatchEval e{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 c = bp.points[patch[4 * i + j]];
      e.p += c * (bu[i] * bv[j]);
      e.du += c * (dbu[i] * bv[j]);
      e.dv += c * (bu[i] * dbv[j]);
    }
  return e;
}

// The point k/n along the cubic curve of four control points, evaluated in the direction that
// starts at the smaller index sequence, so both patches on an edge compute the same bits.
Vec3 edge_point(const BezierPatches& bp, std::array<std::uint32_t, 4> e, int k, int n) {
  const std::array<std::uint32_t, 4> reversed{e[3], e[2], e[1], e[0]};
  if (reversed < e) {
    e = reversed;
    k = n - k;
  }
  float b[4], db[4];
  bernstein(float(k) / float(n), b, db);
  Vec3 p{0, 0, 0};
  for (int i = 0; i < 4; ++i) p += bp.points[e[i]] * b[i];
  return p;
}

}  // namespace

TriangleMesh tessellate_bezier(const BezierPatches& bp, int resolution, bool reverse) {
  if (resolution < 1) throw std::invalid_argument("Bezier tessellation needs resolution >= 1");
  // The front is dv x du (Newell's convention: his teapot's patches face outward so).
  const bool flip = !reverse;
  const int n = resolution;
  TriangleMesh m;
  m.name = "bezier";
  for (const auto& patch : bp.patches) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const std::array<std::uint32_t, 4> edge_u0{patch[0], patch[1], patch[2], patch[3]};      // i = 0
    const std::array<std::uint32_t, 4> edge_u1{patch[12], patch[13], patch[14], patch[15]};  // i = 3
    const std::array<std::uint32_t, 4> edge_v0{patch[0], patch[4], patch[8], patch[12]};     // j = 0
    const std::array<std::uint32_t, 4> edge_v1{patch[3], patch[7], patch[11], patch[15]};    // j = 3
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b) {
        const float u = float(a) / float(n), v = float(b) / float(n);
        PatchEval e = evaluate(bp, patch, u, v);
        if (a == 0) e.p = edge_point(bp, edge_u0, b, n);
        else if (a == n) e.p = edge_point(bp, edge_u1, b, n);
        else if (b == 0) e.p = edge_point(bp, edge_v0, a, n);
        else if (b == n) e.p = edge_point(bp, edge_v1, a, n);
        Vec3 normal = cross(e.du, e.dv);
        if (length(normal) <= 1e-6f * (length_squared(e.du) + length_squared(e.dv))) {
          // A collapsed edge: take the normal just inside the patch.
          const float eps = 1e-3f;
          const PatchEval inner = evaluate(bp, patch, std::clamp(u, eps, 1 - eps), std::clamp(v, eps, 1 - eps));
          normal = cross(inner.du, inner.dv);
        }
        if (flip) normal = -normal;
        m.positions.push_back(e.p);
        m.normals.push_back(length_squared(normal) > 0 ? normalize(normal) : Vec3(0, 0, 1));
        m.uvs.push_back({u, v});
      }
    const auto row = static_cast<std::uint32_t>(n + 1);
    for (std::uint32_t a = 0; a < static_cast<std::uint32_t>(n); ++a)
      for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(n); ++b) {
        const std::uint32_t p00 = base + a * row + b, p10 = p00 + row, p01 = p00 + 1, p11 = p10 + 1;
        // Counter-clockwise about du x dv unless flipped: u runs down the rows, v along them.
        if (!flip) {
          m.triangles.push_back({p00, p10, p11});
          m.triangles.push_back({p00, p11, p01});
        } else {
          m.triangles.push_back({p00, p11, p10});
          m.triangles.push_back({p00, p01, p11});
        }
      }
  }
  remove_degenerate_triangles(m);
  return m;
}

}  // namespace radiant
