#pragma once
// PNG: 8-bit sRGB-encoded RGB, the display format. Writing loses everything outside [0,1].
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/image/film.h"
#include "radiant/image/tonemap.h"

namespace radiant {

// Maps each linear pixel to [0,1] by the tone curve (by default each channel clamped) and
// sRGB-encodes it to bytes; rows top to bottom, RGB interleaved. NaN becomes 0.
std::vector<std::uint8_t> encode_srgb8(const Film& linear, ToneCurve curve = ToneCurve::kClamp);

// The PNG file's bytes (the caller writes them, atomically and checked: write_image).
std::vector<std::byte> encode_png(const Film& linear, ToneCurve curve = ToneCurve::kClamp);

// Decodes sRGB back to linear. 8- and 16-bit, grey, RGB and RGBA files are accepted (alpha is
// dropped). Throws std::runtime_error naming `path` on failure.
Film read_png(const std::string& path);

}  // namespace radiant
