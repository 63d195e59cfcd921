#include "radiant/light/area_light.h"

#include <algorithm>
#include <cmath>

#include "radiant/math/frame.h"

namespace radiant {
namespace {

// Uniform point in a triangle: the square-root warp folds the unit square onto it; its uv too.
EmitterPoint uniform_in_triangle(const EmitterTriangle& t, Vec2 u) {
  const float su = std::sqrt(u.x), b1 = su * (1 - u.y), b2 = su * u.y;
  return {t.p0 + t.e1 * b1 + t.e2 * b2, t.normal, t.uv0 + t.duv1 * b1 + t.duv2 * b2};
}

// Two triangles (a, b, c), (a, c, d) with b - a = c - d: the layout every quad shape has.
std::optional<EmitterParallelogram> as_parallelogram(const TriangleMesh& m) {
  if (m.triangle_count() != 2) return std::nullopt;
  const auto& t0 = m.triangles[0];
  const auto& t1 = m.triangles[1];
  if (t1[0] != t0[0] || t1[1] != t0[2]) return std::nullopt;
  const Vec3 a = m.positions[t0[0]], b = m.positions[t0[1]], c = m.positions[t0[2]], d = m.positions[t1[2]];
  const Vec3 eu = b - a, ev = d - a;
  const float scale = std::max(length(eu), length(ev));
  if (length((c - d) - eu) > 1e-5f * scale) return std::nullopt;  // not planar, or not a parallelogram
  const Vec3 n = cross(eu, ev);
  if (length_squared(n) == 0) return std::nullopt;
  return EmitterParallelogram{a, eu, ev, normalize(n)};
}

}  // namespace

void AreaLight::measure(const TriangleMesh& m) {
  double a = 0;
  Vec3 c(0, 0, 0), n(0, 0, 0);
  triangles.clear();
  std::vector<float> areas;
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    const Vec3 fn = m.face_normal(f);
    const float fa = 0.5f * length(fn);
    a += fa;
    c += (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) * (fa / 3);
    n += fn * 0.5f;
    if (fa > 0) {
      EmitterTriangle t{m.vertex(f, 0), m.vertex(f, 1) - m.vertex(f, 0), m.vertex(f, 2) - m.vertex(f, 0), fn / (2 * fa)};
      if (texture) {
        const auto& tri = m.triangles[f];
        // pbrt's default uvs for a mesh without its own (geometry/surface_uv.h).
        const Vec2 uv0 = m.uvs.empty() ? Vec2(0, 0) : m.uvs[tri[0]], uv1 = m.uvs.empty() ? Vec2(1, 0) : m.uvs[tri[1]],
                   uv2 = m.uvs.empty() ? Vec2(1, 1) : m.uvs[tri[2]];
        t.uv0 = uv0;
        t.duv1 = uv1 - uv0;
        t.duv2 = uv2 - uv0;
      }
      triangles.push_back(t);
      areas.push_back(fa);
    }
  }
  area = static_cast<float>(a);
  centroid = area > 0 ? c / area : Vec3();
  mean_normal = length_squared(n) > 0 ? normalize(n) : Vec3(0, 0, 1);
  triangle_by_area = areas.empty() ? Distribution1D() : Distribution1D(areas);
  parallelogram = as_parallelogram(m);
}

EmitterPoint AreaLight::sample_point(Vec2 u) const { return point_at(u, texture != nullptr); }

EmitterPoint AreaLight::point_at(Vec2 u, bool by_triangles) const {
  if (parallelogram && !by_triangles) {
    const EmitterParallelogram& q = *parallelogram;
    return {q.corner + q.eu * u.x + q.ev * u.y, q.normal};
  }
  float u_in_triangle = 0;
  const std::size_t i = triangle_by_area.sample_discrete(u.x, nullptr, &u_in_triangle);
  return uniform_in_triangle(triangles[i], {u_in_triangle, u.y});
}

LightSample AreaLight::sample_li(Vec3 receiver, Vec3 /*receiver_normal*/, Vec2 u) const {
  if (triangles.empty()) return {};
  if (sees_sphere_from_outside(receiver)) return sample_sphere_cone(receiver, u);
  const EmitterPoint p = sample_point(u);
  const Vec3 d = p.position - receiver;
  const float r2 = length_squared(d);
  if (r2 == 0) return {};
  const float r = std::sqrt(r2);
  const Vec3 wi = d * (1 / r);
  const float cos_light = -dot(p.normal, wi);
  if (cos_light == 0 || (!two_sided && cos_light < 0)) return {};
  // Area density 1/A becomes solid-angle density r^2 / (|cos| A).
  return {radiance_at(p.uv), wi, r, r2 / (std::abs(cos_light) * area), false};
}

