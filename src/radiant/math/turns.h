#pragma once
// Sine and cosine of an angle given in turns (u = angle / 2 pi), for the sampling warps that
// turn a uniform number into an azimuth. libm's sincosf handles any argument and was 3-4% of
// a path-traced sample; here the argument is reduced exactly (a quarter turn is a power of
// two in turns), and polynomials on [-pi/4, pi/4] give a few ulps of error.

#include <cmath>

#include "radiant/math/vec.h"

namespace radiant {

struct SinCos {
  float sin, cos;
};

inline SinCos sincos_turns(float u) {
  const float quarters = u * 4;  // exact
  // The nearest quarter turn, by truncation (SSE2 has no rounding instruction; nearbyint
  // would be a libm call). |u| below 2^20 turns.
  const int qi = int(quarters + (quarters >= 0 ? 0.5f : -0.5f));
  const float a = (quarters - float(qi)) * (kPi / 2);  // |a| <= pi/4; the difference is exact
  const float a2 = a * a;
  // Taylor series to a^9 and a^8: truncation error below 3e-9 for |a| <= pi/4.
  const float s = a * (1 + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880)))));
  const float c = 1 + a2 * (-0.5f + a2 * (1.0f / 24 + a2 * (-1.0f / 720 + a2 * (1.0f / 40320))));
  switch (qi & 3) {  // rotate by qi quarter turns (two's complement: -1 & 3 = 3)
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace radiant
