#include "radiant/render/trace/accumulator.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "radiant/image/atomic_write.h"

namespace radiant::trace {
namespace {

constexpr char kMagic[8] = {'R', 'A', 'D', 'C', 'K', 'P', 'T', '1'};

template <class T>
void put(std::ofstream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
bool get(std::ifstream& in, T& v) { return bool(in.read(reinterpret_cast<char*>(&v), sizeof v)); }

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
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(kMagic, sizeof kMagic);
    put(out, fingerprint);
    put(out, std::int32_t(width_));
    put(out, std::int32_t(height_));
    out.write(reinterpret_cast<const char*>(counts_.data()), std::streamsize(counts_.size() * sizeof(std::uint32_t)));
    out.write(reinterpret_cast<const char*>(sums_.data()), std::streamsize(sums_.size() * sizeof(Rgb)));
    if (!out.flush()) throw std::runtime_error("cannot write checkpoint");
  });
}

Accumulator Accumulator::load(const std::string& path, std::uint64_t fingerprint, int width, int height) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open checkpoint");
  char magic[8];
  std::uint64_t fp = 0;
  std::int32_t w = 0, h = 0;
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a Radiant checkpoint");
  if (!get(in, fp) || !get(in, w) || !get(in, h)) throw std::runtime_error(path + ": truncated checkpoint");
  if (fp != fingerprint || w != width || h != height)
    throw std::runtime_error(path + ": checkpoint was made for another scene, size or settings");
  Accumulator a(width, height);
  in.read(reinterpret_cast<char*>(a.counts_.data()), std::streamsize(a.counts_.size() * sizeof(std::uint32_t)));
  in.read(reinterpret_cast<char*>(a.sums_.data()), std::streamsize(a.sums_.size() * sizeof(Rgb)));
  if (!in) throw std::runtime_error(path + ": truncated checkpoint");
  return a;
}

}  // namespace radiant::trace
