#pragma once
// What the texture cache reports (image/texture_cache.h), kept by the code that makes, reads
// and frees tiles, and the backing file new pyramids write to. Internal to image/.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace radiant {

class TileFile;

class TextureCacheState {
 public:
  void tile_made();
  void tile_freed();
  void tile_read() { reads_.fetch_add(1, std::memory_order_relaxed); }
  void fail(const std::string& message);  // the first failure is kept

  std::uint64_t resident() const { return resident_.load(); }
  std::uint64_t peak() const { return peak_.load(); }
  std::uint64_t reads() const { return reads_.load(); }
  void reset_peak() { peak_.store(resident_.load()); }
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  std::string failure() const;
  void clear_failure();

 private:
  std::atomic<std::uint64_t> resident_{0}, peak_{0}, reads_{0};
  std::atomic<bool> failed_{false};
  mutable std::mutex mutex_;
  std::string failure_;
};

// Never destroyed: tiles held by threads and by the cache may outlive every static object.
TextureCacheState& texture_cache_state();

// The file new pyramids write their tiles to under the current settings, made on first use
// (and again after the settings change). Throws std::runtime_error naming the folder when it
// cannot be made.
std::shared_ptr<TileFile> current_tile_file();

}  // namespace radiant
