// Headers judged before decoding (image/encoded_size.h): a file too short for the pixels its
// header claims is refused at once, not after gigabytes are allocated.

#include "radiant/image/encoded_size.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "image/scratch_dir.h"
#include "radiant/image/image_io.h"
#include "radiant/image/texture_image.h"

namespace radiant {
namespace {

std::string be32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

// A PNG signature and IHDR (with its CRC) for width x height, colour type and depth, then
// `tail` (the rest of the file: chunks, or nothing).
std::string png(std::uint32_t width, std::uint32_t height, int colour, int depth, const std::string& tail = "") {
  const std::string body = "IHDR" + be32(width) + be32(height) + std::string{char(depth), char(colour), 0, 0, 0};
  const auto crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()));
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + body + be32(std::uint32_t(crc)) + tail;
}

std::string error_reading(const std::string& path) {
  try {
    read_texture_image(path, false);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(EncodedSize, APngHeaderGivesItsRawScanlineBytes) {
  const std::string rgb = png(10, 4, 2, 8), grey16 = png(3, 5, 0, 16), bits = png(9, 2, 3, 1);
  auto raw = [](const std::string& s) { return png_header(reinterpret_cast<const unsigned char*>(s.data()), s.size())->raw_bytes; };
  EXPECT_EQ(raw(rgb), 4u * (1 + 30));
  EXPECT_EQ(raw(grey16), 5u * (1 + 6));
  EXPECT_EQ(raw(bits), 2u * (1 + 2));  // 9 one-bit palette indices round up to 2 bytes
  const std::string not_png = "GIF89a and so on, long enough to look at...";
  EXPECT_FALSE(png_header(reinterpret_cast<const unsigned char*>(not_png.data()), not_png.size()).has_value());
  const std::string bad = png(4, 4, 5, 8);
  EXPECT_THROW(png_header(reinterpret_cast<const unsigned char*>(bad.data()), bad.size()), std::runtime_error);
}

// 16384 x 16384 RGB in 80 bytes: deflate cannot pack 805 MB of scanlines into so few, so the
// file is refused as truncated, before stb_image allocates gigabytes for it.
TEST(EncodedSize, ATinyPngClaimingManyPixelsIsRefusedAsTruncated) {
  const test::ScratchDir dir;
  const std::string path = dir.file("huge.png");
  std::ofstream(path, std::ios::binary) << png(16384, 16384, 2, 8, std::string(33, '\0'));
  const std::string e = error_reading(path);
  EXPECT_NE(e.find("truncated: its header gives 16384 x 16384 pixels"), std::string::npos) << e;
  EXPECT_NE(e.find("huge.png"), std::string::npos) << e;
  // Too many pixels, or none: said so, from the PNG's own header.
  std::ofstream(dir.file("wide.png"), std::ios::binary) << png(100000, 100000, 2, 8);
  EXPECT_NE(error_reading(dir.file("wide.png")).find("100000 x 100000 pixels is more than a texture may have"), std::string::npos);
  std::ofstream(dir.file("empty.png"), std::ios::binary) << png(0, 0, 2, 8);
  EXPECT_NE(error_reading(dir.file("empty.png")).find("no pixels (0 x 0)"), std::string::npos);
}

// A real PNG passes, and one cut short says so rather than giving stb_image's "IDA".
TEST(EncodedSize, ARealPngPassesAndACutOneSaysItIsTruncated) {
  const test::ScratchDir dir;
  Film f(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) f.at(x, y) = Rgb(float((x * 7 + y * 13) % 64) / 64, 0.5f, 0.25f);
  write_image(f, dir.file("whole.png"));
  EXPECT_EQ(read_texture_image(dir.file("whole.png"), false).width(), 64);
  std::ifstream in(dir.file("whole.png"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir.file("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(error_reading(dir.file("cut.png")).find("truncated or corrupt image data"), std::string::npos)
      << error_reading(dir.file("cut.png"));
}

// An EXR whose data window claims 16384 x 16384 in 150 kilobytes is refused before its
// pixels are allocated: the header of a real EXR, its window's corner moved.
TEST(EncodedSize, AnExrWhoseWindowTheFileCannotHoldIsRefused) {
  const test::ScratchDir dir;
  write_image(Film(8, 8), dir.file("small.exr"));
  std::ifstream in(dir.file("small.exr"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = std::string("dataWindow\0box2i\0", 17) + std::string("\x10\0\0\0", 4);
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t max_x = at + key.size() + 8;
  const std::string corner = std::string("\xff\x3f\0\0", 4) + std::string("\xff\x3f\0\0", 4);  // 16383, 16383
  bytes.replace(max_x, 8, corner);
  // Room for the offset table the new window implies, so that OpenEXR opens the file and the
  // size check is what refuses it.
  bytes.append(140000, '\0');
  std::ofstream(dir.file("lying.exr"), std::ios::binary) << bytes;
  try {
    read_image(dir.file("lying.exr"));
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated: its data window gives 16384 x 16384 pixels"), std::string::npos) << e.what();
  }
}

// Formats whose compression can beat every bound used here (GIF's LZW, TGA's and PIC's runs)
// are given none, so that a flat 4096 x 4096 GIF of a few kilobytes still reads.
TEST(EncodedSize, FormatsWithoutABoundAreNotJudged) {
  const std::string gif = "GIF89a\x00\x10\x00\x10";
  EXPECT_EQ(fewest_encoded_bytes(reinterpret_cast<const unsigned char*>(gif.data()), gif.size(), 4096, 4096), 0u);
  const std::string bmp = "BM and the rest of its header";
  EXPECT_EQ(fewest_encoded_bytes(reinterpret_cast<const unsigned char*>(bmp.data()), bmp.size(), 4096, 4096), 65536u);
}

}  // namespace
}  // namespace radiant
