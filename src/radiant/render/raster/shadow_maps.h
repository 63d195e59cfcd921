#pragma once
// Shadows for the rasterizer (Williams 1978): one depth map per delta source, drawn by the same
// rasterizer from the source's position.
//   point and spot lights: a cube of six 90-degree faces around the source;
//   distant lights: one face seen from a point far up the light's direction, a nearly parallel
//   projection (a true orthographic one would make the rasterizer's depth, 1/w, constant).
// A receiver is lit where its depth from the source is no further than what the map holds.
// Depths are kept in 16 bits (half the bytes that every frame's lookups pull from memory): a
// depth code is the float bit pattern of the face's largest possible 1/w (its nearest depth)
// less that of the depth's 1/w, shifted right until the face's range fits. It grows with
// distance, and roughly as its logarithm (a float's bits are about 2^23 log2 of it), so its
// relative step is the same near and far: 2^-12 = 2.4e-4 for a source inside the scene (14
// octaves from its near plane, 1e-4 of the scene's radius, to the far side), 2^-14 or finer
// for one outside it; the 1.5-texel offset is 2.9e-3 at 1024 texels (a lone light's default),
// 3.7e-4 at 8192. A texel's code rounds up (away from the source) and a receiver's down:
// rounding may light an occluder within a step or two of its receiver, and never shadows
// what exact 1/w would light.
// Against self-shadowing "acne" the receiver is first moved off its surface, along its normal,
// by a texel and a half at its distance; 2 x 2 percentage-closer filtering (bilinear weights of
// the four nearest depth tests) softens the texel steps of the shadow's edge.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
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

  // What the maps depend on: the meshes' storage and a hash of their positions, triangles,
  // uvs and materials; the materials' and textures' storage (not the textures' texels: a caller
  // that edits an opacity mask's image in place must say so, as RasterContext::forget_meshes
  // does); where the sources are and which way they face; the resolution. Equal keys draw
  // equal maps, so a frame loop keeps its maps while only the camera moves.
  struct Key {
    std::vector<const void*> storage;
    std::vector<std::size_t> sizes;
    std::uint64_t contents = 0;
    std::vector<float> sources;
    int resolution = 0;
    bool operator==(const Key&) const = default;
  };
  static Key key_of(const Scene& scene, const DeltaLights& lights, int resolution);

  // The fraction of source `index` (counted as DeltaLights::for_each_sample counts: points,
  // then distants, then spots) that reaches p, whose geometric normal is ng.
  float visibility(std::size_t index, Vec3 p, Vec3 ng) const;
  // The same for n sources at once: out[i] for sources[i].
  void visibility(const std::uint32_t* sources, int n, Vec3 p, Vec3 ng, float* out) const;

 private:
  // Rows of the face's view-projection with the viewport folded in: a point p's continuous
  // texel coordinates are (dot(to_x, p), dot(to_y, p)) / dot(to_w, p) (texel centres at
  // integers, row 0 at the top, as the rasterizer's), its 1/w one over the last.
  struct Projection {
    float to_x[4], to_y[4], to_w[4];
  };
  struct Face {
    Projection projection;
    int size = 0;              // texels along a side; 0 where nothing was drawn
    std::size_t offset = 0;    // where its size^2 depth codes (row by row) start in the atlas
    std::int32_t depth_top = 0;  // the bit pattern of the largest 1/w drawn
    int depth_shift = 0;         // code = (depth_top - bits(1/w)) >> depth_shift
  };
  struct Source {
    Vec3 position;  // for distant lights the far-away viewpoint
    bool cube = true;
    float texel_per_depth = 0;  // a texel's width at unit distance, 2 tan(fov / 2) / resolution
    int face_size = 0;          // texels along each drawn face's side
    std::vector<Face> faces;  // 6 (+x, -x, +y, -y, +z, -z) or 1
  };
  // A face to draw once the atlas is allocated; cube_face: which of a cube's, or -1.
  struct View {
    Vec3 eye, forward, up;
    float fov, near;
    float nearest, farthest;  // no drawn point lies nearer or further along `forward` (the codes' range)
    int cube_face = -1;
  };
  // A cube face's texel coordinates from e = receiver - source, whose major axis the face is:
  // tx = half (u_sign e[u_axis]) / |e_major| + half - 1/2, ty likewise with v; read off the
  // projection the face was drawn with (the same for every cube).
  struct CubeAxes {
    int u_axis = 0, v_axis = 0;
    float u_sign = 0, v_sign = 0;
  };
  void draw(const Scene& scene, const View& view, Face& face);
  void encode_depths(std::span<const float> inv_w, float near, float far, Face& face);
  float lookup(const Face& face, Vec3 p) const;
  // The code of a receiver whose 1/w is `receiver`: lit by texels whose code is at least this
  // (kNothingDrawn where nothing was drawn).
  static constexpr int kNothingDrawn = 65535;
  static int receiver_code(const Face& face, float receiver);
  float visible(std::size_t index, Vec3 p, Vec3 ng) const;  // visibility(), inlined into the batch
  // The 2 x 2 texels' codes from (x0, y0), clamped to the face; `valid` is visible4's lane
  // flag (1 where the lane has a map, which texels_at leaves to the caller).
  struct Texels {
    int t00 = kNothingDrawn, t10 = kNothingDrawn, t01 = kNothingDrawn, t11 = kNothingDrawn;
    float valid = 0;
  };
  Texels texels_at(const Face& face, int x0, int y0) const;
  // The depth test of a face at continuous texel coordinates (tx, ty), clamped, against the
  // receiver's code, filtered bilinearly (percentage closer).
  float filtered_test(const Face& face, float tx, float ty, int receiver) const;
  // Four cube sources at once (SSE2): out[0..3].
  void visible4(const std::uint32_t* sources, Vec3 p, Vec3 ng, float* out) const;
  // Eight at once (AVX2, where the processor has it: shadow_maps_avx2.cpp), from lanes_.
  void visible8(const std::uint32_t* sources, Vec3 p, Vec3 ng, float* out) const;
  void build_lanes();

  // The sources as arrays, for visible8: per source (padded with eight more, so that eight
  // from any source load in bounds), and per source and cube face (6 source + face). A cube's
  // faces share their depth codes' top and shift (one near plane, one range).
  struct Lanes {
    std::vector<float> x, y, z, texel_per_depth, half, last;
    std::vector<std::int32_t> size, depth_top, depth_shift;
    std::vector<std::int32_t> face_offset;  // -1 where no map was drawn
    bool usable = false;  // AVX2, and an atlas that 32-bit texel indices reach
  };
  Lanes lanes_;

  CubeAxes cube_axes_[6];
  int resolution_;
  std::vector<Source> sources_;
  // Every face's depth codes in one allocation of huge pages (80 maps in small pages cost a
  // page fault per 4 KiB, which was most of a frame), one code of padding at the end: the AVX2
  // lookups read each texel with its right-hand neighbour in one 32-bit load.
  struct AtlasDeleter {
    std::size_t count;  // no default member initialiser: unique_ptr needs the deleter default-constructible here
    void operator()(std::uint16_t* p) const { HugePageAllocator<std::uint16_t>().deallocate(p, count); }
  };
  std::unique_ptr<std::uint16_t[], AtlasDeleter> atlas_;
  // Shared by every face while the maps are drawn: the masks, the clip-space vertices and the
  // rasterizer's setups and bins (a fresh visibility buffer per face was most of the time).
  std::vector<FragmentMask> masks_;
  std::vector<std::vector<Vec4>> clip_;
  std::unique_ptr<RasterizeScratch> scratch_;
};

}  // namespace radiant::raster
