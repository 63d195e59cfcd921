#include "radiant/image/exr_io.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "radiant/image/encoded_size.h"
#include "radiant/image/texture_image.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wdeprecated-copy"
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>
#pragma GCC diagnostic pop

namespace radiant {

namespace {

constexpr float kHalfMax = 65504.0f;

float clamp_to_half_range(float v) { return std::clamp(v, -kHalfMax, kHalfMax); }

// Film pixels are interleaved floats; each channel is a strided slice into them. The slice is
// written through when reading, so pass a film the caller owns mutably in that case.
Imf::Slice float_channel_slice(const Film& film, int channel, const Imath::Box2i& window) {
  const char* first = reinterpret_cast<const char*>(film.pixels().data()) + channel * sizeof(float);
  return Imf::Slice::Make(Imf::FLOAT, first, window, sizeof(Rgb), sizeof(Rgb) * std::size_t(film.width()));
}

// An EXR file built in memory: OpenEXR writes through this stream, and the bytes are written
// to disk by the caller, whose writes are all checked.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (position_ + std::size_t(n) > bytes.size()) bytes.resize(position_ + std::size_t(n));
    std::memcpy(bytes.data() + position_, c, std::size_t(n));
    position_ += std::size_t(n);
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = std::size_t(position); }

  std::vector<std::byte> bytes;

 private:
  std::size_t position_ = 0;
};

}  // namespace

std::vector<std::byte> encode_exr(const Film& linear, ExrPixelType type, const std::vector<ExtraChannel>& extra) {
  try {
    Imf::Header header(linear.width(), linear.height());
    header.compression() = Imf::ZIP_COMPRESSION;
    const Imath::Box2i window = header.dataWindow();
    const char* names[] = {"R", "G", "B"};
    Imf::FrameBuffer frame;
    // The library does not convert pixel types on output, so half files need a half copy.
    std::vector<Imath::half> halves;
    if (type == ExrPixelType::Half) {
      halves.reserve(linear.pixels().size() * 3);
      for (const Rgb& p : linear.pixels())
        for (int c = 0; c < 3; ++c) halves.emplace_back(clamp_to_half_range(p[c]));
    }
    for (int c = 0; c < 3; ++c) {
      if (type == ExrPixelType::Half) {
        header.channels().insert(names[c], Imf::Channel(Imf::HALF));
        frame.insert(names[c], Imf::Slice::Make(Imf::HALF, halves.data() + c, window, 3 * sizeof(Imath::half),
                                                3 * sizeof(Imath::half) * std::size_t(linear.width())));
      } else {
        header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
        frame.insert(names[c], float_channel_slice(linear, c, window));
      }
    }
    const std::size_t pixels = linear.pixels().size();
    for (const ExtraChannel& channel : extra) {
      if (channel.values.size() != pixels) throw std::invalid_argument("channel " + channel.name + " is not the image's size");
      header.channels().insert(channel.name, Imf::Channel(Imf::FLOAT));
      frame.insert(channel.name, Imf::Slice::Make(Imf::FLOAT, channel.values.data(), window, sizeof(float),
                                                  sizeof(float) * std::size_t(linear.width())));
    }
    MemoryStream stream;
    {
      Imf::OutputFile file(stream, header);  // completes the file (offset table) when it closes
      file.setFrameBuffer(frame);
      file.writePixels(linear.height());
    }
    return std::move(stream.bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("EXR encoding failed: ") + e.what());
  }
}

Film read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1, height = std::int64_t(window.max.y) - window.min.y + 1;
    if (width < 1 || height < 1) throw std::runtime_error("the data window holds no pixels");
    if (std::uint64_t(width) * std::uint64_t(height) > kMaxTexturePixels)
      throw std::runtime_error(std::to_string(width) + " x " + std::to_string(height) + " pixels is more than an image may have (" +
                               std::to_string(kMaxTexturePixels) + ")");
    // Every pixel takes at least one half-float channel, deflated at most 1032 to 1: a file
    // shorter than that is truncated, and is refused before its pixels are allocated.
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    const std::uint64_t fewest = std::uint64_t(width) * std::uint64_t(height) * 2 / kDeflateMaxRatio;
    // Deflate's bound holds for no, run-length and zip compression (and PXR24, which deflates);
    // PIZ's Huffman runs, B44 and DWA's transforms can pack more.
    const Imf::Compression c = file.header().compression();
    const bool bounded = c == Imf::NO_COMPRESSION || c == Imf::RLE_COMPRESSION || c == Imf::ZIPS_COMPRESSION ||
                         c == Imf::ZIP_COMPRESSION || c == Imf::PXR24_COMPRESSION;
    if (!ec && bounded && size < fewest)
      throw std::runtime_error(truncation_message("data window", std::uint64_t(width), std::uint64_t(height), fewest, size));
    const Imf::ChannelList& channels = file.header().channels();
    const bool grey = !channels.findChannel("R") && channels.findChannel("Y");
    if (!grey && !channels.findChannel("R") && !channels.findChannel("G") && !channels.findChannel("B"))
      throw std::runtime_error("it has no R, G, B or Y channel");
    Film film(static_cast<int>(width), static_cast<int>(height));
    Imf::FrameBuffer frame;
    if (grey) {
      frame.insert("Y", float_channel_slice(film, 0, window));
    } else {
      const char* names[] = {"R", "G", "B"};
      for (int k = 0; k < 3; ++k) frame.insert(names[k], float_channel_slice(film, k, window));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    if (grey)
      for (Rgb& p : film.pixels()) p = Rgb(p.r);
    return film;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR '" + path + "': " + e.what());
  }
}

std::vector<std::string> exr_channel_names(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    std::vector<std::string> names;
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) names.emplace_back(c.name());
    return names;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR '" + path + "': " + e.what());
  }
}

std::vector<float> read_exr_channel(const std::string& path, const std::string& name) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1, height = std::int64_t(window.max.y) - window.min.y + 1;
    if (width < 1 || height < 1 || std::uint64_t(width) * std::uint64_t(height) > kMaxTexturePixels)
      throw std::runtime_error("its data window is empty or too large");
    if (!file.header().channels().findChannel(name)) throw std::runtime_error("it has no channel " + name);
    std::vector<float> values(std::size_t(width) * std::size_t(height));
    Imf::FrameBuffer frame;
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, values.data(), window, sizeof(float), sizeof(float) * std::size_t(width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return values;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR '" + path + "': " + e.what());
  }
}

}  // namespace radiant
