#include "radiant/image/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "radiant/util/interrupt.h"

namespace radiant {

int FileOps::open_new(const std::string& path) const {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
}
ssize_t FileOps::write(int fd, const void* data, std::size_t size) const { return ::write(fd, data, size); }
ssize_t FileOps::pwrite(int fd, const void* data, std::size_t size, off_t offset) const {
  return ::pwrite(fd, data, size, offset);
}
ssize_t FileOps::pread(int fd, void* data, std::size_t size, off_t offset) const { return ::pread(fd, data, size, offset); }
int FileOps::fsync(int fd) const { return ::fsync(fd); }
int FileOps::close(int fd) const { return ::close(fd); }
int FileOps::rename(const std::string& from, const std::string& to) const {
  return std::rename(from.c_str(), to.c_str());
}

int FileOps::sync_folder(const std::string& folder) const {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return -1;
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  errno = error;
  return synced;
}

const FileOps& system_file_ops() {
  static const FileOps ops;
  return ops;
}

namespace {

// A short random name in the target's folder: short, so that a target name near the 255-byte
// limit still has room; random, so that a temporary left by a killed run (whose pid a later
// run, say PID 1 in a container, may have again) never blocks the next one.
std::string temporary_path_for(const std::string& path, unsigned attempt) {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint64_t salt = std::random_device{}() ^ (std::uint64_t(::getpid()) << 32);
  std::uint64_t x = salt + 0x9e3779b97f4a7c15ull * (counter++ + attempt + 1);
  x = (x ^ (x >> 31)) * 0xbf58476d1ce4e5b9ull;
  x ^= x >> 29;
  char name[32];
  std::snprintf(name, sizeof name, ".radiant-%012llx.tmp", static_cast<unsigned long long>(x & 0xffffffffffffull));
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return (folder / name).string();
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write '" + path + "': " + why);
}

// Removes the temporary (if it was made) when the write does not complete.
struct Temporary {
  const std::string& path;
  bool keep = false;
  ~Temporary() {
    if (keep) return;
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

}  // namespace

void write_file_atomically(const std::string& path, std::span<const std::byte> bytes, const FileOps& ops) {
  const CriticalWrite guard;  // a second signal waits for the rename instead of leaving a temporary
  std::string temporary;
  int fd = -1;
  for (unsigned attempt = 0; fd < 0 && attempt < 16; ++attempt) {
    temporary = temporary_path_for(path, attempt);
    fd = ops.open_new(temporary);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) fail(path, std::strerror(errno));
  Temporary cleanup{temporary};
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ops.write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // A write that makes no progress without an error is a full device, as POSIX allows.
      const int error = n < 0 ? errno : ENOSPC;
      ops.close(fd);
      fail(path, std::strerror(error));
    }
    done += std::size_t(n);
  }
  // Data still in the page cache can fail to reach the disk at fsync or close (NFS, quotas).
  if (ops.fsync(fd) != 0) {
    const int error = errno;
    ops.close(fd);
    fail(path, std::strerror(error));
  }
  if (ops.close(fd) != 0) fail(path, std::strerror(errno));
  if (ops.rename(temporary, path) != 0) fail(path, std::strerror(errno));
  cleanup.keep = true;
  // The new file is in place; an I/O error syncing its folder means the rename may not survive
  // a crash, which is said. A filesystem that cannot sync folders (EINVAL) has nothing to do.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (ops.sync_folder(folder.empty() ? "." : folder.string()) != 0 && errno != EINVAL && errno != EROFS)
    fail(path, std::string("written, but its folder could not be synced to disk: ") + std::strerror(errno));
}

}  // namespace radiant
