#include "radiant/util/binary_file.h"

#include "radiant/util/regular_file.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace radiant {
namespace {

// zlib's CRC-32, in pieces, since crc32() takes its length as a 32-bit uInt.
std::uint32_t crc32_of(std::span<const std::byte> data) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t done = 0; done < data.size();) {
    const std::size_t n = std::min<std::size_t>(data.size() - done, std::size_t(1) << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data.data() + done), uInt(n));
    done += n;
  }
  return std::uint32_t(crc);
}

}  // namespace

// Out of line and by memcpy: GCC 12 warns falsely (-Wstringop-overflow) on an inlined
// vector::insert of a few bytes.
void BinaryWriter::bytes(const void* data, std::size_t size) {
  if (size == 0) return;
  const std::size_t at = out_.size();
  out_.resize(at + size);
  std::memcpy(out_.data() + at, data, size);
}

std::vector<std::byte> BinaryWriter::finish() {
  const std::uint32_t crc = crc32_of(out_);
  for (int i = 0; i < 4; ++i) out_.push_back(std::byte((crc >> (8 * i)) & 0xff));
  return std::move(out_);
}

bool checksum_holds(std::span<const std::byte> file) {
  if (file.size() < 4) return false;
  const std::size_t n = file.size() - 4;
  std::uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) stored |= std::uint32_t(file[n + std::size_t(i)]) << (8 * i);
  return crc32_of(file.first(n)) == stored;
}

std::vector<std::byte> read_binary_file(const std::string& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open");
  std::vector<std::byte> out;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    const auto* p = reinterpret_cast<const std::byte*>(buffer);
    out.insert(out.end(), p, p + in.gcount());
    if (!in) break;
  }
  if (in.bad()) throw std::runtime_error("read error");
  return out;
}

}  // namespace radiant
