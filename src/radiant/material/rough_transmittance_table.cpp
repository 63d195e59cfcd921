#include "radiant/material/rough_transmittance_table.h"

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace radiant {

namespace {

constexpr double kPiD = 3.14159265358979323846;

// Gauss-Legendre nodes and weights on [0, 1], by Newton's iteration on P_n from the usual
// cosine guesses. Mitsuba integrates with Gauss-Legendre too (32 x 32 nodes over its
// visible-normal sampler's unit square for eta > 1, 128 x 128 otherwise).
struct Quadrature {
  std::vector<double> x, w;
};
Quadrature gauss_legendre(int n) {
  Quadrature q{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPiD * (i + 0.75) / (n + 0.5)), derivative = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p1 = 1, p2 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2 * j - 1) * z * p2 - (j - 1) * p3) / j;
      }
      derivative = n * (z * p1 - p2) / (z * z - 1);
      const double step = p1 / derivative;
      z -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const double w = 1 / ((1 - z * z) * derivative * derivative);  // 2 / (...) halved for [0, 1]
    q.x[i] = 0.5 * (1 - z);
    q.x[n - 1 - i] = 0.5 * (1 + z);
    q.w[i] = q.w[n - 1 - i] = w;
  }
  return q;
}

struct Dir {
  double x, y, z;
};
double dot(Dir a, Dir b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The isotropic distribution, seen through the variable u of its D cos theta sampling
// (D(m) cos theta_m dm = du dphi / 2 pi), which puts the quadrature nodes where D is.
struct Facets {
  double alpha;
  bool beckmann;

  double tan2_at(double u, double one_minus_u) const {
    const double a2 = alpha * alpha;
    return beckmann ? -a2 * std::log(one_minus_u) : a2 * u / one_minus_u;
  }
  double u_at(double tan2) const {
    const double a2 = alpha * alpha;
    return beckmann ? -std::expm1(-tan2 / a2) : tan2 / (a2 + tan2);
  }
  // Smith's exact G1 for the direction of cosine mu: the normalisation of the visible normals
  // G1 max(0, wi.m) D / mu. Exact for Beckmann too, since Mitsuba's sampler draws the exact
  // visible-normal density (the rational fit is only used for the second direction).
  double exact_g1(double mu) const {
    const double tan2 = (1 - mu * mu) / (mu * mu);
    if (!(tan2 > 0)) return 1;
    if (!beckmann) return 2 / (1 + std::sqrt(1 + alpha * alpha * tan2));
    const double a = 1 / (alpha * std::sqrt(tan2));
    const double lambda = 0.5 * (std::erf(a) - 1) + std::exp(-a * a) / (2 * a * std::sqrt(kPiD));
    return 1 / (1 + lambda);
  }
  // Mitsuba's G1 of direction v by the facet m, zero where v sees the facet's back.
  double g1(Dir v, Dir m) const {
    if (dot(v, m) * v.z <= 0) return 0;
    return mitsuba_smith_g1(alpha * alpha * (v.x * v.x + v.y * v.y) / (v.z * v.z), beckmann);
  }
};

struct Fresnel {
  double f = 1, cos_t = 0;  // cos_t = 0 on total internal reflection
};
Fresnel fresnel(double cos_i, double eta) {
  const double sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return {};
  const double cos_t = std::sqrt(1 - sin2_t);
  const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return {0.5 * (rs * rs + rp * rp), cos_t};
}

// E[g(wi, m, wi.m)] over the normals m visible from wi = (sqrt(1 - mu^2), 0, mu).
// In (u, phi) the density is G1(wi) max(0, wi.m) / (mu cos theta_m) times du dphi / 2 pi.
// Its kinks are put on the edges of the pieces: up to theta_m = 90 deg - theta_i every
// azimuth is visible; beyond, only |phi| < phi_max(theta_m), where wi.m = 0. The second piece
// is mapped by u = u* + (1 - u*) (1 - (1 - v^2)^2), which clusters nodes at both of its ends:
// at u* (where phi_max leaves pi like a square root) and at u = 1, where 1 / cos theta_m
// grows like (1 - u)^(-1/2) for GGX. The integrand is symmetric in phi, so phi runs over
// [0, phi_max] and counts twice.
template <class G>
double visible_expectation(double mu, const Facets& facets, int n, G g) {
  const Quadrature q = gauss_legendre(n);
  const double s = std::sqrt(std::max(0.0, 1 - mu * mu));
  const Dir wi{s, 0, mu};
  const double normalisation = facets.exact_g1(mu) / mu;
  auto ring = [&](double u, double one_minus_u, double phi_max) {
    const double tan2 = facets.tan2_at(u, one_minus_u);
    const double c = 1 / std::sqrt(1 + tan2), sin_m = std::sqrt(tan2) * c;
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      const double phi = phi_max * q.x[j];
      const Dir m{sin_m * std::cos(phi), sin_m * std::sin(phi), c};
      const double wi_m = dot(wi, m);
      if (wi_m <= 0) continue;
      sum += q.w[j] * wi_m * g(wi, m, wi_m);
    }
    return sum * phi_max / kPiD * normalisation / c;
  };
  const double u_split = s > 0 ? facets.u_at(mu * mu / (s * s)) : 1;
  double total = 0;
  for (int k = 0; k < n; ++k) {
    const double u = u_split * q.x[k];
    total += q.w[k] * u_split * ring(u, 1 - u, kPiD);
  }
  if (u_split < 1) {
    for (int k = 0; k < n; ++k) {
      const double v = q.x[k], rest = (1 - v * v) * (1 - v * v);
      const double one_minus_u = (1 - u_split) * rest, u = 1 - one_minus_u;
      const double du_dv = (1 - u_split) * 4 * v * (1 - v * v);
      const double tan_m = std::sqrt(facets.tan2_at(u, one_minus_u));
      const double phi_max = std::acos(std::clamp(-(mu / s) / tan_m, -1.0, 1.0));
      total += q.w[k] * du_dv * ring(u, one_minus_u, phi_max);
    }
  }
  return total;
}

