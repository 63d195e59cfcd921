#include "radiant/image/tiff_io.h"

#include <tiffio.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "radiant/color/srgb.h"
#include "radiant/image/encoded_size.h"
#include "radiant/image/texture_image.h"
#include "radiant/util/short_message.h"

namespace radiant {

bool has_tiff_signature(const unsigned char* head, std::size_t size) {
  if (size < 4) return false;
  const bool little = head[0] == 'I' && head[1] == 'I' && (head[2] == 42 || head[2] == 43) && head[3] == 0;
  const bool big = head[0] == 'M' && head[1] == 'M' && head[2] == 0 && (head[3] == 42 || head[3] == 43);
  return little || big;
}

namespace {

// libtiff's first error (later ones follow from it); warnings are dropped.
struct Messages {
  std::string first_error;
};

int on_error(TIFF*, void* user_data, const char* module, const char* format, va_list args) {
  auto& messages = *static_cast<Messages*>(user_data);
  if (messages.first_error.empty()) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    messages.first_error = (module && *module ? std::string(module) + ": " : std::string()) + text;
  }
  return 1;  // handled: nothing goes to stderr
}
int on_warning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

[[noreturn]] void fail(const std::string& why, const Messages& messages) {
  throw std::runtime_error(short_message(messages.first_error.empty() ? why : why + " (" + messages.first_error + ")"));
}

struct Layout {
  int width = 0, height = 0, samples = 0, bits = 0;
  bool is_float = false, planar = false, tiled = false;
  std::uint32_t tile_width = 0, tile_height = 0;
};

Layout layout_of(TIFF* tif, const Messages& messages) {
  std::uint32_t width = 0, height = 0;
  std::uint16_t samples = 1, bits = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG, photometric = 0;
  if (!TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &width) || !TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &height))
    fail("the header gives no image size", messages);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
  if (!TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric)) photometric = samples >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
  if (width < 1 || height < 1) fail("the header gives it no pixels", messages);
  if (std::uint64_t(width) * height > kMaxTexturePixels)
    fail(std::to_string(width) + " x " + std::to_string(height) + " pixels is more than a texture may have (" +
             std::to_string(kMaxTexturePixels) + ")", messages);
  if (samples < 1 || samples > 4) fail(std::to_string(samples) + " samples a pixel (1 to 4 are read)", messages);
  const bool uint = format == SAMPLEFORMAT_UINT, ieee = format == SAMPLEFORMAT_IEEEFP;
  if (!((uint && (bits == 8 || bits == 16)) || (ieee && bits == 32)))
    fail(std::to_string(bits) + "-bit " + (ieee ? "floating-point" : uint ? "unsigned" : "signed or other") +
             " samples (8- and 16-bit unsigned and 32-bit floating-point are read)", messages);
  const bool grey = photometric == PHOTOMETRIC_MINISBLACK, rgb = photometric == PHOTOMETRIC_RGB;
  if (!(grey || (rgb && samples >= 3)))
    fail("photometric interpretation " + std::to_string(photometric) + " (grey and RGB are read)", messages);
  Layout l;
  l.width = int(width);
  l.height = int(height);
  l.samples = samples;
  l.bits = bits;
  l.is_float = ieee;
  l.planar = planar == PLANARCONFIG_SEPARATE;
  l.tiled = TIFFIsTiled(tif) != 0;
  if (l.tiled) {
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &l.tile_width);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &l.tile_height);
    // Tiles are multiples of 16 and need not be larger than the image rounded up to one.
    if (l.tile_width < 1 || l.tile_height < 1 || l.tile_width > (width + 15) / 16 * 16 || l.tile_height > (height + 15) / 16 * 16)
      fail("tiles of " + std::to_string(l.tile_width) + " x " + std::to_string(l.tile_height) + " pixels for a " +
               std::to_string(width) + " x " + std::to_string(height) + " image", messages);
  }
  return l;
}

// Sample `i` of a decoded buffer as a value in [0, 1] (integers) or as it is (floats).
float sample_at(const unsigned char* data, std::size_t i, const Layout& l) {
  if (l.is_float) {
    float v;
    std::memcpy(&v, data + 4 * i, 4);
    return v;
  }
  if (l.bits == 16) {
    std::uint16_t v;
    std::memcpy(&v, data + 2 * i, 2);
    return float(v) / 65535.0f;
  }
  return float(data[i]) / 255.0f;
}

