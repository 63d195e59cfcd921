#pragma once
// Reading and writing films as image files; the format follows the path's extension
// (.png, .exr, .pfm, any letter case).

#include <cstddef>
#include <string>
#include <vector>

#include "radiant/image/exr_io.h"
#include "radiant/image/film.h"
#include "radiant/image/tonemap.h"

namespace radiant {

class FileOps;  // atomic_write.h

struct WriteOptions {
  // Scales linear values by 2^exposure_stops before encoding, in every format, so an EXR and a PNG
  // written with the same options agree. PNG then clamps to [0,1] and sRGB-encodes.
  float exposure_stops = 0;
  // 8-bit formats only (PNG): how linear values become displayable ones (tonemap.h).
  ToneCurve tone_curve = ToneCurve::kClamp;
  // EXR only: half floats (11 significant bits, |v| clamped to 65504) or exact 32-bit floats.
  bool exr_half = true;
  // EXR only: channels beside R, G, B (AOVs), written as they are (no exposure); a non-finite
  // value is written as 0. Other formats refuse them.
  std::vector<ExtraChannel> extra_channels = {};
  // The system calls that write the file; null: the real ones. Tests pass ones that fail.
  const FileOps* file_ops = nullptr;
};

struct WriteReport {
  // Pixels with a NaN or infinite channel (after exposure); those channels were written as 0.
  std::size_t nonfinite_pixels = 0;
};

// Throws std::invalid_argument (naming the path) for an unknown extension or an empty film, before
// touching the file system. The write is atomic: on failure std::runtime_error naming the path is
// thrown, no temporary file is left behind and an existing file at `path` is left intact.
WriteReport write_image(const Film& film, const std::string& path, const WriteOptions& options = {});

// Returns linear radiance (PNG is decoded from sRGB). Throws std::invalid_argument for an unknown
// extension and std::runtime_error naming the path when the file cannot be read.
Film read_image(const std::string& path);

}  // namespace radiant
