// TIFF textures (image/tiff_io.h) through read_texture_image: the files are written here with
// libtiff and read back texel for texel; broken and oversized files are refused in one line
// naming the file.

#include "radiant/image/tiff_io.h"

#include <gtest/gtest.h>
#include <tiffio.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "radiant/color/srgb.h"
#include "radiant/image/texture_image.h"
#include "scratch_dir.h"

namespace radiant {
namespace {

struct TiffSpec {
  std::uint32_t width = 2, height = 2;
  std::uint16_t samples = 1, bits = 8;
  bool is_float = false;
  std::uint32_t tile = 0;  // tile side (a multiple of 16), 0 for strips
};

// Writes `values` (width x height x samples, interleaved, converted to the spec's type) as a
// TIFF; with `skip_data`, a header whose one strip holds 16 bytes whatever the size says.
void write_tiff(const std::string& path, const TiffSpec& s, const std::vector<double>& values, bool skip_data = false) {
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  ASSERT_NE(tif, nullptr);
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, s.width);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, s.height);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, s.samples);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, s.bits);
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, s.is_float ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, s.samples >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  if (s.samples == 2 || s.samples == 4) {
    const std::uint16_t extra[1] = {EXTRASAMPLE_UNASSALPHA};
    TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, extra);
  }
  TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
  const std::size_t bytes = s.bits / 8;
  auto encode = [&](std::size_t width, std::size_t first, std::size_t count, unsigned char* out) {
    for (std::size_t i = 0; i < count * s.samples; ++i) {
      const double v = first + i < values.size() ? values[first + i] : 0;
      if (s.is_float) {
        const float f = float(v);
        std::memcpy(out + 4 * i, &f, 4);
      } else if (s.bits == 16) {
        const auto u = std::uint16_t(v);
        std::memcpy(out + 2 * i, &u, 2);
      } else {
        out[i] = static_cast<unsigned char>(v);
      }
    }
    (void)width;
  };
  if (!skip_data && s.tile == 0) {
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 1);
    std::vector<unsigned char> row(s.width * s.samples * bytes);
    for (std::uint32_t y = 0; y < s.height; ++y) {
      encode(s.width, std::size_t(y) * s.width * s.samples, s.width, row.data());
      ASSERT_GE(TIFFWriteScanline(tif, row.data(), y, 0), 0);
    }
  } else if (!skip_data) {
    TIFFSetField(tif, TIFFTAG_TILEWIDTH, s.tile);
    TIFFSetField(tif, TIFFTAG_TILELENGTH, s.tile);
    std::vector<unsigned char> tile(std::size_t(s.tile) * s.tile * s.samples * bytes, 0);
    for (std::uint32_t ty = 0; ty < s.height; ty += s.tile)
      for (std::uint32_t tx = 0; tx < s.width; tx += s.tile) {
        std::fill(tile.begin(), tile.end(), 0);
        for (std::uint32_t y = 0; y < s.tile && ty + y < s.height; ++y)
          encode(s.width, (std::size_t(ty + y) * s.width + tx) * s.samples, std::min(s.tile, s.width - tx),
                 tile.data() + std::size_t(y) * s.tile * s.samples * bytes);
        ASSERT_GE(TIFFWriteTile(tif, tile.data(), tx, ty, 0, 0), 0);
      }
  } else {
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, s.height);  // one strip, of a few bytes only
    const char few[16] = {};
    ASSERT_EQ(TIFFWriteRawStrip(tif, 0, const_cast<char*>(few), sizeof few), tmsize_t(sizeof few));
  }
  TIFFClose(tif);
}

std::string error_of(const std::string& path, bool raw) {
  try {
    read_texture_image(path, raw);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(read)";
}

// 8-bit values are sRGB unless raw, like PNG's: mid-grey 128 decodes to 0.2158605.
TEST(Tiff, EightBitGreyIsDecodedFromSrgbUnlessRaw) {
  const test::ScratchDir dir;
  const std::string path = dir.file("grey.tif");
  write_tiff(path, {}, {128, 128, 0, 255});
  const Film srgb = read_texture_image(path, false);
  ASSERT_EQ(srgb.width(), 2);
  ASSERT_EQ(srgb.height(), 2);
  EXPECT_EQ(srgb.at(1, 0), Rgb(srgb_decode(128.0f / 255)));
  EXPECT_NEAR(srgb.at(0, 0).g, 0.2158605f, 1e-6f);
  EXPECT_EQ(srgb.at(0, 1), Rgb(0));
  EXPECT_EQ(srgb.at(1, 1), Rgb(1));
  EXPECT_EQ(read_texture_image(path, true).at(0, 0), Rgb(128.0f / 255));
}

// 16-bit RGB keeps its 16 bits (sRGB unless raw, as PNG's 16-bit path); RGBA drops alpha.
TEST(Tiff, SixteenBitRgbAndEightBitRgbaKeepEveryValue) {
  const test::ScratchDir dir;
  const std::string rgb = dir.file("rgb16.tif");
  write_tiff(rgb, {2, 1, 3, 16}, {1000, 30000, 65535, 0, 1, 32768});
  const Film raw = read_texture_image(rgb, true);
  EXPECT_EQ(raw.at(0, 0), Rgb(1000.0f / 65535, 30000.0f / 65535, 1));
  EXPECT_EQ(raw.at(1, 0), Rgb(0, 1.0f / 65535, 32768.0f / 65535));
  EXPECT_EQ(read_texture_image(rgb, false).at(0, 0).g, srgb_decode(30000.0f / 65535));
  const std::string rgba = dir.file("rgba.tiff");
  write_tiff(rgba, {1, 1, 4, 8}, {10, 20, 30, 40});
  EXPECT_EQ(read_texture_image(rgba, true).at(0, 0), Rgb(10.0f / 255, 20.0f / 255, 30.0f / 255));
}

// 32-bit floats are linear radiances, raw or not, and tiles are put where they belong (an
// image of 20 x 17 in 16 x 16 tiles: partial tiles at the right and bottom).
TEST(Tiff, FloatTiffsAreLinearInStripsAndTiles) {
  const test::ScratchDir dir;
  const std::string strip = dir.file("hdr.tif");
  write_tiff(strip, {1, 1, 3, 32, true}, {2.5, 0.125, 1000});
  EXPECT_EQ(read_texture_image(strip, false).at(0, 0), Rgb(2.5f, 0.125f, 1000));
  const TiffSpec tiled{20, 17, 1, 32, true, 16};
  std::vector<double> values(20 * 17);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = double(i) * 0.5;
  const std::string path = dir.file("tiled.tif");
  write_tiff(path, tiled, values);
  const Film film = read_texture_image(path, false);
  ASSERT_EQ(film.width(), 20);
  ASSERT_EQ(film.height(), 17);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 20; ++x) ASSERT_EQ(film.at(x, y), Rgb(float(y * 20 + x) * 0.5f)) << x << ", " << y;
}

