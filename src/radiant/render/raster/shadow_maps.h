#pragma once
// Shadows for the rasterizer (Williams 1978): one depth map per delta source, drawn by the same
// rasterizer from the source's position.
//   point and spot lights: a cube of six 90-degree faces around the source;
//   distant lights: one face seen from a point far up the light's direction, a nearly parallel
//   projection (a true orthographic one would make the rasterizer's depth, 1/w, constant).
// A receiver is lit where its depth from the source is no further than what the map holds.
// Against self-shadowing "acne" the receiver is first moved off its surface, along its normal,
// by a texel and a half at its distance; 2 x 2 percentage-closer filtering (bilinear weights of
// the four nearest depth tests) softens the texel steps of the shadow's edge.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "radiant/light/delta_lights.h"
#include "radiant/render/raster/fragment_mask.h"
#include "radiant/render/raster/rasterize.h"
#include "radiant/math/transform.h"
#include "radiant/util/huge_page_allocator.h"
#include "radiant/scene/scene.h"

namespace radiant::raster {

class ShadowMaps {
 public:
  // `resolution`: texels along a side of the maps of the point sources that stand for an area
  // light; a lone point or spot light's cube faces and a distant light's single map (which spans
  // the whole scene) get twice as many.
  ShadowMaps(const Scene& scene, const DeltaLights& lights, int resolution);

  // The bytes the maps of these lights will hold, without drawing them (for a memory estimate).
  static std::uint64_t bytes_needed(const DeltaLights& lights, int resolution);

  // The fraction of source `index` (counted as DeltaLights::for_each_sample counts: points,
  // then distants, then spots) that reaches p, whose geometric normal is ng.
  float visibility(std::size_t index, Vec3 p, Vec3 ng) const;

 private:
  struct Face {
    Mat4 view_projection;
    int size = 0;              // texels along a side
    // size^2, 0 where nothing was drawn: the rasterizer's own depth buffer, swapped out of the
    // shared scratch without a copy (the scratch then allocates afresh for the next face).
    std::vector<float, HugePageAllocator<float>> inv_w;
  };
  struct Source {
    Vec3 position;  // for distant lights the far-away viewpoint
    bool cube = true;
    float texel_per_depth = 0;  // a texel's width at unit distance, 2 tan(fov / 2) / resolution
    std::vector<Face> faces;  // 6 (+x, -x, +y, -y, +z, -z) or 1
  };
  Face draw(const Scene& scene, Vec3 eye, Vec3 forward, Vec3 up, float fov, float near, int size);
  float lookup(const Face& face, Vec3 p) const;

  int resolution_;
  std::vector<Source> sources_;
  // Shared by every face while the maps are drawn: the masks, the clip-space vertices and the
  // rasterizer's setups and bins (a fresh visibility buffer per face was most of the time).
  std::vector<FragmentMask> masks_;
  std::vector<std::vector<Vec4>> clip_;
  std::unique_ptr<RasterizeScratch> scratch_;
};

}  // namespace radiant::raster
