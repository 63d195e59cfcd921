#pragma once
// TIFF textures through libtiff: 8- and 16-bit unsigned integers (decoded from sRGB unless
// `raw`, as PNG's) and 32-bit floats (linear), 1 to 4 samples a pixel (grey, grey and alpha,
// RGB, RGBA; alpha is dropped), in strips or tiles, interleaved or in planes, with any
// compression libtiff reads. libtiff's messages are collected, never printed.

#include <cstddef>
#include <string>

#include "radiant/image/film.h"

namespace radiant {

// Whether a file's first bytes are a TIFF's: "II*\0" or "MM\0*" (or BigTIFF's 43 for 42).
bool has_tiff_signature(const unsigned char* head, std::size_t size);

// The image's pixels as linear RGB. Its size is checked against kMaxTexturePixels
// (texture_image.h) from the header before the pixels are allocated. Throws
// std::runtime_error with a one-line reason (the caller names the file): not a TIFF, a
// layout or sample format it does not read (naming it), or a file that ends or breaks off
// inside the image (naming the row or tile).
Film read_tiff(const std::string& path, bool raw);

}  // namespace radiant
