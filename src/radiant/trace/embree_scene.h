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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace radiant::trace
