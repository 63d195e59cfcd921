#pragma once
// The finest levels of one pyramid, kept out of memory under a texture cache limit
// (image/texture_cache.h): written once to the backing file as tiles, read back through the
// process's tile cache (image/tile_cache.h). Each thread keeps the last tile it read of even
// and of odd levels (a trilinear lookup reads two neighbouring levels), so that lookups near
// the last one cost no lock; that is what threads hold beyond the cache's limit.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/image/film.h"
#include "radiant/image/tile_cache.h"

namespace radiant {

class TileFile;

// What each thread holds: the last tile it read of an even and of an odd level.
struct ThreadTiles {
  TileKey key[2] = {~TileKey(0), ~TileKey(0)};
  std::shared_ptr<const Tile> tile[2];
};
inline thread_local ThreadTiles thread_tiles;

class TiledLevels {
 public:
  struct Size {
    int width, height;
  };
  // Room in the backing file for levels of these sizes, finest first; `texture` names them in
  // errors. Throws std::runtime_error naming the texture when the file cannot be made.
  TiledLevels(const std::vector<Size>& sizes, std::string_view texture);
  ~TiledLevels();  // their tiles leave the cache and their space the file
  TiledLevels(const TiledLevels&) = delete;
  TiledLevels& operator=(const TiledLevels&) = delete;

  // Writes level `level` (of the size given for it). Throws std::runtime_error naming the
  // texture and the system's reason when it cannot be written (a full disk).
  void write(int level, const Film& image) const;

  // Texel (x, y) of `level`, inside it.
  Rgb texel(int level, int x, int y) const {
    const Level& l = levels_[std::size_t(level)];
    const int tx = x / kTileStep, ty = y / kTileStep;
    return tile(level, l.first + std::uint64_t(ty) * std::uint64_t(l.tiles_x) + std::uint64_t(tx))
        .texels[std::size_t(y - ty * kTileStep) * kTileSide + std::size_t(x - tx * kTileStep)];
  }
  // The texels (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1) of `level`, all inside it: one
  // tile holds them all.
  void block(int level, int x, int y, Rgb out[4]) const {
    const Level& l = levels_[std::size_t(level)];
    const int tx = x / kTileStep, ty = y / kTileStep;
    const Tile& t = tile(level, l.first + std::uint64_t(ty) * std::uint64_t(l.tiles_x) + std::uint64_t(tx));
    const Rgb* row = t.texels + std::size_t(y - ty * kTileStep) * kTileSide + std::size_t(x - tx * kTileStep);
    out[0] = row[0];
    out[1] = row[1];
    out[2] = row[kTileSide];
    out[3] = row[kTileSide + 1];
  }

 private:
  struct Level {
    int width, height, tiles_x, tiles_y;
    std::uint64_t first;  // its first tile's number among this pyramid's
  };
  // Tile `index` of the pyramid, valid until this thread reads another of a level of the
  // same parity.
  const Tile& tile(int level, std::uint64_t index) const {
    ThreadTiles& mine = thread_tiles;
    const int slot = level & 1;
    if (mine.key[slot] != first_key_ + index) fetch(slot, index);
    return *mine.tile[slot];
  }
  void fetch(int slot, std::uint64_t index) const;

  std::vector<Level> levels_;
  std::uint64_t tiles_ = 0;   // in all
  TileKey first_key_ = 0;     // the cache's key of tile 0
  std::uint64_t offset_ = 0;  // of tile 0 in the file
  std::shared_ptr<TileFile> file_;
  std::string texture_;  // "texture 'NAME'", for messages
};

}  // namespace radiant
