#pragma once
// The texture cache (`radiant render --texture-cache MB`): a process-wide limit on the memory
// that image textures' MIP pyramids hold, so that a scene with more texture data than memory
// still renders. Without a limit (the default) every pyramid stays wholly in memory, as it is
// built. With one, each pyramid built afterwards writes its levels larger than one tile to a
// temporary backing file as 64 x 64 texel tiles, and lookups read them back through a shared
// cache of the most recently used tiles (image/tile_cache.h), which gives exactly the values
// the pyramid in memory gives (docs/textures.md, "Texture memory").

#include <cstdint>
#include <optional>
#include <string>

namespace radiant {

class FileOps;

struct TextureCacheSettings {
  std::uint64_t limit_bytes = 0;  // of tiles in memory; 0: no limit, no backing file
  std::string folder;             // of the backing file; empty: $TMPDIR, or else /tmp
  const FileOps* file_ops = nullptr;  // null: the system calls (tests: a disk that fills up)
};

// For the pyramids built from now on; those built before keep their tiles where they are.
// Empties the cache. `file_ops`, when given, must outlive every pyramid built with it.
void set_texture_cache(const TextureCacheSettings& settings);
TextureCacheSettings texture_cache_settings();

struct TextureCacheStats {
  std::uint64_t resident_bytes = 0;  // tiles in memory now: the cache's and those threads hold
  std::uint64_t peak_bytes = 0;      // the most there ever were at once (since the last reset)
  std::uint64_t reads = 0;           // tiles read from the backing file (misses)
};
TextureCacheStats texture_cache_stats();
void reset_texture_cache_peak();  // the peak starts again from what is resident now

// A tile that could not be read back (an I/O error on the backing file) makes lookups in it
// black, and is recorded here as one line naming its texture: a render that saw one must not
// be written (the command line refuses to). Empty while every read has succeeded.
std::optional<std::string> texture_cache_failure();
bool texture_cache_failed();  // the same, as a cheap check for render loops
void clear_texture_cache_failure();  // for tests

}  // namespace radiant
