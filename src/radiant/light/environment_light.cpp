#include "radiant/light/environment_light.h"

#include <algorithm>
#include <cmath>

namespace radiant {

EnvironmentLight EnvironmentLight::from_image(Film image, float rotation_radians) {
  EnvironmentLight light;
  const int w = image.width(), h = image.height();
  std::vector<float> weights(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y) {
    const float sin_theta = std::sin(kPi * (float(y) + 0.5f) / float(h));
    for (int x = 0; x < w; ++x)
      weights[std::size_t(y) * std::size_t(w) + std::size_t(x)] = std::max(0.0f, image.at(x, y).luminance()) * sin_theta;
  }
  light.distribution = Distribution2D(weights, w, h);
  light.image = std::move(image);
  light.rotation = rotation_radians;
  return light;
}

Vec2 EnvironmentLight::uv_of(Vec3 w) const {
  // atan2 rather than acos(y): accurate near the poles, where sin(theta) divides the pdf.
  const float theta = std::atan2(std::sqrt(w.x * w.x + w.z * w.z), w.y);
  float phi = std::atan2(w.x, -w.z) - rotation;
  phi -= 2 * kPi * std::floor(phi / (2 * kPi) + 0.5f);  // into [-pi, pi)
  const float u = std::clamp(0.5f + phi / (2 * kPi), 0.0f, 0x1.fffffep-1f);
  const float v = std::clamp(theta / kPi, 0.0f, 0x1.fffffep-1f);
  return {u, v};
}

Vec3 EnvironmentLight::direction_of(Vec2 uv) const {
  const float theta = kPi * uv.y, phi = 2 * kPi * (uv.x - 0.5f) + rotation;
  const float s = std::sin(theta);
  return {s * std::sin(phi), std::cos(theta), -s * std::cos(phi)};
}

Rgb EnvironmentLight::le(Vec3 w) const {
  if (image.width() == 0) return Rgb(0);
  const Vec2 uv = uv_of(w);
  return image.at(int(uv.x * float(image.width())), int(uv.y * float(image.height())));
}

// A density du dv on the map becomes one per solid angle through dw = 2 pi^2 sin(theta) du dv.
LightSample EnvironmentLight::sample_li(Vec3 /*receiver*/, Vec3 /*receiver_normal*/, Vec2 u) const {
  if (image.width() == 0) return {};
  float pdf_uv = 0;
  const Vec2 uv = distribution.sample(u, &pdf_uv);
  const float sin_theta = std::sin(kPi * uv.y);
  if (pdf_uv == 0 || sin_theta <= 0) return {};
  const Vec3 wi = direction_of(uv);
  const Rgb value = image.at(int(uv.x * float(image.width())), int(uv.y * float(image.height())));
  return {value, wi, std::numeric_limits<float>::infinity(), pdf_uv / (2 * kPi * kPi * sin_theta), false};
}

float EnvironmentLight::pdf_li(Vec3 /*receiver*/, Vec3 /*receiver_normal*/, Vec3 wi) const {
  if (image.width() == 0) return 0;
  const Vec2 uv = uv_of(wi);
  const float sin_theta = std::sin(kPi * uv.y);
  if (sin_theta <= 0) return 0;
  return distribution.pdf(uv) / (2 * kPi * kPi * sin_theta);
}

Rgb EnvironmentLight::power() const {
  const int w = image.width(), h = image.height();
  Rgb integral(0);
  for (int y = 0; y < h; ++y) {
    // A row's exact solid angle: 2 pi (cos theta_top - cos theta_bottom) shared by its pixels.
    const float band = 2 * kPi * (std::cos(kPi * float(y) / float(h)) - std::cos(kPi * float(y + 1) / float(h)));
    Rgb row(0);
    for (int x = 0; x < w; ++x) row += image.at(x, y);
    integral += row * (band / float(w));
  }
  return integral * bounds.cross_section();
}

std::vector<DistantLight> EnvironmentLight::as_distant_lights(int n) const {
  std::vector<DistantLight> out;
  if (image.width() == 0 || n < 1) return out;
  const int k = std::max(1, int(std::lround(std::sqrt(float(n)))));
  const int count = k * k;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const LightSample s = sample_li({}, {}, {(float(i) + 0.5f) / float(k), (float(j) + 0.5f) / float(k)});
      if (s.valid()) out.push_back({-s.wi, s.value / (float(count) * s.pdf), bounds});
    }
  return out;
}

}  // namespace radiant
