#include "radiant/image/tiled_levels.h"

#include <algorithm>
#include <span>
#include <stdexcept>

#include "radiant/image/texture_cache_state.h"
#include "radiant/image/tile_file.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const std::string& texture, const std::exception& e) {
  throw std::runtime_error(texture + ": " + e.what());
}

}  // namespace

TiledLevels::TiledLevels(const std::vector<Size>& sizes, std::string_view texture)
    : texture_(texture.empty() ? std::string("a texture") : "texture '" + std::string(texture) + "'") {
  for (const Size& s : sizes) {
    // Tile i starts at texel 63 i: enough tiles that the last starts at or before the last
    // texel (a level of 64 has two, the second holding one column).
    const Level l{s.width, s.height, (s.width - 1) / kTileStep + 1, (s.height - 1) / kTileStep + 1, tiles_};
    tiles_ += std::uint64_t(l.tiles_x) * std::uint64_t(l.tiles_y);
    levels_.push_back(l);
  }
  try {
    file_ = current_tile_file();
  } catch (const std::exception& e) {
    fail(texture_, e);
  }
  offset_ = file_->reserve(tiles_ * kTileBytes);
  first_key_ = TileCache::new_keys(tiles_);
}

TiledLevels::~TiledLevels() {
  tile_cache().drop(first_key_, first_key_ + tiles_);
  file_->release(offset_, tiles_ * kTileBytes);
}

void TiledLevels::write(int level, const Film& image) const {
  const Level& l = levels_[std::size_t(level)];
  // One row of tiles at a time: what is on disk is exactly what a tile holds in memory, the
  // texels beyond the level's last row and column zero (never read).
  std::vector<Rgb> row(std::size_t(l.tiles_x) * kTileTexels);
  for (int ty = 0; ty < l.tiles_y; ++ty) {
    std::fill(row.begin(), row.end(), Rgb(0));
    const int y0 = ty * kTileStep, rows = std::min(kTileSide, l.height - y0);
    for (int tx = 0; tx < l.tiles_x; ++tx) {
      Rgb* tile = row.data() + std::size_t(tx) * kTileTexels;
      const int x0 = tx * kTileStep, columns = std::min(kTileSide, l.width - x0);
      for (int y = 0; y < rows; ++y) std::copy_n(&image.at(x0, y0 + y), columns, tile + std::size_t(y) * kTileSide);
    }
    const std::uint64_t first = l.first + std::uint64_t(ty) * std::uint64_t(l.tiles_x);
    try {
      file_->write(offset_ + first * kTileBytes, std::as_bytes(std::span(row)));
    } catch (const std::exception& e) {
      fail(texture_, e);
    }
  }
}

void TiledLevels::fetch(int slot, std::uint64_t index) const {
  ThreadTiles& mine = thread_tiles;
  // Let the old tile go first, so that a thread never holds more than one per slot.
  mine.key[slot] = ~TileKey(0);
  mine.tile[slot].reset();
  mine.tile[slot] = tile_cache().get(first_key_ + index, {file_.get(), offset_ + index * kTileBytes, &texture_});
  mine.key[slot] = first_key_ + index;
}

}  // namespace radiant
