#include "radiant/render/trace/accumulator.h"

#include <cstring>
#include <stdexcept>

#include "radiant/image/atomic_write.h"
#include "radiant/util/binary_file.h"

namespace radiant::trace {
namespace {

// Version 2 ends with a CRC-32 of everything before it; version 1 had none.
constexpr char kMagic[8] = {'R', 'A', 'D', 'C', 'K', 'P', 'T', '2'};
constexpr char kMagicVersion1[8] = {'R', 'A', 'D', 'C', 'K', 'P', 'T', '1'};

}  // namespace

std::uint64_t Accumulator::total_samples() const {
  std::uint64_t n = 0;
  for (auto c : counts_) n += c;
  return n;
}

Film Accumulator::film() const {
  Film f(width_, height_);
  for (std::size_t i = 0; i < sums_.size(); ++i)
    f.pixels()[i] = counts_[i] ? sums_[i] / float(counts_[i]) : Rgb(0);
  return f;
}

void Accumulator::save(const std::string& path, std::uint64_t fingerprint) const {
  BinaryWriter out;
  out.bytes(kMagic, sizeof kMagic);
  out.value(fingerprint);
  out.value(std::int32_t(width_));
  out.value(std::int32_t(height_));
  out.values(counts_);
  out.values(sums_);
  write_file_atomically(path, out.finish());
}

Accumulator Accumulator::load(const std::string& path, std::uint64_t fingerprint, int width, int height) {
  std::vector<std::byte> file;
  try {
    file = read_binary_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": cannot read checkpoint: " + e.what());
  }
  char magic[8] = {};
  if (file.size() >= sizeof magic) std::memcpy(magic, file.data(), sizeof magic);
  if (std::memcmp(magic, kMagicVersion1, sizeof magic) == 0)
    throw std::runtime_error(path + ": checkpoint of an older Radiant (no checksum): render again without --resume");
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw std::runtime_error(path + ": not a Radiant checkpoint");
  if (!checksum_holds(file))
    throw std::runtime_error(path + ": damaged checkpoint (its checksum does not match its contents)");
  BinaryReader in(file);
  std::uint64_t fp = 0;
  std::int32_t w = 0, h = 0;
  in.bytes(magic, sizeof magic);
  if (!in.value(fp) || !in.value(w) || !in.value(h)) throw std::runtime_error(path + ": truncated checkpoint");
  if (fp != fingerprint || w != width || h != height)
    throw std::runtime_error(path + ": checkpoint was made for another scene, size or settings");
  Accumulator a(width, height);
  if (!in.values(a.counts_) || !in.values(a.sums_) || in.remaining() != 0)
    throw std::runtime_error(path + ": checkpoint has the wrong length for its image size");
  return a;
}

}  // namespace radiant::trace
