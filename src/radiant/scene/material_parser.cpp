// The "materials" section: name -> {"type": "lambert" | "phong", ...}.

#include <string>

#include "radiant/scene/scene_parsers.h"

namespace radiant {

namespace {

Lambert parse_lambert(const JsonNode& node) {
  node.allow_only({"type", "albedo", "two_sided"});
  return Lambert{node.rgb_or("albedo", Lambert{}.albedo, kUnitInterval)};
}

Phong parse_phong(const JsonNode& node) {
  node.allow_only({"type", "kd", "ks", "exponent", "lobe", "two_sided"});
  Phong p;
  p.kd = node.rgb_or("kd", p.kd, kUnitInterval);
  p.ks = node.rgb_or("ks", p.ks, kUnitInterval);
  p.exponent = node.number_or("exponent", p.exponent, kNonNegative);
  if (const auto lobe = node.find("lobe"))
    p.lobe = lobe->choice({"phong", "blinn"}) == 0 ? PhongLobe::kPhong : PhongLobe::kBlinn;
  // More than 1 would reflect more energy than arrives. The slack absorbs decimal rounding
  // (0.7 + 0.3 need not be exactly 1 in float).
  constexpr float kSlack = 1e-6f;
  for (int c = 0; c < 3; ++c)
    if (p.kd[c] + p.ks[c] > 1 + kSlack)
      node.fail("kd + ks = " + format_number(p.kd[c] + p.ks[c]) + " in channel " + "rgb"[c] +
                " exceeds 1 (the material would create energy)");
  return p;
}

}  // namespace

MaterialIndex parse_materials(const JsonNode& node, std::vector<Material>& out) {
  MaterialIndex index;
  for (const auto& [name, m] : node.members()) {
    m.expect_object();
    Material material;
    material.name = name;
    if (m.at("type").choice({"lambert", "phong"}) == 0) material.bsdf = parse_lambert(m);
    else material.bsdf = parse_phong(m);
    material.two_sided = m.boolean_or("two_sided", true);
    index[name] = static_cast<std::uint32_t>(out.size());
    out.push_back(std::move(material));
  }
  return index;
}

}  // namespace radiant
