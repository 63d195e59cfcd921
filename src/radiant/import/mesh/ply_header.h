#pragma once
// A strict reading of a PLY file's header, made before assimp sees the file: assimp 5.2's PLY
// reader loops forever on some malformed headers and allocates whatever element counts claim,
// so a header it would choke on is refused here with a SceneError instead.

#include <cstdint>
#include <string>
#include <string_view>

namespace radiant {

// Checks `head` (the file's first bytes, at least the whole header) of a PLY file of
// `file_size` bytes: known keywords and types, an end_header line, and element counts that
// the rest of the file could hold. Throws SceneError naming `path` and the header line.
void check_ply_header(std::string_view head, std::uintmax_t file_size, const std::string& path);

// How many of a PLY file's first bytes check_ply_header needs at most.
inline constexpr std::size_t kPlyHeaderLimit = 1 << 16;

}  // namespace radiant
