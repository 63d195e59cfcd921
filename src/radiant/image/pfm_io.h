#pragma once
// PFM (Portable Float Map): linear 32-bit float RGB, the simplest exact format; many research tools
// compare against it. Rows are stored bottom to top, as the format specifies.
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <string>

#include "radiant/image/film.h"

namespace radiant {

// Writes "PF", little-endian (scale -1). Throws std::runtime_error naming `path` on failure.
void write_pfm(const Film& linear, const std::string& path);

// Reads colour ("PF") and grey ("Pf") files of either byte order. The magnitude of the scale is
// ignored (it carries no agreed meaning). Throws std::runtime_error naming `path` on a missing,
// malformed or truncated file.
Film read_pfm(const std::string& path);

}  // namespace radiant
