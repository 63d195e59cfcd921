#pragma once
// Layered BSDFs (pbrt-v4's LayeredBxDF; Guo, Hasan, Yan and Zhao 2018, "Position-free Monte
// Carlo simulation for arbitrary layered BSDFs"): a dielectric coat (coat_interface.h) over an
// opaque base (any reflection-only model: Lambert, Conductor), the two separated by a slab of
// homogeneous medium `thickness` mean free paths deep (sigma_t = 1) with single-scattering
// albedo `albedo` and a Henyey-Greenstein phase function of asymmetry g. albedo 0 is a purely
// absorbing slab: light crossing it at cos theta keeps exp(-thickness / |cos theta|).
// Nothing here has a closed form, so all three questions are answered by random walks through
// the slab (at most max_depth events inside it, the final exit included):
//  - sample(): the walk light would take, from wo: the coat reflects or transmits, then events
//    alternate between free flights (scattering in the medium where the flight ends inside it)
//    and the base or the underside of the coat, until the coat lets the walk out. value is the
//    walk's throughput (an unbiased estimate of f |cos| / density), pdf is pdf(wo, wi): pbrt's
//    "pdfIsProportional" sample, whose pdf only serves the integrator's MIS weights.
//    No Russian roulette (pbrt has it): the walk is at most max_depth long, and without it
//    the density of sample() stays exactly what pdf() estimates.
//  - eval(): the coat's own reflection exactly, plus `samples` walks from wo (the coat's
//    transmission sampled alone, as in pbrt) that at each vertex connect to the way out towards
//    wi. Two ways out: through a direction drawn from the coat's transmission seen from wi
//    (next-event estimation), and through the walk's own next direction with the coat's f
//    towards wi; on a rough coat both, weighted by the power heuristic. A mirror base under a
//    smooth coat leaves only delta chains after a medium vertex: those are summed explicitly.
//  - pdf(): the rough coat's reflection density exactly, plus walks that follow sample()'s
//    process (every branch it could take forced and weighted by its probability) and add, at
//    each vertex, the density of leaving there towards wi. Unlike pbrt-v4's approximate PDF
//    (a TT/TRT sketch mixed with a uniform density), this is an unbiased estimate of the
//    density with which sample() produces wi, so sample() can be tested against it.
// Each call seeds its own PCG from a hash of its directions (eval, pdf) or of its random
// numbers (sample), so eval and pdf are deterministic functions of (wo, wi), and nothing is
// allocated or shared. Both directions must be above the surface (reflection only, since the
// base is opaque); the integrator shades two-sided materials from the viewer's side.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/coat_interface.h"
#include "radiant/material/henyey_greenstein.h"
#include "radiant/math/rng.h"
#include "radiant/math/sampling.h"

namespace radiant {

inline std::uint64_t hash_floats(float a, float b, float c) {
  const std::uint64_t ab = std::uint64_t(std::bit_cast<std::uint32_t>(a)) | (std::uint64_t(std::bit_cast<std::uint32_t>(b)) << 32);
  return mix_bits(mix_bits(ab) ^ (std::uint64_t(std::bit_cast<std::uint32_t>(c)) + 0x9e3779b97f4a7c15ULL));
}
inline std::uint64_t hash_direction(Vec3 v) { return hash_floats(v.x, v.y, v.z); }
// A generator for one walk, from two hashes. Both go into the state: PCG streams that start
// from the same state are correlated, and a fixed wo with a varying wi is the common case.
inline Rng walk_rng(std::uint64_t a, std::uint64_t b) { return Rng(mix_bits(a ^ (b * 0x9e3779b97f4a7c15ULL)), b); }

// pdf() never returns less than this above the surface: where a walk's estimate happens to be
// 0 (a mirror base under a smooth coat whose walk never scattered), a sample there still has
// a density for MIS. Negligible against any real density (its integral is 6e-7).
inline constexpr float kLayeredPdfFloor = 1e-7f;

template <class Bottom>
struct Layered {
  CoatInterface top;
  Bottom bottom;
  float thickness;  // > 0
  Rgb albedo;
  float g;
  int max_depth;
  int samples;  // >= 1

