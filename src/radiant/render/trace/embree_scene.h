#pragma once
// The scene's triangles in an Embree 3 BVH: built once per render, queried by every ray.
// Embree types stay behind this header's pimpl so the rest of the code never includes them.

#include <memory>
#include <optional>

#include "radiant/scene/scene.h"
#include "radiant/render/trace/ray.h"

namespace radiant::trace {

class EmbreeScene {
 public:
  // The scene must outlive this object: the filters of meshes with opacity masks read it.
  // embree_config: Embree's device configuration string (nullptr: its defaults); tests use
  // "isa=avx2" or "isa=sse4.2" to run the kernels of CPUs without AVX-512.
  explicit EmbreeScene(const Scene& scene, const char* embree_config = nullptr);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // The nearest hit with t in (0, ray.t_max), if any.
  std::optional<Hit> intersect(const Ray& ray) const;
  // Whether anything lies on the ray with t in (0, ray.t_max).
  bool occluded(const Ray& ray) const;

  // The same queries for up to kPacket rays at once, as one Embree packet: faster per ray
  // where the rays are coherent (a pixel's camera rays, their shadow rays towards one light),
  // with the same results as one ray at a time. occluded() skips rays whose `active` is false.
  static constexpr int kPacket = 16;
  void intersect(const Ray* rays, int n, std::optional<Hit>* hits) const;
  void occluded(const Ray* rays, const bool* active, int n, bool* blocked) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace radiant::trace
