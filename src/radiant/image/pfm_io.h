#pragma once
// PFM (Portable Float Map): linear 32-bit float RGB, the simplest exact format; many research tools
// compare against it. Rows are stored bottom to top, as the format specifies.
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <cstddef>
#include <string>
#include <vector>

#include "radiant/image/film.h"

namespace radiant {

// The bytes of a "PF" file, little-endian (scale -1).
std::vector<std::byte> encode_pfm(const Film& linear);

// Reads colour ("PF") and grey ("Pf") files of either byte order. The magnitude of the scale is
// ignored (it carries no agreed meaning). Throws std::runtime_error naming `path` on a missing,
// malformed or truncated file.
Film read_pfm(const std::string& path);

}  // namespace radiant
