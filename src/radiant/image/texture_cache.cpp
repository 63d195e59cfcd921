#include "radiant/image/texture_cache.h"

#include <cstdlib>

#include "radiant/image/atomic_write.h"
#include "radiant/image/texture_cache_state.h"
#include "radiant/image/tile_cache.h"
#include "radiant/image/tile_file.h"

namespace radiant {

namespace {

struct Settings {
  std::mutex mutex;
  TextureCacheSettings settings;
  std::shared_ptr<TileFile> file;  // for pyramids built under `settings`; made on first use
};

Settings& current() {
  static Settings* s = new Settings;  // never destroyed, as the state
  return *s;
}

std::string folder_of(const TextureCacheSettings& s) {
  if (!s.folder.empty()) return s.folder;
  const char* tmp = std::getenv("TMPDIR");
  return tmp && *tmp ? tmp : "/tmp";
}

}  // namespace

void TextureCacheState::tile_made() {
  const std::uint64_t now = resident_.fetch_add(kTileBytes, std::memory_order_relaxed) + kTileBytes;
  std::uint64_t peak = peak_.load(std::memory_order_relaxed);
  while (now > peak && !peak_.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

void TextureCacheState::tile_freed() { resident_.fetch_sub(kTileBytes, std::memory_order_relaxed); }

void TextureCacheState::fail(const std::string& message) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (failed_.load()) return;
  failure_ = message;
  failed_.store(true);
}

std::string TextureCacheState::failure() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

void TextureCacheState::clear_failure() {
  const std::lock_guard<std::mutex> lock(mutex_);
  failure_.clear();
  failed_.store(false);
}

TextureCacheState& texture_cache_state() {
  static TextureCacheState* state = new TextureCacheState;
  return *state;
}

std::shared_ptr<TileFile> current_tile_file() {
  Settings& s = current();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.file)
    s.file = std::make_shared<TileFile>(folder_of(s.settings), s.settings.file_ops ? *s.settings.file_ops : system_file_ops());
  return s.file;
}

void set_texture_cache(const TextureCacheSettings& settings) {
  Settings& s = current();
  {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.settings = settings;
    s.file.reset();  // the pyramids built so far keep theirs
  }
  tile_cache().set_limit(settings.limit_bytes);
}

TextureCacheSettings texture_cache_settings() {
  Settings& s = current();
  const std::lock_guard<std::mutex> lock(s.mutex);
  return s.settings;
}

TextureCacheStats texture_cache_stats() {
  const TextureCacheState& state = texture_cache_state();
  return {state.resident(), state.peak(), state.reads()};
}

void reset_texture_cache_peak() { texture_cache_state().reset_peak(); }

std::optional<std::string> texture_cache_failure() {
  if (!texture_cache_state().failed()) return std::nullopt;
  return texture_cache_state().failure();
}

bool texture_cache_failed() { return texture_cache_state().failed(); }

void clear_texture_cache_failure() { texture_cache_state().clear_failure(); }

}  // namespace radiant
