#include "radiant/image/encoded_size.h"

#include <cstring>
#include <stdexcept>

namespace radiant {

namespace {

std::uint32_t big_endian32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

bool is_jpeg(const unsigned char* head, std::size_t n) { return n >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF; }

}  // namespace

std::optional<PngHeader> png_header(const unsigned char* bytes, std::size_t size) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return std::nullopt;
  if (size < 33 || std::memcmp(bytes + 12, "IHDR", 4) != 0 || big_endian32(bytes + 8) != 13)
    throw std::runtime_error("a PNG without its IHDR header");
  PngHeader h;
  h.width = big_endian32(bytes + 16);
  h.height = big_endian32(bytes + 20);
  const unsigned depth = bytes[24], colour = bytes[25];
  unsigned channels = 0;
  switch (colour) {
    case 0: channels = 1; break;  // grey
    case 2: channels = 3; break;  // RGB
    case 3: channels = 1; break;  // palette
    case 4: channels = 2; break;  // grey and alpha
    case 6: channels = 4; break;  // RGBA
    default: throw std::runtime_error("a PNG of colour type " + std::to_string(colour) + ", which PNG does not define");
  }
  if (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16)
    throw std::runtime_error("a PNG of bit depth " + std::to_string(depth) + ", which PNG does not define");
  // One filter byte per row; interlacing only adds rows.
  h.raw_bytes = std::uint64_t(h.height) * (1 + (std::uint64_t(h.width) * channels * depth + 7) / 8);
  return h;
}

std::uint64_t fewest_encoded_bytes(const unsigned char* head, std::size_t head_size, std::uint64_t width, std::uint64_t height) {
  if (const auto png = png_header(head, head_size)) return png->raw_bytes / kDeflateMaxRatio;
  if (is_jpeg(head, head_size)) return ((width + 7) / 8) * ((height + 7) / 8) / 8;
  const bool bmp = head_size >= 2 && head[0] == 'B' && head[1] == 'M';
  const bool hdr = head_size >= 2 && head[0] == '#' && head[1] == '?';
  if (bmp || hdr) return width * height / 256;
  return 0;  // GIF's LZW, PIC's and TGA's runs can pack more: no bound
}

std::string truncation_of(const unsigned char* head, std::size_t head_size, std::uint64_t size, std::uint64_t width,
                          std::uint64_t height) {
  const std::uint64_t fewest = fewest_encoded_bytes(head, head_size, width, height);
  if (size >= fewest) return {};
  return truncation_message("header", width, height, fewest, size);
}

std::string truncation_message(const std::string& source, std::uint64_t width, std::uint64_t height,
                               std::uint64_t fewest, std::uint64_t size) {
  return "truncated: its " + source + " gives " + std::to_string(width) + " x " + std::to_string(height) +
         " pixels, which take at least " + std::to_string(fewest) + " bytes, and it has " + std::to_string(size);
}

}  // namespace radiant
