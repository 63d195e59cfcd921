#pragma once
// RGB complex indices of refraction of four metals, reduced from the measured spectra of
// ../shared/data/conductor-ior-mitsuba (Palik et al. via the Luxpop database, as shipped with
// Mitsuba) by scripts/derive-conductor-rgb: each of n(lambda) and k(lambda) projected onto the
// CIE 1931 observer with equal weight per nm and mapped XYZ -> linear sRGB (Mitsuba 0.6's RGB
// reduction). The comment gives the normal-incidence reflectance these RGB values imply.

#include <array>
#include <optional>
#include <string_view>

#include "radiant/color/rgb.h"

namespace radiant {

struct ConductorIor {
  std::string_view name;
  Rgb eta;  // real part n
  Rgb k;    // extinction coefficient
};

inline constexpr std::array<ConductorIor, 4> kConductorIors{{
    // R = (0.9667, 0.8022, 0.3240)
    {"gold", {0.1431f, 0.3749f, 1.4424f}, {3.9831f, 2.3857f, 1.6031f}},
    // R = (0.9521, 0.6197, 0.5106)
    {"copper", {0.2004f, 0.9241f, 1.1021f}, {3.9129f, 2.4529f, 2.1420f}},
    // R = (0.9748, 0.9575, 0.9063)
    {"silver", {0.1553f, 0.1167f, 0.1384f}, {4.8283f, 3.1223f, 2.1468f}},
    // R = (0.9280, 0.9178, 0.9189)
    {"aluminium", {1.6574f, 0.8804f, 0.5212f}, {9.2238f, 6.2696f, 4.8366f}},
}};

inline std::optional<ConductorIor> find_conductor_ior(std::string_view name) {
  for (const ConductorIor& c : kConductorIors)
    if (c.name == name) return c;
  return std::nullopt;
}

}  // namespace radiant
