#pragma once
// What Mitsuba 3's roughplastic precomputes for its diffuse body, per (alpha, eta,
// distribution), and nothing else:
//   T(mu)  the external transmittance: the fraction of the flux arriving from outside at
//          cos theta = mu that the rough interface refracts inwards and that leaves the
//          microsurface unmasked, E over the normals m visible from wi of
//          (1 - F(wi.m, eta)) G1(wt, m), wt the refracted direction. Tabulated at the 64
//          cosines mu_i = max(1e-6, i / 63) and read by linear interpolation, as Mitsuba does.
//   R_int  the internal reflectance: the same expectation of F(wi.m, 1 / eta) G1(wr, m) for
//          light inside the body, wr the reflected direction, cosine-averaged as Mitsuba does
//          it: 2 * mean over the 64 mu_i of R(mu_i) mu_i (a plain mean, not a quadrature rule,
//          so it is about 1.5% below the integral; matching Mitsuba means keeping that).
// Single scattering: light the microsurface masks is lost, so T(mu) < 1 - R(mu). (Mitsuba
// 0.6 and the first Mitsuba 3 releases tabulated 1 - R(mu); since the Dr.Jit port the
// transmittance is integrated directly, which is what this follows.)
//
// Why a table behind a pointer rather than a fit (see coated_plastic.h): T depends on three
// parameters and falls steeply near grazing; a fit good to 0.5% over alpha in [0.001, 1] and
// eta in [1.05, 3] would need far more terms than the 64 numbers Mitsuba itself keeps, and
// would still not be Mitsuba's table. A table is built once per distinct key at scene load
// (about a hundred milliseconds) and shared; a model holds only its address.

#include <algorithm>
#include <array>
#include <cmath>

#include "radiant/material/microfacet.h"

namespace radiant {

// Mitsuba's Smith masking for one direction, given alpha^2 tan^2 theta of that direction:
// GGX exactly (2 / (1 + sqrt(1 + a^2 tan^2))), Beckmann by Walter et al.'s rational fit
// (within 0.35% of the erf form) that Mitsuba uses in its BSDFs. The caller zeroes it where
// the direction sees the back of the microfacet.
template <class T>
T mitsuba_smith_g1(T alpha2_tan2, bool beckmann) {
  if (!(alpha2_tan2 > 0)) return T(1);  // normal incidence: no masking
  if (!beckmann) return T(2) / (T(1) + std::sqrt(T(1) + alpha2_tan2));
  const T a = T(1) / std::sqrt(alpha2_tan2), a2 = a * a;
  if (a >= T(1.6)) return T(1);
  return (T(3.535) * a + T(2.181) * a2) / (T(1) + T(2.276) * a + T(2.577) * a2);
}

struct RoughTransmittanceTable {
  static constexpr int kResolution = 64;  // Mitsuba's MI_ROUGH_TRANSMITTANCE_RES

  float alpha = 0, eta = 1;  // the key it was built for (alpha already clamped)
  bool beckmann = false;
  std::array<float, kResolution> transmittance{};  // T(mu_i)
  float internal_reflectance = 0;                  // R_int

  // T(mu) between the nodes, as Mitsuba's lerp_gather reads it (node 0 stands for mu = 0).
  float external_transmittance(float mu) const {
    const float x = std::clamp(mu, 0.0f, 1.0f) * float(kResolution - 1);
    const int i = std::min(int(x), kResolution - 2);
    const float w = x - float(i);
    return transmittance[i] * (1 - w) + transmittance[i + 1] * w;
  }
};

// The cosine of table node i, as Mitsuba places them.
inline double rough_table_mu(int i) {
  return std::max(1e-6, double(i) / double(RoughTransmittanceTable::kResolution - 1));
}

// The two expectations over the normals visible from wi = (sqrt(1 - mu^2), 0, mu), computed by
// Gauss-Legendre quadrature in double precision (see the .cpp for the parametrisation):
//   rough_transmittance: E[(1 - F(wi.m, eta)) G1(wt, m)], wt refracted into the far side
//   rough_reflectance:   E[F(wi.m, eta) G1(wr, m)], wr reflected
// with eta the far side's IOR over the near side's (1 / eta for light inside the body).
// `nodes`: Gauss-Legendre nodes per axis and piece. At 64, T is within 2e-5 of its converged
// value for alpha in [0.001, 1], eta in [1.05, 3] (1e-6 away from grazing); R from inside
// converges more slowly (see the .cpp), so the table builder gives it 96.
double rough_transmittance(double mu, double alpha, double eta, bool beckmann, int nodes = 64);
double rough_reflectance(double mu, double alpha, double eta, bool beckmann, int nodes = 64);

// A table for these parameters, computed now (alpha is clamped to kMinAlpha).
RoughTransmittanceTable build_rough_transmittance_table(float alpha, float eta, bool beckmann);

// The shared table for these parameters: built on first request, under a mutex, and kept for
// the life of the program (never freed or changed, so models may hold the pointer and read it
// from any thread without locking). Call at scene load, not while rendering.
const RoughTransmittanceTable* rough_transmittance_table(float alpha, float eta, bool beckmann);

}  // namespace radiant
