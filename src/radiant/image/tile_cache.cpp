#include "radiant/image/tile_cache.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <list>
#include <mutex>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "radiant/image/texture_cache_state.h"
#include "radiant/image/tile_file.h"

namespace radiant {

namespace {

constexpr int kMostShards = 16;
// A shard holds at least this many tiles before the cache splits into more shards: fewer
// shards under a small limit keep each one's share from falling below a useful size.
constexpr std::uint64_t kTilesPerShard = 8;

constexpr std::uint64_t kNoBudget = ~std::uint64_t(0);

std::atomic<TileKey> next_key{0};

}  // namespace

Tile::Tile() { texture_cache_state().tile_made(); }
Tile::~Tile() { texture_cache_state().tile_freed(); }

struct TileCache::Shard {
  struct Entry {
    TileKey key;
    std::shared_ptr<const Tile> tile;
  };
  std::mutex mutex;
  std::list<Entry> lru;  // most recently used first
  std::unordered_map<TileKey, std::list<Entry>::iterator> index;
  std::uint64_t bytes = 0, budget = kNoBudget;

  // Takes the least recently used entries out until the shard is within its budget.
  void trim() {
    while (bytes > budget && !lru.empty()) {
      index.erase(lru.back().key);
      lru.pop_back();
      bytes -= kTileBytes;
    }
  }
};

TileCache::TileCache() : shards_(std::make_unique<Shard[]>(kMostShards)) {}
TileCache::~TileCache() = default;

TileCache::Shard& TileCache::shard_of(TileKey key) const {
  // Neighbouring tiles (consecutive keys) go to different shards.
  return shards_[std::size_t(key % std::uint64_t(shard_count_.load(std::memory_order_relaxed)))];
}

void TileCache::set_limit(std::uint64_t bytes) {
  std::vector<std::shared_ptr<const Tile>> evicted;
  std::vector<std::unique_lock<std::mutex>> locks;
  for (int s = 0; s < kMostShards; ++s) locks.emplace_back(shards_[std::size_t(s)].mutex);
  const int count = bytes == 0 ? kMostShards
                               : int(std::clamp<std::uint64_t>(bytes / kTileBytes / kTilesPerShard, 1, kMostShards));
  shard_count_ = count;
  for (int s = 0; s < kMostShards; ++s) {
    Shard& shard = shards_[std::size_t(s)];
    for (Shard::Entry& e : shard.lru) evicted.push_back(std::move(e.tile));
    shard.lru.clear();
    shard.index.clear();
    shard.bytes = 0;
    // The shares add up to at most the limit; one smaller than a tile keeps none.
    shard.budget = bytes == 0 ? kNoBudget : bytes / std::uint64_t(count);
  }
}

std::shared_ptr<const Tile> TileCache::get(TileKey key, const TileSource& source) {
  Shard& shard = shard_of(key);
  {
    const std::lock_guard<std::mutex> lock(shard.mutex);
    if (const auto it = shard.index.find(key); it != shard.index.end()) {
      shard.lru.splice(shard.lru.begin(), shard.lru, it->second);
      return it->second->tile;
    }
  }
  // Read outside the lock: other threads go on hitting the shard meanwhile. Two threads
  // missing the same tile both read it; the second to finish takes the first one's.
  auto tile = std::make_shared<Tile>();
  texture_cache_state().tile_read();
  if (!source.file->read(source.offset, std::as_writable_bytes(std::span(tile->texels)))) {
    const int error = errno;
    texture_cache_state().fail(*source.texture + ": cannot read it back from the texture cache's file in '" +
                               source.file->folder() + "': " + std::strerror(error));
    std::fill(std::begin(tile->texels), std::end(tile->texels), Rgb(0));
    return tile;
  }
  // Every tile let go is freed under the lock, before another thread can evict the one
  // returned: a thread then holds at most that one beyond what its slots keep.
  const std::lock_guard<std::mutex> lock(shard.mutex);
  if (const auto it = shard.index.find(key); it != shard.index.end()) {
    tile.reset();
    return it->second->tile;
  }
  shard.lru.push_front({key, tile});
  shard.index.emplace(key, shard.lru.begin());
  shard.bytes += kTileBytes;
  shard.trim();
  return tile;
}

void TileCache::drop(TileKey begin, TileKey end) {
  for (int s = 0; s < kMostShards; ++s) {
    Shard& shard = shards_[std::size_t(s)];
    std::vector<std::shared_ptr<const Tile>> dropped;
    const std::lock_guard<std::mutex> lock(shard.mutex);
    for (auto it = shard.lru.begin(); it != shard.lru.end();) {
      if (it->key >= begin && it->key < end) {
        dropped.push_back(std::move(it->tile));
        shard.index.erase(it->key);
        shard.bytes -= kTileBytes;
        it = shard.lru.erase(it);
      } else {
        ++it;
      }
    }
  }
}

TileKey TileCache::new_keys(std::uint64_t count) { return next_key.fetch_add(count); }

std::uint64_t TileCache::cached_bytes() const {
  std::uint64_t total = 0;
  for (int s = 0; s < kMostShards; ++s) {
    Shard& shard = shards_[std::size_t(s)];
    const std::lock_guard<std::mutex> lock(shard.mutex);
    total += shard.bytes;
  }
  return total;
}

TileCache& tile_cache() {
  static TileCache* cache = new TileCache;  // never destroyed: pyramids may outlive statics
  return *cache;
}

}  // namespace radiant
