#include "radiant/image/image_io.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "radiant/image/atomic_write.h"
#include "radiant/image/exr_io.h"
#include "radiant/image/image_format.h"
#include "radiant/image/pfm_io.h"
#include "radiant/image/png_io.h"
#include "radiant/image/sanitize.h"
#include "radiant/image/tonemap.h"
#include "radiant/util/regular_file.h"

namespace radiant {

WriteReport write_image(const Film& film, const std::string& path, const WriteOptions& options) {
  const ImageFormat format = image_format_from_path(path);
  if (film.width() <= 0 || film.height() <= 0)
    throw std::invalid_argument("cannot write '" + path + "': the image is empty");
  if (!options.extra_channels.empty() && format != ImageFormat::Exr)
    throw std::invalid_argument("cannot write '" + path + "': only EXR files hold extra channels (AOVs)");
  // Copied only to zero a non-finite value (AOVs can be large).
  const auto finite = [](const ExtraChannel& c) { return std::all_of(c.values.begin(), c.values.end(), [](float v) { return std::isfinite(v); }); };
  std::vector<ExtraChannel> sanitized;
  if (!std::all_of(options.extra_channels.begin(), options.extra_channels.end(), finite)) {
    sanitized = options.extra_channels;
    for (ExtraChannel& channel : sanitized)
      for (float& v : channel.values)
        if (!std::isfinite(v)) v = 0;
  }
  const std::vector<ExtraChannel>& extra = sanitized.empty() ? options.extra_channels : sanitized;

  Film exposed = film;
  for (Rgb& p : exposed.pixels()) p = apply_exposure(p, options.exposure_stops);
  // Sanitized after exposure, because a large exposure can overflow finite values to infinity.
  const WriteReport report{zero_nonfinite(exposed.pixels())};

  // Encoded in memory, then written with every write, the fsync and the close checked: a full
  // disk is an error and the previous file stays (atomic_write.h).
  std::vector<std::byte> bytes;
  switch (format) {
    case ImageFormat::Png: bytes = encode_png(exposed, options.tone_curve); break;
    case ImageFormat::Exr: bytes = encode_exr(exposed, options.exr_half ? ExrPixelType::Half : ExrPixelType::Float, extra); break;
    case ImageFormat::Pfm: bytes = encode_pfm(exposed); break;
  }
  write_file_atomically(path, bytes, options.file_ops ? *options.file_ops : system_file_ops());
  return report;
}

Film read_image(const std::string& path) {
  const ImageFormat format = image_format_from_path(path);
  try {
    require_regular_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot read '" + path + "': " + e.what());
  }
  switch (format) {
    case ImageFormat::Png: return read_png(path);
    case ImageFormat::Exr: return read_exr(path);
    case ImageFormat::Pfm: return read_pfm(path);
  }
  throw std::logic_error("unhandled image format");
}

}  // namespace radiant
