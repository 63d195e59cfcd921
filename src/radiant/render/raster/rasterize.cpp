#include "radiant/render/raster/rasterize.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "radiant/render/raster/clip.h"
#include "radiant/render/raster/fragment_mask.h"
#include "radiant/render/raster/triangle_setup.h"
#include "radiant/util/huge_page_allocator.h"

namespace radiant::raster {
namespace {

constexpr int kTileSize = 64;
constexpr std::size_t kChunkSize = 32768;  // triangles per setup task: ~2 MiB of setups, one huge page

struct Chunk {
  std::size_t mesh = 0, begin = 0, end = 0;
  std::vector<SetupTriangle, HugePageAllocator<SetupTriangle>> setups;
  std::vector<std::array<Vec3, 3>> weights;  // for clipped triangles
  // Setups binned by tile in compressed-row form: tile t owns items[offsets[t] .. offsets[t+1]).
  std::vector<std::uint32_t> offsets, items;
};

struct TileGrid {
  int columns, rows;
  int count() const { return columns * rows; }
};

void add_setup(Chunk& chunk, const std::array<Vec4, 3>& clip, const std::array<Vec3, 3>* weights,
               std::uint32_t id, int width, int height, bool linear_depth, bool cull_back_faces) {
  SetupTriangle t;
  bool reordered = false;
  if (!setup_triangle(clip, width, height, t, reordered)) return;
  // Screen y runs down, so a triangle wound counter-clockwise as the viewer sees it (its front)
  // comes out clockwise there and is reordered; one left as it is faces away.
  if (!reordered && cull_back_faces) return;
  t.id = id;
  if (linear_depth) {
    // w = 1 everywhere: inv_w holds the depth key instead, (1 - z_ndc) / 2, larger nearer.
    for (int v = 0; v < 3; ++v) t.inv_w[v] = (1 - clip[v].z / clip[v].w) / 2;
    if (reordered) std::swap(t.inv_w[1], t.inv_w[2]);
  }
  if (weights) {
    std::array<Vec3, 3> w = *weights;
    if (reordered) std::swap(w[1], w[2]);
    t.weights_index = static_cast<std::int32_t>(chunk.weights.size());
    chunk.weights.push_back(w);
  } else {
    // An unclipped triangle needs no stored weights even when reordered (every front-facing
    // one is): draw() swaps the two weights itself. For a closed mesh, half of whose
    // triangles face away, that is a fifth less memory written per frame.
    t.weights_index = reordered ? kSwappedWeights : kSourceWeights;
  }
  chunk.setups.push_back(t);
}

void set_up_chunk(Chunk& chunk, const ClipSpaceMesh& mesh, int width, int height, bool clip_far, bool linear_depth,
                  const TileGrid& grid) {
  // Nearly every source triangle yields at most one setup (only clipped ones can yield more),
  // so reserve that much once: growing by push_back would copy the setups several times and
  // touch fresh pages each time, and page faults are a large part of a frame's cost.
  // Capacity that stays unused is never touched, so it costs address space only.
  chunk.setups.reserve(chunk.end - chunk.begin);
  for (std::size_t f = chunk.begin; f < chunk.end; ++f) {
    const auto& tri = mesh.triangles[f];
    const std::array<Vec4, 3> clip = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    const std::uint32_t id = mesh.first_id + static_cast<std::uint32_t>(f);
    const std::uint32_t c0 = outcode(clip[0], clip_far), c1 = outcode(clip[1], clip_far),
                        c2 = outcode(clip[2], clip_far);
    if (c0 & c1 & c2) continue;  // wholly outside one plane
    if ((c0 | c1 | c2) == 0) {
      add_setup(chunk, clip, nullptr, id, width, height, linear_depth, mesh.cull_back_faces);
      continue;
    }
    const ClipPolygon poly = clip_triangle(clip, clip_far);
    for (int i = 1; i + 1 < poly.count; ++i) {  // fan
      const auto& a = poly.vertices[0];
      const auto& b = poly.vertices[i];
      const auto& c = poly.vertices[i + 1];
      const std::array<Vec3, 3> w = {a.weights, b.weights, c.weights};
      add_setup(chunk, {a.position, b.position, c.position}, &w, id, width, height, linear_depth, mesh.cull_back_faces);
    }
  }
  // Counting sort of (tile, setup) pairs.
  chunk.offsets.assign(std::size_t(grid.count()) + 1, 0);
  auto for_each_tile = [&](const SetupTriangle& t, auto&& fn) {
    for (int ty = t.min_y / kTileSize; ty <= t.max_y / kTileSize; ++ty)
      for (int tx = t.min_x / kTileSize; tx <= t.max_x / kTileSize; ++tx) fn(ty * grid.columns + tx);
  };
  for (const auto& t : chunk.setups) for_each_tile(t, [&](int tile) { ++chunk.offsets[tile + 1]; });
  for (int i = 0; i < grid.count(); ++i) chunk.offsets[i + 1] += chunk.offsets[i];
  chunk.items.resize(chunk.offsets.back());
  std::vector<std::uint32_t> cursor(chunk.offsets.begin(), chunk.offsets.end() - 1);
  for (std::uint32_t s = 0; s < chunk.setups.size(); ++s)
    for_each_tile(chunk.setups[s], [&](int tile) { chunk.items[cursor[tile]++] = s; });
}

// Scan-converts one triangle within one tile's pixel rectangle. `weights` are the clipped
// triangle's source weights, or null when t.weights_index says they are the source's own.
// kLinearDepth (an orthographic view, w = 1): t.inv_w holds depth keys, interpolated as they
// are, and the weights are the screen-space barycentrics themselves.
// kMasked: `mask` may discard fragments (triangle t.id - first_id of its mesh).
template <bool kLinearDepth, bool kMasked, bool kDepthOnly = false>
void draw(const SetupTriangle& t, const std::array<Vec3, 3>* weights, int x0, int y0, int x1, int y1,
          VisibilityBuffer& vis, const FragmentMask* mask = nullptr, std::uint32_t first_id = 0) {
  const int min_x = std::max(x0, t.min_x), max_x = std::min(x1, t.max_x);
  const int min_y = std::max(y0, t.min_y), max_y = std::min(y1, t.max_y);
  if (min_x > max_x || min_y > max_y) return;
  const EdgeFunction e[3] = {edge_function(t, 0), edge_function(t, 1), edge_function(t, 2)};
  const float inv_area = 1.0f / float(t.double_area);
  const std::int64_t half = kSubpixelOne / 2;
  for (int y = min_y; y <= max_y; ++y) {
    const std::int64_t py = y * kSubpixelOne + half, px = min_x * kSubpixelOne + half;
    std::int64_t v0 = e[0].at(px, py) + t.bias[0];
    std::int64_t v1 = e[1].at(px, py) + t.bias[1];
    std::int64_t v2 = e[2].at(px, py) + t.bias[2];
    const std::int64_t s0 = e[0].a * kSubpixelOne, s1 = e[1].a * kSubpixelOne, s2 = e[2].a * kSubpixelOne;
    std::size_t index = vis.index(min_x, y);
    for (int x = min_x; x <= max_x; ++x, ++index, v0 += s0, v1 += s1, v2 += s2) {
      if ((v0 | v1 | v2) < 0) continue;
      const float b0 = float(v0) * inv_area, b1 = float(v1) * inv_area, b2 = float(v2) * inv_area;
      const float p0 = kLinearDepth ? b0 : b0 * t.inv_w[0], p1 = kLinearDepth ? b1 : b1 * t.inv_w[1],
                  p2 = kLinearDepth ? b2 : b2 * t.inv_w[2];
      const float inv_w = kLinearDepth ? b0 * t.inv_w[0] + b1 * t.inv_w[1] + b2 * t.inv_w[2] : p0 + p1 + p2;
      if (!(inv_w > vis.inv_w[index])) continue;
      if constexpr (kDepthOnly && !kMasked) {
        vis.inv_w[index] = inv_w;
        continue;
      }
      const float norm = kLinearDepth ? 1.0f : 1.0f / inv_w;
      Vec2 w12;
      if (weights) {
        const Vec3 w = (*weights)[0] * (p0 * norm) + (*weights)[1] * (p1 * norm) + (*weights)[2] * (p2 * norm);
        w12 = {w.y, w.z};
      } else if (t.weights_index == kSwappedWeights) {
        // Exactly what the weights (1,0,0), (0,0,1), (0,1,0) would give: the products with
        // 0 and 1 and the sums with +0 are exact.
        w12 = {p2 * norm, p1 * norm};
      } else {
        w12 = {p1 * norm, p2 * norm};
      }
      if constexpr (kMasked)
        if (!mask->keeps(t.id - first_id, w12, x, y)) continue;
      vis.inv_w[index] = inv_w;
      if constexpr (kDepthOnly) continue;
      vis.primitive[index] = t.id;
      vis.weights[index] = w12;
    }
  }
}

// Depth only, unmasked, perspective (the shadow passes): 8 x 8 blocks wholly inside the
// triangle take 1/w, affine in screen space, from its plane without edge tests, in a loop of a
// max per texel that the compiler vectorises; blocks on an edge go texel by texel. A frame's
// 80 shadow maps of 512^2 were most of a fresh shadowed frame, nearly all of it such blocks.
void draw_depth(const SetupTriangle& t, int x0, int y0, int x1, int y1, VisibilityBuffer& vis) {
  constexpr int kBlock = 8;
  const int min_x = std::max(x0, t.min_x), max_x = std::min(x1, t.max_x);
  const int min_y = std::max(y0, t.min_y), max_y = std::min(y1, t.max_y);
  if (min_x > max_x || min_y > max_y) return;
  const EdgeFunction e[3] = {edge_function(t, 0), edge_function(t, 1), edge_function(t, 2)};
  const double inv_area = 1.0 / double(t.double_area);
  const std::int64_t half = kSubpixelOne / 2;
  // Per corner of a block, which edges it is inside of (bit i: edge i).
  auto inside = [&](int x, int y) {
    const std::int64_t px = x * kSubpixelOne + half, py = y * kSubpixelOne + half;
    return (e[0].at(px, py) + t.bias[0] >= 0 ? 1 : 0) | (e[1].at(px, py) + t.bias[1] >= 0 ? 2 : 0) |
           (e[2].at(px, py) + t.bias[2] >= 0 ? 4 : 0);
  };
  double step_x = 0, step_y = 0;
  for (int i = 0; i < 3; ++i) {
    step_x += double(e[i].a * kSubpixelOne) * inv_area * t.inv_w[i];
    step_y += double(e[i].b * kSubpixelOne) * inv_area * t.inv_w[i];
  }
  for (int by = min_y; by <= max_y; by += kBlock)
    for (int bx = min_x; bx <= max_x; bx += kBlock) {
      const int ex = std::min(bx + kBlock - 1, max_x), ey = std::min(by + kBlock - 1, max_y);
      // The edge functions are affine: inside an edge at the four corners is inside it over
      // the block, outside at all four is outside.
      const int c0 = inside(bx, by), c1 = inside(ex, by), c2 = inside(bx, ey), c3 = inside(ex, ey);
      if ((c0 | c1 | c2 | c3) != 7) continue;  // wholly outside one edge
      if ((c0 & c1 & c2 & c3) != 7) {
        draw<false, false, true>(t, nullptr, bx, by, ex, ey, vis);
        continue;
      }
      const std::int64_t px = bx * kSubpixelOne + half, py = by * kSubpixelOne + half;
      double corner = 0;
      for (int i = 0; i < 3; ++i) corner += double(e[i].at(px, py) + t.bias[i]) * inv_area * t.inv_w[i];
      for (int y = by; y <= ey; ++y) {
        const double row = corner + double(y - by) * step_y;
        float* depth = vis.inv_w.data() + vis.index(bx, y);
        for (int k = 0; k <= ex - bx; ++k) depth[k] = std::max(depth[k], float(row + double(k) * step_x));
      }
    }
}

}  // namespace

struct RasterizeScratch::Storage {
  VisibilityBuffer vis;
  std::vector<Chunk> chunks;
};

RasterizeScratch::RasterizeScratch() : storage_(std::make_unique<Storage>()) {}
RasterizeScratch::~RasterizeScratch() = default;

VisibilityBuffer rasterize(std::span<const ClipSpaceMesh> meshes, int width, int height,
                           const RasterizeOptions& options) {
  RasterizeScratch scratch;
  rasterize(meshes, width, height, options, scratch);
  return std::move(scratch.storage().vis);
}

const VisibilityBuffer& rasterize(std::span<const ClipSpaceMesh> meshes, int width, int height,
                                  const RasterizeOptions& options, RasterizeScratch& scratch) {
  RasterizeScratch::Storage& storage = scratch.storage();
  VisibilityBuffer& vis = storage.vis;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  vis.width = width;
  vis.height = height;
  vis.inv_w.resize(pixels);
  vis.primitive.resize(options.depth_only ? 0 : pixels);
  vis.weights.resize(options.depth_only ? 0 : pixels);
  // Cleared in parallel, in rows: the memory is touched already from the last frame.
  tbb::parallel_for(0, height, [&](int y) {
    const std::size_t row = std::size_t(y) * std::size_t(width);
    std::fill_n(vis.inv_w.begin() + std::ptrdiff_t(row), width, 0.0f);
    if (!options.depth_only) std::fill_n(vis.primitive.begin() + std::ptrdiff_t(row), width, kNoPrimitive);
  });
  const TileGrid grid{(width + kTileSize - 1) / kTileSize, (height + kTileSize - 1) / kTileSize};

  // The chunks keep their vectors' capacity from the last frame.
  std::vector<Chunk>& chunks = storage.chunks;
  std::size_t count = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t b = 0; b < meshes[m].triangles.size(); b += kChunkSize) {
      if (count == chunks.size()) chunks.emplace_back();
      Chunk& c = chunks[count++];
      c.mesh = m;
      c.begin = b;
      c.end = std::min(b + kChunkSize, meshes[m].triangles.size());
      c.setups.clear();
      c.weights.clear();
    }
  chunks.resize(count);

