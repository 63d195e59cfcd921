#pragma once
// PNG: 8-bit sRGB-encoded RGB, the display format. Writing loses everything outside [0,1].
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/image/film.h"

namespace radiant {

// Clamps each linear channel to [0,1] and sRGB-encodes it to a byte; rows top to bottom, RGB
// interleaved. NaN becomes 0.
std::vector<std::uint8_t> encode_srgb8(const Film& linear);

// The PNG file's bytes (the caller writes them, atomically and checked: write_image).
std::vector<std::byte> encode_png(const Film& linear);

// Decodes sRGB back to linear. 8- and 16-bit, grey, RGB and RGBA files are accepted (alpha is
// dropped). Throws std::runtime_error naming `path` on failure.
Film read_png(const std::string& path);

}  // namespace radiant