float AreaLight::pdf_li(Vec3 receiver, const EmitterPoint& hit) const {
  if (sees_sphere_from_outside(receiver)) {
    const float d2 = length_squared(sphere->center - receiver);
    const float sin2_max = sphere->radius * sphere->radius / d2;
    const float one_minus_cos_max = sin2_max / (1 + std::sqrt(std::max(0.0f, 1 - sin2_max)));
    return 1 / (2 * kPi * one_minus_cos_max);
  }
  const Vec3 d = hit.position - receiver;
  const float r2 = length_squared(d);
  const float cos_light = std::abs(dot(hit.normal, d)) / std::sqrt(r2);
  if (cos_light == 0 || area == 0) return 0;
  return r2 / (cos_light * area);
}

bool AreaLight::sees_sphere_from_outside(Vec3 receiver) const {
  return sphere && !texture && length_squared(sphere->center - receiver) > sphere->radius * sphere->radius * 1.0001f;
}

// Uniform in the cone of directions the sphere subtends (pbrt-v4, Sphere::Sample): the cone's
// solid angle is 2 pi (1 - cos theta_max), and the point is found on the sphere directly from
// the sampled angle rather than by intersecting a ray, which is robust for tiny cones.
LightSample AreaLight::sample_sphere_cone(Vec3 receiver, Vec2 u) const {
  const Vec3 to_center = sphere->center - receiver;
  const float dc = length(to_center);
  const float sin2_max = sphere->radius * sphere->radius / (dc * dc);
  const float sin_max = std::sqrt(sin2_max);
  const float cos_max = std::sqrt(std::max(0.0f, 1 - sin2_max));
  float one_minus_cos_max = sin2_max / (1 + cos_max);
  float cos_theta = (cos_max - 1) * u.x + 1;
  float sin2_theta = 1 - cos_theta * cos_theta;
  if (sin2_max < 0.00068523f) {  // below 1.5 degrees: Taylor forms keep the precision
    sin2_theta = sin2_max * u.x;
    cos_theta = std::sqrt(1 - sin2_theta);
    one_minus_cos_max = sin2_max / 2;
  }
  // The angle alpha at the sphere's centre between the receiver and the sampled point.
  const float cos_alpha = sin2_theta / sin_max + cos_theta * std::sqrt(std::max(0.0f, 1 - sin2_theta / sin2_max));
  const float sin_alpha = std::sqrt(std::max(0.0f, 1 - cos_alpha * cos_alpha));
  const float phi = 2 * kPi * u.y;
  const Frame frame = Frame::from_normal(-to_center / dc);  // z from the centre towards the receiver
  const Vec3 normal = frame.to_world({sin_alpha * std::cos(phi), sin_alpha * std::sin(phi), cos_alpha});
  const Vec3 point = sphere->center + normal * sphere->radius;
  const Vec3 d = point - receiver;
  const float r = length(d);
  if (r == 0) return {};
  const Vec3 wi = d * (1 / r);
  return {emitted(normal, -wi), wi, r, 1 / (2 * kPi * one_minus_cos_max), false};
}

PointLight AreaLight::as_point_light() const {
  return {centroid, mean_radiance() * area, mean_normal, two_sided};
}

std::vector<PointLight> AreaLight::as_point_lights(int n) const {
  if (n <= 1 || triangles.empty()) return {as_point_light()};
  std::vector<PointLight> points;
  points.reserve(std::size_t(n));
  const Rgb share = mean_radiance() * (area / float(n));  // intensity L (A/n) cos: power pi L A / n each
  const int k = int(std::lround(std::sqrt(float(n))));
  if (k * k == n) {
    // A k x k grid of cell centres: on a parallelogram exactly the N x N split into equal cells.
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) {
        const EmitterPoint p = point_at({(float(i) + 0.5f) / float(k), (float(j) + 0.5f) / float(k)}, false);
        points.push_back({p.position, share, p.normal, two_sided});
      }
  } else {
    // Hammersley points: stratified in both axes for any n.
    for (int i = 0; i < n; ++i) {
      unsigned bits = unsigned(i), reversed = 0;
      for (int b = 0; b < 16; ++b, bits >>= 1) reversed = (reversed << 1) | (bits & 1u);
      const EmitterPoint p = point_at({(float(i) + 0.5f) / float(n), float(reversed) / 65536.0f}, false);
      points.push_back({p.position, share, p.normal, two_sided});
    }
  }
  return points;
}

}  // namespace radiant
