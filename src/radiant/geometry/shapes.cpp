#include "radiant/geometry/shapes.h"

#include <cmath>
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "radiant/math/transform.h"
#include "radiant/geometry/unit_direction.h"

namespace radiant {

void assign_material(TriangleMesh& mesh, std::uint32_t material) {
  mesh.face_material.assign(mesh.triangles.size(), material);
}

namespace {

// Appends the quad a b c d (counter-clockwise from the front) as two triangles, with the
// corners' uvs running (0,0) (1,0) (1,1) (0,1).
void append_quad(TriangleMesh& m, const Vec3 (&corners)[4], Vec3 normal) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  const Vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    m.positions.push_back(corners[i]);
    m.normals.push_back(normal);
    m.uvs.push_back(uv[i]);
  }
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

// The smallest rotation taking +z to the unit vector n.
Transform rotation_from_z(Vec3 n) {
  const Vec3 z{0, 0, 1};
  const Vec3 axis = cross(z, n);
  const float sin_angle = length(axis);
  if (sin_angle == 0) return n.z > 0 ? Transform() : Transform::rotate(kPi, {0, 1, 0});
  return Transform::rotate(std::atan2(sin_angle, dot(z, n)), axis);
}

}  // namespace

TriangleMesh make_quad() {
  TriangleMesh m;
  m.name = "quad";
  append_quad(m, {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}}, {0, 0, 1});
  return m;
}

TriangleMesh make_quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3) {
  TriangleMesh m;
  m.name = "quad";
  append_quad(m, {p0, p1, p2, p3}, {0, 0, 1});
  // Measured quads may be slightly bent: let the vertex normals follow both halves.
  m.normals = angle_weighted_normals(m.positions, m.triangles);
  return m;
}

TriangleMesh make_quad(Vec3 center, Vec2 size, Vec3 normal) {
  const Vec3 n = unit_direction(normal);
  const Transform to_world = Transform::translate(center) * rotation_from_z(n) *
                             Transform::scale({size.x, size.y, 1});
  TriangleMesh m = make_quad();
  for (Vec3& p : m.positions) p = to_world.point(p);
  for (Vec3& v : m.normals) v = n;
  return m;
}

TriangleMesh make_box(Vec3 lo, Vec3 hi) {
  const Vec3 mid = (lo + hi) * 0.5f, half = (hi - lo) * 0.5f;
  // Each face: outward normal n and in-plane axes u, v with u x v = n, so that walking the
  // corners (-u-v) (+u-v) (+u+v) (-u+v) is counter-clockwise seen from outside.
  struct Face { Vec3 n, u, v; };
  const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  const Face faces[6] = {{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}};
  // Extent of the box along a (signed) axis direction.
  auto extent = [&](Vec3 axis) { return std::abs(axis.x) * half.x + std::abs(axis.y) * half.y +
                                        std::abs(axis.z) * half.z; };
  TriangleMesh m;
  m.name = "box";
  for (const Face& f : faces) {
    const Vec3 c = mid + f.n * extent(f.n), du = f.u * extent(f.u), dv = f.v * extent(f.v);
    append_quad(m, {c - du - dv, c + du - dv, c + du + dv, c - du + dv}, f.n);
  }
  return m;
}

TriangleMesh make_uv_sphere(Vec3 center, float radius, int segments, int rings) {
  if (segments < 3 || rings < 2)
    throw std::invalid_argument("uv sphere needs segments >= 3, rings >= 2");
  TriangleMesh m;
  m.name = "uv-sphere";
  // Row i runs from the north pole (i = 0) to the south pole (i = rings); column j around y.
  // Column `segments` repeats column 0 with u = 1, closing the seam.
  const auto columns = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i <= rings; ++i) {
    const float theta = kPi * float(i) / float(rings);
    // Exact poles: sin(pi) is not quite 0 in floating point.
    const float sin_theta = (i == 0 || i == rings) ? 0 : std::sin(theta);
    const float cos_theta = i == 0 ? 1 : (i == rings ? -1 : std::cos(theta));
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2 * kPi * float(j) / float(segments);
      const Vec3 dir{sin_theta * std::cos(phi), cos_theta, -sin_theta * std::sin(phi)};
      m.positions.push_back(center + dir * radius);
      m.normals.push_back(dir);
      m.uvs.push_back({float(j) / float(segments), 1 - float(i) / float(rings)});
    }
  }
  auto index = [&](int i, int j) {
    return static_cast<std::uint32_t>(i) * columns + static_cast<std::uint32_t>(j);
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j);
      const std::uint32_t c = index(i + 1, j + 1), d = index(i, j + 1);
      // At the poles one of the two triangles of the band's quad has collapsed to a line.
      if (i != rings - 1) m.triangles.push_back({a, b, c});
      if (i != 0) m.triangles.push_back({a, c, d});
    }
  return m;
}

