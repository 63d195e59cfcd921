#pragma once
// The texture cache's backing file: the tiles of every pyramid level written out of memory
// (image/texture_cache.h), each pyramid in its own stretch. The file has no name from the
// moment it is open (O_TMPFILE, or a name unlinked at once where the filesystem lacks that),
// so nothing is left behind however the process ends, and the system takes it back when the
// last texture that uses it is gone.

#include <atomic>
#include <cstdint>
#include <span>
#include <string>

namespace radiant {

class FileOps;

class TileFile {
 public:
  // A new file in `folder`. Throws std::runtime_error naming the folder and the system's
  // reason when it cannot be made (no such folder, not writable).
  TileFile(const std::string& folder, const FileOps& ops);
  ~TileFile();
  TileFile(const TileFile&) = delete;
  TileFile& operator=(const TileFile&) = delete;

  const std::string& folder() const { return folder_; }
  // The offset of `bytes` reserved at the end of the file for one pyramid (thread-safe).
  std::uint64_t reserve(std::uint64_t bytes) { return size_.fetch_add(bytes); }
  // Writes `bytes` at `offset`, every write checked. Throws std::runtime_error with the
  // system's reason ("No space left on device"; a write that makes no progress is one too).
  void write(std::uint64_t offset, std::span<const std::byte> bytes) const;
  // Reads them back; false, with errno set, when they cannot be read whole.
  bool read(std::uint64_t offset, std::span<std::byte> bytes) const;
  // Gives a stretch back to the filesystem (its pyramid is gone). Where the filesystem cannot
  // punch holes the space stays in use until the file is closed.
  void release(std::uint64_t offset, std::uint64_t bytes) const;

 private:
  std::string folder_;
  const FileOps& ops_;
  int fd_ = -1;
  std::atomic<std::uint64_t> size_{0};
};

}  // namespace radiant
