#pragma once
// All-or-nothing file replacement: readers of `path` see either the old file or the complete new
// one, never a half-written image (a crashed or interrupted render must not destroy the last good one).

#include <functional>
#include <string>

namespace radiant {

// Calls `write_to(temporary_path)`, where the temporary lies in the same directory as `path` (so the
// final rename stays on one filesystem and is atomic), then renames it onto `path`.
// If `write_to` throws or the rename fails, the temporary is removed, whatever was at `path` is left
// as it was, and std::runtime_error naming `path` is thrown.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary_path)>& write_to);

}  // namespace radiant
