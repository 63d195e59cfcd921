#include "radiant/image/texture_image.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "radiant/color/srgb.h"
#include "radiant/image/encoded_size.h"
#include "radiant/image/image_io.h"
#include "radiant/image/tiff_io.h"
#include "radiant/util/regular_file.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace radiant {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot read texture '" + path + "': " + why);
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Texels are reflectances and radiances: a NaN, an infinity or a negative value (possible in
// EXR, PFM and HDR files) would spread through every filtered lookup and MIP level.
Film checked(Film film, const std::string& path) {
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Rgb& p = film.at(x, y);
      if (!p.is_finite() || p.min_component() < 0)
        fail(path, "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is not a finite, non-negative value");
    }
  return film;
}

Film read_texture_image_unchecked(const std::string& path, bool raw);

}  // namespace

Film read_texture_image(const std::string& path, bool raw) { return checked(read_texture_image_unchecked(path, raw), path); }

namespace {

// Where stb_image reads from: a file, or bytes in memory.
struct StbSource {
  const std::string& name;
  const unsigned char* bytes = nullptr;  // null: the file `name`
  int size = 0;

  bool info(int& w, int& h, int& c) const {
    return bytes ? stbi_info_from_memory(bytes, size, &w, &h, &c) : stbi_info(name.c_str(), &w, &h, &c);
  }
  bool is_hdr() const { return bytes ? stbi_is_hdr_from_memory(bytes, size) : stbi_is_hdr(name.c_str()); }
  float* load_float(int& w, int& h, int& c, int want) const {
    return bytes ? stbi_loadf_from_memory(bytes, size, &w, &h, &c, want) : stbi_loadf(name.c_str(), &w, &h, &c, want);
  }
  stbi_us* load_16(int& w, int& h, int& c, int want) const {
    return bytes ? stbi_load_16_from_memory(bytes, size, &w, &h, &c, want) : stbi_load_16(name.c_str(), &w, &h, &c, want);
  }
  // The first bytes (up to 64) and the whole size, for judging the header.
  std::string head(std::uint64_t& total) const {
    if (bytes) {
      total = std::uint64_t(size);
      return std::string(reinterpret_cast<const char*>(bytes), std::size_t(std::min(size, 64)));
    }
    std::error_code ec;
    total = std::filesystem::file_size(name, ec);
    if (ec) total = 0;
    std::ifstream in(name, std::ios::binary);
    std::string first(64, '\0');
    in.read(first.data(), 64);
    first.resize(std::size_t(std::max<std::streamsize>(0, in.gcount())));
    return first;
  }
};

// stb_image's terse reasons ("IDA", "outofdata", none at all) for a file that stops short or
// is damaged, said so.
std::string decode_failure() {
  const char* reason = stbi_failure_reason();
  return std::string("truncated or corrupt image data") + (reason && *reason ? std::string(" (") + reason + ")" : "");
}

void check_pixel_count(const std::string& path, std::uint64_t width, std::uint64_t height) {
  if (width < 1 || height < 1)
    fail(path, "the header gives it no pixels (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  if (width * height > kMaxTexturePixels)
    fail(path, std::to_string(width) + " x " + std::to_string(height) + " pixels is more than a texture may have (" +
                   std::to_string(kMaxTexturePixels) + ")");
}

// The formats stb_image reads, checked from the header before the pixels are allocated.
Film read_stb(const StbSource& source, bool raw) {
  const std::string& path = source.name;
  std::uint64_t total = 0;
  const std::string head = source.head(total);
  const auto* head_bytes = reinterpret_cast<const unsigned char*>(head.data());
  // A PNG's own header first: stb_image calls one too large for it an "unknown image type".
  try {
    if (const auto png = png_header(head_bytes, head.size())) check_pixel_count(path, png->width, png->height);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
  int width = 0, height = 0, channels = 0;
  if (!source.info(width, height, channels)) {
    const char* reason = stbi_failure_reason();
    fail(path, std::string("not an image Radiant reads (PNG, JPEG, BMP, TGA, HDR, EXR, PFM, TIFF): ") + (reason ? reason : "unknown"));
  }
  check_pixel_count(path, std::uint64_t(width), std::uint64_t(height));
  if (const std::string short_by = truncation_of(head_bytes, head.size(), total, std::uint64_t(width), std::uint64_t(height));
      !short_by.empty())
    fail(path, short_by);
  constexpr int kChannels = 3;
  Film film(width, height);
  if (source.is_hdr()) {
    std::unique_ptr<float, void (*)(void*)> data(source.load_float(width, height, channels, kChannels), stbi_image_free);
    if (!data) fail(path, decode_failure());
    const float* v = data.get();
    for (Rgb& p : film.pixels()) {
      p = {v[0], v[1], v[2]};
      v += kChannels;
    }
    return film;
  }
  std::unique_ptr<stbi_us, void (*)(void*)> data(source.load_16(width, height, channels, kChannels), stbi_image_free);
  if (!data) fail(path, decode_failure());
  const stbi_us* v = data.get();
  auto decode = [raw](stbi_us value) {
    const float encoded = float(value) / 65535.0f;
    return raw ? encoded : srgb_decode(encoded);
  };
  for (Rgb& p : film.pixels()) {
    p = {decode(v[0]), decode(v[1]), decode(v[2])};
    v += kChannels;
  }
  return film;
}

// TIFF by content too, whatever the file is called (stb_image does not read it).
bool starts_like_tiff(const std::string& path) {
  unsigned char head[4] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(head), sizeof head);
  return has_tiff_signature(head, std::size_t(in.gcount()));
}

Film read_texture_image_unchecked(const std::string& path, bool raw) {
  try {
    require_regular_file(path);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
  const std::string ext = lowercase_extension(path);
  if (ext == ".exr" || ext == ".pfm") return read_image(path);  // linear; their readers check sizes
  if (ext == ".tif" || ext == ".tiff" || starts_like_tiff(path)) {
    try {
      return read_tiff(path, raw);
    } catch (const std::runtime_error& e) {
      fail(path, e.what());
    }
  }
  return read_stb({path}, raw);
}

}  // namespace

Film read_texture_image_memory(const unsigned char* bytes, std::size_t size, bool raw, const std::string& name) {
  if (size == 0 || size > std::size_t(1) << 30) fail(name, "an embedded image of " + std::to_string(size) + " bytes");
  return checked(read_stb({name, bytes, int(size)}, raw), name);
}

}  // namespace radiant
