#include "radiant/render/trace/accumulator.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "radiant/image/atomic_write.h"
#include "radiant/util/binary_file.h"
#include "radiant/util/regular_file.h"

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
  try {
    require_regular_file(path);  // before the magic is read: a FIFO would be waited on for ever
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": cannot read checkpoint: " + e.what());
  }
  char magic[8] = {};
  {
    std::ifstream head(path, std::ios::binary);
    if (!head) throw std::runtime_error(path + ": cannot open checkpoint");
    head.read(magic, sizeof magic);
  }
  if (std::memcmp(magic, kMagicVersion1, sizeof magic) == 0)
    throw std::runtime_error(path + ": checkpoint of an older Radiant (no checksum): render again without --resume");
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw std::runtime_error(path + ": not a Radiant checkpoint");
  // The exact length a checkpoint of this size has, checked before the rest is read (a huge
  // sparse file named by mistake would otherwise be read whole).
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  const std::uint64_t expected = sizeof kMagic + 8 + 4 + 4 + pixels * (sizeof(std::uint32_t) + sizeof(Rgb)) + 4;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size != expected)
    throw std::runtime_error(path + ": checkpoint is " + std::to_string(size) + " bytes, not the " +
                             std::to_string(expected) + " of a " + std::to_string(width) + "x" + std::to_string(height) +
                             " render (cut short, or made for another size)");
  std::vector<std::byte> file;
  try {
    file = read_binary_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": cannot read checkpoint: " + e.what());
  }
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
  // Sums of radiance samples are finite and non-negative (record_sample makes them so): a
  // file that says otherwise was made by hand, and would resume into absurd pixels.
  for (const Rgb& s : a.sums_)
    if (!s.is_finite() || s.min_component() < 0)
      throw std::runtime_error(path + ": damaged checkpoint (a pixel sum is not a finite, non-negative number)");
  // No sum without samples, and no more than kMaxCheckpointSpp samples (a 32-bit count near
  // its end would wrap on the next sample). Pixels may have none: a render stopped in its
  // first pass checkpoints the tiles it did.
  std::uint32_t most = 0;
  for (std::size_t i = 0; i < a.counts_.size(); ++i) {
    if (a.counts_[i] == 0 && !a.sums_[i].is_black())
      throw std::runtime_error(path + ": damaged checkpoint (a pixel has a sum but no samples)");
    most = std::max(most, a.counts_[i]);
  }
  if (most > kMaxCheckpointSpp)
    throw std::runtime_error(path + ": damaged checkpoint (" + std::to_string(most) + " samples in one pixel, more than " +
                             std::to_string(kMaxCheckpointSpp) + ")");
  return a;
}

}  // namespace radiant::trace
