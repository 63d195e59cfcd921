#pragma once
// Per-face colours of a PLY file (which assimp does not read): the face element's colour
// properties, as Mitsuba names them for its "face_color" attribute: red/green/blue, r/g/b,
// color_r/color_g/color_b or color_0/color_1/color_2. Integer values are normalised by their
// type's largest value and decoded from sRGB (as Mitsuba reads them); floats are linear.

#include <cstdint>
#include <string>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/import/mesh/ply_header.h"

namespace radiant {

// One colour per face, in file order, clamped to [0, 1]; empty if the face element has no
// colour properties. The body must have passed check_ply_body. Throws SceneError naming `path`
// and the face for a value that is not a number or not finite.
std::vector<Rgb> read_ply_face_colors(const PlyLayout& layout, std::uint64_t body_bytes, const PlyBodyReader& read,
                                      const std::string& path);

}  // namespace radiant
