#pragma once
// Deterministic integration over directions for the material tests: midpoint rules in
// spherical coordinates about a chosen axis (put the axis on a lobe's peak and a coarse grid
// resolves it), and random directions.

#include <algorithm>
#include <cmath>
#include <random>

#include "radiant/math/frame.h"
#include "radiant/math/vec.h"

namespace radiant::test {

// Integral of fn(w) over the sphere (max_theta = pi) or the cap of half-angle max_theta about
// `axis`, with n_theta x n_phi midpoint cells in (theta, phi), in double precision.
template <class Fn>
double integrate_about(Vec3 axis, Fn fn, int n_theta = 1024, int n_phi = 256, double max_theta = M_PI) {
  const Frame frame = Frame::from_normal(axis);
  const double dt = max_theta / n_theta, dp = 2 * M_PI / n_phi;
  double sum = 0;
  for (int i = 0; i < n_theta; ++i) {
    const double t = (i + 0.5) * dt;
    const double st = std::sin(t), ct = std::cos(t);
    double ring = 0;
    for (int j = 0; j < n_phi; ++j) {
      const double p = (j + 0.5) * dp;
      const Vec3 w{float(st * std::cos(p)), float(st * std::sin(p)), float(ct)};
      ring += fn(frame.to_world(w));
    }
    sum += ring * st;
  }
  return sum * dt * dp;
}

// Integral of g(h) over the upper hemisphere of microfacet normals, by a midpoint rule in
// (cos theta, phi) with n_cos x n_phi cells: uniform in the projected area, where a microfacet
// distribution is smooth.
template <class G>
double integrate_over_normals(G&& g, int n_cos, int n_phi) {
  double sum = 0;
  for (int i = 0; i < n_cos; ++i) {
    const double z = (i + 0.5) / n_cos, r = std::sqrt(std::max(0.0, 1 - z * z));
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / n_phi;
      sum += g(Vec3{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)});
    }
  }
  return sum * (1.0 / n_cos) * (2 * M_PI / n_phi);
}

inline Vec3 direction_at(float theta_degrees, float phi_degrees = 0) {
  const float t = radians(theta_degrees), p = radians(phi_degrees);
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// A uniformly random direction in the upper hemisphere, not closer than ~0.5 degrees to the
// horizon (where every model's f is a ratio of vanishing numbers).
inline Vec3 random_upper_direction(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0, 1);
  const float z = 0.01f + 0.99f * u(rng), phi = 2 * kPi * u(rng);
  const float r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace radiant::test
