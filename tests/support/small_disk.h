#pragma once
// A tmpfs of a few kilobytes, for testing what happens when a disk is full. Mounting needs
// root (CI runs as root); where the test may not mount, mounted() is false and the caller runs
// the same case through FaultyFileOps instead, so the case is never skipped.

#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace radiant::test {

class SmallDisk {
 public:
  explicit SmallDisk(std::size_t bytes) {
    path_ = std::filesystem::temp_directory_path() / ("radiant-small-disk-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = ::geteuid() == 0 && ::mount("tmpfs", path_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount(path_.c_str());
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool mounted_ = false;
};

}  // namespace radiant::test
