#pragma once
// A PLY body read through a fixed buffer, counting what has been consumed: what the body check
// (ply_body.cpp) and the face colour reader (ply_face_colors.cpp) walk the file with.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/import/mesh/ply_header.h"

namespace radiant {

// The body through a fixed buffer (64 KiB), counting what has been consumed.
class PlyBodyBytes {
 public:
  PlyBodyBytes(const PlyBodyReader& read, std::uint64_t size) : read_(read), size_(size), buffer_(1 << 16) {}

  std::uint64_t remaining() const { return size_ - consumed_; }

  // Copies the next n bytes into out; false at the end of the body.
  bool take(char* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (!next(out[i])) return false;
    return true;
  }
  bool skip(std::uint64_t n) {
    while (n > 0) {
      if (at_ == end_ && !refill()) return false;
      const std::uint64_t step = std::min<std::uint64_t>(n, end_ - at_);
      at_ += static_cast<std::size_t>(step);
      consumed_ += step;
      n -= step;
    }
    return true;
  }
  // The next byte, left unconsumed; false at the end of the body.
  bool peek(char& c) {
    if (at_ == end_ && !refill()) return false;
    c = buffer_[at_];
    return true;
  }
  bool next(char& c) {
    if (at_ == end_ && !refill()) return false;
    c = buffer_[at_++];
    ++consumed_;
    return true;
  }
  // The next whitespace-separated word (at most 32 bytes kept, the rest skipped); false at the end.
  bool word(std::string& out) {
    out.clear();
    char c = 0;
    do {
      if (!next(c)) return false;
    } while (is_space(c));
    do {
      if (out.size() < 32) out.push_back(c);
    } while (next(c) && !is_space(c));
    return true;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  bool refill() {
    if (consumed_ >= size_) return false;
    end_ = read_(buffer_.data(), buffer_.size());
    at_ = 0;
    return end_ > 0;
  }

  const PlyBodyReader& read_;
  std::uint64_t size_;
  std::uint64_t consumed_ = 0;
  std::vector<char> buffer_;
  std::size_t at_ = 0, end_ = 0;
};

}  // namespace radiant
