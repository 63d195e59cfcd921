#pragma once
// The file formats Radiant reads and writes, chosen by the path's extension.

#include <string>

namespace radiant {

enum class ImageFormat { Png, Exr, Pfm };

// Case-insensitive: ".png", ".exr", ".pfm". Anything else throws std::invalid_argument naming the
// path, before any file is touched.
ImageFormat image_format_from_path(const std::string& path);

}  // namespace radiant
