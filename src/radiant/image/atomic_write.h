#pragma once
// All-or-nothing file replacement: readers of `path` see either the old file or the complete
// new one, never a half-written one. A full disk, a crash or an interrupted render must not
// destroy the last good image, checkpoint or solution (docs/reliability.md).

#include <cstddef>
#include <span>
#include <string>
#include <sys/types.h>

namespace radiant {

// The system calls the writer makes (and the texture cache's backing file, image/tile_file.h),
// as an interface so that tests can make a disk fill up or a close fail where they cannot
// mount a small filesystem. Each returns what the POSIX call returns and sets errno the same way.
class FileOps {
 public:
  virtual ~FileOps() = default;
  // open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666): a new file, the umask applied.
  virtual int open_new(const std::string& path) const;
  virtual ssize_t write(int fd, const void* data, std::size_t size) const;
  virtual ssize_t pwrite(int fd, const void* data, std::size_t size, off_t offset) const;
  virtual ssize_t pread(int fd, void* data, std::size_t size, off_t offset) const;
  virtual int fsync(int fd) const;
  virtual int close(int fd) const;
  virtual int rename(const std::string& from, const std::string& to) const;
  // open(folder, O_RDONLY | O_DIRECTORY), fsync, close: makes a rename in the folder durable.
  virtual int sync_folder(const std::string& folder) const;
};

// The real system calls.
const FileOps& system_file_ops();

// Writes `bytes` to a temporary file beside `path` (so the rename stays on one filesystem and
// is atomic), checking every write, the fsync and the close, then renames it onto `path` and
// syncs the folder, so that the rename too survives a crash. On any failure before the rename
// the temporary is removed, whatever was at `path` is left as it was, and
// std::runtime_error names `path` and the reason ("cannot write 'a.png': No space left on
// device"). While it runs, a second Ctrl-C does not end the program (util/interrupt.h).
void write_file_atomically(const std::string& path, std::span<const std::byte> bytes,
                           const FileOps& ops = system_file_ops());

}  // namespace radiant
