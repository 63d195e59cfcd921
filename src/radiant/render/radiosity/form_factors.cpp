#include "radiant/render/radiosity/form_factors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "radiant/math/frame.h"
#include "radiant/render/raster/fragment_mask.h"
#include "radiant/render/raster/rasterize.h"
#include "radiant/render/trace/surface.h"

namespace radiant::radiosity {
namespace {

struct DVec {
  double x, y, z;
};
DVec to_d(Vec3 v) { return {v.x, v.y, v.z}; }
DVec sub(DVec a, DVec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double ddot(DVec a, DVec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DVec dcross(DVec a, DVec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
DVec lerp_d(double t, DVec a, DVec b) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t}; }

// A uniformly distributed point of the triangle.
Vec3 sample_triangle(const std::array<Vec3, 3>& t, Vec2 u) {
  const float s = std::sqrt(u.x);
  const float b0 = 1 - s, b1 = u.y * s;
  return t[0] * b0 + t[1] * b1 + t[2] * (1 - b0 - b1);
}

}  // namespace

double point_to_polygon(Vec3 p_f, Vec3 n_f, std::span<const Vec3> polygon) {
  // Clip to the half-space above the tangent plane (Sutherland-Hodgman), relative to p.
  const DVec p = to_d(p_f), n = to_d(n_f);
  std::array<DVec, 16> clipped;
  int count = 0;
  const std::size_t k = polygon.size();
  if (k < 3 || k > 8) return 0;
  for (std::size_t i = 0; i < k; ++i) {
    const DVec a = sub(to_d(polygon[i]), p), b = sub(to_d(polygon[(i + 1) % k]), p);
    const double ha = ddot(a, n), hb = ddot(b, n);
    if (ha >= 0) clipped[count++] = a;
    if ((ha >= 0) != (hb >= 0)) clipped[count++] = lerp_d(ha / (ha - hb), a, b);
  }
  if (count < 3) return 0;
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    const DVec a = clipped[i], b = clipped[(i + 1) % count];
    const DVec c = dcross(a, b);
    const double len = std::sqrt(ddot(c, c));
    if (len <= 0) continue;
    const double gamma = std::atan2(len, ddot(a, b));
    sum += gamma * ddot(n, c) / len;
  }
  return std::abs(sum) / (2 * 3.14159265358979323846);
}

RayCastFormFactors::RayCastFormFactors(const Elements& elements, const trace::EmbreeScene& accel, int visibility_rays)
    : elements_(elements), accel_(accel), visibility_rays_(std::max(0, visibility_rays)) {}

float RayCastFormFactors::unoccluded(std::uint32_t from, const Patch& to) const {
  const Element& r = elements_.elements[from];
  // One-sided: the receiver must be in front of the source, and the source not entirely
  // below the receiver's tangent plane (the clip decides the partial case).
  if (dot(to.normal, r.centroid - to.centroid) <= 0) return 0;
  return float(point_to_polygon(r.centroid, r.normal, to.corners));
}

float RayCastFormFactors::unoccluded(std::uint32_t from, std::uint32_t to) const {
  return from == to ? 0 : unoccluded(from, element_patch(elements_, to));
}

float RayCastFormFactors::operator()(std::uint32_t from, const Patch& to, Rng& rng) const {
  const float f = unoccluded(from, to);
  if (f <= 0 || visibility_rays_ == 0) return f;
  const Element& r = elements_.elements[from];
  int visible = 0, tested = 0;
  const int n = visibility_rays_;
  for (int k = 0; k < n; ++k) {
    // Stratified in the first dimension.
    const Vec2 u{(float(k) + rng.next_float()) / float(n), rng.next_float()};
    const Vec3 q = sample_triangle(to.corners, u);
    const Vec3 d = q - r.centroid;
    const float dist = length(d);
    if (!(dist > 0)) continue;
    const Vec3 dir = d / dist;
    if (dot(dir, r.normal) <= 0) continue;  // below the horizon: clipped out of f already
    ++tested;
    if (!accel_.occluded(trace::spawn_shadow_ray(r.centroid, r.normal, dir, dist))) ++visible;
  }
  return tested == 0 ? f : f * float(visible) / float(tested);
}

float RayCastFormFactors::operator()(std::uint32_t from, std::uint32_t to, Rng& rng) const {
  return from == to ? 0 : (*this)(from, element_patch(elements_, to), rng);
}

Hemicube::Hemicube(int resolution) : resolution_(resolution) {
  if (resolution < 2 || resolution % 2 != 0 || resolution > 4096)
    throw std::invalid_argument("hemicube resolution must be even, 2 to 4096");
  const int r = resolution, h = resolution / 2;
  const double pixel_area = 4.0 / (double(r) * r);
  top_.resize(std::size_t(r) * r);
  side_.resize(std::size_t(r) * h);
  for (int py = 0; py < r; ++py)
    for (int px = 0; px < r; ++px) {
      const double x = (px + 0.5) * 2 / r - 1, y = 1 - (py + 0.5) * 2 / r;
      const double q = x * x + y * y + 1;
      top_[std::size_t(py) * r + px] = float(pixel_area / (3.14159265358979323846 * q * q));
    }
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < r; ++px) {
      const double x = (px + 0.5) * 2 / r - 1, z = 1 - (py + 0.5) / h;
      const double q = x * x + z * z + 1;
      side_[std::size_t(py) * r + px] = float(z * pixel_area / (3.14159265358979323846 * q * q));
    }
}

