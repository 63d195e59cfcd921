#include "radiant/image/tonemap.h"

namespace radiant {
namespace {

// Hill's fit of the ACES RRT and sRGB ODT (BakingLab, 2016): sRGB into the RRT's saturated AP1
// space, a rational curve per channel, and back out to sRGB. Each matrix's rows sum to 1, so
// greys stay grey.
constexpr float kIn[3][3] = {{0.59719f, 0.35458f, 0.04823f}, {0.07600f, 0.90834f, 0.01566f}, {0.02840f, 0.13383f, 0.83777f}};
constexpr float kOut[3][3] = {{1.60475f, -0.53108f, -0.07367f}, {-0.10208f, 1.10813f, -0.00605f}, {-0.00327f, -0.07276f, 1.07602f}};

Rgb times(const float m[3][3], Rgb c) {
  return {m[0][0] * c.r + m[0][1] * c.g + m[0][2] * c.b, m[1][0] * c.r + m[1][1] * c.g + m[1][2] * c.b,
          m[2][0] * c.r + m[2][1] * c.g + m[2][2] * c.b};
}

// Rises from -0.00038 at 0 through 0.106 at 0.18 towards 1 / 0.983729 = 1.017 (clamped after).
float rrt_odt_fit(float v) { return (v * (v + 0.0245786f) - 0.000090537f) / (v * (0.983729f * v + 0.4329510f) + 0.238081f); }

}  // namespace

Rgb tone_map(Rgb c, ToneCurve curve) {
  switch (curve) {
    case ToneCurve::kClamp: return clamp_unit(c);
    case ToneCurve::kAcesFitted: {
      // Negative input (a filter's ringing) is black, as the clamp makes it.
      const Rgb v = times(kIn, Rgb(std::max(c.r, 0.0f), std::max(c.g, 0.0f), std::max(c.b, 0.0f)));
      return clamp_unit(times(kOut, Rgb(rrt_odt_fit(v.r), rrt_odt_fit(v.g), rrt_odt_fit(v.b))));
    }
  }
  return clamp_unit(c);
}

std::optional<ToneCurve> tone_curve_named(std::string_view name) {
  if (name == "clamp") return ToneCurve::kClamp;
  if (name == "aces") return ToneCurve::kAcesFitted;
  return std::nullopt;
}

const char* tone_curve_name(ToneCurve curve) { return curve == ToneCurve::kAcesFitted ? "aces" : "clamp"; }

}  // namespace radiant
