#include "output_paths.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace radiant::app {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca == cb;
}

namespace {

void check_writable(const NamedPath& out) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(out.option + " '" + out.path + "': " + why);
  };
  if (out.path.empty()) fail("an empty file name");
  std::error_code ec;
  const fs::file_status status = fs::status(out.path, ec);
  if (fs::is_directory(status)) fail("is a folder");
  // The finished file is renamed over the name: a device or a FIFO there would be replaced.
  if (fs::exists(status) && !fs::is_regular_file(status)) fail("is not a regular file (a device or a FIFO?)");
  fs::path folder = fs::path(out.path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::exists(folder, ec)) fail("no such folder '" + folder.string() + "'");
  if (!fs::is_directory(folder, ec)) fail("'" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) fail("the folder '" + folder.string() + "' is not writable");
}

}  // namespace

void check_output_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    check_writable(out);
    for (const NamedPath& in : inputs)
      if (same_file(out.path, in.path))
        throw std::invalid_argument(out.option + " '" + out.path + "' is " + in.option + " ('" + in.path +
                                    "'): refusing to write over an input");
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(out.path, outputs[j].path))
        throw std::invalid_argument(out.option + " '" + out.path + "' is also " + outputs[j].option + " ('" +
                                    outputs[j].path + "'): each output needs its own file");
  }
}

}  // namespace radiant::app
