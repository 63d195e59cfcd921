#include "radiant/util/regular_file.h"

#include <filesystem>
#include <stdexcept>

namespace radiant {

void require_regular_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) throw std::runtime_error("no such file");
  if (ec) throw std::runtime_error(ec.message());  // e.g. a folder on the way we may not enter
  if (status.type() != std::filesystem::file_type::regular) throw std::runtime_error("not a regular file");
}

}  // namespace radiant
