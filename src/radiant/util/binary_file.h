#pragma once
// Radiant's own binary files (checkpoints, radiosity solutions): built in memory, ended by a
// CRC-32 of everything before it, and read back only when the checksum holds, so a file
// damaged on disk or cut short is refused instead of resuming with garbage.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace radiant {

class BinaryWriter {
 public:
  void bytes(const void* data, std::size_t size);
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
  template <class T>
  void values(const std::vector<T>& v) { bytes(v.data(), v.size() * sizeof(T)); }
  // The file: what was written, then the CRC-32 of it (4 bytes, little-endian).
  std::vector<std::byte> finish();

 private:
  std::vector<std::byte> out_;
};

// The whole file; std::runtime_error saying why not (without the path).
std::vector<std::byte> read_binary_file(const std::string& path);

// Whether the file ends with the CRC-32 of the rest (BinaryWriter::finish()).
bool checksum_holds(std::span<const std::byte> file);

class BinaryReader {
 public:
  // Reads the file's body: everything before its checksum.
  explicit BinaryReader(std::span<const std::byte> file)
      : data_(file.first(file.size() >= 4 ? file.size() - 4 : 0)) {}
  bool bytes(void* out, std::size_t size) {
    if (size > data_.size() - position_) return false;
    std::memcpy(out, data_.data() + position_, size);
    position_ += size;
    return true;
  }
  template <class T>
  bool value(T& v) { return bytes(&v, sizeof v); }
  template <class T>
  bool values(std::vector<T>& v) { return bytes(v.data(), v.size() * sizeof(T)); }
  std::size_t remaining() const { return data_.size() - position_; }

 private:
  std::span<const std::byte> data_;
  std::size_t position_ = 0;
};

}  // namespace radiant
