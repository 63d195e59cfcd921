#include "radiant/image/tile_file.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "radiant/image/atomic_write.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& folder, int error) {
  throw std::runtime_error(what + " the texture cache's file in '" + folder + "': " + std::strerror(error));
}

// An unnamed file where the filesystem makes one (Linux 3.11: ext4, xfs, btrfs, tmpfs);
// otherwise a unique name, unlinked before anything is written.
int open_unnamed(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0 || (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)) return fd;
  std::vector<char> name(folder.begin(), folder.end());
  const char suffix[] = "/.radiant-textures-XXXXXX";
  name.insert(name.end(), suffix, suffix + sizeof suffix);  // with its terminating zero
  const int named = ::mkostemp(name.data(), O_CLOEXEC);
  if (named >= 0 && ::unlink(name.data()) != 0) {
    const int error = errno;
    ::close(named);
    errno = error;
    return -1;
  }
  return named;
}

}  // namespace

TileFile::TileFile(const std::string& folder, const FileOps& ops) : folder_(folder), ops_(ops) {
  fd_ = open_unnamed(folder);
  if (fd_ < 0) fail("cannot make", folder, errno);
}

TileFile::~TileFile() { ::close(fd_); }

void TileFile::write(std::uint64_t offset, std::span<const std::byte> bytes) const {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ops_.pwrite(fd_, bytes.data() + done, bytes.size() - done, off_t(offset + done));
    if (n < 0 && errno == EINTR) continue;
    // A write that makes no progress without an error is a full device, as POSIX allows.
    if (n <= 0) fail("cannot write to", folder_, n < 0 ? errno : ENOSPC);
    done += std::size_t(n);
  }
}

bool TileFile::read(std::uint64_t offset, std::span<std::byte> bytes) const {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ops_.pread(fd_, bytes.data() + done, bytes.size() - done, off_t(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;  // the file is shorter than what was written to it
      return false;
    }
    done += std::size_t(n);
  }
  return true;
}

void TileFile::release(std::uint64_t offset, std::uint64_t bytes) const {
  // Best effort: a filesystem without hole punching keeps the space until the file closes.
  (void)::fallocate(fd_, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, off_t(offset), off_t(bytes));
}

}  // namespace radiant
