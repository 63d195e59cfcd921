#pragma once
// What an image file must hold, judged from its header before anything is decoded: a hostile
// 80-byte PNG may claim 16384 x 16384 pixels, and a decoder allocates them all (gigabytes)
// before it finds the data missing. Each format's compression has a greatest ratio, so a
// header's pixels need at least so many bytes of data: a file shorter than that is truncated
// (or lies), and is refused at once.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace radiant {

// A PNG's IHDR: its size and the bytes of its raw (filtered, uncompressed) scanlines.
struct PngHeader {
  std::uint32_t width = 0, height = 0;
  std::uint64_t raw_bytes = 0;
};
// The header of the PNG `bytes` begin with (at least 33 of them), or nothing if they are no
// PNG; throws std::runtime_error for a PNG whose IHDR is malformed.
std::optional<PngHeader> png_header(const unsigned char* bytes, std::size_t size);

// The fewest bytes a file of this format (by its first bytes) can hold width x height
// pixels in: deflate (PNG, EXR's zip) packs at most 1032 bytes into one; a baseline or
// progressive JPEG spends at least one bit on every 8 x 8 block; BMP's and Radiance HDR's
// runs at least one byte per 256 pixels. Other formats (GIF, TGA, PIC, PNM) get no bound.
std::uint64_t fewest_encoded_bytes(const unsigned char* head, std::size_t head_size, std::uint64_t width, std::uint64_t height);

// "truncated: its <source> gives W x H pixels, which take at least F bytes, and it has S": the
// one wording of every reader's refusal (source: "header", "data window").
std::string truncation_message(const std::string& source, std::uint64_t width, std::uint64_t height,
                               std::uint64_t fewest, std::uint64_t size);

// Why a file of `size` bytes cannot hold what its header claims, or an empty string.
std::string truncation_of(const unsigned char* head, std::size_t head_size, std::uint64_t size, std::uint64_t width,
                          std::uint64_t height);

// The deflate bound alone, for formats that compress with zlib (EXR).
inline constexpr std::uint64_t kDeflateMaxRatio = 1032;

}  // namespace radiant
