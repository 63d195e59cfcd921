#include "radiant/image/atomic_write.h"

#include <unistd.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace radiant {

namespace {

// The pid separates processes; the counter separates threads of one process writing the same path.
std::string temporary_path_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

[[noreturn]] void fail(const std::string& path, const std::string& temporary, const std::string& why) {
  std::error_code ignored;  // the temporary may never have been created
  std::filesystem::remove(temporary, ignored);
  throw std::runtime_error("cannot write '" + path + "': " + why);
}

}  // namespace

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary_path)>& write_to) {
  const std::string temporary = temporary_path_for(path);
  try {
    write_to(temporary);
  } catch (const std::exception& e) {
    fail(path, temporary, e.what());
  } catch (...) {
    fail(path, temporary, "unknown error");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) fail(path, temporary, error.message());
}

}  // namespace radiant
