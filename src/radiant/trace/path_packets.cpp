#include "radiant/trace/path_packets.h"

#include <optional>

namespace radiant::trace {

std::uint64_t render_paths(const Integrator& integrator, const EmbreeScene& accel, TileSamples& tile,
                           Accumulator& acc, std::atomic<std::uint64_t>& discarded) {
  constexpr int kLanes = EmbreeScene::kPacket;
  std::optional<PathState> lane[kLanes];
  std::size_t pixel[kLanes] = {};
  auto start = [&](int k) {
    if (auto cs = tile.next()) {
      lane[k].emplace(cs->ray, cs->sampler);
      pixel[k] = cs->pixel;
    }
  };
  for (int k = 0; k < kLanes; ++k) start(k);

  std::uint64_t samples = 0;
  const Ray* rays[kLanes];
  std::optional<Hit> hits[kLanes];
  bool blocked[kLanes];
  for (;;) {
    bool any = false;
    for (int k = 0; k < kLanes; ++k) {
      rays[k] = lane[k] ? &lane[k]->ray : nullptr;
      any |= bool(lane[k]);
    }
    if (!any) break;
    accel.intersect(rays, hits);

    bool any_shadow = false;
    for (int k = 0; k < kLanes; ++k) {
      rays[k] = nullptr;
      if (!lane[k]) continue;
      PathState& s = *lane[k];
      integrator.path_step(s, hits[k] ? &*hits[k] : nullptr);
      if (s.has_shadow_ray) {
        rays[k] = &s.shadow_ray;
        any_shadow = true;
      }
    }
    if (any_shadow) accel.occluded(rays, blocked);

    for (int k = 0; k < kLanes; ++k) {
      if (!lane[k]) continue;
      PathState& s = *lane[k];
      if (rays[k] && !blocked[k]) s.radiance += s.shadow_contribution;
      if (s.alive) continue;
      record_sample(acc, pixel[k], s.radiance, discarded);
      ++samples;
      lane[k].reset();
      start(k);
    }
  }
  return samples;
}

}  // namespace radiant::trace
