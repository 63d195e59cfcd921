#pragma once
// The scene's triangles in an Embree 3 BVH: built once per render, queried by every ray.
// Embree types stay behind this header's pimpl so the rest of the code never includes them.

#include <memory>
#include <optional>

#include "radiant/scene/scene.h"
#include "radiant/trace/ray.h"

namespace radiant::trace {

class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // The nearest hit with t in (0, ray.t_max), if any.
  std::optional<Hit> intersect(const Ray& ray) const;
  // Whether anything lies on the ray with t in (0, ray.t_max).
  bool occluded(const Ray& ray) const;

  // Up to kPacket rays traced together by Embree's SIMD packet traversal (rtcIntersect16 /
  // rtcOccluded16; emulated where the CPU lacks 16-wide SIMD). rays[i] == nullptr marks an
  // inactive lane, whose result is left alone. Same answers as the one-ray queries.
  static constexpr int kPacket = 16;
  void intersect(const Ray* const (&rays)[kPacket], std::optional<Hit> (&hits)[kPacket]) const;
  void occluded(const Ray* const (&rays)[kPacket], bool (&blocked)[kPacket]) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace radiant::trace