double Hemicube::total() const {
  double t = 0, s = 0;
  for (float v : top_) t += v;
  for (float v : side_) s += v;
  return t + 4 * s;
}

void Hemicube::row(const Elements& elements, std::uint32_t i, float turn, std::vector<float>& row) const {
  this->row(elements, element_patch(elements, i), turn, row);
  row[i] = 0;
}

void Hemicube::row(const Elements& elements, const Patch& shooter, float turn, std::vector<float>& row) const {
  row.assign(elements.size(), 0.0f);
  const Frame base = Frame::from_normal(shooter.normal);
  const float c = std::cos(turn), s = std::sin(turn);
  const Vec3 u = base.s * c + base.t * s;
  const Vec3 v = cross(shooter.normal, u);
  const Vec3 n = shooter.normal;
  const float scale = std::sqrt(shooter.area);
  // Just above the surface, so the element and its coplanar neighbours fall below the horizon.
  const Vec3 eye = shooter.centroid + n * (1e-4f * scale);
  const float near = 1e-4f * scale;

  struct Face {
    Vec3 right, up, forward;
    bool top;
  };
  const std::array<Face, 5> faces = {{{u, v, n, true},
                                      {v, n, u, false},
                                      {-v, n, -u, false},
                                      {-u, n, v, false},
                                      {u, n, -v, false}}};
  const auto& meshes = elements.scene.meshes;
  std::vector<std::vector<Vec4>> clip(meshes.size());
  std::vector<raster::ClipSpaceMesh> clip_meshes(meshes.size());
  const std::vector<raster::FragmentMask> masks = raster::fragment_masks(elements.scene);
  const int r = resolution_;
  for (const Face& face : faces) {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const auto& positions = meshes[m].positions;
      clip[m].resize(positions.size());
      for (std::size_t k = 0; k < positions.size(); ++k) {
        const Vec3 d = positions[k] - eye;
        const float x = dot(d, face.right), y = dot(d, face.up), w = dot(d, face.forward);
        clip[m][k] = {x, face.top ? y : 2 * y - w, w - 2 * near, w};
      }
      clip_meshes[m] = {clip[m], meshes[m].triangles, elements.first_element[m], raster::mask_of(masks, m)};
    }
    const int height = face.top ? r : r / 2;
    const raster::VisibilityBuffer vis = raster::rasterize(clip_meshes, r, height, {.clip_far = false});
    const std::vector<float>& delta = face.top ? top_ : side_;
    for (std::size_t p = 0; p < vis.primitive.size(); ++p)
      if (vis.primitive[p] != raster::kNoPrimitive) row[vis.primitive[p]] += delta[p];
  }
  // One-sided: light reaching the back of an element is not received.
  for (std::size_t j = 0; j < row.size(); ++j)
    if (row[j] > 0 && dot(elements.elements[j].normal, shooter.centroid - elements.elements[j].centroid) <= 0) row[j] = 0;
}

}  // namespace radiant::radiosity
