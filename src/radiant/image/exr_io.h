#pragma once
// OpenEXR: linear RGB, the archival format for renders and references.
// This is the format layer under write_image/read_image: it neither sanitizes nor writes atomically.

#include <cstddef>
#include <string>
#include <vector>

#include "radiant/image/film.h"

namespace radiant {

enum class ExrPixelType { Half, Float };

// A channel beside R, G, B (an AOV's: "albedo.R", "depth.Z"), one float per pixel, rows top to
// bottom. Always written as 32-bit floats: depths, positions and ids need more than half's
// 11 bits.
struct ExtraChannel {
  std::string name;
  std::vector<float> values;
};

// Half stores 11 significant bits in half the space; values beyond the half range (|v| > 65504) are
// clamped to it rather than becoming infinity. Float stores the film exactly. ZIP compression.
// The EXR file's bytes (the caller writes them, atomically and checked: write_image).
std::vector<std::byte> encode_exr(const Film& linear, ExrPixelType type, const std::vector<ExtraChannel>& extra = {});

// Reads R, G, B (half, float or uint) from a scanline or tiled file's data window; a luminance-only
// file (Y) is read as grey; missing channels read as 0. Throws std::runtime_error naming `path`.
Film read_exr(const std::string& path);

// The names of a file's channels, and one channel's values (as floats, rows top to bottom).
// Throw std::runtime_error naming `path` (and the channel, when it is missing).
std::vector<std::string> exr_channel_names(const std::string& path);
std::vector<float> read_exr_channel(const std::string& path, const std::string& name);

}  // namespace radiant
