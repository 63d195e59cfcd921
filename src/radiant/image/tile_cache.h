#pragma once
// The tiles of pyramid levels kept out of memory (image/texture_cache.h) and the cache that
// holds the most recently used of them: one per process, shared by every texture and thread.
//
// A tile is 64 x 64 texels of one level; neighbouring tiles overlap by one texel (tile (i, j)
// starts at texel (63 i, 63 j)), so the 2 x 2 texels of any bilinear lookup inside a level lie
// in one tile. Tiles are handed out as shared_ptr: evicting one never frees it under a thread
// that is reading it. The cache is sharded by tile, each shard a mutex-guarded LRU list with
// its share of the limit, so what the shards hold never exceeds the limit; the tiles threads
// keep beyond it are bounded by the readers (image/tiled_levels.h keeps two per thread).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "radiant/color/rgb.h"

namespace radiant {

class TileFile;

inline constexpr int kTileSide = 64;                // texels along a tile's side
inline constexpr int kTileStep = kTileSide - 1;     // texels from one tile's start to the next's
inline constexpr std::size_t kTileTexels = std::size_t(kTileSide) * kTileSide;
inline constexpr std::size_t kTileBytes = kTileTexels * sizeof(Rgb);  // 48 KiB, 12 pages on disk

// One tile in memory. Creating and destroying one keeps the count of resident bytes, so that
// the figure covers tiles threads hold after the cache has let them go.
struct Tile {
  Tile();
  ~Tile();
  Tile(const Tile&) = delete;
  Tile& operator=(const Tile&) = delete;
  Rgb texels[kTileTexels];  // row-major
};
static_assert(sizeof(Rgb) == 12 && sizeof(Tile) == kTileBytes, "tiles are stored as they are in memory");

// A tile's name in the cache: unique for the life of the process (never reused, so an entry
// of a texture that is gone can never be taken for another's).
using TileKey = std::uint64_t;

// Where a tile is on disk, to read it on a miss; `texture` ("texture 'NAME'") names it in a
// failure.
struct TileSource {
  const TileFile* file = nullptr;
  std::uint64_t offset = 0;
  const std::string* texture = nullptr;
};

class TileCache {
 public:
  TileCache();
  ~TileCache();
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  // The most bytes of tiles the cache keeps (0: no limit). Empties it.
  void set_limit(std::uint64_t bytes);
  // The tile `key`: from the cache, or read from `source` and kept, the least recently used
  // tiles of its shard making room. A tile that cannot be read comes back black, is not kept,
  // and is recorded as the texture cache's failure.
  std::shared_ptr<const Tile> get(TileKey key, const TileSource& source);
  // Forgets the tiles [begin, end) (their texture is gone).
  void drop(TileKey begin, TileKey end);
  // `count` new keys, the first returned.
  static TileKey new_keys(std::uint64_t count);
  std::uint64_t cached_bytes() const;  // what the shards hold, without the tiles threads keep

 private:
  struct Shard;
  Shard& shard_of(TileKey key) const;
  std::unique_ptr<Shard[]> shards_;
  std::atomic<int> shard_count_{16};  // shards in use; the rest stay empty
};

// The process's cache.
TileCache& tile_cache();

}  // namespace radiant
