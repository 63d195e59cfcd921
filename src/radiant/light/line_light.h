#pragma once
// A straight segment of isotropic emitters: intensity I_l per unit length (W sr^-1 m^-1),
// so each piece dl is a point source of intensity I_l dl. Near a long line the irradiance
// falls as 1/d, not 1/d^2. The line is infinitely thin: no ray can hit it, so to the
// integrators it is a delta light (like a point), sampled along its length.

#include "radiant/light/light_sample.h"

namespace radiant {

struct LineLight {
  Vec3 p0, p1;    // end points, distinct
  Rgb intensity;  // I_l: W sr^-1 m^-1 per channel, the same in every direction

  float length() const { return radiant::length(p1 - p0); }

  // A point on the segment chosen by equal angle as seen from the receiver (equiangular
  // sampling), which cancels the 1/r^2 of every piece: `value` is then the one-sample
  // estimate I_l / (r^2 p(l)) = I_l (phi1 - phi0) / d of the irradiance normal to wi, with
  // pdf 1 (a delta light's convention; the density along the line is pdf_along()).
  LightSample sample_li(Vec3 receiver, Vec3 receiver_normal, Vec2 u) const;
  // The density, per unit length, with which sample_li picks `point` on the segment.
  float pdf_along(Vec3 receiver, Vec3 point) const;

  // 4 pi I_l times the length.
  Rgb power() const { return intensity * (4 * kPi * length()); }
  bool is_delta() const { return true; }
};

}  // namespace radiant