  bool scatters() const { return !albedo.is_black(); }
  bool bottom_delta() const { return (bottom.flags() & kBsdfSpecular) != 0; }
  HenyeyGreenstein phase() const { return {g}; }
  static float tr(float dz, Vec3 w) { return std::exp(-std::abs(dz / w.z)); }
  static LayerEvent event_of(const BsdfSample& s) { return {s.wi, s.value, s.pdf, 1, s.is_delta()}; }

  std::uint8_t flags() const {
    const std::uint8_t b = bottom.flags();
    std::uint8_t f = kBsdfReflection | (top.smooth() ? kBsdfSpecular : kBsdfGlossy);
    if (scatters() || (b & kBsdfDiffuse)) f |= kBsdfDiffuse;
    if (b & kBsdfGlossy) f |= kBsdfGlossy;
    return f;
  }
  // The flag of a sample that left through a non-delta event.
  std::uint8_t spread_lobe() const {
    return static_cast<std::uint8_t>(kBsdfReflection | ((flags() & kBsdfDiffuse) ? kBsdfDiffuse : kBsdfGlossy));
  }

  // A free flight from height z along w: true and z moved to the scattering point when the
  // flight ends inside the slab, false and z on the boundary it reached otherwise. The
  // flight's length is exponential (sigma_t = 1), so a boundary is reached with probability
  // tr(distance, w): no weight.
  bool fly(float& z, Vec3 w, float u) const {
    const float dz = -std::log1p(-u) * std::abs(w.z);
    const float to_boundary = w.z > 0 ? thickness - z : z;
    if (dz < to_boundary) {
      z = w.z > 0 ? z + dz : z - dz;
      return true;
    }
    z = w.z > 0 ? thickness : 0;
    return false;
  }

