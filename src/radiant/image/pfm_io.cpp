#include "radiant/image/pfm_io.h"

#include <bit>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace radiant {

namespace {

constexpr bool kHostIsLittleEndian = std::endian::native == std::endian::little;

float byte_swapped(float v) {
  std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
  bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
  return std::bit_cast<float>(bits);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot read PFM '" + path + "': " + why);
}

struct PfmHeader {
  int channels = 0;
  int width = 0, height = 0;
  bool little_endian = true;
};

// The header is read from the file's first kHeaderLimit bytes only: read as tokens from the
// stream, a file of one long "word" (a 2 GB sparse file) would be held whole as the magic.
constexpr std::size_t kHeaderLimit = 256;

PfmHeader parse_header(std::istream& file, const std::string& path) {
  std::string head(kHeaderLimit, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  file.clear();
  std::istringstream in(head);
  std::string magic;
  double scale = 0;
  PfmHeader h;
  in >> std::setw(3) >> magic >> h.width >> h.height >> scale;
  if (!in) fail(path, "malformed header");
  if (magic == "PF") h.channels = 3;
  else if (magic == "Pf") h.channels = 1;
  else fail(path, "not a PFM file (magic '" + magic.substr(0, 8) + "')");
  if (h.width <= 0 || h.height <= 0) fail(path, "invalid size");
  if (scale == 0) fail(path, "scale must be non-zero");
  h.little_endian = scale < 0;
  // Exactly one whitespace character separates the header from the binary data.
  if (!std::isspace(in.get())) fail(path, "malformed header");
  file.seekg(in.tellg());
  return h;
}

}  // namespace

std::vector<std::byte> encode_pfm(const Film& linear) {
  const std::string header = "PF\n" + std::to_string(linear.width()) + ' ' + std::to_string(linear.height()) + "\n-1\n";
  std::vector<std::byte> file(header.size() + linear.pixels().size() * 3 * sizeof(float));
  std::memcpy(file.data(), header.data(), header.size());
  std::byte* out = file.data() + header.size();
  for (int y = linear.height() - 1; y >= 0; --y)
    for (int x = 0; x < linear.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = linear.at(x, y)[c];
        const float stored = kHostIsLittleEndian ? v : byte_swapped(v);
        std::memcpy(out, &stored, sizeof stored);
        out += sizeof stored;
      }
  return file;
}

Film read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open file");
  const PfmHeader h = parse_header(in, path);

  // Check the data is all there before allocating, so a corrupt header cannot ask for gigabytes.
  const std::streamoff data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff data_bytes = in.tellg() - data_start;
  in.seekg(data_start);
  const std::size_t row_floats = std::size_t(h.width) * std::size_t(h.channels);
  const double needed = double(row_floats) * double(h.height) * sizeof(float);
  if (double(data_bytes) < needed) fail(path, "truncated pixel data");

  Film film(h.width, h.height);
  std::vector<float> row(row_floats);
  const bool swap = h.little_endian != kHostIsLittleEndian;
  for (int y = h.height - 1; y >= 0; --y) {
    if (!in.read(reinterpret_cast<char*>(row.data()), std::streamsize(row.size() * sizeof(float))))
      fail(path, "truncated pixel data");
    for (int x = 0; x < h.width; ++x) {
      float v[3];
      for (int c = 0; c < 3; ++c) {
        const int source_channel = h.channels == 3 ? c : 0;  // grey files repeat their only channel
        const float stored = row[std::size_t(x) * std::size_t(h.channels) + std::size_t(source_channel)];
        v[c] = swap ? byte_swapped(stored) : stored;
      }
      film.at(x, y) = {v[0], v[1], v[2]};
    }
  }
  return film;
}

}  // namespace radiant