// The reflectance from inside has kinks across the nodes (total internal reflection starts
// where wi.m passes the critical cosine, whatever the azimuth), so it converges more slowly:
// its cosine mean is within 1e-4 of the converged value at 64 nodes, 2e-5 at 96 to 128.
constexpr int kReflectanceNodes = 96;

void check_key(float alpha, float eta) {
  if (!std::isfinite(alpha) || !std::isfinite(eta) || !(eta > 0))
    throw std::invalid_argument("rough_transmittance_table: alpha and eta must be finite, eta > 0");
}

}  // namespace

double rough_transmittance(double mu, double alpha, double eta, bool beckmann, int nodes) {
  const Facets facets{alpha, beckmann};
  return visible_expectation(mu, facets, nodes, [&](Dir wi, Dir m, double wi_m) {
    const Fresnel fr = fresnel(wi_m, eta);
    if (fr.cos_t == 0) return 0.0;
    const double k = wi_m / eta - fr.cos_t;
    const Dir wt{-wi.x / eta + m.x * k, -wi.y / eta + m.y * k, -wi.z / eta + m.z * k};
    if (wt.z >= 0) return 0.0;
    return (1 - fr.f) * facets.g1(wt, m);
  });
}

double rough_reflectance(double mu, double alpha, double eta, bool beckmann, int nodes) {
  const Facets facets{alpha, beckmann};
  return visible_expectation(mu, facets, nodes, [&](Dir wi, Dir m, double wi_m) {
    const Dir wr{2 * wi_m * m.x - wi.x, 2 * wi_m * m.y - wi.y, 2 * wi_m * m.z - wi.z};
    if (wr.z <= 0) return 0.0;
    return fresnel(wi_m, eta).f * facets.g1(wr, m);
  });
}

RoughTransmittanceTable build_rough_transmittance_table(float alpha, float eta, bool beckmann) {
  check_key(alpha, eta);
  RoughTransmittanceTable table;
  table.alpha = std::max(alpha, kMinAlpha);
  table.eta = eta;
  table.beckmann = beckmann;
  double internal = 0;
  for (int i = 0; i < RoughTransmittanceTable::kResolution; ++i) {
    const double mu = rough_table_mu(i);
    table.transmittance[i] = float(rough_transmittance(mu, table.alpha, eta, beckmann));
    internal += rough_reflectance(mu, table.alpha, 1.0 / eta, beckmann, kReflectanceNodes) * mu;
  }
  table.internal_reflectance = float(2 * internal / RoughTransmittanceTable::kResolution);
  return table;
}

const RoughTransmittanceTable* rough_transmittance_table(float alpha, float eta, bool beckmann) {
  check_key(alpha, eta);  // before a NaN could reach the map's ordering
  using Key = std::tuple<float, float, bool>;
  // Never destroyed: models keep the addresses, possibly until static destructors run.
  static auto* tables = new std::map<Key, std::unique_ptr<const RoughTransmittanceTable>>;
  static std::mutex mutex;
  const Key key{std::max(alpha, kMinAlpha), eta, beckmann};
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = tables->find(key);
  if (it == tables->end())
    it = tables->emplace(key, std::make_unique<const RoughTransmittanceTable>(
                                  build_rough_transmittance_table(alpha, eta, beckmann)))
             .first;
  return it->second.get();
}

}  // namespace radiant