  // ---- sample ----------------------------------------------------------------------------

  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z <= 0) return {};
    const LayerEvent first = top.sample(wo, u_lobe, u, Branch::kAny);
    if (!first.valid()) return {};
    if (first.wi.z > 0) return leave(wo, first.wi, first.value, first.delta, first.pdf, kBsdfGlossy | kBsdfReflection);
    Rng rng = walk_rng(hash_direction(wo), hash_floats(u_lobe, u.x, u.y));
    Rgb beta = first.value;
    Vec3 w = first.wi;
    float z = thickness, delta_pdf = first.pdf;
    bool delta = first.delta;
    for (int depth = 0; depth < max_depth; ++depth) {
      if (scatters()) {
        if (fly(z, w, rng.next_float())) {
          w = phase().sample(w, rng.next_vec2());
          beta = beta * albedo;
          delta = false;
          continue;
        }
      } else {
        beta = beta * tr(thickness, w);
        z = w.z > 0 ? thickness : 0;
      }
      const bool at_top = w.z > 0;
      const float uc = rng.next_float();
      const Vec2 uv = rng.next_vec2();
      const LayerEvent e = at_top ? top.sample(-w, uc, uv, Branch::kAny) : event_of(bottom.sample(-w, uc, uv));
      if (!e.valid()) return {};
      beta = beta * e.value;
      delta = delta && e.delta;
      delta_pdf *= e.pdf;
      w = e.wi;
      if (at_top && w.z > 0) return leave(wo, w, beta, delta, delta_pdf, spread_lobe());
    }
    return {};
  }

  BsdfSample leave(Vec3 wo, Vec3 wi, Rgb value, bool delta, float delta_pdf, std::uint8_t lobe) const {
    if (delta) return {wi, value, delta_pdf, kBsdfSpecular | kBsdfReflection};
    return {wi, value, pdf(wo, wi), lobe};
  }

  // ---- pdf -------------------------------------------------------------------------------

  // How a smooth coat lets the walk out towards wi: the one inside direction v (upwards) that
  // refracts into wi, the coat's internal reflectance r there, and the density factor of the
  // exit: the transmission probability 1 - r times the Jacobian of refraction,
  // d omega_v / d omega_i = cos_i / (eta^2 cos_v).
  struct SmoothExit {
    Vec3 v;
    float r = 1, factor = 0;
    bool valid = false;
  };
  SmoothExit smooth_exit(Vec3 wi) const {
    const LayerEvent in = top.sample(wi, 0.5f, {0.5f, 0.5f}, Branch::kTransmit);
    if (!in.valid()) return {};
    const Vec3 v = -in.wi;
    return {v, 1 - in.branch, in.branch * wi.z / (top.eta * top.eta * v.z), true};
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    Rng rng = walk_rng(hash_direction(wi), hash_direction(wo) ^ 0x5bd1e995u);
    const SmoothExit exit = top.smooth() ? smooth_exit(wi) : SmoothExit{};
    float sum = 0;
    for (int s = 0; s < samples; ++s) sum += pdf_walk(wo, wi, exit, rng);
    return std::max(kLayeredPdfFloor, top.pdf(wo, wi) + sum / float(samples));
  }

  // One walk of sample()'s process from wo, every branch forced and weighted by its
  // probability; at each vertex, the density of the walk's leaving towards wi next. Through
  // a rough coat that density is the integral over the walk's next direction u of
  // p_vertex(u) flight(u) p_coat(-u -> wi), estimated like eval's: u from the vertex's own
  // sampling, and u from the coat's transmission seen from wi, by the power heuristic.
  float pdf_walk(Vec3 wo, Vec3 wi, const SmoothExit& exit, Rng& rng) const {
    const float u0 = rng.next_float();
    const LayerEvent in = top.sample(wo, u0, rng.next_vec2(), Branch::kTransmit);
    if (!in.valid()) return 0;
    const bool rough_top = !top.smooth();
    LayerEvent out{};
    if (rough_top) {
      const float u1 = rng.next_float();
      out = top.sample(wi, u1, rng.next_vec2(), Branch::kTransmit);
    }
    const Vec3 v = rough_top ? -out.wi : exit.v;
    const float out_ratio = out.valid() ? top.pdf(out.wi, wi) / out.pdf : 0;
    auto flight = [&](float dz, Vec3 u) { return scatters() ? tr(dz, u) : 1.0f; };
    float weight = in.branch, sum = 0, z = thickness;
    Vec3 w = in.wi;
    for (int depth = 0; depth < max_depth; ++depth) {
      const bool connect = depth + 1 < max_depth;  // leaving takes one more event
      if (scatters()) {
        if (fly(z, w, rng.next_float())) {
          const HenyeyGreenstein ph = phase();
          if (!rough_top) {
            sum += weight * chain_pdf(z, w, exit, depth);
          } else if (connect && out.valid()) {
            const float pv = ph.pdf(w, v);
            sum += weight * pv * tr(thickness - z, v) * out_ratio * power_heuristic(out.pdf, pv);
          }
          const Vec3 next = ph.sample(w, rng.next_vec2());
          const float p_next = ph.pdf(w, next);
          w = next;
          if (rough_top && connect && w.z > 0)
            sum += weight * tr(thickness - z, w) * top.pdf(-w, wi) * power_heuristic(p_next, top.transmit_pdf(wi, -w));
          continue;
        }
      } else {
        z = w.z > 0 ? thickness : 0;
      }
      const float uc = rng.next_float();
      const Vec2 uv = rng.next_vec2();
      if (w.z > 0) {  // the coat's underside: the ways out were counted at the vertex before
        const LayerEvent e = top.sample(-w, uc, uv, Branch::kReflect);
        if (!e.valid()) break;
        weight *= e.branch;
        w = e.wi;
        continue;
      }
      if (!bottom_delta() && connect) {
        if (!rough_top) {
          if (exit.valid) sum += weight * bottom.pdf(-w, v) * flight(thickness, v) * exit.factor;
        } else if (out.valid()) {
          const float pb = bottom.pdf(-w, v);
          sum += weight * pb * flight(thickness, v) * out_ratio * power_heuristic(out.pdf, pb);
        }
      }
      const BsdfSample e = bottom.sample(-w, uc, uv);
      if (!e.valid()) break;
      w = e.wi;
      if (rough_top && connect) {
        const float wt = bottom_delta() ? 1 : power_heuristic(e.pdf, top.transmit_pdf(wi, -w));
        sum += weight * flight(thickness, w) * top.pdf(-w, wi) * wt;
      }
    }
    return sum;
  }

  // Under a smooth coat, the density that a walk scattered in the medium at height zp (at
  // iteration `depth`, arriving along w_in) leaves as wi: it must scatter into exit.v and fly
  // out unscattered, or, over a mirror base, also into exit.v's mirror image, or go round
  // trips (internal reflection with probability r, the mirror with probability 1) first.
  float chain_pdf(float zp, Vec3 w_in, const SmoothExit& exit, int depth) const {
    if (!exit.valid) return 0;
    const Vec3 up = exit.v, down{up.x, up.y, -up.z};
    const float trip = bottom_delta() ? exit.r * tr(2 * thickness, up) : 0;
    float sum = 0;
    float p = phase().pdf(w_in, up) * tr(thickness - zp, up);
    for (int d = depth + 1; d < max_depth && p > 0; d += 2, p *= trip) sum += p;
    if (bottom_delta()) {
      p = phase().pdf(w_in, down) * tr(zp, up) * tr(thickness, up);
      for (int d = depth + 2; d < max_depth && p > 0; d += 2, p *= trip) sum += p;
    }
    return sum * exit.factor;
  }

  // ---- eval ------------------------------------------------------------------------------

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    Rng rng = walk_rng(hash_direction(wo), hash_direction(wi));
    Rgb sum(0);
    for (int s = 0; s < samples; ++s) sum += eval_walk(wo, wi, rng);
    return top.f(wo, wi) + sum / float(samples);
  }

  Rgb eval_walk(Vec3 wo, Vec3 wi, Rng& rng) const {
    const float u0 = rng.next_float();
    const LayerEvent in = top.sample(wo, u0, rng.next_vec2(), Branch::kTransmit);
    const float u1 = rng.next_float();
    const LayerEvent out = top.sample(wi, u1, rng.next_vec2(), Branch::kTransmit);
    if (!in.valid() || !out.valid()) return Rgb(0);
    // The way out through `out`: the walk's last inside direction v, and the coat's radiance
    // BSDF f(-v, wi) over out's density. out was drawn from wi, the adjoint direction: by
    // reciprocity with the radiance scaling, f(-v, wi) = eta^2 f(wi, -v).
    const Vec3 v = -out.wi;
    const Rgb exit = out.value * (top.eta * top.eta / std::abs(v.z));
    const bool rough_top = !top.smooth();
    Rgb f(0), beta = in.value;
    Vec3 w = in.wi;
    float z = thickness;
    for (int depth = 0; depth < max_depth; ++depth) {
      if (depth > 3 && beta.max_component() < 0.25f) {  // Russian roulette, as pbrt
        const float q = std::max(0.0f, 1 - beta.max_component());
        if (rng.next_float() < q) break;
        beta = beta / (1 - q);
      }
      const bool connect = depth + 1 < max_depth;  // leaving takes one more event
      if (scatters()) {
        if (fly(z, w, rng.next_float())) {
          const HenyeyGreenstein ph = phase();
          if (connect) {
            const float pv = ph.pdf(w, v);
            const float wt = rough_top ? power_heuristic(out.pdf, pv) : 1;
            f += beta * albedo * exit * (pv * wt * tr(thickness - z, v));
          }
          if (!rough_top && bottom_delta()) f += beta * albedo * mirror_chains(z, w, v, 1 - out.branch, exit, depth);
          const Vec3 next = ph.sample(w, rng.next_vec2());
          const float p_next = ph.pdf(w, next);
          beta = beta * albedo;
          w = next;
          if (rough_top && connect && w.z > 0) {
            const Rgb fe = top.f(-w, wi);
            if (!fe.is_black())
              f += beta * fe * (tr(thickness - z, w) * power_heuristic(p_next, top.transmit_pdf(wi, -w)));
          }
          continue;
        }
      } else {
        beta = beta * tr(thickness, w);
        z = w.z > 0 ? thickness : 0;
      }
      const float uc = rng.next_float();
      const Vec2 uv = rng.next_vec2();
      if (w.z > 0) {  // the coat's underside: the ways out were counted at the vertex before
        const LayerEvent e = top.sample(-w, uc, uv, Branch::kReflect);
        if (!e.valid()) break;
        beta = beta * e.value;
        w = e.wi;
        continue;
      }
      if (!bottom_delta() && connect) {
        const float wt = rough_top ? power_heuristic(out.pdf, bottom.pdf(-w, v)) : 1;
        f += beta * bottom.eval(-w, v) * exit * (std::abs(v.z) * wt * tr(thickness, v));
      }
      const BsdfSample e = bottom.sample(-w, uc, uv);
      if (!e.valid()) break;
      beta = beta * e.value;
      w = e.wi;
      if (rough_top && connect) {
        const Rgb fe = top.f(-w, wi);
        if (!fe.is_black()) {
          const float wt = bottom_delta() ? 1 : power_heuristic(e.pdf, top.transmit_pdf(wi, -w));
          f += beta * fe * (tr(thickness, w) * wt);
        }
      }
    }
    return f;
  }

  // Under a smooth coat over a mirror base, the delta chains from a medium vertex at height
  // zp that next-event estimation along v misses: scattering into v's mirror image and
  // bouncing off the base, and round trips (internal reflection r, the mirror's reflectance)
  // before leaving. `exit` is f / pdf of the way out, as in eval_walk.
  Rgb mirror_chains(float zp, Vec3 w_in, Vec3 up, float r, Rgb exit, int depth) const {
    const Vec3 down{up.x, up.y, -up.z};
    const BsdfSample m = bottom.sample(-down, 0.5f, {0.5f, 0.5f});
    if (!m.valid()) return Rgb(0);
    const Rgb trip = m.value * (r * tr(2 * thickness, up));
    Rgb sum(0);
    Rgb p = trip * (phase().pdf(w_in, up) * tr(thickness - zp, up));  // up, then round trips
    for (int d = depth + 3; d < max_depth; d += 2, p = p * trip) sum += p;
    p = m.value * (phase().pdf(w_in, down) * tr(zp, up) * tr(thickness, up));  // down first
    for (int d = depth + 2; d < max_depth; d += 2, p = p * trip) sum += p;
    return sum * exit;
  }
};

// The BSDF interface of a layered model, forwarded to the Layered<...> that Model::layers()
// builds from its parameters (CRTP: no virtual calls, and no bytes added to the model).
template <class Model>
struct LayeredModel {
  Rgb eval(Vec3 wo, Vec3 wi) const { return self().layers().eval(wo, wi); }
  float pdf(Vec3 wo, Vec3 wi) const { return self().layers().pdf(wo, wi); }
  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const { return self().layers().sample(wo, u_lobe, u); }
  Rgb albedo(Vec3 wo) const { return wo.z > 0 ? estimate_albedo(self(), wo) : Rgb(0); }
  std::uint8_t flags() const { return self().layers().flags(); }

 private:
  const Model& self() const { return static_cast<const Model&>(*this); }
};

}  // namespace radiant
