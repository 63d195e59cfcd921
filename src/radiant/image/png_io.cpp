#include "radiant/image/png_io.h"

#include <memory>
#include <stdexcept>

#include "radiant/color/srgb.h"
#include "radiant/image/tonemap.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace radiant {

namespace {
constexpr int kChannels = 3;
constexpr float kMax16 = 65535.0f;
}  // namespace

std::vector<std::uint8_t> encode_srgb8(const Film& linear, ToneCurve curve) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(linear.pixels().size() * kChannels);
  for (const Rgb& p : linear.pixels()) {
    const Rgb c = tone_map(p, curve);
    bytes.push_back(srgb_encode_8bit_fast(c.r));
    bytes.push_back(srgb_encode_8bit_fast(c.g));
    bytes.push_back(srgb_encode_8bit_fast(c.b));
  }
  return bytes;
}

std::vector<std::byte> encode_png(const Film& linear, ToneCurve curve) {
  const std::vector<std::uint8_t> pixels = encode_srgb8(linear, curve);
  const int row_bytes = linear.width() * kChannels;
  std::vector<std::byte> file;
  // stb hands the encoded file over in pieces; it is kept in memory and written by the caller,
  // whose writes are checked (stb's own file writer does not report a full disk).
  auto append = [](void* context, void* data, int size) {
    auto& out = *static_cast<std::vector<std::byte>*>(context);
    const auto* bytes = static_cast<const std::byte*>(data);
    out.insert(out.end(), bytes, bytes + size);
  };
  if (!stbi_write_png_to_func(append, &file, linear.width(), linear.height(), kChannels, pixels.data(), row_bytes))
    throw std::runtime_error("PNG encoding failed");
  return file;
}

Film read_png(const std::string& path) {
  int width = 0, height = 0, channels_in_file = 0;
  // Loading as 16 bits keeps 16-bit files exact; 8-bit values v arrive as v * 257, so v / 255 is
  // recovered exactly.
  std::unique_ptr<stbi_us, void (*)(void*)> data(
      stbi_load_16(path.c_str(), &width, &height, &channels_in_file, kChannels), stbi_image_free);
  if (!data) {
    const char* reason = stbi_failure_reason();
    throw std::runtime_error("cannot read PNG '" + path + "': " + (reason ? reason : "unknown error"));
  }
  Film film(width, height);
  const stbi_us* v = data.get();
  for (Rgb& p : film.pixels()) {
    p = {srgb_decode(v[0] / kMax16), srgb_decode(v[1] / kMax16), srgb_decode(v[2] / kMax16)};
    v += kChannels;
  }
  return film;
}

}  // namespace radiant
