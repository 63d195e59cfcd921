#pragma once
// Reading an image file as a texture: its pixels as linear RGB. 8- and 16-bit formats (PNG,
// JPEG, BMP, TGA, TIFF) are decoded from sRGB unless `raw` (normal maps, roughness, masks
// store values, not colours); HDR, EXR, PFM and floating-point TIFF hold linear values
// already. stb_image (PNG, JPEG, BMP, TGA, HDR), OpenEXR and libtiff (tiff_io.h) read them.

#include <cstdint>
#include <string>

#include "radiant/image/film.h"

namespace radiant {

// The most pixels a texture may have (a 16384 x 16384 image; 3 GiB as floats), judged from
// the file's header before anything is allocated.
inline constexpr std::uint64_t kMaxTexturePixels = std::uint64_t(1) << 28;

// Throws std::runtime_error naming the file: unreadable, not an image, or too large.
Film read_texture_image(const std::string& path, bool raw);

// The same for an image held in memory (a glTF file's embedded PNG or JPEG): the formats
// stb_image reads; `name` names it in messages.
Film read_texture_image_memory(const unsigned char* bytes, std::size_t size, bool raw, const std::string& name);

}  // namespace radiant