TriangleMesh make_ico_sphere(Vec3 center, float radius, int subdivisions) {
  if (subdivisions < 0) throw std::invalid_argument("ico sphere subdivisions must be >= 0");
  const float t = (1 + std::sqrt(5.0f)) / 2;  // the golden ratio
  std::vector<Vec3> dirs = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& d : dirs) d = normalize(d);
  std::vector<std::array<std::uint32_t, 3>> tris = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    // Each edge gets one midpoint, shared by the two triangles on either side of it.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint_of;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::pair key{std::min(a, b), std::max(a, b)};
      const auto [it, inserted] = midpoint_of.try_emplace(key, static_cast<std::uint32_t>(dirs.size()));
      if (inserted) dirs.push_back(normalize(dirs[a] + dirs[b]));
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    finer.reserve(tris.size() * 4);
    for (const auto& [a, b, c] : tris) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    tris = std::move(finer);
  }
  TriangleMesh m;
  m.name = "ico-sphere";
  m.normals = dirs;
  for (const Vec3& d : dirs) m.positions.push_back(center + d * radius);
  m.triangles = std::move(tris);
  return m;
}

}  // namespace radiant

namespace radiant {

namespace {

void check_segments(int segments, const char* shape) {
  if (segments < 3) throw std::invalid_argument(std::string(shape) + " needs at least 3 segments");
}

// Direction in the xz plane at angle phi, counter-clockwise seen from +y (from +x to -z).
Vec3 around_y(float phi) { return {std::cos(phi), 0, -std::sin(phi)}; }

float slice_angle(int j, int segments) { return 2 * kPi * float(j) / float(segments); }

// A flat cap facing `up_sign` * y at height y: a fan around a centre vertex.
void append_cap(TriangleMesh& m, Vec3 center, float radius, int segments, float up_sign) {
  const auto c = static_cast<std::uint32_t>(m.positions.size());
  const Vec3 n{0, up_sign, 0};
  m.positions.push_back(center);
  m.normals.push_back(n);
  m.uvs.push_back({0.5f, 0.5f});
  for (int j = 0; j < segments; ++j) {
    const Vec3 d = around_y(slice_angle(j, segments));
    m.positions.push_back(center + d * radius);
    m.normals.push_back(n);
    m.uvs.push_back({0.5f + 0.5f * d.x, 0.5f - 0.5f * d.z});
  }
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t j = 0; j < s; ++j) {
    const std::uint32_t a = c + 1 + j, b = c + 1 + (j + 1) % s;
    // Counter-clockwise seen from the side the cap faces.
    if (up_sign > 0) m.triangles.push_back({c, a, b});
    else m.triangles.push_back({c, b, a});
  }
}

}  // namespace

