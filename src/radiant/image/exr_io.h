#pragma once
// OpenEXR: linear RGB, the archival format for renders and references.
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <cstddef>
#include <string>
#include <vector>

#include "radiant/image/film.h"

namespace radiant {

enum class ExrPixelType { Half, Float };

// Half stores 11 significant bits in half the space; values beyond the half range (|v| > 65504) are
// clamped to it rather than becoming infinity. Float stores the film exactly. ZIP compression.
// The EXR file's bytes (the caller writes them, atomically and checked: write_image).
std::vector<std::byte> encode_exr(const Film& linear, ExrPixelType type);

// Reads R, G, B (half, float or uint) from a scanline or tiled file's data window; a luminance-only
// file (Y) is read as grey; missing channels read as 0. Throws std::runtime_error naming `path`.
Film read_exr(const std::string& path);

}  // namespace radiant
