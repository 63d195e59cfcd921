// The "materials" section: name -> {"type": "lambert" | "phong" | "blinn", ...}.

#include <string>

#include "radiant/scene/scene_parsers.h"

namespace radiant {

namespace {

Lambert parse_lambert(const JsonNode& node) {
  node.allow_only({"type", "albedo", "two_sided"});
  return Lambert{node.rgb_or("albedo", Lambert{}.reflectance, kUnitInterval)};
}

// kd + ks above 1 would reflect more energy than arrives. The slack absorbs decimal rounding
// (0.7 + 0.3 need not be exactly 1 in float).
void check_energy(const JsonNode& node, Rgb kd, Rgb ks) {
  constexpr float kSlack = 1e-6f;
  for (int c = 0; c < 3; ++c)
    if (kd[c] + ks[c] > 1 + kSlack)
      node.fail("kd + ks = " + format_number(kd[c] + ks[c]) + " in channel " + "rgb"[c] +
                " exceeds 1 (the material would create energy)");
}

// "phong" with "lobe": "blinn" is the older spelling of "blinn".
Bsdf parse_phong_or_blinn(const JsonNode& node, bool blinn) {
  node.allow_only({"type", "kd", "ks", "exponent", "lobe", "two_sided"});
  if (const auto lobe = node.find("lobe")) blinn = lobe->choice({"phong", "blinn"}) == 1;
  const Rgb kd = node.rgb_or("kd", Rgb(0.5f), kUnitInterval);
  const Rgb ks = node.rgb_or("ks", Rgb(0.5f), kUnitInterval);
  const float exponent = node.number_or("exponent", 32, kNonNegative);
  check_energy(node, kd, ks);
  if (blinn) return Blinn{kd, ks, exponent};
  return Phong{kd, ks, exponent};
}

}  // namespace

MaterialIndex parse_materials(const JsonNode& node, std::vector<Material>& out) {
  MaterialIndex index;
  for (const auto& [name, m] : node.members()) {
    m.expect_object();
    Material material;
    material.name = name;
    switch (m.at("type").choice({"lambert", "phong", "blinn"})) {
      case 0: material.bsdf = parse_lambert(m); break;
      case 1: material.bsdf = parse_phong_or_blinn(m, false); break;
      default: material.bsdf = parse_phong_or_blinn(m, true); break;
    }
    material.two_sided = m.boolean_or("two_sided", true);
    index[name] = static_cast<std::uint32_t>(out.size());
    out.push_back(std::move(material));
  }
  return index;
}

}  // namespace radiant