TriangleMesh make_cylinder(Vec3 center, float radius, float height, int segments, bool caps) {
  check_segments(segments, "cylinder");
  TriangleMesh m;
  m.name = "cylinder";
  const float y0 = -height / 2, y1 = height / 2;
  for (int j = 0; j <= segments; ++j) {  // column `segments` repeats column 0 with u = 1
    const Vec3 d = around_y(slice_angle(j % segments, segments));
    const float u = float(j) / float(segments);
    m.positions.push_back(center + d * radius + Vec3(0, y0, 0));
    m.positions.push_back(center + d * radius + Vec3(0, y1, 0));
    m.normals.insert(m.normals.end(), {d, d});
    m.uvs.insert(m.uvs.end(), {Vec2{u, 0}, Vec2{u, 1}});
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
    const std::uint32_t a = 2 * j, b = a + 1, c = a + 2, d = a + 3;  // bottom, top; next column
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  if (caps) {
    append_cap(m, center + Vec3(0, y1, 0), radius, segments, 1);
    append_cap(m, center + Vec3(0, y0, 0), radius, segments, -1);
  }
  return m;
}

TriangleMesh make_cone(Vec3 base, float radius, float height, int segments, bool cap) {
  check_segments(segments, "cone");
  TriangleMesh m;
  m.name = "cone";
  const float slant = std::sqrt(radius * radius + height * height);
  const Vec3 apex = base + Vec3(0, height, 0);
  // The side's normal at angle phi: outward d tilted up by the half-angle.
  auto normal = [&](float phi) { return around_y(phi) * (height / slant) + Vec3(0, radius / slant, 0); };
  for (int j = 0; j <= segments; ++j) {
    const float phi = slice_angle(j % segments, segments);
    m.positions.push_back(base + around_y(phi) * radius);
    m.normals.push_back(normal(phi));
    m.uvs.push_back({float(j) / float(segments), 0});
  }
  for (int j = 0; j < segments; ++j) {  // one apex vertex per slice, normal mid-slice
    m.positions.push_back(apex);
    m.normals.push_back(normal(slice_angle(j, segments) + kPi / float(segments)));
    m.uvs.push_back({(float(j) + 0.5f) / float(segments), 1});
  }
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t j = 0; j < s; ++j) m.triangles.push_back({j, j + 1, s + 1 + j});
  if (cap) append_cap(m, base, radius, segments, -1);
  return m;
}

TriangleMesh make_disk(float radius, float inner_radius, int segments) {
  check_segments(segments, "disk");
  if (!(inner_radius >= 0 && inner_radius < radius))
    throw std::invalid_argument("disk needs 0 <= inner radius < radius");
  TriangleMesh m;
  m.name = "disk";
  const auto s = static_cast<std::uint32_t>(segments);
  auto add = [&](float r, float phi) {
    const Vec3 p{r * std::cos(phi), r * std::sin(phi), 0};
    m.positions.push_back(p);
    m.normals.push_back({0, 0, 1});
    m.uvs.push_back({0.5f + p.x / (2 * radius), 0.5f + p.y / (2 * radius)});
  };
  if (inner_radius == 0) {
    add(0, 0);
    for (int j = 0; j < segments; ++j) add(radius, slice_angle(j, segments));
    for (std::uint32_t j = 0; j < s; ++j) m.triangles.push_back({0, 1 + j, 1 + (j + 1) % s});
    return m;
  }
  for (int j = 0; j < segments; ++j) {  // inner 2j, outer 2j + 1
    add(inner_radius, slice_angle(j, segments));
    add(radius, slice_angle(j, segments));
  }
  for (std::uint32_t j = 0; j < s; ++j) {
    const std::uint32_t a = 2 * j, b = a + 1, c = 2 * ((j + 1) % s), d = c + 1;
    m.triangles.push_back({a, b, d});
    m.triangles.push_back({a, d, c});
  }
  return m;
}

TriangleMesh make_disk(Vec3 center, Vec3 normal, float radius, float inner_radius, int segments) {
  const Vec3 n = unit_direction(normal);
  const Transform to_world = Transform::translate(center) * rotation_from_z(n);
  TriangleMesh m = make_disk(radius, inner_radius, segments);
  for (Vec3& p : m.positions) p = to_world.point(p);
  for (Vec3& v : m.normals) v = n;
  return m;
}

TriangleMesh make_torus(Vec3 center, float major, float minor, int segments, int sides) {
  check_segments(segments, "torus");
  check_segments(sides, "torus tube");
  if (!(minor > 0 && minor < major)) throw std::invalid_argument("torus needs 0 < minor < major radius");
  TriangleMesh m;
  m.name = "torus";
  const auto columns = static_cast<std::uint32_t>(sides + 1);
  for (int j = 0; j <= segments; ++j) {
    const Vec3 d = around_y(slice_angle(j % segments, segments));
    for (int k = 0; k <= sides; ++k) {
      const float theta = slice_angle(k % sides, sides);  // 0 on the outer equator, then up
      const Vec3 n = d * std::cos(theta) + Vec3(0, std::sin(theta), 0);
      m.positions.push_back(center + d * major + n * minor);
      m.normals.push_back(n);
      m.uvs.push_back({float(j) / float(segments), float(k) / float(sides)});
    }
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j)
    for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(sides); ++k) {
      const std::uint32_t a = j * columns + k, b = a + 1, c = a + columns, d = c + 1;
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  return m;
}

}  // namespace radiant
