#pragma once
// Per-face colours of a PLY file (which assimp does not read): the face element's colour
// properties, as Mitsuba names them for its "face_color" attribute: red/green/blue, r/g/b,
// color_r/color_g/color_b or color_0/color_1/color_2. Integer values are normalised by their
// type's largest value and decoded from sRGB (as Mitsuba reads them); floats are linear.
//
// An ASCII body is read as assimp reads it, one element instance a line (a single blank line
// between two skipped, ply_face_colors.cpp says exactly), and strictly: a line with fewer or more values than its element's properties
// call for, a value left over after the last element, a face of fewer than 3 corners, an
// integer colour outside its type's range and a float colour that is negative or not finite
// are errors naming the file, the line and the face. Each face's corners are kept (their count
// and a hash of the vertex indices) so that the caller can check that the faces the mesh
// reader (assimp) saw are these, one for one.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/import/mesh/ply_header.h"

namespace radiant {

struct PlyFaceColors {
  std::vector<Rgb> colors;             // one per face, in file order, clamped to [0, 1]
  std::vector<std::uint32_t> corners;  // the number of vertex indices of each face
  std::vector<std::uint64_t> hashes;   // ply_face_hash of each face's vertex indices
};

// A hash of a face's vertex indices (as unsigned 32-bit values, assimp's), in order.
class PlyFaceHash {
 public:
  void add(std::uint32_t index) {
    for (int b = 0; b < 4; ++b) value_ = (value_ ^ ((index >> (8 * b)) & 0xffu)) * 0x100000001b3ull;
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ull;  // FNV-1a
};

// The face colours, empty (all three vectors) if the face element has no colour properties.
// The body must have passed check_ply_body. Throws SceneError naming `path` (and, in ASCII,
// the line) and the face or element for anything malformed (above).
PlyFaceColors read_ply_face_colors(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                                   const std::string& path);

}  // namespace radiant
