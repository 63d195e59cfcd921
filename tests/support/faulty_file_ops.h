#pragma once
// FileOps that fail as real disks do, for the tests of everything that writes files: a device
// that fills up after `capacity` bytes (ENOSPC), writes that make little progress or are
// interrupted (EINTR), an fsync, close or rename that fails, and reads that fail. A small tmpfs shows the
// same where a test may mount one (tests/support/small_disk.h).

#include <cerrno>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "radiant/image/atomic_write.h"

namespace radiant::test {

class FaultyFileOps : public FileOps {
 public:
  std::size_t capacity = std::numeric_limits<std::size_t>::max();  // bytes until ENOSPC
  std::size_t most_per_write = std::numeric_limits<std::size_t>::max();
  int interrupt_every = 0;  // every n-th write fails with EINTR (0: none)
  int fsync_error = 0, close_error = 0, rename_error = 0, sync_folder_error = 0;  // errno to fail with (0: succeed)
  int read_error = 0;  // every pread fails with it (0: none)
  mutable std::vector<std::string> folders_synced;
  mutable std::vector<std::string> opened;                 // every temporary made
  mutable std::size_t written = 0;

  int open_new(const std::string& path) const override {
    opened.push_back(path);
    return FileOps::open_new(path);
  }
  ssize_t write(int fd, const void* data, std::size_t size) const override {
    return limited(size, [&](std::size_t n) { return FileOps::write(fd, data, n); });
  }
  ssize_t pwrite(int fd, const void* data, std::size_t size, off_t offset) const override {
    return limited(size, [&](std::size_t n) { return FileOps::pwrite(fd, data, n, offset); });
  }
  ssize_t pread(int fd, void* data, std::size_t size, off_t offset) const override {
    return read_error ? fail_or(read_error, -1) : FileOps::pread(fd, data, size, offset);
  }
  int fsync(int fd) const override { return fail_or(fsync_error, FileOps::fsync(fd)); }
  int close(int fd) const override {
    const int result = FileOps::close(fd);
    return fail_or(close_error, result);
  }
  int rename(const std::string& from, const std::string& to) const override {
    return rename_error ? fail_or(rename_error, -1) : FileOps::rename(from, to);
  }
  int sync_folder(const std::string& folder) const override {
    folders_synced.push_back(folder);
    return fail_or(sync_folder_error, FileOps::sync_folder(folder));
  }

 private:
  // A write of at most `size` bytes through `write(n)`, as the device allows.
  template <class Write>
  ssize_t limited(std::size_t size, const Write& write) const {
    if (interrupt_every > 0 && ++calls_ % interrupt_every == 0) {
      errno = EINTR;
      return -1;
    }
    if (written >= capacity) {
      errno = ENOSPC;
      return -1;
    }
    const std::size_t n = std::min({size, most_per_write, capacity - written});
    const ssize_t done = write(n);
    if (done > 0) written += std::size_t(done);
    return done;
  }
  static int fail_or(int error, int result) {
    if (!error) return result;
    errno = error;
    return -1;
  }
  mutable int calls_ = 0;
};

}  // namespace radiant::test
