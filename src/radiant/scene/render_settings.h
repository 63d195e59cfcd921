#pragma once
// How a scene asks to be rendered; every field can be overridden on the command line.

#include <optional>
#include <string_view>

#include "radiant/color/rgb.h"
#include "radiant/image/tonemap.h"

namespace radiant {

enum class ShadingMode { kFlat, kGouraud, kPhong };

// The mode's name as the command line and scene files spell it.
constexpr const char* shading_mode_name(ShadingMode m) {
  switch (m) {
    case ShadingMode::kFlat: return "flat";
    case ShadingMode::kGouraud: return "gouraud";
    case ShadingMode::kPhong: return "phong";
  }
  return "?";
}

// The mode of that name; nullopt for any other.
inline std::optional<ShadingMode> shading_mode_named(std::string_view name) {
  for (const ShadingMode m : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
    if (name == shading_mode_name(m)) return m;
  return std::nullopt;
}

struct RenderSettings {
  int width = 512;
  int height = 512;
  ShadingMode shading = ShadingMode::kPhong;
  // Uniform incident radiance from every direction, a stand-in for inter-reflection in the
  // rasterizer: a surface of albedo rho reflects rho * ambient. 0 (physically honest) by default.
  Rgb ambient{0};
  float exposure = 0;  // stops, applied when writing 8-bit images
  ToneCurve tone_curve = ToneCurve::kClamp;  // how 8-bit images show what exceeds 1 (tonemap.h)
  // Ray tracer defaults a scene may carry (imported pbrt and Mitsuba scenes say them);
  // the command line overrides both.
  int spp = 16;
  int max_depth = 64;
};

// Largest accepted image side; beyond it a render would exhaust memory rather than help.
inline constexpr int kMaxImageSide = 16384;

}  // namespace radiant