  tbb::parallel_for(std::size_t(0), chunks.size(), [&](std::size_t i) {
    set_up_chunk(chunks[i], meshes[chunks[i].mesh], width, height, options.clip_far, options.linear_depth, grid);
  });

  tbb::parallel_for(0, grid.count(), [&](int tile) {
    const int tx = tile % grid.columns, ty = tile / grid.columns;
    const int x0 = tx * kTileSize, y0 = ty * kTileSize;
    const int x1 = std::min(width, x0 + kTileSize) - 1, y1 = std::min(height, y0 + kTileSize) - 1;
    for (const Chunk& c : chunks)
      for (std::uint32_t k = c.offsets[tile]; k < c.offsets[tile + 1]; ++k) {
        const SetupTriangle& t = c.setups[c.items[k]];
        const std::array<Vec3, 3>* w = t.weights_index >= 0 ? &c.weights[t.weights_index] : nullptr;
        const ClipSpaceMesh& mesh = meshes[c.mesh];
        if (mesh.mask) {
          if (options.depth_only) {
            if (options.linear_depth) draw<true, true, true>(t, w, x0, y0, x1, y1, vis, mesh.mask, mesh.first_id);
            else draw<false, true, true>(t, w, x0, y0, x1, y1, vis, mesh.mask, mesh.first_id);
          } else if (options.linear_depth) {
            draw<true, true>(t, w, x0, y0, x1, y1, vis, mesh.mask, mesh.first_id);
          } else {
            draw<false, true>(t, w, x0, y0, x1, y1, vis, mesh.mask, mesh.first_id);
          }
        } else if (options.depth_only) {
          if (options.linear_depth) draw<true, false, true>(t, w, x0, y0, x1, y1, vis);
          else draw_depth(t, x0, y0, x1, y1, vis);
        } else if (options.linear_depth) {
          draw<true, false>(t, w, x0, y0, x1, y1, vis);
        } else {
          draw<false, false>(t, w, x0, y0, x1, y1, vis);
        }
      }
  });
  return vis;
}

}  // namespace radiant::raster