// Stores channel `channel` (all of them where `channel` < 0: interleaved) of `count`
// pixels decoded into `data` at film pixel (x, y) onwards along the row.
void store(Film& film, int x, int y, int count, const unsigned char* data, int channel, const Layout& l) {
  for (int i = 0; i < count; ++i) {
    Rgb& p = film.at(x + i, y);
    if (channel < 0) {
      const std::size_t at = std::size_t(i) * std::size_t(l.samples);
      const float r = sample_at(data, at, l);
      p = l.samples >= 3 ? Rgb(r, sample_at(data, at + 1, l), sample_at(data, at + 2, l)) : Rgb(r);
    } else {
      const float v = sample_at(data, std::size_t(i), l);
      if (l.samples < 3) p = Rgb(v);
      else if (channel == 0) p.r = v;
      else if (channel == 1) p.g = v;
      else p.b = v;
    }
  }
}

void read_strips(TIFF* tif, Film& film, const Layout& l, const Messages& messages) {
  std::vector<unsigned char> row(std::size_t(TIFFScanlineSize64(tif)));
  const int planes = l.planar ? (l.samples >= 3 ? 3 : 1) : 1;  // grey + alpha: only the grey plane
  const std::size_t needed = std::size_t(l.width) * std::size_t(l.planar ? 1 : l.samples) * std::size_t(l.bits / 8);
  if (row.size() < needed) fail("its rows are shorter than their pixels", messages);
  for (int plane = 0; plane < planes; ++plane)
    for (int y = 0; y < l.height; ++y) {
      if (TIFFReadScanline(tif, row.data(), std::uint32_t(y), std::uint16_t(plane)) < 0)
        fail("cannot read row " + std::to_string(y), messages);
      store(film, 0, y, l.width, row.data(), l.planar ? plane : -1, l);
    }
}

void read_tiles(TIFF* tif, Film& film, const Layout& l, const Messages& messages) {
  std::vector<unsigned char> tile(std::size_t(TIFFTileSize64(tif)));
  const std::size_t pixel_bytes = std::size_t(l.planar ? 1 : l.samples) * std::size_t(l.bits / 8);
  if (tile.size() < std::size_t(l.tile_width) * l.tile_height * pixel_bytes) fail("its tiles are smaller than their pixels", messages);
  const int planes = l.planar ? (l.samples >= 3 ? 3 : 1) : 1;  // grey + alpha: only the grey plane
  for (int plane = 0; plane < planes; ++plane)
    for (std::uint32_t ty = 0; ty < std::uint32_t(l.height); ty += l.tile_height)
      for (std::uint32_t tx = 0; tx < std::uint32_t(l.width); tx += l.tile_width) {
        if (TIFFReadTile(tif, tile.data(), tx, ty, 0, std::uint16_t(plane)) < 0)
          fail("cannot read the tile at (" + std::to_string(tx) + ", " + std::to_string(ty) + ")", messages);
        const int count = int(std::min<std::uint32_t>(l.tile_width, std::uint32_t(l.width) - tx));
        for (std::uint32_t y = 0; y < l.tile_height && ty + y < std::uint32_t(l.height); ++y)
          store(film, int(tx), int(ty + y), count, tile.data() + std::size_t(y) * l.tile_width * pixel_bytes,
                l.planar ? plane : -1, l);
      }
}

}  // namespace

Film read_tiff(const std::string& path, bool raw) {
  Messages messages;
  std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> options(TIFFOpenOptionsAlloc(), TIFFOpenOptionsFree);
  if (!options) throw std::runtime_error("out of memory");
  TIFFOpenOptionsSetErrorHandlerExtR(options.get(), on_error, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(options.get(), on_warning, nullptr);
  // No single allocation of libtiff's beyond what the largest texture's strip could need.
  TIFFOpenOptionsSetMaxSingleMemAlloc(options.get(), tmsize_t(1) << 30);
  std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpenExt(path.c_str(), "r", options.get()), TIFFClose);
  if (!tif) fail("not a TIFF file libtiff reads", messages);
  const Layout l = layout_of(tif.get(), messages);
  // Before the pixels are allocated: no compression libtiff reads packs more than deflate's
  // 1032 to 1, so a file shorter than that is truncated (or its header lies).
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  const std::uint64_t fewest =
      std::uint64_t(l.width) * std::uint64_t(l.height) * std::uint64_t(l.samples) * (l.bits / 8) / kDeflateMaxRatio;
  if (!ec && size < fewest) fail(truncation_message("header", std::uint64_t(l.width), std::uint64_t(l.height), fewest, size), messages);
  Film film(l.width, l.height);
  if (l.tiled) read_tiles(tif.get(), film, l, messages);
  else read_strips(tif.get(), film, l, messages);
  if (!l.is_float && !raw)
    for (Rgb& p : film.pixels()) p = {srgb_decode(p.r), srgb_decode(p.g), srgb_decode(p.b)};
  return film;
}

}  // namespace radiant
