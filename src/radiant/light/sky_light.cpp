#include "radiant/light/sky_light.h"

#include <cmath>

#include "radiant/math/frame.h"
#include "radiant/math/sampling.h"

namespace radiant {
namespace {

Vec3 sampling_axis(Vec3 receiver_normal, Vec3 up) {
  return length_squared(receiver_normal) > 0 ? receiver_normal : up;
}

}  // namespace

LightSample SkyLight::sample_li(Vec3 /*receiver*/, Vec3 receiver_normal, Vec2 u) const {
  const Vec3 local = sample_cosine_hemisphere(u);
  if (local.z <= 0) return {};
  const Vec3 wi = Frame::from_normal(sampling_axis(receiver_normal, up)).to_world(local);
  return {le(wi), wi, std::numeric_limits<float>::infinity(), cosine_hemisphere_pdf(local.z), false};
}

float SkyLight::pdf_li(Vec3 /*receiver*/, Vec3 receiver_normal, Vec3 wi) const {
  return cosine_hemisphere_pdf(dot(sampling_axis(receiver_normal, up), wi));
}

Rgb SkyLight::power() const {
  const float solid_angle_weight = model == SkyModel::kUniform ? 2 * kPi : 4 * kPi / 3;
  return zenith_radiance * (solid_angle_weight * bounds.cross_section());
}

std::vector<DistantLight> SkyLight::as_distant_lights(int n) const {
  // Rings of equal height (equal solid angle, as cos theta is uniform on the sphere) times
  // sectors; the direction at each cell's centre carries the cell's whole solid angle.
  const int rings = std::max(1, int(std::lround(std::sqrt(float(n)))));
  const int sectors = std::max(1, n / rings);
  const float cell = 2 * kPi / float(rings * sectors);
  const Frame frame = Frame::from_normal(up);
  std::vector<DistantLight> out;
  out.reserve(std::size_t(rings * sectors));
  for (int i = 0; i < rings; ++i) {
    const float cos_theta = (float(i) + 0.5f) / float(rings);
    const float sin_theta = std::sqrt(1 - cos_theta * cos_theta);
    for (int j = 0; j < sectors; ++j) {
      // Stagger the rings by half a sector so the sources do not line up in meridians.
      const float phi = 2 * kPi * (float(j) + 0.5f * float(i % 2) + 0.25f) / float(sectors);
      const Vec3 w = frame.to_world({sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta});
      out.push_back({-w, le(w) * cell, bounds});
    }
  }
  return out;
}

}  // namespace radiant
