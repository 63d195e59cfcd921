#include "radiant/scene/bezier.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

struct LineReader {
  std::istringstream in;
  const std::string& source;
  int line = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(source + ":" + std::to_string(line), "", what);
  }

  // The next non-blank line split at commas, or fail.
  std::vector<std::string> fields(const char* what) {
    std::string text;
    while (std::getline(in, text)) {
      ++line;
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::vector<std::string> out;
      std::stringstream ss(text);
      std::string field;
      while (std::getline(ss, field, ',')) out.push_back(field);
      return out;
    }
    ++line;
    fail(std::string("unexpected end of file, expected ") + what);
  }

  long integer(const std::string& field, long lo, long hi) const {
    std::size_t end = 0;
    long v = 0;
    try {
      v = std::stol(field, &end);
    } catch (const std::exception&) {
      fail("'" + field + "' is not an integer");
    }
    if (field.find_first_not_of(" \t\r", end) != std::string::npos) fail("'" + field + "' is not an integer");
    if (v < lo || v > hi) fail(std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  float number(const std::string& field) const {
    std::size_t end = 0;
    float v = 0;
    try {
      v = std::stof(field, &end);
    } catch (const std::exception&) {
      fail("'" + field + "' is not a finite number");
    }
    if (field.find_first_not_of(" \t\r", end) != std::string::npos || !std::isfinite(v))
      fail("'" + field + "' is not a finite number");
    return v;
  }
};

constexpr long kMaxCount = 1 << 20;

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

BezierPatches parse_bezier_patches(const std::string& text, const std::string& source_name) {
  LineReader r{std::istringstream(text), source_name};
  BezierPatches out;
  auto count_fields = r.fields("the number of patches");
  if (count_fields.size() != 1) r.fail("expected the number of patches");
  const long patch_count = r.integer(count_fields[0], 1, kMaxCount);
  std::vector<std::array<long, 16>> raw(static_cast<std::size_t>(patch_count));
  for (auto& patch : raw) {
    const auto f = r.fields("a patch's 16 control-point indices");
    if (f.size() != 16) r.fail("a patch needs 16 control-point indices, got " + std::to_string(f.size()));
    for (int i = 0; i < 16; ++i) patch[i] = r.integer(f[i], 1, kMaxCount);
  }
  const auto point_count_fields = r.fields("the number of control points");
  if (point_count_fields.size() != 1) r.fail("expected the number of control points");
  const long point_count = r.integer(point_count_fields[0], 1, kMaxCount);
  for (long i = 0; i < point_count; ++i) {
    const auto f = r.fields("a control point x,y,z");
    if (f.size() != 3) r.fail("a control point needs 3 coordinates, got " + std::to_string(f.size()));
    out.points.push_back({r.number(f[0]), r.number(f[1]), r.number(f[2])});
  }
  for (const auto& patch : raw) {
    std::array<std::uint32_t, 16> p{};
    for (int i = 0; i < 16; ++i) {
      if (patch[i] > point_count)
        throw SceneError(source_name, "", "control-point index " + std::to_string(patch[i]) + " exceeds the " +
                                              std::to_string(point_count) + " points");
      p[i] = static_cast<std::uint32_t>(patch[i] - 1);
    }
    out.patches.push_back(p);
  }
  return out;
}

BezierPatches load_bezier_file(const std::string& path) {
  std::error_code ec;
  // A device or a pipe (/dev/zero) could be read for ever.
  if (!std::filesystem::is_regular_file(path, ec)) throw SceneError(path, "", "patch file not found or not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "patch file not found or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_bezier_patches(text.str(), path);
}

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
