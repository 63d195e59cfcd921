#pragma once
// The one check made before any file is read: that it is a regular file. A folder cannot be
// read, and a FIFO or a device (/dev/zero) would be waited on or read for ever.

#include <string>

namespace radiant {

// Throws std::runtime_error saying why `path` cannot be read as a file, without its name, for
// the caller to place: "no such file", "not a regular file", or the system's reason.
void require_regular_file(const std::string& path);

}  // namespace radiant
