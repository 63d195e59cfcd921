#include "radiant/geometry/face_colors.h"

#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace radiant {

void apply_face_colors(TriangleMesh& mesh, const std::vector<Rgb>& triangle_colors) {
  if (triangle_colors.size() != mesh.triangles.size())
    throw std::invalid_argument("apply_face_colors: one colour per triangle is needed");
  using Key = std::tuple<std::uint32_t, float, float, float>;  // the old vertex and a colour
  std::map<Key, std::uint32_t> made;
  TriangleMesh out;
  out.name = std::move(mesh.name);
  out.face_material = std::move(mesh.face_material);
  out.area_light = mesh.area_light;
  out.triangles = mesh.triangles;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Rgb c = triangle_colors[f];
    for (std::uint32_t& v : out.triangles[f]) {
      const auto [it, is_new] = made.try_emplace(Key{v, c.r, c.g, c.b}, static_cast<std::uint32_t>(out.positions.size()));
      if (is_new) {
        out.positions.push_back(mesh.positions[v]);
        if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[v]);
        if (!mesh.uvs.empty()) out.uvs.push_back(mesh.uvs[v]);
        out.colors.push_back(c);
      }
      v = it->second;
    }
  }
  mesh = std::move(out);
}

}  // namespace radiant
