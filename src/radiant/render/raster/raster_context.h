#pragma once
// A rasterizer that draws frame after frame (a viewer, a camera path, a benchmark's steady
// state) keeps its buffers between frames in a RasterContext: the visibility buffer, the
// triangle setups and tile bins, the clip-space vertices, the pre-shaded colours, the film, and
// the shadow maps while the lights and the geometry stay where they are.
// Fresh memory costs a page fault per 4 KiB on first touch, which was a third of a frame of a
// 1M-triangle mesh at 1080p; reused memory costs nothing. raster::render() is a context used
// once.

#include <memory>

#include "radiant/image/film.h"
#include "radiant/render/raster/raster_renderer.h"

namespace radiant::raster {

class RasterContext {
 public:
  RasterContext();
  ~RasterContext();
  RasterContext(const RasterContext&) = delete;
  RasterContext& operator=(const RasterContext&) = delete;

  // One frame of `scene` as its camera sees it; the film stays valid until the next call.
  const Film& render(const Scene& scene, const RasterOptions& options);
  // The last frame's film, moved out (the next frame allocates a new one).
  Film take();
  // What the context learnt about the scene's meshes (which are closed, for culling) and the
  // shadow maps it drew are keyed by the meshes' and materials' storage (and the lights'
  // positions): call this after changing a mesh's positions or triangles, or a material's
  // opacity, in place.
  void forget_meshes();

  struct Storage;

 private:
  std::unique_ptr<Storage> storage_;
};

}  // namespace radiant::raster
