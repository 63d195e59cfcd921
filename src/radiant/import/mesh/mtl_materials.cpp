#include "radiant/import/mesh/mtl_materials.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

// c with every channel in [0, 1] (NaN as 0), and whether anything changed.
Rgb clamp_unit(Rgb c, bool& changed) {
  auto fix = [&](float v) {
    const float w = std::isnan(v) ? 0 : std::clamp(v, 0.0f, 1.0f);
    if (w != v) changed = true;
    return w;
  };
  return {fix(c.r), fix(c.g), fix(c.b)};
}

}  // namespace

Material material_from_file(const FileMaterial& m, const std::string& source, ImportReport& report) {
  Material out;
  out.name = m.name;
  bool clamped = false;
  Rgb kd = clamp_unit(m.diffuse, clamped);
  Rgb ks = clamp_unit(m.specular, clamped);
  if (clamped)
    report.warn(source, "material '" + m.name + "': Kd/Ks outside [0, 1] clamped");
  if (ks.is_black() && m.maps.specular.empty()) {  // with map_Ks the texture gives ks
    out.bsdf = Lambert{kd};
    return out;
  }
  bool rescaled = false;
  float channel[2][3] = {{kd.r, kd.g, kd.b}, {ks.r, ks.g, ks.b}};
  for (int i = 0; i < 3; ++i) {
    const float sum = channel[0][i] + channel[1][i];
    if (sum > 1) {
      channel[0][i] /= sum;
      channel[1][i] /= sum;
      rescaled = true;
    }
  }
  if (rescaled) {
    kd = {channel[0][0], channel[0][1], channel[0][2]};
    ks = {channel[1][0], channel[1][1], channel[1][2]};
    report.warn(source, "material '" + m.name + "': Kd + Ks > 1 rescaled to sum to 1 per channel");
  }
  float exponent = m.shininess;
  if (!(exponent >= 0) || !std::isfinite(exponent)) {
    report.warn(source, "material '" + m.name + "': Ns is not a finite number >= 0, using 0");
    exponent = 0;
  }
  out.bsdf = Phong{kd, ks, exponent};
  return out;
}

}  // namespace radiant