// A TIFF is known by its first bytes whatever it is called.
TEST(Tiff, ATiffIsReadByItsSignatureUnderAnyName) {
  const test::ScratchDir dir;
  const std::string path = dir.file("grey.tif");
  write_tiff(path, {}, {64, 64, 64, 64});
  const std::string renamed = dir.file("grey.texture");
  std::filesystem::copy_file(path, renamed);
  EXPECT_EQ(read_texture_image(renamed, true).at(1, 1), Rgb(64.0f / 255));
  const unsigned char little[] = {'I', 'I', 42, 0}, big[] = {'M', 'M', 0, 42}, png[] = {0x89, 'P', 'N', 'G'};
  EXPECT_TRUE(has_tiff_signature(little, 4));
  EXPECT_TRUE(has_tiff_signature(big, 4));
  EXPECT_FALSE(has_tiff_signature(png, 4));
  EXPECT_FALSE(has_tiff_signature(little, 3));
}

// Truncated and garbage files, and layouts not read, fail in one line naming the file.
TEST(Tiff, BrokenFilesFailInOneLineNamingTheFile) {
  const test::ScratchDir dir;
  const std::string whole = dir.file("whole.tif");
  write_tiff(whole, {64, 64, 3, 8}, std::vector<double>(64 * 64 * 3, 100));
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = dir.file("cut.tif");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string garbage = dir.file("garbage.tif");
  std::ofstream(garbage, std::ios::binary) << "II*\x00 this is not a directory at all";
  const std::string text = dir.file("text.tif");
  std::ofstream(text, std::ios::binary) << "plain text";
  const std::string signed_samples = dir.file("uint32.tif");
  write_tiff(signed_samples, {2, 2, 1, 32, false}, {1, 2, 3, 4});
  for (const std::string& path : {cut, garbage, text, signed_samples}) {
    const std::string e = error_of(path, false);
    EXPECT_EQ(e.rfind("cannot read texture '" + path + "': ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of(signed_samples, false).find("32-bit unsigned samples"), std::string::npos);
}

// A header claiming 100000 x 100000 pixels is refused from the header, before the pixels are
// allocated (40 GB as floats), as PNG's is.
TEST(Tiff, AHugeHeaderIsRefusedBeforeAnyAllocation) {
  const test::ScratchDir dir;
  const std::string path = dir.file("huge.tif");
  write_tiff(path, {100000, 100000, 1, 8}, {}, true);
  const std::string e = error_of(path, false);
  EXPECT_NE(e.find("100000 x 100000 pixels is more than a texture may have"), std::string::npos) << e;
}

// A header within the pixel limit whose file is far too short for its pixels (16 bytes for
// 16384 x 16384) is refused as truncated, before the pixels are allocated.
TEST(Tiff, AHeaderTheFileCannotHoldIsRefusedAsTruncated) {
  const test::ScratchDir dir;
  const std::string path = dir.file("short.tif");
  write_tiff(path, {16384, 16384, 1, 8}, {}, true);
  const std::string e = error_of(path, false);
  EXPECT_NE(e.find("truncated: its header gives 16384 x 16384 pixels"), std::string::npos) << e;
}

// Grey and alpha in separate planes: the grey plane is read, the alpha one is not.
TEST(Tiff, PlanarGreyAndAlphaKeepsTheGrey) {
  const test::ScratchDir dir;
  const std::string path = dir.file("planar.tif");
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  ASSERT_NE(tif, nullptr);
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, 2);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, 2);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 2);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_SEPARATE);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  const std::uint16_t extra[1] = {EXTRASAMPLE_UNASSALPHA};
  TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, extra);
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 1);
  unsigned char grey[2] = {64, 64}, alpha[2] = {255, 255};
  for (std::uint32_t y = 0; y < 2; ++y) ASSERT_GE(TIFFWriteScanline(tif, grey, y, 0), 0);
  for (std::uint32_t y = 0; y < 2; ++y) ASSERT_GE(TIFFWriteScanline(tif, alpha, y, 1), 0);
  TIFFClose(tif);
  EXPECT_FLOAT_EQ(read_texture_image(path, true).at(1, 1).g, 64.0f / 255);
}

}  // namespace
}  // namespace radiant
